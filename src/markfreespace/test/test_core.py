"""markfreespace.core against hand-derived geometry: a straight road and a curved one."""
from __future__ import annotations

import math

import numpy as np
import pytest

from markfreespace import core

# Straight road, right-lane centre on the x axis: right border y=-0.45, middle +0.45, left +1.35.
WIDTH = 0.9


def straight_road(x_min: float = 0.2, x_max: float = 2.0) -> core.Road:
    return core.Road(
        found=True,
        left=core.Line((1.35,), x_min, x_max, True),
        middle=core.Line((0.45,), x_min, x_max, True),
        right=core.Line((-0.45,), x_min, x_max, True),
        lane_width_left=WIDTH,
        lane_width_right=WIDTH,
    )


def curved_road() -> core.Road:
    # A left curve: each line y = c + 0.1 x^2 (offsets as on the straight road).
    return core.Road(
        found=True,
        left=core.Line((1.35, 0.0, 0.1), 0.0, 2.5, True),
        middle=core.Line((0.45, 0.0, 0.1), 0.0, 2.5, True),
        right=core.Line((-0.45, 0.0, 0.1), 0.0, 2.5, True),
        lane_width_left=WIDTH,
        lane_width_right=WIDTH,
    )


def test_sample_line_covers_the_domain_on_the_polynomial() -> None:
    line = core.Line((0.3, -0.2, 0.05), 0.5, 1.5, True)
    points = core.sample_line(line, 0.1)
    assert len(points) == 11
    assert points[0, 0] == pytest.approx(0.5)
    assert points[-1, 0] == pytest.approx(1.5)
    np.testing.assert_allclose(np.diff(points[:, 0]), 0.1)
    for x, y in points:
        assert y == pytest.approx(0.3 - 0.2 * x + 0.05 * x * x)
    assert len(core.sample_line(core.Line((1.0,), 0, 1, False), 0.1)) == 0


def test_thin_from_end_keeps_the_last_point_and_spacing() -> None:
    points = np.column_stack([np.arange(0.0, 2.01, 0.05), np.zeros(41)])
    only_last = core.thin_from_end(points, 0.0)
    np.testing.assert_allclose(only_last, [[2.0, 0.0]])
    spaced = core.thin_from_end(points, 0.5)
    np.testing.assert_allclose(spaced[:, 0], [0.0, 0.5, 1.0, 1.5, 2.0], atol=1e-9)
    assert core.thin_from_end(np.zeros((0, 2)), 0.5).shape == (0, 2)


def test_marking_points_are_the_two_borders_only() -> None:
    points = core.marking_points(straight_road(), 0.05)
    xs = np.arange(0.2, 2.0 + 1e-9, 0.05)
    assert len(points) == 2 * len(xs)
    np.testing.assert_allclose(points[: len(xs), 1], 1.35)
    np.testing.assert_allclose(points[len(xs):, 1], -0.45)
    np.testing.assert_allclose(points[: len(xs), 0], xs)
    slam = core.slam_road_points(straight_road(), 0.05)
    assert len(slam) == 3 * len(xs)
    assert np.sum(np.isclose(slam[:, 1], 0.45)) == len(xs)


def test_on_right_lane_uses_the_middle_and_right_lines() -> None:
    road = curved_road()
    candidates = np.array([
        [1.0, 0.0 + 0.1],     # right-lane centre of the curve
        [1.0, 0.9 + 0.1],     # left-lane centre
        [1.0, -0.8 + 0.1],    # right of the right border
        [2.0, 0.3 + 0.4],     # right lane, inner part of the curve (y_mid(2) = 0.85)
        [2.4, -0.40 + 0.576],  # just left of the right border at x = 2.4
        [3.0, 0.9],           # beyond the lines' domain
    ])
    expected = []
    for x, y in candidates:
        y_right = -0.45 + 0.1 * x * x
        y_middle = 0.45 + 0.1 * x * x
        expected.append(0.0 <= x <= 2.5 and y_right < y < y_middle)
    assert expected == [True, False, False, True, True, False]
    assert list(core.on_right_lane(candidates, road.middle, road.right)) == expected
    missing_middle = core.Line((0.45,), 0, 2.5, False)
    assert not core.on_right_lane(candidates, missing_middle, road.right).any()


