#!/usr/bin/env python3
"""Integration test: the thesis's odometry test in the simulator with the oracle driver.

Drives ~laps laps (ground truth) and asserts the goals of issue 5 with regression margins:
EKF with control final position error <= ~max_position_error_percent of the distance and final
yaw error <= ~max_yaw_error_deg; encoder yaw error >= ~min_yaw_improvement x the EKF's; on the
circle, the EKF's radius within ~radius_tolerance of ~expected_radius.
"""

from __future__ import annotations

import math
import sys
import unittest

import rospy
import rostest
from carolo_eval.odometry_recorder import OdometryRecorder, format_table

PKG = "carolo_localization"


class OdometryTest(unittest.TestCase):
    def test_odometry_against_ground_truth(self) -> None:
        from carolo_course.track import load_scenario

        rospy.init_node("rt_odometry")
        scenario = rospy.get_param("~scenario", "default")
        laps = float(rospy.get_param("~laps", 4.0))
        track = load_scenario(scenario).track
        recorder = OdometryRecorder(track)
        done = recorder.wait_for_laps(laps, float(rospy.get_param("~wall_timeout", 800.0)))
        self.assertEqual(recorder.missing_streams(), [], "no data on these topics")
        self.assertTrue(done, f"only {recorder.laps_driven:.2f} of {laps} laps driven in time")
        r = recorder.evaluate()
        table = format_table(r)
        rospy.loginfo("\n" + table)
        print(table, file=sys.stderr)
        ekf, enc = r["ekf_control"], r["encoder"]
        max_pct = float(rospy.get_param("~max_position_error_percent", 0.5))
        max_yaw = math.radians(float(rospy.get_param("~max_yaw_error_deg", 2.0)))
        factor = float(rospy.get_param("~min_yaw_improvement", 5.0))
        self.assertLessEqual(ekf.final_position_error_percent, max_pct, table)
        self.assertLessEqual(ekf.final_yaw_error, max_yaw, table)
        self.assertLessEqual(r["ekf_no_control"].final_yaw_error, max_yaw, table)
        self.assertGreaterEqual(enc.final_yaw_error, factor * max(ekf.final_yaw_error, 1e-6), table)
        expected_radius = float(rospy.get_param("~expected_radius", 0.0))
        if expected_radius > 0.0:
            tol = float(rospy.get_param("~radius_tolerance", 0.1))
            self.assertAlmostEqual(r["truth"].radius, expected_radius, delta=tol, msg=table)
            self.assertAlmostEqual(ekf.radius, expected_radius, delta=tol, msg=table)
            self.assertLess(abs(ekf.radius - expected_radius), abs(enc.radius - expected_radius), table)


if __name__ == "__main__":
    rostest.rosrun(PKG, "rt_odometry", OdometryTest)
