#!/usr/bin/env python3
"""Times markfreespace's per-scan work (a scan of the robot config's lidar + curved road -> the three
outputs' points)."""
from __future__ import annotations

import json
import os
import time

import numpy as np
from carolo_course.config import load_robot_config
from carolo_testing.bench_util import cpu_model, workspace_root

from markfreespace import core


def main() -> None:
    lines = [core.Line((offset, 0.0, 0.1), 0.0, 2.5, True) for offset in (1.35, 0.45, -0.45)]
    road = core.Road(True, *lines, 0.9, 0.9)
    robot = load_robot_config(workspace_root() / "src" / "carolo_description" / "config" / "arlobot.yaml")
    lidar_cfg = robot.lidar
    increment = (lidar_cfg.angle_max - lidar_cfg.angle_min) / (lidar_cfg.samples - 1)
    rng = np.random.default_rng(0)
    ranges = rng.uniform(0.3, 4.5, lidar_cfg.samples)
    ranges[rng.random(lidar_cfg.samples) < 0.05] = np.nan
    matrix = np.eye(4)
    matrix[0, 3] = robot.geometry.lidar_x
    params = core.Params(InflPointDistance=0.25)
    times = []
    for _ in range(500):
        start = time.perf_counter()
        lidar, _ = core.scan_points(ranges, lidar_cfg.angle_min, increment, lidar_cfg.range_min,
                                    lidar_cfg.range_max)
        lidar_xyz = core.transform_points(lidar, matrix)
        core.marking_points(road, params.sample_step)
        core.slam_road_points(road, params.sample_step)
        core.dynamic_discs(road, lidar_xyz[:, :2], params)
        times.append(time.perf_counter() - start)
    ms = np.array(times) * 1000.0
    result = {
        "benchmark": "markfreespace",
        "what": f"core work per scan: {lidar_cfg.samples} beams, curved road, InflPointDistance 0.25",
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
