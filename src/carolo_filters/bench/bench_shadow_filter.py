#!/usr/bin/env python3
"""Runs the C++ benchmark bench_shadow_filter: the shadow filter on one scan of the robot's lidar.

The scan's size comes from the robot config (carolo_description/config/arlobot.yaml, lidar); the
figures record it as "beams".

Goal <= 0.2 ms.
"""
from __future__ import annotations

from carolo_testing.bench_util import run_cpp_bench

GOAL_MS = 0.2


def main() -> None:
    r = run_cpp_bench("carolo_filters", "bench_shadow_filter", "shadow_filter",
                      "ScanShadowsFilter on one robot lidar scan (min 10, max 170 deg, neighbors 20, window 1)",
                      GOAL_MS)
    print(f"{'benchmark':<16}{'mean ms':>10}{'median ms':>12}{'p95 ms':>10}{'goal ms':>10}")
    print(f"{'shadow_filter':<16}{r['mean_ms']:>10.4f}{r['median_ms']:>12.4f}{r['p95_ms']:>10.4f}{GOAL_MS:>10.2f}")


if __name__ == "__main__":
    main()
