#!/usr/bin/env python3
"""Benchmark: the simulator alone, every sensor at full rate, a subscriber taking every message.

Two runs of sim.launch (oracle driving, odometry tf from the simulator), each with its own master:
- the subscriber is C++ (`bench_topic_sink`: every sensor message and /clock, deserialised), as the
  costmaps, filters and planners are; this is the headline figure;
- the subscriber is rospy (this process), as road detection and the EKF are.
Writes bench-results/sim.json: the achieved real-time factor of both, ms per physics step and lidar
scan (compute + publish, measured inside the simulator), ms per camera frame (render + publish,
measured inside the camera renderer), the CPU each process spends per simulated second and the
rate every topic reached its subscriber.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import rosgraph
import rospy
from carolo_sim.ros_time import drop_own_clock_subscription
from carolo_testing.bench_util import find_bench_binary, machine, node_pid, process_cpu_seconds, write_result
from carolo_testing.session import LaunchSession
from carolo_testing.waiting import wait_until
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, Imu, JointState, LaserScan
from std_msgs.msg import String

SIM_SECONDS = 40.0
WARMUP = 5.0  # s of sim time before measuring
TOPICS = (("scan", LaserScan), ("camera/image_raw", Image), ("camera/camera_info", CameraInfo),
          ("imu/data", Imu), ("encoder_odom", Odometry), ("joint_states", JointState), ("ground_truth/odom", Odometry))
NODES = ("simulator", "camera_renderer", "oracle_driver", "robot_state_publisher", "rosout")
CLOCK_TOPIC = "ground_truth/odom"  # sim time is read from this topic's stamps


class CppSink:
    """The C++ subscriber in its own process; its counts arrive on /bench_topic_sink/counts."""

    def __init__(self) -> None:
        self.proc = subprocess.Popen([find_bench_binary("carolo_sim", "bench_topic_sink")],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.latest: dict = {}
        rospy.Subscriber("/bench_topic_sink/counts", String, lambda m: setattr(self, "latest", json.loads(m.data)))

    def counts(self) -> dict[str, int]:
        return dict(self.latest.get("counts", {}))

    def sim_time(self) -> float:
        return float(self.latest.get("last_stamp", {}).get(CLOCK_TOPIC, 0.0))

    def pid(self) -> int:
        return self.proc.pid

    def stop(self) -> None:
        self.proc.terminate()
        self.proc.wait(timeout=10)


class PySink:
    """rospy subscribers in this process."""

    def __init__(self) -> None:
        self._counts: dict[str, int] = {}
        self._stamp = 0.0
        for name, typ in TOPICS:
            # a read buffer that holds a whole frame, as image subscribers set it
            rospy.Subscriber(name, typ, self._counter(name), queue_size=100, buff_size=1 << 22)

    def _counter(self, name: str) -> Callable:
        def cb(m: object) -> None:
            self._counts[name] = self._counts.get(name, 0) + 1
            if name == CLOCK_TOPIC:
                self._stamp = m.header.stamp.to_sec()
        return cb

    def counts(self) -> dict[str, int]:
        return dict(self._counts)

    def sim_time(self) -> float:
        return self._stamp

    def pid(self) -> int:
        return os.getpid()

    def stop(self) -> None:
        pass




def run(subscriber: str) -> dict:
    stats: dict = {}
    camera: list[dict] = []
    with LaunchSession("carolo_sim", "sim.launch", {"real_time_factor": "0", "oracle": "true", "odom_tf": "sim"},
                       Path(f"logs/bench_sim_{subscriber}.log")) as sess:
        sess.wait_for_master()
        rospy.init_node(f"bench_sim_{subscriber}", anonymous=True, disable_signals=True)
        if subscriber == "cpp":
            drop_own_clock_subscription()  # the sink takes /clock; this process only reads the figures
        sink = CppSink() if subscriber == "cpp" else PySink()
        rospy.Subscriber("/simulator/stats", String, lambda m: stats.update(json.loads(m.data)))
        rospy.Subscriber("/camera_renderer/stats", String, lambda m: camera.append(json.loads(m.data)))
        wait_until(lambda: sink.sim_time() >= WARMUP, f"the simulation to start (logs/bench_sim_{subscriber}.log)", 90)
        pids = {n: node_pid(f"/{n}", "/bench_sim") for n in NODES}
        pids["subscriber"] = sink.pid()
        pids["rosmaster"] = int(rosgraph.Master("/bench_sim").getPid())
        t0, w0 = sink.sim_time(), time.monotonic()
        cpu0 = {n: process_cpu_seconds(p) for n, p in pids.items()}
        c0 = sink.counts()
        while sink.sim_time() - t0 < SIM_SECONDS:
            if not sess.alive():
                raise SystemExit(f"bench_sim: the simulator died (logs/bench_sim_{subscriber}.log)")
            time.sleep(0.05)
        sim, wall = sink.sim_time() - t0, time.monotonic() - w0
        cpu = {n: process_cpu_seconds(p) - cpu0[n] for n, p in pids.items()}
        counts = sink.counts()
        sink.stop()
        rospy.signal_shutdown("done")
    per_call = stats.get("ms_per_call", {})
    return {
        "subscriber": subscriber, "sim_seconds": round(sim, 2), "wall_seconds": round(wall, 2),
        "real_time_factor": round(sim / wall, 2),
        "cpu_ms_per_sim_second": {n: round(1000 * c / sim, 1) for n, c in sorted(cpu.items(), key=lambda kv: -kv[1])},
        "cpu_cores_used": round(sum(cpu.values()) / wall, 2),
        "ms_per_step": round(per_call.get("step", 0.0), 3), "ms_per_scan": round(per_call.get("scan", 0.0), 3),
        "ms_per_imu": round(per_call.get("imu", 0.0), 3), "ms_per_odometry": round(per_call.get("odom", 0.0), 3),
        "ms_per_camera_trigger": round(per_call.get("camera", 0.0), 3),
        "simulator_waits_for_camera_ms_per_sim_second": round(
            per_call.get("camera_wait", 0.0) * stats.get("calls", {}).get("camera_wait", 0)
            / max(stats.get("sim_time", 1.0), 1e-9), 1),
        "ms_per_camera_frame": round(camera[-1]["ms_per_frame"], 3) if camera else None,
        "received_rates_hz": {k: round((counts.get(k, 0) - c0.get(k, 0)) / sim, 2) for k in sorted(counts)},
    }


def run_in_subprocess(subscriber: str) -> dict:
    """rospy connects a process to one master once: each run gets a process of its own."""
    out = subprocess.run([sys.executable, __file__, "--run", subscriber], capture_output=True, text=True, timeout=900)
    if out.returncode != 0:
        raise SystemExit(f"bench_sim: the {subscriber} run failed:\n{out.stdout[-2000:]}{out.stderr[-4000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    if len(sys.argv) == 3 and sys.argv[1] == "--run":
        print(json.dumps(run(sys.argv[2])))
        return 0
    runs = {s: run_in_subprocess(s) for s in ("cpp", "python")}
    cpp, py = runs["cpp"], runs["python"]
    result = {"benchmark": "sim", "machine": machine(), "goal_real_time_factor": 10.0,
              "real_time_factor": cpp["real_time_factor"],
              "real_time_factor_python_subscriber": py["real_time_factor"], "runs": runs}
    table = [("real-time factor, C++ subscriber", f"{cpp['real_time_factor']:.2f}x (goal >= 10x)"),
             ("real-time factor, rospy subscriber", f"{py['real_time_factor']:.2f}x"),
             ("ms per physics step", f"{cpp['ms_per_step']:.3f}"),
             ("ms per lidar scan", f"{cpp['ms_per_scan']:.3f}"),
             ("ms per camera frame", f"{cpp['ms_per_camera_frame']}"),
             ("CPU cores used (C++ run)", f"{cpp['cpu_cores_used']}"),
             ("CPU ms per sim s (C++ run)", ", ".join(f"{k} {v}" for k, v in cpp["cpu_ms_per_sim_second"].items())),
             ("rates at the subscriber (Hz)", ", ".join(f"{k} {v}" for k, v in cpp["received_rates_hz"].items()))]
    write_result("sim", result, table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
