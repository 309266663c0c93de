#!/usr/bin/env python3
"""costmap_node with the dynamic layer stops (exit code 1) on an invalid layer parameter, naming it.

The test node sets each node's costmap parameters, runs costmap_node under that name and reads its
output.
"""
from __future__ import annotations

import subprocess
import unittest

import rospy
import rostest

TIMEOUT = 30.0
LAYER = [{"name": "dynamic_layer", "type": "dynamic_cost_layer::DynamicCostLayer"}]
CASES: dict[str, tuple[dict[str, object], str]] = {
    "bad_tolerance": ({"transform_tolerance": 11.0},
                      "parameter '/bad_tolerance/costmap/dynamic_layer/transform_tolerance' = 11 is outside [0, 10]"),
    "empty_topic": ({"point_topic": ""}, "parameter '/empty_topic/costmap/dynamic_layer/point_topic' is empty"),
    "bad_enabled": ({"enabled": "yes"}, "parameter '/bad_enabled/costmap/dynamic_layer/enabled' has the wrong type"),
}


class TestBadParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_dynamic_layer_bad_params")

    def test_each_bad_parameter_is_named(self) -> None:
        for name, (layer_params, needle) in CASES.items():
            with self.subTest(node=name):
                rospy.set_param(f"/{name}/costmap", {"plugins": LAYER, "robot_radius": 0.1,
                                                     "dynamic_layer": layer_params})
                proc = subprocess.run(["rosrun", "carolo_costmap", "costmap_node", f"__name:={name}"],
                                      capture_output=True, text=True, timeout=TIMEOUT)
                output = proc.stdout + proc.stderr
                self.assertEqual(proc.returncode, 1, output)
                self.assertIn("cannot start", output)
                self.assertIn(needle, output)


if __name__ == "__main__":
    rostest.rosrun("dynamic_cost_layer", "rt_dynamic_layer_bad_params", TestBadParams)
