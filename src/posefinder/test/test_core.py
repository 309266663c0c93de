"""Goals on analytic roads against the analytic right-lane centre; fallbacks, degenerate input,
prediction from odometry and the map → circle → line hierarchy."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from posefinder.core import LineInput, Params, PoseFinder, Prediction, RoadInput, goal_from_prediction, predict
from posefinder.geometry import Line, LinePath, Pose2D
from posefinder.map_goal import Grid

W = 0.9  # lane width


@dataclass
class AnalyticRoad:
    """A road whose middle marking is a straight (curvature 0) or a circle of radius 1/|k| (k > 0
    turns left), starting at the world origin heading +x."""

    k: float

    def point(self, s: np.ndarray, offset: float) -> np.ndarray:
        """World points at arc length s of the middle marking, `offset` to the left."""
        s = np.asarray(s, float)
        if self.k == 0.0:
            return np.column_stack([s, np.full_like(s, offset)])
        r = 1.0 / self.k
        phi = s * self.k
        return np.column_stack([(r - offset) * np.sin(phi), r - (r - offset) * np.cos(phi)])

    def heading(self, s: float) -> float:
        return s * self.k

    def lane_pose(self, s: float) -> Pose2D:
        p = self.point(np.array([s]), -W / 2)[0]
        return Pose2D(float(p[0]), float(p[1]), self.heading(s))

    def lane_distance(self, x: float, y: float) -> float:
        """Distance of a point from the right-lane centre."""
        if self.k == 0.0:
            return abs(y + W / 2)
        r = 1.0 / self.k
        return abs(math.hypot(x, y - r) - (abs(r) + W / 2 * np.sign(self.k)))

    def expected_goal(self, s: float, p: Params) -> tuple[float, float, float]:
        """The analytic goal: along the right-lane centre from s by GoalDist, the arc capped by
        GoalAngle (for a straight: GoalDist ahead)."""
        if self.k == 0.0:
            q = self.point(np.array([s + p.GoalDist]), -W / 2)[0]
            return float(q[0]), float(q[1]), 0.0
        r_lane = abs(1.0 / self.k) + math.copysign(W / 2, self.k)
        angle = min(p.GoalAngle * math.pi, p.GoalDist / r_lane)
        ds_mid = angle * abs(1.0 / self.k)  # the same angle on the middle marking
        q = self.point(np.array([s + ds_mid]), -W / 2)[0]
        return float(q[0]), float(q[1]), self.heading(s + ds_mid)

    def road(self, robot: Pose2D, noise: float = 0.0, seed: int = 0, lines: tuple[str, ...] =
             ("lineLeft", "lineMiddle", "lineRight", "laneRight"), s_robot: float = 0.0) -> RoadInput:
        """What the detection would report: points 0.3–2.6 m ahead, in the robot frame."""
        rng = np.random.default_rng(seed)
        offsets = {"lineLeft": W, "lineMiddle": 0.0, "lineRight": -W, "laneRight": -W / 2, "laneLeft": W / 2}
        out = {}
        for name, off in offsets.items():
            if name not in lines:
                out[name] = LineInput()
                continue
            s = s_robot + np.arange(0.3, 2.6, 0.05)
            pts = robot.to_local(self.point(s, off)) + rng.normal(0.0, noise, (s.size, 2)) if noise else \
                robot.to_local(self.point(s, off))
            out[name] = LineInput(True, pts)
        return RoadInput(True, out, W, W)


ROADS = {"straight": 0.0, "hairpin_left": 1 / 2.0, "wide_left": 1 / 5.0, "right": -1 / 2.5, "wide_right": -1 / 5.0}


@pytest.mark.parametrize("name", list(ROADS))
def test_goal_on_analytic_lane_centre(name: str) -> None:
    road = AnalyticRoad(ROADS[name])
    p = Params(max_extrapolation=100.0)  # GoalDist and GoalAngle alone (the cap has its own test)
    s0 = 1.0
    robot = road.lane_pose(s0)
    finder = PoseFinder(p)
    pred = finder.update_road(road.road(robot, s_robot=s0), robot, 0.0)
    assert pred is not None
    assert pred.method == ("line" if name == "straight" else "circle")
    assert pred.sources == ("lineMiddle", "lineRight")
    goal = finder.goal(robot, 0.1)
    ex, ey, eyaw = road.expected_goal(s0, p)
    assert (goal.x, goal.y) == pytest.approx((ex, ey), abs=1e-6)
    assert math.remainder(goal.yaw - eyaw, 2 * math.pi) == pytest.approx(0.0, abs=1e-6)
    assert road.lane_distance(goal.x, goal.y) < 1e-6


@pytest.mark.parametrize("name", list(ROADS))
def test_goal_with_noise_and_robot_off_centre(name: str) -> None:
    """1 cm marking noise, the robot 0.1 m left of the lane centre and 0.1 rad off: the goal stays
    on the lane centre within 5 cm (10 cm where the circle is extrapolated far beyond the view)."""
    road = AnalyticRoad(ROADS[name])
    p = Params(max_extrapolation=100.0)
    s0 = 0.5
    lane = road.lane_pose(s0)
    robot = Pose2D(lane.x - 0.1 * math.sin(lane.yaw), lane.y + 0.1 * math.cos(lane.yaw), lane.yaw + 0.1)
    finder = PoseFinder(p)
    assert finder.update_road(road.road(robot, noise=0.01, seed=7, s_robot=s0), robot, 0.0) is not None
    goal = finder.goal(robot, 0.0)
    tol = 0.1 if abs(road.k) >= 0.4 else 0.05
    assert road.lane_distance(goal.x, goal.y) < tol
    ahead = math.hypot(goal.x - robot.x, goal.y - robot.y)
    assert 0.5 * p.GoalDist < ahead <= p.GoalDist + 0.05


@pytest.mark.parametrize("lines", [("lineMiddle",), ("lineRight",), ("laneRight",), ("lineLeft",),
                                   ("lineLeft", "lineRight")])
@pytest.mark.parametrize("name", ["straight", "hairpin_left", "right"])
def test_fallback_sources_keep_the_lane(lines: tuple[str, ...], name: str) -> None:
    road = AnalyticRoad(ROADS[name])
    robot = road.lane_pose(0.0)
    finder = PoseFinder(Params())
    pred = finder.update_road(road.road(robot, lines=lines), robot, 0.0)
    assert pred is not None
    assert len(pred.sources) == 1
    goal = finder.goal(robot, 0.0)
    assert road.lane_distance(goal.x, goal.y) < 1e-6


def test_lane_width_from_the_message_and_default() -> None:
    road = AnalyticRoad(0.0)
    robot = road.lane_pose(0.0)
    msg = road.road(robot, lines=("lineMiddle",))
    msg.lane_width_right = 0.8  # trusted: the lane centre is 0.4 m right of the middle line
    g = PoseFinder(Params()).update_road(msg, robot, 0.0).paths[0].goal(0, 0, 4.0)
    assert g.y == pytest.approx(-0.4)
    msg.lane_width_right = 3.0  # implausible: the parameter's 0.9 m is used
    g = PoseFinder(Params()).update_road(msg, robot, 0.0).paths[0].goal(0, 0, 4.0)
    assert g.y == pytest.approx(-0.45)


def test_degenerate_input_gives_no_goal_or_the_next_method() -> None:
    p = Params()
    robot = Pose2D(0.0, 0.0, 0.0)
    two = {"lineMiddle": LineInput(True, np.array([[1.0, 0.0], [2.0, 0.0]])),
           "lineRight": LineInput(True, np.array([[1.0, -0.9], [2.0, -0.9]]))}
    assert predict(RoadInput(True, two, W, W), robot, 0.0, p) is None
    assert predict(RoadInput(False, {}, 0, 0), robot, 0.0, p) is None
    nan = {"lineMiddle": LineInput(True, np.array([[1.0, np.nan], [2.0, 0.0], [np.inf, 1.0]]))}
    assert predict(RoadInput(True, nan, W, W), robot, 0.0, p) is None
    x = np.linspace(0.3, 2.6, 10)
    collinear = {"lineMiddle": LineInput(True, np.column_stack([x, 0.1 * x])),
                 "lineRight": LineInput(True, np.column_stack([x, 0.1 * x - 0.9]))}
    pred = predict(RoadInput(True, collinear, W, W), robot, 0.0, p)
    assert pred is not None and pred.method == "line"
    finder = PoseFinder(p)
    finder.update_road(RoadInput(True, collinear, W, W), robot, 0.0)
    g = finder.goal(robot, 0.0)
    assert g is not None and g.finite()
    # a vertical line (no x spread) has no OLS fit: nothing, never NaN
    vertical = {"lineMiddle": LineInput(True, np.column_stack([np.ones(5), np.linspace(0, 1, 5)]))}
    assert predict(RoadInput(True, vertical, W, W), robot, 0.0, p) is None


def test_polynomial_used_when_points_are_missing() -> None:
    line = LineInput(True, np.zeros((0, 2)), (-0.45, 0.0), 0.3, 2.5)
    pred = predict(RoadInput(True, {"laneRight": line}, W, W), Pose2D(0, 0, 0), 0.0, Params())
    assert pred is not None and pred.sources == ("laneRight",)
    assert pred.paths[0].goal(0, 0, 4.0).y == pytest.approx(-0.45)


def test_prediction_from_odometry_and_timeout() -> None:
    """Fit at the start of the hairpin, drive 1.5 m on without detection: the goal is still on the
    lane centre ahead; after prediction_timeout there is none."""
    road = AnalyticRoad(1 / 2.0)
    p = Params(prediction_timeout=2.0, max_extrapolation=100.0)
    finder = PoseFinder(p)
    start = road.lane_pose(0.0)
    finder.update_road(road.road(start), start, 10.0)
    s1 = 1.5 * 2.0 / 2.45  # 1.5 m along the lane centre, in middle-line arc length
    moved = road.lane_pose(s1)
    goal = finder.goal(moved, 11.5)
    ex, ey, _ = road.expected_goal(s1, p)
    assert (goal.x, goal.y) == pytest.approx((ex, ey), abs=1e-6)
    assert finder.goal(moved, 12.01) is None
    # an empty road does not refresh the prediction; an older one does not replace a newer one
    finder.update_road(RoadInput(False, {}, 0, 0), moved, 11.9)
    assert finder.goal(moved, 12.01) is None
    finder.update_road(road.road(start), start, 9.0)
    assert finder.prediction.stamp == 10.0


def straight_road_grid(res: float = 0.05) -> Grid:
    """Markings of the straight road (y = 0.9, 0, −0.9, the middle dashed) as occupied cells."""
    h, w = 200, 300
    data = np.zeros((h, w), dtype=np.int16)
    origin = Pose2D(-5.0, -5.0, 0.0)
    xs = (np.arange(w) + 0.5) * res + origin.x
    for y, dashed in ((W, False), (0.0, True), (-W, False)):
        row = int((y - origin.y) / res)
        on = np.ones(w, bool) if not dashed else (np.mod(xs, 0.8) < 0.4)
        data[row, on] = 100
    return Grid(data, res, origin)


def test_map_goal_first_then_circle_then_line() -> None:
    road = AnalyticRoad(0.0)
    robot = road.lane_pose(0.0)
    p = Params()
    finder = PoseFinder(p)
    finder.update_road(road.road(robot), robot, 0.0)
    assert finder.goal(robot, 0.0, Pose2D(0, 0, 0)).method == "line"  # no map yet
    finder.update_map(straight_road_grid(), 0.0)
    goal = finder.goal(robot, 0.0, Pose2D(0, 0, 0))
    assert goal.method == "map"
    assert road.lane_distance(goal.x, goal.y) < 0.1
    assert math.hypot(goal.x - robot.x, goal.y - robot.y) == pytest.approx(p.GoalDist, abs=0.3)
    assert finder.goal(robot, 0.0, None).method == "line"  # no map -> odom transform
    assert finder.goal(robot, 20.0, Pose2D(0, 0, 0)) is None  # map and prediction stale
    finder.params.use_map = False
    assert finder.goal(robot, 0.0, Pose2D(0, 0, 0)).method == "line"


def test_goal_capped_beyond_the_detected_range() -> None:
    """Points reach 2.55 m ahead: the goal lies max_extrapolation beyond, then stays there while
    the robot drives on without detection, and never comes closer than min_goal_dist."""
    road = AnalyticRoad(0.0)
    p = Params(max_extrapolation=1.0, min_goal_dist=1.0)
    finder = PoseFinder(p)
    robot = road.lane_pose(0.0)
    finder.update_road(road.road(robot), robot, 0.0)
    assert finder.goal(robot, 0.0).x == pytest.approx(2.55 + 1.0)
    assert finder.goal(road.lane_pose(1.0), 0.5).x == pytest.approx(2.55 + 1.0)
    assert finder.goal(road.lane_pose(3.0), 1.0).x == pytest.approx(3.0 + 1.0)


def test_goal_cap_on_a_curve() -> None:
    """Wide left curve (middle line r 5 m): the farthest points at 2.55 m of middle-line arc, the
    goal 1 m of lane-centre arc beyond them."""
    road = AnalyticRoad(1 / 5.0)
    p = Params(max_extrapolation=1.0)
    finder = PoseFinder(p)
    robot = road.lane_pose(0.0)
    finder.update_road(road.road(robot), robot, 0.0)
    goal = finder.goal(robot, 0.0)
    r_lane = 5.0 + W / 2
    angle = 2.55 / 5.0 + 1.0 / r_lane
    assert (goal.x, goal.y) == pytest.approx((r_lane * math.sin(angle), 5.0 - r_lane * math.cos(angle)), abs=1e-6)


# --- detection loss: cancel once, resume with the next fit -------------------------------------

SPEED = 0.5       # m/s of the robot along the right-lane centre
FIT_PERIOD = 0.1  # s between road messages (the camera)
LATENCY = 0.05    # s a road message's stamp is older than its arrival
TICK = 0.5        # s between goal ticks (rate 2 Hz)


def lane_arc(road: AnalyticRoad, t: float) -> float:
    """Middle-line arc length of the robot driving the lane centre at SPEED for t seconds."""
    r_lane = math.inf if road.k == 0.0 else abs(1.0 / road.k) + math.copysign(W / 2, road.k)
    return SPEED * t if road.k == 0.0 else SPEED * t * abs(1.0 / road.k) / r_lane


def drive(finder: PoseFinder, road: AnalyticRoad, t_end: float, seen, dark_msgs: bool = False):
    """Road messages every FIT_PERIOD while seen(stamp), goal ticks every TICK (offset by a
    quarter period), in time order; the robot drives the lane centre throughout (the worst case
    for the prediction from odometry). Returns [(now, robot, decision, last fit stamp)]."""
    events = [(k * FIT_PERIOD, "road") for k in range(1, int(t_end / FIT_PERIOD) + 1)]
    events += [(TICK / 4 + j * TICK, "tick") for j in range(int(t_end / TICK))]
    out, last_fit = [], None
    for now, kind in sorted(events):
        if kind == "road":
            stamp = now - LATENCY
            fit_pose = road.lane_pose(lane_arc(road, stamp))
            if seen(stamp):
                assert finder.update_road(road.road(fit_pose, s_robot=lane_arc(road, stamp)), fit_pose, stamp)
                last_fit = stamp
            elif dark_msgs:  # the detection keeps publishing, with nothing found
                finder.update_road(RoadInput(False, {}, 0.0, 0.0), fit_pose, stamp)
        else:
            robot = road.lane_pose(lane_arc(road, now))
            out.append((now, robot, finder.step(robot, now), last_fit))
    return out


@pytest.mark.parametrize("dark_msgs", [False, True], ids=["road_silent", "road_not_found"])
@pytest.mark.parametrize("name", ["straight", "hairpin_left", "wide_right"])
def test_cancel_once_on_detection_loss_then_resume(name: str, dark_msgs: bool) -> None:
    """Detection 0–5 s, lost 5–11 s (longer than prediction_timeout 3 s), back from 11 s: goals
    on the lane centre while a fit is at most prediction_timeout old (also predicted from
    odometry), then exactly one cancel and no goal, then goals on the lane again from the first
    tick after the first new fit, at every tick."""
    road = AnalyticRoad(ROADS[name])
    p = Params(prediction_timeout=3.0)
    finder = PoseFinder(p)
    ticks = drive(finder, road, 16.0, lambda s: not 5.0 <= s < 11.0, dark_msgs)
    cancels = [now for now, _, d, _ in ticks if d.cancel]
    assert len(cancels) == 1
    for now, robot, d, last_fit in ticks:
        expect_goal = last_fit is not None and now - last_fit <= p.prediction_timeout
        assert (d.goal is not None) == expect_goal, f"t={now}"
        if d.goal is None:
            continue
        assert d.goal.finite()
        assert road.lane_distance(d.goal.x, d.goal.y) < 1e-6
        ahead = math.hypot(d.goal.x - robot.x, d.goal.y - robot.y)
        assert p.min_goal_dist - 1e-6 <= ahead <= p.GoalDist + 1e-6
    # the cancel comes at the first tick after the last fit before the loss timed out
    last_before = max(s for _, _, _, s in ticks if s is not None and s < 5.0)
    first_none = min(now for now, _, d, _ in ticks if d.goal is None)
    assert cancels[0] == first_none
    assert first_none - last_before == pytest.approx(p.prediction_timeout, abs=TICK)
    cancelled = next(d for _, _, d, _ in ticks if d.cancel)
    assert "prediction_timeout" in cancelled.reason
    assert ("not found" in cancelled.reason) == dark_msgs
    # resumption: the first goal after the cancel is flagged, at most one tick after the first new fit
    after = [(now, d) for now, _, d, _ in ticks if now > cancels[0] and d.goal is not None]
    assert after and after[0][1].resumed
    assert after[0][0] - 11.0 <= TICK + LATENCY + FIT_PERIOD
    assert all(d.goal is not None for now, _, d, _ in ticks if now >= after[0][0])
    assert [d.resumed for _, _, d, _ in ticks if d.goal is not None].count(True) == 2  # start, resumption


def test_repeated_losses_cancel_once_each() -> None:
    road = AnalyticRoad(ROADS["wide_left"])
    finder = PoseFinder(Params(prediction_timeout=1.0))
    ticks = drive(finder, road, 20.0, lambda s: not (3.0 <= s < 6.0 or 10.0 <= s < 15.0))
    cancels = [now for now, _, d, _ in ticks if d.cancel]
    assert len(cancels) == 2
    assert 4.0 < cancels[0] < 4.6 and 11.0 < cancels[1] < 11.6
    assert ticks[-1][2].goal is not None


def test_no_robot_pose_holds_then_cancels() -> None:
    """Without the robot's pose no goal; the navigator keeps its last one while the fit is fresh,
    then one cancel. A NaN pose counts as none (never a NaN goal)."""
    road = AnalyticRoad(0.0)
    finder = PoseFinder(Params(prediction_timeout=2.0))
    robot = road.lane_pose(0.0)
    finder.update_road(road.road(robot), robot, 0.0)
    assert finder.step(robot, 0.5).goal is not None
    for pose in (None, Pose2D(math.nan, 0.0, 0.0)):
        d = finder.step(pose, 1.0)
        assert d.goal is None and not d.cancel and "robot pose" in d.reason
    d = finder.step(None, 2.5)
    assert d.goal is None and d.cancel
    assert not finder.step(None, 3.0).cancel
    finder.update_road(road.road(robot), robot, 3.0)
    d = finder.step(robot, 3.5)
    assert d.goal is not None and d.resumed and road.lane_distance(d.goal.x, d.goal.y) < 1e-6


def test_never_engaged_never_cancels() -> None:
    finder = PoseFinder(Params())
    for now in (0.0, 5.0, 10.0):
        d = finder.step(Pose2D(0.0, 0.0, 0.0), now)
        assert d.goal is None and not d.cancel and "no road message yet" in d.reason


def test_clock_jumping_back_does_not_freeze_the_prediction() -> None:
    """A simulation restarted at t = 0 after 100 s on a hairpin, now on a straight: the old
    prediction (stamped in the future) is dropped at the next tick and the new fits are used;
    no goal after the restart lies off the straight's lane."""
    hairpin, straight = AnalyticRoad(ROADS["hairpin_left"]), AnalyticRoad(0.0)
    finder = PoseFinder(Params())
    before = hairpin.lane_pose(1.0)
    finder.update_road(hairpin.road(before, s_robot=1.0), before, 100.0)
    assert finder.step(before, 100.2).goal is not None
    ticks = drive(finder, straight, 3.0, lambda s: True)
    goals = [(now, d.goal) for now, _, d, _ in ticks if d.goal is not None]
    assert goals and goals[0][0] <= 2 * TICK
    assert all(straight.lane_distance(g.x, g.y) < 1e-6 for _, g in goals)
    assert finder.prediction.stamp < 3.0


