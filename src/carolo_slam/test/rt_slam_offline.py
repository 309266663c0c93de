#!/usr/bin/env python3
"""slam_offline on bags of a synthetic circular course (three markings, posts beside the road) driven two
laps, noise-free points; the trajectory error against the constructed truth:
- with an exact odometry the SLAM must stay within issue 13's 3 cm (it measures 1.9 cm: the matcher adds
  error even to perfect data);
- with a drifting odometry (2 % scale, 0.01 rad/s gyro bias) it must end below the odometry's error
  (it measures 0.50 m against 0.93 m: far from the goal, see the README's SLAM section).
Every cloud must be processed."""
from __future__ import annotations

import json
import math
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy as np
import rosbag
import rospy
import rostest
from geometry_msgs.msg import TransformStamped
from sensor_msgs import point_cloud2
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage

LANE = 0.9
RADIUS = 4.0                   # m, the right lane's centre (counter-clockwise: the right edge is outside)
SPEED = 0.6                    # m/s
LAPS = 2
# 24 posts at irregular angles (a fixed draw): evenly spaced ones would make the circle look the same after
# a turn of one spacing, and a loop closure could land there
POST_ANGLES = np.radians(np.sort(np.random.default_rng(3).uniform(0, 360, 24)))
POSTS = [(5.2 * math.cos(a), 5.2 * math.sin(a)) for a in POST_ANGLES]


def rms_error(t: np.ndarray, xy: np.ndarray, truth: np.ndarray) -> tuple[float, float]:
    """rms and max distance from the truth at the same stamps. The map, odom and truth frames all start at
    the robot's first pose, so no alignment is needed (stricter than evo's aligned APE)."""
    tx, ty = np.interp(t, truth[:, 0], truth[:, 1]), np.interp(t, truth[:, 0], truth[:, 2])
    d = np.hypot(xy[:, 0] - tx, xy[:, 1] - ty)
    return float(np.sqrt(np.mean(d**2))), float(d.max())


def truth_pose(t: float) -> tuple[float, float, float]:
    a = SPEED * t / RADIUS
    return RADIUS * math.sin(a), RADIUS - RADIUS * math.cos(a), a


def cloud_points(x: float, y: float, yaw: float) -> list[tuple[float, float, float]]:
    """Marking points (z 0) the camera would see 0.3-3.5 m ahead and post points (z 0.14) within 5 m."""
    c, s = math.cos(yaw), math.sin(yaw)
    centre = np.array([0.0, RADIUS])
    world = []
    for r in (RADIUS + LANE / 2, RADIUS - LANE / 2, RADIUS - 1.5 * LANE):
        a = np.arange(0.0, 2 * math.pi, 0.02 / r)
        ring = centre + r * np.column_stack([np.sin(a), -np.cos(a)])
        if r == RADIUS - LANE / 2:
            ring = ring[(a * r) % 0.8 < 0.4]   # the dashed middle marking
        world += [(px, py, 0.0) for px, py in ring]
    for px, py in POSTS:
        world += [(px + 0.05 * math.cos(b), py + 0.05 * math.sin(b), 0.14) for b in np.linspace(0, 2 * math.pi, 12)]
    out = []
    for px, py, pz in world:
        dx, dy = px - x, py - y
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        if pz == 0.0 and 0.3 <= lx <= 3.5 and abs(ly) <= 2.0:
            out.append((lx, ly, 0.0))
        elif pz > 0.0 and math.hypot(lx, ly) < 5.0 and abs(math.atan2(ly, lx)) < math.radians(120):
            out.append((lx, ly, pz))
    return out


def transform(stamp: rospy.Time, parent: str, child: str, x: float, y: float, yaw: float) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp, t.header.frame_id, t.child_frame_id = stamp, parent, child
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t


