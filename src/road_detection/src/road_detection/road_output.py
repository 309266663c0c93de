"""The road model as the message carries it: per line points, polynomial y = sum a_i x^i, domain."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from road_detection.road_model import LEFT, MIDDLE, RIGHT, RoadEstimate, coverage, tangents

MAX_HEADING = math.radians(70.0)  # y = f(x) stops where a line turns steeper than this
DEGREE = 3
FIT_TOLERANCE = 0.008          # m, worst deviation of the polynomial from the model curve
POINT_SPACING = 0.05             # m of arc per supporting point put into the message
LANE_POINT_SPACING = 0.10        # m between the model points of a lane centre line


@dataclass
class Line:
    valid: bool = False
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    coefficients: list[float] = field(default_factory=list)
    x_min: float = 0.0
    x_max: float = 0.0
    confidence: float = 0.0

    def evaluate(self, x: np.ndarray) -> np.ndarray:
        return np.polynomial.polynomial.polyval(x, self.coefficients)


@dataclass
class Road:
    found: bool = False
    left: Line = field(default_factory=Line)
    middle: Line = field(default_factory=Line)
    right: Line = field(default_factory=Line)
    lane_left: Line = field(default_factory=Line)
    lane_right: Line = field(default_factory=Line)
    width_left: float = 0.0
    width_right: float = 0.0

    def markings(self) -> dict[str, Line]:
        return {"left": self.left, "middle": self.middle, "right": self.right}


def fit_polynomial(xy: np.ndarray) -> tuple[list[float], float, float] | None:
    """Polynomial y(x) of a polyline whose x increases, over the prefix the polynomial follows within
    FIT_TOLERANCE (a curve turning towards 90° is cut short, not bent)."""
    while xy.shape[0] >= 3:
        x, y = xy[:, 0], xy[:, 1]
        # scaled Vandermonde keeps the normal equations well conditioned; the scale is undone after
        scale = max(float(np.abs(x).max()), 1e-3)
        V = np.vander(x / scale, DEGREE + 1, increasing=True)
        c = np.linalg.solve(V.T @ V + 1e-9 * np.eye(DEGREE + 1), V.T @ y)
        if np.abs(V @ c - y).max() <= FIT_TOLERANCE or xy.shape[0] < 8:
            return [float(v) for v in c / scale ** np.arange(DEGREE + 1)], float(x[0]), float(x[-1])
        xy = xy[:int(xy.shape[0] * 0.85)]
    return None


def binned_support(points: np.ndarray, s: np.ndarray, spacing: float = POINT_SPACING) -> np.ndarray:
    """One point per `spacing` of arc: the mean of the inliers in the bin, ordered by x."""
    if points.shape[0] == 0:
        return points
    b = np.floor((s - s.min()) / spacing).astype(int)
    n = np.bincount(b)
    keep = n > 0
    mean = np.column_stack([np.bincount(b, points[:, 0])[keep], np.bincount(b, points[:, 1])[keep]]) / n[keep, None]
    return mean[np.argsort(mean[:, 0])]


class _Curve:
    """The estimate's centre curve with its normals and where it is steeper than MAX_HEADING; an
    offset line runs parallel, so it shares both."""

    def __init__(self, est: RoadEstimate) -> None:
        self.arc, self.centre = est.arc, est.centre
        t = tangents(est.centre)
        self.normal = np.column_stack([-t[:, 1], t[:, 0]])
        self.steep = np.abs(np.arctan2(t[:, 1], t[:, 0])) >= MAX_HEADING

    def offset_line(self, offset: float, s0: float, s1: float, stride: int = 1) -> np.ndarray:
        """Vertices of the parallel `offset` m to the left between arcs s0 and s1, up to the first
        steep one."""
        i0 = int(np.searchsorted(self.arc, s0))
        i1 = int(np.searchsorted(self.arc, s1, side="right"))
        steep = np.flatnonzero(self.steep[i0:i1])
        if steep.size:
            i1 = i0 + int(steep[0])
        return (self.centre[i0:i1] + offset * self.normal[i0:i1])[::stride]


def _line(curve: _Curve, offset: float, s0: float, s1: float, support: np.ndarray, confidence: float) -> Line:
    fit = fit_polynomial(curve.offset_line(offset, s0, s1))
    if fit is None:
        return Line()
    coeffs, x0, x1 = fit
    return Line(True, support, coeffs, x0, x1, float(np.clip(confidence, 0.0, 1.0)))


def build_road(est: RoadEstimate, dash_duty: float = 0.5) -> Road:
    """Message-ready road: markings over their own support, lanes over the joint support."""
    if not est.found:
        return Road()
    curve = _Curve(est)
    offsets = {LEFT: est.width_left, MIDDLE: 0.0, RIGHT: -est.width_right}
    lines: dict[int, Line] = {}
    seen = [mk for mk in est.markings if mk.seen]
    # the arc seen by any marking: a marking's confidence is its coverage of it (the dashed middle
    # relative to its duty cycle), so occluded or out-of-view stretches lower it
    s0 = min(float(mk.s.min()) for mk in seen)
    s1 = max(float(mk.s.max()) for mk in seen)
    for m, off in offsets.items():
        mk = est.markings[m]
        if not mk.seen:
            lines[m] = Line()
            continue
        cov = coverage(mk.s, s0, s1)
        conf = cov / dash_duty if m == MIDDLE else cov
        lines[m] = _line(curve, off, float(mk.s.min()), float(mk.s.max()), binned_support(mk.points, mk.s), conf)
    conf = float(np.mean([lines[m].confidence for m in lines]))
    stride = max(1, int(round(LANE_POINT_SPACING / max(float(est.arc[1] - est.arc[0]), 1e-6))))
    lanes = []
    for off in (est.width_left / 2, -est.width_right / 2):
        lane = _line(curve, off, s0, s1, np.zeros((0, 2)), conf)
        if lane.valid:
            lane.points = curve.offset_line(off, s0, s1, stride)
        lanes.append(lane)
    return Road(True, lines[LEFT], lines[MIDDLE], lines[RIGHT], lanes[0], lanes[1],
                est.width_left, est.width_right)
