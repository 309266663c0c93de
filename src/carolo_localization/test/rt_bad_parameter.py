#!/usr/bin/env python3
"""rostest: a node (~package, ~type) started with a bad parameter (set by the .test under
~node_name) stops at once with exit code 2 (carolo_params.ros.exit_on_error) and a fatal message
naming the parameter (~needle).

The node is run here as a child process rather than by roslaunch: its exit code and stderr are
then observed directly, with no race against a /rosout subscription."""
from __future__ import annotations

import subprocess
import unittest

import rospy
import rostest

START_UP_LIMIT = 30.0  # s; the node must have stopped well before this


class BadParameterTest(unittest.TestCase):
    def test_node_stops_naming_the_parameter(self) -> None:
        rospy.init_node("rt_bad_parameter")
        node_name = rospy.get_param("~node_name")
        needle = rospy.get_param("~needle")
        package, node_type = rospy.get_param("~package"), rospy.get_param("~type")
        command = ["rosrun", package, node_type, f"__name:={node_name}"]
        done = subprocess.run(command, capture_output=True, text=True, timeout=START_UP_LIMIT, check=False)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn(needle, done.stderr)
        self.assertIn("not starting", done.stderr)


if __name__ == "__main__":
    rostest.rosrun("carolo_localization", "rt_bad_parameter", BadParameterTest)
