#!/usr/bin/env python3
"""Cost of the ground-truth evaluation per truth sample (the tester keeps up with 50 Hz truth at
the stack's real-time factor) and of the offline analysis, on a constructed lap of obstacles_right."""
from __future__ import annotations

import time

from carolo_course.track import load_scenario
from carolo_eval.metrics import ScenarioEvaluator
from carolo_sim.oracle import OracleDriver
from carolo_testing.bench_util import machine, write_result

RATE = 50.0
SPEED = 0.7


def main() -> None:
    sc = load_scenario("obstacles_right")
    tr = sc.track
    oracle = OracleDriver(sc)
    n = int(tr.length / SPEED * RATE)
    poses = []
    for k in range(n):
        s = k * SPEED / RATE
        x, y, _ = tr.pose_at(s, oracle.target_offset(s))
        poses.append((k / RATE, float(x[0]), float(y[0])))
    ev = ScenarioEvaluator(sc)
    t0 = time.perf_counter()
    for t, x, y in poses:
        ev.add_pose(t, x, y)
    r = ev.result()
    us = (time.perf_counter() - t0) / n * 1e6
    max_rtf = 1e6 / (us * RATE)
    table = [("truth samples", str(n)), ("per sample", f"{us:.0f} µs"),
             ("max real-time factor of the tester", f"{max_rtf:.0f}x (50 Hz truth, one core)"),
             ("check", f"{r['obstacles_passed']}/{r['obstacles_total']} passed, {r['lane_departures']} departures")]
    write_result("eval", {"samples": n, "us_per_sample": round(us, 1), "max_real_time_factor": round(max_rtf, 1),
                          "machine": machine()}, table)


if __name__ == "__main__":
    main()
