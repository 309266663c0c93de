"""Validation of YAML data against JSON Schemas (jsonschema), with errors that name file and field.

Every YAML contract of the workspace (tracks, scenarios with obstacles and faults, robot configs,
the simulator's camera scene) is a schema here or next to its loader; loaders call `validate` and
then read the data without further type checks. Numbers must be finite and are never booleans.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml
from jsonschema import Draft202012Validator, ValidationError, validators
from jsonschema.exceptions import best_match

Schema = dict[str, Any]


def _is_finite_number(_checker: object, value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


# YAML reads `.inf` and `.nan` as floats: "number" means a finite one here
Validator = validators.extend(
    Draft202012Validator,
    type_checker=Draft202012Validator.TYPE_CHECKER.redefine("number", _is_finite_number))

TYPE_NAMES = {"number": "a finite number", "integer": "an integer", "object": "a mapping", "array": "a list",
              "string": "a string", "boolean": "true or false"}


class SchemaError(ValueError):
    """Data does not match its schema; the message names the source (file) and the field."""


def field_path(parts: list[str | int]) -> str:
    """`obstacles[2].lane` for the parts ['obstacles', 2, 'lane']."""
    out = ""
    for part in parts:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


def _choices(values: list[Any]) -> str:
    quoted = [repr(v) for v in values]
    return " or ".join(quoted) if len(quoted) <= 2 else ", ".join(quoted[:-1]) + f" or {quoted[-1]}"


def _problem(e: ValidationError) -> tuple[list[str | int], str]:
    """The field an error is about and what is wrong with it, in words."""
    path, kind, value, limit = list(e.absolute_path), e.validator, e.instance, e.validator_value
    if kind == "additionalProperties":
        known = sorted(e.schema.get("properties", {}))
        extra = sorted(set(value) - set(known))[0]
        return path + [extra], f"unknown field (known: {', '.join(known)})"
    if kind == "required":
        return path + [next(r for r in limit if r not in value)], "missing"
    if kind == "type":
        names = " or ".join(TYPE_NAMES.get(t, t) for t in ([limit] if isinstance(limit, str) else limit))
        return path, f"expected {names}, got {value!r}"
    if kind in ("enum", "const"):
        return path, f"must be {_choices(limit if kind == 'enum' else [limit])}, got {value!r}"
    messages = {"exclusiveMinimum": f"must be > {limit}", "minimum": f"must be >= {limit}",
                "exclusiveMaximum": f"must be < {limit}", "maximum": f"must be <= {limit}",
                "not": "must not be", "minItems": f"expected at least {limit} items",
                "maxItems": f"expected at most {limit} items", "minProperties": "expected exactly one field",
                "maxProperties": "expected exactly one field"}
    return path, f"{messages.get(kind, e.message)}, got {value!r}"


def validate(data: Any, schema: Schema, source: str, error: type[ValueError] = SchemaError) -> None:
    """Raises `error` naming source and field if data does not match the schema."""
    worst = best_match(Validator(schema).iter_errors(data))
    if worst is None:
        return
    path, what = _problem(worst)
    where = f"field '{field_path(path)}'" if path else "top level"
    description = worst.schema.get("description") if worst.validator in ("minItems", "maxItems") else None
    raise error(f"{source}: {where}: {what}" + (f" ({description})" if description else ""))


def defaults(schema: Schema) -> dict[str, Any]:
    """The `default` of each property of an object schema (the one place the defaults are written)."""
    return {k: p["default"] for k, p in schema.get("properties", {}).items() if "default" in p}


def with_defaults(data: Mapping[str, Any] | None, schema: Schema) -> dict[str, Any]:
    return {**defaults(schema), **(data or {})}


def read_yaml(path: Path, error: type[ValueError] = SchemaError) -> Any:
    """The YAML document of a file; `error` names the file if it is missing or malformed."""
    try:
        return yaml.safe_load(path.read_text())
    except FileNotFoundError as e:
        raise error(f"{path}: file not found") from e
    except yaml.YAMLError as e:
        raise error(f"{path}: malformed YAML: {e}") from e
