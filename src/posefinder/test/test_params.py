"""The PoseFinder's parameter policy: documented defaults, the deployed file accepted as written, a
bad start value raises ParameterError naming the parameter (the node's start-up calls only
`params.startup` and stops on it), a bad reconfigure request is rejected and the old values stay."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from carolo_params.ros import checked
from posefinder.core import Params

from carolo_params import ParameterError
from posefinder import params
from posefinder.cfg import PoseFinderConfig

DEPLOYED = Path(__file__).resolve().parents[2] / "carolo_bringup" / "config" / "posefinder.yaml"


def getter(values: dict[str, Any]):
    return lambda name, default: values.get(name, default)


def test_unset_parameters_take_the_documented_defaults() -> None:
    settings, p = params.startup(getter({}), PoseFinderConfig)
    assert settings == params.NodeSettings("odom", "base_footprint", "map", 0.1, "move_base")
    # the README's table (thesis table 4.1), written out independently of the code
    assert (p.CRadThresh, p.GoalDist, p.GoalAngle, p.reductionradius, p.MapCostThresh) == (6.0, 4.0, 0.33, 0.1, 50)
    assert (p.rate, p.prediction_timeout, p.max_extrapolation, p.min_goal_dist) == (2.0, 3.0, 0.5, 1.0)
    assert (p.lane_width, p.min_points, p.use_map, p.map_timeout) == (0.9, 3, True, 10.0)
    assert p.map_fov == pytest.approx(2 * math.pi / 3, abs=1e-4)


def test_the_deployed_configuration_is_accepted_as_written() -> None:
    values = yaml.safe_load(DEPLOYED.read_text())
    settings, p = params.startup(getter(values), PoseFinderConfig)
    assert settings.action == values["action"] and settings.tf_timeout == values["tf_timeout"]
    assert p.GoalDist == values["GoalDist"] and p.max_extrapolation == values["max_extrapolation"]


@pytest.mark.parametrize(("values", "needle"), [
    ({"GoalDist": 25.0}, r"'GoalDist' = 25.0 is outside \[0.5, 20\]"),  # dynamic_reconfigure would clamp it
    ({"rate": 0.0}, "'rate'"),
    ({"min_points": 2}, "'min_points'"),
    ({"min_points": 3.5}, "'min_points' must be an integer"),
    ({"use_map": 1}, "'use_map' must be true or false"),
    ({"GoalDist": 2.0, "min_goal_dist": 3.0}, r"'min_goal_dist' = 3 is outside \[0.1, GoalDist = 2\]"),
    ({"tf_timeout": -0.1}, "'tf_timeout'"),
    ({"goal_frame": 7}, "'goal_frame' must be a string"),
])
def test_a_bad_start_value_names_the_parameter(values: dict[str, Any], needle: str) -> None:
    with pytest.raises(ParameterError, match=needle):
        params.startup(getter(values), PoseFinderConfig)


def test_a_bad_reconfigure_request_keeps_the_old_values() -> None:
    applied: list[Params] = []
    callback = checked(lambda config: params.finder_params(config.get, PoseFinderConfig), applied.append)
    good = dict(PoseFinderConfig.defaults, GoalDist=2.5)
    assert callback(good, 0) == good
    assert applied[-1].GoalDist == 2.5
    # in the .cfg's ranges (dynamic_reconfigure lets it through) but above GoalDist
    assert callback(dict(good, min_goal_dist=3.0), 0) == good
    assert len(applied) == 1
