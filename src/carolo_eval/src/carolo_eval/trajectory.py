"""Absolute trajectory error (evo's APE on the translation part) of an estimated planar trajectory
against ground truth, free of ROS.

The estimate lives in its own frame (`map` of the SLAM, `odom` of the EKF), whose pose in the world
is unknown: the truth is interpolated at the estimate's stamps and the estimate is aligned to it by
the rigid motion (rotation and translation, no scale) that minimises the squared error, as `evo_ape
--align` does (Umeyama's method without scale)."""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Alignment:
    rotation: float                # rad
    translation: tuple[float, float]

    def apply(self, xy: np.ndarray) -> np.ndarray:
        c, s = math.cos(self.rotation), math.sin(self.rotation)
        return xy @ np.array([[c, s], [-s, c]]) + np.asarray(self.translation)


def interpolate(t_ref: np.ndarray, xy_ref: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """`xy_ref` (N×2, at increasing `t_ref`) linearly interpolated at `t`; and the mask of the stamps
    inside [t_ref[0], t_ref[-1]] (outside, no value is extrapolated)."""
    t = np.asarray(t, dtype=float)
    inside = (t >= t_ref[0]) & (t <= t_ref[-1]) if len(t_ref) else np.zeros(len(t), dtype=bool)
    if not inside.any():
        return np.zeros((0, 2)), inside
    ti = t[inside]
    return np.column_stack([np.interp(ti, t_ref, xy_ref[:, 0]), np.interp(ti, t_ref, xy_ref[:, 1])]), inside


def align_rigid(source: np.ndarray, target: np.ndarray) -> Alignment:
    """The rotation and translation taking `source` (N×2) closest to `target` in the least-squares
    sense (2-D Kabsch / Umeyama without scale)."""
    mu_s, mu_t = source.mean(axis=0), target.mean(axis=0)
    a, b = source - mu_s, target - mu_t
    cross = float(np.sum(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]))
    dot = float(np.sum(a[:, 0] * b[:, 0] + a[:, 1] * b[:, 1]))
    theta = math.atan2(cross, dot)
    c, s = math.cos(theta), math.sin(theta)
    rotated_mean = np.array([c * mu_s[0] - s * mu_s[1], s * mu_s[0] + c * mu_s[1]])
    return Alignment(theta, tuple(mu_t - rotated_mean))


@dataclass(frozen=True)
class TrajectoryError:
    rms: float                     # m, over the matched stamps after the alignment
    max: float
    samples: int
    alignment: Alignment
    errors: np.ndarray             # per matched stamp, m
    stamps: np.ndarray


def absolute_trajectory_error(t_est: np.ndarray, xy_est: np.ndarray, t_truth: np.ndarray,
                              xy_truth: np.ndarray, min_samples: int = 3) -> TrajectoryError | None:
    """The estimate's error against the truth at the estimate's stamps, after the best rigid
    alignment; None with fewer than `min_samples` stamps inside the truth's time span."""
    order = np.argsort(t_truth)
    t_truth, xy_truth = np.asarray(t_truth, dtype=float)[order], np.asarray(xy_truth, dtype=float)[order]
    truth_at, inside = interpolate(t_truth, xy_truth, t_est)
    if int(inside.sum()) < min_samples:
        return None
    est = np.asarray(xy_est, dtype=float)[inside]
    alignment = align_rigid(est, truth_at)
    errors = np.linalg.norm(alignment.apply(est) - truth_at, axis=1)
    return TrajectoryError(float(np.sqrt(np.mean(errors**2))), float(errors.max()), len(errors), alignment,
                           errors, np.asarray(t_est, dtype=float)[inside])
