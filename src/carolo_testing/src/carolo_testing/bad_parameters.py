"""The bad-parameter check of the rostests: a node started with an invalid parameter stops at once
with exit code 2 (carolo_params.ros.exit_on_error, carolo_params/params.h) and a fatal message that
says "not starting" and names the parameter.

The node is run as a child process rather than by roslaunch: its exit code and output are then
observed directly, with no race against a /rosout subscription. One case is one node name: its
parameters live under that name, so the cases of one test do not disturb each other.
"""
from __future__ import annotations

import subprocess
import unittest
from collections.abc import Mapping

import rospy

START_UP_LIMIT = 30.0  # s; the node must have stopped well before this

# node name -> (parameters relative to the node's namespace, text its error must contain)
Cases = Mapping[str, tuple[Mapping[str, object], str]]


def check_stops(test: unittest.TestCase, package: str, node_type: str, node_name: str, needle: str) -> None:
    """Runs the node under `node_name` (its parameters already set) and checks that it stops."""
    command = ["rosrun", package, node_type, f"__name:={node_name}"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=START_UP_LIMIT, check=False)
    output = done.stdout + done.stderr
    test.assertEqual(done.returncode, 2, output)
    test.assertIn("not starting", output)
    test.assertIn(needle, output)


def check_cases(test: unittest.TestCase, package: str, node_type: str, cases: Cases) -> None:
    """Each case in a subTest: sets its parameters under /<node name>/, runs the node, checks it stops."""
    test.assertTrue(cases)
    for node_name, (params, needle) in cases.items():
        with test.subTest(node=node_name):
            for key, value in params.items():
                rospy.set_param(f"/{node_name}/{key}", value)
            check_stops(test, package, node_type, node_name, needle)
