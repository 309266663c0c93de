"""A run's report, free of ROS: PNG plots (matplotlib, Agg) and one self-contained `report.html`
from the scenario, the run's metrics (metrics.json) and the time series the metrics were computed
from (`RunRecord`; carolo_eval.report_bag fills one from a run's bag).

Plots (each skipped with a note in the page when the run did not record what it needs):
- course.png: the course from above, the driven trajectory coloured by speed, obstacles, lane
  departures, collisions and the goals the PoseFinder sent (moved from odom into the world frame);
- lane_offset.png: offset from the right-lane centre over the course's arc length, one line per
  lap, with the departure limits and the obstacle zones shaded;
- speed.png: true speed and commanded speed over time, with the planner's speed limit;
- avoidances.png: per avoidance the offset against the distance along the course from the
  obstacle's centre, with its front and rear and the 2 m merge limit after its rear;
- timing.png: the road detection's rate (messages found per second, share found) and the
  controller loop's period (time between velocity commands) over time.

The series below are computed by small functions (`lane_offsets`, `unwrap_arc_length`, ...) so the
tests check the plotted numbers, not only that a picture appeared."""
from __future__ import annotations

import base64
import html
import json
import math
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
from carolo_course.track import Scenario, Track

PNG_DPI = 80                # small PNGs: the README commits some
RATE_BIN_S = 1.0            # s per bin of the detection-rate plot
JUMP_FRACTION = 0.5         # an arc-length step over this share of the course is the lap's wrap
LAP_END_TOLERANCE = 2e-3    # s; metrics.json rounds times to 1 ms, truth samples are 20 ms apart
MAX_MOTION_STEP = 1.0       # m; a larger projection step is a jump between distant segments, no motion


class ReportError(RuntimeError):
    """The input cannot make a report; the message says what is missing."""


@dataclass
class RunRecord:
    """The time series of one run (sim time [s]; positions in the world frame unless noted)."""

    truth_t: np.ndarray                                 # ground truth: time, (N, 2) x y, yaw
    truth_xy: np.ndarray
    truth_yaw: np.ndarray
    cmd_t: np.ndarray = field(default_factory=lambda: np.empty(0))       # /cmd_vel receipt times
    cmd_v: np.ndarray = field(default_factory=lambda: np.empty(0))       # its linear.x
    limit_t: np.ndarray = field(default_factory=lambda: np.empty(0))     # the TEB's speed limit
    limit_v: np.ndarray = field(default_factory=lambda: np.empty(0))
    road_t: np.ndarray = field(default_factory=lambda: np.empty(0))      # road detections (exposure)
    road_found: np.ndarray = field(default_factory=lambda: np.empty(0, bool))
    goal_t: np.ndarray = field(default_factory=lambda: np.empty(0))      # PoseFinder goals, odom frame
    goal_xy_odom: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    ekf_t: np.ndarray = field(default_factory=lambda: np.empty(0))       # the EKF in odom: t, xy, yaw
    ekf_xy: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    ekf_yaw: np.ndarray = field(default_factory=lambda: np.empty(0))
    contacts: list[tuple[float, str]] = field(default_factory=list)     # (t, body) contact reports
    rate_miss_t: np.ndarray = field(default_factory=lambda: np.empty(0))  # "missed its desired rate" logs
    not_recorded: list[str] = field(default_factory=list)              # topics the source lacked

    def window(self, start: float, stop: float) -> RunRecord:
        """The samples with start <= t <= stop (the metrics' evaluation window)."""
        misses = self.rate_miss_t
        cut: dict[str, object] = {"contacts": [c for c in self.contacts if start <= c[0] <= stop],
                                  "rate_miss_t": misses[(misses >= start) & (misses <= stop)]}
        for times, values in SERIES.items():
            t = getattr(self, times)
            keep = (t >= start) & (t <= stop)
            cut.update({name: getattr(self, name)[keep] for name in (times, *values)})
        return replace(self, **cut)


# each time field of RunRecord and the fields sampled at those times
SERIES = {"truth_t": ("truth_xy", "truth_yaw"), "cmd_t": ("cmd_v",), "limit_t": ("limit_v",),
          "road_t": ("road_found",), "goal_t": ("goal_xy_odom",), "ekf_t": ("ekf_xy", "ekf_yaw")}


