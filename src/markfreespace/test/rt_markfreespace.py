#!/usr/bin/env python3
"""rostest: markfreespace fed a straight road and a scan of a box on the right lane.

Checks the three outputs point by point against the geometry, that bad inputs (found=false road,
an all-NaN scan) give warnings while the node keeps running, and a dynamic_reconfigure change."""
from __future__ import annotations

import math
import threading
import time
import unittest
from pathlib import Path

import dynamic_reconfigure.client
import numpy as np
import rospkg
import rospy
import rostest
import tf2_ros
from carolo_course.config import load_robot_config
from geometry_msgs.msg import TransformStamped
from rosgraph_msgs.msg import Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud, PointCloud2

from carolo_msgs.msg import Road, RoadLine

ROBOT = load_robot_config(Path(rospkg.RosPack().get_path("carolo_description")) / "config" / "arlobot.yaml")
# hokuyo_link in base_footprint as the URDF chains it (base_link at base_z, no rotation)
LIDAR_X, LIDAR_Z = ROBOT.geometry.lidar_x, ROBOT.geometry.base_z + ROBOT.geometry.lidar_z
BOX_X, BOX_HALF_WIDTH = 1.2, 0.1  # face of a box in base_footprint, on the right-lane centre
BEAMS, ANGLE_MIN = ROBOT.lidar.samples, ROBOT.lidar.angle_min
INCREMENT = (ROBOT.lidar.angle_max - ROBOT.lidar.angle_min) / (BEAMS - 1)
X_MIN, X_MAX, STEP = 0.2, 2.0, 0.05
OFFSETS = {"lineLeft": 1.35, "lineMiddle": 0.45, "lineRight": -0.45}


def road_msg(found: bool = True) -> Road:
    msg = Road()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = "base_footprint"
    msg.found = found
    for name, offset in OFFSETS.items():
        line = RoadLine(coefficients=[offset], x_min=X_MIN, x_max=X_MAX, confidence=1.0, valid=True)
        setattr(msg, name, line)
    msg.laneWidthLeft = msg.laneWidthRight = 0.9
    return msg


def box_ranges() -> list[float]:
    ranges = []
    for i in range(BEAMS):
        a = ANGLE_MIN + i * INCREMENT
        along = BOX_X - LIDAR_X
        if math.cos(a) > 0 and abs(along * math.tan(a)) <= BOX_HALF_WIDTH:
            ranges.append(along / math.cos(a))
        else:
            ranges.append(math.inf)
    return ranges


def scan_msg(ranges: list[float]) -> LaserScan:
    msg = LaserScan()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = "hokuyo_link"
    msg.angle_min, msg.angle_max, msg.angle_increment = ANGLE_MIN, ROBOT.lidar.angle_max, INCREMENT
    msg.range_min, msg.range_max = ROBOT.lidar.range_min, ROBOT.lidar.range_max
    msg.ranges = ranges
    return msg


def xyz(cloud: PointCloud2) -> np.ndarray:
    return np.array(list(point_cloud2.read_points(cloud, ("x", "y", "z"))), dtype=float).reshape(-1, 3)


def line_samples(offset: float) -> np.ndarray:
    xs = np.linspace(X_MIN, X_MAX, round((X_MAX - X_MIN) / STEP) + 1)
    return np.column_stack([xs, np.full(len(xs), offset)])


def assert_same_points(case: unittest.TestCase, actual: np.ndarray, expected: np.ndarray,
                       tol: float = 1e-4) -> None:
    """Equal as sets of points (the clouds are float32: sort on rounded coordinates)."""
    case.assertEqual(len(actual), len(expected))
    order_a = np.lexsort(np.round(actual, 3).T[::-1])
    order_e = np.lexsort(np.round(expected, 3).T[::-1])
    np.testing.assert_allclose(actual[order_a], expected[order_e], atol=tol)


class Latest:
    def __init__(self, topic: str, kind) -> None:
        self.lock = threading.Lock()
        self.messages: list = []
        rospy.Subscriber(topic, kind, self._store, queue_size=20)

    def _store(self, msg) -> None:
        with self.lock:
            self.messages.append(msg)

    def clear(self) -> None:
        with self.lock:
            self.messages = []

    def last(self):
        with self.lock:
            return self.messages[-1] if self.messages else None


