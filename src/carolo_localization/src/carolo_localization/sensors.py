"""Turns odometry and IMU readings into filter measurements the way robot_localization configures them.

Each sensor has a 15-boolean mask in robot_localization's order (x y z roll pitch yaw vx vy vz vroll
vpitch vyaw ax ay az); only the planar variables are used. Non-finite fields are dropped one by one, a
frame the frame resolver does not know drops the part of the message given in it; every drop is
reported as a `Problem` the node logs (throttled) so bad input is visible but never fatal.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from carolo_course.geometry import matrix_to_yaw, wrap_angle

from carolo_localization.ekf import (
    RL_TO_STATE,
    RL_VARIABLES,
    VX,
    VY,
    VYAW,
    YAW,
    Measurement,
    X,
    Y,
)

GRAVITY = 9.80665

# A frame's pose in the base frame: (rotation 3x3, translation 3), or None when it is unknown.
FrameResolver = Callable[[str], "tuple[np.ndarray, np.ndarray] | None"]


@dataclass
class Problem:
    key: str  # stable identity for throttling, e.g. "odom0 frame"
    text: str


@dataclass
class Conversion:
    measurements: list[Measurement] = field(default_factory=list)
    problems: list[Problem] = field(default_factory=list)


@dataclass
class SensorConfig:
    name: str
    topic: str
    mask: Sequence[bool]
    differential: bool = False
    relative: bool = False
    pose_rejection_threshold: float = math.inf
    twist_rejection_threshold: float = math.inf
    linear_acceleration_rejection_threshold: float = math.inf
    remove_gravitational_acceleration: bool = False
    queue_size: int = 10

    def fused(self, *rl_indices: int) -> list[int]:
        return [i for i in rl_indices if self.mask[i]]


def _valid_quaternion(q: Sequence[float]) -> bool:
    return all(math.isfinite(c) for c in q) and sum(c * c for c in q) > 1e-12


def _rotate_cov3(rotation: np.ndarray, cov9: Sequence[float]) -> np.ndarray:
    return _rotate_covariance(rotation, np.asarray(cov9, dtype=float).reshape(3, 3))


def _row_variance(rotation: np.ndarray, r: Sequence[float], cov9: Sequence[float], row: int) -> float:
    """(R C R^T)[row, row] of a 3x3 covariance, with R's row `row` given as floats (r); the general path
    when an entry is not finite."""
    if not math.isfinite(sum(cov9)):
        return float(_rotate_cov3(rotation, cov9)[row, row])
    r0, r1, r2 = r
    c = cov9
    return (
        r0 * (r0 * c[0] + r1 * c[1] + r2 * c[2])
        + r1 * (r0 * c[3] + r1 * c[4] + r2 * c[5])
        + r2 * (r0 * c[6] + r1 * c[7] + r2 * c[8])
    )


def _quat_matrix(q: Sequence[float]) -> np.ndarray:
    """quat_to_matrix of a valid quaternion (x, y, z, w) without scipy (normalised like it)."""
    return np.array(_quat_rows(q))


def _quat_rows(q: Sequence[float]) -> tuple[tuple[float, float, float], ...]:
    """_quat_matrix's rows as float tuples."""
    x, y, z, w = (float(c) for c in q)
    n = math.sqrt(x * x + y * y + z * z + w * w)
    x, y, z, w = x / n, y / n, z / n, w / n
    return (
        (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w)),
        (2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w)),
        (2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y)),
    )


# Below this distance of |R[2, 0]| from 1 (pitch near +-90 deg) the yaw is left to scipy's gimbal-lock rule.
_GIMBAL_MARGIN = 1e-6


def _matrix_yaw(rotation: np.ndarray) -> float:
    """matrix_to_yaw (first z-y'-x'' Euler angle) without scipy away from gimbal lock."""
    if 1.0 - abs(float(rotation[2, 0])) < _GIMBAL_MARGIN:
        return matrix_to_yaw(rotation)
    return math.atan2(float(rotation[1, 0]), float(rotation[0, 0]))


