"""Counts laps on the ground truth and the rate of every sensor topic in sim time."""
from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field

from carolo_course.track import Track


@dataclass
class TopicStats:
    count: int = 0
    first: float = math.nan
    last: float = math.nan

    def add(self, t: float) -> None:
        if self.count == 0:
            self.first = t
        self.last = t
        self.count += 1

    @property
    def rate(self) -> float:
        span = self.last - self.first
        return (self.count - 1) / span if self.count > 1 and span > 0 else 0.0


@dataclass
class LapProgress:
    """Arc-length progress along a closed course from successive ground-truth positions."""

    track: Track
    s_prev: float | None = None
    progress: float = 0.0
    distance: float = 0.0
    xy_prev: tuple[float, float] | None = None
    lap_times: list[float] = field(default_factory=list)
    lap_start: float | None = None

    def update(self, t: float, x: float, y: float) -> None:
        s, _ = self.track.project(x, y)
        s = float(s[0])
        if self.s_prev is not None:
            ds = s - self.s_prev
            if self.track.closed:
                ds = math.remainder(ds, self.track.length)
            if abs(ds) < 1.0:  # a projection jump between far segments is not motion
                self.progress += ds
        else:
            self.lap_start = t
        if self.xy_prev is not None:
            self.distance += math.hypot(x - self.xy_prev[0], y - self.xy_prev[1])
        self.s_prev, self.xy_prev = s, (x, y)
        if self.progress >= (len(self.lap_times) + 1) * self.track.length:
            self.lap_times.append(t - (self.lap_start or 0.0) - sum(self.lap_times))

    @property
    def laps(self) -> int:
        return len(self.lap_times)


class Monitor:
    def __init__(self, track: Track) -> None:
        self.lap = LapProgress(track)
        self.topics: dict[str, TopicStats] = {}
        self.lock = threading.Lock()
        self.wall_start: float | None = None
        self.sim_start: float | None = None
        self.sim_now = 0.0

    def on_topic(self, name: str, t: float) -> None:
        with self.lock:
            self.topics.setdefault(name, TopicStats()).add(t)
            if self.wall_start is None:
                self.wall_start, self.sim_start = time.monotonic(), t
            self.sim_now = max(self.sim_now, t)

    def real_time_factor(self) -> float:
        if self.wall_start is None or self.sim_start is None:
            return 0.0
        return (self.sim_now - self.sim_start) / max(time.monotonic() - self.wall_start, 1e-9)
