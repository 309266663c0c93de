#!/usr/bin/env python3
"""Integration test: an oracle lap in the simulator with road detection running, evaluated against
the true markings; asserts the detection rate, lateral error and label goals (with margins)."""
from __future__ import annotations

import json
import time
import unittest
from pathlib import Path

import rospy
import rostest
from carolo_course.road_truth import format_summary
from carolo_eval.road_evaluation import GroundTruthEvaluator
from carolo_testing.lap_monitor import LapProgress
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image, PointCloud2

from carolo_msgs.msg import Road


class RoadLapTest(unittest.TestCase):
    def test_oracle_lap(self) -> None:
        rospy.init_node("rt_road_lap")
        scenario = rospy.get_param("/simulator/scenario", "default")
        laps = float(rospy.get_param("~laps", 1.0))
        wall_limit = float(rospy.get_param("~wall_timeout", 700.0))
        ev = GroundTruthEvaluator(scenario)
        lap = LapProgress(ev.scenario.track)
        roads = []

        def on_truth(msg: Odometry) -> None:
            p = msg.pose.pose.position
            lap.update(msg.header.stamp.to_sec(), p.x, p.y)

        rospy.Subscriber("ground_truth/odom", Odometry, on_truth, queue_size=100)
        rospy.Subscriber("roadDetection/road", Road, lambda m: roads.append(m.header.stamp), queue_size=100)
        stages: dict[str, list] = {"image_edges": [], "ground_points": [], "line_points": []}
        for name, typ in (("image_edges", Image), ("ground_points", PointCloud2), ("line_points", PointCloud2)):
            rospy.Subscriber(f"/road_detection/{name}", typ, lambda m, n=name: stages[n].append(m), queue_size=1)
        wall0 = time.monotonic()
        while not roads and time.monotonic() - wall0 < 120.0 and not rospy.is_shutdown():
            time.sleep(0.1)
        self.assertTrue(roads, "no roadDetection/road message within 120 s")
        target = laps * ev.scenario.track.length
        while lap.progress < target and not rospy.is_shutdown():
            self.assertLess(time.monotonic() - wall0, wall_limit,
                            f"lap not completed in {wall_limit} s wall time "
                            f"(progress {lap.progress:.1f} of {target:.1f} m)")
            time.sleep(0.2)
        time.sleep(0.5)  # the last road messages reach the evaluator (truth runs ahead at 50 Hz)
        s = ev.summary()
        text = format_summary(s, f"road detection, oracle lap on '{ev.scenario.name}'") + "\n" + ev.failure_text()
        rospy.loginfo("\n" + text)
        print(text)
        out = rospy.get_param("~output", "")
        if out:
            Path(out).parent.mkdir(parents=True, exist_ok=True)
            Path(out).write_text(json.dumps(s.as_dict(), indent=2))
        # the simulator runs faster than real time, so frames are dropped (queue of one): require a
        # few per second of simulated time
        self.assertGreater(s.frames, 5 * lap.progress / 0.7, "too few road messages evaluated")
        for name, msgs in stages.items():
            self.assertTrue(msgs, f"no message on the stage topic ~{name}")
        self.assertEqual(stages["image_edges"][-1].encoding, "mono8")
        self.assertIn("line", [f.name for f in stages["line_points"][-1].fields])
        self.assertGreaterEqual(s.detection_rate, float(rospy.get_param("~min_rate", 0.995)))
        self.assertEqual(s.swapped, 0, "frames with swapped lines")
        self.assertLessEqual(s.median_error, float(rospy.get_param("~max_median", 0.01)))
        self.assertLessEqual(s.p95_error, float(rospy.get_param("~max_p95", 0.03)))


if __name__ == "__main__":
    rostest.rosrun("road_detection", "rt_road_lap", RoadLapTest)
