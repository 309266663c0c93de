"""The run report: the plotted series against constructed runs with known geometry (the expected
numbers come from the course's radii and the constructed offset profiles, not from the code under
test), and the page as a person sees it (headless Chromium: every image loads, the metrics table
equals metrics.json)."""
from __future__ import annotations

import json
import math
import shutil
import subprocess
from collections.abc import Callable
from html.parser import HTMLParser
from pathlib import Path

import carolo_eval.report as report
import numpy as np
import pytest
from carolo_course.track import Scenario, load_scenario
from carolo_eval.metrics import EvalParams, ScenarioEvaluator
from carolo_eval.report import ReportError, RunRecord

RATE = 20.0          # Hz of the constructed ground truth
SPEED = 1.0          # m/s along the centre line
CIRCLE_R = 10.0      # m, the circle10 course's centre-line radius
LANE_WIDTH = 0.9     # m, the shipped courses'
ROBOT_WIDTH = 0.449  # m, the ArloBot's (no rospkg lookup in a unit test)


@pytest.fixture(scope="module")
def circle() -> Scenario:
    return load_scenario("circle")


@pytest.fixture(scope="module")
def obstacles_right() -> Scenario:
    return load_scenario("obstacles_right")


def constructed_run(sc: Scenario, lane_offset: Callable[[np.ndarray], np.ndarray], laps: float,
                    t0: float = 0.0) -> RunRecord:
    """Truth moving at SPEED along the centre line with `lane_offset(s)` from the right-lane centre."""
    n = int(laps * sc.track.length / SPEED * RATE) + 3   # the run starts one step in: two samples past
    t = t0 + np.arange(n) / RATE
    s = SPEED * (t - t0)
    x, y, yaw = sc.track.pose_at(s, sc.track.lane_offset("right") + lane_offset(np.mod(s, sc.track.length)))
    return RunRecord(t, np.column_stack([x, y]), yaw)


def metrics_of(sc: Scenario, rec: RunRecord, laps: int | None = None) -> dict:
    ev = ScenarioEvaluator(sc, EvalParams(robot_width=ROBOT_WIDTH), laps_target=laps)
    for t, (x, y) in zip(rec.truth_t, rec.truth_xy, strict=True):
        ev.add_pose(float(t), float(x), float(y))
    ev.stop()
    return ev.result()


def bump(centre: float, height: float, half_width: float) -> Callable[[np.ndarray], np.ndarray]:
    return lambda s: height * np.maximum(0.0, 1.0 - np.abs(s - centre) / half_width)


# -- the series ----------------------------------------------------------------------------------
def test_lane_offset_and_arc_length_on_the_circle(circle: Scenario) -> None:
    # points on circles about the course's centre: radius 10.45 − offset is the right lane + offset
    theta = np.linspace(0.1, 5.0, 40)
    offsets = np.linspace(-0.3, 0.3, 40)
    right_r = CIRCLE_R + LANE_WIDTH / 2
    cx, cy = 0.0, CIRCLE_R   # the course starts at the origin heading +x, turning left
    x = cx + (right_r - offsets) * np.sin(theta)
    y = cy - (right_r - offsets) * np.cos(theta)
    s, lane = report.lane_offsets(circle.track, np.column_stack([x, y]))
    assert lane == pytest.approx(offsets, abs=1e-9)
    assert s == pytest.approx(CIRCLE_R * theta, abs=1e-9)


def test_unwrapped_arc_length_counts_on_over_the_lap_end(circle: Scenario) -> None:
    rec = constructed_run(circle, lambda s: 0.0 * s, laps=1.5)
    s, _ = report.lane_offsets(circle.track, rec.truth_xy)
    u = report.unwrap_arc_length(circle.track, s)
    assert s.max() < circle.track.length  # wrapped...
    assert u[-1] == pytest.approx(SPEED * (rec.truth_t[-1] - rec.truth_t[0]), abs=1e-6)   # ...unwrapped
    assert np.all(np.diff(u) > 0)