# -- the plotted series ---------------------------------------------------------------------------
def lane_offsets(track: Track, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Arc length of the nearest centre-line point and the signed offset (+ left) from the right-lane
    centre of each position (the metrics' `lane offset`)."""
    s, off = track.project(xy[:, 0], xy[:, 1])
    return s, off - track.lane_offset("right")


def unwrap_arc_length(track: Track, s: np.ndarray) -> np.ndarray:
    """Arc length driven along the centre line, counted on over lap ends (as the metrics count it)."""
    if s.size == 0:
        return s.copy()
    ds = np.diff(s)
    if track.closed:
        ds = np.remainder(ds + track.length / 2, track.length) - track.length / 2
    ds[np.abs(ds) >= MAX_MOTION_STEP] = 0.0
    return s[0] + np.concatenate([[0.0], np.cumsum(ds)])


def lap_index(t: np.ndarray, lap_ends: list[float]) -> np.ndarray:
    """1-based lap of each time (the sample completing a lap belongs to it, as in the metrics; the
    ends are rebuilt from metrics.json's rounded figures, so they are matched within LAP_END_TOLERANCE)."""
    return np.searchsorted(np.asarray(lap_ends, float) + LAP_END_TOLERANCE, t, side="left") + 1


def lap_ends_from_metrics(metrics: dict) -> list[float]:
    """The times the completed laps ended: the window's start plus the cumulated lap times."""
    start = metrics["window"][0]
    return [float(x) for x in start + np.cumsum(metrics.get("lap_times_s") or [])] if start is not None else []


def break_at_wraps(s: np.ndarray, y: np.ndarray, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Insert a NaN where the arc length wraps from the course's end to its start, so a line per lap
    is not drawn back across the plot."""
    jumps = np.flatnonzero(np.abs(np.diff(s)) > JUMP_FRACTION * length) + 1
    return np.insert(s.astype(float), jumps, np.nan), np.insert(y.astype(float), jumps, np.nan)


def speeds(t: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Speed [m/s] from positions by central differences (the truth's twist is not in the world frame)."""
    if t.size < 2:
        return np.zeros_like(t)
    return np.hypot(np.gradient(xy[:, 0], t), np.gradient(xy[:, 1], t))


def obstacle_zones(scenario: Scenario, zone_before: float, merge_limit: float) -> list[tuple[float, float, str]]:
    """(from, to, lane) along the course of every obstacle: for a right-lane one the metrics' zone
    (zone_before before its front to merge_limit after its rear), for a left-lane one its length."""
    zones = []
    for ob in scenario.obstacles:
        before, after = (zone_before, merge_limit) if ob.lane == "right" else (0.0, 0.0)
        zones.append((ob.s - ob.length / 2 - before, ob.s + ob.length / 2 + after, ob.lane))
    return zones


def distance_to_obstacle(track: Track, u: np.ndarray, obstacle_s: float, u0: float) -> tuple[np.ndarray, np.ndarray]:
    """Signed distance along the course from an obstacle's centre (+ past it) at unwrapped arc
    lengths u, and the lap of that meeting (1 the first time the robot comes by after starting at u0)."""
    if not track.closed:
        return u - obstacle_s, np.ones(u.shape, int)
    d = np.remainder(u - obstacle_s + track.length / 2, track.length) - track.length / 2
    return d, np.floor((u - d - u0) / track.length + 1e-9).astype(int) + 1


def avoidance_profile(scenario: Scenario, avoidance: dict, u: np.ndarray, offset: np.ndarray,
                      zone_before: float, merge_limit: float) -> tuple[np.ndarray, np.ndarray]:
    """Distance from the obstacle's centre and lane offset of the samples in one avoidance's zone
    (its obstacle, its lap), one metre of run-out beyond the merge limit included."""
    ob = scenario.obstacles[avoidance["obstacle"]]
    d, lap = distance_to_obstacle(scenario.track, u, ob.s, float(u[0]) if u.size else 0.0)
    before, after = ob.length / 2 + zone_before, ob.length / 2 + merge_limit + 1.0
    inside = (lap == avoidance["lap"]) & (d >= -before) & (d <= after)
    return d[inside], offset[inside]


def collision_times(contacts: list[tuple[float, str]], gap: float) -> list[tuple[float, str]]:
    """Collision events as the metrics count them: a contact with a body after more than `gap`
    seconds without one is a new event."""
    events, last = [], {}
    for t, body in sorted(contacts):
        if t - last.get(body, -math.inf) > gap:
            events.append((t, body))
        last[body] = t
    return events


def rate_per_bin(t: np.ndarray, flags: np.ndarray, start: float, stop: float,
                 width: float = RATE_BIN_S) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per bin of `width` seconds from start (the last one ends at stop, between half and one and a
    half widths long, so its rate is not that of a sliver): its centre, the number of messages with
    the flag set per second, and the share of messages with the flag set (NaN in a bin without any)."""
    if stop <= start:
        stop = start + width
    edges = np.arange(start, stop, width)
    if edges.size > 1 and stop - edges[-1] < width / 2:
        edges = edges[:-1]
    edges = np.append(edges, stop)
    total, _ = np.histogram(t, edges)
    found, _ = np.histogram(t[flags.astype(bool)], edges)
    share = np.full(total.shape, np.nan)
    share[total > 0] = found[total > 0] / total[total > 0]
    return (edges[:-1] + edges[1:]) / 2, found / np.diff(edges), share


def loop_periods(t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Time of each message after the first and the time since the one before it [s]."""
    t = np.sort(t)
    return t[1:], np.diff(t)


def _rotation(yaw: np.ndarray) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def goals_in_world(record: RunRecord) -> np.ndarray:
    """The goals (odom frame) in the world frame, through the EKF's pose and the truth's at each goal's
    time: world = truth(t) ∘ ekf(t)⁻¹ ∘ goal (where the robot believed it was maps to where it was)."""
    if record.goal_t.size == 0 or record.ekf_t.size < 2:
        return np.empty((0, 2))
    at = record.goal_t

    def interp_pose(t: np.ndarray, xy: np.ndarray, yaw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x, y = np.interp(at, t, xy[:, 0]), np.interp(at, t, xy[:, 1])
        return np.column_stack([x, y]), np.interp(at, t, np.unwrap(yaw))

    ekf_xy, ekf_yaw = interp_pose(record.ekf_t, record.ekf_xy, record.ekf_yaw)
    tru_xy, tru_yaw = interp_pose(record.truth_t, record.truth_xy, record.truth_yaw)
    in_robot = np.einsum("nji,nj->ni", _rotation(ekf_yaw), record.goal_xy_odom - ekf_xy)   # R(ekf)ᵀ (g − p)
    return tru_xy + np.einsum("nij,nj->ni", _rotation(tru_yaw), in_robot)


# -- the plots ------------------------------------------------------------------------------------
@dataclass
class Context:
    scenario: Scenario
    metrics: dict
    record: RunRecord
    zone_before: float
    merge_limit: float
    contact_gap: float
    t0: float                               # the run's start: the time axes count from it
    s: np.ndarray                           # per truth sample: arc length, lane offset, unwrapped arc length
    offset: np.ndarray
    u: np.ndarray
    notes: list[str] = field(default_factory=list)


def pyplot():
    import matplotlib

    matplotlib.use("Agg")   # headless: no display on the test machine or in CI
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: Path) -> Path:
    fig.tight_layout()
    fig.savefig(path, dpi=PNG_DPI)
    pyplot().close(fig)
    return path


def plot_course(ctx: Context, path: Path) -> Path:
    plt = pyplot()
    from matplotlib.collections import LineCollection

    tr, rec = ctx.scenario.track, ctx.record
    fig, ax = plt.subplots(figsize=(8, 6))
    for offset, style in ((-tr.lane_width, "k-"), (0.0, "k--"), (tr.lane_width, "k-")):
        line = tr.sample(0.05, offset)
        ax.plot(line[:, 0], line[:, 1], style, lw=0.8, alpha=0.6)
    v = speeds(rec.truth_t, rec.truth_xy)
    segments = np.stack([rec.truth_xy[:-1], rec.truth_xy[1:]], axis=1)
    lines = LineCollection(segments, cmap="viridis", linewidths=2)
    lines.set_array((v[:-1] + v[1:]) / 2)
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="true speed [m/s]", shrink=0.8)
    for ob in ctx.scenario.obstacles:
        corners = ob.corners()
        ax.fill(corners[:, 0], corners[:, 1], color="tab:red" if ob.lane == "right" else "tab:orange", alpha=0.8)
    goals = goals_in_world(rec)
    if goals.size:
        ax.plot(goals[:, 0], goals[:, 1], ".", ms=2, color="tab:blue", alpha=0.5, label="goals sent")
    _mark_events(ax, ctx, [e["t"] for e in ctx.metrics.get("departure_events", [])], "x", "tab:purple",
                 "lane departure")
    _mark_events(ax, ctx, [t for t, _ in collision_times(rec.contacts, ctx.contact_gap)], "*", "red", "collision")
    ax.plot(*rec.truth_xy[0], "o", color="black", label="start")
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{ctx.scenario.name}: trajectory by speed")
    ax.legend(loc="best", fontsize=8)
    return save_figure(fig, path)


def _mark_events(ax, ctx: Context, times: list[float], marker: str, color: str, label: str) -> None:
    if not times:
        return
    rec = ctx.record
    x = np.interp(times, rec.truth_t, rec.truth_xy[:, 0])
    y = np.interp(times, rec.truth_t, rec.truth_xy[:, 1])
    ax.plot(x, y, marker, color=color, ms=10, mew=2, label=f"{label} ({len(times)})")


def plot_lane_offset(ctx: Context, path: Path) -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 3.8))
    for start, stop, lane in obstacle_zones(ctx.scenario, ctx.zone_before, ctx.merge_limit):
        ax.axvspan(start, stop, color="tab:red" if lane == "right" else "tab:orange", alpha=0.15, lw=0)
    laps = lap_index(ctx.record.truth_t, lap_ends_from_metrics(ctx.metrics))
    for lap in np.unique(laps):
        mine = laps == lap
        s, off = break_at_wraps(ctx.s[mine], ctx.offset[mine], ctx.scenario.track.length)
        ax.plot(s, off, lw=1, label=f"lap {lap}")
    limit = ctx.metrics["lane_departure_limit_m"]
    for y in (limit, -limit):
        ax.axhline(y, color="tab:purple", ls="--", lw=1)
    ax.set_xlim(0, ctx.scenario.track.length)
    ax.set_xlabel("arc length along the course [m]")
    ax.set_ylabel("offset from right-lane centre [m] (+ left)")
    ax.set_title(f"lane offset; dashed: departure limit ±{limit} m; shaded: obstacle zones")
    ax.legend(loc="upper right", fontsize=8)
    return save_figure(fig, path)


