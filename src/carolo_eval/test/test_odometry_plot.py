"""The odometry plots' series against a constructed drive: truth on a 10 m circle, an estimate in
its own frame (rotated and shifted from the world) with a known drift."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from carolo_eval.odometry_eval import Trajectory
from carolo_eval.odometry_plot import distance_driven, series, write_odometry_plots

RADIUS = 10.0     # m
SPEED = 1.0       # m/s
DRIFT = 0.01      # m/s along the odom frame's x axis
ODOM_YAW = math.radians(-40.0)   # the odom frame's heading in the world
ODOM_ORIGIN = np.array([3.0, -2.0])


def circle_truth() -> Trajectory:
    t = np.arange(0.0, 30.0, 0.05)
    theta = SPEED * t / RADIUS
    return Trajectory(t, RADIUS * np.sin(theta), RADIUS * (1 - np.cos(theta)), theta)


def in_odom(truth: Trajectory, drift: float) -> Trajectory:
    """The truth seen from the odom frame, plus `drift` × t along the odom x axis."""
    c, s = math.cos(ODOM_YAW), math.sin(ODOM_YAW)
    dx, dy = truth.x - ODOM_ORIGIN[0], truth.y - ODOM_ORIGIN[1]
    return Trajectory(truth.t, c * dx + s * dy + drift * truth.t, -s * dx + c * dy, truth.yaw - ODOM_YAW)


def test_errors_are_the_constructed_drift() -> None:
    truth = circle_truth()
    errors = series({"truth": truth, "encoder": in_odom(truth, 0.0), "ekf_control": in_odom(truth, DRIFT)})
    assert set(errors) == {"encoder", "ekf_control"}                    # the missing stream is left out
    assert errors["encoder"].position == pytest.approx(0.0, abs=1e-9)   # the same path in another frame
    assert errors["encoder"].aligned.x == pytest.approx(truth.x, abs=1e-9)
    assert errors["ekf_control"].position == pytest.approx(DRIFT * errors["ekf_control"].t, abs=1e-9)
    assert errors["ekf_control"].yaw == pytest.approx(0.0, abs=1e-9)


def test_distance_driven_on_the_circle() -> None:
    truth = circle_truth()
    t = np.array([0.0, 10.0, 25.0])
    # the truth's path is its chords: 2R sin(Δθ/2) per step of Δθ = 5 mm / 10 m, a hair shorter than the arc
    step = SPEED * 0.05 / RADIUS
    chord_factor = 2 * math.sin(step / 2) / step
    assert distance_driven(truth, t) == pytest.approx(SPEED * t * chord_factor, rel=1e-9)


def test_the_plots_are_written(tmp_path: Path) -> None:
    truth = circle_truth()
    paths = write_odometry_plots({"truth": truth, "encoder": in_odom(truth, DRIFT)}, tmp_path)
    assert [p.name for p in paths] == ["odometry_xy.png", "odometry_error.png"]
    assert all(p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5000 for p in paths)