# --- obstacles in the right lane: the goal moves to the left lane beside them ------------------

def box_face(road: AnalyticRoad, s: float, lateral: tuple[float, float], n: int = 7) -> np.ndarray:
    """The near face of a box across the road at middle-line arc s, from `lateral[0]` to
    `lateral[1]` left of the middle line: what the lidar sees of it."""
    return np.vstack([road.point(np.array([s]), off) for off in np.linspace(*lateral, n)])


def middle_station(road: AnalyticRoad, x: float, y: float) -> tuple[float, float]:
    """Middle-line arc length and left offset of a point (the road's own geometry, not the fit)."""
    if road.k == 0.0:
        return x, y
    r = 1.0 / road.k
    phi = math.atan2(x, r - y) if road.k > 0 else math.atan2(x, y - r)
    return phi * abs(r), (abs(r) - math.hypot(x, y - r)) * math.copysign(1.0, road.k)


VIEW_END = 2.55           # m of middle line the synthetic detection sees
PLAIN_GOAL_S = 3.05       # ... plus max_extrapolation 0.5: where the goal lies on a straight


@pytest.mark.parametrize("name", ["straight", "wide_left", "wide_right"])
@pytest.mark.parametrize("face_s,lane", [(1.5, "right"), (2.0, "left"), (3.0, "left"), (4.1, "left"),
                                          (4.6, "right"), (-0.5, "right")])
