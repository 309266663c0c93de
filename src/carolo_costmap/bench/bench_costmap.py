#!/usr/bin/env python3
"""Runs the C++ benchmark bench_costmap_update: one update of the 9 x 9 m, 0.05 m rolling master grid.

Obstacle + inflation layers, fed through the observation buffers (tf2 transforms included) by a
full scan of the robot's lidar (from the robot config, carolo_description/config/arlobot.yaml; the
figures record its size as "scan_beams") and a 500-point road cloud; the robot moves between updates.
Two inflation radii: the thesis' 0.05 m and costmap_2d's default 0.55 m. Goal <= 2 ms per update.
"""
from __future__ import annotations

import sys

from carolo_testing.bench_util import run_cpp_bench

GOAL_MS = 2.0
ITERATIONS = 500


def main() -> None:
    result = run_cpp_bench("carolo_costmap", "bench_costmap_update", "costmap",
                           ("one LayeredCostmap update, 9 x 9 m at 0.05 m, rolling, obstacle + inflation layers, "
                            "robot lidar scan + 500-point road cloud buffered (tf2) each update; "
                            "total = buffering + updateMap (wall time); total_cpu = the same in thread CPU time"),
                           GOAL_MS, args=[str(ITERATIONS)], median_ms=lambda c: c["total_ms"]["median"],
                           configurations=True)
    machine = result["machine"]
    print(f"{'configuration':<40}{'total med':>10}{'p95':>9}{'max':>9}{'cpu med':>9}{'cpu p95':>9}"
          f"{'update med':>12}{'buffer med':>12}{'goal':>7}")
    for c in result["configs"]:
        t, u, b, cpu = c["total_ms"], c["update_ms"], c["buffer_ms"], c["total_cpu_ms"]
        print(f"{c['config']:<40}{t['median']:>10.3f}{t['p95']:>9.3f}{t['max']:>9.3f}{cpu['median']:>9.3f}"
              f"{cpu['p95']:>9.3f}{u['median']:>12.3f}{b['median']:>12.3f}{GOAL_MS:>7.1f}")
    print(f"(ms wall time, cpu = this thread's CPU time; {ITERATIONS} updates each; "
          f"1-min load average {machine['loadavg_1min']:.2f} on {machine['nproc']} cores)")
    if not result["meets_goal"]:
        print(f"median update above the {GOAL_MS} ms goal", file=sys.stderr)


if __name__ == "__main__":
    main()
