#!/usr/bin/env python3
"""Benchmark of the planner cores: global A* vs Dijkstra on the 9 x 9 m / 0.05 m window and the TEB
local planner's control cycle in closed loop. Runs the C++ planner_benchmark binary
(bench/planner_benchmark.cpp), which reads the planners' and the navigator's rates from the deployed
carolo_bringup/config/navigation.yaml (another file: `bench_planners.py [repeats] [--config FILE]`),
prints a table and writes bench-results/planners.json (workspace root) with the figures and the machine.

Targets (issue 6): global plan median <= 5 ms (A*); local cycle median <= 10 ms, p95 <= 20 ms.
"""
from __future__ import annotations

import json
import os
import platform
import subprocess
import sys

from carolo_testing.bench_util import cpu_model, find_bench_binary, workspace_root


def main() -> int:
    args = sys.argv[1:]
    repeats = int(args[0]) if args and not args[0].startswith("--") else 200
    config = args[args.index("--config") + 1] if "--config" in args else None
    binary = find_bench_binary("carolo_navigation", "planner_benchmark")
    command = [binary, str(repeats)] + (["--config", config] if config else [])
    proc = subprocess.run(command, capture_output=True, text=True, timeout=900, check=False)
    if proc.returncode != 0:
        # e.g. a bad value in the configuration: the benchmark names it on stderr
        raise SystemExit(f"planner_benchmark failed ({proc.returncode}): {proc.stderr.strip()}")
    figures = json.loads(proc.stdout)
    print(f"{'case':28s} {'median ms':>10s} {'p95 ms':>10s}  notes")
    for name, f in figures.items():
        notes = ", ".join(f"{k} {v}" for k, v in f.items() if k not in ("median_ms", "p95_ms"))
        print(f"{name:28s} {f['median_ms']:10.3f} {f['p95_ms']:10.3f}  {notes}")
    checks = {
        "global_lane_astar_median_le_5ms": figures["global_lane_astar"]["median_ms"] <= 5.0,
        "global_diagonal_astar_median_le_5ms": figures["global_diagonal_astar"]["median_ms"] <= 5.0,
        "local_median_le_10ms": figures["local_teb"]["median_ms"] <= 10.0,
        "local_p95_le_20ms": figures["local_teb"]["p95_ms"] <= 20.0,
    }
    for name, ok in checks.items():
        print(f"{name:40s} {'ok' if ok else 'MISSED'}")
    result = {
        "benchmark": "planners",
        "repeats": repeats,
        "config": config or "carolo_bringup/config/navigation.yaml",
        "figures": figures,
        "targets_met": checks,
        "machine": {"nproc": os.cpu_count(), "cpu_model": cpu_model(), "python": platform.python_version()},
    }
    out = workspace_root() / "bench-results" / "planners.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
