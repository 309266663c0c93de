"""Fixtures shared by the simulator's unit tests (no ROS master needed)."""
from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from carolo_course.config import RobotConfig, load_robot_config
from carolo_course.track import Scenario, parse_scenario

WS = Path(__file__).resolve().parents[3]
ROBOT_CONFIG = WS / "src" / "carolo_description" / "config" / "arlobot.yaml"
XACRO = WS / "src" / "carolo_description" / "urdf" / "arlobot.urdf.xacro"
ROBOT_XACRO = WS / "src" / "carolo_description" / "scripts" / "robot_xacro"


@pytest.fixture(scope="session")
def urdf() -> str:
    out = subprocess.run(["python3", str(ROBOT_XACRO), str(XACRO), f"config:={ROBOT_CONFIG}"],
                         capture_output=True, text=True, check=True)
    return out.stdout


@pytest.fixture()
def cfg() -> RobotConfig:
    return load_robot_config(ROBOT_CONFIG)


# a box left of the first straight (y = 0, heading +x) with its near face 0.5 m beyond the road edge, a
# wall 0.15 m right of the straight after the wide curve, a post on the straight after the hairpin
ROADSIDE = [{"s": 5.0, "side": "left", "kind": "box", "distance": 0.5, "length": 0.6, "width": 0.4, "height": 0.4},
            {"s": 21.0, "side": "right", "kind": "wall", "distance": 0.15, "length": 2.0},
            {"s": 30.0, "side": "left", "kind": "post", "distance": 0.3}]


@pytest.fixture()
def roadside_scenario() -> Scenario:
    """The default course with the roadside objects of ROADSIDE."""
    return parse_scenario({"track": "default", "roadside": ROADSIDE}, "roadside_test", Path("."))
