"""The PoseFinder's parameters through the workspace policy (carolo_params), without ROS.

The node reads everything once at start-up (`startup`); a bad value raises ParameterError and the
node stops. A dynamic_reconfigure request goes through the same checks (`finder_params`): the .cfg's
types and ranges (from the generated Config module, the one source of them) plus the constraint
between parameters the .cfg cannot express (min_goal_dist <= GoalDist).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import carolo_params
from carolo_params import Getter, ParameterError
from posefinder.core import Params


@dataclass(frozen=True)
class NodeSettings:
    """Read once at start-up (not in the .cfg)."""

    goal_frame: str = "odom"
    base_frame: str = "base_footprint"
    map_frame: str = "map"
    # s to wait for odom -> base_footprint at a road's stamp
    tf_timeout: float = field(default=0.1, metadata=carolo_params.limits(0.0, 10.0))
    action: str = "move_base"


def read_settings(get: Getter) -> NodeSettings:
    return carolo_params.read_settings(get, NodeSettings)


def check_goal_distances(params: Params) -> Params:
    """The goal is never nearer than min_goal_dist and normally GoalDist ahead: a minimum above the
    nominal distance would silently be capped by the core."""
    if params.min_goal_dist > params.GoalDist:
        raise ParameterError(f"parameter 'min_goal_dist' = {params.min_goal_dist:g} is outside "
                             f"[0.1, GoalDist = {params.GoalDist:g}]")
    return params


def finder_params(get: Getter, cfg: Any) -> Params:
    """The core's parameters from the .cfg parameters (start-up or a reconfigure request)."""
    return check_goal_distances(Params(**carolo_params.reconfigure_values(get, cfg)))


def startup(get: Getter, cfg: Any) -> tuple[NodeSettings, Params]:
    """All of the node's parameters, or ParameterError naming the first bad one."""
    return read_settings(get), finder_params(get, cfg)
