#!/usr/bin/env python3
"""Benchmark of the EKF: time per predict + update, and the node's CPU share in a live replay.

1. Core: the deployed configuration fed a synthetic drive (50 Hz wheel twist, 100 Hz IMU yaw + yaw
   rate, 20 Hz cmd_vel); every measurement is one predict + correct, timed one by one.
2. Node: a private roscore, ekf_node with carolo_bringup/config/ekf.yaml (`frequency` set to the output rate),
   and this process publishing the stream live (wall time) for `--seconds`, `--runs` times with a fresh node;
   CPU time of the node process only (psutil), as ms per second of input and as a share of one core, with
   min/median/max over the runs. Two configurations: "node" at robot_localization's rates (30 Hz IMU, 10 Hz
   odometry, 30 Hz output, no cmd_vel) and "node_stack_rates" (100 Hz IMU, 50 Hz odometry, 20 Hz cmd_vel,
   50 Hz output).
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
from collections.abc import Sequence
from dataclasses import asdict, dataclass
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


@dataclass(frozen=True)
class Rates:
    """Input and output rates of a live replay [Hz]."""

    name: str
    imu: float
    odom: float
    output: float
    cmd: float = 20.0  # 0: no cmd_vel

    def describe(self) -> str:
        cmd = f" + {self.cmd:g} Hz cmd_vel" if self.cmd > 0 else ", no cmd_vel"
        return f"{self.imu:g} Hz IMU + {self.odom:g} Hz odometry{cmd}, {self.output:g} Hz out"


# robot_localization's test data (30 Hz IMU, 10 Hz wheel odometry, no control input; 30 Hz output): the
# goal's configuration.
RL_RATES = Rates("robot_localization", imu=30.0, odom=10.0, output=30.0, cmd=0.0)
# The stack's rates (100 Hz IMU, 50 Hz odometry, 50 Hz output as deployed): the figures this benchmark always had.
STACK_RATES = Rates("stack", imu=100.0, odom=50.0, output=50.0)


def bench_node(seconds: float, configurations: Sequence[Rates], runs: int) -> list[dict]:
    """For each configuration `runs` live replays, each with a fresh node (one roscore and one replay node,
    as rospy initialises once per process); figures with min/median/max over the runs."""
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOSTNAME="127.0.0.1")
    env.pop("ROS_IP", None)
    os.environ.update({"ROS_MASTER_URI": env["ROS_MASTER_URI"], "ROS_HOSTNAME": "127.0.0.1"})
    core = subprocess.Popen(
        ["roscore", "-p", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    results = []
    try:
        import rosgraph

        deadline = time.monotonic() + 30
        while not rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            if time.monotonic() > deadline:
                raise RuntimeError("roscore did not come up within 30 s")
            time.sleep(0.2)
        subprocess.run(["rosparam", "load", str(CONFIG), "/ekf_se"], env=env, check=True)
        replay = Replay()
        for rates in configurations:
            # The output rate of this configuration instead of the deployed `frequency` (by name, visibly).
            subprocess.run(["rosparam", "set", "/ekf_se/frequency", str(rates.output)], env=env, check=True)
            per_run = [_run_node(env, replay, seconds, rates) for _ in range(runs)]
            results.append(_summary(rates, per_run))
    finally:
        os.killpg(core.pid, signal.SIGINT)
        try:
            core.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(core.pid, signal.SIGKILL)
    return results


def _summary(rates: Rates, per_run: list[dict]) -> dict:
    result: dict = {"rates": asdict(rates), "runs": per_run}
    for key in ("cpu_ms_per_input_second", "cpu_share_percent", "output_rate_hz"):
        values = sorted(r[key] for r in per_run)
        result[key] = float(np.median(values))
        result[f"{key}_range"] = {"min": values[0], "median": float(np.median(values)), "max": values[-1]}
    result["seconds"] = float(sum(r["seconds"] for r in per_run))
    result["in_node"] = per_run[-1]["in_node"]
    return result


def _run_node(env: dict, replay: Replay, seconds: float, rates: Rates) -> dict:
    stats_file = Path(tempfile.mkdtemp()) / "ekf_stats.json"
    node = subprocess.Popen(
        ["rosrun", "carolo_localization", "ekf_node", "__name:=ekf_se", f"_stats_file:={stats_file}"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        return replay.run(node, seconds, stats_file, rates)
    finally:
        if node.poll() is None:
            node.send_signal(signal.SIGINT)
            try:
                node.wait(10)
            except subprocess.TimeoutExpired:
                node.kill()


def _node_pid(launcher: subprocess.Popen) -> int:
    """rosrun execs the node (python), so its pid is the launcher's, or a child's if it forks."""
    children = Path(f"/proc/{launcher.pid}/task/{launcher.pid}/children")
    kids = children.read_text().split() if children.exists() else []
    return int(kids[0]) if kids else launcher.pid


class Replay:
    """This process's side: the IMU mount on tf_static, the sensor publishers and the output counter."""

    def __init__(self) -> None:
        import rospy
        import tf2_ros
        from geometry_msgs.msg import TransformStamped, Twist
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import Imu

        rospy.init_node("bench_ekf_replay", disable_signals=True)
        self.static = tf2_ros.StaticTransformBroadcaster()
        mount = TransformStamped()
        mount.header.frame_id, mount.child_frame_id = "base_footprint", "imu_link"
        mount.transform.rotation.w = 1.0
        self.static.sendTransform(mount)
        self.odom_pub = rospy.Publisher("encoder_odom", Odometry, queue_size=10)
        self.imu_pub = rospy.Publisher("imu/data", Imu, queue_size=10)
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        self.received: list[float] = []
        rospy.Subscriber("odometry/filtered", Odometry, lambda m: self.received.append(time.monotonic()))
        self.odom, self.imu, self.cmd = Odometry(), Imu(), Twist()

    def run(self, launcher: subprocess.Popen, seconds: float, stats_file: Path, rates: Rates) -> dict:
        import rospy

        deadline = time.monotonic() + 30
        while self.odom_pub.get_num_connections() == 0 or self.imu_pub.get_num_connections() == 0:
            if time.monotonic() > deadline or launcher.poll() is not None:
                raise RuntimeError("ekf_node did not subscribe within 30 s")
            time.sleep(0.1)
        pid = _node_pid(launcher)
        v, w = 0.6, 0.06
        odom, imu, cmd = self.odom, self.imu, self.cmd
        odom.header.frame_id, odom.child_frame_id = "odom", "base_footprint"
        odom.twist.covariance = list(np.diag([1e-3, 1e-3, 1e6, 1e6, 1e6, 1e-2]).reshape(-1))
        imu.header.frame_id = "imu_link"
        imu.orientation_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        imu.angular_velocity_covariance = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4]
        cmd.linear.x, cmd.angular.z = v, w
        warmup = 3.0
        # Each stream on its own period; the next event is the earliest of the three.
        rate = {"imu": rates.imu, "odom": rates.odom, "cmd": rates.cmd}
        periods = {stream: 1.0 / hz for stream, hz in rate.items() if hz > 0}
        counts = dict.fromkeys(periods, 0)
        start = time.monotonic()
        cpu0 = wall0 = None
        n0 = 0
        while True:
            stream = min(periods, key=lambda s: counts[s] * periods[s])
            elapsed = counts[stream] * periods[stream]
            now = time.monotonic()
            if now < start + elapsed:
                time.sleep(start + elapsed - now)
            if cpu0 is None and elapsed >= warmup:
                cpu0, wall0, n0 = process_cpu_seconds(pid), time.monotonic(), len(self.received)
            if elapsed >= warmup + seconds:
                break
            counts[stream] += 1
            stamp = rospy.Time.now()
            if stream == "imu":
                imu.header.stamp = stamp
                imu.orientation.z, imu.orientation.w = math.sin(w * elapsed / 2), math.cos(w * elapsed / 2)
                imu.angular_velocity.z = w
                self.imu_pub.publish(imu)
            elif stream == "odom":
                odom.header.stamp = stamp
                odom.twist.twist.linear.x, odom.twist.twist.angular.z = v, w
                self.odom_pub.publish(odom)
            else:
                self.cmd_pub.publish(cmd)
        cpu1, wall1, n1 = process_cpu_seconds(pid), time.monotonic(), len(self.received)
        launcher.send_signal(signal.SIGINT)
        launcher.wait(15)
        in_node = json.loads(stats_file.read_text()) if stats_file.exists() else {}
        wall = wall1 - wall0
        return {
            "seconds": wall,
            # Data arrive live (1x), so a second of wall time is a second of input.
            "cpu_ms_per_input_second": 1e3 * (cpu1 - cpu0) / wall,
            "cpu_share_percent": 100.0 * (cpu1 - cpu0) / wall,
            "output_rate_hz": (n1 - n0) / wall,
            "in_node": in_node,
        }


