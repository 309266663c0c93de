"""The PoseFinder's decision logic, free of ROS: road lines → a predicted right-lane centre in the
odom frame (circle or line fit) → a goal ahead of the robot, with the map goal on top.

Frames: road lines arrive in the robot frame (base_footprint) of their stamp; the node gives the
odom pose of that stamp, so the prediction is kept in odom and stays valid while the robot moves
(prediction from odometry) until `prediction_timeout` has passed without a new fit.

The lidar's points (odom) move a goal that would lie at an obstacle in the right lane to the left
lane (`lane_goal`), so that the plan changes lanes early enough at speed.

`PoseFinder.step` is one tick of the node's goal timer: it says whether to send a goal, to cancel
the navigator's goal (once per detection loss) or to do nothing; goals resume with the next fit."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from posefinder.geometry import (
    CirclePath,
    LinePath,
    Path,
    Pose2D,
    finite_points,
    fit_circle,
    fit_line,
    mean_goal,
    wrap_angle,
)
from posefinder.map_goal import Grid, map_goal

LINE_NAMES = ("lineLeft", "lineMiddle", "lineRight", "laneLeft", "laneRight")
MIN_LANE_WIDTH, MAX_LANE_WIDTH = 0.6, 1.2  # m; a reported width outside is not trusted
POLY_STEP = 0.1  # m between points sampled from a line's polynomial when it lacks measured points


@dataclass
class Params:
    """Defaults and ranges of the thesis (table 4.1); GoalAngle is in units of π as there."""

    CRadThresh: float = 6.0          # m (0.5–20): larger fitted radii use the line fit
    GoalDist: float = 4.0            # m (0.5–20): keep below half the costmap width
    GoalAngle: float = 0.33          # π (0.1–2): the circle goal's arc is capped at this angle
    reductionradius: float = 0.1     # m (0.05–2.5): map cells closer than this merge (not the markings)
    MapCostThresh: float = 50.0      # (0–100): map cells above this are road markings
    rate: float = 2.0                # Hz: a new goal this often, so it is never reached
    prediction_timeout: float = 3.0  # s a fit stays valid without a new one
    max_extrapolation: float = 0.5   # m a goal may lie beyond the farthest detected point (along the road)
    min_goal_dist: float = 1.0       # m; the goal never comes closer than this
    lane_width: float = 0.9          # m, used when the detection reports no plausible width
    min_points: int = 3              # points a line needs to be fitted
    use_map: bool = True             # map goal first when a map exists
    map_fov: float = 2.0944          # rad, field of view of the map goal (±60°)
    map_timeout: float = 10.0        # s; an older map is ignored
    obstacle_goal_margin: float = 1.2  # m: a goal this near an obstacle in the right lane goes left (0: off)
    obstacle_timeout: float = 0.5    # s; older obstacle points (the lidar's) are ignored


@dataclass
class LineInput:
    """One carolo_msgs/RoadLine: measured points (N×2, robot frame) and its polynomial."""

    valid: bool = False
    points: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    coefficients: tuple[float, ...] = ()
    x_min: float = 0.0
    x_max: float = 0.0

    def support(self, min_points: int) -> np.ndarray:
        """The measured points, or points of the polynomial over its domain when too few."""
        if not self.valid:
            return np.zeros((0, 2))
        pts = finite_points(self.points)
        if pts.shape[0] >= min_points or not self.coefficients or not self.x_max > self.x_min:
            return pts
        xs = np.arange(self.x_min, self.x_max + 1e-9, POLY_STEP)
        poly = np.column_stack([xs, np.polynomial.polynomial.polyval(xs, list(self.coefficients))])
        return finite_points(poly)


@dataclass
class RoadInput:
    found: bool
    lines: dict[str, LineInput]
    lane_width_left: float = 0.0
    lane_width_right: float = 0.0


@dataclass(frozen=True)
class Prediction:
    """Right-lane centre estimates in the odom frame from one road message."""

    paths: tuple[Path, ...]
    method: str          # "circle" or "line"
    sources: tuple[str, ...]
    stamp: float
    fit_pose: Pose2D
    reach: tuple[tuple[float, float], ...] = ()  # per path: the farthest supported point (odom)


@dataclass(frozen=True)
class Goal:
    x: float
    y: float
    yaw: float
    method: str          # "map", "circle", "line"

    def finite(self) -> bool:
        return all(math.isfinite(v) for v in (self.x, self.y, self.yaw))


@dataclass(frozen=True)
class Decision:
    """What the node does at one tick of the goal timer."""

    goal: Goal | None    # send this goal to the navigator (None: send nothing)
    cancel: bool = False  # cancel the navigator's goal (the first goal-less tick after goals were issued)
    resumed: bool = False  # the first goal after the start or after a cancel
    reason: str = ""      # why there is no goal


def fresh(stamp: float, now: float, timeout: float) -> bool:
    """`stamp` is at most `timeout` old at `now`. A stamp more than `timeout` in the future means
    the clock jumped back (a restarted simulation, a looping bag): not fresh either."""
    return abs(now - stamp) <= timeout


def plausible_width(width: float, default: float) -> float:
    return float(width) if MIN_LANE_WIDTH <= width <= MAX_LANE_WIDTH else default


def right_lane_sources(road: RoadInput, p: Params) -> list[tuple[str, np.ndarray, float]]:
    """(line name, points, offset to the right-lane centre, + to the right of travel) of the
    lines that bound the right lane; fallbacks: one of them, the detected lane centre, the left
    border."""
    w_right = plausible_width(road.lane_width_right, p.lane_width)
    w_left = plausible_width(road.lane_width_left, p.lane_width)
    offsets = {"lineMiddle": w_right / 2, "lineRight": -w_right / 2, "laneRight": 0.0,
               "lineLeft": w_left + w_right / 2}
    usable = {}
    for name in offsets:
        line = road.lines.get(name)
        if line is not None:
            pts = line.support(p.min_points)
            if pts.shape[0] >= p.min_points:
                usable[name] = pts
    for group in (("lineMiddle", "lineRight"), ("lineMiddle",), ("lineRight",), ("laneRight",), ("lineLeft",)):
        if all(n in usable for n in group):
            return [(n, usable[n], offsets[n]) for n in group]
    return []


ORIGIN = Pose2D(0.0, 0.0, 0.0)


def circle_paths(sources: list[tuple[str, np.ndarray, float]], p: Params) -> list[Path] | None:
    """Circle paths offset to the lane centre, or None when the circle approximation does not
    apply: a collinear fit, a lane-centre radius (mean over the sources) above CRadThresh (the
    road is straight), or fits that disagree (opposite turns, centres apart by over a lane)."""
    paths: list[CirclePath] = []
    centres = []
    for _, pts, offset in sources:
        circle = fit_circle(pts, p.min_points)
        if circle is None:
            return None
        lane = CirclePath.along(circle, ORIGIN).offset_right(offset)
        if lane is None:
            return None
        paths.append(lane)
        centres.append((circle.cx, circle.cy))
    if np.mean([pa.circle.r for pa in paths]) > p.CRadThresh:
        return None
    if len({pa.ccw for pa in paths}) > 1:
        return None
    if len(centres) == 2 and math.dist(*centres) > p.lane_width:
        return None
    return list(paths)


def line_paths(sources: list[tuple[str, np.ndarray, float]], p: Params) -> list[Path]:
    paths: list[Path] = []
    for _, pts, offset in sources:
        line = fit_line(pts, p.min_points)
        if line is not None:
            paths.append(LinePath.along(line, ORIGIN).offset_right(offset))
    return paths


def predict(road: RoadInput, fit_pose: Pose2D, stamp: float, p: Params) -> Prediction | None:
    """The right-lane centre from a road message seen at `fit_pose` (odom); None if no line
    supports a fit."""
    if not road.found:
        return None
    sources = right_lane_sources(road, p)
    if not sources:
        return None
    names = tuple(n for n, _, _ in sources)
    paths = circle_paths(sources, p)
    method = "circle"
    if paths is None:
        paths, method = line_paths(sources, p), "line"
    if not paths:
        return None
    reach = []
    for pa, (_, pts, _) in zip(paths, sources, strict=True):
        along = [pa.advance(0.0, 0.0, float(x), float(y)) for x, y in pts]
        far = pts[int(np.argmax(along))]
        reach.append(tuple(fit_pose.to_parent(far[None, :])[0]))
    return Prediction(tuple(pa.transformed(fit_pose) for pa in paths), method, names, stamp, fit_pose, tuple(reach))


def goal_distance(path: Path, reach: tuple[float, float] | None, robot: Pose2D, p: Params) -> float:
    """GoalDist, shortened to at most max_extrapolation beyond the farthest detected point (a
    curve beginning beyond the view would put a farther goal off the lane), never below
    min_goal_dist."""
    if reach is None:
        return p.GoalDist
    ahead = path.advance(robot.x, robot.y, reach[0], reach[1]) + p.max_extrapolation
    return max(min(p.GoalDist, ahead), min(p.min_goal_dist, p.GoalDist))


def obstacle_at_goal(path: Path, robot: Pose2D, dist: float, obstacles: np.ndarray, p: Params) -> bool:
    """An obstacle stands in the right lane at the goal: the nearest obstacle point within
    `lane_width`/2 of the lane centre, ahead of the robot, lies less than `obstacle_goal_margin`
    before or behind the goal (the lidar sees only the near face: the margin behind it covers the
    obstacle's depth and the clearance)."""
    if p.obstacle_goal_margin <= 0.0 or obstacles.shape[0] == 0:
        return False
    along, lateral = path.stations(robot.x, robot.y, obstacles)
    in_lane = (np.abs(lateral) < p.lane_width / 2) & (along > 0.0)
    return bool(in_lane.any()) and abs(dist - float(along[in_lane].min())) < p.obstacle_goal_margin


def lane_goal(path: Path, robot: Pose2D, dist: float, p: Params, left: bool) -> Pose2D:
    """The goal `dist` ahead on the right-lane centre, or `lane_width` left of it (the left-lane
    centre) when `left` (an obstacle stands at it, `obstacle_at_goal`).

    A goal at or beside an obstacle makes the plan squeeze past it and end there, and the lane
    change starts only once the goal has moved beyond it, too late at speed. The left-lane goal
    starts the lane change as soon as the obstacle is seen near the goal, without a goal beyond
    the road the camera saw; once the goal is the margin past the obstacle, it returns to the
    right lane and the robot merges back."""
    goal = path.goal(robot.x, robot.y, dist, p.GoalAngle * math.pi)
    if not left:
        return goal
    return Pose2D(goal.x - p.lane_width * math.sin(goal.yaw), goal.y + p.lane_width * math.cos(goal.yaw), goal.yaw)


def goal_from_prediction(pred: Prediction, robot: Pose2D, p: Params,
                         obstacles: np.ndarray | None = None) -> Goal | None:
    """The mean of the goals along each path of the prediction; `obstacles` (N×2, odom) move all of
    them to the left lane when any path has an obstacle in the right lane at its goal (`lane_goal`):
    one path's goal moved and another's not averaged to a goal on the middle line."""
    reach = pred.reach or (None,) * len(pred.paths)
    seen = np.zeros((0, 2)) if obstacles is None else obstacles
    dists = [goal_distance(pa, r, robot, p) for pa, r in zip(pred.paths, reach, strict=True)]
    left = any(obstacle_at_goal(pa, robot, d, seen, p) for pa, d in zip(pred.paths, dists, strict=True))
    goals = [lane_goal(pa, robot, d, p, left) for pa, d in zip(pred.paths, dists, strict=True)]
    g = mean_goal(goals)
    goal = Goal(g.x, g.y, g.yaw, pred.method)
    return goal if goal.finite() else None


class PoseFinder:
    """Holds the latest prediction and map; `goal` picks map → circle → line; `step` decides per
    timer tick between sending a goal, cancelling the navigator's goal and doing nothing."""

    def __init__(self, params: Params | None = None) -> None:
        self.params = params or Params()
        self.prediction: Prediction | None = None
        self.grid: Grid | None = None
        self.grid_stamp = -math.inf
        self.last_road_result = "none"
        self.last_road_stamp: float | None = None
        self.engaged = False  # goals were issued since the start or the last cancel
        self.obstacles = np.zeros((0, 2))  # the lidar's points in odom
        self.obstacles_stamp = -math.inf

    def update_road(self, road: RoadInput, fit_pose: Pose2D, stamp: float) -> Prediction | None:
        pred = predict(road, fit_pose, stamp, self.params)
        self.last_road_result = pred.method if pred else ("not found" if not road.found else "no usable line")
        self.last_road_stamp = stamp
        if pred is not None and (self.prediction is None or stamp >= self.prediction.stamp):
            self.prediction = pred
        return pred

    def update_map(self, grid: Grid, stamp: float) -> None:
        self.grid, self.grid_stamp = grid, stamp

    def update_obstacles(self, points: np.ndarray, stamp: float) -> None:
        """The lidar's points (N×2, odom) seen at `stamp`; NaN/inf rows are dropped."""
        self.obstacles, self.obstacles_stamp = finite_points(points), stamp

    def fresh_obstacles(self, now: float) -> np.ndarray:
        if fresh(self.obstacles_stamp, now, self.params.obstacle_timeout):
            return self.obstacles
        return np.zeros((0, 2))

    def prediction_valid(self, now: float) -> bool:
        return self.prediction is not None and fresh(self.prediction.stamp, now, self.params.prediction_timeout)

    def step(self, robot: Pose2D | None, now: float, odom_to_map: Pose2D | None = None) -> Decision:
        """One tick of the goal timer at `now`, the robot's odom pose `robot` (None or NaN: unknown).

        A goal whenever one can be computed (a fit younger than `prediction_timeout`, or the map);
        the first tick without one after goals were issued cancels the navigator's goal, the
        following ones do nothing, and the next fit resumes the goals. Without a robot pose no
        goal is sent; the navigator keeps its last one while the fit is fresh, then the cancel."""
        self._forget_future(now)
        if robot is not None and not all(math.isfinite(v) for v in (robot.x, robot.y, robot.yaw)):
            robot = None
        goal = self.goal(robot, now, odom_to_map) if robot is not None else None
        if goal is not None:
            resumed = not self.engaged
            self.engaged = True
            return Decision(goal, resumed=resumed)
        if robot is None:
            reason = "no robot pose (odometry)"
            if self.prediction_valid(now):
                return Decision(None, reason=reason)
        elif self.prediction_valid(now):
            reason = "no finite goal from the road fit"
        else:
            reason = self._no_fit_reason(now)
        return Decision(None, cancel=self.disengage(), reason=reason)

    def disengage(self) -> bool:
        """Forget that goals were issued; True if they were (the navigator's goal is to be cancelled)."""
        cancel, self.engaged = self.engaged, False
        return cancel

    def _no_fit_reason(self, now: float) -> str:
        timeout = self.params.prediction_timeout
        if self.last_road_stamp is None:
            return f"no road fit within prediction_timeout {timeout:.1f} s (no road message yet)"
        return (f"no road fit within prediction_timeout {timeout:.1f} s (last road message "
                f"{now - self.last_road_stamp:.1f} s ago: {self.last_road_result})")

    def _forget_future(self, now: float) -> None:
        """After the clock jumped back, a prediction or map stamped in the future would block
        every newer fit (and a newer map) until the clock caught up: drop them."""
        if self.prediction is not None and self.prediction.stamp - now > self.params.prediction_timeout:
            self.prediction = None
        if self.grid is not None and self.grid_stamp - now > self.params.map_timeout:
            self.grid, self.grid_stamp = None, -math.inf
        if self.obstacles_stamp - now > self.params.obstacle_timeout:
            self.obstacles, self.obstacles_stamp = np.zeros((0, 2)), -math.inf

    def goal(self, robot: Pose2D, now: float, odom_to_map: Pose2D | None = None) -> Goal | None:
        """The goal in odom for the robot's odom pose at `now`; `odom_to_map` is the pose of the
        odom frame in the map frame (None: no map goal)."""
        p = self.params
        fitted = None
        if self.prediction_valid(now):
            fitted = goal_from_prediction(self.prediction, robot, p, self.fresh_obstacles(now))
        mapped = self._map_goal(robot, now, odom_to_map)
        return mapped or fitted

    def _map_goal(self, robot: Pose2D, now: float, odom_to_map: Pose2D | None) -> Goal | None:
        p = self.params
        if not p.use_map or self.grid is None or odom_to_map is None or not fresh(self.grid_stamp, now, p.map_timeout):
            return None
        robot_map = odom_to_map.compose(robot)
        found = map_goal(self.grid, robot_map, p.GoalDist, p.MapCostThresh, p.map_fov, p.reductionradius,
                         p.lane_width)
        if found is None:
            return None
        centre = odom_to_map.to_local(np.array([[found.x, found.y]]))[0]
        yaw = wrap_angle(found.yaw - odom_to_map.yaw)   # the road's direction in odom
        half = p.lane_width / 2
        goal = Goal(float(centre[0] + half * math.sin(yaw)), float(centre[1] - half * math.cos(yaw)), yaw, "map")
        return goal if goal.finite() else None
