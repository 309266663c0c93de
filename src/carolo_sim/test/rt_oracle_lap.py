#!/usr/bin/env python3
"""The oracle completes a lap keeping the right lane (ground truth against the course geometry)."""
from __future__ import annotations

import threading
import time
import unittest

import rospy
import rostest
from carolo_course.track import load_scenario
from carolo_testing.lap_monitor import LapProgress
from nav_msgs.msg import Odometry

ROBOT_WIDTH = 0.449


class OracleLapTest(unittest.TestCase):
    def test_lap_without_lane_departure(self) -> None:
        rospy.init_node("rt_oracle_lap")
        sc = load_scenario(rospy.get_param("~scenario"))
        tr = sc.track
        limit = (tr.lane_width - ROBOT_WIDTH) / 2
        progress = LapProgress(tr)
        worst = [0.0]
        lock = threading.Lock()

        def on_truth(msg: Odometry) -> None:
            p = msg.pose.pose.position
            _, off = tr.project(p.x, p.y)
            with lock:
                progress.update(msg.header.stamp.to_sec(), p.x, p.y)
                worst[0] = max(worst[0], abs(float(off[0]) - tr.lane_offset("right")))

        rospy.Subscriber("ground_truth/odom", Odometry, on_truth, queue_size=100)
        deadline = time.monotonic() + 300
        while progress.laps < 1:
            self.assertLess(time.monotonic(), deadline, f"lap not completed: {progress.progress:.1f} m")
            time.sleep(0.1)
        self.assertLess(worst[0], limit, f"lane departure: offset {worst[0]:.3f} m > {limit:.3f} m")
        self.assertGreater(progress.distance, 0.95 * tr.length)


if __name__ == "__main__":
    rostest.rosrun("carolo_sim", "oracle_lap", OracleLapTest)
