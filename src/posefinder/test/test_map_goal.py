"""The rasterised circle against brute force; the map goal on synthetic grids."""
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


def test_map_goal_field_of_view_and_threshold() -> None:
    res = 0.1
    data = np.zeros((100, 100), dtype=np.int16)
    grid = Grid(data, res, Pose2D(-5.0, -5.0, 0.0))
    robot = Pose2D(0.0, 0.0, 0.0)
    assert map_goal(grid, robot, 3.0, 50, math.radians(120), 0.5) is None
    ring = midpoint_circle(30) + 50  # the robot's cell is (50, 50), its centre (0.05, 0.05)
    data[ring[:, 1], ring[:, 0]] = 40  # below the threshold
    data[50, 80] = 100   # 3 m ahead
    data[50, 20] = 100   # 3 m behind: outside the field of view
    g = map_goal(grid, robot, 3.0, 50, math.radians(120), 0.5)
    assert g is not None and g.cells == 1
    assert (g.x, g.y) == pytest.approx((3.05, 0.05), abs=1e-9)
    turned = map_goal(grid, Pose2D(0.0, 0.0, math.pi), 3.0, 50, math.radians(120), 0.5)
    assert turned is not None and turned.x == pytest.approx(-2.95)
