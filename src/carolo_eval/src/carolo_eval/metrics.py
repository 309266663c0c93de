"""The metrics of a run from ground truth only, free of ROS: feed time-ordered ground-truth poses
and the other events (contacts, road found flags, simulator stats, rate-miss warnings), then read
`result()`.

Definitions (all lengths along the course are arc lengths of the centre line):
- lane offset: signed lateral offset of the robot centre from the right-lane centre line, + left.
- out of lane: |lane offset| > (lane width − robot width)/2, i.e. the robot body crosses a lane
  marking; it is back in the lane below that limit minus `hysteresis`.
- obstacle zone: around every obstacle on the right lane, from `zone_before` metres before its
  front to `merge_limit` metres after its rear. Leaving the lane there is an avoidance; leaving
  it anywhere else (left-lane obstacles included) is a lane departure.
- avoidance (per right-lane obstacle and lap): the out-of-lane episode under way when the robot
  centre is alongside the obstacle; start = how far before the obstacle centre it began, end = how
  far after the centre it ended, merge distance = end − half the obstacle length (from its rear),
  merged within 2 m per the Carolo rule if that is ≤ `merge_limit`.
- off-road: the robot centre beyond an outer border marking (|offset from the centre line| >
  lane width), back on the road below that minus `hysteresis`.
- collisions: contact events with simulated bodies; a contact with the same body after more than
  `contact_gap` seconds without one is a new event.
- an obstacle is passed when the robot centre is `robot width / 2` beyond its rear without a
  contact with it.
- the run starts at the first truth sample after the robot moved `start_motion` from where it
  stood (or at the window's start when one is given) and ends at the last sample fed.
- rms / max lane offset: over the samples outside obstacle zones (the `_all` variant over all).
- real-time factor: harmonic mean of the simulator's periodic reports (each covers the same sim
  time, so this is total sim time / total wall time).
- controller rate misses: the navigator's cumulative `controller_rate_misses` counter if it
  publishes one, else the count of WARN+ log lines containing "missed its desired rate" and
  "control" (throttled lines: a lower bound).
- laps: per lap (lap 1 from the start to the sample completing it, a last incomplete lap flagged
  `complete: false`): time, mean speed, rms / max lane offset outside obstacle zones, departures
  (by the lap they began in), and the trajectory errors and map-goal fraction below.
- trajectory error (`slam_ate_rms_m`, `ekf_ate_rms_m`): of the SLAM's pose in the map and of the EKF's
  in odom against the truth, after the best rigid alignment over the whole run (evo's APE with
  --align, carolo_eval.trajectory); per lap, the rms of the same errors within the lap.
- competition scores (regulations.md): `free_drive_score_m` = the distance covered along the course
  in the first FREE_DRIVE_S seconds of the run minus 5 m per lane departure begun in them (the rules'
  "two wheels across a marking" is our body crossing one); `obstacle_score` over the first three laps:
  per obstacle meeting in a completed lap +10 for a pass without contact (on the right lane with the
  merge within 2 m), 0 for a later merge, −10 for a collision; with the time those laps took.
- map-goal fraction: of the goals the PoseFinder sent (its `method` reports, not `none`) from lap 2
  on, away from every obstacle (outside `zone_before` before and `merge_limit` after it, either
  lane), the share taken from the map; lap 1 maps.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
from carolo_course.config import load_robot_config
from carolo_course.track import Obstacle, Scenario

from carolo_eval.trajectory import absolute_trajectory_error

RATE_MISS_TEXT = "missed its desired rate"
FREE_DRIVE_S = 120.0          # s of the Free Drive
DEPARTURE_PENALTY_M = 5.0     # m per lane departure in the Free Drive
OBSTACLE_POINTS = 10          # per static obstacle: + for a clean pass, − for a collision
OBSTACLE_LAPS = 3             # laps of the Obstacle Evasion Course


def robot_width(config: Path | str | None = None) -> float:
    """The robot's width from its config file (2 × geometry.base_radius); default: the ArloBot's."""
    if not config:
        import rospkg

        config = Path(rospkg.RosPack().get_path("carolo_description")) / "config" / "arlobot.yaml"
    return 2.0 * load_robot_config(Path(config)).geometry.base_radius


@dataclass
class EvalParams:
    robot_width: float = field(default_factory=robot_width)   # m, from the robot config
    hysteresis: float = 0.02        # m
    zone_before: float = 3.0        # m before a right-lane obstacle's front where an avoidance may start
    merge_limit: float = 2.0        # m after its rear (the Carolo rule)
    contact_gap: float = 0.5        # s
    start_motion: float = 0.02      # m the robot must have moved before the run's clock starts


@dataclass
class Episode:
    """One stretch out of the lane (or off the road), in unwrapped arc length `u` and time."""

    u_start: float
    t_start: float
    u_end: float | None = None
    t_end: float | None = None
    max_offset: float = 0.0
    zone: tuple[int, int] | None = None   # (obstacle index, lap) if it began in an obstacle zone
    lap: int = 1                          # the lap it began in


@dataclass
class Encounter:
    """An obstacle met on one lap: times the robot reached its zone and got past it."""

    obstacle: int
    lap: int
    t_reach: float
    u_obstacle: float                     # the obstacle centre's unwrapped arc length at this meeting
    t_pass: float | None = None
    alongside_episode: int | None = None  # index of the out-of-lane episode under way alongside
    alongside_seen: bool = False


@dataclass
class LapAccumulator:
    t_start: float
    distance: float = 0.0
    sq_sum: float = 0.0
    samples_outside: int = 0
    max_offset: float = 0.0


@dataclass
class Window:
    start: float = -math.inf
    stop: float = math.inf

    def contains(self, t: float) -> bool:
        return self.start <= t <= self.stop


class ScenarioEvaluator:
    """Streaming metrics; truth samples must come in time order, the other events in any order."""

    def __init__(self, scenario: Scenario, params: EvalParams | None = None, window: Window | None = None,
                 laps_target: int | None = None) -> None:
        """`laps_target`: the evaluation stops at the sample completing that many laps, and
        obstacles met beyond them (in the approach zone of the next lap) are not counted."""
        self.sc = scenario
        self.laps_target = laps_target
        self.tr = scenario.track
        self.p = params or EvalParams()
        self.window = window or Window()
        self.limit = (self.tr.lane_width - self.p.robot_width) / 2.0
        self.right = self.tr.lane_offset("right")
        self.blocking = [i for i, o in enumerate(scenario.obstacles) if o.lane == "right"]
        self.started = False
        self.stopped = False
        self.t_first = math.nan
        self.t_last = math.nan
        self.u0 = 0.0
        self.u = 0.0
        self.s_prev = 0.0
        self.xy_prev: tuple[float, float] | None = None
        self.anchor: tuple[float, float] | None = None
        self.distance = 0.0
        self.lap_ends: list[float] = []
        self.samples = 0
        self.sq_sum = 0.0
        self.sq_sum_all = 0.0
        self.samples_outside = 0
        self.max_offset = 0.0
        self.max_offset_all = 0.0
        self.lane_offset = math.nan
        self.lane_episodes: list[Episode] = []
        self.road_episodes: list[Episode] = []
        self.encounters: dict[tuple[int, int], Encounter] = {}
        self.pending: list[tuple[str, float, object]] = []
        self.contacts: list[tuple[float, str]] = []
        self.road_flags: list[tuple[float, bool]] = []
        self.rtf_reports: list[tuple[float, float]] = []
        self.rate_miss_logs: list[tuple[float, str]] = []
        self.miss_counter: list[tuple[float, int]] = []
        self.lap_acc: list[LapAccumulator] = []
        self.truth_t: list[float] = []
        self.truth_xy: list[tuple[float, float]] = []
        self.truth_u: list[float] = []
        self.estimates: dict[str, list[tuple[float, float, float]]] = {}
        self.goal_methods: list[tuple[float, str]] = []

    # -- input ------------------------------------------------------------------------------
    def add_pose(self, t: float, x: float, y: float) -> None:
        """A ground-truth position (world frame) at sim time t."""
        if self.stopped or not self.window.contains(t) or not (math.isfinite(x) and math.isfinite(y)):
            return
        if self.started and t <= self.t_last:
            return
        s_arr, off_arr = self.tr.project(x, y)
        s, off = float(s_arr[0]), float(off_arr[0])
        if not self.started:
            if not self._moving(t, x, y):
                return
            self._start(t, s)
        else:
            ds = s - self.s_prev
            if self.tr.closed:
                ds = math.remainder(ds, self.tr.length)
            if abs(ds) < 1.0:  # a jump of the projection between distant segments is no motion
                self.u += ds
            step = math.hypot(x - self.xy_prev[0], y - self.xy_prev[1])
            self.distance += step
            self.lap_acc[-1].distance += step
        self.s_prev, self.xy_prev, self.t_last = s, (x, y), t
        self.samples += 1
        self.truth_t.append(t)
        self.truth_xy.append((x, y))
        self.truth_u.append(self.u)
        lap = self.lap_acc[-1]
        lap_done = self.u - self.u0 >= (len(self.lap_ends) + 1) * self.tr.length
        lane = off - self.right
        self.lane_offset = lane
        zone = self._zone(self.u)
        self.sq_sum_all += lane * lane
        self.max_offset_all = max(self.max_offset_all, abs(lane))
        if zone is None:
            self.sq_sum += lane * lane
            self.samples_outside += 1
            self.max_offset = max(self.max_offset, abs(lane))
            lap.sq_sum += lane * lane
            lap.samples_outside += 1
            lap.max_offset = max(lap.max_offset, abs(lane))
        self._episode(self.lane_episodes, abs(lane), self.limit, t, zone)
        self._episode(self.road_episodes, abs(off), self.tr.lane_width, t, None)
        self._encounters(t)
        if lap_done:
            self.lap_ends.append(t)
            self.lap_acc.append(LapAccumulator(t))
        if lap_done and self.laps_target is not None and self.laps >= self.laps_target:
            self.stop()  # the run ends with the sample completing its last lap

    def add_contact(self, t: float, bodies: list[str]) -> None:
        self._event("contact", t, bodies)

    def add_road(self, t: float, found: bool) -> None:
        self._event("road", t, bool(found))

    def add_stats(self, t: float, real_time_factor: float) -> None:
        self._event("rtf", t, float(real_time_factor))

    def add_log(self, t: float, level: int, text: str) -> None:
        """A log line (rosgraph_msgs/Log levels: WARN = 4)."""
        if level >= 4 and RATE_MISS_TEXT in text:
            self._event("miss_log", t, text)

    def add_miss_counter(self, t: float, count: int) -> None:
        self._event("miss_counter", t, int(count))

    def add_estimate(self, source: str, t: float, x: float, y: float) -> None:
        """A pose estimate of `source` ("slam", "ekf") in its own frame at sim time t."""
        if math.isfinite(t) and math.isfinite(x) and math.isfinite(y):
            self._event("estimate", t, (source, x, y))

    def add_goal_method(self, t: float, method: str) -> None:
        """The PoseFinder's source of its goal at t ("map", "circle", "line", "none")."""
        self._event("method", t, str(method))

    def stop(self) -> None:
        """Freeze at the last truth sample: later events are ignored."""
        if self.started:
            self.window = Window(self.window.start if math.isfinite(self.window.start) else self.t_first,
                                 self.t_last)
            # events stamped after the last truth sample arrived before the freeze: an offline
            # evaluation over the same window must see exactly the same ones
            for events in (self.contacts, self.road_flags, self.rtf_reports, self.rate_miss_logs,
                           self.miss_counter, self.goal_methods, *self.estimates.values()):
                events[:] = [e for e in events if self.window.contains(e[0])]
        self.stopped = True

    # -- state ------------------------------------------------------------------------------
    @property
    def laps(self) -> int:
        return len(self.lap_ends)

    @property
    def progress(self) -> float:
        return self.u - self.u0 if self.started else 0.0

    def _moving(self, t: float, x: float, y: float) -> bool:
        """The run starts when the robot first moves (the simulator runs before the driver is up),
        or at once inside an explicitly given window."""
        if math.isfinite(self.window.start):
            return True
        if self.anchor is None:
            self.anchor = (x, y)
        return math.hypot(x - self.anchor[0], y - self.anchor[1]) > self.p.start_motion

    def _start(self, t: float, s: float) -> None:
        self.started = True
        self.t_first = t
        self.u0 = self.u = s
        self.lap_acc.append(LapAccumulator(t))
        self.window = Window(t, self.window.stop)
        pending, self.pending = self.pending, []
        for kind, te, value in pending:
            self._event(kind, te, value)

    def _event(self, kind: str, t: float, value: object) -> None:
        if not self.started:
            if not self.stopped:
                self.pending.append((kind, t, value))
            return
        if not self.window.contains(t):
            return
        if kind == "contact":
            self.contacts.extend((t, b) for b in value)
        elif kind == "road":
            self.road_flags.append((t, value))
        elif kind == "rtf":
            self.rtf_reports.append((t, value))
        elif kind == "miss_log":
            self.rate_miss_logs.append((t, value))
        elif kind == "miss_counter":
            self.miss_counter.append((t, value))
        elif kind == "estimate":
            source, x, y = value
            self.estimates.setdefault(source, []).append((t, x, y))
        elif kind == "method":
            self.goal_methods.append((t, value))

    def _obstacle_d(self, u: float, ob: Obstacle) -> tuple[float, int]:
        """Signed distance along the course from the obstacle's centre to the robot at unwrapped
        arc length u, and the lap of this meeting (1: the first time the robot comes by)."""
        if not self.tr.closed:
            return u - ob.s, 1
        d = math.remainder(u - ob.s, self.tr.length)
        return d, math.floor((u - d - self.u0) / self.tr.length + 1e-9) + 1

    def _in_zone(self, d: float, ob: Obstacle) -> bool:
        """Whether the signed distance d from the obstacle's centre lies in its zone."""
        return -(ob.length / 2 + self.p.zone_before) <= d <= ob.length / 2 + self.p.merge_limit

    def _zone(self, u: float) -> tuple[int, int] | None:
        for i in self.blocking:
            ob = self.sc.obstacles[i]
            d, lap = self._obstacle_d(u, ob)
            if self._in_zone(d, ob):
                return i, lap
        return None

    def _episode(self, episodes: list[Episode], value: float, limit: float, t: float,
                 zone: tuple[int, int] | None) -> None:
        current = episodes[-1] if episodes and episodes[-1].t_end is None else None
        if current is None and value > limit:
            episodes.append(Episode(self.u, t, max_offset=value, zone=zone, lap=len(self.lap_ends) + 1))
        elif current is not None:
            current.max_offset = max(current.max_offset, value)
            if value < limit - self.p.hysteresis:
                current.u_end, current.t_end = self.u, t

    def _encounters(self, t: float) -> None:
        for i, ob in enumerate(self.sc.obstacles):
            d, lap = self._obstacle_d(self.u, ob)
            key = (i, lap)
            if d < -(ob.length / 2 + self.p.zone_before):
                continue
            enc = self.encounters.get(key)
            if enc is None:
                if d > ob.length / 2 + self.p.merge_limit:
                    continue  # started beyond this obstacle: not met on this lap
                enc = self.encounters[key] = Encounter(i, lap, t, self.u - d)
            if not enc.alongside_seen and d >= 0.0:
                enc.alongside_seen = True
                active = self.lane_episodes and self.lane_episodes[-1].t_end is None
                enc.alongside_episode = len(self.lane_episodes) - 1 if active else None
            if enc.t_pass is None and d >= ob.length / 2 + self.p.robot_width / 2:
                enc.t_pass = t

    # -- output -----------------------------------------------------------------------------
    def _collision_events(self) -> list[tuple[float, str]]:
        events, last = [], {}
        for t, body in sorted(self.contacts):
            if t - last.get(body, -math.inf) > self.p.contact_gap:
                events.append((t, body))
            last[body] = t
        return events

    def _avoidance(self, enc: Encounter, contacts: list[tuple[float, str]]) -> dict:
        ob = self.sc.obstacles[enc.obstacle]
        body = f"obstacle_{enc.obstacle}"
        t_end = (enc.t_pass if enc.t_pass is not None else self.t_last) + self.p.contact_gap
        collided = any(b == body and enc.t_reach <= t <= t_end for t, b in contacts)
        out = {"obstacle": enc.obstacle, "lap": enc.lap, "lane": ob.lane, "s": ob.s,
               "passed": enc.t_pass is not None and not collided, "collided": collided}
        if ob.lane != "right":
            return out
        start = end = None
        merge = 0.0 if enc.alongside_seen else None
        finished = enc.alongside_seen
        if enc.alongside_episode is not None:
            ep = self.lane_episodes[enc.alongside_episode]
            start = enc.u_obstacle - ep.u_start
            end = (ep.u_end if ep.u_end is not None else self.u) - enc.u_obstacle
            merge = max(0.0, end - ob.length / 2)
            finished = ep.u_end is not None
        out.update({"start_before_m": _r(start), "end_after_m": _r(end), "merge_distance_m": _r(merge),
                    "merge_finished": finished,
                    "merged_within_2m": bool(finished and merge is not None and merge <= self.p.merge_limit)})
        return out

    def result(self) -> dict:
        duration = self.t_last - self.t_first if self.started else 0.0
        contacts = self._collision_events()
        encounters = sorted(self.encounters.values(), key=lambda e: (e.t_reach, e.obstacle))
        if self.laps_target is not None and self.laps >= self.laps_target:
            encounters = [e for e in encounters if e.lap <= self.laps_target]
        avoid = [self._avoidance(e, contacts) for e in encounters]
        errors = self._trajectory_errors()
        methods = self._goal_methods_by_lap()
        right = [a for a in avoid if a["lane"] == "right" and "merge_distance_m" in a]
        merges = [a["merge_distance_m"] for a in right if a["merge_distance_m"] is not None]
        departures = [e for e in self.lane_episodes if e.zone is None]
        out_time = sum((e.t_end if e.t_end is not None else self.t_last) - e.t_start for e in departures)
        found = [f for _, f in self.road_flags]
        rtfs = [v for _, v in self.rtf_reports if v > 0]
        if self.miss_counter:
            misses, miss_source = max(c for _, c in self.miss_counter), "counter"
        else:
            misses = sum(1 for _, m in self.rate_miss_logs if "control" in m.lower())
            miss_source = "log"
        by_body: dict[str, int] = {}
        for _, b in contacts:
            by_body[b] = by_body.get(b, 0) + 1
        return {
            "scenario": self.sc.name, "scenario_source": self.sc.source, "track": self.tr.name,
            "track_length_m": _r(self.tr.length),
            "window": [_r(self.window.start, 4), _r(self.t_last, 4)] if self.started else [None, None],
            "samples": self.samples,
            "laps_completed": self.laps,
            "lap_times_s": [_r(b - a) for a, b in zip([self.t_first, *self.lap_ends], self.lap_ends, strict=False)],
            "progress_m": _r(self.progress),
            "distance_m": _r(self.distance),
            "duration_s": _r(duration),
            "mean_speed_mps": _r(self.distance / duration if duration > 0 else 0.0),
            "lane_departure_limit_m": _r(self.limit, 4),
            "lane_departures": len(departures),
            "departure_events": [{"t": _r(e.t_start), "s": _r(float(self.tr.wrap(e.u_start))),
                                  "max_offset_m": _r(e.max_offset)} for e in departures],
            "time_out_of_lane_s": _r(out_time),
            "offroad_events": len(self.road_episodes),
            "collisions": len(contacts),
            "collisions_by_body": by_body,
            "obstacles_total": len(avoid),
            "obstacles_passed": sum(1 for a in avoid if a["passed"]),
            "avoidances_total": len(right),
            "merges_within_2m": sum(1 for a in right if a["merged_within_2m"]),
            "max_merge_distance_m": _r(max(merges)) if merges else None,
            "avoidances": avoid,
            "rms_lane_offset_m": _r(math.sqrt(self.sq_sum / self.samples_outside) if self.samples_outside else 0.0),
            "max_lane_offset_m": _r(self.max_offset),
            "rms_lane_offset_all_m": _r(math.sqrt(self.sq_sum_all / self.samples) if self.samples else 0.0),
            "max_lane_offset_all_m": _r(self.max_offset_all),
            "detection_rate": _r(float(np.mean(found)), 4) if found else None,
            "road_messages": len(found),
            "real_time_factor": _r(len(rtfs) / sum(1.0 / v for v in rtfs)) if rtfs else None,
            "rtf_reports": len(rtfs),
            "controller_rate_misses": misses,
            "controller_rate_misses_source": miss_source,
            "rate_miss_warnings": len(self.rate_miss_logs),
            "laps": self._lap_results(departures, errors, methods),
            **{f"{source}_ate_rms_m": _r(e.rms, 4) if e else None for source, e in errors.items()},
            **{f"{source}_ate_max_m": _r(e.max, 4) if e else None for source, e in errors.items()},
            "map_goal_fraction": _r(_map_goal_fraction(methods), 4),
            **self._free_drive(departures),
            **self._obstacle_score(avoid),
            "params": asdict(self.p),
        }

    # -- competition scores -------------------------------------------------------------------
    def _free_drive(self, departures: list[Episode]) -> dict:
        if not self.started:
            return {"free_drive_score_m": None, "free_drive_distance_m": None, "free_drive_complete": False}
        end = self.t_first + FREE_DRIVE_S
        covered = float(np.interp(min(end, self.t_last), self.truth_t, self.truth_u)) - self.u0
        penalties = sum(1 for e in departures if e.t_start <= end)
        return {"free_drive_score_m": _r(covered - DEPARTURE_PENALTY_M * penalties),
                "free_drive_distance_m": _r(covered), "free_drive_departures": penalties,
                "free_drive_complete": self.t_last >= end}

    def _obstacle_score(self, avoid: list[dict]) -> dict:
        laps = min(self.laps, OBSTACLE_LAPS)   # completed laps only: the attempt counts after a full lap
        counted = [a for a in avoid if a["lap"] <= laps]
        score = 0
        for a in counted:
            if a["collided"]:
                score -= OBSTACLE_POINTS
            elif a["passed"] and (a["lane"] != "right" or a.get("merged_within_2m")):
                score += OBSTACLE_POINTS
        time = (self.lap_ends[laps - 1] - self.t_first) if laps else None
        return {"obstacle_score": score, "obstacle_score_max": OBSTACLE_POINTS * len(self.sc.obstacles) * laps,
                "obstacle_score_laps": laps, "obstacle_score_time_s": _r(time)}

    # -- per lap, trajectory errors, map goals ------------------------------------------------
    def _lap_of(self, t: np.ndarray) -> np.ndarray:
        """1-based lap of each time (the sample completing a lap belongs to it)."""
        return np.searchsorted(np.asarray(self.lap_ends), t, side="left") + 1

    def _trajectory_errors(self) -> dict:
        truth_t, truth_xy = np.asarray(self.truth_t), np.asarray(self.truth_xy).reshape(-1, 2)
        out = {}
        for source in ("slam", "ekf"):
            samples = [e for e in self.estimates.get(source, []) if self.window.contains(e[0])]
            if not samples:
                out[source] = None
                continue
            est = np.asarray(samples)
            out[source] = absolute_trajectory_error(est[:, 0], est[:, 1:], truth_t, truth_xy)
        return out

    def _lap_results(self, departures: list[Episode], errors: dict, methods: dict[int, list[bool]]) -> list[dict]:
        ends = [*self.lap_ends, self.t_last] if self.started else []
        laps = []
        for i, acc in enumerate(self.lap_acc[: len(ends)]):
            complete = i < len(self.lap_ends)
            duration = ends[i] - acc.t_start
            if not complete and duration <= 0.0:
                continue  # the run ended with the sample completing the last lap
            lap = {"lap": i + 1, "complete": complete, "time_s": _r(duration),
                   "mean_speed_mps": _r(acc.distance / duration if duration > 0 else 0.0),
                   "rms_lane_offset_m": _r(math.sqrt(acc.sq_sum / acc.samples_outside)
                                           if acc.samples_outside else 0.0),
                   "max_lane_offset_m": _r(acc.max_offset),
                   "lane_departures": sum(1 for e in departures if e.lap == i + 1)}
            for source, e in errors.items():
                if e is not None:
                    mine = e.errors[self._lap_of(e.stamps) == i + 1]
                    lap[f"{source}_ate_rms_m"] = _r(float(np.sqrt(np.mean(mine**2))), 4) if mine.size else None
            if methods:
                sent = methods.get(i + 1, [])
                lap["map_goal_fraction"] = _r(sum(sent) / len(sent), 4) if sent else None
            laps.append(lap)
        return laps

    def _obstacle_free(self, u: float) -> bool:
        return not any(self._in_zone(self._obstacle_d(u, ob)[0], ob) for ob in self.sc.obstacles)

    def _goal_methods_by_lap(self) -> dict[int, list[bool]]:
        """Per lap, for every goal sent away from obstacles: was it a map goal."""
        sent = [(t, m) for t, m in self.goal_methods if m != "none" and self.window.contains(t)]
        if not sent or not self.truth_t:
            return {}
        t = np.array([t for t, _ in sent])
        u = np.interp(t, self.truth_t, self.truth_u)
        laps = self._lap_of(t)
        out: dict[int, list[bool]] = {}
        for (_, method), ui, lap in zip(sent, u, laps, strict=True):
            if self._obstacle_free(float(ui)):
                out.setdefault(int(lap), []).append(method == "map")
        return out



def _map_goal_fraction(methods: dict[int, list[bool]]) -> float | None:
    """The share of map goals from lap 2 on (lap 1 maps)."""
    later = [m for lap, ms in methods.items() if lap >= 2 for m in ms]
    return sum(later) / len(later) if later else None


def _r(v: float | None, digits: int = 3) -> float | None:
    return None if v is None or not math.isfinite(v) else round(float(v), digits)
