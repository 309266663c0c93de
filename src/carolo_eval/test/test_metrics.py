"""The metrics against constructed trajectories on the shipped courses (the expected figures come
from the constructed offset profiles and the course geometry)."""
from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import pytest
from carolo_course.track import Scenario, load_scenario
from carolo_eval.metrics import FREE_DRIVE_S as FREE_DRIVE
from carolo_eval.metrics import EvalParams, ScenarioEvaluator, Window

RATE = 20.0   # Hz of the constructed ground truth
SPEED = 1.0   # m/s along the centre line


def right_lane_length(sc: Scenario) -> float:
    pts = sc.track.sample(0.01, sc.track.lane_offset("right"))
    return float(np.sum(np.hypot(*np.diff(pts, axis=0).T)))


def drive(ev: ScenarioEvaluator, sc: Scenario, lane_offset: Callable[[float], float], laps: float = 1.0,
          t0: float = 0.0, s0: float = 0.0, wrap: bool = True) -> float:
    """Feed poses moving at SPEED along the centre line with the given offset from the right-lane
    centre (+ left) at the arc length (unwrapped if not `wrap`); returns the last time."""
    tr = sc.track
    n = int(laps * tr.length / SPEED * RATE) + 4
    t = t0
    for k in range(n):
        s = s0 + k * SPEED / RATE
        x, y, _ = tr.pose_at(s, tr.lane_offset("right") + lane_offset(s % tr.length if wrap else s))
        t = t0 + k / RATE
        ev.add_pose(t, float(x[0]), float(y[0]))
    return t


@pytest.fixture(scope="module")
def default() -> Scenario:
    return load_scenario("default")


@pytest.fixture(scope="module")
def obstacles_right() -> Scenario:
    return load_scenario("obstacles_right")


def test_centred_lap(default: Scenario) -> None:
    ev = ScenarioEvaluator(default)
    drive(ev, default, lambda s: 0.0)
    r = ev.result()
    assert r["laps_completed"] == 1
    assert r["lane_departures"] == 0 and r["offroad_events"] == 0 and r["collisions"] == 0
    assert r["rms_lane_offset_m"] == pytest.approx(0.0, abs=1e-3)
    # the right lane is the outer one of a counter-clockwise course: longer than the centre line
    assert r["distance_m"] == pytest.approx(right_lane_length(default), rel=0.005)
    assert r["mean_speed_mps"] == pytest.approx(right_lane_length(default) / default.track.length * SPEED, rel=0.01)
    assert r["lap_times_s"][0] == pytest.approx(default.track.length / SPEED, abs=2 / RATE)
    assert r["obstacles_total"] == 0 and r["max_merge_distance_m"] is None
    assert r["detection_rate"] is None and r["real_time_factor"] is None


def test_constant_offset_rms_and_sign(default: Scenario) -> None:
    ev = ScenarioEvaluator(default)
    drive(ev, default, lambda s: 0.1, laps=0.5)
    assert ev.lane_offset == pytest.approx(0.1, abs=1e-6)  # + is to the left
    r = ev.result()
    assert r["rms_lane_offset_m"] == pytest.approx(0.1, abs=1e-3)
    assert r["max_lane_offset_m"] == pytest.approx(0.1, abs=1e-3)
    assert r["lane_departures"] == 0


def bump(center: float, height: float, half_width: float = 0.5) -> Callable[[float], float]:
    return lambda s: height * max(0.0, 1.0 - abs(s - center) / half_width)


