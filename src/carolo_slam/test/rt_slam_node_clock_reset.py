#!/usr/bin/env python3
"""slam_node survives /clock jumping back: pose and map -> odom continue after the reset."""
from __future__ import annotations

import threading
import time
import unittest
from collections.abc import Callable

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from road_scene import road_points
from rosgraph_msgs.msg import Clock
from sensor_msgs import point_cloud2
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage

TIMEOUT = 30.0  # s of wall time for each phase
START = 100.0  # s of simulated time at the start and after the reset
SPEED = 0.5


class TestClockReset(unittest.TestCase):
    def test_carries_on_after_the_clock_jumps_back(self) -> None:
        clock_pub = rospy.Publisher("/clock", Clock, queue_size=10)
        cloud_pub = rospy.Publisher("RoadPointCloud2", PointCloud2, queue_size=5)
        broadcaster = tf2_ros.TransformBroadcaster()
        lock = threading.Lock()
        poses: list[float] = []
        map_to_odom: list[float] = []

        def on_pose(msg: PoseWithCovarianceStamped) -> None:
            with lock:
                poses.append(msg.header.stamp.to_sec())

        def on_tf(msg: TFMessage) -> None:
            with lock:
                map_to_odom.extend(t.header.stamp.to_sec() for t in msg.transforms if t.child_frame_id == "odom")

        rospy.Subscriber("slam/pose", PoseWithCovarianceStamped, on_pose, queue_size=10)
        rospy.Subscriber("tf", TFMessage, on_tf, queue_size=50)

        def drive(done: Callable[[], bool]) -> float:
            """Publishes the clock from START at 100 Hz (wall time) and a cloud with its odometry every
            0.1 s until done() holds (TIMEOUT s of wall time at most); returns the last time sent."""
            deadline = time.monotonic() + TIMEOUT
            step, sim = 0, START
            while time.monotonic() < deadline:
                sim = START + 0.01 * step
                stamp = rospy.Time.from_sec(sim)
                clock_pub.publish(Clock(clock=stamp))
                if step % 10 == 0:
                    with lock:
                        if done():
                            return sim
                    t = TransformStamped()
                    t.header.stamp = stamp
                    t.header.frame_id = "odom"
                    t.child_frame_id = "base_footprint"
                    t.transform.translation.x = SPEED * (sim - START)
                    t.transform.rotation.w = 1.0
                    broadcaster.sendTransform(t)
                    cloud = point_cloud2.create_cloud_xyz32(Header(stamp=stamp, frame_id="base_footprint"),
                                                            road_points(SPEED * (sim - START)))
                    cloud_pub.publish(cloud)
                step += 1
                time.sleep(0.01)
            return sim

        before_end = drive(lambda: len(poses) > 10 and max(poses) > START + 1.0)
        with lock:
            self.assertGreater(len(poses), 10, "no slam/pose before the reset")
            poses.clear()
            map_to_odom.clear()
        # the clock starts again at START: it jumps back by before_end - START
        after_end = drive(lambda: len(poses) > 10 and any(s <= before_end for s in map_to_odom))
        with lock:
            self.assertGreater(len(poses), 10, "no slam/pose after the clock reset")
            self.assertLessEqual(max(poses), after_end + 1e-6, "a pose stamped after the new clock")
            self.assertTrue(any(s <= before_end for s in map_to_odom), "no map -> odom after the reset")


if __name__ == "__main__":
    rospy.init_node("rt_slam_node_clock_reset")
    rostest.rosrun("carolo_slam", "slam_node_clock_reset", TestClockReset)
