#!/usr/bin/env python3
"""rostest: markfreespace's time synchronisation with a moving robot.

odom -> base_footprint moves at SPEED along x. Road and scan are stamped DT apart; the outputs
must carry the newer one back to the older stamp: a point seen at time t_new appears shifted by
SPEED * (t_new - t_old) in base_footprint at t_old."""
from __future__ import annotations

import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped
from rt_markfreespace import BOX_X, LIDAR_X, LIDAR_Z, X_MAX, X_MIN, box_ranges, road_msg, scan_msg, xyz
from sensor_msgs.msg import LaserScan, PointCloud2

from carolo_msgs.msg import Road

SPEED = 1.0  # [m/s]
DT = 0.15  # [s] between the two stamps


class SyncTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_markfreespace_sync", anonymous=True)
        cls.start = rospy.Time.now()
        static = TransformStamped()
        static.header.stamp = cls.start
        static.header.frame_id, static.child_frame_id = "base_footprint", "hokuyo_link"
        static.transform.translation.x, static.transform.translation.z = LIDAR_X, LIDAR_Z
        static.transform.rotation.w = 1.0
        cls.static = tf2_ros.StaticTransformBroadcaster()
        cls.static.sendTransform(static)
        cls.moving = tf2_ros.TransformBroadcaster()
        cls.stop = threading.Event()
        threading.Thread(target=cls.drive, daemon=True).start()
        cls.road_pub = rospy.Publisher("roadDetection/road", Road, queue_size=2)
        cls.scan_pub = rospy.Publisher("scan_filtered", LaserScan, queue_size=2)
        cls.lock = threading.Lock()
        cls.nav: list[PointCloud2] = []
        cls.slam: list[PointCloud2] = []
        rospy.Subscriber("NavPointData", PointCloud2, lambda m: cls.store(cls.nav, m))
        rospy.Subscriber("RoadPointCloud2", PointCloud2, lambda m: cls.store(cls.slam, m))

    @classmethod
    def tearDownClass(cls) -> None:
        cls.stop.set()

    @classmethod
    def store(cls, into: list, msg) -> None:
        with cls.lock:
            into.append(msg)

    @classmethod
    def drive(cls) -> None:
        while not cls.stop.is_set() and not rospy.is_shutdown():
            now = rospy.Time.now()
            t = TransformStamped()
            t.header.stamp = now
            t.header.frame_id, t.child_frame_id = "odom", "base_footprint"
            t.transform.translation.x = SPEED * (now - cls.start).to_sec()
            t.transform.rotation.w = 1.0
            cls.moving.sendTransform(t)
            time.sleep(0.01)

    def exchange(self, road_offset: float, scan_offset: float, timeout: float = 15.0):
        """Publishes road and scan stamped `offset` seconds before now until the outputs carry the
        older of the two stamps; returns (older stamp, NavPointData, RoadPointCloud2)."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            now = rospy.Time.now()
            road = road_msg()
            road.header.stamp = now - rospy.Duration(road_offset)
            scan = scan_msg(box_ranges())
            scan.header.stamp = now - rospy.Duration(scan_offset)
            older = min(road.header.stamp, scan.header.stamp)
            self.road_pub.publish(road)
            rospy.sleep(0.02)
            self.scan_pub.publish(scan)
            wait_until = time.monotonic() + 1.0
            while time.monotonic() < wait_until:
                with self.lock:
                    nav = [m for m in self.nav if m.header.stamp == older]
                    slam = [m for m in self.slam if m.header.stamp == older]
                if nav and slam:
                    return older, nav[-1], slam[-1]
                rospy.sleep(0.02)
        self.fail("no synchronised output")

    def wait_for_connections(self) -> None:
        deadline = time.monotonic() + 20.0
        while (self.scan_pub.get_num_connections() == 0 or self.road_pub.get_num_connections() == 0) \
                and time.monotonic() < deadline:
            rospy.sleep(0.05)
        rospy.sleep(0.5)  # let the node's tf buffer fill

    def test_newer_scan_is_carried_back_to_the_road(self) -> None:
        self.wait_for_connections()
        _, nav, slam = self.exchange(road_offset=0.3, scan_offset=0.3 - DT)
        road_x = xyz(nav)[:, 0]
        self.assertAlmostEqual(road_x.min(), X_MIN, places=3)
        self.assertAlmostEqual(road_x.max(), X_MAX, places=3)
        cloud = xyz(slam)
        lidar = cloud[np.isclose(cloud[:, 2], LIDAR_Z, atol=1e-3)]
        self.assertGreater(len(lidar), 10)
        # The box face, seen DT later, from a robot SPEED * DT farther on.
        np.testing.assert_allclose(lidar[:, 0], BOX_X + SPEED * DT, atol=0.01)

    def test_newer_road_is_carried_back_to_the_scan(self) -> None:
        self.wait_for_connections()
        _, nav, slam = self.exchange(road_offset=0.3 - DT, scan_offset=0.3)
        road_x = xyz(nav)[:, 0]
        self.assertAlmostEqual(road_x.min(), X_MIN + SPEED * DT, delta=0.01)
        self.assertAlmostEqual(road_x.max(), X_MAX + SPEED * DT, delta=0.01)
        cloud = xyz(slam)
        lidar = cloud[np.isclose(cloud[:, 2], LIDAR_Z, atol=1e-3)]
        np.testing.assert_allclose(lidar[:, 0], BOX_X, atol=0.01)


if __name__ == "__main__":
    rostest.rosrun("markfreespace", "rt_markfreespace_sync", SyncTest)
