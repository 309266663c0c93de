#!/usr/bin/env python3
"""Benchmark: the whole closed-loop stack (sim_nav.launch) at a set of real-time factors.

For each target real-time factor it drives SIM_SECONDS of the default scenario and records the
achieved factor, the controller loop misses (move_base's "missed its desired rate" warnings) and
every node's CPU share (from /proc). Writes bench-results/stack.json; the achievable factor is
the highest target met with no controller misses.
"""
from __future__ import annotations

import json
import subprocess
import sys
import time
import xmlrpc.client
from pathlib import Path

import rosgraph
import rospy
from carolo_testing.bench_util import machine, process_cpu_seconds, write_result
from carolo_testing.session import LaunchSession
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Log

from carolo_msgs.msg import Road

SIM_SECONDS = 30.0
WARMUP = 8.0
TARGETS = [1.5, 2.0, 3.0, 0.0]  # 0 = as fast as possible
CAMERA_RATE = 30.0


def node_pids() -> dict[str, int]:
    master = rosgraph.Master("/bench_stack")
    pids = {}
    for name in {n for _, nodes in sum(master.getSystemState(), []) for n in nodes}:
        try:
            code, _, pid = xmlrpc.client.ServerProxy(master.lookupNode(name)).getPid("/bench_stack")
            if code == 1:
                pids[name] = int(pid)
        except Exception:  # noqa: BLE001 - a node that went away
            continue
    return pids


def run(target: float) -> dict:
    misses = [0]
    args = {"scenario": "default", "real_time_factor": str(target)}
    with LaunchSession("carolo_bringup", "sim_nav.launch", args, Path(f"logs/bench_stack_{target}.log")) as sess:
        sess.wait_for_master()
        rospy.init_node("bench_stack", anonymous=True, disable_signals=True)

        def on_log(m: Log) -> None:
            if "missed its desired rate" in m.msg and "control" in m.msg:
                misses[0] += 1

        rospy.Subscriber("/rosout_agg", Log, on_log, queue_size=100)
        roads = [0]
        rospy.Subscriber("roadDetection/road", Road, lambda _m: roads.__setitem__(0, roads[0] + 1), queue_size=100)
        rospy.wait_for_message("ground_truth/odom", Odometry, timeout=120)
        while rospy.get_time() < WARMUP and sess.alive():
            time.sleep(0.05)
        pids = node_pids()
        cpu0 = {n: process_cpu_seconds(p) for n, p in pids.items()}
        misses[0] = roads[0] = 0
        t0, w0 = rospy.get_time(), time.monotonic()
        while rospy.get_time() - t0 < SIM_SECONDS and sess.alive():
            time.sleep(0.05)
        sim, wall = rospy.get_time() - t0, time.monotonic() - w0
        share = {n.lstrip("/"): round((process_cpu_seconds(p) - cpu0[n]) / wall, 3) for n, p in pids.items()}
        rospy.signal_shutdown("done")
    return {"target": target, "achieved": round(sim / wall, 2), "controller_rate_misses": misses[0],
            "road_rate_hz": round(roads[0] / sim, 2),
            "cpu_share_of_one_core": dict(sorted(share.items(), key=lambda kv: -kv[1]))}


def main() -> int:
    # rospy joins one master per process: every target runs in a child process of its own
    runs = []
    for target in TARGETS:
        out = subprocess.run([sys.executable, __file__, "--one", str(target)], capture_output=True, text=True)
        if out.returncode != 0:
            print(f"bench_stack: the run at target {target} failed:\n{out.stderr[-2000:]}", file=sys.stderr)
            return 1
        r = json.loads(out.stdout.strip().splitlines()[-1])
        runs.append(r)
        print(f"target {target or 'max'}: achieved {r['achieved']}x, {r['controller_rate_misses']} misses, "
              f"road {r['road_rate_hz']} Hz", flush=True)
    # kept its rates: no controller miss, and road detection took (nearly) every camera frame
    ok = [r for r in runs if r["controller_rate_misses"] == 0 and r["achieved"] >= 0.95 * (r["target"] or 0)
          and r["road_rate_hz"] >= 0.95 * CAMERA_RATE]
    achievable = max((r["achieved"] for r in ok), default=0.0)
    result = {"benchmark": "stack", "machine": machine(), "sim_seconds_per_run": SIM_SECONDS,
              "achievable_real_time_factor": achievable, "goal_real_time_factor": 2.0, "runs": runs}
    table = [(f"target {r['target'] or 'max'}", f"{r['achieved']}x, {r['controller_rate_misses']} misses")
             for r in runs]
    table.append(("achievable (no misses)", f"{achievable}x (goal >= 2x)"))
    table += [(f"cpu {n}", f"{v:.2f}") for n, v in list(runs[-1]["cpu_share_of_one_core"].items())[:8]]
    write_result("stack", result, table)
    return 0


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--one":
        print(json.dumps(run(float(sys.argv[2]))))
        sys.exit(0)
    sys.exit(main())