def test_goal_goes_left_beside_an_obstacle_in_the_right_lane(name: str, face_s: float, lane: str) -> None:
    """Goal about 3.05 m ahead (2.8-3.3 m of lane arc on the curves), obstacle_goal_margin 1.2 m:
    a box face in the right lane less than the margin before or behind the goal puts the goal on
    the left-lane centre at the same arc; one 1.5 m ahead (the goal past it by more than the
    margin), one 4.6 m ahead and one behind the robot leave it on the right-lane centre."""
    road = AnalyticRoad(ROADS[name])
    finder = PoseFinder(Params())
    robot = road.lane_pose(0.0)
    finder.update_road(road.road(robot), robot, 0.0)
    plain = finder.goal(robot, 0.0)
    finder.update_obstacles(box_face(road, face_s, (-0.6, -0.3)), 0.0)
    goal = finder.goal(robot, 0.1)
    s_plain, off_plain = middle_station(road, plain.x, plain.y)
    s_goal, off_goal = middle_station(road, goal.x, goal.y)
    assert off_plain == pytest.approx(-W / 2, abs=1e-6)
    assert off_goal == pytest.approx(W / 2 if lane == "left" else -W / 2, abs=1e-6)
    assert s_goal == pytest.approx(s_plain, abs=0.15)  # the same stretch of road (arcs of each lane)
    assert math.remainder(goal.yaw - road.heading(s_goal), 2 * math.pi) == pytest.approx(0.0, abs=1e-6)


