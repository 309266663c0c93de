#!/usr/bin/env python3
"""The navigator (move_base) when the lidar stops, against rt_navigator.py's kinematic robot.

The robot drives towards a goal 4.4 m ahead; once it is driving the scans stop and, at the same moment, a box
appears on the path just beyond the distance it needs to stop (the navigator cannot see it: driving on
along the stale costmap would hit it). That distance counts the robot accelerating on towards its top speed
until the outage is detected, then braking. Checks, against the navigator's own parameters:
- the stop is detected within expected_update_rate + one costmap update + one controller cycle;
- from then on cmd_vel decreases monotonically to zero, each step within acc_lim_x (and acc_lim_theta)
  per controller cycle and the whole braking within acc_lim_x in time measured by this node;
- the travel after the scans stopped is within that distance (blind_travel_bound); no contact;
- the robot stays stopped, and the goal active, for longer than controller_patience while blind;
- the warnings name the cause (move_base's message, the stale topic);
- when the scans come back the robot drives again, passes the box and reaches the goal.
"""
from __future__ import annotations

import math
import threading
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from rosgraph_msgs.msg import Log
from rt_navigator import ROBOT_RADIUS, World

GOAL = (4.4, 0.0)  # inside the 9 m rolling global costmap from the start
TRIGGER_X, TRIGGER_V = 0.5, 0.6  # stop the scans once past this x at at least this speed
TRIGGER_X_MAX = 1.2  # the box (placed by blind_travel_bound) must end well before the goal
BOX_MARGIN, BOX_DEPTH, BOX_HALF_WIDTH = 0.1, 0.2, 0.15  # box front: the stop bound + radius + margin ahead
STEP_MARGIN = 0.5  # per braking step, |dv| / dt <= acc_lim_x * (1 + margin) in receive times (cycle jitter)
BLIND_HOLD_EXTRA = 1.0  # s beyond controller_patience that the robot stays blind
OUTDATED = "Sensor data is out of date, we're not going to allow commanding of the base for safety"
STALE_TOPIC = "The scan_filtered observation buffer has not been updated for"


def blind_travel_bound(v0: float, detect: float, acc: float, v_max: float) -> float:
    """The most a robot at v0 travels from the last scan to standstill: accelerating at acc (up to v_max)
    until the outage is detected `detect` seconds later, then braking at acc."""
    t_acc = min(detect, max(0.0, (v_max - v0) / acc))
    v_detect = v0 + acc * t_acc
    return v0 * t_acc + 0.5 * acc * t_acc ** 2 + v_detect * (detect - t_acc) + v_detect ** 2 / (2.0 * acc)


class GatedPublisher:
    """Drops every message while closed (the lidar stopped)."""

    def __init__(self, publisher: rospy.Publisher) -> None:
        self.publisher = publisher
        self.open = True

    def publish(self, msg) -> None:
        if self.open:
            self.publisher.publish(msg)


