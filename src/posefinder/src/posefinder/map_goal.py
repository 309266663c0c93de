"""Goals from an occupancy grid (the thesis's §4.3.3): the cells on a rasterised circle around the
robot whose value exceeds a threshold, inside a forward field of view, merged into clusters; unlike
the thesis (the mean of all clusters) the road must show as its two outer markings, so roadside
objects and obstacles on the road never pull the goal. No ROS."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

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
    """The road's middle where the circle crosses it and the road's direction there (map frame)."""

    x: float
    y: float
    yaw: float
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


def circle_hits(grid: Grid, robot: Pose2D, radius: float, cost_threshold: float,
                fov: float) -> tuple[np.ndarray, np.ndarray]:
    """Centres (map frame) and bearings of the grid cells above `cost_threshold` on the circle of
    `radius` metres around the robot within ±fov/2 of its heading."""
    empty = np.zeros((0, 2)), np.zeros(0)
    if grid.resolution <= 0 or grid.data.size == 0:
        return empty
    local = grid.origin.to_local(np.array([[robot.x, robot.y]]))[0] / grid.resolution
    centre = np.floor(local).astype(int)
    cells = midpoint_circle(int(round(radius / grid.resolution))) + centre
    inside = (cells[:, 0] >= 0) & (cells[:, 0] < grid.width) & (cells[:, 1] >= 0) & (cells[:, 1] < grid.height)
    cells = cells[inside]
    if cells.size == 0:
        return empty
    cells = cells[grid.data[cells[:, 1], cells[:, 0]] > cost_threshold]
    if cells.size == 0:
        return empty
    world = grid.origin.to_parent((cells + 0.5) * grid.resolution)
    bearing = np.array([wrap_angle(math.atan2(y - robot.y, x - robot.x) - robot.yaw) for x, y in world])
    keep = np.abs(bearing) <= fov / 2.0
    return world[keep], bearing[keep]


MARKING_WINDOW = 0.4    # m around a crossing whose cells give the marking's direction
MIN_ELONGATION = 10.0   # variance along / across a marking's cells: a line, not a box or post
MAX_SKEW = math.radians(15.0)   # the two outer markings' directions differ at most this much


def marking_direction(grid: Grid, point: np.ndarray, cost_threshold: float) -> float | None:
    """The direction (mod π) of the marking through `point`: the principal axis of the grid cells
    above `cost_threshold` within MARKING_WINDOW; None unless they form a line."""
    res = grid.resolution
    local = grid.origin.to_local(np.asarray(point, dtype=float).reshape(1, 2))[0] / res
    half = int(math.ceil(MARKING_WINDOW / res))
    c0, r0 = int(math.floor(local[0])) - half, int(math.floor(local[1])) - half
    rows = slice(max(r0, 0), min(r0 + 2 * half + 1, grid.height))
    cols = slice(max(c0, 0), min(c0 + 2 * half + 1, grid.width))
    # only the cells connected to the crossing: a roadside object beside the marking is not part of it
    labels, _ = ndimage.label(grid.data[rows, cols] > cost_threshold, structure=np.ones((3, 3)))
    r, c = np.nonzero(labels)
    cells = np.column_stack([c + cols.start, r + rows.start]).astype(float) + 0.5 - local
    distance = np.hypot(cells[:, 0], cells[:, 1]) * res
    if len(cells) == 0 or distance.min() > 2.0 * res:
        return None
    cells = cells[(labels[r, c] == labels[r[np.argmin(distance)], c[np.argmin(distance)]])
                  & (distance <= MARKING_WINDOW)]
    if len(cells) < 3:
        return None
    eigval, eigvec = np.linalg.eigh(np.cov(cells.T))
    if eigval[1] < MIN_ELONGATION * max(eigval[0], 1e-12):
        return None
    axis = eigvec[:, 1]
    return math.atan2(axis[1], axis[0]) + grid.origin.yaw


def road_crossing(grid: Grid, clusters: list[np.ndarray], robot: Pose2D, lane_width: float,
                  cost_threshold: float, tolerance: float) -> tuple[np.ndarray, float] | None:
    """The road's middle and direction from the marking clusters on the circle.

    A pair of clusters are the outer markings if both are line-like with nearly the same direction
    (`marking_direction`, within MAX_SKEW) and two lane widths apart across that direction (±
    tolerance). Between them only the middle marking (one lane width from either, ± tolerance) may
    lie: anything else is an obstacle or a false pair. The middle is the right marking's crossing
    moved one lane width across. Of several such pairs the one most nearly straight ahead; None if
    there is none."""
    directions = [marking_direction(grid, c, cost_threshold) for c in clusters]
    best: tuple[float, np.ndarray, float] | None = None
    for i in range(len(clusters)):
        for j in range(i + 1, len(clusters)):
            found = _road_of_pair(clusters, directions, i, j, robot, lane_width, tolerance)
            if found is None:
                continue
            middle, yaw = found
            ahead = abs(wrap_angle(math.atan2(middle[1] - robot.y, middle[0] - robot.x) - robot.yaw))
            if best is None or ahead < best[0]:
                best = (ahead, middle, yaw)
    return None if best is None else (best[1], best[2])


def _toward(angle: float, heading: float) -> float:
    """The line direction `angle` (mod π) pointing the way of `heading`."""
    return wrap_angle(angle) if math.cos(angle - heading) >= 0.0 else wrap_angle(angle + math.pi)


def _road_of_pair(clusters: list[np.ndarray], directions: list[float | None], i: int, j: int, robot: Pose2D,
                  lane_width: float, tolerance: float) -> tuple[np.ndarray, float] | None:
    if directions[i] is None or directions[j] is None:
        return None
    di, dj = _toward(directions[i], robot.yaw), _toward(directions[j], robot.yaw)
    if abs(wrap_angle(di - dj)) > MAX_SKEW:
        return None
    yaw = math.atan2(math.sin(di) + math.sin(dj), math.cos(di) + math.cos(dj))
    left = np.array([-math.sin(yaw), math.cos(yaw)])
    right_edge, left_edge = sorted((clusters[i], clusters[j]), key=lambda c: float(np.dot(c, left)))
    across = float(np.dot(left_edge - right_edge, left))
    if abs(across - 2.0 * lane_width) > tolerance:
        return None
    for k, c in enumerate(clusters):
        if k in (i, j):
            continue
        offset = float(np.dot(c - right_edge, left))
        if tolerance < offset < across - tolerance and abs(offset - lane_width) > tolerance:
            return None   # on the road, not the middle marking (nor a fragment of an outer one)
    return right_edge + lane_width * left, yaw


def map_goal(grid: Grid, robot: Pose2D, radius: float, cost_threshold: float, fov: float,
             reduction_radius: float, lane_width: float) -> MapGoalResult | None:
    """Where the road crosses the circle of `radius` metres around the robot (within ±fov/2 of its
    heading), from the grid cells above `cost_threshold`: the cells split into clusters (markings)
    where neighbours are more than `reduction_radius` apart, and the road is a pair of parallel
    line-like clusters two lane widths apart with only the middle marking between them
    (`road_crossing`, tolerance a fifth of a lane width); None if the map shows no such road there."""
    world, bearing = circle_hits(grid, robot, radius, cost_threshold, fov)
    if len(world) == 0:
        return None
    means = cluster_means(world, bearing, reduction_radius)
    found = road_crossing(grid, means, robot, lane_width, cost_threshold, 0.2 * lane_width)
    if found is None:
        return None
    middle, yaw = found
    return MapGoalResult(float(middle[0]), float(middle[1]), yaw, len(world), len(means))
