"""The fits against analytic circles and lines; degenerate input; the frame algebra."""
from __future__ import annotations

import math

import numpy as np
import pytest
from posefinder.geometry import Circle, CirclePath, Line, LinePath, Pose2D, fit_circle, fit_line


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


@pytest.mark.parametrize("ccw", [True, False])
def test_circle_stations_against_placed_points(ccw: bool) -> None:
    """Points placed at known arc lengths (within ±πr) and left offsets from a circular path about
    (1, -2), r 2.5, come back as those stations."""
    c = Circle(1.0, -2.0, 2.5)
    path = CirclePath(c, ccw)
    sign = 1.0 if ccw else -1.0
    phi0 = 0.7
    x, y = c.cx + c.r * math.cos(phi0), c.cy + c.r * math.sin(phi0)
    along = np.array([-3.0, -0.2, 0.0, 1.1, 4.0, 7.5])
    left = np.array([0.3, -0.45, 0.0, 1.2, -0.9, 0.05])
    phi = phi0 + sign * along / c.r
    radius = c.r - sign * left  # left of ccw travel is towards the centre
    pts = np.column_stack([c.cx + radius * np.cos(phi), c.cy + radius * np.sin(phi)])
    got_along, got_left = path.stations(x + 0.3 * math.cos(phi0), y + 0.3 * math.sin(phi0), pts)
    np.testing.assert_allclose(got_along, along, atol=1e-9)
    np.testing.assert_allclose(got_left, left, atol=1e-9)


def test_line_stations_against_placed_points() -> None:
    """Travel along a line through (2, 1) heading 120°: stations of points placed by hand."""
    h = math.radians(120.0)
    d, n = np.array([math.cos(h), math.sin(h)]), np.array([-math.sin(h), math.cos(h)])  # n: left of travel
    path = LinePath(Line(2.0, 1.0, float(d[0]), float(d[1])))
    robot = np.array([2.0, 1.0]) + 0.5 * d - 0.2 * n  # off the line: its projection counts
    along = np.array([-1.0, 0.0, 2.5, 6.0])
    left = np.array([0.4, -0.45, 0.0, -1.3])
    pts = robot + 0.2 * n + along[:, None] * d + left[:, None] * n
    got_along, got_left = path.stations(float(robot[0]), float(robot[1]), pts)
    np.testing.assert_allclose(got_along, along, atol=1e-9)
    np.testing.assert_allclose(got_left, left, atol=1e-9)
