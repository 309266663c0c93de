"""Fixed-rate events on the simulation clock (sensor rates that do not divide the physics step)."""
from __future__ import annotations


class RateSchedule:
    """Due at t = 0, 1/rate, 2/rate, ... (checked once per physics step; never bunches up)."""

    def __init__(self, rate: float, start: float = 0.0) -> None:
        self.period = 1.0 / rate if rate > 0 else float("inf")
        self.next = start

    def due(self, t: float) -> bool:
        if t + 1e-9 < self.next:
            return False
        self.next += self.period
        if self.next <= t:
            self.next = t + self.period
        return True
