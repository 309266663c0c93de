"""The per-robot configuration file (carolo_description/config/<robot>.yaml) as typed sections."""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, TypeVar

import yaml

T = TypeVar("T")


@dataclass
class Geometry:
    base_radius: float = 0.2245
    base_height: float = 0.10
    base_z: float = 0.10125
    base_mass: float = 2.0
    wheel_radius: float = 0.0762
    wheel_width: float = 0.03
    wheel_separation: float = 0.38105
    wheel_mass: float = 0.2
    wheel_mu: float = 1.0
    wheel_mu2: float = 0.8
    caster_radius: float = 0.050625
    caster_x: float = 0.18745
    lidar_x: float = 0.175
    lidar_z: float = 0.035
    camera_x: float = 0.18
    camera_height: float = 0.6
    camera_pitch: float = 1.22173
    imu_x: float = 0.0
    imu_z: float = 0.0


@dataclass
class Drive:
    rate: float = 100.0
    max_linear_acceleration: float = 1.0
    max_angular_acceleration: float = 3.0
    max_linear_velocity: float = 1.2
    max_angular_velocity: float = 3.0
    cmd_timeout: float = 0.5
    max_wheel_torque: float = 5.0


@dataclass
class Encoder:
    rate: float = 50.0
    ticks_per_revolution: int = 2048
    separation_factor: float = 1.04
    diameter_ratio: float = 1.0


@dataclass
class Lidar:
    rate: float = 10.0
    samples: int = 683
    angle_min: float = -2.0944
    angle_max: float = 2.0944
    range_min: float = 0.09
    range_max: float = 4.0
    resolution: float = 0.001
    noise_sigma: float = 0.01
    edge_min_jump: float = 0.05
    edge_probability: float = 0.8
    edge_max_points: int = 3


@dataclass
class Camera:
    rate: float = 30.0
    width: int = 640
    height: int = 480
    hfov: float = 2.40855
    noise_sigma: float = 0.007
    texture_resolution: float = 0.003


@dataclass
class Imu:
    rate: float = 100.0
    angular_velocity_noise: float = 0.01
    linear_acceleration_noise: float = 0.01
    orientation_noise: float = 0.01
    gyro_bias_sigma: float = 0.0005
    gyro_bias_walk: float = 0.00002


@dataclass
class RobotConfig:
    geometry: Geometry
    drive: Drive
    encoder: Encoder
    lidar: Lidar
    camera: Camera
    imu: Imu


SECTIONS = {"geometry": Geometry, "drive": Drive, "encoder": Encoder, "lidar": Lidar, "camera": Camera,
            "imu": Imu}
RATES_MAY_BE_ZERO = {"rate"}


def _section(cls: type[T], data: Any, src: str, name: str) -> T:
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ValueError(f"{src}: field '{name}': expected a mapping, got {data!r}")
    known = {f.name: f for f in fields(cls)}
    values = {}
    for key, val in data.items():
        if key not in known:
            raise ValueError(f"{src}: field '{name}.{key}': unknown (known: {', '.join(sorted(known))})")
        default = known[key].default
        if isinstance(val, bool) or not isinstance(val, (int, float)) or not math.isfinite(val):
            raise ValueError(f"{src}: field '{name}.{key}': expected a number, got {val!r}")
        if val < 0 and key not in ("angle_min", "imu_x", "imu_z", "lidar_z"):
            raise ValueError(f"{src}: field '{name}.{key}': must not be negative, got {val}")
        values[key] = int(val) if isinstance(default, int) else float(val)
    return cls(**values)


def parse_robot_config(data: Any, src: str = "<robot config>") -> RobotConfig:
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ValueError(f"{src}: expected a mapping at the top level")
    unknown = set(data) - set(SECTIONS)
    if unknown:
        raise ValueError(f"{src}: field '{sorted(unknown)[0]}': unknown section (known: {', '.join(SECTIONS)})")
    cfg = RobotConfig(**{k: _section(cls, data.get(k), src, k) for k, cls in SECTIONS.items()})
    if cfg.lidar.angle_max <= cfg.lidar.angle_min:
        raise ValueError(f"{src}: field 'lidar.angle_max': must exceed lidar.angle_min")
    if cfg.lidar.samples < 2:
        raise ValueError(f"{src}: field 'lidar.samples': need at least 2 beams")
    return cfg


def load_robot_config(path: str | Path) -> RobotConfig:
    p = Path(path)
    try:
        data = yaml.safe_load(p.read_text())
    except FileNotFoundError as e:
        raise ValueError(f"{p}: robot config not found") from e
    except yaml.YAMLError as e:
        raise ValueError(f"{p}: malformed YAML: {e}") from e
    return parse_robot_config(data, str(p))


def merge(base: dict, over: dict) -> dict:
    """`over` merged into `base`, recursively for nested mappings."""
    out = dict(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def resolve_robot_config(path: str, overrides: dict[str, Any]) -> RobotConfig:
    """The robot config file (validated with file and field names) with `overrides` applied."""
    base: dict = {}
    if path:
        load_robot_config(path)
        base = yaml.safe_load(Path(path).read_text()) or {}
    return parse_robot_config(merge(base, overrides), path or "<defaults>")