def test_dynamic_discs_point_by_point() -> None:
    road = straight_road()
    params = core.Params(InflPointDistance=0.5, ClearPointDistance=0.5, ObstacleApproach=0.0, LineExtension=0.0)
    obstacles = np.array([[1.0, 0.0], [1.02, 0.05], [1.0, 0.9], [1.0, -0.8], [3.0, 0.0], [1.6, -0.2]])
    discs = core.dynamic_discs(road, obstacles, params)
    left_r = WIDTH + WIDTH * 0.5
    clear_r = WIDTH * 0.4
    expected = []
    for x in (0.5, 1.0, 1.5, 2.0):
        expected.append((x, 1.35, left_r, 150.0, 20.0))
    band_r = 0.5  # OffRoadWidth / 2, centred OFFROAD_MARGIN + band_r right of the right border
    for x in (0.5, 1.0, 1.5, 2.0):
        expected.append((x, -0.45 - core.OFFROAD_MARGIN - band_r, band_r, 200.0, 200.0))
    for x in (0.5, 1.0, 1.5, 2.0):
        expected.append((x, -0.45, clear_r, 0.0, 0.0))
    # On-lane obstacle points (1.0, 0), (1.02, 0.05), (1.6, -0.2), thinned from the end by 0.5 m:
    # (1.6, -0.2) kept, (1.02, 0.05) is 0.63 m from it -> kept, (1.0, 0.0) 0.05 m from that -> dropped;
    # each zone moved left until its rim touches the right border (y = -0.45 + 1.2)
    expected.append((1.02, -0.45 + 1.2, 1.2, 0.0, 0.0))
    expected.append((1.6, -0.45 + 1.2, 1.2, 0.0, 0.0))
    assert len(discs) == len(expected)
    for k, (x, y, r, hi, lo) in enumerate(expected):
        assert discs.xy[k] == pytest.approx((x, y), abs=1e-9), k
        assert discs.radius[k] == pytest.approx(r), k
        assert discs.max_cost[k] == hi and discs.min_cost[k] == lo, k
    # Clearing discs come after every marking disc.
    clearing = np.flatnonzero(discs.max_cost == 0)
    assert clearing.min() > np.flatnonzero(discs.max_cost > 0).max()


def test_default_parameters_inflate_only_the_last_left_point() -> None:
    discs = core.dynamic_discs(straight_road(), np.zeros((0, 2)), core.Params(OffRoadCost=0.0))
    marking = discs.max_cost > 0
    assert marking.sum() == 1
    assert discs.xy[marking][0] == pytest.approx((2.0, 1.35))
    assert discs.radius[marking][0] == pytest.approx(0.9 + 0.9 * 0.5)


def test_radii_follow_the_detected_lane_widths() -> None:
    road = straight_road()
    road.lane_width_left, road.lane_width_right = 0.8, 1.0
    params = core.Params(LeftInflation=0.3, RightRemoval=0.7, OffRoadCost=0.0)
    discs = core.dynamic_discs(road, np.zeros((0, 2)), params)
    assert set(np.round(discs.radius, 9)) == {round(0.8 + 1.0 * 0.3, 9), round(1.0 * 0.7, 9)}


def test_bad_roads_give_no_discs_and_name_the_problem() -> None:
    lost = straight_road()
    lost.found = False
    clean, problems = core.sanitize_road(lost)
    assert problems == ["road not found (found=false)"]
    assert len(core.dynamic_discs(clean, np.zeros((0, 2)), core.Params())) == 0
    assert len(core.marking_points(clean, 0.05)) == 0

    nan_line = straight_road()
    nan_line.right = core.Line((math.nan,), 0.2, 2.0, True)
    clean, problems = core.sanitize_road(nan_line)
    assert any("line right" in p and "NaN" in p for p in problems)
    assert not clean.right.valid
    assert np.all(np.isfinite(core.marking_points(clean, 0.05)))

    bad_width = straight_road()
    bad_width.lane_width_right = math.nan
    clean, problems = core.sanitize_road(bad_width)
    assert any("lane widths" in p for p in problems)
    assert len(core.dynamic_discs(clean, np.zeros((0, 2)), core.Params())) == 0


def test_scan_points_drop_invalid_beams() -> None:
    ranges = [1.0, math.nan, math.inf, 0.01, 2.0, 5.0, -math.inf]
    points, invalid = core.scan_points(ranges, -0.3, 0.1, 0.09, 4.0)
    assert invalid == 5
    expected = [[math.cos(-0.3), math.sin(-0.3)], [2 * math.cos(0.1), 2 * math.sin(0.1)]]
    np.testing.assert_allclose(points, expected)


