"""Goals from an occupancy grid (the thesis's §4.3.3): the cells on a rasterised circle around the
robot whose value exceeds a threshold, inside a forward field of view, merged into clusters. No ROS."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from posefinder.geometry import Pose2D, wrap_angle


@dataclass(frozen=True)
class Grid:
    """Row-major cells (height × width, values −1 unknown or 0..100) of `resolution` metres; the
    corner of cell (0, 0) at `origin` in the map frame."""

    data: np.ndarray
    resolution: float
    origin: Pose2D

    @property
    def height(self) -> int:
        return int(self.data.shape[0])

    @property
    def width(self) -> int:
        return int(self.data.shape[1])


def midpoint_circle(radius: int) -> np.ndarray:
    """Integer offsets (K×2, unique) of the midpoint (Bresenham) circle of `radius` cells: one
    octant is computed and mirrored into all eight."""
    if radius <= 0:
        return np.zeros((1, 2), dtype=int)
    octant = []
    x, y, err = radius, 0, 1 - radius
    while x >= y:
        octant.append((x, y))
        y += 1
        if err < 0:
            err += 2 * y + 1
        else:
            x -= 1
            err += 2 * (y - x) + 1
    o = np.array(octant, dtype=int)
    a, b = o[:, 0], o[:, 1]
    all8 = np.vstack([np.column_stack(p) for p in ((a, b), (b, a), (-b, a), (-a, b), (-a, -b), (-b, -a),
                                                     (b, -a), (a, -b))])
    return np.unique(all8, axis=0)


@dataclass(frozen=True)
class MapGoalResult:
    x: float
    y: float
    cells: int
    clusters: int


def cluster_means(points: np.ndarray, bearings: np.ndarray, radius: float) -> list[np.ndarray]:
    """Points in bearing order, split where consecutive points are farther apart than `radius`;
    the mean of every run."""
    order = np.argsort(bearings)
    pts = points[order]
    gaps = np.linalg.norm(np.diff(pts, axis=0), axis=1) > radius
    starts = np.concatenate([[0], np.flatnonzero(gaps) + 1, [len(pts)]])
    return [pts[a:b].mean(axis=0) for a, b in zip(starts[:-1], starts[1:], strict=True) if b > a]


def map_goal(grid: Grid, robot: Pose2D, radius: float, cost_threshold: float, fov: float,
             reduction_radius: float) -> MapGoalResult | None:
    """The mean of the cluster centres of the grid cells above `cost_threshold` on the circle of
    `radius` metres around the robot within ±fov/2 of its heading; None if no such cell."""
    if grid.resolution <= 0 or grid.data.size == 0:
        return None
    local = grid.origin.to_local(np.array([[robot.x, robot.y]]))[0] / grid.resolution
    centre = np.floor(local).astype(int)
    cells = midpoint_circle(int(round(radius / grid.resolution))) + centre
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < grid.width) & (cells[:, 1] >= 0) & (cells[:, 1] < grid.height)
    cells = cells[inside]
    if cells.size == 0:
        return None
    values = grid.data[cells[:, 1], cells[:, 0]]
    cells = cells[values > cost_threshold]
    if cells.size == 0:
        return None
    world = grid.origin.to_parent((cells + 0.5) * grid.resolution)
    bearing = np.array([wrap_angle(math.atan2(y - robot.y, x - robot.x) - robot.yaw) for x, y in world])
    keep = np.abs(bearing) <= fov / 2.0
    if not keep.any():
        return None
    means = cluster_means(world[keep], bearing[keep], reduction_radius)
    goal = np.mean(means, axis=0)
    return MapGoalResult(float(goal[0]), float(goal[1]), int(keep.sum()), len(means))
