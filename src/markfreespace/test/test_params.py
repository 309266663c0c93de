"""markfreespace's parameter policy: documented defaults, a bad start value stops the node (the
error names the parameter), a bad reconfigure request is rejected and the old values stay."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml
from carolo_params.ros import checked

from carolo_params import ParameterError
from markfreespace import core, params
from markfreespace.cfg import MarkFreeSpaceConfig

DEPLOYED = Path(__file__).resolve().parents[2] / "carolo_bringup" / "config" / "markfreespace.yaml"


def getter(values: dict[str, Any]):
    return lambda name, default: values.get(name, default)


def test_unset_parameters_take_the_documented_defaults() -> None:
    settings, cost = params.startup(getter({}), MarkFreeSpaceConfig)
    # the README's table (thesis table 4.2), written out independently of the code's defaults
    assert (settings.robot_frame, settings.fixed_frame) == ("base_footprint", "odom")
    assert (settings.max_road_age, settings.transform_timeout, settings.sample_step) == (0.5, 0.1, 0.05)
    assert (cost.MaxCost, cost.MinCost, cost.LeftInflation, cost.RightRemoval) == (150, 20, 0.5, 0.4)
    assert (cost.ObstacleRemoval, cost.InflPointDistance, cost.ClearPointDistance) == (1.2, 0.0, 0.5)
    assert (cost.ObstacleApproach, cost.LineExtension) == (1.5, 1.0)
    assert (cost.OffRoadCost, cost.OffRoadWidth, cost.sample_step) == (200, 1.0, 0.05)


def test_the_deployed_configuration_is_accepted_as_written() -> None:
    values = yaml.safe_load(DEPLOYED.read_text())
    settings, cost = params.startup(getter(values), MarkFreeSpaceConfig)
    assert settings.sample_step == values["sample_step"]
    assert cost.MaxCost == values["MaxCost"] and cost.OffRoadWidth == values["OffRoadWidth"]


@pytest.mark.parametrize(("values", "needle"), [
    ({"sample_step": 0.0}, r"'sample_step' = 0.0 is outside \[0.005, 1\]"),
    ({"max_road_age": "long"}, "'max_road_age' must be a number"),
    ({"transform_timeout": 3.0}, "'transform_timeout'"),
    ({"robot_frame": 5}, "'robot_frame' must be a string"),
    ({"LeftInflation": 1.5}, r"'LeftInflation' = 1.5 is outside \[0, 1\]"),  # dynamic_reconfigure would clamp it
    ({"MaxCost": 150.5}, "'MaxCost' must be an integer"),
    ({"MaxCost": 40, "MinCost": 60}, r"'MinCost' = 60 is outside \[0, MaxCost = 40\]"),
])
def test_a_bad_start_value_names_the_parameter(values: dict[str, Any], needle: str) -> None:
    with pytest.raises(ParameterError, match=needle):
        params.startup(getter(values), MarkFreeSpaceConfig)


def test_min_cost_equal_to_max_cost_is_allowed() -> None:
    assert params.cost_params(getter({"MaxCost": 40, "MinCost": 40}), MarkFreeSpaceConfig, 0.05).MinCost == 40


def test_a_bad_reconfigure_request_keeps_the_old_values() -> None:
    applied: list[core.Params] = []
    callback = checked(lambda config: params.cost_params(config.get, MarkFreeSpaceConfig, 0.05), applied.append)
    good = dict(MarkFreeSpaceConfig.defaults, InflPointDistance=0.5)
    assert callback(good, 0) == good
    assert applied[-1].InflPointDistance == 0.5
    # in the .cfg's ranges (dynamic_reconfigure lets it through) but against the cost order
    bad = dict(good, MaxCost=30, MinCost=60)
    assert callback(bad, 0) == good
    assert len(applied) == 1
