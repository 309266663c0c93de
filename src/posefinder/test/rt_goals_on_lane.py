#!/usr/bin/env python3
"""Goals from real detections against the ground truth: on the right-lane centre, GoalDist ahead."""
from __future__ import annotations

import math
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from carolo_course.track import load_scenario
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from std_msgs.msg import String

SIM_SECONDS = 40.0      # the long straight, the wide curve and the start of the hairpin at 0.7 m/s
LANE_TOLERANCE = 0.3    # m from the right-lane centre: the goal is inside the right lane
SHARE = 0.95            # of the goals within the tolerance
MEDIAN_ERROR = 0.05     # m


class GoalsOnLaneTest(unittest.TestCase):
    def test_goals_on_the_right_lane(self) -> None:
        rospy.init_node("rt_goals_on_lane")
        sc = load_scenario(rospy.get_param("~scenario"))
        tr = sc.track
        lock = threading.Lock()
        goals: list[tuple[float, float, float, str]] = []   # stamp, x, y in the robot frame, method
        methods: dict[str, int] = {}
        truth: list[tuple[float, float, float, float]] = []
        tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        tf2_ros.TransformListener(tf_buffer)
        last_method = ["none"]

        def on_goal(msg: PoseStamped) -> None:
            # judged relative to the robot: odometry drift is not the PoseFinder's error
            try:
                tf = tf_buffer.lookup_transform("base_footprint", "odom", msg.header.stamp, rospy.Duration(0.5))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                return
            q = tf.transform.rotation
            yaw = 2 * math.atan2(q.z, q.w)
            c, s = math.cos(yaw), math.sin(yaw)
            gx, gy = msg.pose.position.x, msg.pose.position.y
            lx = tf.transform.translation.x + c * gx - s * gy
            ly = tf.transform.translation.y + s * gx + c * gy
            with lock:
                goals.append((msg.header.stamp.to_sec(), lx, ly, last_method[0]))

        def on_method(msg: String) -> None:
            with lock:
                methods[msg.data] = methods.get(msg.data, 0) + 1
                last_method[0] = msg.data

        def on_truth(msg: Odometry) -> None:
            p, q = msg.pose.pose.position, msg.pose.pose.orientation
            with lock:
                truth.append((msg.header.stamp.to_sec(), p.x, p.y, 2 * math.atan2(q.z, q.w)))

        rospy.Subscriber("posefinder/goal", PoseStamped, on_goal, queue_size=50)
        rospy.Subscriber("posefinder/method", String, on_method, queue_size=50)
        rospy.Subscriber("ground_truth/odom", Odometry, on_truth, queue_size=200)
        deadline = time.monotonic() + 240.0
        while rospy.get_time() < SIM_SECONDS:
            self.assertLess(time.monotonic(), deadline, f"sim time {rospy.get_time():.1f} s only")
            time.sleep(0.2)
        with lock:
            g = np.array([row[:3] for row in goals])
            used = [row[3] for row in goals]
            t = np.array(truth)
        self.assertGreater(len(g), SIM_SECONDS)  # 2 Hz once the road is seen
        # the true robot pose at each goal's stamp carries the goal into the world frame
        rx = np.interp(g[:, 0], t[:, 0], t[:, 1])
        ry = np.interp(g[:, 0], t[:, 0], t[:, 2])
        ryaw = np.interp(g[:, 0], t[:, 0], np.unwrap(t[:, 3]))
        wx = rx + np.cos(ryaw) * g[:, 1] - np.sin(ryaw) * g[:, 2]
        wy = ry + np.sin(ryaw) * g[:, 1] + np.cos(ryaw) * g[:, 2]
        s_goal, off = tr.project(wx, wy)
        lane_err = np.abs(off - tr.lane_offset("right"))
        share = float(np.mean(lane_err < LANE_TOLERANCE))
        ahead = np.hypot(g[:, 1], g[:, 2])
        per_method = {m: f"{np.median(lane_err[[u == m for u in used]]):.3f}" for m in set(used)}
        worst = np.argsort(lane_err)[-5:]
        summary = (f"{len(g)} goals, methods {methods}, within {LANE_TOLERANCE} m: {share:.1%}, lane error median "
                   f"{np.median(lane_err):.3f} max {lane_err.max():.3f} m (median by method {per_method}), "
                   f"ahead median {np.median(ahead):.2f} m; worst at s = {np.round(s_goal[worst], 1)} "
                   f"({[used[i] for i in worst]})")
        print(summary)
        self.assertGreaterEqual(share, SHARE, summary)
        self.assertLess(np.median(lane_err), MEDIAN_ERROR, summary)
        self.assertTrue(np.all(np.isfinite(g)))
        self.assertGreater(np.median(ahead), 2.5, summary)  # the view (2.6 m) plus max_extrapolation
        self.assertLess(np.max(ahead), 4.3, summary)


if __name__ == "__main__":
    rostest.rosrun("posefinder", "goals_on_lane", GoalsOnLaneTest)