def test_departures_with_the_limit_and_hysteresis(default: Scenario) -> None:
    limit = (0.9 - 0.449) / 2
    p = EvalParams()
    profile_parts = [bump(3.0, 0.30), bump(12.0, limit - 0.005), bump(30.0, -0.35)]

    def profile(s: float) -> float:
        # dithering around the limit within the hysteresis must count once
        dither = (limit + 0.005 if int(s * 20) % 2 else limit - 0.01) if 40.0 <= s <= 42.0 else 0.0
        return sum(f(s) for f in profile_parts) + dither

    ev = ScenarioEvaluator(default, p)
    drive(ev, default, profile)
    r = ev.result()
    assert r["lane_departures"] == 3
    ev_s = [e["s"] for e in r["departure_events"]]
    assert ev_s[0] == pytest.approx(3.0 - 0.5 * (1 - limit / 0.30), abs=0.1)
    assert ev_s[1] == pytest.approx(30.0 - 0.5 * (1 - limit / 0.35), abs=0.1)
    assert 40.0 <= ev_s[2] <= 40.2
    assert r["departure_events"][1]["max_offset_m"] == pytest.approx(0.35, abs=0.03)
    assert r["max_lane_offset_m"] == pytest.approx(0.35, abs=0.03)


def test_offroad_beyond_the_right_border(default: Scenario) -> None:
    ev = ScenarioEvaluator(default)
    drive(ev, default, bump(5.0, -0.7, 1.0), laps=0.3)   # centre 0.25 m beyond the right border
    r = ev.result()
    assert r["offroad_events"] == 1 and r["lane_departures"] == 1


def avoidance_profile(sc: Scenario, back_start: float, back_len: float = 1.0) -> Callable[[float], float]:
    """Over to the left lane from 2.5 m to 1.5 m before each right-lane obstacle, back from
    `back_start` after it over `back_len`."""
    w = sc.track.lane_width
    blocks = [o.s for o in sc.obstacles if o.lane == "right"]

    def f(s: float) -> float:
        best = 0.0
        for so in blocks:
            d = s - so
            up = np.clip((d + 2.5) / 1.0, 0.0, 1.0)
            down = np.clip(1.0 - (d - back_start) / back_len, 0.0, 1.0)
            best = max(best, float(min(up, down)))
        return w * best

    return f


def test_avoidances_on_obstacles_right(obstacles_right: Scenario) -> None:
    sc = obstacles_right
    ev = ScenarioEvaluator(sc)
    drive(ev, sc, avoidance_profile(sc, back_start=1.0))
    r = ev.result()
    limit = (0.9 - 0.449) / 2
    frac_out = limit / 0.9                    # the ramp fraction where the body crosses the middle line
    frac_in = (limit - 0.02) / 0.9            # back inside with the hysteresis
    assert r["lane_departures"] == 0
    assert r["obstacles_total"] == 5 and r["obstacles_passed"] == 5 and r["avoidances_total"] == 5
    assert r["merges_within_2m"] == 5
    for a in r["avoidances"]:
        assert a["start_before_m"] == pytest.approx(2.5 - frac_out, abs=0.1)
        assert a["end_after_m"] == pytest.approx(1.0 + (1 - frac_in), abs=0.1)
        assert a["merge_distance_m"] == pytest.approx(1.0 + (1 - frac_in) - 0.2, abs=0.1)
    assert r["max_merge_distance_m"] == pytest.approx(1.0 + (1 - frac_in) - 0.2, abs=0.1)
    assert r["rms_lane_offset_m"] == pytest.approx(0.0, abs=1e-3)  # outside the zones
    assert r["rms_lane_offset_all_m"] > 0.2


def test_late_merge_fails_the_carolo_rule(obstacles_right: Scenario) -> None:
    sc = obstacles_right
    ev = ScenarioEvaluator(sc)
    drive(ev, sc, avoidance_profile(sc, back_start=2.5, back_len=1.0))
    r = ev.result()
    assert r["merges_within_2m"] == 0
    assert r["max_merge_distance_m"] == pytest.approx(2.5 + (1 - (0.2255 - 0.02) / 0.9) - 0.2, abs=0.1)
    assert r["obstacles_passed"] == 5


