"""The MarkFreeSpace algorithm without ROS: points from the road lines and the scan, and the cost
discs for the dynamic cost layer.

Frames: everything here is in one frame (base_footprint, x forward, y left); the node does the
time synchronisation and transforms before calling these functions.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

# The names of the dynamic cost layer's channels, in the order the cloud carries them.
CHANNELS = ("InflationRadius", "MaxCost", "MinCost")


@dataclass
class Params:
    """The node's tuning knobs (thesis table 4.2) with the original defaults."""

    MaxCost: float = 150.0  # cost at the left border, 0..254
    MinCost: float = 20.0  # cost at the rim of the left inflation, 0..254 (below the planner's neutral 50)
    LeftInflation: float = 0.5  # fraction of the right lane the left inflation reaches into, 0..1
    RightRemoval: float = 0.4  # fraction of the right lane width cleared around the right border, 0..1
    ObstacleRemoval: float = 1.2  # radius of the cost-free zone around obstacles on the road [m], 0..2
    ObstacleApproach: float = 1.5  # how far that zone reaches back along the road towards the robot [m], 0..5
    LineExtension: float = 1.0  # how far beyond its detected end a line tells obstacles on the right lane [m], 0..3
    InflPointDistance: float = 0.0  # spacing of inflated left-border points [m], 0 = only the last point
    ClearPointDistance: float = 0.5  # spacing of clearing points [m], 0 = only the last point
    OffRoadCost: float = 200.0  # cost of the band right of the right border, 0..253 (0 = no band)
    OffRoadWidth: float = 1.0  # width of that band [m]
    sample_step: float = 0.05  # spacing of the points sampled on each road line [m]


@dataclass
class Line:
    """A road line: y = sum(coefficients[i] * x**i), valid for x in [x_min, x_max]."""

    coefficients: Sequence[float] = ()
    x_min: float = 0.0
    x_max: float = 0.0
    valid: bool = False

    def y(self, x: np.ndarray) -> np.ndarray:
        coefficients = np.asarray(self.coefficients, dtype=float)
        return np.polynomial.polynomial.polyval(np.asarray(x, dtype=float), coefficients)

    def slope(self, x: np.ndarray) -> np.ndarray:
        coefficients = np.asarray(self.coefficients, dtype=float)
        return np.polynomial.polynomial.polyval(np.asarray(x, dtype=float),
                                                np.polynomial.polynomial.polyder(coefficients))

    def left_normal(self, x: np.ndarray) -> np.ndarray:
        """Unit normals (N×2) pointing to the left of travel (+y side) at x."""
        k = self.slope(x)
        return np.column_stack([-k, np.ones_like(k)]) / np.hypot(k, 1.0)[:, None]

    def covers(self, x: np.ndarray, extension: float = 0.0) -> np.ndarray:
        x = np.asarray(x, dtype=float)
        return (x >= self.x_min) & (x <= self.x_max + extension)

    def y_ahead(self, x: np.ndarray) -> np.ndarray:
        """y on the line, and beyond x_max on its tangent there (a polynomial bends off past its data)."""
        x = np.asarray(x, dtype=float)
        end = np.minimum(x, self.x_max)
        return self.y(end) + self.slope(end) * (x - end)

    def left_normal_ahead(self, x: np.ndarray) -> np.ndarray:
        """left_normal, beyond x_max the one at x_max (of the tangent `y_ahead` follows)."""
        return self.left_normal(np.minimum(np.asarray(x, dtype=float), self.x_max))


@dataclass
class Road:
    """The parts of carolo_msgs/Road that MarkFreeSpace uses."""

    found: bool = False
    left: Line = field(default_factory=Line)
    middle: Line = field(default_factory=Line)
    right: Line = field(default_factory=Line)
    lane_width_left: float = 0.0
    lane_width_right: float = 0.0


@dataclass
class Discs:
    """Cost discs for the dynamic cost layer: marking discs first, clearing discs (MaxCost 0) last."""

    xy: np.ndarray  # (N, 2)
    radius: np.ndarray  # (N,)
    max_cost: np.ndarray  # (N,)
    min_cost: np.ndarray  # (N,)

    @staticmethod
    def empty() -> Discs:
        return Discs(np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0))

    def __len__(self) -> int:
        return len(self.radius)

    def extend(self, xy: np.ndarray, radius: float, max_cost: float, min_cost: float) -> Discs:
        n = len(xy)
        return Discs(
            np.vstack([self.xy, np.asarray(xy, dtype=float).reshape(-1, 2)]),
            np.concatenate([self.radius, np.full(n, radius)]),
            np.concatenate([self.max_cost, np.full(n, max_cost)]),
            np.concatenate([self.min_cost, np.full(n, min_cost)]),
        )


