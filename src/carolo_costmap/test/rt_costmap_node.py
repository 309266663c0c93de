#!/usr/bin/env python3
"""Integration test of costmap_node: a published LaserScan marks its hit cells and clears the free ones.

The test node publishes scans from a laser at a known pose (static tf) and rebuilds the grid from
<node>/costmap (full) and <node>/costmap_updates (partial). Expected cells come from the beam geometry.
"""
import math
import threading
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PolygonStamped, TransformStamped
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud2, PointField
from std_srvs.srv import Empty

BASE_X, BASE_Y = 1.013, 0.507  # odom -> base_footprint (off the cell boundaries)
LASER_DX, LASER_DZ = 0.1, 0.2  # base_footprint -> laser
LASER_X, LASER_Y = BASE_X + LASER_DX, BASE_Y
ANGLE_MIN, ANGLE_INC, BEAMS = -math.pi / 2, math.pi / 180, 181
RANGE_MAX = 2.5
WALL_HALF_ANGLE = 0.3  # beams within +-0.3 rad hit a "wall" at the given range, the others see nothing
TIMEOUT = 20.0


class GridMirror:
    """The costmap as seen by a subscriber: full grids plus applied partial updates."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.info = None
        self.data: list[int] = []
        self.updates = 0
        rospy.Subscriber("/costmap_node/costmap/costmap", OccupancyGrid, self.on_grid)
        rospy.Subscriber("/costmap_node/costmap/costmap_updates", OccupancyGridUpdate, self.on_update)

    def on_grid(self, msg: OccupancyGrid) -> None:
        with self.lock:
            self.info = msg.info
            self.data = list(msg.data)
            self.updates += 1

    def on_update(self, msg: OccupancyGridUpdate) -> None:
        with self.lock:
            if self.info is None:
                return
            width = self.info.width
            for row in range(msg.height):
                start = (msg.y + row) * width + msg.x
                self.data[start:start + msg.width] = msg.data[row * msg.width:(row + 1) * msg.width]
            self.updates += 1

    def value_at(self, x: float, y: float) -> int | None:
        with self.lock:
            if self.info is None:
                return None
            res = self.info.resolution
            mx = int(math.floor((x - self.info.origin.position.x) / res))
            my = int(math.floor((y - self.info.origin.position.y) / res))
            if not (0 <= mx < self.info.width and 0 <= my < self.info.height):
                return None
            return self.data[my * self.info.width + mx]


def line_cells(c0: tuple[int, int], c1: tuple[int, int]) -> list[tuple[int, int]]:
    """The Bresenham cells from c0 to c1 (c1 excluded), in closed form."""
    (x0, y0), (x1, y1) = c0, c1
    dx, dy = x1 - x0, y1 - y0
    adx, ady = abs(dx), abs(dy)
    sx, sy = (1 if dx > 0 else -1), (1 if dy > 0 else -1)
    if adx >= ady:
        return [(x0 + sx * i, y0 + sy * ((i * ady + adx // 2) // adx)) for i in range(adx)]
    return [(x0 + sx * ((i * adx + ady // 2) // ady), y0 + sy * i) for i in range(ady)]


def wall_beams() -> list[int]:
    return [i for i in range(BEAMS) if abs(ANGLE_MIN + i * ANGLE_INC) <= WALL_HALF_ANGLE]


def inner_wall_beams() -> list[int]:
    """Wall beams away from the wall's edges, whose cells behind the wall no other beam's ray crosses."""
    return [i for i in wall_beams() if abs(ANGLE_MIN + i * ANGLE_INC) <= WALL_HALF_ANGLE - 0.1]


def beam_point(i: int, r: float) -> tuple[float, float]:
    a = ANGLE_MIN + i * ANGLE_INC
    return LASER_X + r * math.cos(a), LASER_Y + r * math.sin(a)


class ScanPublisher:
    def __init__(self) -> None:
        self.pub = rospy.Publisher("scan", LaserScan, queue_size=5)
        self.wall_range = 1.5
        self.frame = "laser"
        self.nan_beams = False
        rospy.Timer(rospy.Duration(0.1), self.publish)

    def is_nan_beam(self, i: int) -> bool:
        return self.nan_beams and i % 7 == 0 and i not in set(wall_beams())

    def publish(self, _event: object) -> None:
        scan = LaserScan()
        scan.header.stamp = rospy.Time.now()
        scan.header.frame_id = self.frame
        scan.angle_min = ANGLE_MIN
        scan.angle_increment = ANGLE_INC
        scan.angle_max = ANGLE_MIN + (BEAMS - 1) * ANGLE_INC
        scan.range_min = 0.05
        scan.range_max = RANGE_MAX
        wall = set(wall_beams())
        ranges = []
        for i in range(BEAMS):
            if i in wall:
                ranges.append(self.wall_range)
            elif self.is_nan_beam(i):
                ranges.append(float("nan"))
            else:
                ranges.append(float("inf"))
        scan.ranges = ranges
        self.pub.publish(scan)


def static_transform(parent: str, child: str, x: float, y: float, z: float) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = x, y, z
    t.transform.rotation.w = 1.0
    return t


class TestCostmapNode(unittest.TestCase):
    last_mismatch = ""

    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_costmap_node")
        cls.tf_broadcaster = tf2_ros.StaticTransformBroadcaster()
        cls.tf_broadcaster.sendTransform([
            static_transform("odom", "base_footprint", BASE_X, BASE_Y, 0.0),
            static_transform("base_footprint", "laser", LASER_DX, 0.0, LASER_DZ),
        ])
        cls.grid = GridMirror()
        cls.scans = ScanPublisher()

    def wait_for(self, condition, what: str) -> None:
        deadline = rospy.Time.now() + rospy.Duration(TIMEOUT)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            self.last_mismatch = "no grid received"
            if condition():
                return
            rospy.rostime.wallsleep(0.05)
        self.fail(f"timed out after {TIMEOUT} s waiting for {what}; last mismatch: {self.last_mismatch}")

    def cells_are(self, points: list[tuple[float, float]], predicate) -> bool:
        for x, y in points:
            v = self.grid.value_at(x, y)
            if v is None or not predicate(v):
                self.last_mismatch = f"cell at ({x:.3f}, {y:.3f}) holds {v}"
                return False
        return True

    def wall_state_ok(self, wall_range: float, old_range: float | None = None,
                      hidden_range: float | None = None) -> bool:
        """Hit cells lethal; every cell on the Bresenham line from the laser's cell to each beam's end
        cell (the hit, or range_max for beams without a hit) free, except next to a hit (inflation).
        NaN beams clear nothing. Hits of an older wall hidden behind this one (hidden_range) stay
        lethal and inflated, so cells next to them are not required free either."""
        info = self.grid.info
        if info is None:
            self.last_mismatch = "no grid received"
            return False

        def cell(x: float, y: float) -> tuple[int, int]:
            return (int(math.floor((x - info.origin.position.x) / info.resolution)),
                    int(math.floor((y - info.origin.position.y) / info.resolution)))

        beams = wall_beams()
        hit_cells = {cell(*beam_point(i, wall_range)) for i in beams}
        origin = cell(LASER_X, LASER_Y)
        free: set[tuple[int, int]] = set()
        for i in range(BEAMS):
            if self.scans.is_nan_beam(i):
                continue
            is_hit = i in set(beams)
            end = cell(*beam_point(i, wall_range if is_hit else RANGE_MAX))
            free.update(line_cells(origin, end))
            if not is_hit:
                free.add(end)
        lethal = set(hit_cells)
        if hidden_range is not None:
            lethal |= {cell(*beam_point(i, hidden_range)) for i in beams}
        free = {c for c in free
                if all(max(abs(c[0] - h[0]), abs(c[1] - h[1])) > 1 for h in lethal)}
        if old_range is not None:
            old_hits = {cell(*beam_point(i, old_range)) for i in beams}
            # Most old hit cells lie on a new ray; those must have been cleared.
            if len(old_hits & free) < len(old_hits) // 2:
                self.fail("test geometry: too few old hits on the new rays")
        return self.cells_have(hit_cells, 100) and self.cells_have(free, 0)

    def cells_have(self, cells: set[tuple[int, int]], value: int) -> bool:
        with self.grid.lock:
            info, data = self.grid.info, self.grid.data
            for mx, my in sorted(cells):
                v = data[my * info.width + mx] if 0 <= mx < info.width and 0 <= my < info.height else None
                if v != value:
                    self.last_mismatch = f"cell ({mx}, {my}) holds {v}, expected {value}"
                    return False
        return True

    def test_1_scan_marks_hits_and_clears_free_cells(self) -> None:
        self.scans.wall_range = 1.5
        self.wait_for(lambda: self.wall_state_ok(1.5), "the wall at 1.5 m marked and the rays cleared")
        # Behind the wall nothing was seen: unknown.
        behind = [beam_point(i, 2.2) for i in inner_wall_beams()]
        self.assertTrue(self.cells_are(behind, lambda v: v == -1))

    def test_2_moved_wall_clears_the_old_hits(self) -> None:
        self.scans.wall_range = 2.2
        self.wait_for(lambda: self.wall_state_ok(2.2, 1.5), "the old wall cells cleared and the new ones marked")

    def test_3_bad_scans_are_dropped_and_the_node_keeps_running(self) -> None:
        self.scans.frame = "no_such_frame"
        self.scans.wall_range = 1.0
        # Scans in an unknown frame must not change the grid; then good scans (with NaN beams) work again.
        start = self.grid.updates
        self.wait_for(lambda: self.grid.updates >= start + 3, "grid publications while bad scans arrive")
        self.assertTrue(self.wall_state_ok(2.2), self.last_mismatch)
        self.scans.frame = "laser"
        self.scans.nan_beams = True
        self.wait_for(lambda: self.wall_state_ok(1.0, hidden_range=2.2), "the wall at 1.0 m after the bad scans")
        # The wall at 2.2 m is now hidden behind the new one: its cells keep their last value.
        self.assertTrue(self.cells_are([beam_point(i, 2.2) for i in inner_wall_beams()], lambda v: v == 100))

    def test_4_clear_service(self) -> None:
        rospy.wait_for_service("/costmap_node/costmap/clear_costmaps", timeout=TIMEOUT)
        rospy.ServiceProxy("/costmap_node/costmap/clear_costmaps", Empty)()
        # The scans keep coming and re-mark the visible wall; the hidden old wall is forgotten (unknown).
        hidden = [beam_point(i, 2.2) for i in inner_wall_beams()]
        self.wait_for(lambda: self.wall_state_ok(1.0) and self.cells_are(hidden, lambda v: v == -1),
                      "the visible wall re-marked and the hidden one unknown after clearing")


    def test_5_road_cloud_marks_its_points(self) -> None:
        # Behind the robot, outside the laser's +-90 deg fan, so no scan ray clears them.
        road_base = [(-1.0 + 0.1 * k, -0.6) for k in range(6)] + [(-1.2, 0.4 + 0.1 * k) for k in range(5)]
        road_odom = [(BASE_X + x, BASE_Y + y) for x, y in road_base]
        pub = rospy.Publisher("road_points", PointCloud2, queue_size=2)
        fields_xyz = [PointField(n, 4 * i, PointField.FLOAT32, 1) for i, n in enumerate("xyz")]
        fields_xy = fields_xyz[:2]

        def publish(with_z: bool) -> None:
            header = rospy.Header(stamp=rospy.Time.now(), frame_id="base_footprint")
            if with_z:
                pub.publish(point_cloud2.create_cloud(header, fields_xyz, [(x, y, 0.0) for x, y in road_base]))
            else:
                pub.publish(point_cloud2.create_cloud(header, fields_xy, [(x + 0.05, y) for x, y in road_base]))

        # A cloud without z is dropped (warning); the well-formed one marks every point.
        self.wait_for(lambda: (publish(False), publish(True),
                               self.cells_are(road_odom, lambda v: v == 100))[-1],
                      "the road points marked")

    def test_6_footprint_polygon(self) -> None:
        msgs: list[PolygonStamped] = []
        sub = rospy.Subscriber("/costmap_node/costmap/footprint", PolygonStamped, msgs.append)
        self.wait_for(lambda: bool(msgs), "a footprint message")
        sub.unregister()
        corners = sorted((round(p.x, 3), round(p.y, 3)) for p in msgs[-1].polygon.points)
        expected = sorted((round(BASE_X + dx, 3), round(BASE_Y + dy, 3))
                          for dx, dy in ((0.12, 0.1), (0.12, -0.1), (-0.12, -0.1), (-0.12, 0.1)))
        self.assertEqual(msgs[-1].header.frame_id, "odom")
        self.assertEqual(corners, expected)


if __name__ == "__main__":
    rostest.rosrun("carolo_costmap", "rt_costmap_node", TestCostmapNode)
