"""Common output of the benchmarks: bench-results/<name>.json with the machine's figures."""
from __future__ import annotations

import json
import os
import platform
import subprocess
from collections.abc import Callable, Sequence
from pathlib import Path

import psutil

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


def process_cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process so far, 0 once it has gone."""
    try:
        times = psutil.Process(pid).cpu_times()
    except psutil.Error:
        return 0.0
    return times.user + times.system


def node_pid(name: str, caller: str = "/bench") -> int:
    """The pid of a ROS node, asked through its XML-RPC API."""
    import xmlrpc.client

    import rosgraph
    return int(xmlrpc.client.ServerProxy(rosgraph.Master(caller).lookupNode(name)).getPid(caller)[2])


def find_bench_binary(project: str, name: str) -> str:
    """A C++ benchmark binary installed to the package's libexec in the devel space."""
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(["libexec"], project=project, path=name, first_match_only=True)
    if not found:
        raise SystemExit(f"{name} not built: build {project} first (make build)")
    return found[0]


def run_cpp_bench(project: str, binary: str, benchmark: str, what: str, goal_ms: float,
                  args: Sequence[str] = (), median_ms: Callable[[dict], float] = lambda f: f["median_ms"],
                  configurations: bool = False) -> dict:
    """Runs the C++ benchmark `binary` of `project` and writes bench-results/<benchmark>.json.

    The binary prints its figures as one JSON object, or with `configurations` one JSON object per line
    for each configuration. The result: benchmark, what, goal_ms, meets_goal (median_ms(figures) <=
    goal_ms for every configuration: the median resists load from other processes), the figures (at the
    top level; with `configurations` a list "configs", each with its own meets_goal) and the machine
    (nproc, cpu, the 1-min load average before the run). Returns the result for the caller's table.
    """
    path = find_bench_binary(project, binary)
    load_before = os.getloadavg()[0]
    run = subprocess.run([path, *args], capture_output=True, text=True, check=True)
    configs = [json.loads(line) for line in run.stdout.splitlines() if line.strip()]
    if not configs or (len(configs) > 1 and not configurations):
        raise SystemExit(f"{binary} printed {len(configs)} JSON objects, expected {'some' if configurations else 1}")
    meets = [median_ms(c) <= goal_ms for c in configs]
    result = {"benchmark": benchmark, "what": what, "goal_ms": goal_ms, "meets_goal": all(meets)}
    if configurations:
        result["configs"] = [{**c, "meets_goal": m} for c, m in zip(configs, meets, strict=True)]
    else:
        result.update(configs[0])
    result["machine"] = {"nproc": os.cpu_count(), "cpu": cpu_model(), "loadavg_1min": load_before}
    RESULTS.mkdir(parents=True, exist_ok=True)
    (RESULTS / f"{benchmark}.json").write_text(json.dumps(result, indent=2) + "\n")
    return result
