#!/usr/bin/env python3
"""Cost of the PoseFinder per road message (fits + goal) on synthetic roads with the detection's
point density: a straight, the 2 m hairpin and the 5 m curve, 1 cm noise."""
from __future__ import annotations

import time

import numpy as np
from carolo_testing.bench_util import machine, write_result
from posefinder.core import LineInput, Params, PoseFinder, RoadInput
from posefinder.geometry import Pose2D

W = 0.9
REPEATS = 2000


def road(k: float, rng: np.random.Generator) -> RoadInput:
    s = np.arange(0.3, 2.6, 0.05)
    lines = {}
    for name, off in (("lineLeft", W), ("lineMiddle", 0.0), ("lineRight", -W), ("laneRight", -W / 2)):
        if k == 0.0:
            pts = np.column_stack([s, np.full_like(s, off + W / 2)])
        else:
            r = 1.0 / k
            pts = np.column_stack([(r - off) * np.sin(s * k), r - (r - off) * np.cos(s * k) - r + r + W / 2])
        lines[name] = LineInput(True, pts + rng.normal(0, 0.01, pts.shape))
    return RoadInput(True, lines, W, W)


def main() -> None:
    rng = np.random.default_rng(0)
    finder = PoseFinder(Params())
    robot = Pose2D(0.0, 0.0, 0.0)
    figures, table = {}, []
    for name, k in (("straight", 0.0), ("hairpin_r2", 0.5), ("curve_r5", 0.2)):
        roads = [road(k, rng) for _ in range(50)]
        t0 = time.perf_counter()
        for i in range(REPEATS):
            finder.update_road(roads[i % 50], robot, float(i))
            finder.goal(robot, float(i))
        us = (time.perf_counter() - t0) / REPEATS * 1e6
        figures[name] = {"us_per_road_message": round(us, 1), "method": finder.prediction.method}
        table.append((name, f"{us:7.1f} µs per road message ({finder.prediction.method})"))
    share = max(v["us_per_road_message"] for v in figures.values()) * 30 / 1e6
    table.append(("CPU share at 30 Hz", f"{share:.2%} of one core"))
    write_result("posefinder", {"figures": figures, "cpu_share_at_30hz": round(share, 5), "repeats": REPEATS,
                                "machine": machine()}, table)


if __name__ == "__main__":
    main()