def plot_speed(ctx: Context, path: Path) -> Path:
    plt = pyplot()
    rec = ctx.record
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.plot(rec.truth_t - ctx.t0, speeds(rec.truth_t, rec.truth_xy), lw=1, label="true speed")
    if rec.cmd_t.size:
        ax.step(rec.cmd_t - ctx.t0, rec.cmd_v, where="post", lw=1, label="commanded (cmd_vel linear.x)")
    if rec.limit_t.size:
        ax.step(rec.limit_t - ctx.t0, rec.limit_v, where="post", color="tab:red", lw=1, ls="--",
                label="TEB speed limit")
    max_vel = (ctx.metrics.get("launch_args") or {}).get("max_vel_x")
    if max_vel is not None:
        ax.axhline(float(max_vel), color="black", lw=1, ls=":", label=f"max_vel_x {max_vel}")
    ax.set_xlabel("time since the run's start [s]")
    ax.set_ylabel("speed [m/s]")
    ax.legend(loc="lower right", fontsize=8)
    return save_figure(fig, path)


def plot_avoidances(ctx: Context, path: Path) -> Path | None:
    right = [a for a in ctx.metrics.get("avoidances", []) if a.get("lane") == "right"]
    if not right:
        ctx.notes.append("avoidances.png: the run met no obstacle on the right lane")
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    for a in right:
        d, off = avoidance_profile(ctx.scenario, a, ctx.u, ctx.offset, ctx.zone_before, ctx.merge_limit)
        ax.plot(d, off, lw=1, label=f"obstacle {a['obstacle']} lap {a['lap']}: merge {a.get('merge_distance_m')} m")
    # one span and merge line per obstacle length met (the shipped scenarios use one length)
    for i, length in enumerate(sorted({ctx.scenario.obstacles[a["obstacle"]].length for a in right})):
        first = i == 0
        ax.axvspan(-length / 2, length / 2, color="tab:red", alpha=0.2, lw=0, label="obstacle" if first else None)
        ax.axvline(length / 2 + ctx.merge_limit, color="black", ls="--", lw=1,
                   label=f"merge limit ({ctx.merge_limit} m after the rear)" if first else None)
    limit = ctx.metrics["lane_departure_limit_m"]
    ax.axhline(limit, color="tab:purple", ls=":", lw=1, label="lane limit")
    ax.set_xlabel("distance along the course from the obstacle's centre [m]")
    ax.set_ylabel("offset from right-lane centre [m]")
    ax.legend(loc="upper left", fontsize=7)
    return save_figure(fig, path)