class SensorTimeoutTest(unittest.TestCase):
    def setUp(self) -> None:
        self.logs: list[Log] = []
        self.log_lock = threading.Lock()
        rospy.Subscriber("/rosout", Log, self.on_log)

    def on_log(self, msg: Log) -> None:
        with self.log_lock:
            self.logs.append(msg)

    def wait_for(self, condition, timeout: float, what: str) -> None:
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not condition():
            self.assertFalse(rospy.is_shutdown())
            self.assertLess(rospy.Time.now(), deadline, f"timed out after {timeout} s waiting for {what}")
            rospy.sleep(0.02)

    def log_time(self, text: str, after: float) -> float | None:
        with self.log_lock:
            stamps = [m.header.stamp.to_sec() for m in self.logs if text in m.msg and m.header.stamp.to_sec() >= after]
        return min(stamps) if stamps else None

    def test_lidar_stops(self) -> None:
        acc_x = rospy.get_param("/move_base/TebLocalPlannerROS/acc_lim_x")
        acc_theta = rospy.get_param("/move_base/TebLocalPlannerROS/acc_lim_theta")
        # the TEB's top speed: its max_vel_x if set, else the robot config's drive limit (robot_drive)
        v_max = rospy.get_param("/move_base/TebLocalPlannerROS/max_vel_x",
                                rospy.get_param("/robot/drive/max_linear_velocity"))
        freq = rospy.get_param("/move_base/controller_frequency")
        patience = rospy.get_param("/move_base/controller_patience")
        rate = rospy.get_param("/move_base/local_costmap/obstacle_layer/scan/expected_update_rate")
        update_frequency = rospy.get_param("/move_base/local_costmap/update_frequency")
        self.assertGreater(rate, 0.0, "the test needs expected_update_rate > 0 on the scan source")
        # Worst case from the last scan to the first braking command, plus scheduling slack.
        detect_bound = rate + 1.0 / update_frequency + 1.0 / freq + 0.25

        world = World([])
        gate = GatedPublisher(world.scan_pub)
        world.scan_pub = gate
        client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60.0)), "move_base action server did not come up")
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "odom"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = GOAL
        goal.target_pose.pose.orientation.w = 1.0
        client.send_goal(goal)
        trail: list[tuple[float, float]] = []

        def sample(_event: rospy.timer.TimerEvent) -> None:
            with world.lock:
                trail.append((world.x, world.y))

        track = rospy.Timer(rospy.Duration(0.1), sample)

        def last_command() -> tuple[float, float, float]:
            with world.lock:
                return world.commands[-1] if world.commands else (0.0, 0.0, 0.0)

        def driving_fast() -> bool:
            with world.lock:
                return world.x >= TRIGGER_X and bool(world.commands) and world.commands[-1][1] >= TRIGGER_V

        self.wait_for(driving_fast, 30.0, f"the robot past x = {TRIGGER_X} m at >= {TRIGGER_V} m/s")
        # The lidar stops; an obstacle appears ahead that only the lidar could show.
        with world.lock:
            gate.open = False
            t_blind = rospy.get_time()
            x0, v0 = world.x, world.commands[-1][1]
            stop_bound = blind_travel_bound(v0, detect_bound, acc_x, v_max) + 0.02
            box_ahead = stop_bound + ROBOT_RADIUS + BOX_MARGIN
            world.boxes.append((x0 + box_ahead, -BOX_HALF_WIDTH, x0 + box_ahead + BOX_DEPTH, BOX_HALF_WIDTH))
        self.assertLessEqual(x0, TRIGGER_X_MAX, f"{TRIGGER_V} m/s only at x {x0:.2f}: the box would reach the goal")
        self.wait_for(lambda: last_command()[1:] == (0.0, 0.0), 10.0, "standstill after the scans stopped")
        with world.lock:
            t_stopped = rospy.get_time()
            x_stopped = world.x
            clearance_blind = world.min_clearance
        # Checked at once (a navigator driving on blind would already have finished the goal).
        self.assertGreater(clearance_blind, 0.0, f"the robot hit the box while blind (stopped at x {x_stopped:.2f}, "
                           f"scans stopped at x {x0:.2f}, box from x {x0 + box_ahead:.2f})")
        self.assertEqual(client.get_state(), GoalStatus.ACTIVE, "the goal ended while blind")
        # Blind for longer than controller_patience: the robot must stay stopped and the goal active.
        self.wait_for(lambda: rospy.get_time() > t_stopped + patience + BLIND_HOLD_EXTRA, patience + 5.0,
                      "the blind hold")
        state_blind = client.get_state()
        with world.lock:
            blind_commands = [c for c in world.commands if c[0] >= t_blind]
            x_blind_end = world.x
        gate.open = True
        t_resume = rospy.get_time()

        self.wait_for(lambda: last_command()[1:] != (0.0, 0.0), 10.0, "moving again after the scans came back")
        finished = client.wait_for_result(rospy.Duration(60.0))
        if finished:
            self.wait_for(lambda: last_command()[1:] == (0.0, 0.0), 5.0, "standstill at the goal")
        track.shutdown()
        with world.lock:
            x, y = world.x, world.y
            commands = list(world.commands)
            clearance = world.min_clearance
        box = world.boxes[0]
        passing = [p for p in trail if box[0] - 0.3 <= p[0] <= box[2] + 0.3]
        where = (f"robot at ({x:.2f}, {y:.2f}, yaw {world.theta:.2f}), blind at x {x0:.2f} at {v0:.2f} m/s, "
                 f"stopped at x {x_stopped:.2f}, "
                 f"box x {box[0]:.2f}..{box[2]:.2f}, clearance {clearance:.2f}, "
                 f"max |y| near the box {max((abs(p[1]) for p in passing), default=math.nan):.2f}")
        rospy.loginfo("sensor timeout run: %s", where)

        # Detection: move_base's transition warning (its stamp is the node's clock, the same wall clock).
        t_detect = self.log_time("sensor data out of date; braking", t_blind)
        self.assertIsNotNone(t_detect, "move_base did not report the sensor outage")
        latency = t_detect - t_blind
        self.assertLessEqual(latency, detect_bound, f"outage detected {latency:.2f} s after the last scan")
        self.assertGreaterEqual(latency, rate - 0.15, f"outage reported after {latency:.2f} s, before the rate")
        self.assertIsNotNone(self.log_time(OUTDATED, t_blind), f"no warning '{OUTDATED}'")
        self.assertIsNotNone(self.log_time(STALE_TOPIC, t_blind), f"no warning '{STALE_TOPIC} ...'")

        # Braking: from the last command before the detection to standstill.
        before = [c for c in blind_commands if c[0] < t_detect]
        braking = [c for c in blind_commands if t_detect <= c[0] <= t_stopped]
        self.assertTrue(before and braking, "no commands around the detection")
        phase = [before[-1], *braking]
        for (t_a, v_a, w_a), (t_b, v_b, w_b) in zip(phase, phase[1:], strict=False):
            self.assertLessEqual(v_b, v_a + 1e-9, f"speed rose while braking: {v_a:.3f} -> {v_b:.3f}")
            self.assertGreaterEqual(v_b, -1e-9, "braking reversed the robot")
            self.assertLessEqual(abs(v_b - v_a), acc_x / freq + 1e-6, "a braking step exceeded acc_lim_x")
            self.assertLessEqual(abs(w_b - w_a), acc_theta / freq + 1e-6, "a braking step exceeded acc_lim_theta")
            # In this node's time: the steps are per controller cycle, so allow the cycles' jitter.
            self.assertLessEqual(abs(v_b - v_a), acc_x * (t_b - t_a) * (1.0 + STEP_MARGIN) + 1e-6,
                                 f"braked {abs(v_b - v_a):.3f} m/s in {t_b - t_a:.3f} s")
        t_first, v_first = phase[0][0], phase[0][1]
        t_zero = next(c[0] for c in phase if c[1:] == (0.0, 0.0))
        decel = v_first / max(t_zero - t_first, 1e-6)
        self.assertLessEqual(decel, acc_x * 1.1, f"braked at {decel:.3f} m/s^2 (acc_lim_x {acc_x})")
        self.assertGreater(v_first, 0.3, "the robot was not driving when the outage was detected")
        self.assertLess(x0 + box_ahead + BOX_DEPTH, GOAL[0] - 0.5, "the box leaves no room before the goal")
        travel = x_stopped - x0
        self.assertLessEqual(travel, stop_bound, f"travelled {travel:.2f} m blind (bound {stop_bound:.2f} m)")
        rospy.loginfo("lidar stop at x %.2f, v %.2f: detected after %.2f s (bound %.2f), braked %.2f m/s^2 over "
                      "%.2f s, travel %.2f m (bound %.2f)", x0, v0, latency, detect_bound, decel, t_zero - t_first,
                      travel, stop_bound)

        # Blind hold: stopped, nothing commanded, goal still active.
        held = [c for c in blind_commands if c[0] > t_stopped]
        self.assertTrue(held, "no commands while blind (the navigator should keep commanding standstill)")
        self.assertTrue(all(c[1:] == (0.0, 0.0) for c in held), "the robot was commanded to move while blind")
        self.assertLess(abs(x_blind_end - x_stopped), 1e-6)
        self.assertEqual(state_blind, GoalStatus.ACTIVE, "the goal did not stay active during the outage")

        # Resumed: no contact, the goal reached around the box, every command within the limits.
        self.assertGreater(clearance, 0.0, f"the robot (radius {ROBOT_RADIUS}) touched the box; {where}")
        self.assertTrue(finished, f"no result within 60 s after the scans came back; {where}")
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, f"{client.get_goal_status_text()}; {where}")
        self.assertLess(math.hypot(GOAL[0] - x, GOAL[1] - y), 0.3, where)
        t_move = next(c[0] for c in commands if c[0] > t_resume and c[1:] != (0.0, 0.0))
        t_drive = next(c[0] for c in commands if c[0] > t_resume and c[1] > 0.1)
        rospy.loginfo("moving again %.2f s, faster than 0.1 m/s %.2f s after the scans came back", t_move - t_resume,
                      t_drive - t_resume)
        for (_, v_a, w_a), (_, v_b, w_b) in zip(commands, commands[1:], strict=False):
            self.assertLessEqual(abs(v_b - v_a), acc_x / freq + 1e-6, "a command jumped beyond acc_lim_x")
            self.assertLessEqual(abs(w_b - w_a), acc_theta / freq + 1e-6, "a command jumped beyond acc_lim_theta")


if __name__ == "__main__":
    rospy.init_node("rt_navigator_sensor_timeout")
    rostest.rosrun("carolo_navigation", "navigator_sensor_timeout", SensorTimeoutTest)
