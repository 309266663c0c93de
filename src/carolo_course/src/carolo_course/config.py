"""The per-robot configuration file (carolo_description/config/<robot>.yaml) as typed sections.

The file is the one source of the robot's numbers: the sections below have no defaults, a missing
or unknown field is an error naming file and field (ROBOT_CONFIG_SCHEMA, generated from them).
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, get_type_hints

from carolo_course.schema import Schema, read_yaml, validate


@dataclass
class Geometry:
    base_radius: float
    base_height: float
    base_z: float
    base_mass: float
    wheel_radius: float
    wheel_width: float
    wheel_separation: float
    wheel_mass: float
    wheel_mu: float
    wheel_mu2: float
    caster_radius: float
    caster_x: float
    lidar_x: float
    lidar_z: float
    camera_x: float
    camera_height: float
    camera_pitch: float
    imu_x: float
    imu_z: float


@dataclass
class Drive:
    rate: float
    max_linear_acceleration: float
    max_angular_acceleration: float
    max_linear_velocity: float
    max_angular_velocity: float
    cmd_timeout: float
    max_wheel_torque: float


@dataclass
class Encoder:
    rate: float
    ticks_per_revolution: int
    separation_factor: float
    diameter_ratio: float


@dataclass
class Lidar:
    rate: float
    samples: int
    angle_min: float
    angle_max: float
    range_min: float
    range_max: float
    resolution: float
    noise_sigma: float
    edge_min_jump: float
    edge_probability: float
    edge_max_points: int


@dataclass
class Camera:
    rate: float
    width: int
    height: int
    hfov: float
    noise_sigma: float
    texture_resolution: float


@dataclass
class Imu:
    rate: float
    angular_velocity_noise: float
    linear_acceleration_noise: float
    orientation_noise: float
    gyro_bias_sigma: float
    gyro_bias_walk: float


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
# every number is >= 0 but these positions and angles, and a scan needs two beams
FIELD_SCHEMAS: dict[str, Schema] = {
    "geometry.lidar_z": {"type": "number"}, "geometry.imu_x": {"type": "number"},
    "geometry.imu_z": {"type": "number"}, "lidar.angle_min": {"type": "number"},
    "lidar.samples": {"type": "integer", "minimum": 2},
}
JSON_TYPES = {float: "number", int: "integer"}


def _section_schema(name: str, cls: type) -> Schema:
    hints = get_type_hints(cls)
    props = {f.name: FIELD_SCHEMAS.get(f"{name}.{f.name}", {"type": JSON_TYPES[hints[f.name]], "minimum": 0})
             for f in fields(cls)}
    return {"type": "object", "additionalProperties": False, "required": list(props), "properties": props}


ROBOT_CONFIG_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False, "required": list(SECTIONS),
    "properties": {name: _section_schema(name, cls) for name, cls in SECTIONS.items()},
}


def _section(cls: type, data: dict[str, Any]) -> Any:
    hints = get_type_hints(cls)
    return cls(**{f.name: hints[f.name](data[f.name]) for f in fields(cls)})


def parse_robot_config(data: Any, src: str) -> RobotConfig:
    """The validated config; ValueError names src and the field."""
    validate(data, ROBOT_CONFIG_SCHEMA, src)
    cfg = RobotConfig(**{name: _section(cls, data[name]) for name, cls in SECTIONS.items()})
    if cfg.lidar.angle_max <= cfg.lidar.angle_min:
        raise ValueError(f"{src}: field 'lidar.angle_max': must exceed lidar.angle_min ({cfg.lidar.angle_min})")
    return cfg


def load_robot_config(path: str | Path) -> RobotConfig:
    if not str(path):
        raise ValueError("robot config: no file given (e.g. carolo_description/config/arlobot.yaml)")
    p = Path(path)
    return parse_robot_config(read_yaml(p), str(p))


def merge(base: dict, over: dict) -> dict:
    """`over` merged into `base`, recursively for nested mappings."""
    out = dict(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def resolve_robot_config(path: str | Path, overrides: dict[str, Any]) -> RobotConfig:
    """The robot config file (validated with file and field names) with `overrides` applied."""
    cfg = load_robot_config(path)
    if not overrides:
        return cfg
    return parse_robot_config(merge(read_yaml(Path(path)), overrides), f"{path} with the overrides")
