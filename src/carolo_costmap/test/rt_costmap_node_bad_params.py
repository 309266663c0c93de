#!/usr/bin/env python3
"""costmap_node stops (exit code 2) on invalid parameters with a fatal message naming the parameter.

Each case is one node name: carolo_testing.bad_parameters sets its parameters (the costmap's, and
those under ".." one level above the costmap), runs costmap_node under that name and checks the exit
code and the message. The cases are CASES below, or the private parameter ~cases ({node: {params:
{...}, error: "..."}}) when the .test file sets one, so that packages with layer plugins
(dynamic_cost_layer) check theirs with this script.
"""
from __future__ import annotations

import unittest

import rospy
import rostest
from carolo_testing.bad_parameters import check_cases

SCAN_LAYER = [{"name": "obstacle_layer", "type": "carolo_costmap::ObstacleLayer"}]
CASES: dict[str, tuple[dict, str]] = {
    "bad_range": (
        {"plugins": SCAN_LAYER,
         "obstacle_layer": {"observation_sources": "scan",
                            "scan": {"data_type": "LaserScan", "obstacle_range": -1.0}}},
        "parameter '/bad_range/costmap/obstacle_layer/scan/obstacle_range' = -1 is outside",
    ),
    "bad_data_type": (
        {"plugins": SCAN_LAYER,
         "obstacle_layer": {"observation_sources": "scan", "scan": {"data_type": "Laser"}}},
        "parameter '/bad_data_type/costmap/obstacle_layer/scan/data_type' = 'Laser' is not one of",
    ),
    "bad_footprint": (
        {"footprint": "[[0.1, 0.1], [0.1, -0.1]]"},
        "parameter '/bad_footprint/costmap/footprint': a footprint needs at least 3 points, got 2",
    ),
    "bad_footprint_point": (
        {"footprint": [[0.1, 0.1], [0.1, "x"], [-0.1, 0.0]]},
        "parameter '/bad_footprint_point/costmap/footprint': point 1: y is not a number",
    ),
    "bad_resolution": (
        {"resolution": 0.0},
        "parameter '/bad_resolution/costmap/resolution' = 0 is outside",
    ),
    "bad_type": (
        {"rolling_window": "yes"},
        "parameter '/bad_type/costmap/rolling_window' has the wrong type",
    ),
    "bad_plugins": (
        {"plugins": [{"name": "mystery"}]},
        "parameter '/bad_plugins/costmap/plugins': entry 0 needs a string 'type'",
    ),
    # searchParam: a robot_radius one level up (the node's private namespace) is found and checked
    "bad_parent_radius": (
        {"plugins": [], "..": {"robot_radius": -1.0}},
        "parameter '/bad_parent_radius/robot_radius' = -1 is outside [0, 100]",
    ),
    "unknown_plugin": (
        {"plugins": [{"name": "mystery", "type": "carolo_costmap::NoSuchLayer"}]},
        "carolo_costmap::NoSuchLayer",
    ),
}


def node_params(params: dict) -> dict[str, object]:
    """A case's parameters relative to the node's namespace: the costmap's under "costmap", those
    under ".." (the node's private namespace, one level above the costmap) as they are."""
    costmap = {key: value for key, value in params.items() if key != ".."}
    return {"costmap": costmap, **params.get("..", {})}


class TestBadParams(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_costmap_node_bad_params")

    def test_each_bad_parameter_is_named(self) -> None:
        given = rospy.get_param("~cases", None)
        cases = CASES if given is None else {name: (case["params"], case["error"]) for name, case in given.items()}
        check_cases(self, "carolo_costmap", "costmap_node",
                    {name: (node_params(params), needle) for name, (params, needle) in cases.items()})


if __name__ == "__main__":
    rostest.rosrun("carolo_costmap", "rt_costmap_node_bad_params", TestBadParams)
