#!/usr/bin/env python3
"""Runs the C++ benchmark bench_global_costmap: one update of the thesis' global costmap.

9 x 9 m at 0.05 m, rolling; dynamic cost layer + obstacle layer + inflation layer; each update gets
a full 683-beam scan, a 500-point road cloud and a dynamic cloud of 100 discs of 1 m radius.
Goal <= 2 ms per update (issue 4).
"""
from __future__ import annotations

import json
import os
import subprocess

from carolo_bringup.bench_util import cpu_model, workspace_root
from catkin.find_in_workspaces import find_in_workspaces

GOAL_MS = 2.0
ITERATIONS = 500


def main() -> None:
    found = find_in_workspaces(["libexec"], project="dynamic_cost_layer", path="bench_global_costmap",
                               first_match_only=True)
    if not found:
        raise SystemExit("bench_global_costmap not built: build dynamic_cost_layer with carolo_costmap first")
    load_before = os.getloadavg()[0]
    run = subprocess.run([found[0], str(ITERATIONS)], capture_output=True, text=True, check=True)
    figures = json.loads(run.stdout)
    result = {
        "benchmark": "global_costmap",
        "what": ("one global costmap update, 9 x 9 m at 0.05 m, rolling, dynamic + obstacle + inflation "
                 "layers; 683-beam scan, 500-point road cloud and 100 discs of 1 m radius each update; "
                 "total = buffering + updateMap"),
        "goal_ms": GOAL_MS,
        "meets_goal": figures["total_ms"]["median"] <= GOAL_MS,
        **figures,
        "machine": {"nproc": os.cpu_count(), "cpu": cpu_model(), "loadavg_1min": load_before},
    }
    t = figures["total_ms"]
    print(f"{'benchmark':<16}{'median ms':>10}{'p95 ms':>9}{'max ms':>9}{'mean ms':>9}{'goal ms':>9}")
    print(f"{'global_costmap':<16}{t['median']:>10.3f}{t['p95']:>9.3f}{t['max']:>9.3f}{t['mean']:>9.3f}"
          f"{GOAL_MS:>9.1f}")
    out = workspace_root() / "bench-results" / "global_costmap.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