def _range(r: dict, key: str) -> str:
    q = r[f"{key}_range"]
    return f"{q['min']:.2f} / {q['median']:.2f} / {q['max']:.2f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0, help="live replay duration per run [s]")
    parser.add_argument("--runs", type=int, default=3, help="live replays per configuration (fresh node each)")
    parser.add_argument(
        "--core-seconds", type=float, default=60.0, help="simulated drive for the core timing"
    )
    parser.add_argument("--skip-node", action="store_true")
    parser.add_argument("--out", type=Path, default=WS / "bench-results" / "ekf.json", help="result file")
    args = parser.parse_args()
    results = {"benchmark": "ekf", "machine": machine(), "core": bench_core(args.core_seconds)}
    if not args.skip_node:
        # "node": robot_localization's rates (the goal: <= 15 ms CPU per second of input);
        # "node_stack_rates": the stack's rates, the figures this benchmark reported before.
        results["node"], results["node_stack_rates"] = bench_node(args.seconds, (RL_RATES, STACK_RATES), args.runs)
    c = results["core"]
    print(f"{'figure':58s} {'value':>10s}")
    print(f"{'predict+update median [ms] (goal <= 0.2)':58s} {c['median_ms']:10.4f}")
    print(f"{'predict+update p95 [ms]':58s} {c['p95_ms']:10.4f}")
    for key, goal in (("node", " (goal <= 15)"), ("node_stack_rates", "")):
        if key not in results:
            continue
        n = results[key]
        rates = Rates(**n["rates"])
        print(f"-- {key}: {rates.describe()}, {len(n['runs'])} runs, min / median / max")
        print(f"{'  node CPU per second of input [ms]' + goal:58s} {_range(n, 'cpu_ms_per_input_second'):>10s}")
        print(f"{'  node CPU share [%]':58s} {_range(n, 'cpu_share_percent'):>10s}")
        print(f"{'  node output rate [Hz]':58s} {_range(n, 'output_rate_hz'):>10s}")
        if n["in_node"]:
            print(f"{'  node cycle median [ms]':58s} {n['in_node']['cycle_median_ms']:10.4f}")
            print(f"{'  node time per fused measurement [ms]':58s} {n['in_node']['per_measurement_ms']:10.4f}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
