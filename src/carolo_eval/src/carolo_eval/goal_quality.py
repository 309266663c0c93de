"""Goal quality on a recorded bag (roadDetection/road, tf, ground_truth/odom): every road message
is fitted and a goal computed at once, judged against the true right-lane centre through the true
robot pose (odometry drift is not the PoseFinder's error)."""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
import rosbag
import rospy
import tf2_ros
from carolo_course.track import Scenario
from posefinder.core import Params, PoseFinder
from posefinder.geometry import Pose2D
from posefinder.node import pose_of, road_input


@dataclass
class GoalSample:
    t: float
    s_robot: float
    s_goal: float
    lane_error: float      # m, signed (+ left) offset of the goal from the right-lane centre
    ahead: float           # m from the robot
    method: str


def evaluate(bag_path: str, sc: Scenario, params: Params) -> list[GoalSample]:
    # a bag's messages are of generated classes, which tf2 accepts but warns about
    warnings.filterwarnings("ignore", message=".* should be of type", category=UserWarning)
    buffer = tf2_ros.Buffer(rospy.Duration(1e5), debug=False)
    roads, truth = [], []
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/tf", "/tf_static", "/roadDetection/road",
                                                       "/ground_truth/odom"]):
            if topic in ("/tf", "/tf_static"):
                for tr in msg.transforms:
                    if topic == "/tf_static":
                        buffer.set_transform_static(tr, "bag")
                    else:
                        buffer.set_transform(tr, "bag")
            elif topic == "/roadDetection/road":
                roads.append(msg)
            else:
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                truth.append((msg.header.stamp.to_sec(), p.x, p.y, 2 * math.atan2(q.z, q.w)))
    t = np.array(truth)
    yaw = np.unwrap(t[:, 3])
    finder = PoseFinder(params)
    out: list[GoalSample] = []
    tr = sc.track
    for msg in roads:
        stamp = msg.header.stamp
        try:
            fit = pose_of(buffer.lookup_transform("odom", "base_footprint", stamp))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
            continue
        ts = stamp.to_sec()
        if not t[0, 0] <= ts <= t[-1, 0]:
            continue
        finder.update_road(road_input(msg), fit, ts)
        goal = finder.goal(fit, ts)
        if goal is None:
            continue
        local = fit.to_local(np.array([[goal.x, goal.y]]))[0]
        true = Pose2D(float(np.interp(ts, t[:, 0], t[:, 1])), float(np.interp(ts, t[:, 0], t[:, 2])),
                      float(np.interp(ts, t[:, 0], yaw)))
        world = true.to_parent(local[None, :])[0]
        s_goal, off = tr.project(world[0], world[1])
        s_robot, _ = tr.project(true.x, true.y)
        out.append(GoalSample(ts, float(s_robot[0]), float(s_goal[0]), float(off[0]) - tr.lane_offset("right"),
                              float(np.hypot(*local)), goal.method))
    return out
