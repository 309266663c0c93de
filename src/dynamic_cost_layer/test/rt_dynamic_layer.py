#!/usr/bin/env python3
"""rostest: the dynamic cost layer inside carolo_costmap's costmap_node.

Clouds in a frame rotated and shifted against the costmap frame (odom) must land where tf puts
them, with the cost formula, clearing discs winning, bad clouds rejected with a warning, and the
reset service clearing the layer."""
from __future__ import annotations

import math
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Point32, TransformStamped
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import ChannelFloat32, PointCloud
from std_srvs.srv import Trigger

NODE = "/costmap_node"
GRID = NODE + "/costmap/costmap"
ROBOT = (1.0, 0.5, 0.0)  # odom -> base_footprint
ROAD = (0.3, -0.2, 0.6)  # base_footprint -> road_frame (x, y, yaw)
RESOLUTION = 0.05


def occupancy(cost: int) -> int:
    """carolo_costmap's cost -> OccupancyGrid value (costmap_2d's translation)."""
    if cost == 0:
        return 0
    if cost == 255:
        return -1
    return {253: 99, 254: 100}.get(cost, 1 + (97 * (cost - 1)) // 251)


def compose(a: tuple[float, float, float], b: tuple[float, float, float]) -> tuple[float, float, float]:
    c, s = math.cos(a[2]), math.sin(a[2])
    return a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]


def transform(parent: str, child: str, pose: tuple[float, float, float]) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y = pose[0], pose[1]
    t.transform.rotation.z, t.transform.rotation.w = math.sin(pose[2] / 2), math.cos(pose[2] / 2)
    return t


def cloud(points: list[tuple[float, float]], channels: dict[str, list[float]], frame: str = "road_frame"):
    msg = PointCloud()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = frame
    msg.points = [Point32(x, y, 0.0) for x, y in points]
    msg.channels = [ChannelFloat32(name, values) for name, values in channels.items()]
    return msg


def discs(points, radius, max_cost, min_cost):
    return cloud(points, {"InflationRadius": radius, "MaxCost": max_cost, "MinCost": min_cost})


class GridMirror:
    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.info = None
        self.data = np.zeros(0, dtype=int)
        rospy.Subscriber(GRID, OccupancyGrid, self.on_grid)
        rospy.Subscriber(GRID + "_updates", OccupancyGridUpdate, self.on_update)

    def on_grid(self, msg: OccupancyGrid) -> None:
        with self.lock:
            self.info = msg.info
            self.data = np.array(msg.data, dtype=int).reshape(msg.info.height, msg.info.width)

    def on_update(self, msg: OccupancyGridUpdate) -> None:
        with self.lock:
            if self.info is None:
                return
            block = np.array(msg.data, dtype=int).reshape(msg.height, msg.width)
            self.data[msg.y:msg.y + msg.height, msg.x:msg.x + msg.width] = block

    def cell(self, x: float, y: float) -> tuple[int, int]:
        o = self.info.origin.position
        return int(math.floor((x - o.x) / RESOLUTION)), int(math.floor((y - o.y) / RESOLUTION))

    def cell_centre(self, i: int, j: int) -> tuple[float, float]:
        o = self.info.origin.position
        return o.x + (i + 0.5) * RESOLUTION, o.y + (j + 0.5) * RESOLUTION