def test_collisions_and_passing(obstacles_right: Scenario) -> None:
    """Straight through obstacle 0 (s 5 m): the contacts make one collision event per touch."""
    sc = obstacles_right
    ev = ScenarioEvaluator(sc)
    t_hit = 4.8 / SPEED
    for k in range(60):  # 0.3 s of contact at 200 Hz
        ev.add_contact(t_hit + k * 0.005, ["obstacle_0"])
    for k in range(20):  # a second touch 1 s later
        ev.add_contact(t_hit + 1.0 + k * 0.005, ["obstacle_0"])
    drive(ev, sc, lambda s: 0.0, laps=0.3)
    r = ev.result()
    assert r["collisions"] == 2 and r["collisions_by_body"] == {"obstacle_0": 2}
    a0 = next(a for a in r["avoidances"] if a["obstacle"] == 0)
    assert a0["collided"] and not a0["passed"]
    assert r["obstacles_passed"] == r["obstacles_total"] - 1


def test_left_lane_obstacles_have_no_zone() -> None:
    sc = load_scenario("obstacles_left")
    ev = ScenarioEvaluator(sc)
    drive(ev, sc, bump(sc.obstacles[0].s + 0.5, 0.4), laps=0.3)
    r = ev.result()
    assert r["lane_departures"] == 1
    assert r["obstacles_total"] >= 1 and all(a["passed"] for a in r["avoidances"])


def test_three_laps_from_mid_course(default: Scenario) -> None:
    ev = ScenarioEvaluator(default)
    drive(ev, default, lambda s: 0.0, laps=3.01, s0=20.0)
    r = ev.result()
    assert r["laps_completed"] == 3
    assert r["lap_times_s"] == pytest.approx([default.track.length / SPEED] * 3, abs=2 / RATE)


def test_other_sources_and_window(default: Scenario) -> None:
    ev = ScenarioEvaluator(default)
    ev.add_road(-1.0, True)                      # before the first pose: dropped
    ev.add_road(0.5, False)                      # before the first pose arrives, inside the run: kept
    for k in range(9):
        ev.add_road(1.0 + k * 0.1, True)
    ev.add_stats(10.0, 2.0)
    ev.add_stats(20.0, 4.0)
    ev.add_stats(0.5, 0.0)                       # the simulator's first report before any measurement
    ev.add_log(3.0, 4, "move_base: control loop missed its desired rate of 5.00 Hz")
    ev.add_log(3.1, 4, "move_base: planner loop missed its desired rate of 1.00 Hz")
    ev.add_log(3.2, 2, "control loop missed its desired rate")  # INFO: ignored
    t_end = drive(ev, default, lambda s: 0.0, laps=0.5, t0=0.2)
    ev.add_pose(t_end - 1.0, 0.0, 0.0)           # out of order: ignored
    ev.stop()
    ev.add_road(t_end - 0.01, True)              # late, but inside the window: kept
    ev.add_road(t_end + 1.0, True)               # after the stop: ignored
    ev.add_pose(t_end + 1.0, 0.0, 0.0)
    r = ev.result()
    assert r["road_messages"] == 11 and r["detection_rate"] == pytest.approx(10 / 11, abs=1e-4)
    assert r["real_time_factor"] == pytest.approx(2 / (1 / 2.0 + 1 / 4.0), abs=1e-3)
    assert r["controller_rate_misses"] == 1 and r["rate_miss_warnings"] == 2
    assert r["window"] == [pytest.approx(0.25), pytest.approx(t_end)]  # from the first moving sample
    ev2 = ScenarioEvaluator(default)
    ev2.add_miss_counter(1.0, 7)
    ev2.add_log(1.0, 4, "control loop missed its desired rate")
    drive(ev2, default, lambda s: 0.0, laps=0.05)
    assert ev2.result()["controller_rate_misses"] == 7
    assert ev2.result()["controller_rate_misses_source"] == "counter"


