"""The fits against analytic circles and lines; degenerate input; the frame algebra."""
from __future__ import annotations

import math

import numpy as np
import pytest
from posefinder.geometry import CirclePath, LinePath, Pose2D, fit_circle, fit_line


def arc(cx: float, cy: float, r: float, a0: float, a1: float, n: int = 40) -> np.ndarray:
    a = np.linspace(a0, a1, n)
    return np.column_stack([cx + r * np.cos(a), cy + r * np.sin(a)])


@pytest.mark.parametrize("cx,cy,r,a0,a1", [(0, 0, 1, 0, 2 * math.pi), (3, -2, 2.0, 0.2, 1.3),
                                            (-10, 5, 5.5, -0.4, 0.1), (1, 1, 0.5, 1.0, 2.0)])
def test_circle_exact(cx: float, cy: float, r: float, a0: float, a1: float) -> None:
    c = fit_circle(arc(cx, cy, r, a0, a1))
    assert c is not None
    assert c.cx == pytest.approx(cx, abs=1e-8)
    assert c.cy == pytest.approx(cy, abs=1e-8)
    assert c.r == pytest.approx(r, abs=1e-8)


@pytest.mark.parametrize("r", [2.0, 2.45, 5.0])
def test_circle_noisy_arc_of_road_length(r: float) -> None:
    """2.3 m of marking (what the camera sees) with 1 cm noise: radius within 10 %."""
    rng = np.random.default_rng(int(r * 100))
    pts = arc(1.0, r, r, -math.pi / 2, -math.pi / 2 + 2.3 / r, 60) + rng.normal(0, 0.01, (60, 2))
    c = fit_circle(pts)
    assert c is not None
    assert abs(c.r - r) < 0.1 * r
    assert math.hypot(c.cx - 1.0, c.cy - r) < 0.15 * r


@pytest.mark.parametrize("pts", [np.zeros((0, 2)), np.array([[0.0, 0.0]]), np.array([[0.0, 0.0], [1.0, 1.0]]),
                                 np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]),
                                 np.column_stack([np.linspace(0, 3, 30), 0.5 - 0.2 * np.linspace(0, 3, 30)]),
                                 np.array([[1.0, 2.0]] * 5),
                                 np.array([[1.0, 2.0], [1.0, 2.0], [3.0, 1.0], [3.0, 1.0]])])
def test_circle_degenerate_is_none(pts: np.ndarray) -> None:
    assert fit_circle(pts) is None


def test_circle_drops_non_finite_points() -> None:
    pts = np.vstack([arc(0, 0, 2.0, 0, 1.0, 10), [[math.nan, 1.0], [math.inf, 0.0]]])
    c = fit_circle(pts)
    assert c is not None and c.r == pytest.approx(2.0, abs=1e-8)
    assert fit_circle(np.array([[0.0, 0.0], [1.0, 0.5], [math.nan, 2.0]])) is None


def test_line_fit_ols_with_noise() -> None:
    rng = np.random.default_rng(1)
    x = np.linspace(0.3, 2.6, 50)
    y = -0.45 + 0.1 * x + rng.normal(0, 0.01, x.size)
    ln = fit_line(np.column_stack([x, y]))
    assert ln is not None
    assert ln.dx > 0
    assert ln.dy / ln.dx == pytest.approx(0.1, abs=0.02)
    # the fitted line passes the true one at the mean x within the noise
    assert ln.py - (-0.45 + 0.1 * ln.px) == pytest.approx(0.0, abs=0.01)


@pytest.mark.parametrize("pts", [np.zeros((0, 2)), np.array([[0.0, 0.0], [1.0, 0.0]]),
                                 np.array([[1.0, 0.0], [1.0, 1.0], [1.0, 2.0]])])
def test_line_degenerate_is_none(pts: np.ndarray) -> None:
    assert fit_line(pts) is None


def test_pose_round_trip_and_compose() -> None:
    a = Pose2D(1.0, -2.0, 0.7)
    pts = np.array([[0.5, 0.2], [-3.0, 4.0]])
    np.testing.assert_allclose(a.to_local(a.to_parent(pts)), pts, atol=1e-12)
    b = Pose2D(0.3, 0.4, -1.1)
    ab = a.compose(b)
    np.testing.assert_allclose(ab.to_parent(pts), a.to_parent(b.to_parent(pts)), atol=1e-12)


def test_circle_path_offsets_and_direction() -> None:
    """Travel ccw on a circle of 2 m about (0, 2): the right offset is the outer circle."""
    c = fit_circle(arc(0, 2, 2.0, -math.pi / 2, 0.0))
    path = CirclePath.along(c, Pose2D(0.0, 0.0, 0.0))
    assert path.ccw
    assert path.offset_right(0.45).circle.r == pytest.approx(2.45)
    cw = CirclePath.along(c, Pose2D(0.0, 0.0, math.pi))
    assert not cw.ccw and cw.offset_right(0.45).circle.r == pytest.approx(1.55)
    assert cw.offset_right(2.5) is None
    g = path.goal(0.0, 0.0, dist=math.pi, max_angle=math.pi)  # quarter circle
    assert (g.x, g.y) == pytest.approx((2.0, 2.0), abs=1e-9)
    assert g.yaw == pytest.approx(math.pi / 2)


def test_line_path_goal_at_distance() -> None:
    fitted = fit_line(np.array([[0.0, 1.0], [1.0, 1.0], [2.0, 1.0]]))
    path = LinePath.along(fitted, Pose2D(0, 0, math.pi))  # travelling towards -x
    assert path.line.dx == pytest.approx(-1.0)
    right = path.offset_right(0.5)  # right of travel towards -x is +y
    assert right.line.py == pytest.approx(1.5)
    g = right.goal(0.0, 0.0, 2.5)
    assert math.hypot(g.x, g.y) == pytest.approx(2.5)
    assert g.x < 0 and g.y == pytest.approx(1.5)
