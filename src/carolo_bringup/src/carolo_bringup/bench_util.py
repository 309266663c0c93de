"""Common output of the benchmarks: bench-results/<name>.json with the machine's figures."""
from __future__ import annotations

import json
import os
import platform
from pathlib import Path

RESULTS = Path(os.environ.get("CAROLO_WS", Path(__file__).resolve().parents[4])) / "bench-results"


def machine() -> dict:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"nproc": os.cpu_count(), "cpu": cpu, "python": platform.python_version(),
            "kernel": platform.release()}


def write_result(name: str, result: dict, table: list[tuple[str, str]]) -> Path:
    RESULTS.mkdir(parents=True, exist_ok=True)
    path = RESULTS / f"{name}.json"
    path.write_text(json.dumps(result, indent=2) + "\n")
    width = max(len(k) for k, _ in table)
    print(f"== {name} ({result['machine']['nproc']} cores, {result['machine']['cpu']})")
    for k, v in table:
        print(f"  {k:<{width}}  {v}")
    print(f"  -> {path}")
    return path


def cpu_model() -> str:
    return machine()["cpu"]


def workspace_root() -> Path:
    return RESULTS.parent


def find_bench_binary(project: str, name: str) -> str:
    """A C++ benchmark binary installed to the package's libexec in the devel space."""
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=project, path=name, first_match_only=True)
    if not found:
        raise SystemExit(f"{name} not built: build {project} first (make build)")
    return found[0]
