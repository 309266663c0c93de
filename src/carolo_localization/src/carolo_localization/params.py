"""Reads robot_localization-style parameters into the filter's configuration (ROS-free, testable).

`get(name, default)` is any lookup (the node passes rospy's private parameters). Every value is
checked through the workspace policy (carolo_params): a bad value raises `carolo_params.ParameterError`
naming the parameter and what was wrong, and the node stops at start-up.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import carolo_params
from carolo_localization.ekf import (
    CONTROL_TO_STATE,
    RL_TO_STATE,
    STATE_SIZE,
    ControlParams,
    FilterParams,
    default_process_noise,
)
from carolo_localization.sensors import SensorConfig
from carolo_params import ParameterError

ParamGetter = carolo_params.Getter

# Planar state variables in robot_localization's 15-index order (x y yaw vx vy vyaw ax ay).
_PLANAR_RL = sorted(RL_TO_STATE, key=lambda rl: RL_TO_STATE[rl])
_UNFUSABLE_2D = {2: "z", 3: "roll", 4: "pitch", 8: "vz", 9: "vroll", 10: "vpitch", 14: "az"}


@dataclass
class NodeConfig:
    frequency: float = 50.0
    odom_frame: str = "odom"
    base_link_frame: str = "base_footprint"
    world_frame: str = "odom"
    map_frame: str = "map"
    publish_tf: bool = True
    stamped_control: bool = False
    sensor_warning_timeout: float = 1.0
    stats_file: str = ""  # JSON statistics written at shutdown; empty: none
    odometry: list[SensorConfig] = field(default_factory=list)
    imu: list[SensorConfig] = field(default_factory=list)
    filter: FilterParams | None = None
    warnings: list[str] = field(default_factory=list)


def _bool_vector(get: ParamGetter, name: str, length: int, default: list[bool]) -> list[bool]:
    value = get(name, default)
    if (
        not isinstance(value, list | tuple)
        or len(value) != length
        or not all(isinstance(v, bool) for v in value)
    ):
        raise ParameterError(f"parameter '{name}' must be a list of {length} booleans, got {value!r}")
    return list(value)


def _float_vector(
    get: ParamGetter, name: str, length: int, default: list[float], low: float = 0.0
) -> np.ndarray:
    return np.array(carolo_params.number_list(get, name, default, length, low), dtype=float)


def planar_matrix(name: str, value: Any) -> np.ndarray:
    """The planar 8x8 block of a 15x15 robot_localization matrix given flat (225) or nested."""
    try:
        full = np.asarray(value, dtype=float).reshape(15, 15)
    except (TypeError, ValueError):
        raise ParameterError(f"parameter '{name}' must be a 15x15 matrix (225 numbers)") from None
    if not np.all(np.isfinite(full)):
        raise ParameterError(f"parameter '{name}' has non-finite entries")
    sub = full[np.ix_(_PLANAR_RL, _PLANAR_RL)]
    if np.any(np.diagonal(sub) < 0.0):
        raise ParameterError(f"parameter '{name}' has negative diagonal entries")
    if not np.allclose(sub, sub.T):
        raise ParameterError(f"parameter '{name}' is not symmetric")
    return sub


def _control_vector(arr: np.ndarray) -> np.ndarray:
    out = np.zeros(STATE_SIZE)
    for ci, si in CONTROL_TO_STATE.items():
        out[si] = arr[ci]
    return out


def _threshold(get: ParamGetter, name: str) -> float:
    """A Mahalanobis rejection threshold: > 0, unset = infinite (robot_localization's default)."""
    return carolo_params.number(get, name, math.inf, 0.0, strict_low=True)


def _seconds(get: ParamGetter, name: str, default: float) -> float:
    return carolo_params.number(get, name, default, 0.0, 3600.0, strict_low=True)


def _sensor(
    get: ParamGetter, name: str, topic: str, default_mask: list[bool], warnings: list[str], imu: bool
) -> SensorConfig:
    mask = _bool_vector(get, f"{name}_config", 15, default_mask)
    for rl, var in _UNFUSABLE_2D.items():
        if mask[rl]:
            warnings.append(f"{name}_config fuses {var}, which two_d_mode ignores")
    cfg = SensorConfig(
        name=name,
        topic=carolo_params.string(get, name, topic),
        mask=mask,
        differential=carolo_params.boolean(get, f"{name}_differential", False),
        relative=carolo_params.boolean(get, f"{name}_relative", False),
        pose_rejection_threshold=_threshold(get, f"{name}_pose_rejection_threshold"),
        twist_rejection_threshold=_threshold(get, f"{name}_twist_rejection_threshold"),
        queue_size=carolo_params.integer(get, f"{name}_queue_size", 10, 1, 10000),
    )
    if cfg.differential and cfg.relative:
        warnings.append(f"{name}: both differential and relative set; differential wins (robot_localization)")
    if imu:
        cfg.linear_acceleration_rejection_threshold = _threshold(
            get, f"{name}_linear_acceleration_rejection_threshold")
        cfg.remove_gravitational_acceleration = carolo_params.boolean(
            get, f"{name}_remove_gravitational_acceleration", False)
    return cfg


def load_config(get: ParamGetter) -> NodeConfig:
    cfg = NodeConfig()
    cfg.frequency = carolo_params.number(get, "frequency", 50.0, 0.0, 1000.0, strict_low=True)
    if not carolo_params.boolean(get, "two_d_mode", True):
        raise ParameterError("parameter 'two_d_mode' = false is not supported: this EKF is planar")
    cfg.odom_frame = carolo_params.string(get, "odom_frame", "odom")
    cfg.base_link_frame = carolo_params.string(get, "base_link_frame", "base_footprint")
    cfg.map_frame = carolo_params.string(get, "map_frame", "map")
    cfg.world_frame = carolo_params.string(get, "world_frame", cfg.odom_frame)
    if cfg.world_frame != cfg.odom_frame:
        raise ParameterError(
            f"parameter 'world_frame' = '{cfg.world_frame}': only world_frame == odom_frame "
            f"('{cfg.odom_frame}') is supported"
        )
    if cfg.base_link_frame in (cfg.odom_frame, cfg.map_frame):
        raise ParameterError(
            f"parameter 'base_link_frame' = '{cfg.base_link_frame}' must differ from the odom and map frames"
        )
    cfg.publish_tf = carolo_params.boolean(get, "publish_tf", True)
    cfg.stats_file = carolo_params.string(get, "stats_file", "")
    sensor_timeout = _seconds(get, "sensor_timeout", 1.0 / cfg.frequency)
    cfg.sensor_warning_timeout = _seconds(get, "sensor_warning_timeout", max(1.0, sensor_timeout))

    odom_default = [False] * 15
    imu_default = [False] * 15
    for kind, default, bucket in (("odom", odom_default, cfg.odometry), ("imu", imu_default, cfg.imu)):
        i = 0
        while (topic := get(f"{kind}{i}", None)) is not None:
            bucket.append(_sensor(get, f"{kind}{i}", topic, default, cfg.warnings, kind == "imu"))
            i += 1
    if not cfg.odometry and not cfg.imu:
        cfg.warnings.append("no sensors configured (odom0, imu0, ...): the filter will never start")

    noise = get("process_noise_covariance", None)
    process_noise = (
        default_process_noise() if noise is None else planar_matrix("process_noise_covariance", noise)
    )
    initial = get("initial_estimate_covariance", None)
    initial_cov = (
        np.eye(STATE_SIZE) * 1e-9
        if initial is None
        else planar_matrix("initial_estimate_covariance", initial)
    )

    control = ControlParams()
    use_control = carolo_params.boolean(get, "use_control", False)
    cfg.stamped_control = carolo_params.boolean(get, "stamped_control", False)
    if use_control:
        mask = _bool_vector(get, "control_config", 6, [False] * 6)
        for ci, var in ((2, "vz"), (3, "vroll"), (4, "vpitch")):
            if mask[ci]:
                cfg.warnings.append(f"control_config controls {var}, which two_d_mode ignores")
        control.enabled = _control_vector(np.array(mask, dtype=float)).astype(bool)
        control.timeout = _seconds(get, "control_timeout", sensor_timeout)
        acc = _float_vector(get, "acceleration_limits", 6, [1.3, 0.0, 0.0, 0.0, 0.0, 3.4])
        control.acceleration_limits = _control_vector(acc)
        control.deceleration_limits = _control_vector(_float_vector(get, "deceleration_limits", 6, list(acc)))
        gains = _float_vector(get, "acceleration_gains", 6, [1.0] * 6)
        control.acceleration_gains = _control_vector(gains)
        control.deceleration_gains = _control_vector(_float_vector(get, "deceleration_gains", 6, list(gains)))
        if not control.enabled.any():
            cfg.warnings.append("use_control is true but control_config enables no planar velocity")

    smooth = carolo_params.boolean(get, "smooth_lagged_data", False)
    history = carolo_params.number(get, "history_length", 0.0, 0.0, 60.0)
    if smooth and history <= 0.0:
        raise ParameterError("parameter 'history_length' must be > 0 when smooth_lagged_data is true")
    cfg.filter = FilterParams(
        process_noise=process_noise,
        initial_covariance=initial_cov,
        use_control=use_control,
        control=control,
        sensor_timeout=sensor_timeout,
        smooth_lagged_data=smooth,
        history_length=history,
    )
    return cfg
