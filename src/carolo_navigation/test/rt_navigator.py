#!/usr/bin/env python3
"""The navigator (move_base) against a kinematic robot and a synthetic laser, without the simulator.

The test node is the world: it integrates cmd_vel as an ideal unicycle, publishes odom ->
base_footprint, odom and a LaserScan ray-cast against boxes (the scenario parameter picks them), and
sends one MoveBase goal. Checks: the goal result, no contact with any box (robot radius), commands
within the acceleration limits, and standstill at the end.
"""
from __future__ import annotations

import math
import threading
import unittest
from pathlib import Path

import actionlib
import rospkg
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from carolo_course.config import load_robot_config
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionResult, MoveBaseGoal
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

# the robot's radius from its config file (the single source of the robot's numbers)
ROBOT_RADIUS = load_robot_config(Path(rospkg.RosPack().get_path("carolo_description")) / "config"
                                 / "arlobot.yaml").geometry.base_radius
BEAMS = 360
RANGE_MAX = 4.0
RATE = 50.0

# (x0, y0, x1, y1) boxes in odom, and the goal, per scenario.
SCENARIOS = {
    "free": {"boxes": [], "goal": (3.0, 0.0), "result": GoalStatus.SUCCEEDED},
    # Sent as a rviz click on move_base_simple/goal (the result is read from move_base/result).
    "obstacle": {"boxes": [(1.8, -0.15, 2.1, 0.15)], "goal": (4.0, 0.0), "result": GoalStatus.SUCCEEDED,
                 "simple": True},
    # The robot walled in (within laser range): no plan exists, the navigator must end in a stop.
    "blocked": {"boxes": [(1.2, -1.3, 1.3, 1.3), (-1.3, -1.3, -1.2, 1.3), (-1.3, 1.2, 1.3, 1.3),
                          (-1.3, -1.3, 1.3, -1.2)],
                "goal": (3.5, 0.0), "result": GoalStatus.ABORTED, "text": "valid plan"},
}


def ray_box(ox: float, oy: float, dx: float, dy: float, box: tuple[float, float, float, float]) -> float:
    """Distance along the ray to the box (slab method), inf if missed."""
    t_near, t_far = -math.inf, math.inf
    for o, d, lo, hi in ((ox, dx, box[0], box[2]), (oy, dy, box[1], box[3])):
        if abs(d) < 1e-12:
            if o < lo or o > hi:
                return math.inf
            continue
        t1, t2 = (lo - o) / d, (hi - o) / d
        t_near, t_far = max(t_near, min(t1, t2)), min(t_far, max(t1, t2))
    if t_near > t_far or t_far < 0:
        return math.inf
    return max(t_near, 0.0)


def box_distance(x: float, y: float, box: tuple[float, float, float, float]) -> float:
    dx = max(box[0] - x, 0.0, x - box[2])
    dy = max(box[1] - y, 0.0, y - box[3])
    return math.hypot(dx, dy)


class World:
    def __init__(self, boxes: list[tuple[float, float, float, float]]) -> None:
        self.boxes = boxes
        self.lock = threading.Lock()
        self.x = self.y = self.theta = 0.0
        self.cmd = Twist()
        self.commands: list[tuple[float, float, float]] = []
        self.min_clearance = math.inf
        self.tf = tf2_ros.TransformBroadcaster()
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=5)
        self.scan_pub = rospy.Publisher("scan_filtered", LaserScan, queue_size=2)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        self.ticks = 0
        self.timer = rospy.Timer(rospy.Duration(1.0 / RATE), self.step)

    def on_cmd(self, msg: Twist) -> None:
        with self.lock:
            self.cmd = msg
            self.commands.append((rospy.get_time(), msg.linear.x, msg.angular.z))

    def step(self, _event: rospy.timer.TimerEvent) -> None:
        dt = 1.0 / RATE
        with self.lock:
            v, w = self.cmd.linear.x, self.cmd.angular.z
            self.x += v * dt * math.cos(self.theta + 0.5 * w * dt)
            self.y += v * dt * math.sin(self.theta + 0.5 * w * dt)
            self.theta = math.atan2(math.sin(self.theta + w * dt), math.cos(self.theta + w * dt))
            x, y, th = self.x, self.y, self.theta
            for box in self.boxes:
                self.min_clearance = min(self.min_clearance, box_distance(x, y, box) - ROBOT_RADIUS)
        now = rospy.Time.now()
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id = "odom"
        t.child_frame_id = "base_footprint"
        t.transform.translation.x, t.transform.translation.y = x, y
        t.transform.rotation.z, t.transform.rotation.w = math.sin(th / 2), math.cos(th / 2)
        self.tf.sendTransform(t)
        odom = Odometry()
        odom.header = t.header
        odom.child_frame_id = "base_footprint"
        odom.pose.pose.position.x, odom.pose.pose.position.y = x, y
        odom.pose.pose.orientation = t.transform.rotation
        odom.twist.twist.linear.x, odom.twist.twist.angular.z = v, w
        self.odom_pub.publish(odom)
        self.ticks += 1
        if self.ticks % 5 == 0:
            self.scan_pub.publish(self.scan(x, y, th, now))

    def scan(self, x: float, y: float, th: float, stamp: rospy.Time) -> LaserScan:
        msg = LaserScan()
        msg.header.stamp = stamp
        msg.header.frame_id = "base_footprint"
        msg.angle_min = -math.pi
        msg.angle_increment = 2 * math.pi / BEAMS
        msg.angle_max = msg.angle_min + (BEAMS - 1) * msg.angle_increment
        msg.range_min, msg.range_max = 0.05, RANGE_MAX
        ranges = []
        for i in range(BEAMS):
            a = th + msg.angle_min + i * msg.angle_increment
            r = min((ray_box(x, y, math.cos(a), math.sin(a), b) for b in self.boxes), default=math.inf)
            ranges.append(r if r <= RANGE_MAX else math.inf)
        msg.ranges = ranges
        return msg