def test_a_jump_of_the_projection_is_no_motion(circle: Scenario) -> None:
    s = np.array([1.0, 1.05, 30.0, 30.05])   # 29 m in one step: a jump between distant segments
    assert report.unwrap_arc_length(circle.track, s) == pytest.approx([1.0, 1.05, 1.05, 1.10])


def test_speed_of_the_right_lane_on_the_circle(circle: Scenario) -> None:
    rec = constructed_run(circle, lambda s: 0.0 * s, laps=0.5)
    v = report.speeds(rec.truth_t, rec.truth_xy)
    # the centre line at SPEED: the right lane (outer, radius 10.45) at SPEED × 10.45 / 10
    expected = SPEED * (CIRCLE_R + LANE_WIDTH / 2) / CIRCLE_R
    assert v[1:-1] == pytest.approx(expected, rel=1e-3)


def test_laps_and_their_lines_break_at_the_wrap(circle: Scenario) -> None:
    rec = constructed_run(circle, lambda s: 0.05 + 0.0 * s, laps=2.0)
    m = metrics_of(circle, rec, laps=2)
    ends = report.lap_ends_from_metrics(m)
    lap_time = circle.track.length / SPEED
    start = 1 / RATE   # the run starts at the first sample the robot moved at
    assert m["window"][0] == pytest.approx(start)
    assert ends == pytest.approx([start + lap_time, start + 2 * lap_time], abs=1 / RATE + 1e-3)
    laps = report.lap_index(rec.truth_t, ends)
    assert set(laps[rec.truth_t < lap_time - 0.1]) == {1}
    assert set(laps[(rec.truth_t > lap_time + 0.1) & (rec.truth_t < 2 * lap_time - 0.1)]) == {2}
    s, off = report.break_at_wraps(np.array([61.0, 62.5, 0.3, 1.0]), np.array([1.0, 2.0, 3.0, 4.0]),
                                   circle.track.length)
    assert np.isnan(s[2]) and np.isnan(off[2]) and list(s[[0, 1, 3, 4]]) == [61.0, 62.5, 0.3, 1.0]


def test_obstacle_zones(obstacles_right: Scenario) -> None:
    zones = report.obstacle_zones(obstacles_right, 3.0, 2.0)
    # the first obstacle: 0.4 m long at s = 5: its zone from 3 m before its front to 2 m after its rear
    assert zones[0] == pytest.approx((5.0 - 0.2 - 3.0, 5.0 + 0.2 + 2.0, "right"))
    assert len(zones) == len(obstacles_right.obstacles)


def test_avoidance_profile_is_the_constructed_swerve(obstacles_right: Scenario) -> None:
    ob = obstacles_right.obstacles[1]          # s = 14 on the wide left curve
    swerve = bump(ob.s, 0.6, 1.5)
    rec = constructed_run(obstacles_right, swerve, laps=2.0)
    m = metrics_of(obstacles_right, rec, laps=2)
    s, offset = report.lane_offsets(obstacles_right.track, rec.truth_xy)
    u = report.unwrap_arc_length(obstacles_right.track, s)
    for lap in (1, 2):
        avoidance = next(a for a in m["avoidances"] if a["obstacle"] == 1 and a["lap"] == lap)
        d, off = report.avoidance_profile(obstacles_right, avoidance, u, offset, 3.0, 2.0)
        assert d.min() == pytest.approx(-(ob.length / 2 + 3.0), abs=SPEED / RATE)
        assert d.max() == pytest.approx(ob.length / 2 + 2.0 + 1.0, abs=SPEED / RATE)
        assert off == pytest.approx(swerve(ob.s + d), abs=1e-6)
        assert d.size == pytest.approx((ob.length + 6.0) * RATE / SPEED, abs=2)   # one lap's samples only


def test_detection_rate_per_second() -> None:
    t = np.arange(0.0, 10.0, 1 / 30)                 # 30 Hz, every third frame without a road
    found = np.arange(t.size) % 3 != 0
    centre, found_hz, share = report.rate_per_bin(t, found, 0.0, 10.0)
    assert centre == pytest.approx(np.arange(10) + 0.5)
    assert found_hz == pytest.approx(20.0, abs=1.0)
    assert share == pytest.approx(2 / 3, abs=0.04)
    _, _, empty = report.rate_per_bin(np.array([0.5]), np.array([True]), 0.0, 3.0)
    assert empty[0] == 1.0 and np.isnan(empty[1:]).all()


