"""The thesis's RoadRecordEvaluation: found roads over attempts, reported over time."""
from __future__ import annotations

from dataclasses import dataclass


@dataclass
class RecordRow:
    time: float
    found: int
    attempts: int

    @property
    def rate(self) -> float:
        return self.found / self.attempts if self.attempts else 0.0


class RecordEvaluation:
    """Counts frames; `update` returns a row every `period` seconds of (message) time."""

    def __init__(self, period: float = 10.0) -> None:
        if period <= 0:
            raise ValueError(f"record evaluation period must be > 0 s, got {period}")
        self.period = period
        self.found = self.attempts = 0
        self.start: float | None = None
        self.next_report = 0.0

    def update(self, t: float, found: bool) -> RecordRow | None:
        if self.start is None:
            self.start, self.next_report = t, t + self.period
        self.attempts += 1
        self.found += int(found)
        if t >= self.next_report:
            self.next_report += self.period * max(1, int((t - self.next_report) // self.period) + 1)
            return self.row(t)
        return None

    def row(self, t: float) -> RecordRow:
        return RecordRow(t - self.start if self.start is not None else 0.0, self.found, self.attempts)
