#!/usr/bin/env python3
"""rostest: the node started with a bad parameter (set by the .test under ~node_name) stops at once
with exit code 2 (carolo_params.ros.exit_on_error) and a fatal message naming the parameter.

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
        command = ["rosrun", "markfreespace", "markfreespace", f"__name:={node_name}"]
        done = subprocess.run(command, capture_output=True, text=True, timeout=START_UP_LIMIT, check=False)
        self.assertEqual(done.returncode, 2, done.stderr)
        self.assertIn(needle, done.stderr)
        self.assertIn("not starting", done.stderr)


if __name__ == "__main__":
    rostest.rosrun("markfreespace", "rt_bad_parameter", BadParameterTest)
