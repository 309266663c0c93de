#!/usr/bin/env python3
"""rostest: scan_shadow_filter on the simulator's scans of a box in front of a wall.

The simulator's lidar model (carolo_sim.lidar) adds mixed-pixel veil points at depth edges. The
ideal ranges (the ray casts before the sensor model) are the ground truth: a measured beam more
than 6 sigma from its ideal range, or a return where the ideal ray hit nothing, is a veil point.
After filtering no veil point may remain (thesis 6.2: "no single outlier"), and the box outline
must be kept. A malformed scan first checks that the node warns and keeps running."""
from __future__ import annotations

import math
import subprocess
import sys
import threading
import time
import unittest
from pathlib import Path

import numpy as np
import rospkg
import rospy
import rostest
from carolo_course.config import load_robot_config
from carolo_course.track import load_scenario
from carolo_sim.world import Box, SimWorld
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import LaserScan

SCANS = 40
OUTLIER = 0.06  # [m], 6 sigma of the simulator's range noise


def robot_description() -> tuple[str, Path]:
    description = Path(rospkg.RosPack().get_path("carolo_description"))
    config = description / "config" / "arlobot.yaml"
    urdf = subprocess.run([sys.executable, str(description / "scripts" / "robot_xacro"),
                           str(description / "urdf" / "arlobot.urdf.xacro"), f"config:={config}"],
                          capture_output=True, text=True, check=True).stdout
    return urdf, config


def box_world() -> tuple[SimWorld, Box]:
    urdf, config = robot_description()
    scenario = load_scenario("default")
    scenario.obstacles = []
    x, y, yaw = scenario.start_pose()
    c, s = math.cos(yaw), math.sin(yaw)
    # A 0.3 m box 1.3 m ahead, turned so that two faces show; a wall 3 m ahead behind it.
    box = Box(x + 1.3 * c, y + 1.3 * s, yaw + 0.5, 0.3, 0.3, 0.3, "box")
    wall = Box(x + 3.0 * c, y + 3.0 * s, yaw, 0.1, 4.0, 0.5, "wall")
    world = SimWorld(scenario, load_robot_config(config), urdf, seed=3, extra_boxes=[box, wall])
    return world, box


def inside_box(points: np.ndarray, box: Box, margin: float = 0.01) -> np.ndarray:
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    d = points - np.array([box.x, box.y])
    along = d @ np.array([c, s])
    across = d @ np.array([-s, c])
    return (np.abs(along) <= box.length / 2 + margin) & (np.abs(across) <= box.width / 2 + margin)