def line_problem(name: str, line: Line) -> str | None:
    """Why a line marked valid cannot be used, or None."""
    if not line.valid:
        return None
    coefficients = np.asarray(line.coefficients, dtype=float)
    if coefficients.size == 0:
        return f"{name} is valid but has no coefficients"
    if not np.all(np.isfinite(coefficients)):
        return f"{name} has a NaN/inf coefficient {list(coefficients)}"
    if not (math.isfinite(line.x_min) and math.isfinite(line.x_max)) or line.x_min > line.x_max:
        return f"{name} has an invalid domain [{line.x_min}, {line.x_max}]"
    return None


def sanitize_road(road: Road) -> tuple[Road, list[str]]:
    """The road with unusable lines marked invalid, and the problems found (for warnings)."""
    problems: list[str] = []
    if not road.found:
        return road, ["road not found (found=false)"]
    lines = {}
    for name in ("left", "middle", "right"):
        line: Line = getattr(road, name)
        problem = line_problem(f"line {name}", line)
        if problem is not None:
            problems.append(problem)
            line = Line(line.coefficients, line.x_min, line.x_max, False)
        lines[name] = line
    widths_ok = all(math.isfinite(w) and w > 0.0 for w in (road.lane_width_left, road.lane_width_right))
    if not widths_ok:
        problems.append(
            f"lane widths left {road.lane_width_left}, right {road.lane_width_right} are not positive numbers"
        )
    clean = Road(road.found, lines["left"], lines["middle"], lines["right"], road.lane_width_left,
                 road.lane_width_right)
    return clean, problems


def widths_usable(road: Road) -> bool:
    return all(math.isfinite(w) and w > 0.0 for w in (road.lane_width_left, road.lane_width_right))


def sample_line(line: Line, step: float) -> np.ndarray:
    """Points on a valid line from x_min to x_max (both included), about `step` apart in x."""
    if not line.valid:
        return np.zeros((0, 2))
    span = line.x_max - line.x_min
    count = max(int(math.ceil(span / step - 1e-9)), 0) + 1 if step > 0 else 1
    xs = np.linspace(line.x_min, line.x_max, count) if count > 1 else np.array([line.x_max])
    return np.column_stack([xs, line.y(xs)])


def thin_from_end(points: np.ndarray, min_distance: float) -> np.ndarray:
    """Keeps the last point, then walking back every point at least min_distance from the last kept
    one; min_distance <= 0 keeps only the last point. Returns them in their original order."""
    if len(points) == 0:
        return points.reshape(0, 2)
    kept = [len(points) - 1]
    if min_distance > 0:
        for k in range(len(points) - 2, -1, -1):
            if np.hypot(*(points[k] - points[kept[-1]])) >= min_distance:
                kept.append(k)
    return points[sorted(kept)]


