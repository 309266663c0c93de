#!/usr/bin/env python3
"""Integration test of the node's glue with synthetic sensors (no simulator).

Checks: output at `frequency` and the odom → base_footprint transform; the velocity fused from wheel
odometry; NaN fields and a message in an unknown frame are dropped with a warning naming them while the
node keeps running; when the sensors stop, the output continues and its covariance grows, with a
warning naming the silent sensor.
"""
from __future__ import annotations

import math
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from carolo_testing.waiting import wait_until
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import Imu

PKG = "carolo_localization"




class EkfInputsTest(unittest.TestCase):
    def setUp(self) -> None:
        rospy.init_node("rt_ekf_inputs")
        self.outputs: list[tuple[float, Odometry]] = []
        self.logs: list[str] = []
        self.mode = "normal"
        self.lock = threading.Lock()
        rospy.Subscriber("odometry/filtered", Odometry, self._on_output, queue_size=100)
        rospy.Subscriber("/rosout", Log, lambda m: self.logs.append(m.msg), queue_size=100)
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        mount = TransformStamped()
        mount.header.stamp = rospy.Time.now()
        mount.header.frame_id, mount.child_frame_id = "base_footprint", "imu_link"
        mount.transform.rotation.w = 1.0
        self.static = tf2_ros.StaticTransformBroadcaster()
        self.static.sendTransform(mount)
        self.odom_pub = rospy.Publisher("encoder_odom", Odometry, queue_size=10)
        self.imu_pub = rospy.Publisher("imu/data", Imu, queue_size=10)
        threading.Thread(target=self._publish_loop, daemon=True).start()

    def _on_output(self, msg: Odometry) -> None:
        with self.lock:
            self.outputs.append((time.monotonic(), msg))

    def _publish_loop(self) -> None:
        odom, imu = Odometry(), Imu()
        odom.header.frame_id, odom.child_frame_id = "odom", "base_footprint"
        odom.twist.covariance = [0.0] * 36
        for i, v in ((0, 1e-3), (7, 1e-3), (35, 1e-2)):
            odom.twist.covariance[i] = v
        imu.orientation_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        imu.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        k = 0
        rate = rospy.Rate(100)
        while not rospy.is_shutdown():
            mode = self.mode
            if mode != "silent":
                stamp = rospy.Time.now()
                imu.header.stamp = stamp
                imu.header.frame_id = "bogus_frame" if mode == "bad" else "imu_link"
                imu.orientation.w = 1.0
                self.imu_pub.publish(imu)
                if k % 2 == 0:
                    odom.header.stamp = stamp
                    odom.twist.twist.linear.x = math.nan if mode == "bad" else 0.5
                    self.odom_pub.publish(odom)
            k += 1
            rate.sleep()

    def _recent(self, seconds: float) -> list[Odometry]:
        now = time.monotonic()
        with self.lock:
            return [m for t, m in self.outputs if now - t <= seconds]

    def test_node_glue(self) -> None:
        wait_until(lambda: len(self.outputs) >= 50, "50 messages on odometry/filtered", 20.0)
        time.sleep(1.0)  # a fixed window to measure the output rate over
        self.assertGreater(len(self._recent(1.0)), 40, "output rate below 40 Hz (frequency 50)")
        tf = self.tf_buffer.lookup_transform("odom", "base_footprint", rospy.Time(0), rospy.Duration(2.0))
        self.assertGreater(tf.transform.translation.x, 0.0)
        self.assertAlmostEqual(self._recent(0.2)[-1].twist.twist.linear.x, 0.5, delta=0.02)

        self.mode = "bad"
        wait_until(lambda: any("bogus_frame" in m for m in self.logs), "a warning naming 'bogus_frame'", 10.0)
        wait_until(lambda: any("vx = nan" in m for m in self.logs), "a warning naming the NaN vx field", 10.0)
        self.assertGreater(len(self._recent(0.5)), 10, "node stopped publishing on bad input")
        self.mode = "normal"
        wait_until(lambda: abs(self._recent(0.1)[-1].twist.twist.linear.x - 0.5) < 0.02, "vx back to 0.5", 5.0)

        self.mode = "silent"
        time.sleep(0.3)  # past sensor_timeout
        first = self._recent(0.1)[-1]
        wait_until(lambda: any("no message for" in m and "odom0" in m for m in self.logs),
                   "a warning naming the silent odom0", 10.0)
        last = self._recent(0.1)[-1]
        self.assertGreater(last.header.stamp, first.header.stamp, "no output while the sensors are silent")
        self.assertGreater(last.pose.covariance[0], first.pose.covariance[0], "covariance did not grow")
        self.assertGreater(last.pose.pose.position.x, first.pose.pose.position.x + 0.2, "no dead reckoning")


if __name__ == "__main__":
    rostest.rosrun(PKG, "rt_ekf_inputs", EkfInputsTest)