def plot_timing(ctx: Context, path: Path) -> Path | None:
    rec = ctx.record
    if rec.road_t.size == 0 and rec.cmd_t.size < 2:
        ctx.notes.append("timing.png: neither road detections nor velocity commands were recorded")
        return None
    plt = pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
    if rec.road_t.size:
        centre, found_hz, share = rate_per_bin(rec.road_t, rec.road_found, ctx.t0, float(rec.truth_t[-1]))
        top.plot(centre - ctx.t0, found_hz, drawstyle="steps-mid", label="roads found per second")
        twin = top.twinx()
        twin.plot(centre - ctx.t0, share, color="tab:green", lw=1, drawstyle="steps-mid", label="share found")
        twin.set_ylim(0, 1.05)
        twin.set_ylabel("share found")
        handles = top.get_lines() + twin.get_lines()
        top.legend(handles, [h.get_label() for h in handles], loc="lower left", fontsize=8)
    top.set_ylim(bottom=0)
    top.set_ylabel("detections [Hz]")
    if rec.cmd_t.size >= 2:
        t, period = loop_periods(rec.cmd_t)
        bottom.plot(t - ctx.t0, period * 1000, ".", ms=2, label="time between velocity commands")
        bottom.axhline(np.median(period) * 1000, color="black", lw=1, ls="--",
                       label=f"median {np.median(period) * 1000:.0f} ms")
    for t in rec.rate_miss_t:
        bottom.axvline(t - ctx.t0, color="tab:red", lw=0.8, alpha=0.6)
    bottom.set_ylabel("controller period [ms]")
    bottom.set_xlabel("time since the run's start [s] (red: 'missed its desired rate' warnings)")
    bottom.legend(loc="upper right", fontsize=8)
    return save_figure(fig, path)


