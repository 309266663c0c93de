"""Fixtures shared by the simulator's unit tests (no ROS master needed)."""
from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from carolo_course.config import RobotConfig, load_robot_config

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
