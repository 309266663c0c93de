#!/usr/bin/env python3
"""scan_shadow_filter stops (exit code 2) on invalid parameters with a fatal message naming the parameter.

Each case is one node name: carolo_testing.bad_parameters sets its private parameters, runs
scan_shadow_filter under that name and checks the exit code and the message.
"""
from __future__ import annotations

import unittest

import rospy
import rostest
from carolo_testing.bad_parameters import check_cases

CASES: dict[str, tuple[dict[str, object], str]] = {
    "bad_min_angle": ({"min_angle": -5.0}, "parameter '/bad_min_angle/min_angle' = -5 is outside [0, 90]"),
    "bad_max_angle": ({"max_angle": 200.0}, "parameter '/bad_max_angle/max_angle' = 200 is outside [90, 180]"),
    "bad_neighbors": ({"neighbors": -1}, "parameter '/bad_neighbors/neighbors' = -1 is outside [0, 1000]"),
    "bad_window": ({"window": 5000}, "parameter '/bad_window/window' = 5000 is outside [0, 1000]"),
    "bad_type": ({"remove_shadow_start_point": "yes"},
                 "parameter '/bad_type/remove_shadow_start_point' has the wrong type"),
}


class TestBadParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_scan_shadow_filter_bad_params")

    def test_each_bad_parameter_is_named(self) -> None:
        check_cases(self, "carolo_filters", "scan_shadow_filter", CASES)


if __name__ == "__main__":
    rostest.rosrun("carolo_filters", "rt_scan_shadow_filter_bad_params", TestBadParams)
