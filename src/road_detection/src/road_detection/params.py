"""road_detection's parameters through the workspace policy (carolo_params), without ROS.

Read once at start-up (`read_settings`); a bad value raises ParameterError naming it and the node
stops. Unset parameters take the defaults below (the README's table).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import carolo_params
from carolo_params import Getter, ParameterError
from road_detection.ground_lookup import CropParams
from road_detection.road_model import TrackerParams


@dataclass(frozen=True)
class Settings:
    crop: CropParams
    tracker: TrackerParams
    edge_threshold: int
    base_frame: str
    odom_frame: str
    odom_topic: str  # empty: odometry from tf odom_frame -> base_frame
    max_odom_age: float
    log_period: float


def read_crop(get: Getter) -> CropParams:
    crop = CropParams(
        x_min=carolo_params.number(get, "crop_x_min", 0.30, 0.0, 5.0),
        x_max=carolo_params.number(get, "crop_x_max", 2.60, 0.1, 10.0),
        y_max=carolo_params.number(get, "crop_y_max", 2.20, 0.1, 10.0),
        line_width=carolo_params.number(get, "line_width", 0.05, 0.005, 0.5),
        point_spacing=carolo_params.number(get, "point_spacing", 0.03, 0.0, 0.2))
    if crop.x_max <= crop.x_min:
        raise ParameterError(f"parameter 'crop_x_max' = {crop.x_max:g} must exceed crop_x_min = {crop.x_min:g}")
    return crop


def _check_lane_widths(tracker: TrackerParams) -> None:
    if tracker.min_lane_width > tracker.lane_width:
        raise ParameterError(f"parameter 'min_lane_width' = {tracker.min_lane_width:g} is above "
                             f"lane_width = {tracker.lane_width:g}")
    if tracker.max_lane_width < tracker.lane_width:
        raise ParameterError(f"parameter 'max_lane_width' = {tracker.max_lane_width:g} is below "
                             f"lane_width = {tracker.lane_width:g}")


def _read_gates(get: Getter, min_lane_width: float) -> tuple[float, ...]:
    """Assignment gates in (0, min_lane_width/2): a wider gate would take the neighbouring marking."""
    gates = carolo_params.number_list(get, "gates", [0.15, 0.07])
    if not gates:
        raise ParameterError("parameter 'gates' must have at least one entry, got []")
    for i, gate in enumerate(gates):
        if gate <= 0.0 or gate >= min_lane_width / 2:
            raise ParameterError(f"parameter 'gates[{i}]' = {gate:g} is outside (0, min_lane_width/2 = "
                                 f"{min_lane_width / 2:g})")
    return tuple(gates)


def read_tracker(get: Getter) -> TrackerParams:
    min_lane_width = carolo_params.number(get, "min_lane_width", 0.6, 0.1, 5.0)
    tracker = TrackerParams(
        lane_width=carolo_params.number(get, "lane_width", 0.9, 0.1, 5.0),
        min_lane_width=min_lane_width,
        max_lane_width=carolo_params.number(get, "max_lane_width", 1.2, 0.1, 5.0),
        max_start_angle=math.radians(carolo_params.number(get, "max_start_angle_diff", 60.0, 5.0, 85.0)),
        init_range=carolo_params.number(get, "init_range", 1.4, 0.3, 5.0),
        gates=_read_gates(get, min_lane_width),
        knot_spacing=carolo_params.number(get, "knot_spacing", 0.4, 0.06, 2.0),
        converged=carolo_params.number(get, "converged", 0.01, 0.0, 1.0),
        smoothness=carolo_params.number(get, "smoothness", 4.0, 0.0, 1e4),
        max_curvature=carolo_params.number(get, "max_curvature", 0.8, 0.05, 10.0),
        min_line_points=carolo_params.integer(get, "min_line_points", 12, 1, 10000),
        min_points=carolo_params.integer(get, "min_points", 40, 1, 10000),
        lost_after=carolo_params.integer(get, "lost_after", 5, 0, 1000),
        ahead=carolo_params.number(get, "track_ahead", 3.6, 0.5, 10.0),
        identity_frames=carolo_params.integer(get, "identity_frames", 15, 1, 10000))
    _check_lane_widths(tracker)
    return tracker


def read_settings(get: Getter) -> Settings:
    """Every parameter of the node, or ParameterError naming the first bad one."""
    crop, tracker = read_crop(get), read_tracker(get)
    # the core's own guards; after the checks above they cannot fail
    crop.check()
    tracker.check()
    return Settings(
        crop=crop, tracker=tracker,
        edge_threshold=carolo_params.integer(get, "edge_threshold", 60, 1, 254),
        base_frame=carolo_params.string(get, "base_frame", "base_footprint"),
        odom_frame=carolo_params.string(get, "odom_frame", "odom"),
        odom_topic=carolo_params.string(get, "odom_topic", ""),
        max_odom_age=carolo_params.number(get, "max_odom_age", 0.25, 0.0, 5.0),
        log_period=carolo_params.number(get, "log_period", 30.0, 0.1, 3600.0))


@dataclass(frozen=True)
class RecordSettings:
    """road_record_evaluation's parameters."""

    # s between found/attempts rows
    period: float = field(default=10.0, metadata=carolo_params.limits(0.0, 3600.0, strict_low=True))
    csv: str = ""  # empty: log only


def read_record_settings(get: Getter) -> RecordSettings:
    return carolo_params.read_settings(get, RecordSettings)
