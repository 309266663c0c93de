"""The rasterised circle against brute force; the map goal on synthetic road grids against the
analytic crossing of the circle with the road."""
from __future__ import annotations

import math

import numpy as np
import pytest
from posefinder.geometry import Pose2D
from posefinder.map_goal import Grid, cluster_means, map_goal, midpoint_circle


@pytest.mark.parametrize("r", [1, 5, 17, 80])
def test_midpoint_circle_against_brute_force(r: int) -> None:
    cells = midpoint_circle(r)
    dist = np.hypot(cells[:, 0], cells[:, 1])
    assert np.all(np.abs(dist - r) <= 0.75)
    as_set = {tuple(c) for c in cells}
    for x, y in list(as_set):  # eight-fold symmetry
        for m in ((y, x), (-x, y), (x, -y)):
            assert m in as_set
    # a closed ring: every ray from the centre meets a cell of it (within one cell)
    for a in np.linspace(0, 2 * math.pi, 720, endpoint=False):
        ray = np.array([r * math.cos(a), r * math.sin(a)])
        assert np.min(np.max(np.abs(cells - ray), axis=1)) <= 1.0


def test_cluster_means_split_on_gaps() -> None:
    pts = np.array([[0.0, 0.0], [0.1, 0.0], [3.0, 0.0], [3.2, 0.0]])
    means = cluster_means(pts, np.arange(4.0), 1.0)
    assert [tuple(m) for m in means] == [pytest.approx((0.05, 0.0)), pytest.approx((3.1, 0.0))]


W = 0.9   # lane width


def road_grid(centre_line, res: float = 0.025, extent: float = 8.0, extras=()) -> Grid:
    """Occupied cells (100) of the three markings of a road whose middle is `centre_line(t)` -> (x, y,
    heading), t in metres of arc, the outer ones at ±W, the middle dashed 0.4 / 0.4; plus `extras`
    (x, y, radius) discs (roadside objects, obstacles). Everything else 0."""
    n = int(2 * extent / res)
    data = np.zeros((n, n), dtype=np.int16)
    origin = Pose2D(-extent, -extent, 0.0)

    def mark(x: float, y: float, r: float = 0.025) -> None:
        i0, i1 = int((y - r + extent) / res), int((y + r + extent) / res)
        j0, j1 = int((x - r + extent) / res), int((x + r + extent) / res)
        data[max(i0, 0):min(i1 + 1, n), max(j0, 0):min(j1 + 1, n)] = 100

    for t in np.arange(-extent, 3 * extent, res / 2):
        x, y, h = centre_line(t)
        for side in (W, -W):
            mark(x - side * math.sin(h), y + side * math.cos(h))
        if (t % 0.8) < 0.4:
            mark(x, y)
    for x, y, r in extras:
        mark(x, y, r)
    return Grid(data, res, origin)


def straight(t: float) -> tuple[float, float, float]:
    return t, 0.0, 0.0


def arc(radius: float):
    """A left curve starting at the origin heading +x, its middle of `radius`; straight before t = 0."""
    def line(t: float) -> tuple[float, float, float]:
        if t < 0:
            return t, 0.0, 0.0
        a = t / radius
        return radius * math.sin(a), radius * (1 - math.cos(a)), a
    return line


ROBOT = Pose2D(0.0, -W / 2, 0.0)   # on the right lane's centre


def goal_of(grid: Grid, robot: Pose2D = ROBOT, radius: float = 3.0):
    return map_goal(grid, robot, radius, 50, math.radians(120), 0.1, W)


def test_straight_road_gives_its_middle_on_the_circle_and_its_direction() -> None:
    g = goal_of(road_grid(straight))
    assert g is not None
    # the circle of 3 m around (0, -W/2) meets the middle line y = 0 at x = sqrt(9 - (W/2)^2)
    assert (g.x, g.y) == pytest.approx((math.sqrt(9 - (W / 2) ** 2), 0.0), abs=0.05)
    assert g.yaw == pytest.approx(0.0, abs=0.03)


def test_curved_road_analytic_crossing() -> None:
    """Middle of r = 5 m: the right marking's crossing with the 3 m circle around the robot (bisection
    on the arc), moved one lane width across: the middle line at that arc length."""
    line = arc(5.0)
    g = goal_of(road_grid(line))
    assert g is not None

    def right_marking(t: float) -> tuple[float, float]:
        x, y, h = line(t)
        return x + W * math.sin(h), y - W * math.cos(h)

    def dist(t: float) -> float:
        x, y = right_marking(t)
        return math.hypot(x - ROBOT.x, y - ROBOT.y) - 3.0

    lo, hi = 0.0, 6.0
    for _ in range(60):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if dist(mid) < 0 else (lo, mid)
    x, y, h = line(lo)
    # the direction comes from the two markings' crossings as if the road were straight there: in a
    # curve of r = 5 m that errs by a few degrees, i.e. a few cm one lane width across
    assert math.hypot(g.x - x, g.y - y) < 0.06
    assert g.yaw == pytest.approx(h, abs=0.1)


def test_roadside_objects_do_not_pull_the_goal() -> None:
    clean = goal_of(road_grid(straight))
    x = clean.x
    with_objects = goal_of(road_grid(straight, extras=[(x, W + 0.5, 0.1), (x, -W - 0.3, 0.1)]))
    assert with_objects is not None
    assert (with_objects.x, with_objects.y) == pytest.approx((clean.x, clean.y), abs=0.03)


def test_an_obstacle_on_the_road_at_the_circle_gives_no_map_goal() -> None:
    x = goal_of(road_grid(straight)).x
    assert goal_of(road_grid(straight, extras=[(x, -W / 2, 0.15)])) is None


def test_no_road_in_the_field_of_view_or_below_the_threshold() -> None:
    grid = road_grid(straight)
    assert goal_of(grid, Pose2D(0.0, -W / 2, math.pi / 2)) is None       # facing across the road
    faint = Grid(np.where(grid.data > 0, 40, 0).astype(np.int16), grid.resolution, grid.origin)
    assert goal_of(faint) is None                                          # below MapCostThresh
    one_edge = road_grid(straight)
    one_edge.data[: one_edge.height // 2 + int(0.2 / one_edge.resolution), :] = 0   # only y > 0.2 left
    assert goal_of(one_edge) is None                                       # a single marking is no road
    backwards = goal_of(grid, Pose2D(6.0, -W / 2, math.pi))
    assert backwards is not None and abs(abs(backwards.yaw) - math.pi) < 0.03   # the direction driven
