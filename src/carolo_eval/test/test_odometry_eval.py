"""The odometry evaluation against constructed trajectories with known errors."""

from __future__ import annotations

import math

import numpy as np
import pytest
from carolo_eval.odometry_eval import Trajectory, align_at_start, evaluate, fit_circle


def circle(
    radius: float, t: np.ndarray, speed: float = 1.0, cx: float = 0.0, cy: float = 0.0, phase: float = 0.0
) -> Trajectory:
    a = phase + speed * t / radius
    return Trajectory(
        t, cx + radius * np.sin(a), cy - radius * np.cos(a), np.remainder(a + math.pi, 2 * math.pi) - math.pi
    )


def in_own_frame(traj: Trajectory, x0: float, y0: float, yaw0: float) -> Trajectory:
    """The same motion seen from a frame whose origin is the pose (x0, y0, yaw0)."""
    c, s = math.cos(yaw0), math.sin(yaw0)
    dx, dy = traj.x - x0, traj.y - y0
    return Trajectory(traj.t, c * dx + s * dy, -s * dx + c * dy, traj.yaw - yaw0)


def test_fit_circle_recovers_centre_and_radius() -> None:
    rng = np.random.default_rng(0)
    a = rng.uniform(0, 1.5, 200)  # a quarter arc only
    x, y = 3.0 + 10.45 * np.cos(a), -2.0 + 10.45 * np.sin(a)
    xc, yc, r = fit_circle(x + rng.normal(0, 0.01, 200), y + rng.normal(0, 0.01, 200))
    assert (xc, yc, r) == pytest.approx((3.0, -2.0, 10.45), abs=0.05)


def test_perfect_odometry_in_another_frame_has_zero_error() -> None:
    t = np.linspace(0, 60, 3001)
    truth = circle(10.45, t, cx=5.0, cy=3.0, phase=0.3)
    odom = in_own_frame(truth, float(truth.x[0]), float(truth.y[0]), float(truth.yaw[0]))
    e = evaluate(odom, truth)
    assert e.max_position_error < 1e-9 and e.max_yaw_error < 1e-9
    assert e.radius == pytest.approx(10.45, rel=1e-6)
    assert e.distance == pytest.approx(60.0, rel=1e-3)


def test_scale_error_shows_in_radius_and_final_error() -> None:
    """Odometry that overestimates its turn rate by 4 %: radius 10.45/1.04, heading error 4 % of the turn."""
    t = np.linspace(0, 65.66, 4001)
    truth = circle(10.45, t)
    turn = t / 10.45
    odom_yaw = 1.04 * turn
    # integrate the odometry's own path: speed 1, heading 1.04 × the true one
    dt = np.diff(t, prepend=t[0])
    ox = np.cumsum(np.cos(odom_yaw) * dt)
    oy = np.cumsum(np.sin(odom_yaw) * dt)
    odom = Trajectory(t, ox, oy, odom_yaw)
    e = evaluate(odom, truth)
    assert e.radius == pytest.approx(10.45 / 1.04, rel=2e-3)
    assert e.final_yaw_error == pytest.approx(0.04 * turn[-1], rel=1e-2)
    assert e.final_position_error_percent > 1.0


def test_alignment_uses_first_common_time() -> None:
    t = np.linspace(0, 10, 101)
    truth = Trajectory(t, t.copy(), np.zeros_like(t), np.zeros_like(t))
    late = Trajectory(t[20:], t[20:] - 2.0, np.zeros(81), np.zeros(81))  # starts at its own origin at t=2
    aligned = align_at_start(late, truth)
    np.testing.assert_allclose(aligned.x, t[20:], atol=1e-12)


def test_heading_alignment_averages_noisy_start() -> None:
    """A noisy first heading sample must not rotate the whole comparison."""
    rng = np.random.default_rng(4)
    t = np.linspace(0, 20, 2001)  # 100 Hz
    truth = Trajectory(t, 0.5 * t, np.zeros_like(t), np.zeros_like(t))
    yaw = rng.normal(0.0, 0.01, t.size)
    yaw[0] = 0.03  # a 3-sigma first sample
    odom = Trajectory(t, 0.5 * t, np.zeros_like(t), yaw)
    e = evaluate(odom, truth)
    # 10 m driven: rotating by the first sample would give 0.3 m; the 1 s mean is within ~0.002 rad.
    assert e.final_position_error < 0.03