def test_explicit_window_reproduces_a_sub_run(default: Scenario) -> None:
    full = ScenarioEvaluator(default, window=Window(5.0, 30.0))
    part = ScenarioEvaluator(default, window=Window(5.0, math.inf))
    drive(full, default, bump(20.0, 0.3))
    t = 0.0
    for k in range(int(40 * RATE)):  # the same poses, but only those in the window
        t = k / RATE
        if 5.0 <= t <= 30.0:
            s = k * SPEED / RATE
            x, y, _ = default.track.pose_at(s, default.track.lane_offset("right") + bump(20.0, 0.3)(s))
            part.add_pose(t, float(x[0]), float(y[0]))
    a, b = full.result(), part.result()
    assert a == b
    assert math.isclose(a["duration_s"], 25.0, abs_tol=0.06)


def test_the_clock_starts_when_the_robot_moves(default: Scenario) -> None:
    """The simulator runs before the driver is up: standing still (with physics jitter) at the
    start does not count into the duration or the mean speed."""
    ev = ScenarioEvaluator(default)
    x0, y0, _ = default.start_pose()
    rng = np.random.default_rng(0)
    for k in range(int(3 * RATE)):
        ev.add_pose(k / RATE, x0 + rng.normal(0, 1e-4), y0 + rng.normal(0, 1e-4))
    assert not ev.started
    ev.add_road(1.0, True)  # while standing: outside the run
    drive(ev, default, lambda s: 0.0, laps=0.2, t0=3.0)
    r = ev.result()
    assert r["window"][0] == pytest.approx(3.0 + 1 / RATE)
    assert r["duration_s"] == pytest.approx(0.2 * default.track.length / SPEED, abs=0.2)
    assert r["road_messages"] == 0


def test_obstacles_beyond_the_target_laps_are_not_counted(obstacles_right: Scenario) -> None:
    """A lap from s = 3 m ends in the approach zone of obstacle 0 (s = 5 m) of the next lap."""
    sc = obstacles_right
    counted = ScenarioEvaluator(sc, laps_target=1)
    everything = ScenarioEvaluator(sc)
    for ev in (counted, everything):
        drive(ev, sc, avoidance_profile(sc, back_start=1.0), laps=1.0, s0=3.0)
    assert counted.laps == 1
    assert counted.result()["obstacles_total"] == 5 and counted.result()["obstacles_passed"] == 5
    assert everything.result()["obstacles_total"] == 6


def test_stops_at_the_sample_completing_the_target_laps(default: Scenario) -> None:
    ev = ScenarioEvaluator(default, laps_target=1)
    drive(ev, default, lambda s: 0.0, laps=1.3)
    r = ev.result()
    assert ev.stopped and r["laps_completed"] == 1
    assert r["duration_s"] == pytest.approx(r["lap_times_s"][0], abs=1e-6)
    assert r["progress_m"] == pytest.approx(default.track.length, abs=SPEED / RATE)


def test_stop_drops_events_stamped_after_the_last_truth_sample(default: Scenario) -> None:
    """An online run freezes at its last truth sample; an offline run over the same window must count
    the same real-time-factor reports (a report stamped later may arrive before the freeze)."""
    ev = ScenarioEvaluator(default)
    t_last = drive(ev, default, lambda s: 0.0, laps=0.2)
    ev.add_stats(t_last - 1.0, 4.0)
    ev.add_stats(t_last + 0.5, 8.0)
    ev.stop()
    r = ev.result()
    assert r["rtf_reports"] == 1
    assert r["real_time_factor"] == pytest.approx(4.0)


