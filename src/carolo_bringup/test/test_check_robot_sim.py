"""check_robot against the live simulator (carolo_bringup sim.launch, its own master on a free port):
the simulator provides the vehicle interface, so no item may fail."""
from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

import pytest

# what the simulator and the EKF publish once they run (the EKF: after its first inputs)
PUBLISHED = {"/scan", "/camera/image_raw", "/camera/camera_info", "/imu/data", "/encoder_odom", "/joint_states",
             "/tf", "/tf_static", "/clock", "/odometry/filtered"}


def published(uri: str) -> set[str]:
    import rosgraph

    try:
        return {name for name, _ in rosgraph.Master("/check_robot_test", master_uri=uri).getPublishedTopics("/")}
    except OSError:
        return set()


def wait_for_topics(session: object, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while not PUBLISHED <= published(session.uri):
        assert session.alive(), "sim.launch exited"
        assert time.monotonic() < deadline, f"not published after {timeout} s: {PUBLISHED - published(session.uri)}"
        time.sleep(0.1)


def test_the_simulator_passes_check_robot(tmp_path: Path) -> None:
    if "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip("ROS environment not sourced: run through `make test` or tools/run.sh")
    from carolo_testing.session import LaunchSession

    with LaunchSession("carolo_bringup", "sim.launch", {"real_time_factor": "1.0"}, tmp_path / "sim.log") as session:
        session.wait_for_master(timeout=60.0)
        wait_for_topics(session, timeout=120.0)
        proc = subprocess.run(["rosrun", "carolo_bringup", "check_robot", "--duration", "5"],
                              env=dict(os.environ, ROS_MASTER_URI=session.uri), capture_output=True, text=True,
                              timeout=120)
    out = proc.stdout + proc.stderr
    print(out)                          # the report, for pytest -s and a failure's log
    assert proc.returncode == 0, out
    assert "0 error(s)" in out and "ERROR" not in out, out
    warnings = [line for line in out.splitlines() if line.startswith("WARN")]
    assert warnings == ["WARN  tf map -> odom: missing"], out    # no SLAM in sim.launch: no map frame
