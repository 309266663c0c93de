#!/usr/bin/env python3
"""The PoseFinder node sends goals at its rate on the right-lane centre GoalDist ahead, follows a
run-time GoalDist change, keeps predicting from odometry when the road stops, then cancels once,
and sends goals at its rate again as soon as the road returns."""
from __future__ import annotations

import math
import threading
import time
import unittest

import actionlib
import dynamic_reconfigure.client
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalID
from geometry_msgs.msg import Point, PoseStamped, TransformStamped
from move_base_msgs.msg import MoveBaseAction

from carolo_msgs.msg import Road, RoadLine

SPEED = 0.5   # m/s of the fake robot along odom x, on the right-lane centre (odom y = 0)
W = 0.9


def robot_x(t: float, t0: float) -> float:
    return SPEED * (t - t0)


def road_msg(stamp: rospy.Time, nan: bool = False) -> Road:
    msg = Road()
    msg.header.frame_id, msg.header.stamp = "base_footprint", stamp
    msg.found = True
    msg.laneWidthLeft = msg.laneWidthRight = W
    for name, y in (("lineLeft", 1.5 * W), ("lineMiddle", W / 2), ("lineRight", -W / 2)):
        line = RoadLine(valid=True, x_min=0.3, x_max=2.6, confidence=1.0, coefficients=[y])
        line.points = [Point(0.3 + 0.1 * k, y if not (nan and k == 3) else math.nan, 0.0) for k in range(24)]
        setattr(msg, name, line)
    return msg