def test_the_last_detection_bin_is_no_sliver() -> None:
    t = np.arange(0.0, 3.05, 0.1)
    centre, hz, _ = report.rate_per_bin(t, np.ones(t.size, bool), 0.0, 3.05)
    assert centre.size == 3 and hz == pytest.approx(10.0, abs=0.6)


def test_controller_periods() -> None:
    t, period = report.loop_periods(np.array([0.3, 0.1, 0.2, 0.45]))
    assert t == pytest.approx([0.2, 0.3, 0.45]) and period == pytest.approx([0.1, 0.1, 0.15])


def test_goals_move_from_odom_to_world() -> None:
    # odom = world rotated by 30° about (2, 1): a goal 1 m ahead of the robot in both frames
    angle, origin = math.radians(30.0), np.array([2.0, 1.0])
    rot = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    t = np.linspace(0.0, 4.0, 41)
    odom_xy = np.column_stack([t, 0.2 * t])
    odom_yaw = np.full(t.shape, math.atan2(0.2, 1.0))
    world_xy, world_yaw = origin + odom_xy @ rot.T, odom_yaw + angle
    ahead = np.column_stack([np.cos(odom_yaw), np.sin(odom_yaw)])
    goal_t = t[::10]
    rec = RunRecord(t, world_xy, world_yaw, goal_t=goal_t, goal_xy_odom=(odom_xy + ahead)[::10],
                    ekf_t=t, ekf_xy=odom_xy, ekf_yaw=odom_yaw)
    world_ahead = np.column_stack([np.cos(world_yaw), np.sin(world_yaw)])
    assert report.goals_in_world(rec) == pytest.approx((world_xy + world_ahead)[::10], abs=1e-9)
    assert report.goals_in_world(RunRecord(t, world_xy, world_yaw, goal_t=goal_t,
                                           goal_xy_odom=odom_xy[::10])).shape == (0, 2)   # no EKF


def test_collisions_as_the_metrics_count_them() -> None:
    contacts = [(1.0, "a"), (1.2, "a"), (1.3, "b"), (2.0, "a"), (2.2, "a")]
    assert report.collision_times(contacts, 0.5) == [(1.0, "a"), (1.3, "b"), (2.0, "a")]


def test_the_window_cuts_every_series_alike() -> None:
    t = np.arange(10.0)
    rec = RunRecord(t, np.column_stack([t, -t]), t / 10, cmd_t=t + 0.5, cmd_v=t, road_t=t, road_found=t > 4,
                    ekf_t=t, ekf_xy=np.column_stack([t, t]), ekf_yaw=t, contacts=[(1.0, "a"), (4.0, "b")],
                    rate_miss_t=np.array([2.0, 8.0]), not_recorded=["/x"])
    cut = rec.window(3.0, 6.0)
    assert list(cut.truth_t) == [3, 4, 5, 6] and list(cut.truth_xy[:, 1]) == [-3, -4, -5, -6]
    assert list(cut.truth_yaw) == pytest.approx([0.3, 0.4, 0.5, 0.6])
    assert list(cut.cmd_t) == [3.5, 4.5, 5.5] and list(cut.cmd_v) == [3, 4, 5]
    assert list(cut.road_found) == [False, False, True, True] and cut.ekf_xy.shape == (4, 2)
    assert cut.contacts == [(4.0, "b")] and cut.rate_miss_t.size == 0 and cut.not_recorded == ["/x"]


def test_metrics_table_rows() -> None:
    rows = dict(report.scalar_rows({"a": 1, "lat": {"total": {"p95_ms": 3.0}}, "laps": [{"lap": 1}], "n": None}))
    assert rows == {"a": 1, "lat.total.p95_ms": 3.0, "n": None}


