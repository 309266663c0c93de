#!/usr/bin/env python3
"""The navigator in the simulator, two modes (the rostest's `~mode`), each its own test class.

lane (sim_navigation.test, LaneAndObstacleTest): the robot drives along the right lane and around a
right-lane obstacle. Goals come from ground truth (no road detection yet): every 0.5 s the right-lane
centre `goal_ahead` metres further along the course, sent in base_footprint (the navigator transforms
it into odom). Judged on ground truth: progress to `target_s`, no contact with any obstacle, the right
lane kept away from obstacles and regained after them, and a stop after the goal is cancelled.

unreachable (sim_unreachable_goal.test, UnreachableGoalTest): while driving, a goal beyond the rolling
window and default_tolerance must end aborted, with a stop within the braking distance.
"""
from __future__ import annotations

import math
import threading
import time
import unittest

import actionlib
import numpy as np
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from carolo_course.track import load_scenario
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

from carolo_msgs.msg import Contacts

ROBOT_WIDTH = 0.449
MARKING_RANGE = 4.0  # m of border markings ahead and behind, like a road detection would deliver
# Leaving the right lane is allowed from AVOID_BEFORE before an obstacle to AVOID_AFTER after it. Without
# road detection there is no lane cost (dynamic_cost_layer), so the robot merges back only as fast as
# goals on the lane centre `goal_ahead` ahead pull it (about exp(-d / goal_ahead)); the Carolo rule of
# 2 m needs the lane cost and is not judged here.
AVOID_BEFORE = 2.0
AVOID_AFTER = 3.5
# The lane is judged on straights only, and only where the goal `goal_ahead` ahead lies on the straight
# too: without the lane cost, goals on the lane centre ahead in a curve pull the plan and the TEB to the
# inside, already on the straight before it (up to 0.33 m at the entry of default's r = 5 m curve, over
# the 0.23 m limit in 7 runs of 12; 0.21-0.23 m at s = 9.9, 0.1 m before it, once over the limit in CI).
# Curves are judged with the lane cost, by the closed-loop tests (carolo_eval closed_loop_*.test).


class SimWorld:
    """What both modes share: ground truth, contacts, the road-border stand-in and goals from truth."""

    def __init__(self) -> None:
        self.scenario = load_scenario(rospy.get_param("~scenario", "obstacles_right"))
        self.track = self.scenario.track
        self.lock = threading.Lock()
        self.truth: Odometry | None = None
        self.contacts: list[str] = []
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_truth, queue_size=10)
        rospy.Subscriber("ground_truth/contacts", Contacts, self.on_contacts, queue_size=10)
        # Stand-in for road detection + markfreespace: the true road borders as NavPointData.
        self.markings_pub = rospy.Publisher("NavPointData", PointCloud2, queue_size=2)

    def on_truth(self, msg: Odometry) -> None:
        with self.lock:
            self.truth = msg

    def on_contacts(self, msg: Contacts) -> None:
        with self.lock:
            self.contacts += [f"{c.body}/{c.robot_link}" for c in msg.contacts]

    def publish_borders(self, truth: Odometry, s: float) -> None:
        p, q = truth.pose.pose.position, truth.pose.pose.orientation
        yaw = 2.0 * math.atan2(q.z, q.w)
        c, sn = math.cos(yaw), math.sin(yaw)
        ds = np.arange(-MARKING_RANGE, MARKING_RANGE, 0.05) + s
        points = []
        for offset in (self.track.lane_width, -self.track.lane_width):
            bx, by, _ = self.track.pose_at(ds, offset)
            dx, dy = bx - p.x, by - p.y
            points += [(float(c * a + sn * b), float(-sn * a + c * b), 0.0) for a, b in zip(dx, dy, strict=True)]
        header = Header(stamp=truth.header.stamp, frame_id="base_footprint")
        self.markings_pub.publish(point_cloud2.create_cloud_xyz32(header, points))

    def on_straight(self, s: float) -> bool:
        return float(self.track.curvature_at(s)[0]) == 0.0

    def near_obstacle(self, s: float) -> bool:
        return any(o.lane == "right" and o.s - AVOID_BEFORE <= s <= o.s + o.length + AVOID_AFTER
                   for o in self.scenario.obstacles)

    def goal_from_truth(self, truth: Odometry, ahead: float) -> tuple[MoveBaseGoal, float, float]:
        p, q = truth.pose.pose.position, truth.pose.pose.orientation
        yaw = 2.0 * math.atan2(q.z, q.w)
        s, off = self.track.project(p.x, p.y)
        gx, gy, gyaw = self.track.pose_at(float(s[0]) + ahead, self.track.lane_offset("right"))
        dx, dy = float(gx[0]) - p.x, float(gy[0]) - p.y
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "base_footprint"
        goal.target_pose.header.stamp = rospy.Time(0)
        goal.target_pose.pose.position.x = math.cos(yaw) * dx + math.sin(yaw) * dy
        goal.target_pose.pose.position.y = -math.sin(yaw) * dx + math.cos(yaw) * dy
        rel = float(gyaw[0]) - yaw
        goal.target_pose.pose.orientation.z = math.sin(rel / 2)
        goal.target_pose.pose.orientation.w = math.cos(rel / 2)
        return goal, float(s[0]), float(off[0])

    def latest_truth(self) -> Odometry | None:
        with self.lock:
            return self.truth

    def contact_names(self) -> list[str]:
        with self.lock:
            return sorted(set(self.contacts))


def connect_move_base(test: unittest.TestCase) -> actionlib.SimpleActionClient:
    client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
    test.assertTrue(client.wait_for_server(rospy.Duration(60.0)), "move_base action server did not come up")
    return client


