"""Ground-truth evaluation: published lines against the true markings of the course.

Per frame, every valid published marking is sampled over its own domain (within the camera's
view), its points' distances to each true marking polyline (in base_footprint at the true pose)
give the lateral error and the label the line really belongs to. A frame with any line closer to
another marking than to its own counts as swapped.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

DISTANCE_BINS = (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0)


class MarkingTruth:
    """The course's three marking polylines in the world frame (dense, continuous)."""

    def __init__(self, track, spacing: float = 0.01) -> None:  # noqa: ANN001 - carolo_sim Track
        self.lines = {name: track.sample(spacing, off) for name, off in track.markings().items()}
        self.trees = {name: cKDTree(p) for name, p in self.lines.items()}

    def distances(self, T_world_base: np.ndarray, pts_base: np.ndarray) -> dict[str, np.ndarray]:
        """Distance of base_footprint points (N×2) to each true marking."""
        w = pts_base @ T_world_base[:2, :2].T + T_world_base[:2, 2]
        return {name: tree.query(w)[0] for name, tree in self.trees.items()}



@dataclass
class FrameEval:
    found: bool
    swapped: bool = False
    labels: dict[str, str] = field(default_factory=dict)             # published -> closest true
    errors: dict[str, np.ndarray] = field(default_factory=dict)      # published -> distances
    x: dict[str, np.ndarray] = field(default_factory=dict)           # sample positions ahead


def evaluate_frame(road: Any, truth: MarkingTruth, T_world_base: np.ndarray,
                   view: tuple[float, float] = (0.0, math.inf), step: float = 0.05) -> FrameEval:
    if not road.found:
        return FrameEval(False)
    ev = FrameEval(True)
    for name, line in road.markings().items():
        if not line.valid:
            continue
        x0, x1 = max(line.x_min, view[0]), min(line.x_max, view[1])
        if x1 <= x0:
            continue
        xs = np.arange(x0, x1 + 1e-9, step)
        pts = np.column_stack([xs, line.evaluate(xs)])
        d = truth.distances(T_world_base, pts)
        label = min(d, key=lambda n: float(np.median(d[n])))
        ev.labels[name] = label
        ev.errors[name] = d[name]
        ev.x[name] = xs
        if label != name:
            ev.swapped = True
    return ev


@dataclass
class Summary:
    frames: int
    found: int
    swapped: int
    detection_rate: float
    median_error: float
    p95_error: float
    per_line: dict[str, dict[str, float]]
    per_distance: list[dict[str, float]]

    def as_dict(self) -> dict:
        return dict(self.__dict__)


class Accumulator:
    def __init__(self) -> None:
        self.frames = self.found = self.swapped = 0
        self.err: dict[str, list[np.ndarray]] = {"left": [], "middle": [], "right": []}
        self.xs: dict[str, list[np.ndarray]] = {"left": [], "middle": [], "right": []}

    def add(self, ev: FrameEval) -> None:
        self.frames += 1
        self.found += int(ev.found)
        self.swapped += int(ev.swapped)
        for name, e in ev.errors.items():
            if ev.labels.get(name) == name:  # a swapped line's error says nothing about accuracy
                self.err[name].append(e)
                self.xs[name].append(ev.x[name])

    def summary(self) -> Summary:
        def cat(d: dict[str, list[np.ndarray]], keys: list[str]) -> np.ndarray:
            parts = [a for k in keys for a in d[k]]
            return np.concatenate(parts) if parts else np.zeros(0)

        names = ["left", "middle", "right"]
        e_all, x_all = cat(self.err, names), cat(self.xs, names)

        def stats(e: np.ndarray) -> tuple[float, float]:
            return (float(np.median(e)), float(np.percentile(e, 95))) if e.size else (math.nan, math.nan)

        per_line = {}
        for n in names:
            med, p95 = stats(cat(self.err, [n]))
            per_line[n] = {"median": med, "p95": p95, "samples": int(cat(self.err, [n]).size)}
        per_distance = []
        for lo, hi in zip(DISTANCE_BINS[:-1], DISTANCE_BINS[1:], strict=True):
            m = (x_all >= lo) & (x_all < hi)
            med, p95 = stats(e_all[m])
            per_distance.append({"x_from": lo, "x_to": hi, "median": med, "p95": p95, "samples": int(m.sum())})
        med, p95 = stats(e_all)
        return Summary(self.frames, self.found, self.swapped, self.found / max(self.frames, 1), med, p95,
                       per_line, per_distance)


def format_summary(s: Summary, title: str = "") -> str:
    lines = [title] if title else []
    lines.append(f"  frames {s.frames}, found {s.found} ({100 * s.detection_rate:.2f} %), "
                 f"swapped frames {s.swapped}")
    lines.append(f"  lateral error: median {100 * s.median_error:.2f} cm, p95 {100 * s.p95_error:.2f} cm")
    for n, v in s.per_line.items():
        lines.append(f"    {n:<7} median {100 * v['median']:.2f} cm  p95 {100 * v['p95']:.2f} cm  "
                     f"({v['samples']} samples)")
    lines.append("  by distance ahead:")
    for b in s.per_distance:
        lines.append(f"    x {b['x_from']:.1f}-{b['x_to']:.1f} m: median {100 * b['median']:.2f} cm  "
                     f"p95 {100 * b['p95']:.2f} cm  ({b['samples']})")
    return "\n".join(lines)