def test_margin_is_measured_from_the_goal_along_the_lane() -> None:
    """Straight road: the goal at 3.05 m goes left exactly while the face lies in (1.85, 4.25)."""
    road = AnalyticRoad(0.0)
    robot = road.lane_pose(0.0)
    for face_s in np.arange(1.0, 5.0, 0.05):
        finder = PoseFinder(Params())
        finder.update_road(road.road(robot), robot, 0.0)
        finder.update_obstacles(box_face(road, float(face_s), (-0.6, -0.3)), 0.0)
        left = finder.goal(robot, 0.1).y > 0.0
        assert left == (abs(PLAIN_GOAL_S - face_s) < 1.2), face_s


def test_paths_that_disagree_about_the_obstacle_all_go_left() -> None:
    """Two estimates of the right-lane centre y = -W/2 (straight road, middle line y = 0) whose
    detections reach 2.55 m and 1.5 m: goals at 3.05 m and 2.0 m. A face at 3.25 m is within the
    1.2 m margin of the first goal only; both goals go to the left-lane centre y = +W/2 (averaging a
    moved and an unmoved goal put the goal on the middle line). A face at 4.5 m is beyond the
    margin of both: the goal stays on the right-lane centre."""
    robot = Pose2D(0.0, -W / 2, 0.0)
    path = LinePath(Line(0.0, -W / 2, 1.0, 0.0))
    pred = Prediction((path, path), "line", ("right", "middle"), 0.0, robot,
                      reach=((2.55, -W / 2), (1.5, -W / 2)))
    for face_x, lane_y in ((3.25, W / 2), (4.5, -W / 2)):
        face = np.column_stack([np.full(7, face_x), np.linspace(-0.6, -0.3, 7)])
        goal = goal_from_prediction(pred, robot, Params(lane_width=W), face)
        assert goal.y == pytest.approx(lane_y, abs=1e-9), face_x
        assert goal.x == pytest.approx((3.05 + 2.0) / 2, abs=1e-9), face_x
        assert goal.yaw == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("lateral,why", [((0.3, 0.6), "left lane"), ((-1.4, -1.0), "beside the road")])
