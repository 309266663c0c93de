#!/usr/bin/env python3
"""Runs the C++ benchmark bench_dynamic_layer: 100 discs of 1 m radius into a 9 x 9 m grid.

Goal <= 1.0 ms.
"""
from __future__ import annotations

from carolo_testing.bench_util import run_cpp_bench

GOAL_MS = 1.0


def main() -> None:
    r = run_cpp_bench("dynamic_cost_layer", "bench_dynamic_layer", "dynamic_layer",
                      "100 discs of 1 m radius (0.05 m cells) into a 9 x 9 m grid, checks included", GOAL_MS)
    print(f"{'benchmark':<16}{'mean ms':>10}{'median ms':>12}{'p95 ms':>10}{'goal ms':>10}")
    print(f"{'dynamic_layer':<16}{r['mean_ms']:>10.4f}{r['median_ms']:>12.4f}{r['p95_ms']:>10.4f}{GOAL_MS:>10.2f}")


if __name__ == "__main__":
    main()