def test_transform_points_applies_rotation_and_translation() -> None:
    yaw = 0.3
    matrix = np.eye(4)
    matrix[:2, :2] = [[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]]
    matrix[:3, 3] = (0.4, -0.1, 0.2)
    out = core.transform_points(np.array([[1.0, 0.0], [0.0, 2.0]]), matrix)
    np.testing.assert_allclose(out, [[0.4 + math.cos(yaw), -0.1 + math.sin(yaw), 0.2],
                                     [0.4 - 2 * math.sin(yaw), -0.1 + 2 * math.cos(yaw), 0.2]])


def test_cost_warnings_name_a_min_cost_at_the_neutral_cost() -> None:
    assert any("neutral cost 50" in w for w in core.cost_warnings(core.Params(MinCost=50)))
    assert core.cost_warnings(core.Params(MinCost=49)) == []


def _rim(discs: core.Discs, mask: np.ndarray, n: int = 720) -> np.ndarray:
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    ring = np.column_stack([np.cos(a), np.sin(a)])
    return np.vstack([c + r * ring for c, r in zip(discs.xy[mask], discs.radius[mask], strict=True)])


def _lateral_from(line: core.Line, pts: np.ndarray) -> np.ndarray:
    """Signed distance (+ left) of points from a densely sampled line, brute force."""
    xs = np.linspace(line.x_min - 3, line.x_max + 3, 20001)
    curve = np.column_stack([xs, line.y(xs)])
    d = np.linalg.norm(pts[:, None, :] - curve[None, :, :], axis=2)
    k = np.argmin(d, axis=1)
    tangent = np.gradient(curve, axis=0)[k]
    side = np.sign(tangent[:, 0] * (pts[:, 1] - curve[k, 1]) - tangent[:, 1] * (pts[:, 0] - curve[k, 0]))
    return side * d[np.arange(len(pts)), k]


@pytest.mark.parametrize("road_fn", [straight_road, curved_road])
def test_off_road_band_lies_right_of_the_right_border(road_fn) -> None:
    road = road_fn()
    discs = core.dynamic_discs(road, np.zeros((0, 2)), core.Params(ClearPointDistance=0.25))
    band = discs.max_cost == 200.0
    assert band.sum() > 3
    rim = _rim(discs, band, 90)
    lateral = _lateral_from(road.right, rim)
    assert lateral.max() <= -core.OFFROAD_MARGIN + 2e-3      # never reaches into the lane
    assert lateral.min() >= -core.OFFROAD_MARGIN - 1.0 - 2e-3  # OffRoadWidth wide


@pytest.mark.parametrize("road_fn", [straight_road, curved_road])
def test_obstacle_zones_open_the_left_lane_not_the_off_road_side(road_fn) -> None:
    road = road_fn()
    obstacle = np.array([[1.2, road.right.y(np.array([1.2]))[0] + 0.3]])  # 0.3 m left of the right border
    discs = core.dynamic_discs(road, obstacle, core.Params(ObstacleApproach=0.0))  # the zone alone
    zones = (discs.max_cost == 0) & np.isclose(discs.radius, 1.2)
    assert zones.sum() == 1
    lateral = _lateral_from(road.right, _rim(discs, zones))
    assert lateral.min() >= -0.03  # a tangent disc of a curve stays within a few cm of it
    assert lateral.max() == pytest.approx(2.4, abs=0.05)  # the whole left lane around the obstacle


def _border_arc(line: core.Line, pts: np.ndarray) -> np.ndarray:
    """Arc length along a densely sampled line from its x_min to the foot point of each point."""
    xs = np.linspace(line.x_min, line.x_max, 20001)
    curve = np.column_stack([xs, line.y(xs)])
    arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(curve, axis=0).T))])
    return arc[np.argmin(np.linalg.norm(pts[:, None, :] - curve[None, :, :], axis=2), axis=1)]


def _long_straight() -> core.Road:
    return straight_road(0.0, 3.0)


@pytest.mark.parametrize("road_fn", [_long_straight, curved_road])
@pytest.mark.parametrize("clear_distance,approach,backs", [(0.5, 1.5, (0.5, 1.0, 1.5)), (0.4, 1.0, (0.4, 0.8)),
                                                            (0.0, 1.5, (1.5,)), (0.5, 0.0, ())])