class NavigatorTest(unittest.TestCase):
    def test_goal(self) -> None:
        scenario_name = rospy.get_param("~scenario")
        scenario = SCENARIOS[scenario_name]
        world = World(scenario["boxes"])
        client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60.0)), "move_base action server did not come up")
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "odom"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = scenario["goal"]
        goal.target_pose.pose.orientation.w = 1.0
        if scenario.get("simple"):
            results: list[MoveBaseActionResult] = []
            rospy.Subscriber("move_base/result", MoveBaseActionResult, results.append)
            pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
            pub.publish(goal.target_pose)
            deadline = rospy.Time.now() + rospy.Duration(90.0)
            while not results and rospy.Time.now() < deadline and not rospy.is_shutdown():
                rospy.sleep(0.1)
            self.assertTrue(results, f"{scenario_name}: no result on move_base/result within 90 s")
            state, status_text = results[0].status.status, results[0].status.text
        else:
            client.send_goal(goal)
            finished = client.wait_for_result(rospy.Duration(90.0))
            self.assertTrue(finished, f"{scenario_name}: no result within 90 s")
            state, status_text = client.get_state(), client.get_goal_status_text()
        # Standstill at the end: wait for the robot's last command to be zero.
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while rospy.Time.now() < deadline and not rospy.is_shutdown():
            with world.lock:
                last = world.commands[-1] if world.commands else (0.0, 0.0, 0.0)
            if last[1] == 0.0 and last[2] == 0.0:
                break
            rospy.sleep(0.05)
        with world.lock:
            x, y = world.x, world.y
            commands = list(world.commands)
            clearance = world.min_clearance
        where = f"robot at ({x:.2f}, {y:.2f})"
        self.assertEqual(state, scenario["result"],
                         f"{scenario_name}: result {state} ({status_text}), {where}")
        if "text" in scenario:
            self.assertIn(scenario["text"], status_text)
        if scenario["result"] == GoalStatus.SUCCEEDED:
            gx, gy = scenario["goal"]
            self.assertLess(math.hypot(gx - x, gy - y), 0.2 + 0.1, f"robot at ({x:.2f}, {y:.2f})")
        if scenario["boxes"]:
            self.assertGreater(clearance, 0.0, f"{scenario_name}: the robot touched an obstacle")
        self.assertTrue(commands, "no cmd_vel published")
        self.assertEqual(commands[-1][1:], (0.0, 0.0), "the last command is not a standstill")
        acc_x = rospy.get_param("/move_base/TebLocalPlannerROS/acc_lim_x")
        freq = rospy.get_param("/move_base/controller_frequency")
        for (_, v0, _), (_, v1, _) in zip(commands, commands[1:], strict=False):
            self.assertLessEqual(abs(v1 - v0), acc_x / freq + 1e-6, "a command jumped beyond acc_lim_x")


if __name__ == "__main__":
    rospy.init_node("rt_navigator")
    rostest.rosrun("carolo_navigation", "navigator", NavigatorTest)