# -- the files -----------------------------------------------------------------------------------
def test_write_report_needs_ground_truth(tmp_path: Path, obstacles_right: Scenario) -> None:
    rec = constructed_run(obstacles_right, lambda s: 0.0 * s, laps=0.2)
    m = metrics_of(obstacles_right, rec)
    empty = RunRecord(np.empty(0), np.empty((0, 2)), np.empty(0))
    with pytest.raises(ReportError, match="/ground_truth/odom"):
        report.write_report(tmp_path, obstacles_right, m, empty)


def test_what_was_not_recorded_is_said(tmp_path: Path, circle: Scenario) -> None:
    rec = constructed_run(circle, lambda s: 0.0 * s, laps=0.2)   # truth only, on a course without obstacles
    rec.not_recorded = ["/cmd_vel"]
    page = report.write_report(tmp_path, circle, metrics_of(circle, rec), rec).read_text()
    assert "not recorded: /cmd_vel" in page
    assert "the run met no obstacle on the right lane" in page
    assert not (tmp_path / "avoidances.png").exists()


class PageReader(HTMLParser):
    """The rendered DOM's image check result, the metrics table and the images."""

    def __init__(self) -> None:
        super().__init__()
        self.images_loaded: list[int] | None = None
        self.images = 0
        self.table: dict[str, str] = {}
        self._key: str | None = None
        self._in_td = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if tag == "body" and a.get("data-images-loaded"):
            self.images_loaded = json.loads(a["data-images-loaded"])
        elif tag == "img":
            self.images += 1
        elif tag == "tr" and "data-key" in a:
            self._key = a["data-key"]
        elif tag == "td" and self._key is not None:
            self._in_td = True

    def handle_endtag(self, tag: str) -> None:
        if tag == "td":
            self._in_td = False
        elif tag == "tr":
            self._key = None

    def handle_data(self, data: str) -> None:
        if self._in_td and self._key is not None:
            self.table[self._key] = self.table.get(self._key, "") + data


# writes, once the page has loaded, per <img> whether it decoded to a picture (a broken one has width 0)
IMAGE_CHECK = ("<script>window.addEventListener('load', () => document.body.setAttribute('data-images-loaded', "
               "JSON.stringify([...document.images].map(i => (i.complete && i.naturalWidth > 0) ? 1 : 0))));"
               "</script>")


def rendered_dom(page: Path) -> str:
    chromium = shutil.which("chromium")
    assert chromium, "chromium is not installed: tools/bootstrap.sh installs it (tools/apt-packages.txt)"
    probe = page.with_name("probe.html")
    probe.write_text(page.read_text().replace("</body>", IMAGE_CHECK + "</body>"))
    out = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                          f"--user-data-dir={page.parent / 'chromium-profile'}", "--virtual-time-budget=5000",
                          "--dump-dom", probe.as_uri()], capture_output=True, text=True, timeout=120, check=True)
    return out.stdout


def test_the_page_in_headless_chromium(tmp_path: Path, obstacles_right: Scenario) -> None:
    ob = obstacles_right.obstacles[0]
    rec = constructed_run(obstacles_right, bump(ob.s, 0.6, 1.5), laps=1.0)
    rec.cmd_t, rec.cmd_v = rec.truth_t[::5], np.full(rec.truth_t[::5].shape, SPEED)
    rec.road_t, rec.road_found = rec.truth_t[::2], np.ones(rec.truth_t[::2].shape, bool)
    metrics = metrics_of(obstacles_right, rec, laps=1)
    metrics["command_latency"] = {"chains": 3, "total": {"median_ms": 70.0, "p95_ms": None}}
    (tmp_path / "metrics.json").write_text(json.dumps(metrics))
    page = report.write_report(tmp_path, obstacles_right, metrics, rec)
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs == ["avoidances.png", "course.png", "lane_offset.png", "speed.png", "timing.png"]

    dom = PageReader()
    dom.feed(rendered_dom(page))
    assert dom.images == len(pngs)
    assert dom.images_loaded == [1] * len(pngs), "an image of the page did not load"
    expected = {k: report.format_value(v) for k, v in report.scalar_rows(json.loads((tmp_path / "metrics.json")
                                                                                      .read_text()))}
    assert dom.table == expected
    assert dom.table["obstacles_total"] == "5" and dom.table["command_latency.total.p95_ms"] == "null"