def test_obstacle_zones_reach_back_along_the_road(road_fn, clear_distance: float, approach: float,
                                                   backs: tuple[float, ...]) -> None:
    """One obstacle point 0.3 m left of the right border at x = 2.3: its zone (rim on the border)
    and one copy every ClearPointDistance (ObstacleApproach when 0) of border arc back up to
    ObstacleApproach, each as far from the border as the zone; together they free the left-lane
    centre (1.35 m left of the border) from the last copy's reach to past the obstacle, and never
    the off-road side. Arcs and distances against a densely sampled border."""
    road = road_fn()
    obstacle = np.array([[2.3, road.right.y(np.array([2.3]))[0] + 0.3]])
    params = core.Params(ClearPointDistance=clear_distance, ObstacleApproach=approach)
    discs = core.dynamic_discs(road, obstacle, params)
    zones = (discs.max_cost == 0) & np.isclose(discs.radius, 1.2)
    centres = discs.xy[zones]
    assert len(centres) == 1 + len(backs)
    lateral = _lateral_from(road.right, centres)
    np.testing.assert_allclose(lateral, 1.2, atol=2e-3)
    arcs = _border_arc(road.right, centres)
    np.testing.assert_allclose(arcs[0] - arcs[1:], backs, atol=5e-3)
    assert _lateral_from(road.right, _rim(discs, zones, 180)).min() >= -0.03
    # the left-lane centre, 1.35 m left of the border: inside a zone from the last copy's reach
    # (sqrt(1.2^2 - 0.15^2) = 1.19 m of arc before it) to past the obstacle
    xs = np.linspace(road.right.x_min, road.right.x_max, 3001)
    border = np.column_stack([xs, road.right.y(xs)])
    lane = border + road.right.left_normal(xs) * 1.35
    lane_arc = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(border, axis=0).T))])
    inside = (np.linalg.norm(lane[:, None, :] - centres[None, :, :], axis=2) <= 1.2).any(axis=1)
    reach = arcs[0] - (backs[-1] if backs else 0.0) - 1.19
    wanted = (lane_arc > reach + 0.05) & (lane_arc < arcs[0] + 1.1)
    assert inside[wanted].all()
    # and not much before it (on the curve's inside a lane point is nearer the centres than its border arc)
    assert not inside[lane_arc < reach - 0.4].any()


def test_obstacle_zones_reach_back_no_further_than_the_border_was_seen() -> None:
    """An obstacle 1.0 m along a border detected from x = 0: copies at 0.5 and 1.0 m back (the second
    at the domain's start), none for 1.5 m."""
    road = straight_road(0.0, 3.0)
    discs = core.dynamic_discs(road, np.array([[1.0, -0.15]]), core.Params())
    centres = discs.xy[(discs.max_cost == 0) & np.isclose(discs.radius, 1.2)]
    np.testing.assert_allclose(sorted(centres[:, 0]), [0.0, 0.5, 1.0], atol=1e-9)


def test_obstacles_beyond_the_seen_lines_count_on_the_end_tangents() -> None:
    """Straight road seen to x = 2.0: points 0.5 m beyond (right-lane centre, left lane, off the
    road) are told apart with LineExtension 1.0, none counts beyond 3.0 or with 0. On the curve
    y = c + 0.1 x^2 seen to x = 1.0 (tangent slope 0.2 there), a point at x = 1.8 counts when it lies
    between the tangents (right border -0.45 + 0.1 + 0.2 * 0.8 = -0.19, middle 0.71)."""
    road = straight_road()
    pts = np.array([[2.5, 0.0], [2.5, 0.9], [2.5, -0.9], [3.1, 0.0]])
    assert list(core.on_right_lane(pts, road.middle, road.right, 1.0)) == [True, False, False, False]
    assert not core.on_right_lane(pts, road.middle, road.right).any()
    curved = curved_road()
    short = [core.Line(line.coefficients, 0.0, 1.0, True) for line in (curved.middle, curved.right)]
    pts = np.array([[1.8, -0.15], [1.8, 0.65], [1.8, -0.25], [1.8, 0.75]])
    assert list(core.on_right_lane(pts, *short, 1.0)) == [True, True, False, False]
    # the obstacle's zone rests on the tangent: its rim touches the border's tangent line
    discs = core.dynamic_discs(core.Road(True, curved.left, *short, WIDTH, WIDTH), pts[:1], core.Params())
    zone = discs.xy[(discs.max_cost == 0) & np.isclose(discs.radius, 1.2)][0]
    tangent_distance = (zone[1] - (-0.35 + 0.2 * (zone[0] - 1.0))) / math.hypot(0.2, 1.0)
    assert tangent_distance == pytest.approx(1.2, abs=1e-9)
