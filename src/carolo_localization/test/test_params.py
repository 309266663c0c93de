"""Parameter loading: robot_localization names, the shipped YAML, range checks with clear messages."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from carolo_localization.ekf import VX, VY, VYAW, YAW, X
from carolo_localization.params import load_config

from carolo_params import ParameterError

# the deployed configuration (carolo_bringup holds it; a test resource, read by path)
CONFIG = Path(__file__).resolve().parents[2] / "carolo_bringup" / "config" / "ekf.yaml"
NAVIGATION = CONFIG.with_name("navigation.yaml")


def getter(values: dict):
    return lambda name, default: values.get(name, default)


def test_shipped_config_is_the_thesis_configuration() -> None:
    values = yaml.safe_load(CONFIG.read_text())
    cfg = load_config(getter(values))
    assert not cfg.warnings
    assert cfg.frequency == 50 and cfg.base_link_frame == "base_footprint" and cfg.odom_frame == "odom"
    (odom,) = cfg.odometry
    (imu,) = cfg.imu
    assert odom.topic == "encoder_odom" and imu.topic == "imu/data"
    fused = [i for i, on in enumerate(odom.mask) if on]
    assert fused == [6, 7, 11]  # vx vy vyaw
    assert [i for i, on in enumerate(imu.mask) if on] == [5, 11]  # yaw vyaw
    f = cfg.filter
    assert f.use_control and f.control.timeout == pytest.approx(0.3)
    assert list(np.flatnonzero(f.control.enabled)) == [VX, VYAW]
    assert f.process_noise[X, X] == 0.05 and f.process_noise[YAW, YAW] == 0.06
    assert f.process_noise[VY, VY] == 0.025
    assert np.count_nonzero(f.process_noise - np.diag(np.diagonal(f.process_noise))) == 0


def test_control_limits_are_the_local_planners() -> None:
    """The commands come from the TEB, ramped at its acc_lim_x / acc_lim_theta: the control model's
    acceleration and deceleration limits are those (one value each in navigation.yaml and ekf.yaml)."""
    teb = yaml.safe_load(NAVIGATION.read_text())["TebLocalPlannerROS"]
    c = load_config(getter(yaml.safe_load(CONFIG.read_text()))).filter.control
    for limits in (c.acceleration_limits, c.deceleration_limits):
        assert (limits[VX], limits[VYAW]) == (teb["acc_lim_x"], teb["acc_lim_theta"]), (
            f"{CONFIG} acceleration/deceleration_limits differ from {NAVIGATION} TebLocalPlannerROS")


def test_defaults_follow_robot_localization() -> None:
    cfg = load_config(getter({"frequency": 30.0, "odom0": "odom"}))
    assert cfg.filter.sensor_timeout == pytest.approx(1 / 30)
    assert cfg.world_frame == cfg.odom_frame
    assert not cfg.filter.use_control
    assert cfg.odometry[0].pose_rejection_threshold == math.inf
    assert not any(cfg.odometry[0].mask)
    assert cfg.filter.initial_covariance[0, 0] == pytest.approx(1e-9)


def test_sensors_are_found_by_index_until_the_first_gap() -> None:
    cfg = load_config(getter({"odom0": "a", "odom1": "b", "odom3": "ignored", "imu0": "i"}))
    assert [s.topic for s in cfg.odometry] == ["a", "b"]
    assert [s.name for s in cfg.imu] == ["imu0"]


@pytest.mark.parametrize(
    ("values", "needle"),
    [
        ({"frequency": 0}, "'frequency'"),
        ({"frequency": "fast"}, "'frequency' must be a number"),
        ({"two_d_mode": False}, "'two_d_mode'"),
        ({"odom0": "o", "odom0_config": [True] * 14}, "'odom0_config' must be a list of 15 booleans"),
        ({"odom0": "o", "odom0_twist_rejection_threshold": -1}, "'odom0_twist_rejection_threshold'"),
        ({"use_control": True, "acceleration_limits": [1.0, 2.0]}, "'acceleration_limits'"),
        ({"process_noise_covariance": [0.1] * 10}, "'process_noise_covariance' must be a 15x15"),
        ({"smooth_lagged_data": True}, "'history_length'"),
        ({"world_frame": "map"}, "'world_frame'"),
    ],
)
def test_bad_parameters_name_the_parameter(values: dict, needle: str) -> None:
    with pytest.raises(ParameterError, match=needle.replace("(", r"\(")):
        load_config(getter(values))


def test_ignored_3d_variables_are_warned() -> None:
    mask = [False] * 15
    mask[2] = True  # z
    cfg = load_config(getter({"imu0": "imu", "imu0_config": mask}))
    assert any("z" in w for w in cfg.warnings)
