"""Planar geometry of the PoseFinder: rigid poses, the least-squares circle and line fits and the
paths (lane centre estimates) the goals are walked along. No ROS here."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from carolo_course.geometry import wrap_angle

# The scatter matrix of (nearly) collinear points is singular: its eigenvalue ratio below this
# means a circle cannot be told from a line and the circle fit refuses.
COLLINEAR_EIGEN_RATIO = 1e-9
MAX_RADIUS = 1e6  # m; a larger fitted radius is numerically a line


@dataclass(frozen=True)
class Pose2D:
    """A planar pose: of the robot, of a frame or of a goal on a path (position and heading)."""

    x: float
    y: float
    yaw: float

    def to_parent(self, points: np.ndarray) -> np.ndarray:
        """Points (N×2) given in this pose's frame, expressed in the parent frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        pts = np.asarray(points, float).reshape(-1, 2)
        return np.column_stack([self.x + c * pts[:, 0] - s * pts[:, 1], self.y + s * pts[:, 0] + c * pts[:, 1]])

    def to_local(self, points: np.ndarray) -> np.ndarray:
        """Points (N×2) in the parent frame, expressed in this pose's frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        pts = np.asarray(points, float).reshape(-1, 2)
        dx, dy = pts[:, 0] - self.x, pts[:, 1] - self.y
        return np.column_stack([c * dx + s * dy, -s * dx + c * dy])

    def compose(self, child: Pose2D) -> Pose2D:
        """This pose ∘ child: child given in this frame, returned in the parent frame."""
        p = self.to_parent(np.array([[child.x, child.y]]))[0]
        return Pose2D(float(p[0]), float(p[1]), wrap_angle(self.yaw + child.yaw))

    @property
    def heading(self) -> np.ndarray:
        return np.array([math.cos(self.yaw), math.sin(self.yaw)])


def finite_points(points: np.ndarray) -> np.ndarray:
    """The rows of an N×2 array with both coordinates finite (NaN/inf rows dropped)."""
    pts = np.asarray(points, float).reshape(-1, 2)
    return pts[np.isfinite(pts).all(axis=1)]


@dataclass(frozen=True)
class Circle:
    cx: float
    cy: float
    r: float


@dataclass(frozen=True)
class Line:
    """A line through (px, py) with unit direction (dx, dy)."""

    px: float
    py: float
    dx: float
    dy: float


def fit_circle(points: np.ndarray, min_points: int = 3) -> Circle | None:
    """Bullock's least-squares circle fit; None for fewer than `min_points` distinct points or
    collinear ones (the centre would lie at infinity)."""
    pts = finite_points(points)
    if pts.shape[0] < max(3, min_points) or np.unique(pts, axis=0).shape[0] < 3:
        return None
    mean = pts.mean(axis=0)
    u, v = pts[:, 0] - mean[0], pts[:, 1] - mean[1]
    suu, svv, suv = float(u @ u), float(v @ v), float(u @ v)
    scatter = np.array([[suu, suv], [suv, svv]])
    eig = np.linalg.eigvalsh(scatter)
    if eig[1] <= 0.0 or eig[0] <= COLLINEAR_EIGEN_RATIO * eig[1]:
        return None
    rhs = 0.5 * np.array([float(u @ (u * u)) + float(u @ (v * v)), float(v @ (v * v)) + float(v @ (u * u))])
    uc, vc = np.linalg.solve(scatter, rhs)
    r2 = uc * uc + vc * vc + (suu + svv) / pts.shape[0]
    r = math.sqrt(r2)
    if not math.isfinite(r) or r > MAX_RADIUS:
        return None
    return Circle(float(uc + mean[0]), float(vc + mean[1]), r)


def fit_line(points: np.ndarray, min_points: int = 3) -> Line | None:
    """Ordinary least squares y = a + b·x in the points' frame, directed towards +x; None for
    fewer than `min_points` points or points without spread in x."""
    pts = finite_points(points)
    if pts.shape[0] < max(2, min_points):
        return None
    mean = pts.mean(axis=0)
    dxs = pts[:, 0] - mean[0]
    sxx = float(dxs @ dxs)
    span = float(np.ptp(pts, axis=0).max())
    if span <= 0.0 or sxx <= (1e-6 * span) ** 2 * pts.shape[0]:
        return None
    slope = float(dxs @ (pts[:, 1] - mean[1])) / sxx
    norm = math.hypot(1.0, slope)
    return Line(float(mean[0]), float(mean[1]), 1.0 / norm, slope / norm)


def transform_circle(c: Circle, pose: Pose2D) -> Circle:
    p = pose.to_parent(np.array([[c.cx, c.cy]]))[0]
    return Circle(float(p[0]), float(p[1]), c.r)


def transform_line(ln: Line, pose: Pose2D) -> Line:
    p = pose.to_parent(np.array([[ln.px, ln.py]]))[0]
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    return Line(float(p[0]), float(p[1]), c * ln.dx - s * ln.dy, s * ln.dx + c * ln.dy)


@dataclass(frozen=True)
class CirclePath:
    """Travel along a circle, counter-clockwise if `ccw` (the centre on the left)."""

    circle: Circle
    ccw: bool

    @staticmethod
    def along(circle: Circle, pose: Pose2D) -> CirclePath:
        """The circle travelled in the direction the pose is heading."""
        phi = math.atan2(pose.y - circle.cy, pose.x - circle.cx)
        tangent_ccw = np.array([-math.sin(phi), math.cos(phi)])
        return CirclePath(circle, bool(tangent_ccw @ pose.heading >= 0.0))

    def offset_right(self, d: float) -> CirclePath | None:
        """The parallel path `d` metres to the right of travel (negative: left); None if it
        would have no radius."""
        r = self.circle.r + (d if self.ccw else -d)
        if r <= 1e-3:
            return None
        return CirclePath(Circle(self.circle.cx, self.circle.cy, r), self.ccw)

    def transformed(self, pose: Pose2D) -> CirclePath:
        return CirclePath(transform_circle(self.circle, pose), self.ccw)

    def goal(self, x: float, y: float, dist: float, max_angle: float) -> Pose2D:
        """Walk from the projection of (x, y) by min(max_angle, dist / r) around the circle."""
        c = self.circle
        sign = 1.0 if self.ccw else -1.0
        phi = math.atan2(y - c.cy, x - c.cx) + sign * min(max_angle, dist / c.r)
        return Pose2D(c.cx + c.r * math.cos(phi), c.cy + c.r * math.sin(phi),
                      wrap_angle(phi + sign * math.pi / 2))

    def advance(self, x: float, y: float, px: float, py: float) -> float:
        """Arc length along the travel from the projection of (x, y) to that of (px, py), in (−πr, πr]."""
        c = self.circle
        sign = 1.0 if self.ccw else -1.0
        dphi = wrap_angle(math.atan2(py - c.cy, px - c.cx) - math.atan2(y - c.cy, x - c.cx))
        return sign * dphi * c.r

    def stations(self, x: float, y: float, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per point (N×2): the arc length along the travel from the projection of (x, y) to the
        point's projection, in (−πr, πr], and its offset from the circle, + to the left of travel."""
        c = self.circle
        sign = 1.0 if self.ccw else -1.0
        pts = np.asarray(points, float).reshape(-1, 2)
        phi = np.arctan2(pts[:, 1] - c.cy, pts[:, 0] - c.cx) - math.atan2(y - c.cy, x - c.cx)
        dphi = np.angle(np.exp(1j * phi))
        radial = np.hypot(pts[:, 0] - c.cx, pts[:, 1] - c.cy) - c.r
        return sign * dphi * c.r, -sign * radial

    def sample(self, x: float, y: float, length: float, step: float = 0.1) -> np.ndarray:
        c = self.circle
        sign = 1.0 if self.ccw else -1.0
        phi = math.atan2(y - c.cy, x - c.cx) + sign * np.arange(0.0, length + 1e-9, step) / c.r
        return np.column_stack([c.cx + c.r * np.cos(phi), c.cy + c.r * np.sin(phi)])


