"""Track and scenario geometry against analytic values; malformed files give clear errors."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from carolo_course.track import CourseError, load_scenario, load_track, parse_track


def test_default_track_length_is_the_sum_of_its_segments() -> None:
    tr = load_track("default")
    expected = 10 + 5 * math.pi / 2 + 6.5 + 2 * math.pi / 2 + 6.5 + 3 * 2.5 * math.pi / 2 + 2 + 3 + 3 * math.pi / 2
    assert tr.length == pytest.approx(expected, abs=1e-9)
    assert 40 <= tr.length <= 80
    radii = [1 / abs(s.curvature) for s in tr.segments if s.curvature]
    assert min(radii) <= 2.0 and max(radii) >= 5.0
    assert max(s.length for s in tr.segments if s.curvature == 0) >= 8.0
    assert any(s.curvature > 0 for s in tr.segments) and any(s.curvature < 0 for s in tr.segments)


def test_default_track_closes_and_is_continuous() -> None:
    tr = load_track("default")
    x, y, yaw = tr.pose_at(np.array([0.0, tr.length - 1e-9]))
    assert math.hypot(x[1] - x[0], y[1] - y[0]) < 1e-6
    s = np.linspace(0, tr.length - 1e-6, 20000)
    x, y, yaw = tr.pose_at(s)
    step = np.hypot(np.diff(x), np.diff(y))
    assert np.allclose(step, s[1] - s[0], rtol=1e-3)  # unit speed parametrisation, no jumps


def test_arc_positions_match_the_circle() -> None:
    tr = load_track("circle10")
    assert tr.length == pytest.approx(2 * math.pi * 10)
    s = np.linspace(0, tr.length, 50, endpoint=False)
    for off, radius in ((0.0, 10.0), (tr.lane_offset("right"), 10.45), (tr.lane_offset("left"), 9.55)):
        x, y, _ = tr.pose_at(s, off)
        assert np.allclose(np.hypot(x - 0.0, y - 10.0), radius, atol=1e-9)
    assert np.allclose(tr.curvature_at(s), 0.1)


def test_projection_inverts_pose_at() -> None:
    tr = load_track("default")
    rng = np.random.default_rng(3)
    s = rng.uniform(0, tr.length, 3000)
    off = rng.uniform(-1.0, 1.0, 3000)
    x, y, _ = tr.pose_at(s, off)
    s2, off2 = tr.project(x, y)
    ds = np.abs(np.remainder(s2 - s + tr.length / 2, tr.length) - tr.length / 2)
    assert ds.max() < 1e-6 and np.abs(off2 - off).max() < 1e-6


@pytest.mark.parametrize("name", ["default", "circle10"])
def test_local_projection_of_a_moving_point_equals_the_global_one(name: str) -> None:
    """A point driving a lap (weaving across both lanes, 3.5 cm steps) projected with the hint of its
    last segment, against the search over the whole course."""
    tr = load_track(name)
    s = np.arange(0.0, 2 * tr.length, 0.035)
    off = 0.6 * np.sin(s / 1.3)
    x, y, _ = tr.pose_at(s, off)
    segment = None
    for xi, yi in zip(x, y, strict=True):
        s_near, off_near, segment = tr.project_near(float(xi), float(yi), segment)
        s_all, off_all = tr.project(xi, yi)
        assert s_near == pytest.approx(float(s_all[0]), abs=1e-9)
        assert off_near == pytest.approx(float(off_all[0]), abs=1e-9)
    # a jump across the course (a reset) falls back to the global search
    far_x, far_y, _ = tr.pose_at(tr.length / 2, 0.0)
    s_jump, _, _ = tr.project_near(float(far_x[0]), float(far_y[0]), 0)
    assert s_jump == pytest.approx(tr.length / 2, abs=1e-6)


def test_lane_centres_and_markings() -> None:
    tr = load_track("default")
    assert tr.lane_offset("right") == pytest.approx(-0.45)
    assert tr.lane_offset("left") == pytest.approx(0.45)
    assert tr.markings() == {"left": 0.9, "middle": 0.0, "right": -0.9}
    assert tr.dash_on(np.array([0.1, 0.5, 0.85])).tolist() == [True, False, True]


def _write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "t.yaml"
    p.write_text(text)
    return p


def test_track_that_does_not_close_names_the_mismatch(tmp_path: Path) -> None:
    p = _write(tmp_path, "lane_width: 0.9\nclosed: true\nsegments:\n  - straight: 5\n  - arc: {radius: 2, angle: 90}\n")
    with pytest.raises(CourseError, match=r"t\.yaml: field 'closed': the course does not close.*misses the start by"):
        load_track(str(p))


def test_negative_radius_names_file_and_field(tmp_path: Path) -> None:
    p = _write(tmp_path, "lane_width: 0.9\nclosed: false\nsegments:\n  - arc: {radius: -2, angle: 90}\n")
    with pytest.raises(CourseError, match=r"t\.yaml: field 'segments\[0\]\.arc\.radius': must be > 0"):
        load_track(str(p))


def test_unknown_field_and_malformed_yaml(tmp_path: Path) -> None:
    p = _write(tmp_path, "lane_width: 0.9\nlanes: 3\nsegments:\n  - straight: 5\n")
    with pytest.raises(CourseError, match=r"field 'lanes': unknown field"):
        load_track(str(p))
    p = _write(tmp_path, "lane_width: [0.9\n")
    with pytest.raises(CourseError, match="malformed YAML"):
        load_track(str(p))
    unknown_segment = r"x\.yaml: field 'segments\[0\]\.spiral': unknown field \(known: arc, straight\)"
    with pytest.raises(CourseError, match=unknown_segment):
        parse_track({"lane_width": 0.9, "closed": False, "segments": [{"spiral": 3}]}, "x.yaml")


def test_unknown_shipped_name_lists_the_shipped_ones() -> None:
    with pytest.raises(CourseError, match="shipped: .*default"):
        load_scenario("no_such_scenario")


def test_scenarios_place_obstacles_on_their_lane_centres() -> None:
    for name, lane in (("obstacles_right", "right"), ("obstacles_left", "left")):
        sc = load_scenario(name)
        assert len(sc.obstacles) == 5
        xs = np.array([o.x for o in sc.obstacles])
        ys = np.array([o.y for o in sc.obstacles])
        s, off = sc.track.project(xs, ys)
        assert np.allclose(off, sc.track.lane_offset(lane), atol=1e-9)
        assert np.allclose(s, [o.s for o in sc.obstacles], atol=1e-9)
        curved = sc.track.curvature_at(s) != 0
        assert curved.any() and (~curved).any()


def test_scenario_with_unknown_obstacle_field(tmp_path: Path) -> None:
    p = tmp_path / "sc.yaml"
    p.write_text("track: default\nobstacles:\n  - {s: 3, lane: right, colour: red}\n")
    with pytest.raises(CourseError, match=r"sc\.yaml: field 'obstacles\[0\]\.colour': unknown field"):
        load_scenario(str(p))


def test_scenario_faults_parse_and_schedule(tmp_path) -> None:
    from carolo_course.faults import FaultSchedule
    sc = load_scenario("lidar_stop")
    lidar = FaultSchedule(sc.faults, "lidar")
    assert not lidar.active(11.99) and lidar.active(12.0) and lidar.active(1e6)
    assert not FaultSchedule(sc.faults, "camera").active(20.0)
    dark = FaultSchedule(load_scenario("camera_dark").faults, "camera")
    assert [dark.active(t) for t in (29.9, 30.0, 31.9, 32.0)] == [False, True, True, False]
    bad = tmp_path / "bad.yaml"
    bad.write_text("track: default\nfaults:\n  - {sensor: sonar, start: 1.0}\n")
    with pytest.raises(CourseError, match=r"bad.yaml: field 'faults\[0\].sensor'"):
        load_scenario(str(bad))
    bad.write_text("track: default\nfaults:\n  - {sensor: lidar, start: 1.0, duration: -2}\n")
    with pytest.raises(CourseError, match=r"faults\[0\].duration"):
        load_scenario(str(bad))