def write_bag(path: Path, scale: float, gyro_bias: float) -> tuple[np.ndarray, np.ndarray]:
    """The bag with an odometry of the given scale error and gyro bias (rad/s), and the truth (t, x, y) and
    odometry (t, x, y) the test compares against."""
    duration = LAPS * 2 * math.pi * RADIUS / SPEED
    dt = 0.02
    ox = oy = oyaw = 0.0
    truth, odom = [], []
    with rosbag.Bag(str(path), "w") as bag:
        prev = truth_pose(0.0)
        for k in range(int(duration / dt)):
            t = 1.0 + k * dt
            x, y, yaw = truth_pose(k * dt)
            # the odometry integrates the true increments with a scale error and a gyro bias
            c, s = math.cos(prev[2]), math.sin(prev[2])
            dx, dy = x - prev[0], y - prev[1]
            along, cross = c * dx + s * dy, -s * dx + c * dy
            oc, os_ = math.cos(oyaw), math.sin(oyaw)
            ox += scale * (oc * along - os_ * cross)
            oy += scale * (os_ * along + oc * cross)
            oyaw += (yaw - prev[2]) + gyro_bias * dt
            prev = (x, y, yaw)
            stamp = rospy.Time.from_sec(t)
            bag.write("/tf", TFMessage([transform(stamp, "odom", "base_footprint", ox, oy, oyaw)]), stamp)
            truth.append((t, x, y))
            odom.append((t, ox, oy))
            if k % 5 == 0:   # clouds at 10 Hz
                header = Header(stamp=stamp, frame_id="base_footprint")
                bag.write("RoadPointCloud2", point_cloud2.create_cloud_xyz32(header, cloud_points(x, y, yaw)), stamp)
    return np.asarray(truth), np.asarray(odom)


class SlamOfflineTest(unittest.TestCase):
    def run_offline(self, scale: float, gyro_bias: float):
        out = Path(tempfile.mkdtemp(prefix="slam_offline_"))
        self.addCleanup(shutil.rmtree, out, ignore_errors=True)
        truth, odom = write_bag(out / "circle.bag", scale, gyro_bias)
        ns = "/slam_offline_under_test"
        rospy.set_param(f"{ns}/bag", str(out / "circle.bag"))
        rospy.set_param(f"{ns}/output", str(out / "slam.json"))
        proc = subprocess.run(["rosrun", "carolo_slam", "slam_offline", f"__name:={ns[1:]}"], capture_output=True,
                              text=True, timeout=300)
        self.assertEqual(proc.returncode, 0, proc.stdout[-2000:] + proc.stderr[-2000:])
        result = json.loads((out / "slam.json").read_text())
        poses = np.asarray(result["poses"])
        self.assertEqual(result["clouds"], len(range(0, len(truth), 5)))
        self.assertTrue(np.isfinite(poses).all())
        slam, slam_max = rms_error(poses[:, 0], poses[:, 1:3], truth)
        drift, _ = rms_error(odom[:, 0], odom[:, 1:], truth)
        print(f"slam_offline (scale {scale}, gyro bias {gyro_bias} rad/s): error {slam:.4f} m (max {slam_max:.4f}), "
              f"odometry {drift:.4f} m, {result['loop_closures']} loop closures, "
              f"odometry scale {result['odometry_scale']:.4f}, "
              f"{result['offline_real_time_factor']:.0f}x real time", flush=True)
        return slam, drift, result["odometry_scale"]

    def test_1_exact_odometry(self) -> None:
        rospy.init_node("rt_slam_offline")
        slam, _, calibrated = self.run_offline(1.0, 0.0)
        self.assertLess(slam, 0.01)
        self.assertAlmostEqual(calibrated, 1.0, delta=0.002)

    def test_2_drifting_odometry(self) -> None:
        slam, drift, _ = self.run_offline(1.02, 0.01)
        self.assertLess(slam, drift)

    def test_3_scale_error(self) -> None:
        # a wheel radius 2 % off (the simulated robot's EKF is 0.93 % off): the calibrated scale undoes it
        slam, drift, calibrated = self.run_offline(1.02, 0.0)
        self.assertAlmostEqual(calibrated * 1.02, 1.0, delta=0.006)
        self.assertLess(slam, 0.85 * drift)


if __name__ == "__main__":
    rostest.rosrun("carolo_slam", "rt_slam_offline", SlamOfflineTest)