def _dot3(a: Sequence[float], b: Sequence[float]) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _rotate_covariance(rotation: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """R C R^T; a variance that depends on a non-finite input entry comes out NaN (so it is dropped)."""
    bad = ~np.isfinite(cov)
    if not bad.any():
        return rotation @ cov @ rotation.T
    bad_rows = bad.any(axis=0) | bad.any(axis=1)
    clean = np.where(bad_rows[:, None] | bad_rows[None, :], 0.0, cov)
    out = rotation @ clean @ rotation.T
    dependent = (np.abs(rotation[:, bad_rows]) > 1e-12).any(axis=1)
    out[dependent, :] = 0.0
    out[:, dependent] = 0.0
    out[dependent, dependent] = math.nan
    return out


# Planar variables: robot_localization index → (state index, index in a 6x6 pose/twist covariance).
_POSE_FIELDS = {0: (X, 0), 1: (Y, 1), 5: (YAW, 5)}
_TWIST_FIELDS = {6: (VX, 0), 7: (VY, 1), 11: (VYAW, 5)}


def _measurement(
    source: str,
    stamp: float,
    values: dict[int, float],
    cov: np.ndarray,
    cov_index: dict[int, int],
    threshold: float,
    problems: list[Problem],
) -> Measurement | None:
    """Build a measurement of the finite fields; each non-finite value or variance is dropped and reported."""
    keep = []
    for rl, value in values.items():
        var = cov[cov_index[rl], cov_index[rl]]
        if not math.isfinite(value) or not math.isfinite(var):
            problems.append(
                Problem(
                    f"{source} {RL_VARIABLES[rl]} nonfinite",
                    f"{source}: {RL_VARIABLES[rl]} = {value}, variance {var}: non-finite field dropped",
                )
            )
        else:
            keep.append(rl)
    if not keep:
        return None
    ci = [cov_index[rl] for rl in keep]
    sub = cov[ci][:, ci]
    if not np.isfinite(sub).all():
        sub = np.diag(np.diagonal(sub))
    return Measurement(
        stamp,
        source,
        np.array([RL_TO_STATE[rl] for rl in keep]),
        np.array([values[rl] for rl in keep]),
        sub,
        threshold,
    )


_STATE_INDEX = {rl: np.array([state]) for rl, state in RL_TO_STATE.items()}


def _scalar_measurement(
    source: str, stamp: float, rl: int, value: float, var: float, threshold: float, problems: list[Problem]
) -> Measurement | None:
    """_measurement of one field (robot_localization index rl) with its variance."""
    if not math.isfinite(value) or not math.isfinite(var):
        problems.append(
            Problem(
                f"{source} {RL_VARIABLES[rl]} nonfinite",
                f"{source}: {RL_VARIABLES[rl]} = {value}, variance {var}: non-finite field dropped",
            )
        )
        return None
    return Measurement(stamp, source, _STATE_INDEX[rl], np.array([value]), np.array([[var]]), threshold)


class OdometryConverter:
    """nav_msgs/Odometry: pose in `world_frame`, twist in the child frame (resolved to the base frame)."""

    def __init__(self, config: SensorConfig, world_frame: str, frames: FrameResolver) -> None:
        self.config = config
        self.world_frame = world_frame
        self.frames = frames
        self._first_pose: tuple[float, float, float] | None = None
        self._previous_pose: tuple[float, tuple[float, float, float], np.ndarray] | None = None
        self._pose_fields = config.fused(0, 1, 5)
        self._twist_fields = config.fused(6, 7, 11)
        # Rows of the 6x6 twist (vx vy vz wx wy wz) that the fused fields are, and their state indices.
        self._twist_rows = np.array([_TWIST_FIELDS[rl][1] for rl in self._twist_fields]) if self._twist_fields else None
        self._twist_state = np.array([_TWIST_FIELDS[rl][0] for rl in self._twist_fields])
        # The twist transforms of the last resolved frame (the resolver returns the same pose object).
        self._twist_frame: tuple[object, np.ndarray, np.ndarray] | None = None

    def convert(
        self,
        stamp: float,
        frame_id: str,
        child_frame_id: str,
        position: Sequence[float],
        orientation: Sequence[float],
        pose_covariance: Sequence[float],
        linear: Sequence[float],
        angular: Sequence[float],
        twist_covariance: Sequence[float],
    ) -> Conversion:
        out = Conversion()
        name = self.config.name
        if self._pose_fields:
            if frame_id != self.world_frame:
                out.problems.append(
                    Problem(
                        f"{name} pose frame {frame_id}",
                        f"{name}: pose in unknown frame '{frame_id}' (expected world_frame "
                        f"'{self.world_frame}'): pose dropped",
                    )
                )
            else:
                self._convert_pose(stamp, position, orientation, pose_covariance, out)
        if self._twist_fields:
            self._convert_twist(stamp, child_frame_id, linear, angular, twist_covariance, out)
        return out

    def _convert_pose(
        self,
        stamp: float,
        position: Sequence[float],
        orientation: Sequence[float],
        pose_covariance: Sequence[float],
        out: Conversion,
    ) -> None:
        name = self.config.name
        yaw = _matrix_yaw(_quat_matrix(orientation)) if _valid_quaternion(orientation) else math.nan
        pose = (float(position[0]), float(position[1]), yaw)
        cov = np.asarray(pose_covariance, dtype=float).reshape(6, 6)
        if self.config.relative:
            if self._first_pose is None:
                if not all(math.isfinite(v) for v in pose):
                    out.problems.append(
                        Problem(f"{name} pose nonfinite", f"{name}: non-finite first pose {pose}: dropped")
                    )
                    return
                self._first_pose = pose
            pose = _relative(self._first_pose, pose)
        if self.config.differential:
            self._convert_differential(stamp, pose, cov, out)
            return
        values = {rl: pose[{0: 0, 1: 1, 5: 2}[rl]] for rl in self._pose_fields}
        m = _measurement(
            f"{name} pose",
            stamp,
            values,
            cov,
            {rl: _POSE_FIELDS[rl][1] for rl in values},
            self.config.pose_rejection_threshold,
            out.problems,
        )
        if m is not None:
            out.measurements.append(m)

    def _convert_differential(
        self, stamp: float, pose: tuple[float, float, float], cov: np.ndarray, out: Conversion
    ) -> None:
        """robot_localization's differential mode: consecutive poses become a body-frame velocity."""
        if not all(math.isfinite(v) for v in pose):
            out.problems.append(
                Problem(
                    f"{self.config.name} pose nonfinite",
                    f"{self.config.name}: non-finite pose {pose}: dropped",
                )
            )
            return
        previous = self._previous_pose
        self._previous_pose = (stamp, pose, cov)
        if previous is None or stamp <= previous[0]:
            return
        dt = stamp - previous[0]
        dx, dy, dyaw = _relative(previous[1], pose)
        twist = {6: dx / dt, 7: dy / dt, 11: dyaw / dt}
        values = {rl + 6: twist[rl + 6] for rl in (0, 1, 5) if self.config.mask[rl]}
        # Independent pose errors add; the difference is expressed in the previous body frame.
        c, s = math.cos(previous[1][2]), math.sin(previous[1][2])
        rot = np.eye(6)
        rot[:2, :2] = [[c, s], [-s, c]]
        tcov = rot @ (cov + previous[2]) @ rot.T / (dt * dt)
        m = _measurement(
            f"{self.config.name} pose",
            stamp,
            values,
            tcov,
            {rl: _TWIST_FIELDS[rl][1] for rl in values},
            self.config.pose_rejection_threshold,
            out.problems,
        )
        if m is not None:
            out.measurements.append(m)

    def _convert_twist(
        self,
        stamp: float,
        child_frame_id: str,
        linear: Sequence[float],
        angular: Sequence[float],
        twist_covariance: Sequence[float],
        out: Conversion,
    ) -> None:
        name = self.config.name
        frame = self.frames(child_frame_id)
        if frame is None:
            out.problems.append(
                Problem(
                    f"{name} twist frame {child_frame_id}",
                    f"{name}: twist in unknown frame '{child_frame_id}' "
                    "(no transform to the base frame): twist dropped",
                )
            )
            return
        transform, rot6 = self._twist_transforms(frame)
        raw = np.array([*linear, *angular], dtype=float)
        if self._twist_rows is not None and math.isfinite(raw.sum()) and math.isfinite(sum(twist_covariance)):
            m = self._finite_twist(stamp, transform, rot6, raw, twist_covariance)
            if m is not None:
                out.measurements.append(m)
                return
        moved = _transform_finite(transform, raw)
        velocity, omega = moved[:3], moved[3:]
        cov = _rotate_covariance(rot6, np.asarray(twist_covariance, dtype=float).reshape(6, 6))
        twist = {6: velocity[0], 7: velocity[1], 11: omega[2]}
        values = {rl: float(twist[rl]) for rl in self._twist_fields}
        m = _measurement(
            f"{name} twist",
            stamp,
            values,
            cov,
            {rl: _TWIST_FIELDS[rl][1] for rl in values},
            self.config.twist_rejection_threshold,
            out.problems,
        )
        if m is not None:
            out.measurements.append(m)


    def _finite_twist(
        self, stamp: float, transform: np.ndarray, rot6: np.ndarray, raw: np.ndarray, twist_covariance: Sequence[float]
    ) -> Measurement | None:
        """The twist measurement when every input is finite (the usual case: the general path's arithmetic
        without its per-field bookkeeping); None if a result is not finite (the general path reports it)."""
        rows = self._twist_rows
        values = (transform @ raw)[rows]
        cov = rot6 @ np.asarray(twist_covariance, dtype=float).reshape(6, 6) @ rot6.T
        sub = cov[rows][:, rows]
        if not (np.isfinite(values).all() and np.isfinite(sub).all()):
            return None
        name = self.config.name
        return Measurement(
            stamp, f"{name} twist", self._twist_state, values, sub, self.config.twist_rejection_threshold
        )

    def _twist_transforms(self, frame: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """The 6x6 twist transform and the 6x6 rotation of a frame pose, kept for the next message."""
        cached = self._twist_frame
        if cached is not None and cached[0] is frame:
            return cached[1], cached[2]
        rotation, translation = frame
        # Rigid body: the sensor point moves with v_base + omega x r, so remove the lever-arm term:
        # v_base = R v + [r]x R omega, omega_base = R omega.
        transform = np.zeros((6, 6))
        transform[:3, :3] = rotation
        transform[:3, 3:] = _skew(translation) @ rotation
        transform[3:, 3:] = rotation
        rot6 = np.zeros((6, 6))
        rot6[:3, :3] = rotation
        rot6[3:, 3:] = rotation
        self._twist_frame = (frame, transform, rot6)
        return transform, rot6


class ImuConverter:
    """sensor_msgs/Imu in its own frame: yaw (orientation), yaw rate and planar linear acceleration.

    Yaw and yaw rate, the fields the deployed configuration fuses at the IMU's rate, are computed in
    plain floats from the rows of the mount rotation they need (numpy's per-call cost on 3-vectors is
    many times the arithmetic); gimbal lock and non-finite input take the matrix path.
    """

    def __init__(self, config: SensorConfig, frames: FrameResolver) -> None:
        self.config = config
        self.frames = frames
        self._first_yaw: float | None = None
        self._previous_yaw: tuple[float, float, float] | None = None
        # The mount rotation's rows as floats, for the last resolved frame (the resolver returns the same object).
        self._mount_rows: tuple[object, tuple[tuple[float, float, float], ...]] | None = None
        self._accel_fields = config.fused(12, 13)

    def _rows(self, frame: tuple[np.ndarray, np.ndarray]) -> tuple[tuple[float, float, float], ...]:
        cached = self._mount_rows
        if cached is None or cached[0] is not frame:
            cached = (frame, tuple(tuple(row) for row in frame[0].tolist()))
            self._mount_rows = cached
        return cached[1]

    def convert(
        self,
        stamp: float,
        frame_id: str,
        orientation: Sequence[float],
        orientation_covariance: Sequence[float],
        angular_velocity: Sequence[float],
        angular_velocity_covariance: Sequence[float],
        linear_acceleration: Sequence[float],
        linear_acceleration_covariance: Sequence[float],
    ) -> Conversion:
        out = Conversion()
        name = self.config.name
        frame = self.frames(frame_id)
        if frame is None:
            out.problems.append(
                Problem(
                    f"{name} frame {frame_id}",
                    f"{name}: IMU message in unknown frame '{frame_id}' "
                    "(no transform to the base frame): dropped",
                )
            )
            return out
        mount = frame[0]  # rotation of the IMU frame in the base frame
        rows = self._rows(frame)
        mask = self.config.mask
        # orientation_covariance[0] == -1 is the sensor_msgs/Imu convention for "no orientation".
        has_orientation = orientation_covariance[0] != -1.0
        world_imu = _quat_rows(orientation) if _valid_quaternion(orientation) else None
        if mask[5] and has_orientation:
            self._orientation(stamp, world_imu, mount, rows, orientation_covariance, out)
        if mask[11] and angular_velocity_covariance[0] != -1.0:
            if all(math.isfinite(c) for c in angular_velocity):
                yaw_rate = _dot3(rows[2], angular_velocity)
            else:
                yaw_rate = float(_transform_finite(mount, np.asarray(angular_velocity, dtype=float))[2])
            m = _scalar_measurement(
                f"{name} twist",
                stamp,
                11,
                yaw_rate,
                _row_variance(mount, rows[2], angular_velocity_covariance, 2),
                self.config.twist_rejection_threshold,
                out.problems,
            )
            if m is not None:
                out.measurements.append(m)
        if self._accel_fields and linear_acceleration_covariance[0] != -1.0:
            self._acceleration(
                stamp,
                None if world_imu is None else np.array(world_imu),
                mount,
                linear_acceleration,
                linear_acceleration_covariance,
                self._accel_fields,
                out,
            )
        return out

    def _orientation(
        self,
        stamp: float,
        world_imu: tuple[tuple[float, float, float], ...] | None,
        mount: np.ndarray,
        rows: tuple[tuple[float, float, float], ...],
        covariance: Sequence[float],
        out: Conversion,
    ) -> None:
        name = self.config.name
        yaw = _base_yaw(world_imu, mount, rows[0]) if world_imu is not None else math.nan
        var = _row_variance(mount, rows[2], covariance, 2)
        if self.config.relative and math.isfinite(yaw):
            if self._first_yaw is None:
                self._first_yaw = yaw
            yaw = wrap_angle(yaw - self._first_yaw)
        if self.config.differential:
            previous = self._previous_yaw
            if math.isfinite(yaw):
                self._previous_yaw = (stamp, yaw, var)
            if previous is None or not math.isfinite(yaw) or stamp <= previous[0]:
                return
            dt = stamp - previous[0]
            m = _scalar_measurement(
                f"{name} pose",
                stamp,
                11,
                wrap_angle(yaw - previous[1]) / dt,
                (var + previous[2]) / (dt * dt),
                self.config.pose_rejection_threshold,
                out.problems,
            )
        else:
            m = _scalar_measurement(
                f"{name} pose", stamp, 5, yaw, var, self.config.pose_rejection_threshold, out.problems
            )
        if m is not None:
            out.measurements.append(m)

    def _acceleration(
        self,
        stamp: float,
        world_imu: np.ndarray | None,
        mount: np.ndarray,
        linear_acceleration: Sequence[float],
        covariance: Sequence[float],
        fields: list[int],
        out: Conversion,
    ) -> None:
        name = self.config.name
        accel = np.asarray(linear_acceleration, dtype=float)
        if self.config.remove_gravitational_acceleration:
            if world_imu is None:
                out.problems.append(
                    Problem(
                        f"{name} gravity",
                        f"{name}: no valid orientation to remove gravity: acceleration dropped",
                    )
                )
                return
            # A resting accelerometer reads +g along the world's up axis (specific force).
            accel = accel - world_imu.T @ np.array([0.0, 0.0, GRAVITY])
        base_accel = _transform_finite(mount, accel)
        cov3 = _rotate_cov3(mount, covariance)
        full = np.zeros((6, 6))
        full[:2, :2] = cov3[:2, :2]
        values = {rl: float(base_accel[rl - 12]) for rl in fields}
        m = _measurement(
            f"{name} acceleration",
            stamp,
            values,
            full,
            {12: 0, 13: 1},
            self.config.linear_acceleration_rejection_threshold,
            out.problems,
        )
        if m is not None:
            out.measurements.append(m)


def _base_yaw(
    world_imu: tuple[tuple[float, float, float], ...], mount: np.ndarray, mount_row0: Sequence[float]
) -> float:
    """_matrix_yaw(R_world_imu R_mount^T): its first column is R_world_imu's rows dotted with the mount's
    first row; the whole product only at gimbal lock."""
    r20 = _dot3(world_imu[2], mount_row0)
    if 1.0 - abs(r20) < _GIMBAL_MARGIN:
        return matrix_to_yaw(np.array(world_imu) @ mount.T)
    return math.atan2(_dot3(world_imu[1], mount_row0), _dot3(world_imu[0], mount_row0))


def _skew(v: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _transform_finite(matrix: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """matrix @ vector where an output is NaN only if it depends on a non-finite input component."""
    bad = ~np.isfinite(vector)
    if not bad.any():
        return matrix @ vector
    out = matrix @ np.where(bad, 0.0, vector)
    out[(np.abs(matrix[:, bad]) > 1e-12).any(axis=1)] = math.nan
    return out


def _relative(
    origin: tuple[float, float, float], pose: tuple[float, float, float]
) -> tuple[float, float, float]:
    """pose expressed in the frame of origin (planar)."""
    c, s = math.cos(origin[2]), math.sin(origin[2])
    dx, dy = pose[0] - origin[0], pose[1] - origin[1]
    return (c * dx + s * dy, -s * dx + c * dy, wrap_angle(pose[2] - origin[2]))
