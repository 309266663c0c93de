"""Malformed tracks, scenarios and robot configs: the error names the file and the field; unknown
fields (typos) are errors; the shipped files pass."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from carolo_course.config import ROBOT_CONFIG_SCHEMA, SECTIONS, load_robot_config, resolve_robot_config
from carolo_course.schema import Validator, field_path
from carolo_course.track import (
    SCENARIO_DIR,
    SCENARIO_SCHEMA,
    TRACK_DIR,
    TRACK_SCHEMA,
    CourseError,
    load_scenario,
    load_track,
)

ROBOT_CONFIG = Path(__file__).resolve().parents[2] / "carolo_description" / "config" / "arlobot.yaml"
TRACK = "lane_width: 0.9\nclosed: false\nsegments:\n  - straight: 5\n"


def write(tmp_path: Path, name: str, text: str) -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.mark.parametrize("schema", [TRACK_SCHEMA, SCENARIO_SCHEMA, ROBOT_CONFIG_SCHEMA])
def test_the_schemas_are_valid_json_schemas(schema: dict) -> None:
    Validator.check_schema(schema)


def test_field_paths_read_like_python() -> None:
    assert field_path(["obstacles", 2, "lane"]) == "obstacles[2].lane"
    assert field_path(["dark_windows", 0, 1]) == "dark_windows[0][1]"
    assert field_path([]) == ""


def test_every_shipped_file_passes() -> None:
    for path in sorted(TRACK_DIR.glob("*.yaml")):
        load_track(str(path))
    for path in sorted(SCENARIO_DIR.glob("*.yaml")):
        load_scenario(str(path))
    load_robot_config(ROBOT_CONFIG)


@pytest.mark.parametrize(("text", "message"), [
    ("lane_width: 0.9\nsegments: []\n", "field 'segments': expected at least 1 items, got []"),
    ("lane_width: 0.9\nclosed: maybe\nsegments:\n  - straight: 5\n", "field 'closed': expected true or false"),
    ("lane_width: true\nsegments:\n  - straight: 5\n", "field 'lane_width': expected a finite number, got True"),
    ("lane_width: .inf\nsegments:\n  - straight: 5\n", "field 'lane_width': expected a finite number, got inf"),
    ("lane_width: 0.9\nmiddle_dash: [0.4]\nclosed: false\nsegments:\n  - straight: 5\n",
     "field 'middle_dash': expected at least 2 items, got [0.4] ([dash, gap] in m)"),
    ("lane_width: 0.9\nclosed: false\nsegments:\n  - arc: {radius: 2, angle: 0}\n",
     "field 'segments[0].arc.angle': must not be, got 0"),
    ("lane_width: 0.9\nclosed: false\nsegments:\n  - arc: {radius: 2}\n", "field 'segments[0].arc.angle': missing"),
    ("lane_width: 0.9\nclosed: false\nsegments:\n  - {straight: 2, arc: {radius: 2, angle: 9}}\n",
     "field 'segments[0]': expected exactly one field"),
    ("lane_width: 0.9\nclosed: false\nsegments:\n  - arc: {radius: 0.5, angle: 90}\n",
     "field 'segments[0].arc.radius': 0.5 m leaves no room for the inner lane"),
    ("segments:\n  - straight: 5\n", "field 'lane_width': missing"),
])
def test_malformed_track_names_file_and_field(tmp_path: Path, text: str, message: str) -> None:
    p = write(tmp_path, "bad_track.yaml", text)
    with pytest.raises(CourseError, match=re.escape(f"bad_track.yaml: {message}")):
        load_track(str(p))


@pytest.mark.parametrize(("text", "message"), [
    ("track: default\nobstacles:\n  - {s: 3}\n  - {s: 5}\n  - {s: 9, lane: middle}\n",
     "field 'obstacles[2].lane': must be 'right' or 'left', got 'middle'"),
    ("track: default\nobstacles:\n  - {lane: left}\n", "field 'obstacles[0].s': missing"),
    ("track: default\nobstacles:\n  - {s: 3, width: -0.3}\n", "field 'obstacles[0].width': must be > 0, got -0.3"),
    ("track: default\nrobot: {s: 0, lane: right, heading: 0}\n", "field 'robot.heading': unknown field"),
    ("track: default\nfaults:\n  - {sensor: lidar}\n", "field 'faults[0].start': missing"),
    ("track: default\nfaults:\n  - {sensor: gps, start: 1}\n",
     "field 'faults[0].sensor': must be 'camera', 'lidar', 'imu' or 'encoder', got 'gps'"),
    ("track: default\nfaults:\n  - {sensor: imu, start: 1, duraton: 2}\n", "field 'faults[0].duraton': unknown field"),
    ("track: default\nobstacle:\n  - {s: 3}\n", "field 'obstacle': unknown field"),
    ("robot: {s: 0}\n", "field 'track': missing"),
])
def test_malformed_scenario_names_file_and_field(tmp_path: Path, text: str, message: str) -> None:
    p = write(tmp_path, "bad_scenario.yaml", text)
    with pytest.raises(CourseError, match=re.escape(f"bad_scenario.yaml: {message}")):
        load_scenario(str(p))


def test_a_scenarios_track_error_names_the_track_file(tmp_path: Path) -> None:
    write(tmp_path, "track.yaml", TRACK.replace("straight: 5", "straight: -5"))
    p = write(tmp_path, "scenario.yaml", "track: track.yaml\n")
    with pytest.raises(CourseError, match=r"track\.yaml: field 'segments\[0\]\.straight': must be > 0, got -5"):
        load_scenario(str(p))


def test_defaults_apply_where_the_schema_gives_them(tmp_path: Path) -> None:
    write(tmp_path, "track.yaml", TRACK)
    sc = load_scenario(str(write(tmp_path, "sc.yaml", "track: track.yaml\nobstacles:\n  - {s: 2}\nfaults:\n")))
    assert sc.track.marking_width == 0.05 and sc.track.middle_dash == (0.4, 0.4) and sc.track.name == "track"
    ob = sc.obstacles[0]
    assert (ob.lane, ob.length, ob.width, ob.height, ob.offset) == ("right", 0.4, 0.3, 0.3, 0.0)
    assert (sc.robot_s, sc.robot_lane, sc.robot_offset, sc.faults) == (0.0, "right", 0.0, [])


def robot_config(tmp_path: Path, edit: dict) -> Path:
    data = yaml.safe_load(ROBOT_CONFIG.read_text())
    for key, value in edit.items():
        section, _, name = key.partition(".")
        if value is None:
            del data[section][name]
        else:
            data[section][name] = value
    p = tmp_path / "robot.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


@pytest.mark.parametrize(("edit", "message"), [
    ({"geometry.base_radius": None}, "field 'geometry.base_radius': missing"),
    ({"lidar.samples": None}, "field 'lidar.samples': missing"),
    ({"geometry.wheel_radus": 0.07}, "field 'geometry.wheel_radus': unknown field (known: base_height, "),
    ({"lidar.samples": 1}, "field 'lidar.samples': must be >= 2, got 1"),
    ({"encoder.ticks_per_revolution": 20.5}, "field 'encoder.ticks_per_revolution': expected an integer, got 20.5"),
    ({"camera.rate": "30"}, "field 'camera.rate': expected a finite number, got '30'"),
    ({"drive.max_linear_velocity": -1.0}, "field 'drive.max_linear_velocity': must be >= 0, got -1.0"),
    ({"lidar.angle_min": 2.5}, "field 'lidar.angle_max': must exceed lidar.angle_min"),
])
def test_malformed_robot_config_names_file_and_field(tmp_path: Path, edit: dict, message: str) -> None:
    with pytest.raises(ValueError, match=re.escape(f"robot.yaml: {message}")):
        load_robot_config(robot_config(tmp_path, edit))


def test_robot_config_needs_every_section_and_a_file(tmp_path: Path) -> None:
    data = yaml.safe_load(ROBOT_CONFIG.read_text())
    del data["imu"]
    p = tmp_path / "robot.yaml"
    p.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=r"robot\.yaml: field 'imu': missing"):
        load_robot_config(p)
    with pytest.raises(ValueError, match="no file given"):
        load_robot_config("")
    with pytest.raises(ValueError, match=r"nothing\.yaml: file not found"):
        load_robot_config(tmp_path / "nothing.yaml")


def test_the_config_reads_every_field_of_the_file_with_its_type() -> None:
    cfg = load_robot_config(ROBOT_CONFIG)
    data = yaml.safe_load(ROBOT_CONFIG.read_text())
    assert set(data) == set(SECTIONS)
    for section, values in data.items():
        for name, value in values.items():
            read = getattr(getattr(cfg, section), name)
            assert read == value and type(read) is (int if isinstance(value, int) else float), (section, name)


def test_overrides_are_validated_and_named() -> None:
    cfg = resolve_robot_config(ROBOT_CONFIG, {"lidar": {"noise_sigma": 0.0}})
    assert cfg.lidar.noise_sigma == 0.0 and cfg.lidar.samples == 683
    with pytest.raises(ValueError, match=r"arlobot\.yaml with the overrides: field 'lidar\.noise_sigm': unknown"):
        resolve_robot_config(ROBOT_CONFIG, {"lidar": {"noise_sigm": 0.0}})