class ShadowFilterSimTest(unittest.TestCase):
    def setUp(self) -> None:
        rospy.init_node("rt_shadow_filter_sim", anonymous=True)
        self.lock = threading.Lock()
        self.filtered: dict[float, LaserScan] = {}
        self.logs: list[Log] = []
        rospy.Subscriber("scan_filtered", LaserScan, self._store, queue_size=50)
        rospy.Subscriber("/rosout", Log, self._log, queue_size=50)
        self.pub = rospy.Publisher("scan", LaserScan, queue_size=50)
        deadline = time.monotonic() + 20.0
        while self.pub.get_num_connections() == 0 and time.monotonic() < deadline:
            rospy.sleep(0.05)

    def _store(self, msg: LaserScan) -> None:
        with self.lock:
            self.filtered[msg.header.stamp.to_sec()] = msg

    def _log(self, msg: Log) -> None:
        with self.lock:
            self.logs.append(msg)

    def wait_for(self, condition, timeout: float = 10.0) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if condition():
                    return True
            rospy.sleep(0.02)
        return False

    def scan_msg(self, world: SimWorld, ranges: np.ndarray, stamp: rospy.Time) -> LaserScan:
        c = world.cfg.lidar
        msg = LaserScan()
        msg.header.stamp = stamp
        msg.header.frame_id = "hokuyo_link"
        msg.angle_min, msg.angle_max, msg.angle_increment = c.angle_min, c.angle_max, world.lidar.increment
        msg.range_min, msg.range_max = c.range_min, c.range_max
        msg.ranges = ranges.tolist()
        return msg

    def test_veil_removed_box_kept(self) -> None:
        world, box = box_world()
        for _ in range(100):  # let the robot settle on its wheels
            world.step()
        ideal_holder: list[np.ndarray] = []
        measure = world.lidar.apply
        world.lidar.apply = lambda ideal: (ideal_holder.append(ideal.copy()), measure(ideal))[1]

        bad = self.scan_msg(world, world.scan(), rospy.Time.now())
        bad.angle_increment = 0.0
        self.pub.publish(bad)
        warned = lambda: any(m.level == Log.WARN and "angle_increment" in m.msg for m in self.logs)  # noqa: E731
        self.assertTrue(self.wait_for(warned), "no warning for a bad scan")

        sensor = world.link_pose("hokuyo_link")
        angles = world.lidar.angles
        local = np.column_stack([np.cos(angles), np.sin(angles), np.zeros(len(angles))])
        directions = local @ sensor[:3, :3].T
        veil_total = veil_left = box_total = box_kept = 0
        box_seen = np.zeros(len(angles), dtype=int)  # scans in which a beam hit the box
        box_kept_in = np.zeros(len(angles), dtype=int)  # ... and was kept by the filter
        fractions: list[float] = []
        nearest_kept: list[bool] = []
        for k in range(SCANS):
            ideal_holder.clear()
            measured = world.scan()
            ideal = ideal_holder[0]
            stamp = rospy.Time.now()
            self.pub.publish(self.scan_msg(world, measured, stamp))
            key = stamp.to_sec()
            self.assertTrue(self.wait_for(lambda key=key: key in self.filtered), f"scan {k} not filtered")
            with self.lock:
                out = np.array(self.filtered[key].ranges, dtype=float)
            returned = np.isfinite(measured)
            with np.errstate(invalid="ignore"):
                veil = returned & (~np.isfinite(ideal) | (np.abs(measured - ideal) > OUTLIER))
            hits = sensor[:2, 3] + directions[:, :2] * np.where(np.isfinite(ideal), ideal, 0.0)[:, None]
            on_box = returned & ~veil & np.isfinite(ideal) & inside_box(hits, box)
            self.assertGreater(on_box.sum(), 20)
            veil_total += int(veil.sum())
            veil_left += int((veil & ~np.isnan(out)).sum())
            box_total += int(on_box.sum())
            box_kept += int((on_box & np.isfinite(out)).sum())
            box_seen += on_box
            box_kept_in += on_box & np.isfinite(out)
            fractions.append(float((on_box & np.isfinite(out)).sum() / on_box.sum()))
            nearest = int(np.argmin(np.where(on_box, measured, np.inf)))
            nearest_kept.append(bool(np.isfinite(out[nearest])))
            # Kept beams are passed through unchanged.
            kept = np.isfinite(out)
            np.testing.assert_allclose(out[kept], measured[kept], atol=1e-6)
            for _ in range(20):
                world.step()
        outline = box_seen >= SCANS // 2  # beams that see the box (the robot stands still)
        covered = outline & (box_kept_in > 0)
        rospy.loginfo("veil points %d (left %d); box beams %d, kept %d (per scan min %.2f, mean %.2f); "
                      "outline beams %d, covered %d", veil_total, veil_left, box_total, box_kept,
                      min(fractions), float(np.mean(fractions)), int(outline.sum()), int(covered.sum()))
        self.assertGreater(veil_total, SCANS, "the simulator produced too few veil points to test anything")
        self.assertEqual(veil_left, 0, f"{veil_left} of {veil_total} veil points survived the filter")
        # laser_filters' rule removes every point farther than a shadow start within `neighbors`
        # (20) beams, box points included, and with 1 cm range noise on 6 mm beam spacing noise
        # starts shadows inside the face too: a single scan keeps only part of the face. The
        # outline is kept in the sense of the thesis's figure 6.11 (4 s of scans accumulated):
        # every beam that sees the box is kept in some scan, and every scan keeps the box's
        # nearest point (nothing within `neighbors` beams is nearer, so nothing can remove it).
        self.assertEqual(int(covered.sum()), int(outline.sum()),
                         f"outline beams never kept: {np.flatnonzero(outline & ~covered).tolist()}")
        self.assertTrue(all(nearest_kept), "a scan lost the box's nearest point")


if __name__ == "__main__":
    rostest.rosrun("carolo_filters", "rt_shadow_filter_sim", ShadowFilterSimTest)