class LaneAndObstacleTest(unittest.TestCase):
    """mode lane: the right lane kept, the obstacle passed without contact, a stop after the cancel."""

    def test_right_lane_and_obstacle(self) -> None:
        world = SimWorld()
        track = world.track
        target_s = rospy.get_param("~target_s", 10.0)
        ahead = rospy.get_param("~goal_ahead", 3.0)
        client = connect_move_base(self)
        lane_limit = (track.lane_width - ROBOT_WIDTH) / 2
        right = track.lane_offset("right")
        worst_lane, worst_at = 0.0, 0.0
        s0 = None
        progress = 0.0
        started = time.monotonic()
        trace: list[tuple[float, float]] = []
        deadline = time.monotonic() + 200.0
        while not rospy.is_shutdown():
            self.assertLess(time.monotonic(), deadline, f"target not reached: {progress:.2f} m of {target_s} m")
            truth = world.latest_truth()
            if truth is None:
                time.sleep(0.05)
                continue
            goal, s, off = world.goal_from_truth(truth, ahead)
            s0 = s if s0 is None else s0
            # Signed progress along the closed course (the start may sit just before the wrap point).
            length = track.length
            progress = (s - s0 + length / 2) % length - length / 2
            judged = world.on_straight(s) and world.on_straight(s + ahead) and not world.near_obstacle(s)
            if judged and abs(off - right) > worst_lane:
                worst_lane, worst_at = abs(off - right), s
            trace.append((s, off - right))
            if progress >= target_s:
                break
            world.publish_borders(truth, s)
            client.send_goal(goal)
            rospy.sleep(0.5)  # the goal rate (the PoseFinder's), not a wait for a condition
        client.cancel_all_goals()
        # After the cancel the navigator brakes to standstill.
        stop_deadline = time.monotonic() + 15.0
        speed = math.inf
        while time.monotonic() < stop_deadline:
            tw = world.latest_truth().twist.twist
            speed = math.hypot(tw.linear.x, tw.linear.y)
            if speed < 0.02:
                break
            time.sleep(0.1)
        contacts = world.contact_names()
        elapsed = time.monotonic() - started
        print(f"sim_navigation: {progress:.1f} m in {elapsed:.0f} s, worst right-lane offset error away from "
              f"obstacles {worst_lane:.3f} m at s = {worst_at:.1f}, contacts {contacts}, final speed {speed:.3f}",
              flush=True)
        print("trace (s, offset error):", " ".join(f"{a:.1f}:{b:+.2f}" for a, b in trace[::2]), flush=True)
        self.assertFalse(contacts, f"contact with obstacles: {contacts}")
        self.assertLess(worst_lane, lane_limit, "left the right lane away from obstacles: offset error "
                        f"{worst_lane:.3f} m at s = {worst_at:.1f}")
        self.assertLess(speed, 0.02, "the robot did not stop after the goal was cancelled")


class UnreachableGoalTest(unittest.TestCase):
    """mode unreachable: a goal the planner cannot reach (beyond the rolling window and default_tolerance)
    while driving: the navigator must brake at once within the acceleration limits and end with the goal
    aborted."""

    def test_unreachable_goal_ends_in_a_stop(self) -> None:
        world = SimWorld()
        client = connect_move_base(self)
        deadline = time.monotonic() + 120.0
        while True:
            self.assertLess(time.monotonic(), deadline, "the robot never got up to speed")
            truth = world.latest_truth()
            if truth is None:
                time.sleep(0.05)
                continue
            goal, s, _ = world.goal_from_truth(truth, 2.0)
            world.publish_borders(truth, s)
            speed = math.hypot(truth.twist.twist.linear.x, truth.twist.twist.linear.y)
            if speed > 0.3:
                break
            client.send_goal(goal)
            rospy.sleep(0.5)  # the goal rate, not a wait for a condition
        start = truth.pose.pose.position
        bad, _, _ = world.goal_from_truth(truth, 12.0)  # 12 m ahead: outside the 9 x 9 m window
        client.send_goal(bad)
        self.assertTrue(client.wait_for_result(rospy.Duration(60.0)), "no result for the unreachable goal")
        state = client.get_state()
        stop_deadline = time.monotonic() + 10.0
        while time.monotonic() < stop_deadline:
            now = world.latest_truth()
            tw, pos = now.twist.twist, now.pose.pose.position
            if math.hypot(tw.linear.x, tw.linear.y) < 0.02:
                break
            time.sleep(0.1)
        travelled = math.hypot(pos.x - start.x, pos.y - start.y)
        print(f"sim_unreachable: result {state} ({client.get_goal_status_text()}), {travelled:.2f} m after the goal, "
              f"speed at the goal {speed:.2f} m/s", flush=True)
        self.assertEqual(state, GoalStatus.ABORTED, client.get_goal_status_text())
        # Braking from `speed` at acc_lim_x 0.5 m/s^2 takes speed^2 / 1.0 m, plus one control cycle on the
        # old plan and the lag of odometry and wheels (0.3 m); driving on would cover metres.
        self.assertLess(travelled, speed * speed / 1.0 + 0.2 * speed + 0.3, "the robot drove on")
        self.assertLess(math.hypot(tw.linear.x, tw.linear.y), 0.02, "the robot did not stop")


MODES: dict[str, type[unittest.TestCase]] = {"lane": LaneAndObstacleTest, "unreachable": UnreachableGoalTest}

if __name__ == "__main__":
    rospy.init_node("rt_sim_navigation")
    mode = rospy.get_param("~mode", "lane")
    if mode not in MODES:
        raise SystemExit(f"rt_sim_navigation: ~mode must be one of {sorted(MODES)}, got {mode!r}")
    rostest.rosrun("carolo_navigation", f"sim_navigation_{mode}", MODES[mode])
