#!/usr/bin/env python3
"""Runs the C++ benchmark bench_shadow_filter: the shadow filter on one 683-beam scan.

Goal <= 0.2 ms.
"""
from __future__ import annotations

import json
import os
import subprocess

from carolo_bringup.bench_util import cpu_model, workspace_root
from catkin.find_in_workspaces import find_in_workspaces

GOAL_MS = 0.2


def main() -> None:
    found = find_in_workspaces(["libexec"], project="carolo_filters", path="bench_shadow_filter",
                               first_match_only=True)
    if not found:
        raise SystemExit("bench_shadow_filter not built: build carolo_filters first")
    figures = json.loads(subprocess.run([found[0]], capture_output=True, text=True, check=True).stdout)
    result = {
        "benchmark": "shadow_filter",
        "what": (
            "ScanShadowsFilter on one 683-beam scan (min 10, max 170 deg, neighbors 20, window 1)"
        ),
        "goal_ms": GOAL_MS,
        "meets_goal": figures["median_ms"] <= GOAL_MS,  # the median resists load from other processes
        **figures,
        "machine": {"nproc": os.cpu_count(), "cpu": cpu_model()},
    }
    print(f"{'benchmark':<16}{'mean ms':>10}{'median ms':>12}{'p95 ms':>10}{'goal ms':>10}")
    print(f"{'shadow_filter':<16}{figures['mean_ms']:>10.4f}{figures['median_ms']:>12.4f}{figures['p95_ms']:>10.4f}"
          f"{GOAL_MS:>10.2f}")
    out = workspace_root() / "bench-results" / "shadow_filter.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