class MarkFreeSpaceTest(unittest.TestCase):
    def setUp(self) -> None:
        rospy.init_node("rt_markfreespace", anonymous=True)
        self.broadcaster = tf2_ros.StaticTransformBroadcaster()
        transforms = []
        for parent, child, x, z, yaw in (("odom", "base_footprint", 1.0, 0.0, 0.4),
                                         ("base_footprint", "hokuyo_link", LIDAR_X, LIDAR_Z, 0.0)):
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id, t.child_frame_id = parent, child
            t.transform.translation.x, t.transform.translation.z = x, z
            t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
            transforms.append(t)
        self.broadcaster.sendTransform(transforms)
        self.road_pub = rospy.Publisher("roadDetection/road", Road, queue_size=2)
        self.scan_pub = rospy.Publisher("scan_filtered", LaserScan, queue_size=2)
        self.nav = Latest("NavPointData", PointCloud2)
        self.slam = Latest("RoadPointCloud2", PointCloud2)
        self.points = Latest("points", PointCloud)
        self.warnings = Latest("/rosout", Log)

    def feed_until(self, condition, road: Road | None, ranges: list[float], timeout: float = 15.0) -> bool:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if road is not None:
                road.header.stamp = rospy.Time.now()
                self.road_pub.publish(road)
            self.scan_pub.publish(scan_msg(ranges))
            if condition():
                return True
            rospy.sleep(0.1)
        return False

    def node_warned(self, text: str):
        def check() -> bool:
            with self.warnings.lock:
                return any(m.level == Log.WARN and m.name == "/markfreespace" and text in m.msg
                           for m in self.warnings.messages)
        return check

    def test_outputs_bad_inputs_and_reconfigure(self) -> None:
        deadline = time.monotonic() + 20.0
        while (self.scan_pub.get_num_connections() == 0 or self.road_pub.get_num_connections() == 0) \
                and time.monotonic() < deadline:
            rospy.sleep(0.05)
        ranges = box_ranges()
        lidar_beams = [i for i, r in enumerate(ranges) if math.isfinite(r)]
        self.assertGreater(len(lidar_beams), 10)
        all_three = lambda: all(s.last() is not None for s in (self.nav, self.slam, self.points))  # noqa: E731
        self.assertTrue(self.feed_until(all_three, road_msg(), ranges), "no output on all three topics")

        # NavPointData: the two borders, nothing from the lidar.
        nav = self.nav.last()
        self.assertEqual(nav.header.frame_id, "base_footprint")
        expected_nav = np.vstack([line_samples(1.35), line_samples(-0.45)])
        assert_same_points(self, xyz(nav)[:, :2], expected_nav)

        # RoadPointCloud2: lidar points in base_footprint (the box face at x = 1.2) + all three lines.
        slam = xyz(self.slam.last())
        lidar = np.array([[LIDAR_X + ranges[i] * math.cos(ANGLE_MIN + i * INCREMENT),
                           ranges[i] * math.sin(ANGLE_MIN + i * INCREMENT), LIDAR_Z] for i in lidar_beams])
        road_points = np.vstack([np.column_stack([line_samples(o), np.zeros(len(line_samples(o)))])
                                 for o in OFFSETS.values()])
        assert_same_points(self, slam, np.vstack([lidar, road_points]))

        # points: one inflated left point (the last), an off-road band right of the right border
        # every 0.5 m, right border cleared every 0.5 m, one cost-free zone on the box (its face is
        # 0.2 m wide, less than ClearPointDistance), moved left until its rim touches the right border.
        cloud = self.points.last()
        self.assertEqual([c.name for c in cloud.channels], ["InflationRadius", "MaxCost", "MinCost"])
        radius, max_cost, min_cost = (np.array(c.values) for c in cloud.channels)
        centres = np.array([[p.x, p.y] for p in cloud.points])
        marking = max_cost > 0
        band = max_cost == 200.0
        self.assertEqual(int((marking & ~band).sum()), 1)
        left_disc = marking & ~band
        np.testing.assert_allclose(centres[left_disc][0], [2.0, 1.35], atol=1e-4)
        self.assertAlmostEqual(radius[left_disc][0], 0.9 + 0.9 * 0.5, places=5)
        self.assertEqual((max_cost[left_disc][0], min_cost[left_disc][0]), (150.0, 20.0))
        np.testing.assert_allclose(np.sort(centres[band][:, 0]), [0.5, 1.0, 1.5, 2.0], atol=1e-4)
        np.testing.assert_allclose(centres[band][:, 1], -0.45 - 0.05 - 0.5, atol=1e-4)
        np.testing.assert_allclose(radius[band], 0.5, atol=1e-5)
        self.assertTrue(np.all(np.flatnonzero(~marking) > np.flatnonzero(marking).max()), "clearing not last")
        right = ~marking & np.isclose(centres[:, 1], -0.45)
        np.testing.assert_allclose(np.sort(centres[right][:, 0]), [0.5, 1.0, 1.5, 2.0], atol=1e-4)
        np.testing.assert_allclose(radius[right], 0.9 * 0.4, atol=1e-5)
        # ... and its copies every ClearPointDistance 0.5 m back along the (straight) border, up to the
        # deployed ObstacleApproach 1.5 m, none before the border's detected start X_MIN
        zones = ~marking & ~right
        expected_x = [BOX_X - back for back in (1.5, 1.0, 0.5, 0.0) if BOX_X - back >= X_MIN - 1e-9]
        np.testing.assert_allclose(np.sort(centres[zones][:, 0]), expected_x, atol=1e-3)
        np.testing.assert_allclose(centres[zones][:, 1], -0.45 + 1.2, atol=1e-3)
        np.testing.assert_allclose(radius[zones], 1.2, atol=1e-5)
        self.assertTrue(np.all(min_cost[~marking] == 0))

        # Bad inputs: a lost road, then an all-NaN scan; warnings, and the node keeps publishing.
        self.slam.clear()
        self.assertTrue(self.feed_until(self.node_warned("road not found"), road_msg(found=False), ranges))
        lidar_only = lambda: self.slam.last() is not None and len(xyz(self.slam.last())) == len(lidar)  # noqa: E731
        self.assertTrue(self.feed_until(lidar_only, road_msg(found=False), ranges))
        self.assertTrue(self.feed_until(self.node_warned("no valid beam"), road_msg(), [math.nan] * BEAMS))

        # dynamic_reconfigure: inflated left points every 0.5 m.
        client = dynamic_reconfigure.client.Client("markfreespace", timeout=10)
        client.update_configuration({"InflPointDistance": 0.5})
        self.points.clear()

        def four_left_points() -> bool:
            last = self.points.last()
            return last is not None and sum(1 for v in last.channels[1].values if 0 < v < 200) == 4
        self.assertTrue(self.feed_until(four_left_points, road_msg(), ranges), "reconfigure not applied")
        last = self.points.last()
        costs = last.channels[1].values
        left = np.array([[p.x, p.y] for p, v in zip(last.points, costs, strict=True) if 0 < v < 200])
        np.testing.assert_allclose(np.sort(left[:, 0]), [0.5, 1.0, 1.5, 2.0], atol=1e-4)

        # A request inside the .cfg's ranges but with MinCost above MaxCost: rejected, the old values stay.
        answer = client.update_configuration({"MaxCost": 30, "MinCost": 60})
        self.assertEqual((answer["MaxCost"], answer["MinCost"], answer["InflPointDistance"]), (150, 20, 0.5))
        self.assertTrue(self.feed_until(self.node_warned("reconfigure rejected: parameter 'MinCost'"), None, ranges))
        self.points.clear()
        self.assertTrue(self.feed_until(four_left_points, road_msg(), ranges), "old values not kept")
        left_costs = [v for v in self.points.last().channels[1].values if 0 < v < 200]
        self.assertEqual(set(left_costs), {150.0})


if __name__ == "__main__":
    rostest.rosrun("markfreespace", "rt_markfreespace", MarkFreeSpaceTest)