def on_right_lane(points: np.ndarray, middle: Line, right: Line, extension: float = 0.0) -> np.ndarray:
    """Mask of points strictly between the detected right border and middle line, inside both
    lines' domains extended by `extension` along their end tangents (`Line.y_ahead`). False
    everywhere if either line is missing."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    if not (middle.valid and right.valid) or len(points) == 0:
        return np.zeros(len(points), dtype=bool)
    x, y = points[:, 0], points[:, 1]
    inside_domain = middle.covers(x, extension) & right.covers(x, extension)
    return inside_domain & (y > right.y_ahead(x)) & (y < middle.y_ahead(x))


def marking_points(road: Road, step: float) -> np.ndarray:
    """Points for the obstacle layer (NavPointData): the left and right borders. The dashed middle
    line is left out: it must stay crossable for overtaking."""
    if not road.found:
        return np.zeros((0, 2))
    return np.vstack([sample_line(road.left, step), sample_line(road.right, step)])


def slam_road_points(road: Road, step: float) -> np.ndarray:
    """Road points for SLAM: all three markings."""
    if not road.found:
        return np.zeros((0, 2))
    return np.vstack([sample_line(line, step) for line in (road.left, road.middle, road.right)])


def scan_points(ranges: Sequence[float], angle_min: float, angle_increment: float, range_min: float,
                range_max: float) -> tuple[np.ndarray, int]:
    """Cartesian points (scan frame) of the valid beams, and the number of invalid beams (NaN,
    inf, outside [range_min, range_max])."""
    r = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(len(r))
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(r) & (r >= range_min) & (r <= range_max)
    points = np.column_stack([r[valid] * np.cos(angles[valid]), r[valid] * np.sin(angles[valid])])
    return points, int(len(r) - valid.sum())


def transform_points(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """Applies a 4x4 homogeneous transform to planar points (z = 0); returns x, y, z."""
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    homogeneous = np.column_stack([points, np.zeros(len(points)), np.ones(len(points))])
    return (homogeneous @ np.asarray(matrix, dtype=float).T)[:, :3]


OFFROAD_MARGIN = 0.05  # m between the right border's centre line and the off-road band


def dynamic_discs(road: Road, obstacles: np.ndarray, params: Params) -> Discs:
    """The dynamic cost layer's discs:
    - left border, thinned by InflPointDistance: radius laneWidthLeft + laneWidthRight * LeftInflation,
      cost MaxCost falling to MinCost;
    - off the road right of the right border, thinned by ClearPointDistance: a band OffRoadWidth wide
      at OffRoadCost (above the left lane's MaxCost: passing an obstacle beyond the right border, where
      no detected marking blocks the way yet, costs more than passing on the left lane);
    - right border, thinned by ClearPointDistance: radius laneWidthRight * RightRemoval, cleared;
    - lidar points on the right lane (between the detected right border and middle line), thinned by
      ClearPointDistance (up to LineExtension beyond the lines' detected ends, along their end
      tangents: in a curve the camera sees the lines only 1-2 m ahead, the lidar the obstacle earlier),
      radius ObstacleRemoval, cleared, the disc moved left so that it ends at the
      right border (it opens the left lane for passing, never the off-road side); each zone repeated
      every ClearPointDistance back along the right border up to ObstacleApproach before it, at the
      same distance from the border, so that the lane change can begin that far before the obstacle.
    Clearing discs come last so that nothing painted after them overrides them."""
    discs = Discs.empty()
    if not road.found or not widths_usable(road):
        return discs
    left = thin_from_end(sample_line(road.left, params.sample_step), params.InflPointDistance)
    discs = discs.extend(left, road.lane_width_left + road.lane_width_right * params.LeftInflation,
                         params.MaxCost, params.MinCost)
    right = thin_from_end(sample_line(road.right, params.sample_step), params.ClearPointDistance)
    if params.OffRoadCost > 0 and params.OffRoadWidth > 0 and len(right) > 0:
        band_radius = params.OffRoadWidth / 2
        centres = right - road.right.left_normal(right[:, 0]) * (band_radius + OFFROAD_MARGIN)
        discs = discs.extend(centres, band_radius, params.OffRoadCost, params.OffRoadCost)
    discs = discs.extend(right, road.lane_width_right * params.RightRemoval, 0.0, 0.0)
    obstacles = np.asarray(obstacles, dtype=float).reshape(-1, 2)
    on_road = obstacles[on_right_lane(obstacles, road.middle, road.right, params.LineExtension)]
    if len(on_road) > 0 and params.ObstacleRemoval > 0:
        zones = zones_inside_road(thin_from_end(on_road, params.ClearPointDistance), road.right, params.ObstacleRemoval)
        zones = np.vstack([zones, approach_zones(zones, road.right, params)])
        discs = discs.extend(zones, params.ObstacleRemoval, 0.0, 0.0)
    return discs


APPROACH_STEP = 0.01  # m between the border samples the zones' foot points and arcs are measured on


def approach_zones(zones: np.ndarray, right: Line, params: Params) -> np.ndarray:
    """Copies of the obstacle zones every ClearPointDistance (ObstacleApproach when that is 0) back
    along the right border, up to ObstacleApproach of arc length before each, at each zone's distance
    from the border; none before the border's detected domain.

    The zone around an obstacle alone opened the left lane about 1 m before it: the plan changed lanes
    there, and at 1.2 m/s the robot could not turn in time in a curve and stood in front of the obstacle
    (issue 14); a lane change at that speed takes about 2.5 m."""
    if params.ObstacleApproach <= 0 or len(zones) == 0:
        return np.zeros((0, 2))
    border = sample_line(right, APPROACH_STEP)
    if len(border) < 2:
        return np.zeros((0, 2))
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(border, axis=0).T))])
    nearest = np.argmin(np.linalg.norm(zones[:, None, :] - border[None, :, :], axis=2), axis=1)
    step = params.ClearPointDistance if params.ClearPointDistance > 0 else params.ObstacleApproach
    back = np.arange(1, int(math.floor(params.ObstacleApproach / step + 1e-9)) + 1) * step
    copies = []
    for zone, k in zip(zones, nearest, strict=True):
        lateral = float(np.dot(zone - border[k], right.left_normal(border[k:k + 1, 0])[0]))
        s = arc[k] - back
        s = np.maximum(s[s >= -1e-6], 0.0)  # a copy at the border's start survives the arc's rounding
        x = np.interp(s, arc, border[:, 0])
        copies.append(np.column_stack([x, right.y(x)]) + right.left_normal(x) * lateral)
    return np.vstack(copies) if copies else np.zeros((0, 2))


def zones_inside_road(points: np.ndarray, right: Line, radius: float) -> np.ndarray:
    """Clearing-zone centres: each point moved left along the right border's normal until a disc of
    `radius` around it stays left of the border's tangent there (beyond the border's detected end,
    the tangent at the end)."""
    x = points[:, 0]
    normal = right.left_normal_ahead(x)
    border = np.column_stack([x, right.y_ahead(x)])
    lateral = np.einsum("ij,ij->i", points - border, normal)
    return points + normal * np.maximum(radius - lateral, 0.0)[:, None]


def cost_warnings(params: Params) -> list[str]:
    """Warnings about accepted values that defeat the purpose (the order MinCost <= MaxCost is a
    hard constraint, checked by markfreespace.params)."""
    if params.MinCost >= 50:
        return [f"MinCost {params.MinCost:g} is not below the planner's neutral cost 50"]
    return []
