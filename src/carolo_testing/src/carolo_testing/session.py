"""Runs a launch file on its own ROS master (a free port) and connects this process to it."""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import time
from pathlib import Path

import rosgraph

LOOPBACK = "127.0.0.1"


def ros_ip() -> str:
    """The address the master and the nodes listen on: loopback unless CAROLO_ROS_IP names the robot's
    address on a network of several machines (README "Network")."""
    return os.environ.get("CAROLO_ROS_IP") or LOOPBACK


def use_ros_ip(env: dict[str, str]) -> dict[str, str]:
    """`env` with ROS_IP = ros_ip() and no ROS_HOSTNAME (rospy would prefer it to ROS_IP); returns it."""
    env["ROS_IP"] = ros_ip()
    env.pop("ROS_HOSTNAME", None)
    return env


def free_port() -> int:
    with socket.socket() as s:
        s.bind((ros_ip(), 0))
        return s.getsockname()[1]


class LaunchSession:
    """`roslaunch` in a subprocess with its own master (on ros_ip()); stops it (SIGINT, then SIGKILL) on exit."""

    def __init__(self, package: str, launch: str, args: dict[str, str], log: Path | None = None) -> None:
        self.port = free_port()
        self.uri = f"http://{ros_ip()}:{self.port}"
        where = [package, launch] if package else [launch]  # no package: `launch` is a file's path
        cmd = ["roslaunch", "-p", str(self.port), *where] + [f"{k}:={v}" for k, v in args.items()]
        use_ros_ip(os.environ)  # this process's own node (a test's rospy) listens where the launch does
        env = dict(os.environ, ROS_MASTER_URI=self.uri)
        self.log = open(log, "w") if log else subprocess.DEVNULL  # noqa: SIM115 - closed in stop()
        self.proc = subprocess.Popen(cmd, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)
        os.environ["ROS_MASTER_URI"] = self.uri

    def wait_for_master(self, timeout: float = 30.0) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"roslaunch exited early with code {self.proc.returncode}")
            if rosgraph.is_master_online(self.uri) and self._has_param("/use_sim_time"):
                return
            time.sleep(0.1)
        raise RuntimeError(f"no ROS master with /use_sim_time at {self.uri} after {timeout} s")

    def _has_param(self, name: str) -> bool:
        """rospy reads use_sim_time once at init_node: connect only after the launch has set it."""
        try:
            return bool(rosgraph.Master("/carolo_session", master_uri=self.uri).hasParam(name))
        except Exception:  # noqa: BLE001 - master still starting
            return False

    def alive(self) -> bool:
        return self.proc.poll() is None

    def stop(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        if self.log is not subprocess.DEVNULL:
            self.log.close()

    def __enter__(self) -> LaunchSession:
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
