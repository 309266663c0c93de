#!/usr/bin/env python3
"""The whole stack in closed loop (sim_nav.launch through run_scenario): issue 7's goals with margins.

Parameters (private): scenario (a shipped name or a path), laps, rtf, mode:
  nominal     the lap is completed without departures, collisions or leaving the road; every obstacle
              on the right lane is passed and merged back within 2 m; rms lane offset and mean speed
  camera_dark the scenario's camera outage: the robot carries on (or stops) safely, never collides
  lidar_stop  the scenario's lidar stops for good: the robot brakes to a stop within its deceleration
              limit and stays stopped, never collides
"""
from __future__ import annotations

import json
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy as np
import rosbag
import rospy
import rostest
from carolo_course.faults import FaultSchedule
from carolo_course.track import load_scenario

ROBOT_WIDTH = 0.449
# the deployed max_vel_x is 0.9 m/s (issue 14: 1.2 failed two laps on CI); a lap's mean speed with obstacles
# was 0.79-0.87 m/s at 0.9: a bound with a margin for a loaded CI machine
MIN_MEAN_SPEED = 0.6
MAX_RMS_OFFSET = 0.05
# the navigator's reaction: the scan source's expected_update_rate plus a controller cycle
STALE_SCAN_REACTION = 0.5 + 0.2
DECEL_LIMIT = 0.5   # m/s², TEB's acc_lim_x in carolo_bringup/config/navigation.yaml


def truth_track(bag_path: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ground-truth time, position (N×2) and forward speed from the run's bag."""
    t, xy, v = [], [], []
    with rosbag.Bag(str(bag_path)) as bag:
        for _, m, _ in bag.read_messages(topics=["/ground_truth/odom", "ground_truth/odom"]):
            t.append(m.header.stamp.to_sec())
            xy.append((m.pose.pose.position.x, m.pose.pose.position.y))
            v.append(m.twist.twist.linear.x)
    order = np.argsort(t)
    return np.asarray(t)[order], np.asarray(xy)[order], np.asarray(v)[order]


class ClosedLoopTest(unittest.TestCase):
    def run_scenario(self, name: str, laps: int, rtf: float, sim_timeout: float = 0.0) -> tuple[dict, Path]:
        out = Path(tempfile.mkdtemp(prefix="closed_loop_"))
        self.addCleanup(shutil.rmtree, out, ignore_errors=True)
        # --no-report: the directory is removed after the test, a report would be drawn for nothing
        cmd = ["rosrun", "carolo_eval", "run_scenario", name, "--laps", str(laps), "--out", str(out),
               "--rtf", str(rtf), "--no-report"]
        if sim_timeout > 0:
            cmd += ["--sim-timeout", str(sim_timeout)]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1500)
        self.assertIn(proc.returncode, (0, 3), proc.stdout[-3000:] + proc.stderr[-3000:])
        m = json.loads((out / "metrics.json").read_text())
        print(json.dumps({k: v for k, v in m.items() if k != "avoidances"}))  # in the rostest log
        return m, out

    def assert_safe(self, m: dict) -> None:
        self.assertEqual(m["collisions"], 0)
        self.assertEqual(m["offroad_events"], 0)
        self.assertEqual(m["lane_departures"], 0)

    def assert_lap_goals(self, m: dict, laps: int, sc) -> None:
        self.assertEqual(m["status"], "completed")
        self.assertEqual(m["laps_completed"], laps)
        self.assert_safe(m)
        self.assertEqual(m["obstacles_total"], len(sc.obstacles))
        self.assertEqual(m["obstacles_passed"], len(sc.obstacles))
        blocking = sum(1 for o in sc.obstacles if o.lane == "right")
        self.assertEqual(m["merges_within_2m"], blocking)
        if blocking:
            self.assertLessEqual(m["max_merge_distance_m"], 2.0)
        self.assertLess(m["rms_lane_offset_m"], MAX_RMS_OFFSET)
        self.assertGreaterEqual(m["mean_speed_mps"], MIN_MEAN_SPEED)

    def test_closed_loop(self) -> None:
        rospy.init_node("rt_closed_loop")
        name = rospy.get_param("~scenario")
        laps = int(rospy.get_param("~laps"))
        rtf = float(rospy.get_param("~rtf"))
        mode = rospy.get_param("~mode")
        sc = load_scenario(name)
        if mode == "nominal":
            m, _ = self.run_scenario(name, laps, rtf)
            self.assert_lap_goals(m, laps, sc)
        elif mode == "camera_dark":
            dark = FaultSchedule(sc.faults, "camera").faults
            self.assertTrue(dark, f"{name} has no camera fault")
            m, _ = self.run_scenario(name, laps, rtf)
            self.assert_lap_goals(m, laps, sc)  # 2 s are bridged by the PoseFinder's road prediction
        elif mode == "lidar_stop":
            stop = FaultSchedule(sc.faults, "lidar").faults
            self.assertTrue(stop, f"{name} has no lidar fault")
            t_fault = stop[0].start
            m, out = self.run_scenario(name, laps, rtf, sim_timeout=t_fault + 25.0)
            self.assert_safe(m)
            t, xy, v = truth_track(out / "run.bag")
            before = (t > t_fault - 2.0) & (t <= t_fault)
            v0 = float(np.max(np.abs(v[before])))
            self.assertGreater(v0, 0.3, "the robot was not driving when the lidar stopped")
            at_fault = int(np.searchsorted(t, t_fault))
            travelled = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy[at_fault:], axis=0).T))])
            allowed = v0 * STALE_SCAN_REACTION + v0 ** 2 / (2 * DECEL_LIMIT) + 0.1
            self.assertLess(travelled[-1], allowed, f"drove {travelled[-1]:.2f} m after the lidar stopped")
            settled = t > t_fault + STALE_SCAN_REACTION + v0 / DECEL_LIMIT + 1.0
            self.assertGreater(int(settled.sum()), 100)
            self.assertLess(float(np.max(np.abs(v[settled]))), 0.02, "the robot kept moving without its lidar")
        else:
            self.fail(f"~mode: unknown mode {mode!r} (nominal|camera_dark|lidar_stop)")


if __name__ == "__main__":
    rostest.rosrun("carolo_eval", "closed_loop", ClosedLoopTest)