def test_obstacles_outside_the_right_lane_leave_the_goal(lateral: tuple[float, float], why: str) -> None:
    road = AnalyticRoad(0.0)
    finder = PoseFinder(Params())
    robot = road.lane_pose(0.0)
    finder.update_road(road.road(robot), robot, 0.0)
    plain = finder.goal(robot, 0.0)
    finder.update_obstacles(box_face(road, 3.0, lateral), 0.0)
    goal = finder.goal(robot, 0.1)
    assert (goal.x, goal.y) == pytest.approx((plain.x, plain.y)), why


def test_stale_or_disabled_obstacles_leave_the_goal() -> None:
    """Lidar points older than obstacle_timeout, or obstacle_goal_margin 0, change nothing; NaN
    points are dropped."""
    road = AnalyticRoad(0.0)
    robot = road.lane_pose(0.0)
    face = np.vstack([box_face(road, 3.0, (-0.6, -0.3)), [[np.nan, -0.45]]])
    for p, now in ((Params(obstacle_timeout=0.5), 0.6), (Params(obstacle_goal_margin=0.0), 0.1)):
        finder = PoseFinder(p)
        finder.update_road(road.road(robot), robot, 0.0)
        plain = finder.goal(robot, 0.0)
        finder.update_obstacles(face, 0.0)
        assert finder.goal(robot, now).y == pytest.approx(plain.y)
    finder = PoseFinder(Params())
    finder.update_obstacles(face, 0.0)
    assert finder.obstacles.shape == (7, 2)