# -- the page -------------------------------------------------------------------------------------
def scalar_rows(metrics: dict, prefix: str = "") -> list[tuple[str, object]]:
    """The metrics table's rows: every scalar, nested dicts flattened to dotted keys; lists (laps,
    avoidances, departures) get their own tables."""
    rows: list[tuple[str, object]] = []
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            rows += scalar_rows(value, f"{name}.")
        elif not isinstance(value, list):
            rows.append((name, value))
    return rows


def format_value(value: object) -> str:
    """A metric as the page shows it: JSON's spelling (null, true, numbers as in metrics.json)."""
    return json.dumps(value)


def _table(headers: list[str], rows: list[list[object]], css_class: str) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(format_value(c))}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f'<table class="{css_class}"><tr>{head}</tr>{body}</table>'


def _list_table(items: list[dict], css_class: str) -> str:
    if not items:
        return "<p>none</p>"
    headers = list(dict.fromkeys(k for item in items for k in item))
    return _table(headers, [[item.get(h) for h in headers] for item in items], css_class)


def _metrics_table(metrics: dict) -> str:
    rows = "".join(f'<tr data-key="{html.escape(k)}"><th>{html.escape(k)}</th>'
                   f"<td>{html.escape(format_value(v))}</td></tr>" for k, v in scalar_rows(metrics))
    return f'<table id="metrics">{rows}</table>'


# the totals above the plots (all of them are in the table below)
HEADLINE = ["laps_completed", "duration_s", "distance_m", "mean_speed_mps", "lane_departures", "collisions",
            "obstacles_passed", "obstacles_total", "merges_within_2m", "rms_lane_offset_m", "detection_rate",
            "controller_rate_misses"]
