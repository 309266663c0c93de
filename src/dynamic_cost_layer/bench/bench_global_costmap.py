#!/usr/bin/env python3
"""Runs the C++ benchmark bench_global_costmap: one update of the thesis' global costmap.

9 x 9 m at 0.05 m, rolling; dynamic cost layer + obstacle layer + inflation layer; each update gets
a full scan of the robot's lidar (from the robot config, carolo_description/config/arlobot.yaml; the
figures record its size as "scan_beams"), a 500-point road cloud and a dynamic cloud of 100 discs of
1 m radius.
Goal <= 2 ms per update (issue 4). The binary is built only together with carolo_costmap.
"""
from __future__ import annotations

from carolo_testing.bench_util import run_cpp_bench

GOAL_MS = 2.0
ITERATIONS = 500


def main() -> None:
    r = run_cpp_bench("dynamic_cost_layer", "bench_global_costmap", "global_costmap",
                      ("one global costmap update, 9 x 9 m at 0.05 m, rolling, dynamic + obstacle + inflation "
                       "layers; robot lidar scan, 500-point road cloud and 100 discs of 1 m radius each update; "
                       "total = buffering + updateMap"),
                      GOAL_MS, args=[str(ITERATIONS)], median_ms=lambda f: f["total_ms"]["median"])
    t = r["total_ms"]
    print(f"{'benchmark':<16}{'median ms':>10}{'p95 ms':>9}{'max ms':>9}{'mean ms':>9}{'goal ms':>9}")
    print(f"{'global_costmap':<16}{t['median']:>10.3f}{t['p95']:>9.3f}{t['max']:>9.3f}{t['mean']:>9.3f}"
          f"{GOAL_MS:>9.1f}")


if __name__ == "__main__":
    main()
