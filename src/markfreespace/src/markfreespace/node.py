"""ROS glue of markfreespace: time synchronisation, transforms, topics, dynamic_reconfigure."""
from __future__ import annotations

import threading
from typing import Any

import numpy as np
import rospy
import tf2_ros
from carolo_params.ros import checked, run_node
from dynamic_reconfigure.server import Server
from sensor_msgs.msg import LaserScan, PointCloud, PointCloud2
from std_msgs.msg import Header

from carolo_msgs.msg import Road as RoadMsg
from markfreespace import core, params
from markfreespace.cfg import MarkFreeSpaceConfig
from markfreespace.ros_io import disc_cloud, road_from_msg, transform_matrix, xyz_cloud

WARN_PERIOD = 5.0
# s a stamp may lie ahead of the clock: tf has nothing newer than now, and a lookup about 2e9 s ahead
# (a stamp in 2096, issue 15's fuzz harness) killed the node inside tf2 (SIGSEGV)
MAX_STAMP_AHEAD = 10.0


class MarkFreeSpaceNode:
    """In: roadDetection/road, scan_filtered. Out: NavPointData, RoadPointCloud2, points.

    Each scan is paired with the latest road; the newer of the two is carried back to the older
    stamp through the fixed frame (odom), so all three outputs are in robot_frame at one time."""

    def __init__(self, settings: params.NodeSettings, cost_params: core.Params) -> None:
        self.robot_frame = settings.robot_frame
        self.fixed_frame = settings.fixed_frame
        self.max_road_age = settings.max_road_age
        self.transform_timeout = settings.transform_timeout
        self.sample_step = settings.sample_step
        self.params = cost_params
        self.lock = threading.Lock()
        self.road_msg: RoadMsg | None = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.nav_pub = rospy.Publisher("NavPointData", PointCloud2, queue_size=2)
        self.slam_pub = rospy.Publisher("RoadPointCloud2", PointCloud2, queue_size=2)
        self.points_pub = rospy.Publisher("points", PointCloud, queue_size=2)
        # a bad request (e.g. MinCost above MaxCost) is rejected and the old values stay
        self.reconfigure = Server(MarkFreeSpaceConfig, checked(self.validate_reconfigure, self.apply_params))
        self.road_sub = rospy.Subscriber("roadDetection/road", RoadMsg, self.on_road, queue_size=2)
        self.scan_sub = rospy.Subscriber("scan_filtered", LaserScan, self.on_scan, queue_size=2)

    def validate_reconfigure(self, config: dict[str, Any]) -> core.Params:
        return params.cost_params(config.get, MarkFreeSpaceConfig, self.sample_step)

    def apply_params(self, cost_params: core.Params) -> None:
        for warning in core.cost_warnings(cost_params):
            rospy.logwarn("markfreespace: %s", warning)
        with self.lock:
            self.params = cost_params

    def on_road(self, msg: RoadMsg) -> None:
        with self.lock:
            self.road_msg = msg

    def _lookup(self, source_frame: str, source_time: rospy.Time,
                target_time: rospy.Time) -> np.ndarray | None:
        ahead = max(source_time, target_time).to_sec() - rospy.get_time()
        if ahead > MAX_STAMP_AHEAD:
            rospy.logwarn_throttle(WARN_PERIOD, "markfreespace: stamp of '%s' is %.0f s ahead of the clock; "
                                   "scan skipped", source_frame, ahead)
            return None
        try:
            transform = self.tf_buffer.lookup_transform_full(
                self.robot_frame, target_time, source_frame, source_time, self.fixed_frame,
                rospy.Duration(self.transform_timeout))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
                tf2_ros.InvalidArgumentException) as error:  # the last: an empty frame_id
            rospy.logwarn_throttle(
                WARN_PERIOD, "markfreespace: no transform %s@%.3f -> %s@%.3f via %s: %s; scan skipped",
                source_frame, source_time.to_sec(), self.robot_frame, target_time.to_sec(), self.fixed_frame,
                error)
            return None
        return transform_matrix(transform)

    def _usable_road(self, road_msg: RoadMsg | None, scan_stamp: rospy.Time) -> tuple[core.Road | None, str]:
        if road_msg is None:
            return None, "no road received yet"
        age = abs((scan_stamp - road_msg.header.stamp).to_sec())
        if age > self.max_road_age:
            return None, f"road is {age:.2f} s away from the scan (max_road_age {self.max_road_age:g} s)"
        road, problems = core.sanitize_road(road_from_msg(road_msg))
        if problems:
            rospy.logwarn_throttle(WARN_PERIOD, "markfreespace: road at %.3f: %s",
                                   road_msg.header.stamp.to_sec(), "; ".join(problems))
        if not road.found:
            return None, "road not found"
        return road, ""

    def on_scan(self, scan: LaserScan) -> None:
        with self.lock:
            road_msg = self.road_msg
            params = self.params
        if not np.isfinite([scan.angle_min, scan.angle_increment]).all() or scan.angle_increment == 0.0:
            # a NaN angle_min made every point NaN (issue 15's fuzz harness)
            rospy.logwarn_throttle(WARN_PERIOD, "markfreespace: scan in '%s' has angle_min %s, angle_increment %s; "
                                   "skipped", scan.header.frame_id, scan.angle_min, scan.angle_increment)
            return
        lidar, invalid = core.scan_points(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                                          scan.range_max)
        if len(scan.ranges) > 0 and invalid == len(scan.ranges):
            rospy.logwarn_throttle(
                WARN_PERIOD, "markfreespace: scan at %.3f in '%s' has no valid beam "
                "(%d NaN/inf or out of range); using road points only",
                scan.header.stamp.to_sec(), scan.header.frame_id, invalid)
        road, why_not = self._usable_road(road_msg, scan.header.stamp)
        if road is None:
            rospy.logwarn_throttle(
                WARN_PERIOD, "markfreespace: %s; publishing RoadPointCloud2 with lidar points only", why_not)
        stamp = scan.header.stamp if road is None else min(scan.header.stamp, road_msg.header.stamp)
        to_robot = self._lookup(scan.header.frame_id, scan.header.stamp, stamp)
        if to_robot is None:
            return
        lidar_xyz = core.transform_points(lidar, to_robot)
        header = Header(stamp=stamp, frame_id=self.robot_frame)
        if road is None:
            self.slam_pub.publish(xyz_cloud(header, lidar_xyz))
            return
        road_to_robot = self._lookup(road_msg.header.frame_id, road_msg.header.stamp, stamp)
        if road_to_robot is None:
            return
        markings = core.transform_points(core.marking_points(road, params.sample_step), road_to_robot)
        slam_road = core.transform_points(core.slam_road_points(road, params.sample_step), road_to_robot)
        # The discs are built in the road's frame at its stamp: the lane lines are defined there.
        from_robot = np.linalg.inv(road_to_robot)
        obstacles_in_road = core.transform_points(lidar_xyz[:, :2], from_robot)[:, :2]
        discs = core.dynamic_discs(road, obstacles_in_road, params)
        discs.xy = core.transform_points(discs.xy, road_to_robot)[:, :2]
        self.nav_pub.publish(xyz_cloud(header, markings))
        self.slam_pub.publish(xyz_cloud(header, np.vstack([lidar_xyz, slam_road])))
        self.points_pub.publish(disc_cloud(header, discs))


def main() -> None:
    run_node("markfreespace", lambda get: params.startup(get, MarkFreeSpaceConfig),
             lambda startup: MarkFreeSpaceNode(*startup))