CAPTIONS = {
    "course.png": "the course from above; the ground-truth trajectory coloured by its speed; obstacles (red: right "
                  "lane, orange: left lane); lane departures and collisions where they began; the goals the "
                  "PoseFinder sent (/posefinder/goal, odom frame), moved into the world through the EKF's and the "
                  "truth's poses at the time each was sent.",
    "lane_offset.png": "offset of the robot's centre from the right-lane centre (+ left) over the centre line's arc "
                       "length, one line per lap; dashed: the departure limit (lane width − robot width)/2; shaded: "
                       "the obstacle zones of the metrics (right lane) and the left-lane obstacles.",
    "speed.png": "the ground truth's speed (from its positions), the commanded speed (/cmd_vel linear.x) and the "
                 "TEB's speed limit as recorded (receipt times).",
    "avoidances.png": "each meeting with a right-lane obstacle: lane offset against the distance along the course "
                      "from the obstacle's centre; the dashed line is the 2 m merge limit after its rear.",
    "timing.png": "top: road detections found per second and the share of detections that found the road (1 s bins, "
                  "by exposure stamp); bottom: the controller loop's period, measured as the time between velocity "
                  "commands as the recorder received them (sim time: steps of the simulator's clock); the "
                  "navigator's own loop timing is not recorded in the bag. Red lines: 'missed its desired rate' "
                  "warnings.",
}


def render_html(metrics: dict, images: list[Path], notes: list[str]) -> str:
    """The page: the plots embedded as base64 PNGs (one file to mail or archive), then the metrics."""
    figures = "".join(
        f'<figure><img alt="{p.stem}" src="data:image/png;base64,{base64.b64encode(p.read_bytes()).decode()}">'
        f"<figcaption><b>{p.name}</b>: {html.escape(CAPTIONS.get(p.name, ''))}</figcaption></figure>"
        for p in images)
    missing = "".join(f"<li>{html.escape(n)}</li>" for n in notes)
    title = html.escape(f"{metrics.get('scenario')}: {metrics.get('status', 'from its bag')}")
    headline = ", ".join(f"{k} {format_value(metrics.get(k))}" for k in HEADLINE if k in metrics)
    return (f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{title}</title>"
            "<style>body{font-family:sans-serif;margin:1em}img{max-width:100%}table{border-collapse:collapse;"
            "font-size:13px}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}</style></head><body>"
            f"<h1>Run report: {title}</h1><p id=headline>{html.escape(headline)}</p>"
            f"{'<h2>Not in this report</h2><ul id=notes>' + missing + '</ul>' if notes else ''}"
            f"{figures}<h2>Metrics</h2>{_metrics_table(metrics)}"
            f"<h2>Laps</h2>{_list_table(metrics.get('laps', []), 'laps')}"
            f"<h2>Obstacle meetings</h2>{_list_table(metrics.get('avoidances', []), 'avoidances')}"
            f"<h2>Lane departures</h2>{_list_table(metrics.get('departure_events', []), 'departures')}"
            "</body></html>\n")


def make_context(scenario: Scenario, metrics: dict, record: RunRecord) -> Context:
    """The record cut to the metrics' window with its lane offsets; ReportError without truth samples."""
    start, stop = metrics.get("window", [None, None])
    if start is not None and stop is not None:
        record = record.window(float(start), float(stop))
    if record.truth_t.size < 2:
        raise ReportError("fewer than two ground-truth samples (/ground_truth/odom) in the run's window")
    params = metrics.get("params", {})
    s, offset = lane_offsets(scenario.track, record.truth_xy)
    notes = [f"not recorded: {topic}" for topic in record.not_recorded]
    return Context(scenario, metrics, record, float(params.get("zone_before", 3.0)),
                   float(params.get("merge_limit", 2.0)), float(params.get("contact_gap", 0.5)),
                   float(record.truth_t[0]), s, offset, unwrap_arc_length(scenario.track, s), notes)


def write_report(out_dir: Path, scenario: Scenario, metrics: dict, record: RunRecord) -> Path:
    """Write the PNGs and report.html into out_dir; returns the page's path."""
    out_dir.mkdir(parents=True, exist_ok=True)
    ctx = make_context(scenario, metrics, record)
    plots = [plot_course(ctx, out_dir / "course.png"), plot_lane_offset(ctx, out_dir / "lane_offset.png"),
             plot_speed(ctx, out_dir / "speed.png"), plot_avoidances(ctx, out_dir / "avoidances.png"),
             plot_timing(ctx, out_dir / "timing.png")]
    page = out_dir / "report.html"
    page.write_text(render_html(metrics, [p for p in plots if p is not None], ctx.notes))
    return page
