"""Scheduled sensor outages of a scenario (`faults:`), in sim time."""
from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

# camera: black frames at the full rate (a covered lens); the others: no messages at all
SENSORS = ("camera", "lidar", "imu", "encoder")

# one item of a scenario's `faults:` list
FAULT_SCHEMA: dict[str, Any] = {
    "type": "object", "additionalProperties": False, "required": ["sensor", "start"],
    "properties": {
        "sensor": {"enum": list(SENSORS)},
        "start": {"type": "number", "description": "s of sim time"},
        "duration": {"type": "number", "exclusiveMinimum": 0, "description": "s; without it: for good"},
    },
}


@dataclass(frozen=True)
class Fault:
    sensor: str
    start: float             # s of sim time
    duration: float = math.inf

    def active(self, t: float) -> bool:
        return self.start <= t < self.start + self.duration


class FaultSchedule:
    """The faults of one sensor."""

    def __init__(self, faults: Iterable[Fault], sensor: str) -> None:
        if sensor not in SENSORS:
            raise ValueError(f"unknown sensor {sensor!r} (known: {', '.join(SENSORS)})")
        self.faults = [f for f in faults if f.sensor == sensor]

    def active(self, t: float) -> bool:
        return any(f.active(t) for f in self.faults)