def test_per_lap_figures_from_a_different_offset_each_lap(default: Scenario) -> None:
    """Lap k drives at offset 0.02·k and lap 2 has one departure: the per-lap figures must separate them."""
    limit = (0.9 - 0.449) / 2
    ev = ScenarioEvaluator(default, laps_target=3)
    length = default.track.length

    def profile(u: float) -> float:
        lap, s = int(u // length), u % length
        return 0.02 * (lap + 1) + (bump(20.0, limit + 0.05)(s) if lap == 1 else 0.0)

    drive(ev, default, profile, laps=3.0, wrap=False)
    r = ev.result()
    laps = r["laps"]
    assert [lap["lap"] for lap in laps] == [1, 2, 3] and all(lap["complete"] for lap in laps)
    assert [lap["lane_departures"] for lap in laps] == [0, 1, 0]
    assert laps[0]["rms_lane_offset_m"] == pytest.approx(0.02, abs=2e-3)
    assert laps[2]["rms_lane_offset_m"] == pytest.approx(0.06, abs=2e-3)
    # the bump's peak falls between samples 0.05 m apart: up to 0.025 / 0.5 of its height lower
    assert laps[1]["max_lane_offset_m"] == pytest.approx(limit + 0.05 + 0.04, abs=0.015)
    assert sum(lap["lane_departures"] for lap in laps) == r["lane_departures"]
    for lap, lap_time in zip(laps, r["lap_times_s"], strict=True):
        assert lap["time_s"] == pytest.approx(lap_time, abs=1e-3)
        assert lap["time_s"] == pytest.approx(length / SPEED, abs=3 / RATE)


def test_trajectory_errors_of_estimates_in_their_own_frames(default: Scenario) -> None:
    """A 'slam' estimate = the truth in a rotated, shifted frame plus a constant 3 cm sideways error in
    lap 2 only; an 'ekf' estimate with a drift growing with time. Reference: the constructed errors."""
    ev = ScenarioEvaluator(default, laps_target=2)
    drive(ev, default, lambda s: 0.0, laps=2.0)
    t = np.asarray(ev.truth_t)
    xy = np.asarray(ev.truth_xy)
    c, s = math.cos(0.4), math.sin(0.4)
    lap_end = ev.lap_ends[0]
    for ti, (x, y) in zip(t, xy, strict=True):
        ex = 0.03 if ti > lap_end else 0.0
        ev.add_estimate("slam", ti, c * x - s * y + 2.0 + ex, s * x + c * y - 1.0)
        ev.add_estimate("ekf", ti, x + 0.001 * ti, y)
    r = ev.result()
    lap2 = t > lap_end
    # a constant offset over part of the run: the best alignment splits it; brute force over the shift
    shifts = np.linspace(0.0, 0.03, 3001)
    rms = [math.sqrt(np.mean(np.where(lap2, 0.03 - d, -d) ** 2)) for d in shifts]
    assert r["slam_ate_rms_m"] == pytest.approx(min(rms), abs=2e-4)
    assert r["ekf_ate_rms_m"] > 0.0
    by_lap = {lap["lap"]: lap for lap in r["laps"]}
    assert by_lap[1]["slam_ate_rms_m"] == pytest.approx(0.03 - shifts[int(np.argmin(rms))], abs=1e-3)


def test_map_goal_fraction_counts_later_laps_away_from_obstacles(obstacles_right: Scenario) -> None:
    """Goals every 0.5 s: map goals everywhere in lap 2 except near obstacles (circle there), circle goals
    in lap 1; the fraction must be 1 (lap 1 and the obstacle stretches do not count)."""
    sc = obstacles_right
    ev = ScenarioEvaluator(sc, laps_target=2)
    drive(ev, sc, lambda s: 0.0, laps=2.0)
    p = EvalParams()
    lap_end = ev.lap_ends[0]

    def near_obstacle(t: float) -> bool:
        s = float(np.interp(t, ev.truth_t, ev.truth_u)) % sc.track.length
        return any(-(o.length / 2 + p.zone_before) <= math.remainder(s - o.s, sc.track.length)
                   <= o.length / 2 + p.merge_limit for o in sc.obstacles)

    for ti in np.arange(0.0, ev.t_last, 0.5):
        ev.add_goal_method(float(ti), "map" if ti > lap_end and not near_obstacle(ti) else "circle")
    r = ev.result()
    assert r["map_goal_fraction"] == pytest.approx(1.0)
    by_lap = {lap["lap"]: lap for lap in r["laps"]}
    assert by_lap[1]["map_goal_fraction"] == 0.0 and by_lap[2]["map_goal_fraction"] == pytest.approx(1.0)
    # now every second goal of lap 2 a line goal: the share of map goals among those counted
    ev2 = ScenarioEvaluator(sc, laps_target=2)
    drive(ev2, sc, lambda s: 0.0, laps=2.0)
    counted = []
    for k, ti in enumerate(np.arange(lap_end + 0.25, ev2.t_last, 0.5)):
        ev2.add_goal_method(float(ti), "map" if k % 2 else "line")
        ev2.add_goal_method(float(ti) + 0.01, "none")   # no goal: not counted
        if not near_obstacle(float(ti)):
            counted.append(k % 2 == 1)
    assert 0 < sum(counted) < len(counted)
    assert ev2.result()["map_goal_fraction"] == pytest.approx(sum(counted) / len(counted), abs=1e-4)


def test_free_drive_score_is_the_distance_in_120_s_minus_5_m_per_departure(default: Scenario) -> None:
    """At SPEED along the centre line the course distance after 120 s is 120 m; one departure at s 12 m
    (inside the 120 s) and one at s 20 m of lap 3 (after them) cost 5 m for the first only."""
    limit = (0.9 - 0.449) / 2
    length = default.track.length
    ev = ScenarioEvaluator(default)

    def profile(u: float) -> float:
        return bump(12.0, limit + 0.05)(u) + bump(2 * length + 20.0, limit + 0.05)(u)

    drive(ev, default, profile, laps=2.9, wrap=False)
    r = ev.result()
    assert r["lane_departures"] == 2
    assert r["free_drive_complete"] and r["free_drive_departures"] == 1
    # the clock starts with the first sample past start_motion: a sample (1 / RATE s) later
    assert r["free_drive_distance_m"] == pytest.approx(FREE_DRIVE * SPEED, abs=2 * SPEED / RATE)
    assert r["free_drive_score_m"] == pytest.approx(r["free_drive_distance_m"] - 5.0, abs=1e-3)
    short = ScenarioEvaluator(default)
    drive(short, default, lambda s: 0.0, laps=0.5)
    rs = short.result()
    assert not rs["free_drive_complete"] and rs["free_drive_score_m"] == pytest.approx(0.5 * length, abs=0.3)


def test_obstacle_score_over_three_laps(obstacles_right: Scenario) -> None:
    """Four laps of clean passes, except obstacle 1 merged late in lap 2 and obstacle 0 hit in lap 3:
    3 laps × 5 obstacles × 10 − 10 (late: 0 instead of 10) − 20 (hit: −10 instead of 10); lap 4 not counted."""
    sc = obstacles_right
    length = sc.track.length
    clean = avoidance_profile(sc, back_start=1.0)
    late = avoidance_profile(sc, back_start=2.5, back_len=1.0)

    def profile(u: float) -> float:
        lap, s = int(u // length), u % length
        near_1 = abs(s - sc.obstacles[1].s) < 4.0
        return late(s) if lap == 1 and near_1 else clean(s)

    ev = ScenarioEvaluator(sc, laps_target=4)
    t_hit = (2 * length + sc.obstacles[0].s) / SPEED
    for k in range(20):
        ev.add_contact(t_hit + k * 0.005, ["obstacle_0"])
    drive(ev, sc, profile, laps=4.0, wrap=False)
    r = ev.result()
    assert r["laps_completed"] == 4
    assert r["obstacle_score_laps"] == 3 and r["obstacle_score_max"] == 150
    assert r["obstacle_score"] == 150 - 10 - 20
    assert r["obstacle_score_time_s"] == pytest.approx(sum(r["lap_times_s"][:3]), abs=1e-2)
