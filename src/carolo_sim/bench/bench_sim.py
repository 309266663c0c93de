#!/usr/bin/env python3
"""Benchmark: the simulator alone, every sensor at full rate, a subscriber taking every message.

Writes bench-results/sim.json: achieved real-time factor, ms per physics step and lidar scan
(compute + publish, measured inside the simulator), ms per camera frame (render + publish, measured
inside the camera renderer), and the CPU both processes spend per simulated second.
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import rospy
from carolo_bringup.bench_util import machine, write_result
from carolo_bringup.session import LaunchSession
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, JointState, LaserScan
from std_msgs.msg import String

SIM_SECONDS = 40.0
WARMUP = 5.0


def main() -> int:
    counts: dict[str, int] = {}
    stats: dict = {}
    with LaunchSession("carolo_bringup", "sim.launch", {"real_time_factor": "0", "oracle": "true", "odom_tf": "sim"},
                       Path("logs/bench_sim.log")) as sess:
        sess.wait_for_master()
        rospy.init_node("bench_sim", anonymous=True, disable_signals=True)
        for name, typ in (("scan", LaserScan), ("camera/image_raw", Image), ("camera/camera_info", CameraInfo),
                          ("imu/data", Imu), ("encoder_odom", Odometry), ("joint_states", JointState),
                          ("ground_truth/odom", Odometry)):
            rospy.Subscriber(name, typ, lambda _m, n=name: counts.__setitem__(n, counts.get(n, 0) + 1),
                             queue_size=100)
        rospy.Subscriber("/simulator/stats", String, lambda m: stats.update(json.loads(m.data)))
        camera: list[dict] = []
        rospy.Subscriber("/camera_renderer/stats", String, lambda m: camera.append(json.loads(m.data)))
        rospy.wait_for_message("ground_truth/odom", Odometry, timeout=60)
        while rospy.get_time() < WARMUP:
            time.sleep(0.05)
        t0, w0 = rospy.get_time(), time.monotonic()
        c0 = dict(counts)
        wait_stats = time.monotonic() + 30
        while "cpu_seconds" not in stats and time.monotonic() < wait_stats:
            time.sleep(0.05)
        cpu0, sim_cpu0 = stats.get("cpu_seconds", 0.0), stats.get("sim_time", 0.0)
        while rospy.get_time() - t0 < SIM_SECONDS:
            if not sess.alive():
                print("bench_sim: the simulator died (logs/bench_sim.log)", file=sys.stderr)
                return 1
            time.sleep(0.05)
        sim, wall = rospy.get_time() - t0, time.monotonic() - w0
        stats_wait = time.monotonic() + 30
        while stats.get("sim_time", 0.0) < sim_cpu0 + SIM_SECONDS - 10 and time.monotonic() < stats_wait:
            time.sleep(0.05)
        cpu_rtf = (stats.get("sim_time", 0.0) - sim_cpu0) / max(stats.get("cpu_seconds", 0.0) - cpu0, 1e-9)
        cam_cpu_ms = 0.0
        if len(camera) >= 2:
            a, b = camera[0], camera[-1]
            cam_cpu_ms = 1000 * (b["cpu_seconds"] - a["cpu_seconds"]) / max(b["sim_time"] - a["sim_time"], 1e-9)
        received = {k: counts.get(k, 0) - c0.get(k, 0) for k in counts}
        rospy.signal_shutdown("done")
    rtf = sim / wall
    per_call = stats.get("ms_per_call", {})
    result = {
        "benchmark": "sim", "machine": machine(), "sim_seconds": round(sim, 2), "wall_seconds": round(wall, 2),
        "real_time_factor": round(rtf, 2), "goal_real_time_factor": 10.0,
        "sim_seconds_per_simulator_cpu_second": round(cpu_rtf, 2),
        "ms_per_step": round(per_call.get("step", 0.0), 3), "ms_per_scan": round(per_call.get("scan", 0.0), 3),
        "ms_per_camera_frame": round(camera[-1]["ms_per_frame"], 3) if camera else None,
        "ms_per_camera_trigger": round(per_call.get("camera", 0.0), 3),
        "simulator_waits_for_camera_ms_per_sim_second": round(
            per_call.get("camera_wait", 0.0) * stats.get("calls", {}).get("camera_wait", 0)
            / max(stats.get("sim_time", 1.0), 1e-9), 1),
        "simulator_cpu_ms_per_sim_second": round(1000 / cpu_rtf, 1),
        "camera_renderer_cpu_ms_per_sim_second": round(cam_cpu_ms, 1),
        "ms_per_imu": round(per_call.get("imu", 0.0), 3), "ms_per_odometry": round(per_call.get("odom", 0.0), 3),
        "received_rates_hz": {k: round(v / sim, 2) for k, v in sorted(received.items())},
    }
    write_result("sim", result, [("real-time factor", f"{rtf:.2f}x (goal >= 10x)"),
                                 ("sim s per simulator CPU s", f"{cpu_rtf:.2f}"),
                                 ("ms per step", f"{result['ms_per_step']:.3f}"),
                                 ("ms per lidar scan", f"{result['ms_per_scan']:.3f}"),
                                 ("ms per camera frame", f"{result['ms_per_camera_frame']}"),
                                 ("CPU ms per sim s: simulator", f"{result['simulator_cpu_ms_per_sim_second']}"),
                                 ("CPU ms per sim s: camera", f"{result['camera_renderer_cpu_ms_per_sim_second']}")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
