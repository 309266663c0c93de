#!/usr/bin/env python3
"""slam_node end to end on a synthetic dashed straight: tf rate, pose, map, save service, bad clouds."""
from __future__ import annotations

import os
import tempfile
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from map_msgs.srv import SaveMap
from nav_msgs.msg import OccupancyGrid
from road_scene import road_points
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Header, String
from tf2_msgs.msg import TFMessage

TIMEOUT = 30.0
SPEED = 0.5  # m/s along x


def road_points_with_nan(robot_x: float) -> list[tuple[float, float, float]]:
    """The road ahead and one NaN point (slam_node must skip it)."""
    return road_points(robot_x) + [(float("nan"), 0.0, 0.0)]


class Driver:
    """Publishes odom -> base_footprint and a cloud at 10 Hz; every 10th cloud is malformed."""

    def __init__(self) -> None:
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.cloud_pub = rospy.Publisher("RoadPointCloud2", PointCloud2, queue_size=5)
        self.count = 0
        self.start = rospy.Time.now()
        self.timer = rospy.Timer(rospy.Duration(0.1), self.tick)

    def tick(self, _event: object) -> None:
        now = rospy.Time.now()
        x = SPEED * (now - self.start).to_sec()
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id = "odom"
        t.child_frame_id = "base_footprint"
        t.transform.translation.x = x
        t.transform.rotation.w = 1.0
        self.broadcaster.sendTransform(t)
        header = Header(stamp=now, frame_id="base_footprint")
        cloud = point_cloud2.create_cloud_xyz32(header, road_points_with_nan(x))
        if self.count % 10 == 5:
            cloud.data = cloud.data[:-5]  # size inconsistent with width * point_step
        elif self.count % 10 == 7:
            cloud = point_cloud2.create_cloud(header, [PointField("x", 0, PointField.FLOAT32, 1)], [(1.0,)])
        self.cloud_pub.publish(cloud)
        self.count += 1


class TestSlamNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_slam_node")
        cls.lock = threading.Lock()
        cls.map_to_odom_stamps: list[float] = []
        cls.poses: list[PoseWithCovarianceStamped] = []
        cls.map: OccupancyGrid | None = None
        rospy.Subscriber("tf", TFMessage, cls.on_tf, queue_size=50)
        rospy.Subscriber("slam/pose", PoseWithCovarianceStamped, cls.on_pose, queue_size=10)
        rospy.Subscriber("map", OccupancyGrid, cls.on_map, queue_size=1)
        cls.driver = Driver()

    @classmethod
    def on_tf(cls, msg: TFMessage) -> None:
        with cls.lock:
            for t in msg.transforms:
                if t.header.frame_id == "map" and t.child_frame_id == "odom":
                    cls.map_to_odom_stamps.append(time.monotonic())

    @classmethod
    def on_pose(cls, msg: PoseWithCovarianceStamped) -> None:
        with cls.lock:
            cls.poses.append(msg)

    @classmethod
    def on_map(cls, msg: OccupancyGrid) -> None:
        with cls.lock:
            cls.map = msg

    def wait_for(self, condition, what: str) -> None:
        deadline = time.monotonic() + TIMEOUT
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return
            time.sleep(0.05)
        self.fail(f"timed out waiting for {what}")

    def test_1_publishes_map_to_odom_at_20_hz(self) -> None:
        self.wait_for(lambda: len(self.map_to_odom_stamps) > 10, "map -> odom")
        with self.lock:
            start = len(self.map_to_odom_stamps)
        time.sleep(2.0)
        with self.lock:
            window = [s for s in self.map_to_odom_stamps[start:] if s > self.map_to_odom_stamps[-1] - 1.5]
        self.assertGreaterEqual(len(window) / 1.5, 20.0, "map -> odom below 20 Hz")

    def test_2_pose_follows_the_odometry_through_bad_clouds(self) -> None:
        self.wait_for(lambda: self.driver.count > 30 and len(self.poses) > 20, "slam/pose after bad clouds")
        with self.lock:
            last = self.poses[-1]
        self.assertEqual(last.header.frame_id, "map")
        odom_x = SPEED * (last.header.stamp - self.driver.start).to_sec()
        self.assertAlmostEqual(last.pose.pose.position.x, odom_x, delta=0.1)
        self.assertAlmostEqual(last.pose.pose.position.y, 0.0, delta=0.05)

    def test_3_map_and_save_service(self) -> None:
        self.wait_for(lambda: self.map is not None and self.map.info.width > 0, "the map")
        with self.lock:
            self.assertEqual(self.map.header.frame_id, "map")
            self.assertAlmostEqual(self.map.info.resolution, 0.025, places=5)
            self.assertGreater(sum(1 for v in self.map.data if v == 100), 50)
        rospy.wait_for_service("slam/save_map", TIMEOUT)
        base = os.path.join(tempfile.mkdtemp(), "course")
        rospy.ServiceProxy("slam/save_map", SaveMap)(String(data=base + ".yaml"))
        self.assertTrue(os.path.getsize(base + ".pgm") > 0)
        with open(base + ".yaml", encoding="utf-8") as yaml:
            text = yaml.read()
        for key in ("image: course.pgm", "resolution: 0.025", "origin: [", "negate: 0", "occupied_thresh",
                    "free_thresh"):
            self.assertIn(key, text)


if __name__ == "__main__":
    rostest.rosrun("carolo_slam", "slam_node", TestSlamNode)
