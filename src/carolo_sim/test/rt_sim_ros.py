#!/usr/bin/env python3
"""Integration tests of the simulator node in sim time (run by sim_ros.test)."""
from __future__ import annotations

import json
import math
import threading
import unittest
from collections import defaultdict

import rospy
import rostest
import tf2_ros
from carolo_testing.waiting import wait_until
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import CameraInfo, Image, Imu, JointState, LaserScan
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

WALL_TIMEOUT = 60.0
EXPECTED_RATES = {"scan": 10.0, "camera/image_raw": 30.0, "camera/camera_info": 30.0, "imu/data": 100.0,
                  "encoder_odom": 50.0, "joint_states": 50.0, "ground_truth/odom": 50.0}


def wait_sim(seconds: float) -> None:
    """Waits until `seconds` of sim time have passed."""
    t = rospy.get_time()
    wait_until(lambda: rospy.get_time() >= t + seconds, what="sim time to advance")




class SimulatorTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_sim_ros")
        cls.lock = threading.Lock()
        cls.stamps: dict[str, list[float]] = defaultdict(list)
        cls.truth: Odometry | None = None
        cls.truth_speeds: list[tuple[float, float]] = []   # (stamp, forward speed)
        cls.tf_publishers: dict[str, set[str]] = defaultdict(set)
        cls.warnings: list[str] = []
        cls.clock: list[float] = []
        types = {"scan": LaserScan, "camera/image_raw": Image, "camera/camera_info": CameraInfo,
                 "imu/data": Imu, "encoder_odom": Odometry, "joint_states": JointState}
        for name, typ in types.items():
            rospy.Subscriber(name, typ, cls._stamp_cb(name), queue_size=200)
        rospy.Subscriber("ground_truth/odom", Odometry, cls._on_truth, queue_size=200)
        rospy.Subscriber("/clock", Clock, lambda m: cls.clock.append(m.clock.to_sec()), queue_size=500)
        cls.stats: list[dict] = []
        rospy.Subscriber("simulator/stats", String, lambda m: cls.stats.append(json.loads(m.data)), queue_size=10)
        rospy.Subscriber("/tf", TFMessage, cls._on_tf, queue_size=500)
        rospy.Subscriber("/tf_static", TFMessage, cls._on_tf, queue_size=50)
        rospy.Subscriber("/rosout", Log, lambda m: cls.warnings.append(m.msg) if m.level >= Log.WARN else None)
        cls.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=5)
        cls.tf_buffer = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)
        wait_until(lambda: cls.truth is not None, what="ground_truth/odom")
        # the camera renderer is a node of its own: its connections come up independently
        wait_until(lambda: cls.stamps["camera/image_raw"] and cls.stamps["camera/camera_info"], what="camera frames")
        wait_until(lambda: cls.cmd.get_num_connections() > 0, what="the simulator to subscribe cmd_vel")

    @classmethod
    def _stamp_cb(cls, name: str):
        def cb(msg) -> None:
            with cls.lock:
                cls.stamps[name].append(msg.header.stamp.to_sec())
        return cb

    @classmethod
    def _on_truth(cls, msg: Odometry) -> None:
        with cls.lock:
            cls.truth = msg
            cls.stamps["ground_truth/odom"].append(msg.header.stamp.to_sec())
            cls.truth_speeds.append((msg.header.stamp.to_sec(), msg.twist.twist.linear.x))

    @classmethod
    def _on_tf(cls, msg: TFMessage) -> None:
        caller = msg._connection_header.get("callerid", "?")
        with cls.lock:
            for t in msg.transforms:
                cls.tf_publishers[t.child_frame_id].add(caller)

    def position(self) -> tuple[float, float, float]:
        with self.lock:
            p = self.truth.pose.pose.position
            return p.x, p.y, self.truth.header.stamp.to_sec()

    def speed(self) -> float:
        with self.lock:
            return abs(self.truth.twist.twist.linear.x)

    def drive_for(self, v: float, seconds: float) -> float:
        """Publishes v at 20 Hz (sim time) for `seconds`; returns the sim time of the first publish."""
        t0 = rospy.get_time()
        msg = Twist()
        msg.linear.x = v
        while rospy.get_time() - t0 < seconds:
            self.cmd.publish(msg)
            wait_sim(0.05)
        return t0

    def wait_stopped(self, limit: float) -> float:
        t0 = rospy.get_time()
        wait_until(lambda: self.speed() < 0.005 or rospy.get_time() - t0 > limit, what="the robot to stop")
        return rospy.get_time() - t0

    def test_a_topics_publish_at_their_rates_in_sim_time(self) -> None:
        t0 = rospy.get_time()
        wait_until(lambda: rospy.get_time() - t0 > 6.0, what="6 s of sim time")
        with self.lock:
            for name, rate in EXPECTED_RATES.items():
                st = [s for s in self.stamps[name] if s > t0 + 0.5]
                self.assertGreater(len(st), 10, name)
                measured = (len(st) - 1) / (st[-1] - st[0])
                self.assertAlmostEqual(measured, rate, delta=0.03 * rate, msg=name)
            clock = [c for c in self.clock if c > t0 + 0.5]
            # this process receives /clock on rospy's own time subscription (queue 1), which drops
            # ticks when the simulator runs far ahead: the publisher's count is the rate's measure,
            # the ticks received must still be increasing, on the 10 ms grid and most of them there
            self.assertTrue(all(b > a for a, b in zip(clock, clock[1:], strict=False)))
            self.assertTrue(all(abs(c * 100 - round(c * 100)) < 1e-3 for c in clock))
            self.assertGreaterEqual((len(clock) - 1) / (clock[-1] - clock[0]), 50.0)
        wait_until(lambda: len(self.stats) >= 2, what="two simulator/stats messages")
        with self.lock:
            a, b = self.stats[0], self.stats[-1]
        self.assertAlmostEqual((b["clock_published"] - a["clock_published"]) / (b["sim_time"] - a["sim_time"]),
                               100.0, delta=1.0)

    def test_b_tf_tree_and_single_publishers(self) -> None:
        for frame in ("hokuyo_link", "camera_optical_frame", "imu_link", "left_wheel_link", "front_caster_link"):
            wait_until(lambda f=frame: self.tf_buffer.can_transform("base_footprint", f, rospy.Time(0)),
                       what=f"tf base_footprint -> {frame}")
        wait_until(lambda: self.tf_buffer.can_transform("odom", "base_footprint", rospy.Time(0)),
                   what="tf odom -> base_footprint")
        import yaml
        frames = yaml.safe_load(self.tf_buffer.all_frames_as_yaml())
        self.assertEqual(frames["base_link"]["parent"], "base_footprint")
        self.assertEqual(frames["base_footprint"]["parent"], "odom")
        for sensor in ("hokuyo_link", "camera_link", "imu_link"):
            self.assertEqual(frames[sensor]["parent"], "base_link")
        self.assertEqual(frames["camera_optical_frame"]["parent"], "camera_link")
        self.assertNotIn("world", frames)
        with self.lock:
            for child, pubs in self.tf_publishers.items():
                self.assertEqual(len(pubs), 1, f"{child} published by {pubs}")

    def held_duration(self, since: float, v: float) -> float:
        """How long the simulator held the command v, from the truth: the time between the speed
        crossing v/2 up and down (linearly interpolated; the ramps are equal, so the distance driven is
        v times this). Measured on the simulator's clock, not from when this test published: a command
        reaching the simulator some milliseconds late must not count (it failed a run at 2x)."""
        with self.lock:
            samples = [(t, u) for t, u in self.truth_speeds if t >= since]
        half = v / 2
        crossings = []
        for (t0, u0), (t1, u1) in zip(samples, samples[1:], strict=False):
            if (u0 < half) != (u1 < half):
                crossings.append(t0 + (half - u0) / (u1 - u0) * (t1 - t0))
        self.assertEqual(len(crossings), 2, f"speed crossed {half} m/s {len(crossings)} times")
        return crossings[1] - crossings[0]

    def test_c_commanded_straight_metre(self) -> None:
        self.wait_stopped(5.0)
        x0, y0, t0 = self.position()
        t_start = self.drive_for(0.5, 2.0)
        self.cmd.publish(Twist())
        published = 0.5 * (rospy.get_time() - t_start)  # about 1 m
        self.wait_stopped(5.0)
        x1, y1, _ = self.position()
        commanded = 0.5 * self.held_duration(t0, 0.5)
        self.assertAlmostEqual(published, 1.0, delta=0.05)
        self.assertAlmostEqual(math.hypot(x1 - x0, y1 - y0), commanded, delta=0.02 * commanded)

    def test_d_cmd_timeout_brakes_to_a_stop(self) -> None:
        self.drive_for(0.4, 1.0)
        t_last = rospy.get_time()
        self.assertGreater(self.speed(), 0.3)
        stopped_after = self.wait_stopped(10.0)
        timeout = rospy.get_param("/simulator/drive/cmd_timeout", 0.5)
        self.assertLess(stopped_after, timeout + 0.4 / 1.0 + 0.3)
        self.assertGreater(rospy.get_time() - t_last, timeout * 0.8)

    def test_e_non_finite_commands_are_ignored_with_a_warning(self) -> None:
        self.wait_stopped(5.0)
        bad = Twist()
        bad.linear.x = float("nan")
        bad.angular.z = float("inf")
        for _ in range(5):
            self.cmd.publish(bad)
            wait_sim(0.05)
        wait_until(lambda: any("non-finite" in w for w in self.warnings), what="a warning about the command")
        x, y, _ = self.position()
        self.assertTrue(math.isfinite(x) and math.isfinite(y))
        self.assertLess(self.speed(), 0.01)


if __name__ == "__main__":
    rostest.rosrun("carolo_sim", "sim_ros", SimulatorTest)
