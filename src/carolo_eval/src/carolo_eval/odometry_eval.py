"""Odometry error against ground truth (the thesis's odometry tests), ROS-free.

Odometry starts at the robot's start pose in its own frame while the ground truth lives in `world`:
every estimate is first moved into the world by the rigid transform that maps its pose onto the true
pose at the first common instant ("align at start"); errors are measured after that.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass
class Trajectory:
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray

    @staticmethod
    def from_samples(samples: list[tuple[float, float, float, float]]) -> Trajectory:
        a = np.asarray(sorted(samples), dtype=float).reshape(-1, 4)
        return Trajectory(a[:, 0], a[:, 1], a[:, 2], a[:, 3])

    def at(self, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pose at times t by linear interpolation (heading unwrapped first)."""
        yaw = np.unwrap(self.yaw)
        return (
            np.interp(t, self.t, self.x),
            np.interp(t, self.t, self.y),
            np.asarray(np.interp(t, self.t, yaw)),
        )


@dataclass
class OdometryErrors:
    distance: float  # m driven (ground truth) over the compared span
    final_position_error: float  # m
    max_position_error: float  # m
    final_yaw_error: float  # rad (absolute)
    max_yaw_error: float  # rad
    radius: float  # m, least-squares circle through the aligned estimate

    @property
    def final_position_error_percent(self) -> float:
        return 100.0 * self.final_position_error / self.distance if self.distance > 0 else math.nan


def fit_circle(x: np.ndarray, y: np.ndarray) -> tuple[float, float, float]:
    """Bullock's least-squares circle: centre the points, solve the 2x2 system, r² = uc²+vc²+(Suu+Svv)/N."""
    xm, ym = float(np.mean(x)), float(np.mean(y))
    u, v = x - xm, y - ym
    suu, svv, suv = float(u @ u), float(v @ v), float(u @ v)
    suuu, svvv = float(u @ (u * u)), float(v @ (v * v))
    suvv, svuu = float(u @ (v * v)), float(v @ (u * u))
    a = np.array([[suu, suv], [suv, svv]])
    b = 0.5 * np.array([suuu + suvv, svvv + svuu])
    uc, vc = np.linalg.solve(a, b)
    r = math.sqrt(uc * uc + vc * vc + (suu + svv) / len(x))
    return xm + float(uc), ym + float(vc), r


def align_at_start(estimate: Trajectory, truth: Trajectory, heading_window: float = 1.0) -> Trajectory:
    """The estimate moved into the truth's frame: positions agree at the first common time t0, headings
    by their mean difference over [t0, t0 + heading_window] (one noisy heading sample would otherwise
    tilt the whole comparison)."""
    t0 = max(estimate.t[0], truth.t[0])
    ex, ey, _ = estimate.at(t0)
    tx, ty, _ = truth.at(t0)
    window = estimate.t[(estimate.t >= t0) & (estimate.t <= t0 + heading_window)]
    if window.size == 0:
        window = np.array([t0])
    diff = truth.at(window)[2] - estimate.at(window)[2]
    rot = math.atan2(float(np.mean(np.sin(diff))), float(np.mean(np.cos(diff))))
    c, s = math.cos(rot), math.sin(rot)
    dx, dy = estimate.x - float(ex), estimate.y - float(ey)
    return Trajectory(
        estimate.t,
        float(tx) + c * dx - s * dy,
        float(ty) + s * dx + c * dy,
        np.asarray([math.remainder(a + rot, 2 * math.pi) for a in estimate.yaw]),
    )


@dataclass
class ErrorSeries:
    """An estimate moved into the world (`align_at_start`) and its errors at its own sample times
    within the truth's span."""

    aligned: Trajectory
    t: np.ndarray
    position: np.ndarray   # m
    yaw: np.ndarray        # rad, absolute


def error_series(estimate: Trajectory, truth: Trajectory) -> ErrorSeries:
    aligned = align_at_start(estimate, truth)
    inside = (aligned.t >= max(estimate.t[0], truth.t[0])) & (aligned.t <= truth.t[-1])
    t = aligned.t[inside]
    if t.size < 2:
        raise ValueError("estimate and ground truth do not overlap in time")
    tx, ty, tyaw = truth.at(t)
    pos = np.hypot(aligned.x[inside] - tx, aligned.y[inside] - ty)
    yaw = np.abs(np.remainder(aligned.yaw[inside] - tyaw + math.pi, 2 * math.pi) - math.pi)
    return ErrorSeries(aligned, t, pos, yaw)


def evaluate(estimate: Trajectory, truth: Trajectory) -> OdometryErrors:
    e = error_series(estimate, truth)
    span = (truth.t >= e.t[0]) & (truth.t <= e.t[-1])
    distance = float(np.sum(np.hypot(np.diff(truth.x[span]), np.diff(truth.y[span]))))
    inside = (e.aligned.t >= e.t[0]) & (e.aligned.t <= e.t[-1])
    _, _, radius = fit_circle(e.aligned.x[inside], e.aligned.y[inside])
    return OdometryErrors(
        distance, float(e.position[-1]), float(e.position.max()), float(e.yaw[-1]), float(e.yaw.max()), radius
    )