class PoseFinderNodeTest(unittest.TestCase):
    def setUp(self) -> None:
        rospy.init_node("rt_posefinder_node")
        self.t0 = rospy.get_time()
        self.lock = threading.Lock()
        # goals as the node sends them (its ~goal topic: one message per goal sent) and as the fake
        # move_base executes them (a SimpleActionServer takes the newest of goals that come faster than
        # it preempts, so its list is no measure of the rate)
        self.goals: list[tuple[float, float, float, float, str]] = []
        self.executed: list[tuple[float, float]] = []
        self.cancels: list[float] = []
        self.publish_road = True
        self.tf = tf2_ros.TransformBroadcaster()
        self.road_pub = rospy.Publisher("roadDetection/road", Road, queue_size=2)
        rospy.Subscriber("move_base/cancel", GoalID, lambda _m: self.cancels.append(rospy.get_time()))
        rospy.Subscriber("posefinder/goal", PoseStamped, self.on_goal)
        self.server = actionlib.SimpleActionServer("move_base", MoveBaseAction, self.execute, auto_start=False)
        self.server.start()
        rospy.Timer(rospy.Duration(0.02), self.publish_tf)
        rospy.Timer(rospy.Duration(0.1), self.publish_roads)

    def on_goal(self, msg: PoseStamped) -> None:
        p = msg.pose
        with self.lock:
            self.goals.append((rospy.get_time(), p.position.x, p.position.y,
                               2 * math.atan2(p.orientation.z, p.orientation.w), msg.header.frame_id))

    def execute(self, goal) -> None:
        p = goal.target_pose.pose
        with self.lock:
            self.executed.append((p.position.x, p.position.y))
        while not self.server.is_preempt_requested() and not rospy.is_shutdown():
            time.sleep(0.01)
        self.server.set_preempted()

    def publish_tf(self, _e) -> None:
        if rospy.is_shutdown():
            return
        now = rospy.Time.now()
        t = TransformStamped()
        t.header.stamp, t.header.frame_id, t.child_frame_id = now, "odom", "base_footprint"
        t.transform.translation.x = robot_x(now.to_sec(), self.t0)
        t.transform.rotation.w = 1.0
        self.tf.sendTransform(t)

    def publish_roads(self, event) -> None:
        if self.publish_road:
            stamp = rospy.Time.now() - rospy.Duration(0.05)  # the camera image is older than the odometry
            self.road_pub.publish(road_msg(stamp, nan=event.current_real.to_nsec() % 3 == 0))

    def wait_goals(self, n: int, timeout: float) -> list:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            with self.lock:
                if len(self.goals) >= n:
                    return list(self.goals)
            time.sleep(0.05)
        self.fail(f"only {len(self.goals)} of {n} goals within {timeout} s")

    def check_ahead(self, goals: list, dist: float) -> None:
        for t, x, y, yaw, frame in goals:
            self.assertEqual(frame, "odom")
            self.assertTrue(all(math.isfinite(v) for v in (x, y, yaw)))
            self.assertAlmostEqual(x - robot_x(t, self.t0), dist, delta=0.15)
            self.assertAlmostEqual(y, 0.0, delta=0.02)
            self.assertAlmostEqual(yaw, 0.0, delta=0.02)

    def test_goals_prediction_and_cancel(self) -> None:
        goals = self.wait_goals(6, 30.0)
        self.check_ahead(goals[1:6], rospy.get_param("/posefinder/GoalDist"))
        gaps = [b[0] - a[0] for a, b in zip(goals[1:5], goals[2:6], strict=True)]
        period = 1.0 / rospy.get_param("/posefinder/rate")
        self.assertAlmostEqual(sum(gaps) / len(gaps), period, delta=0.2 * period)
        with self.lock:  # the goals reach move_base: each one executed is one the node sent (the newest
            sent = {(x, y) for _, x, y, _, _ in self.goals}  # may be executed before its ~goal message is in)
            self.assertGreaterEqual(len(self.executed), 2)
            self.assertTrue(all(g in sent for g in self.executed[:-1]))
        client = dynamic_reconfigure.client.Client("posefinder", timeout=10)
        client.update_configuration({"GoalDist": 2.5})
        n = len(self.goals)
        goals = self.wait_goals(n + 4, 10.0)
        self.check_ahead(goals[n + 1:n + 4], 2.5)
        # inside the .cfg's ranges but above GoalDist: rejected, the old values stay
        answer = client.update_configuration({"min_goal_dist": 3.0})
        self.assertEqual((answer["min_goal_dist"], answer["GoalDist"]), (1.0, 2.5))
        self.assertEqual(client.get_configuration(timeout=5)["min_goal_dist"], 1.0)
        # the road stops: predicted goals for prediction_timeout (1.5 s), then a cancel, then none
        self.publish_road = False
        t_stop = rospy.get_time()
        deadline = time.monotonic() + 10.0
        while not self.cancels and time.monotonic() < deadline:
            time.sleep(0.05)
        self.assertTrue(self.cancels, "no cancel after the road stopped")
        self.assertAlmostEqual(self.cancels[0] - t_stop, 1.5, delta=0.7)
        predicted = [g for g in self.goals if t_stop + 0.2 < g[0] <= self.cancels[0]]
        self.assertGreaterEqual(len(predicted), 1)
        self.check_ahead(predicted, 2.5)
        n = len(self.goals)
        time.sleep(1.5)  # no goal may come while there is no road (a bounded wait for absence)
        self.assertEqual(len(self.goals), n)
        self.assertEqual(len(self.cancels), 1, "the goal is cancelled once per detection loss")
        # the road returns: goals again at the rate, on the lane centre
        self.publish_road = True
        t_back = rospy.get_time()
        goals = self.wait_goals(n + 4, 10.0)
        resumed = goals[n:n + 4]
        self.assertLess(resumed[0][0] - t_back, 1.0)  # the next tick after the first road (one period + 0.1 s)
        self.check_ahead(resumed, 2.5)
        gaps = [b[0] - a[0] for a, b in zip(resumed[:-1], resumed[1:], strict=True)]
        self.assertAlmostEqual(sum(gaps) / len(gaps), period, delta=0.2 * period)  # the rate again
        self.assertEqual(len(self.cancels), 1, "no cancel while the road is seen")


if __name__ == "__main__":
    rostest.rosrun("posefinder", "posefinder_node", PoseFinderNodeTest)
