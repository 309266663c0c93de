"""markfreespace's parameters through the workspace policy (carolo_params), without ROS.

The node reads everything once at start-up (`startup`); a bad value raises ParameterError and the
node stops. A dynamic_reconfigure request goes through the same checks (`reconfigure`): the .cfg's
types and ranges (from the generated Config module, the one source of them) plus the constraint
between parameters the .cfg cannot express (MinCost <= MaxCost).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import carolo_params
from carolo_params import Getter, ParameterError
from markfreespace import core


@dataclass(frozen=True)
class NodeSettings:
    """Read once at start-up (not in the .cfg)."""

    robot_frame: str = "base_footprint"
    fixed_frame: str = "odom"
    max_road_age: float = field(default=0.5, metadata=carolo_params.limits(0.0, 10.0))  # s
    transform_timeout: float = field(default=0.1, metadata=carolo_params.limits(0.0, 2.0))  # s
    sample_step: float = field(default=0.05, metadata=carolo_params.limits(0.005, 1.0))  # m


def read_settings(get: Getter) -> NodeSettings:
    return carolo_params.read_settings(get, NodeSettings)


def check_cost_order(params: core.Params) -> core.Params:
    """The dynamic cost layer drops discs whose cost grows outwards: MinCost must not exceed MaxCost."""
    if params.MinCost > params.MaxCost:
        raise ParameterError(f"parameter 'MinCost' = {params.MinCost:g} is outside [0, MaxCost = "
                             f"{params.MaxCost:g}]")
    return params


def cost_params(get: Getter, cfg: Any, sample_step: float) -> core.Params:
    """The algorithm's parameters from the .cfg parameters (start-up or a reconfigure request)."""
    values = {name: float(value) for name, value in carolo_params.reconfigure_values(get, cfg).items()}
    return check_cost_order(core.Params(**values, sample_step=sample_step))


def startup(get: Getter, cfg: Any) -> tuple[NodeSettings, core.Params]:
    """All of the node's parameters, or ParameterError naming the first bad one."""
    settings = read_settings(get)
    return settings, cost_params(get, cfg, settings.sample_step)
