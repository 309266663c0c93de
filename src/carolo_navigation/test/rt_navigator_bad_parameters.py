#!/usr/bin/env python3
"""A bad navigator parameter stops move_base at start-up with an error naming it.

Each case sets one bad value below a node name of its own, starts the move_base binary under that
name and expects it to exit with the workspace's start-up status (2, carolo_params::startupFailure)
within the time limit, its error naming the parameter's full name and, for a number, the value and
the allowed range (README, "Parameters").
"""
from __future__ import annotations

import subprocess
import unittest

import rospy
import rostest
from roslib.packages import find_node

STARTUP_FAILURE = 2  # carolo_params::startupFailure's exit status
START_TIMEOUT = 30.0  # s; the parameters are read before any costmap or plugin starts

# (node name, parameter, value, texts the error must contain)
CASES: list[tuple[str, str, object, list[str]]] = [
    ("bad_controller_frequency", "controller_frequency", -1.0,
     ["'/bad_controller_frequency/controller_frequency'", "= -1", "[1, 100]"]),
    ("bad_planner_frequency", "planner_frequency", 250.0,
     ["'/bad_planner_frequency/planner_frequency'", "= 250", "[0, 100]"]),
    ("bad_planner_patience", "planner_patience", "soon",
     ["'/bad_planner_patience/planner_patience'", "wrong type"]),
    ("bad_acc_lim_x", "acc_lim_x", 0.0, ["'/bad_acc_lim_x/acc_lim_x'", "= 0", "[0.01, 100]"]),
    ("bad_planner_acc_lim_theta", "TebLocalPlannerROS/acc_lim_theta", -0.5,
     ["'/bad_planner_acc_lim_theta/TebLocalPlannerROS/acc_lim_theta'", "= -0.5", "[0.01, 100]"]),
    ("bad_recovery_type", "recovery_behaviors", [{"name": "spin", "type": "rotate_recovery/RotateRecovery"}],
     ["'/bad_recovery_type/recovery_behaviors[0]'", "unknown type 'rotate_recovery/RotateRecovery'"]),
    ("bad_recovery_entry", "recovery_behaviors", [{"name": "clear_costmaps"}],
     ["'/bad_recovery_entry/recovery_behaviors[0]'", "needs a string name and a string type"]),
]


class BadParameterTest(unittest.TestCase):
    def test_each_bad_parameter_stops_the_node_naming_it(self) -> None:
        binaries = find_node("carolo_navigation", "move_base")
        self.assertTrue(binaries, "move_base binary not found")
        problems = []
        for node, name, value, expected in CASES:
            rospy.set_param(f"/{node}/{name}", value)
            run = subprocess.run([binaries[0], f"__name:={node}"], capture_output=True, text=True,
                                 timeout=START_TIMEOUT, check=False)
            output = run.stdout + run.stderr
            fatal = [line for line in output.splitlines() if "FATAL" in line]
            print(f"{name} = {value!r}: exit status {run.returncode}, {fatal}", flush=True)
            if run.returncode != STARTUP_FAILURE:
                problems.append(f"{name} = {value!r}: exit status {run.returncode}")
            missing = [text for text in expected if text not in output]
            problems += [f"{name} = {value!r}: the error does not say {text!r}" for text in missing]
        self.assertEqual(problems, [])

    def test_default_parameters_pass_the_check(self) -> None:
        # The control case: with every parameter unset (the documented defaults) the node gets past the
        # check and advertises its topics (it then waits for its costmaps' transforms), so the exits
        # above come from the bad values alone.
        binaries = find_node("carolo_navigation", "move_base")
        self.assertTrue(binaries, "move_base binary not found")
        proc = subprocess.Popen([binaries[0], "__name:=defaults_only"], stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL)
        try:
            deadline = rospy.Time.now() + rospy.Duration(START_TIMEOUT)
            while "/defaults_only/goal" not in {topic for topic, _ in rospy.get_published_topics()}:
                self.assertIsNone(proc.poll(), "move_base exited with the default parameters")
                self.assertLess(rospy.Time.now(), deadline, "move_base never advertised its topics")
                rospy.sleep(0.1)
        finally:
            proc.terminate()
            try:
                proc.wait(timeout=10.0)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()


if __name__ == "__main__":
    rospy.init_node("rt_navigator_bad_parameters")
    rostest.rosrun("carolo_navigation", "navigator_bad_parameters", BadParameterTest)
