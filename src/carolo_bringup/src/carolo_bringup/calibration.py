"""A camera calibration file in the format of camera_calibration_parsers (what `camera_calibration`
writes and camera drivers read from their camera_info_url), and the header of a serialized
sensor_msgs/Image, for camera_info_publisher. ROS-free."""
from __future__ import annotations

import struct
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml

# (key, rows, columns); None: any count (the distortion coefficients' length depends on the model)
MATRICES = {"camera_matrix": (3, 3), "distortion_coefficients": (1, None), "rectification_matrix": (3, 3),
            "projection_matrix": (3, 4)}


class CalibrationError(ValueError):
    """The file is not a usable calibration; the message names the file and the field."""


@dataclass(frozen=True)
class Calibration:
    width: int
    height: int
    camera_name: str
    distortion_model: str
    K: tuple[float, ...]
    D: tuple[float, ...]
    R: tuple[float, ...]
    P: tuple[float, ...]


def matrix(data: Mapping, key: str, source: str) -> tuple[float, ...]:
    rows, cols = MATRICES[key]
    m = data.get(key)
    if not isinstance(m, Mapping) or "data" not in m:
        raise CalibrationError(f"{source}: '{key}' missing (a mapping with rows, cols, data)")
    values = tuple(float(v) for v in m["data"])
    if (m.get("rows"), len(values)) != (rows, rows * (cols or m.get("cols", 0))) or \
            (cols is not None and m.get("cols") != cols):
        raise CalibrationError(f"{source}: '{key}' is {m.get('rows')}x{m.get('cols')} with {len(values)} values, "
                               f"expected {rows}x{cols or 'N'}")
    return values


def parse_calibration(data: Mapping, source: str = "calibration") -> Calibration:
    if not isinstance(data, Mapping):
        raise CalibrationError(f"{source}: not a YAML mapping")
    for key in ("image_width", "image_height", "distortion_model"):
        if key not in data:
            raise CalibrationError(f"{source}: '{key}' missing")
    width, height = int(data["image_width"]), int(data["image_height"])
    if width <= 0 or height <= 0:
        raise CalibrationError(f"{source}: image size {width}x{height}")
    return Calibration(width=width, height=height, camera_name=str(data.get("camera_name", "")),
                       distortion_model=str(data["distortion_model"]),
                       K=matrix(data, "camera_matrix", source), D=matrix(data, "distortion_coefficients", source),
                       R=matrix(data, "rectification_matrix", source), P=matrix(data, "projection_matrix", source))


def load_calibration(path: Path) -> Calibration:
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as error:
        raise CalibrationError(f"{path}: {error}") from error
    return parse_calibration(data, str(path))


@dataclass(frozen=True)
class ImageHeader:
    secs: int
    nsecs: int
    frame_id: str
    height: int
    width: int


def image_header(buffer: bytes) -> ImageHeader:
    """The start of a serialized sensor_msgs/Image (header: seq, stamp, frame_id; then height, width), so a
    node can stamp camera_info per frame without deserialising the pixels."""
    _seq, secs, nsecs, length = struct.unpack_from("<IIII", buffer, 0)
    frame_id = bytes(buffer[16:16 + length]).decode()
    height, width = struct.unpack_from("<II", buffer, 16 + length)
    return ImageHeader(secs, nsecs, frame_id, height, width)