class DynamicLayerTest(unittest.TestCase):
    def setUp(self) -> None:
        rospy.init_node("rt_dynamic_layer", anonymous=True)
        self.tf = tf2_ros.StaticTransformBroadcaster()
        self.tf.sendTransform([transform("odom", "base_footprint", ROBOT),
                               transform("base_footprint", "road_frame", ROAD)])
        self.pub = rospy.Publisher("test_points", PointCloud, queue_size=5)
        self.grid = GridMirror()
        self.logs: list[Log] = []
        rospy.Subscriber("/rosout", Log, lambda m: self.logs.append(m))

    def wait(self, condition, timeout: float = 15.0, republish=None) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if republish is not None:
                self.pub.publish(republish)
            with self.grid.lock:
                if self.grid.info is not None and condition():
                    return True
            rospy.sleep(0.2)
        return False

    def warned(self, text: str) -> bool:
        return any(m.level == Log.WARN and text in m.msg for m in list(self.logs))

    def expected_disc(self, centre_road: tuple[float, float], radius: float, hi: float, lo: float,
                      robot: tuple[float, float, float] = ROBOT):
        """{cell: occupancy} of a disc given in road_frame when the robot stood at `robot`, from the
        geometry: the disc is centred on the cell containing the point; cells whose centre lies
        within the radius belong to it."""
        x, y, _ = compose(compose(robot, ROAD), (*centre_road, 0.0))
        ci, cj = self.grid.cell(x, y)
        cx, cy = self.grid.cell_centre(ci, cj)
        cells = {}
        reach = int(radius / RESOLUTION) + 2
        for i in range(ci - reach, ci + reach + 1):
            for j in range(cj - reach, cj + reach + 1):
                px, py = self.grid.cell_centre(i, j)
                d2 = (px - cx) ** 2 + (py - cy) ** 2
                if d2 <= radius * radius + 1e-9:
                    cost = hi if radius == 0 else hi - d2 * (hi - lo) / (radius * radius)
                    # Costs ending in .5 may round either way (floating point): accept both.
                    cells[(i, j)] = {occupancy(int(math.floor(cost + 0.5 + e))) for e in (-1e-6, 1e-6)}
        return cells

    def test_discs_clearing_bad_clouds_and_reset(self) -> None:
        deadline = time.monotonic() + 30.0
        while self.pub.get_num_connections() == 0 and time.monotonic() < deadline:
            rospy.sleep(0.1)
        self.assertGreater(self.pub.get_num_connections(), 0, "the layer did not subscribe to test_points")
        self.assertTrue(self.wait(lambda: True), "no grid published")

        # A clearing disc listed first and a marking disc around it: the clearing disc wins.
        msg = discs([(1.25, 0.2), (1.0, 0.0)], [0.15, 0.5], [0.0, 200.0], [0.0, 50.0])
        with self.grid.lock:
            marked = self.expected_disc((1.0, 0.0), 0.5, 200.0, 50.0)
            cleared = self.expected_disc((1.25, 0.2), 0.15, 0.0, 0.0)
        expected = {**marked, **cleared}
        centre = self.grid.cell(*compose(compose(ROBOT, ROAD), (1.0, 0.0, 0.0))[:2])

        def matches() -> bool:
            return all(self.grid.data[j, i] in v for (i, j), v in expected.items())
        if not self.wait(matches, republish=msg):
            with self.grid.lock:
                wrong = [(c, v, int(self.grid.data[c[1], c[0]])) for c, v in expected.items()
                         if self.grid.data[c[1], c[0]] not in v]
                known = int((self.grid.data >= 0).sum())
            self.fail(f"{len(wrong)} of {len(expected)} disc cells differ ((cell, expected, got): {wrong[:8]}); "
                      f"{known} known cells")
        with self.grid.lock:
            known = int((self.grid.data >= 0).sum())
            self.assertEqual(known, len(expected), "cells outside the discs were written")
            self.assertEqual(self.grid.data[centre[1], centre[0]], occupancy(200))
            self.assertTrue(all(self.grid.data[j, i] == 0 for i, j in cleared))

        # Bad clouds: each is rejected with a warning naming the problem.
        self.pub.publish(cloud([(0.0, 0.0)], {"InflationRadius": [0.2], "MaxCost": [100.0]}))
        self.assertTrue(self.wait(lambda: self.warned("'MinCost'")), "no warning for a missing channel")
        self.pub.publish(cloud([(0.0, 0.0), (0.1, 0.0)],
                               {"InflationRadius": [0.2], "MaxCost": [100.0, 90.0], "MinCost": [1.0, 1.0]}))
        self.assertTrue(self.wait(lambda: self.warned("has 1 values for 2 points")), "no warning for lengths")
        self.pub.publish(discs([(math.nan, 0.0), (-0.5, 0.0)], [0.2, -0.1], [100.0, 100.0], [1.0, 1.0]))
        self.assertTrue(self.wait(lambda: self.warned("NaN/inf coordinate")), "no warning for a NaN point")
        self.assertTrue(self.warned("negative InflationRadius"))

        # The layer still works after bad input.
        later = discs([(-0.5, 0.5)], [0.2], [120.0], [30.0])
        with self.grid.lock:
            later_cells = self.expected_disc((-0.5, 0.5), 0.2, 120.0, 30.0)
        self.assertTrue(self.wait(lambda: all(self.grid.data[j, i] in v for (i, j), v in later_cells.items()),
                                  republish=later))

        # The window rolls with the robot; the disc stays on its world cells.
        origin = (self.grid.info.origin.position.x, self.grid.info.origin.position.y)
        self.tf.sendTransform([transform("odom", "base_footprint", (1.6, 0.3, 0.0)),
                               transform("base_footprint", "road_frame", ROAD)])

        def moved_and_kept() -> bool:
            o = self.grid.info.origin.position
            if abs(o.x - origin[0]) < 0.3:
                return False
            cells = self.expected_disc((-0.5, 0.5), 0.2, 120.0, 30.0)
            return all(0 <= i < self.grid.info.width and 0 <= j < self.grid.info.height
                       and self.grid.data[j, i] in v for (i, j), v in cells.items())
        self.assertTrue(self.wait(moved_and_kept), "the disc did not stay at its world position")

        # reset: the layer forgets everything.
        rospy.wait_for_service(NODE + "/costmap/dynamic_layer/reset", timeout=10.0)
        response = rospy.ServiceProxy(NODE + "/costmap/dynamic_layer/reset", Trigger)()
        self.assertTrue(response.success)
        self.assertTrue(self.wait(lambda: int((self.grid.data >= 0).sum()) == 0), "reset did not clear the layer")


if __name__ == "__main__":
    rostest.rosrun("dynamic_cost_layer", "rt_dynamic_layer", DynamicLayerTest)
