#!/usr/bin/env python3
"""Runs the C++ benchmark bench_road_slalom: the global planner on the road-slalom map.

The map (include/carolo_global_planner/road_slalom.h, shared with test/test_road_slalom.cpp): 9 x 9 m /
0.05 m, curved two-lane road, lethal borders, the deployed inflation, obstacles on alternating lanes;
neutral_cost 50, cost_factor 3, quadratic, smoothed path. Process CPU time per plan, min / median / max
over the batches. Goals (issue #20): A* <= 0.10 ms to the 4 m lane goal and <= 0.36 ms corner to corner
(global_planner's A* figures on such a map), Dijkstra < 0.5 ms to the lane goal (corner to corner: no goal).
Writes bench-results/planners_road_slalom.json.
"""

from __future__ import annotations

import json
import os
import subprocess

from carolo_testing.bench_util import find_bench_binary, machine, write_result

BENCHMARK = "planners_road_slalom"
# global_planner (A*; its default Dijkstra finds no path on this kind of map) in the comparison.
GLOBAL_PLANNER_MS = {"road_slalom_lane_astar": 0.10, "road_slalom_corner_astar": 0.36}


def _goal(case: dict) -> str:
    return "no goal" if case["goal_ms"] is None else f"goal {case['goal_ms']:.2f}"


def main() -> None:
    binary = find_bench_binary("carolo_global_planner", "bench_road_slalom")
    load_before = os.getloadavg()[0]
    run = subprocess.run([binary], capture_output=True, text=True, check=True)
    cases = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    for c in cases:
        c["meets_goal"] = None if c["goal_ms"] is None else c["median_ms"] <= c["goal_ms"]
        if c["case"] in GLOBAL_PLANNER_MS:
            c["global_planner_ms"] = GLOBAL_PLANNER_MS[c["case"]]
    result = {
        "benchmark": BENCHMARK,
        "what": "GridPlanner::plan on the road-slalom map (CPU time per plan, min/median/max over batches)",
        "meets_goal": all(c["meets_goal"] for c in cases if c["meets_goal"] is not None),
        # "road_slalom": the cases by name, for bench_planners' table
        "road_slalom": {c["case"].removeprefix("road_slalom_"): c for c in cases},
        "machine": {**machine(), "loadavg_1min": load_before},
    }
    table = [
        (
            c["case"],
            f"{c['min_ms']:.4f} / {c['median_ms']:.4f} / {c['max_ms']:.4f} ms ({_goal(c)}), "
            f"expanded {c['expanded']}, cost {c['cost']:.1f}",
        )
        for c in cases
    ]
    write_result(BENCHMARK, result, table)


if __name__ == "__main__":
    main()
