#!/usr/bin/env python3
"""run_scenario with the oracle driving one lap: the metrics match the course and the bag."""
from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy as np
import rospy
import rostest
from carolo_course.track import load_scenario

ROBOT_WIDTH = 0.449
ORACLE_SPEED = 0.7


class RunScenarioOracleTest(unittest.TestCase):
    def test_oracle_lap_metrics(self) -> None:
        rospy.init_node("rt_run_scenario_oracle")
        name = rospy.get_param("~scenario")
        sc = load_scenario(name)
        tr = sc.track
        out = Path(tempfile.mkdtemp(prefix="run_scenario_"))
        self.addCleanup(shutil.rmtree, out, ignore_errors=True)
        proc = subprocess.run(["rosrun", "carolo_eval", "run_scenario", name, "--laps", "1", "--out", str(out),
                               "--launch", "carolo_bringup/sim.launch", "--rtf", "0", "--arg", "camera:=false",
                               "--arg", "odom_tf:=sim"],
                              capture_output=True, text=True, timeout=540)
        self.assertEqual(proc.returncode, 0, proc.stdout[-3000:] + proc.stderr[-3000:])
        m = json.loads((out / "metrics.json").read_text())
        print(json.dumps({k: v for k, v in m.items() if k != "avoidances"}))  # in the rostest log
        self.assertEqual(m["status"], "completed")
        self.assertEqual(m["laps_completed"], 1)
        # the course: one lap on the right lane (the outer lane of this counter-clockwise course)
        # plus the lane changes is a little longer than the right-lane centre line
        lane = tr.sample(0.01, tr.lane_offset("right"))
        lane_length = float(np.sum(np.hypot(*np.diff(lane, axis=0).T)))
        self.assertGreater(m["distance_m"], 0.99 * lane_length)
        self.assertLess(m["distance_m"], 1.05 * lane_length)
        # at the maximum real-time factor a starved oracle slows the robot (the drive's command
        # timeout), so only bounds: never faster than the oracle's speed, not crawling
        self.assertAlmostEqual(m["mean_speed_mps"], m["distance_m"] / m["duration_s"], delta=0.002)
        self.assertLess(m["mean_speed_mps"], ORACLE_SPEED * 1.02)
        self.assertGreater(m["mean_speed_mps"], 0.5 * ORACLE_SPEED)
        self.assertAlmostEqual(m["lap_times_s"][0], m["duration_s"], delta=0.05)
        blocking = [i for i, o in enumerate(sc.obstacles) if o.lane == "right"]
        self.assertEqual(m["obstacles_total"], len(sc.obstacles))
        self.assertEqual(m["obstacles_passed"], len(sc.obstacles))
        self.assertEqual(m["avoidances_total"], len(blocking))
        self.assertEqual(m["merges_within_2m"], len(blocking))
        self.assertLessEqual(m["max_merge_distance_m"], 2.0)
        for a in m["avoidances"]:
            self.assertGreater(a["start_before_m"], a["end_after_m"] - 2.0)
            self.assertLessEqual(a["start_before_m"], 3.0 + 0.2)
        self.assertEqual(m["collisions"], 0)
        self.assertEqual(m["lane_departures"], 0)
        self.assertEqual(m["offroad_events"], 0)
        self.assertLess(m["rms_lane_offset_m"], 0.05)
        self.assertLess(m["max_lane_offset_m"], (tr.lane_width - ROBOT_WIDTH) / 2)
        self.assertIsNone(m["detection_rate"])  # camera off: no road detection
        self.assertGreater(m["real_time_factor"], 0.0)
        self.assertEqual(m["controller_rate_misses"], 0)
        # the bag is closed and its offline metrics are the online ones
        self.assertTrue(m["bag_closed"])
        self.assertTrue(m["bag_complete"], f"{m['bag_truth_samples']} truth samples in the bag, {m['samples']} online")
        offline = subprocess.run(["rosrun", "carolo_eval", "bag_metrics", str(out / "run.bag")],
                                 capture_output=True, text=True, timeout=300)
        self.assertEqual(offline.returncode, 0, offline.stderr[-3000:])
        off = json.loads(offline.stdout)
        diffs = {k: (m.get(k), v) for k, v in off.items() if m.get(k) != v}
        self.assertEqual(diffs, {}, "offline metrics differ from the online ones")


if __name__ == "__main__":
    rostest.rosrun("carolo_eval", "run_scenario_oracle", RunScenarioOracleTest)
