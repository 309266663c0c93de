"""The odometry test's plots (the thesis's Figs. 6.1–6.9), ROS-free: encoder odometry and both EKFs,
each moved into the world by `align_at_start`, against the ground truth.

- odometry_xy.png: the trajectories from above;
- odometry_error.png: position and heading error over the distance driven."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from carolo_eval.odometry_eval import ErrorSeries, Trajectory, error_series
from carolo_eval.report import pyplot, save_figure

LABELS = {"encoder": "encoder odometry", "ekf_no_control": "EKF without cmd_vel", "ekf_control": "EKF with cmd_vel"}


def distance_driven(truth: Trajectory, t: np.ndarray) -> np.ndarray:
    """The truth's path length from its first sample up to each time t."""
    path = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(truth.x), np.diff(truth.y)))])
    return np.interp(t, truth.t, path)


def series(trajectories: dict[str, Trajectory]) -> dict[str, ErrorSeries]:
    """Per estimate of LABELS that was recorded: its aligned trajectory and errors against `truth`."""
    truth = trajectories["truth"]
    return {k: error_series(trajectories[k], truth) for k in LABELS if k in trajectories}


def write_odometry_plots(trajectories: dict[str, Trajectory], out_dir: Path) -> list[Path]:
    plt = pyplot()
    out_dir.mkdir(parents=True, exist_ok=True)
    truth, errors = trajectories["truth"], series(trajectories)
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot(truth.x, truth.y, "k-", lw=2, label="ground truth")
    for key, e in errors.items():
        ax.plot(e.aligned.x, e.aligned.y, lw=1, label=LABELS[key])
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("odometry aligned at the start against the truth")
    ax.legend(fontsize=8)
    xy = save_figure(fig, out_dir / "odometry_xy.png")
    fig, (pos, yaw) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for key, e in errors.items():
        d = distance_driven(truth, e.t)
        pos.plot(d, e.position, lw=1, label=LABELS[key])
        yaw.plot(d, np.degrees(e.yaw), lw=1, label=LABELS[key])
    pos.set_ylabel("position error [m]")
    yaw.set_ylabel("heading error [°]")
    yaw.set_xlabel("distance driven [m]")
    pos.legend(fontsize=8)
    err = save_figure(fig, out_dir / "odometry_error.png")
    return [xy, err]
