"""Writes a node's current parameters into a deployed parameter YAML, in place.

Only the values change: the file's comments, order, layout and the keys it leaves unset stay (a key
the file does not set, e.g. a TEB max_vel_x the robot's drive fills, is reported, and added at the end
of the section only when asked). The file is edited line by line, not re-dumped; a value spanning
several lines (a block list or mapping) is reported and left as it is.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

import yaml

_KEY = re.compile(r"^(?P<indent>[ ]*)(?P<key>[A-Za-z_][A-Za-z0-9_/.-]*)[ ]*:(?P<rest>.*)$")


class ConfigError(Exception):
    """The file or the section cannot be updated as asked."""


@dataclass
class Result:
    text: str
    changed: list[tuple[str, Any, Any]] = field(default_factory=list)  # (key, old, new)
    not_in_file: list[str] = field(default_factory=list)  # on the server, unset in the file
    added: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # changed, but a multi-line value


def format_value(value: Any) -> str:
    """A value as rosparam (PyYAML, YAML 1.1) reads it back with its type."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        text = repr(value)
        if "e" in text:  # YAML 1.1 floats need a dot and a signed exponent: 1.0e-05
            mantissa, exponent = text.split("e")
            if "." not in mantissa:
                mantissa += ".0"
            if exponent[0] not in "+-":
                exponent = "+" + exponent
            text = f"{mantissa}e{exponent}"
        return text
    return yaml.safe_dump(value, default_flow_style=True, width=1 << 20).strip().removesuffix("...").strip()


def same_value(a: Any, b: Any) -> bool:
    """Equal as parameters: 50 and 50.0 are, true and 1 are not."""
    if isinstance(a, bool) or isinstance(b, bool):
        return isinstance(a, bool) and isinstance(b, bool) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        return a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same_value(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b, strict=True))
    return a == b


def _split_comment(rest: str) -> tuple[str, str]:
    """' 0.9  # why' -> ('0.9', '  # why'): the first # outside quotes that follows a blank."""
    quote = None
    for i, ch in enumerate(rest):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "'\"":
            quote = ch
        elif ch == "#" and (i == 0 or rest[i - 1] in " \t"):
            value = rest[:i].rstrip()
            return value.strip(), rest[len(value) :]
    return rest.strip(), ""


def _section_lines(lines: list[str], section: str | None) -> tuple[int, int, int]:
    """(first, end, indent): the lines of section's mapping (None: the whole file) and its keys' indent."""
    if section is None:
        first, end = 0, len(lines)
    else:
        first = None
        for i, line in enumerate(lines):
            m = _KEY.match(line)
            if m and not m["indent"] and m["key"] == section and not _split_comment(m["rest"])[0]:
                first = i + 1
                break
        if first is None:
            raise ConfigError(f"no block section '{section}:' at the top level")
        end = first
        while end < len(lines):
            line = lines[end]
            if line.strip() and not line.startswith((" ", "\t", "#")):
                break
            end += 1
    indent = None
    for line in lines[first:end]:
        m = _KEY.match(line)
        if m and not line.lstrip().startswith("#"):
            indent = len(m["indent"])
            break
    if indent is None:
        raise ConfigError(f"section '{section}' has no keys")
    return first, end, indent


def update_section(text: str, section: str | None, values: dict[str, Any], add_new: bool = False) -> Result:
    """text with section's keys (None: the top level) set to values, keeping everything else."""
    data = yaml.safe_load(text) or {}
    current = data if section is None else data.get(section)
    if not isinstance(current, dict):
        raise ConfigError(f"'{section}' is not a mapping in the file")
    lines = text.splitlines(keepends=True)
    first, end, indent = _section_lines(lines, section)
    result = Result(text)
    seen = set()
    for i in range(first, end):
        m = _KEY.match(lines[i].rstrip("\n"))
        if not m or len(m["indent"]) != indent:
            continue
        key = m["key"]
        seen.add(key)
        if key not in values or key not in current or same_value(current[key], values[key]):
            continue
        value_text, comment = _split_comment(m["rest"])
        if not value_text:  # a block value on the following lines
            result.skipped.append(key)
            continue
        newline = "\n" if lines[i].endswith("\n") else ""
        new_text = format_value(values[key])
        if comment:  # the comment stays in its column where the new value leaves room
            gap = len(comment) - len(comment.lstrip())
            pad = max(gap + len(value_text) - len(new_text), min(gap, 2))
            comment = " " * pad + comment.lstrip()
        lines[i] = f"{m['indent']}{key}: {new_text}{comment}{newline}"
        result.changed.append((key, current[key], values[key]))
    result.not_in_file = sorted(k for k in values if k not in seen)
    if add_new and result.not_in_file:
        at = end
        while at > first and not lines[at - 1].strip():  # before the blank lines ending the section
            at -= 1
        if at > 0 and not lines[at - 1].endswith("\n"):
            lines[at - 1] += "\n"
        new = [f"{' ' * indent}{k}: {format_value(values[k])}\n" for k in result.not_in_file]
        lines[at:at] = new
        result.added = list(result.not_in_file)
    result.text = "".join(lines)
    check = yaml.safe_load(result.text) or {}
    check = check if section is None else check.get(section, {})
    for key, _, new in result.changed:
        if not same_value(check.get(key), new):
            raise ConfigError(f"internal error: '{key}' does not read back as {new!r}")
    return result
