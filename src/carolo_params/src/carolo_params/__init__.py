"""The workspace's one parameter policy for Python (docs/DEVELOPING.md, "Parameters").

An unset parameter takes its documented default; a set value of the wrong type or outside its range
raises `ParameterError` naming the parameter, the value and the allowed range. Nothing falls back to
a default after an error: at start-up the node stops (`carolo_params.ros.exit_on_error`), at run time
(dynamic_reconfigure) the bad value is rejected and the old one kept (`carolo_params.ros.checked`).

ROS-free: `get(name, default)` is any lookup (the nodes pass rospy's parameter server).
"""
from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Callable, Iterable
from typing import Any, TypeVar

Getter = Callable[[str, Any], Any]
Settings = TypeVar("Settings")


class ParameterError(ValueError):
    """A parameter whose value cannot be used; the message names it."""


def _range_text(low: float, high: float, strict_low: bool) -> str:
    if strict_low and high == math.inf:
        return f"> {low:g}"
    left = "(" if strict_low else "["
    return f"{left}{low:g}, {high:g}]"


def check_number(name: str, value: Any, low: float = -math.inf, high: float = math.inf, *,
                 strict_low: bool = False, integer: bool = False) -> float:
    """The value as a float (an int if `integer`), or ParameterError naming name, value and range."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        kind = "an integer" if integer else "a number"
        raise ParameterError(f"parameter '{name}' must be {kind}, got {value!r}")
    if integer and not float(value).is_integer():
        raise ParameterError(f"parameter '{name}' must be an integer, got {value!r}")
    number = float(value)
    allowed_inf = number == math.inf and high == math.inf
    if math.isnan(number) or (math.isinf(number) and not allowed_inf):
        allowed = _range_text(low, high, strict_low)
        raise ParameterError(f"parameter '{name}' = {value} must be finite (allowed: {allowed})")
    if number < low or number > high or (strict_low and number <= low):
        raise ParameterError(f"parameter '{name}' = {value} is outside {_range_text(low, high, strict_low)}")
    return int(number) if integer else number


def number(get: Getter, name: str, default: float, low: float = -math.inf, high: float = math.inf, *,
           strict_low: bool = False) -> float:
    return check_number(name, get(name, default), low, high, strict_low=strict_low)


def integer(get: Getter, name: str, default: int, low: float = -math.inf, high: float = math.inf) -> int:
    return int(check_number(name, get(name, default), low, high, integer=True))


def boolean(get: Getter, name: str, default: bool) -> bool:
    value = get(name, default)
    if not isinstance(value, bool):
        raise ParameterError(f"parameter '{name}' must be true or false, got {value!r}")
    return value


def string(get: Getter, name: str, default: str, choices: Iterable[str] | None = None) -> str:
    value = get(name, default)
    if not isinstance(value, str):
        raise ParameterError(f"parameter '{name}' must be a string, got {value!r}")
    allowed = list(choices) if choices is not None else None
    if allowed is not None and value not in allowed:
        raise ParameterError(f"parameter '{name}' = {value!r} is not one of {allowed}")
    return value


def number_list(get: Getter, name: str, default: list[float], length: int | None = None,
                low: float = -math.inf, high: float = math.inf) -> list[float]:
    value = get(name, default)
    if not isinstance(value, (list, tuple)):
        raise ParameterError(f"parameter '{name}' must be a list of numbers, got {value!r}")
    if length is not None and len(value) != length:
        raise ParameterError(f"parameter '{name}' must have {length} entries, got {len(value)}")
    return [check_number(f"{name}[{i}]", v, low, high) for i, v in enumerate(value)]


def reconfigure_values(get: Getter, cfg: Any) -> dict[str, Any]:
    """Every parameter of the generated dynamic_reconfigure module `cfg` read with its .cfg type,
    default and range (dynamic_reconfigure would clamp an out-of-range start value silently)."""
    values: dict[str, Any] = {}
    for name, kind in cfg.type.items():
        default, low, high = cfg.defaults[name], cfg.min[name], cfg.max[name]
        if kind == "int":
            values[name] = integer(get, name, default, low, high)
        elif kind == "double":
            values[name] = number(get, name, default, low, high)
        elif kind == "bool":
            values[name] = boolean(get, name, default)
        else:
            values[name] = string(get, name, default)
    return values


def limits(low: float = -math.inf, high: float = math.inf, *, strict_low: bool = False) -> dict[str, Any]:
    """Field metadata of a number setting of `read_settings`: its allowed range."""
    return {"limits": {"low": low, "high": high, "strict_low": strict_low}}


def _read_field(get: Getter, name: str, kind: Any, default: Any, metadata: Any) -> Any:
    if kind is str:
        return string(get, name, default)
    if kind is bool:
        return boolean(get, name, default)
    bounds = metadata.get("limits", {})
    if kind is int:
        return integer(get, name, default, bounds.get("low", -math.inf), bounds.get("high", math.inf))
    if kind is float:
        return number(get, name, default, **bounds)
    raise TypeError(f"setting '{name}': no reader for type {kind!r}")


def read_settings(get: Getter, cls: type[Settings]) -> Settings:
    """The dataclass `cls` of start-up settings, each field the parameter of its name with the
    field's default: a str, bool, int or float (a number's range from `limits` metadata). Read in
    declaration order, so the error names the first bad field."""
    kinds = typing.get_type_hints(cls)  # the annotations are strings under `from __future__ import annotations`
    return cls(**{f.name: _read_field(get, f.name, kinds[f.name], f.default, f.metadata)
                  for f in dataclasses.fields(cls)})
