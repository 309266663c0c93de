#!/usr/bin/env python3
"""SLAM on a recorded lap sequence of slam_roadside (issue 13): the stack drives CAROLO_SLAM_BENCH_LAPS
laps (default 30; at 1x that is about 45 minutes) recording its SLAM input, then slam_offline replays it
on one core with the deployed slam.yaml, after 2 laps and after all. Writes bench-results/slam.json:
offline_real_time_factor, ate_rms_m (and the EKF's), scan_ms_lap2, scan_ms_last_lap, memory_mb_lap2,
memory_mb_last_lap, marking_rms_error_m, marking_coverage_lap2, laps. Set CAROLO_SLAM_BENCH_BAG to an
existing recording (sim_nav.launch record:=...) to skip the drive."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import rosbag
import rospkg
from carolo_course.track import load_scenario
from carolo_eval.map_eval import marking_quality, occupied_cells
from carolo_eval.metrics import ScenarioEvaluator
from carolo_eval.trajectory import absolute_trajectory_error
from carolo_testing.bench_util import machine, write_result
from carolo_testing.session import free_port

SCENARIO = "slam_roadside"


def record(laps: int, out: Path) -> Path:
    bag = out / "input.bag"
    subprocess.run(["rosrun", "carolo_eval", "run_scenario", SCENARIO, "--laps", str(laps), "--rtf", "1",
                    "--no-bag", "--out", str(out / "run"), "--arg", f"record:={bag}"], check=True)
    return bag


def truth_and_ekf(bag_path: Path) -> tuple[np.ndarray, np.ndarray]:
    truth, ekf = [], []
    with rosbag.Bag(str(bag_path)) as bag:
        for topic, m, _ in bag.read_messages(topics=["ground_truth/odom", "/ground_truth/odom",
                                                     "odometry/filtered", "/odometry/filtered"]):
            p = m.pose.pose.position
            (truth if "ground_truth" in topic else ekf).append((m.header.stamp.to_sec(), p.x, p.y))
    return np.asarray(sorted(truth)), np.asarray(sorted(ekf))


def lap_ends(truth: np.ndarray) -> list[float]:
    ev = ScenarioEvaluator(load_scenario(SCENARIO))
    for t, x, y in truth:
        ev.add_pose(float(t), float(x), float(y))
    return list(ev.lap_ends)


def offline(bag: Path, out: Path, name: str, end_time: float = 0.0) -> tuple[dict, Path]:
    config = Path(rospkg.RosPack().get_path("carolo_bringup")) / "config" / "slam.yaml"
    result, map_base = out / f"{name}.json", out / f"{name}_map"
    subprocess.run(["roslaunch", "-p", str(free_port()), "carolo_slam", "slam_offline.launch", f"bag:={bag}",
                    f"output:={result}", f"config:={config}", f"map_output:={map_base}", f"end_time:={end_time}"],
                   check=True, stdout=subprocess.DEVNULL)
    return json.loads(result.read_text()), Path(f"{map_base}.yaml")


def per_lap(poses: np.ndarray, ends: list[float], column: int) -> list[float]:
    laps = np.searchsorted(np.asarray(ends), poses[:, 0], side="left")
    return [float(np.mean(poses[laps == k, column])) if np.any(laps == k) else float("nan")
            for k in range(len(ends) + 1)]


def main() -> int:
    laps = int(os.environ.get("CAROLO_SLAM_BENCH_LAPS", "30"))
    out = Path(tempfile.mkdtemp(prefix="bench_slam_"))
    bag = Path(os.environ["CAROLO_SLAM_BENCH_BAG"]) if os.environ.get("CAROLO_SLAM_BENCH_BAG") else record(laps, out)
    truth, ekf = truth_and_ekf(bag)
    ends = lap_ends(truth)
    if len(ends) < 2:
        print(f"bench_slam: {bag} holds {len(ends)} complete laps; 2 are needed", file=sys.stderr)
        return 1
    full, full_map = offline(bag, out, "all")
    two, two_map = offline(bag, out, "lap2", end_time=ends[1])
    poses = np.asarray(full["poses"])
    ate = absolute_trajectory_error(poses[:, 0], poses[:, 1:3], truth[:, 0], truth[:, 1:])
    ekf_ate = absolute_trajectory_error(ekf[:, 0], ekf[:, 1:], truth[:, 0], truth[:, 1:])
    track = load_scenario(SCENARIO).track
    two_poses = np.asarray(two["poses"])
    two_ate = absolute_trajectory_error(two_poses[:, 0], two_poses[:, 1:3], truth[:, 0], truth[:, 1:])
    markings = marking_quality(track, ate.alignment.apply(occupied_cells(full_map)))
    markings_lap2 = marking_quality(track, two_ate.alignment.apply(occupied_cells(two_map)))
    cpu = per_lap(poses, ends, 7)
    memory = [float(poses[poses[:, 0] <= e, 8][-1]) for e in ends]
    n_laps = len(ends)
    result = {
        "machine": machine(), "scenario": SCENARIO, "laps": n_laps, "bag": str(bag),
        "offline_real_time_factor": round(full["offline_real_time_factor"], 1),
        "ate_rms_m": round(ate.rms, 4), "ate_max_m": round(ate.max, 4), "ekf_ate_rms_m": round(ekf_ate.rms, 4),
        "scan_ms_lap2": round(cpu[1], 3), "scan_ms_last_lap": round(cpu[n_laps - 1], 3),
        "memory_mb_lap2": round(memory[1], 2), "memory_mb_last_lap": round(memory[-1], 2),
        "marking_rms_error_m": None if markings.rms_error_m is None else round(markings.rms_error_m, 4),
        "marking_coverage_lap2": round(markings_lap2.coverage, 4),
        "loop_closures": full["loop_closures"], "nodes": full["nodes"], "submaps": full["submaps"],
    }
    goals = [("ATE (goal <= 0.03 m)", f"{result['ate_rms_m']} m (EKF alone {result['ekf_ate_rms_m']} m)"),
             ("offline real time (goal >= 20x)", f"{result['offline_real_time_factor']}x"),
             ("scan cost lap 2 / last", f"{result['scan_ms_lap2']} / {result['scan_ms_last_lap']} ms (goal <= 1.2x)"),
             ("grid memory lap 2 / last",
              f"{result['memory_mb_lap2']} / {result['memory_mb_last_lap']} MB (goal <= 2x)"),
             ("marking error (goal <= 0.03 m)", f"{result['marking_rms_error_m']} m"),
             ("marking coverage after 2 laps (goal >= 0.95)", f"{result['marking_coverage_lap2']}"),
             ("laps", str(n_laps))]
    write_result("slam", result, goals)
    return 0


if __name__ == "__main__":
    sys.exit(main())
