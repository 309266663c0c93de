#!/usr/bin/env python3
"""Times markfreespace's per-scan work (683-beam scan + curved road -> the three outputs' points)."""
from __future__ import annotations

import json
import os
import time

import numpy as np
from carolo_testing.bench_util import cpu_model, workspace_root

from markfreespace import core


def main() -> None:
    lines = [core.Line((offset, 0.0, 0.1), 0.0, 2.5, True) for offset in (1.35, 0.45, -0.45)]
    road = core.Road(True, *lines, 0.9, 0.9)
    rng = np.random.default_rng(0)
    ranges = rng.uniform(0.3, 4.5, 683)
    ranges[rng.random(683) < 0.05] = np.nan
    matrix = np.eye(4)
    matrix[0, 3] = 0.175
    params = core.Params(InflPointDistance=0.25)
    times = []
    for _ in range(500):
        start = time.perf_counter()
        lidar, _ = core.scan_points(ranges, -2.0944, 2 * 2.0944 / 682, 0.09, 4.0)
        lidar_xyz = core.transform_points(lidar, matrix)
        core.marking_points(road, params.sample_step)
        core.slam_road_points(road, params.sample_step)
        core.dynamic_discs(road, lidar_xyz[:, :2], params)
        times.append(time.perf_counter() - start)
    ms = np.array(times) * 1000.0
    result = {
        "benchmark": "markfreespace",
        "what": "core work per scan: 683 beams, curved road, InflPointDistance 0.25",
        "mean_ms": round(float(ms.mean()), 4),
        "median_ms": round(float(np.median(ms)), 4),
        "p95_ms": round(float(np.percentile(ms, 95)), 4),
        "machine": {"nproc": os.cpu_count(), "cpu": cpu_model()},
    }
    print(f"{'benchmark':<16}{'mean ms':>10}{'median ms':>12}{'p95 ms':>10}")
    print(f"{'markfreespace':<16}{result['mean_ms']:>10.3f}{result['median_ms']:>12.3f}{result['p95_ms']:>10.3f}")
    out = workspace_root() / "bench-results" / "markfreespace.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
