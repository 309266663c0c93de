"""road_detection's parameter policy: documented defaults, the deployed file accepted as written, a
bad value (or a bad combination) raises ParameterError naming the parameter; the node's start-up
calls only `read_settings`, and stops on that error (carolo_params.ros.exit_on_error)."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from road_detection.params import read_record_settings, read_settings

from carolo_params import ParameterError

DEPLOYED = Path(__file__).resolve().parents[2] / "carolo_bringup" / "config" / "road_detection.yaml"


def getter(values: dict[str, Any]):
    return lambda name, default: values.get(name, default)


def test_unset_parameters_take_the_documented_defaults() -> None:
    s = read_settings(getter({}))
    # the README's defaults, written out independently of the code
    assert (s.crop.x_min, s.crop.x_max, s.crop.y_max, s.crop.line_width, s.crop.point_spacing) == \
        (0.30, 2.60, 2.20, 0.05, 0.03)
    t = s.tracker
    assert (t.lane_width, t.min_lane_width, t.max_lane_width, t.gates) == (0.9, 0.6, 1.2, (0.15, 0.07))
    assert t.max_start_angle == pytest.approx(math.pi / 3)
    assert (t.min_line_points, t.min_points, t.lost_after, t.identity_frames) == (12, 40, 5, 15)
    assert (s.edge_threshold, s.base_frame, s.odom_frame, s.odom_topic) == (60, "base_footprint", "odom", "")
    assert (s.max_odom_age, s.log_period) == (0.25, 30.0)


def test_the_deployed_configuration_is_accepted_as_written() -> None:
    values = yaml.safe_load(DEPLOYED.read_text())
    s = read_settings(getter(values))
    assert s.tracker.gates == tuple(values["gates"])
    assert s.crop.x_max == values["crop_x_max"] and s.edge_threshold == values["edge_threshold"]


@pytest.mark.parametrize(("values", "needle"), [
    ({"crop_x_min": -0.1}, r"'crop_x_min' = -0.1 is outside \[0, 5\]"),
    ({"crop_x_min": 1.0, "crop_x_max": 0.8}, "'crop_x_max' = 0.8 must exceed crop_x_min = 1"),
    ({"edge_threshold": 60.5}, "'edge_threshold' must be an integer"),
    ({"edge_threshold": 255}, "'edge_threshold'"),
    ({"line_width": "wide"}, "'line_width' must be a number"),
    ({"lane_width": 0.5}, "'min_lane_width' = 0.6 is above lane_width = 0.5"),
    ({"max_lane_width": 0.8}, "'max_lane_width' = 0.8 is below lane_width = 0.9"),
    ({"gates": []}, "'gates' must have at least one entry"),
    ({"gates": [0.15, 0.3]}, r"'gates\[1\]' = 0.3 is outside \(0, min_lane_width/2 = 0.3\)"),
    ({"gates": 0.1}, "'gates' must be a list"),
    ({"max_odom_age": math.nan}, "'max_odom_age'"),
    ({"odom_topic": None}, "'odom_topic' must be a string"),
    ({"lost_after": -1}, "'lost_after'"),
])
def test_a_bad_value_names_the_parameter(values: dict[str, Any], needle: str) -> None:
    with pytest.raises(ParameterError, match=needle):
        read_settings(getter(values))


def test_record_evaluation_parameters() -> None:
    assert read_record_settings(getter({})) == read_record_settings(getter({"period": 10.0, "csv": ""}))
    with pytest.raises(ParameterError, match=r"'period' = 0 is outside"):
        read_record_settings(getter({"period": 0}))
