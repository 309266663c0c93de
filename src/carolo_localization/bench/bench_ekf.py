#!/usr/bin/env python3
"""Benchmark of the EKF: time per predict + update, and the node's CPU share in a live replay.

1. Core: the deployed configuration fed a synthetic drive (50 Hz wheel twist, 100 Hz IMU yaw + yaw
   rate, 20 Hz cmd_vel); every measurement is one predict + correct, timed one by one.
2. Node: a private roscore, ekf_node with carolo_bringup/config/ekf.yaml, and this process publishing the same
   stream live (wall time) for `--seconds`; CPU share from /proc/<pid>/stat of the node only.
Writes bench-results/ekf.json (workspace root) with the figures and the machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml
from carolo_localization.ekf import VX, VY, VYAW, YAW, LocalizationFilter, Measurement
from carolo_localization.params import load_config
from carolo_testing.bench_util import process_cpu_seconds
from carolo_testing.session import free_port

PKG = Path(__file__).resolve().parent.parent
WS = PKG.parent.parent
CONFIG = WS / "src" / "carolo_bringup" / "config" / "ekf.yaml"  # the deployed configuration


def machine() -> dict:
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {
        "nproc": os.cpu_count(),
        "cpu_model": model or platform.processor(),
        "python": sys.version.split()[0],
    }


def bench_core(seconds: float) -> dict:
    cfg = load_config(lambda n, d: yaml.safe_load(CONFIG.read_text()).get(n, d))
    f = LocalizationFilter(cfg.filter)
    v, w = 0.6, 0.06
    per_measurement = []
    dt = 0.01
    for k in range(int(seconds / dt)):
        t = k * dt
        if k % 5 == 0:
            f.set_control(t, (v, 0.0, w))
        batch = [
            Measurement(
                t,
                "imu0 pose",
                np.array([YAW]),
                np.array([math.remainder(w * t, 2 * math.pi)]),
                np.array([[1e-4]]),
                10.0,
            ),
            Measurement(t, "imu0 twist", np.array([VYAW]), np.array([w]), np.array([[1e-4]]), 10.0),
        ]
        if k % 2 == 0:
            batch.append(
                Measurement(
                    t,
                    "odom0 twist",
                    np.array([VX, VY, VYAW]),
                    np.array([v, 0.0, w]),
                    np.diag([1e-3, 1e-3, 1e-2]),
                    10.0,
                )
            )
        for m in batch:
            f.enqueue(m)
            start = time.perf_counter_ns()
            f.update(t)  # one measurement queued: exactly one predict + correct
            per_measurement.append(time.perf_counter_ns() - start)
    ns = np.array(per_measurement[100:], dtype=float)
    return {
        "measurements": int(ns.size),
        "median_ms": float(np.median(ns) / 1e6),
        "p95_ms": float(np.percentile(ns, 95) / 1e6),
        "mean_ms": float(ns.mean() / 1e6),
    }


def bench_node(seconds: float) -> dict:
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOSTNAME="127.0.0.1")
    env.pop("ROS_IP", None)
    os.environ.update({"ROS_MASTER_URI": env["ROS_MASTER_URI"], "ROS_HOSTNAME": "127.0.0.1"})
    stats_file = Path(tempfile.mkdtemp()) / "ekf_stats.json"
    core = subprocess.Popen(
        ["roscore", "-p", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    node = None
    try:
        import rosgraph

        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            if time.monotonic() > deadline:
                raise RuntimeError("roscore did not come up within 30 s")
            time.sleep(0.2)
        subprocess.run(["rosparam", "load", str(CONFIG), "/ekf_se"], env=env, check=True)
        node = subprocess.Popen(
            ["rosrun", "carolo_localization", "ekf_node", "__name:=ekf_se", f"_stats_file:={stats_file}"],
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        return _replay(node, seconds, stats_file)
    finally:
        if node is not None and node.poll() is None:
            node.send_signal(signal.SIGINT)
            try:
                node.wait(10)
            except subprocess.TimeoutExpired:
                node.kill()
        os.killpg(core.pid, signal.SIGINT)
        try:
            core.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(core.pid, signal.SIGKILL)


def _node_pid(launcher: subprocess.Popen) -> int:
    """rosrun execs the node (python), so its pid is the launcher's, or a child's if it forks."""
    children = Path(f"/proc/{launcher.pid}/task/{launcher.pid}/children")
    kids = children.read_text().split() if children.exists() else []
    return int(kids[0]) if kids else launcher.pid


def _replay(launcher: subprocess.Popen, seconds: float, stats_file: Path) -> dict:
    import rospy
    import tf2_ros
    from geometry_msgs.msg import TransformStamped, Twist
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import Imu

    rospy.init_node("bench_ekf_replay", disable_signals=True)
    static = tf2_ros.StaticTransformBroadcaster()
    mount = TransformStamped()
    mount.header.frame_id, mount.child_frame_id = "base_footprint", "imu_link"
    mount.transform.rotation.w = 1.0
    static.sendTransform(mount)
    odom_pub = rospy.Publisher("encoder_odom", Odometry, queue_size=10)
    imu_pub = rospy.Publisher("imu/data", Imu, queue_size=10)
    cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
    received = []
    rospy.Subscriber("odometry/filtered", Odometry, lambda m: received.append(time.monotonic()))
    deadline = time.monotonic() + 30
    while odom_pub.get_num_connections() == 0 or imu_pub.get_num_connections() == 0:
        if time.monotonic() > deadline or launcher.poll() is not None:
            raise RuntimeError("ekf_node did not subscribe within 30 s")
        time.sleep(0.1)
    pid = _node_pid(launcher)
    v, w = 0.6, 0.06
    odom, imu, cmd = Odometry(), Imu(), Twist()
    odom.header.frame_id, odom.child_frame_id = "odom", "base_footprint"
    odom.twist.covariance = list(np.diag([1e-3, 1e-3, 1e6, 1e6, 1e6, 1e-2]).reshape(-1))
    imu.header.frame_id = "imu_link"
    imu.orientation_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
    imu.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
    cmd.linear.x, cmd.angular.z = v, w
    warmup = 3.0
    start = time.monotonic()
    cpu0 = wall0 = None
    k = 0
    while True:
        target = start + k * 0.01
        now = time.monotonic()
        if now < target:
            time.sleep(target - now)
        elapsed = target - start
        if cpu0 is None and elapsed >= warmup:
            cpu0, wall0, n0 = process_cpu_seconds(pid), time.monotonic(), len(received)
        if elapsed >= warmup + seconds:
            break
        stamp = rospy.Time.now()
        t = elapsed
        imu.header.stamp = stamp
        imu.orientation.z, imu.orientation.w = math.sin(w * t / 2), math.cos(w * t / 2)
        imu.angular_velocity.z = w
        imu_pub.publish(imu)
        if k % 2 == 0:
            odom.header.stamp = stamp
            odom.twist.twist.linear.x, odom.twist.twist.angular.z = v, w
            odom_pub.publish(odom)
        if k % 5 == 0:
            cmd_pub.publish(cmd)
        k += 1
    cpu1, wall1, n1 = process_cpu_seconds(pid), time.monotonic(), len(received)
    launcher.send_signal(signal.SIGINT)
    launcher.wait(15)
    in_node = json.loads(stats_file.read_text()) if stats_file.exists() else {}
    return {
        "seconds": wall1 - wall0,
        "cpu_share_percent": 100.0 * (cpu1 - cpu0) / (wall1 - wall0),
        "output_rate_hz": (n1 - n0) / (wall1 - wall0),
        "in_node": in_node,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0, help="live replay duration [s]")
    parser.add_argument(
        "--core-seconds", type=float, default=60.0, help="simulated drive for the core timing"
    )
    parser.add_argument("--skip-node", action="store_true")
    args = parser.parse_args()
    results = {"benchmark": "ekf", "machine": machine(), "core": bench_core(args.core_seconds)}
    if not args.skip_node:
        results["node"] = bench_node(args.seconds)
    c = results["core"]
    print(f"{'figure':44s} {'value':>10s}")
    print(f"{'predict+update median [ms] (goal <= 0.2)':44s} {c['median_ms']:10.4f}")
    print(f"{'predict+update p95 [ms]':44s} {c['p95_ms']:10.4f}")
    if "node" in results:
        n = results["node"]
        print(f"{'node CPU share [%] (50 Hz out, 100+50 Hz in)':44s} {n['cpu_share_percent']:10.2f}")
        print(f"{'node output rate [Hz]':44s} {n['output_rate_hz']:10.2f}")
        if n["in_node"]:
            print(f"{'node cycle median [ms]':44s} {n['in_node']['cycle_median_ms']:10.4f}")
            print(f"{'node time per fused measurement [ms]':44s} {n['in_node']['per_measurement_ms']:10.4f}")
    out_dir = WS / "bench-results"
    out_dir.mkdir(exist_ok=True)
    (out_dir / "ekf.json").write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {out_dir / 'ekf.json'}")


if __name__ == "__main__":
    main()