@dataclass(frozen=True)
class LinePath:
    """Travel along a line in the direction of its unit vector."""

    line: Line

    @staticmethod
    def along(line: Line, pose: Pose2D) -> LinePath:
        if np.array([line.dx, line.dy]) @ pose.heading < 0.0:
            line = Line(line.px, line.py, -line.dx, -line.dy)
        return LinePath(line)

    def offset_right(self, d: float) -> LinePath:
        ln = self.line
        return LinePath(Line(ln.px + d * ln.dy, ln.py - d * ln.dx, ln.dx, ln.dy))

    def transformed(self, pose: Pose2D) -> LinePath:
        return LinePath(transform_line(self.line, pose))

    def goal(self, x: float, y: float, dist: float, max_angle: float = math.inf) -> Pose2D:
        """The point ahead on the line at distance `dist` from (x, y) (its projection plus `dist`
        when the line is farther away than that)."""
        ln = self.line
        rx, ry = x - ln.px, y - ln.py
        t0 = rx * ln.dx + ry * ln.dy
        lateral = rx * ln.dy - ry * ln.dx
        t = t0 + (math.sqrt(dist * dist - lateral * lateral) if abs(lateral) < dist else dist)
        return Pose2D(ln.px + t * ln.dx, ln.py + t * ln.dy, math.atan2(ln.dy, ln.dx))

    def advance(self, x: float, y: float, px: float, py: float) -> float:
        """Distance along the travel from the projection of (x, y) to that of (px, py)."""
        ln = self.line
        return (px - x) * ln.dx + (py - y) * ln.dy

    def stations(self, x: float, y: float, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Per point (N×2): the distance along the travel from the projection of (x, y) and the
        offset from the line, + to the left of travel."""
        ln = self.line
        pts = np.asarray(points, float).reshape(-1, 2)
        along = (pts[:, 0] - x) * ln.dx + (pts[:, 1] - y) * ln.dy
        lateral = ln.dx * (pts[:, 1] - ln.py) - ln.dy * (pts[:, 0] - ln.px)
        return along, lateral

    def sample(self, x: float, y: float, length: float, step: float = 0.1) -> np.ndarray:
        ln = self.line
        t0 = (x - ln.px) * ln.dx + (y - ln.py) * ln.dy
        t = t0 + np.arange(0.0, length + 1e-9, step)
        return np.column_stack([ln.px + t * ln.dx, ln.py + t * ln.dy])


Path = CirclePath | LinePath


def mean_goal(goals: list[Pose2D]) -> Pose2D:
    """Mean position, circular mean of the headings."""
    xs = [g.x for g in goals]
    ys = [g.y for g in goals]
    yaw = math.atan2(sum(math.sin(g.yaw) for g in goals), sum(math.cos(g.yaw) for g in goals))
    return Pose2D(float(np.mean(xs)), float(np.mean(ys)), yaw)
