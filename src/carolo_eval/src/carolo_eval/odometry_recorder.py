"""ROS glue of the odometry tests: records ground truth, encoder odometry and both EKF outputs.

Used by scripts/odometry_test and the rostest node test/rt_odometry.py (both need a running
simulator with the oracle driver, see launch/odometry_test.launch).
"""

from __future__ import annotations

import math
import threading
import time

import rospy
from nav_msgs.msg import Odometry

from carolo_eval.odometry_eval import OdometryErrors, Trajectory, evaluate

STREAMS = {
    "truth": "ground_truth/odom",
    "encoder": "encoder_odom",
    "ekf_no_control": "odometry/filtered_no_control",
    "ekf_control": "odometry/filtered",
}
ESTIMATES = ("encoder", "ekf_no_control", "ekf_control")


class OdometryRecorder:
    def __init__(self, track: object) -> None:
        from carolo_testing.lap_monitor import LapProgress

        self.track = track
        self.lap = LapProgress(track)
        self.lock = threading.Lock()
        self.samples: dict[str, list[tuple[float, float, float, float]]] = {k: [] for k in STREAMS}
        self.subscribers = [
            rospy.Subscriber(topic, Odometry, self._on_odometry, key, queue_size=100)
            for key, topic in STREAMS.items()
        ]

    def _on_odometry(self, msg: Odometry, key: str) -> None:
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
        t = msg.header.stamp.to_sec()
        with self.lock:
            self.samples[key].append((t, p.x, p.y, yaw))
            if key == "truth":
                self.lap.update(t, p.x, p.y)

    @property
    def laps_driven(self) -> float:
        with self.lock:
            return self.lap.progress / self.track.length

    def wait_for_laps(self, laps: float, wall_timeout: float) -> bool:
        """Poll (wall clock) until `laps` laps of ground truth are recorded or the timeout passes."""
        deadline = time.monotonic() + wall_timeout
        while time.monotonic() < deadline and not rospy.is_shutdown():
            if self.laps_driven >= laps:
                return True
            time.sleep(0.5)
        return False

    def missing_streams(self) -> list[str]:
        with self.lock:
            return [STREAMS[k] for k, v in self.samples.items() if len(v) < 10]

    def trajectories(self) -> dict[str, Trajectory]:
        with self.lock:
            return {k: Trajectory.from_samples(v) for k, v in self.samples.items()}

    def evaluate(self, trajectories: dict[str, Trajectory] | None = None) -> dict[str, OdometryErrors]:
        """The errors of `trajectories` (default: a snapshot of what was recorded so far)."""
        trajectories = trajectories or self.trajectories()
        truth = trajectories["truth"]
        out = {k: evaluate(trajectories[k], truth) for k in ESTIMATES}
        out["truth"] = evaluate(truth, truth)
        return out


def format_table(results: dict[str, OdometryErrors]) -> str:
    head = (
        f"{'odometry':16s} {'dist m':>8s} {'final m':>8s} {'final %':>8s} {'max m':>8s} "
        f"{'final yaw°':>10s} {'max yaw°':>9s} {'radius m':>9s}"
    )
    rows = [head]
    for key in ("truth", *ESTIMATES):
        e = results[key]
        rows.append(
            f"{key:16s} {e.distance:8.2f} {e.final_position_error:8.3f} "
            f"{e.final_position_error_percent:8.3f} {e.max_position_error:8.3f} "
            f"{math.degrees(e.final_yaw_error):10.2f} {math.degrees(e.max_yaw_error):9.2f} {e.radius:9.3f}"
        )
    return "\n".join(rows)


def as_dict(results: dict[str, OdometryErrors]) -> dict[str, dict[str, float]]:
    return {
        k: {
            "distance_m": e.distance,
            "final_position_error_m": e.final_position_error,
            "final_position_error_percent": e.final_position_error_percent,
            "max_position_error_m": e.max_position_error,
            "final_yaw_error_deg": math.degrees(e.final_yaw_error),
            "max_yaw_error_deg": math.degrees(e.max_yaw_error),
            "circle_radius_m": e.radius,
        }
        for k, e in results.items()
    }
