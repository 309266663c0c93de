"""Rigid-transform helpers on scipy's Rotation: 4×4 homogeneous matrices, quaternions ordered
(x, y, z, w) as ROS (and scipy) order them, roll-pitch-yaw as URDF and tf define them (fixed axes
x, y, z: R = Rz(yaw) · Ry(pitch) · Rx(roll)), angles in radians."""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

Quaternion = tuple[float, float, float, float]


def wrap_angle(angle: float) -> float:
    """The angle in [-pi, pi]."""
    return math.remainder(angle, 2.0 * math.pi)


def quat_to_matrix(q: Sequence[float] | np.ndarray) -> np.ndarray:
    """3×3 rotation matrix of the quaternion (x, y, z, w); normalises it."""
    return Rotation.from_quat(q).as_matrix()


def matrix_to_quat(R: np.ndarray) -> Quaternion:
    """The quaternion (x, y, z, w) with w >= 0 of the rotation part of a 3×3 or 4×4 matrix."""
    q = Rotation.from_matrix(np.asarray(R)[:3, :3]).as_quat()
    # q and -q are the same rotation: one sign, so equal rotations give equal quaternions
    if q[3] < 0:
        q = -q
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])


def yaw_to_quat(yaw: float) -> Quaternion:
    """The quaternion (x, y, z, w) of a rotation by yaw about z: (0, 0, sin(yaw/2), cos(yaw/2))."""
    q = Rotation.from_euler("z", yaw).as_quat()
    return float(q[0]), float(q[1]), float(q[2]), float(q[3])


def quat_to_yaw(q: Sequence[float] | np.ndarray) -> float:
    """The yaw of the quaternion (x, y, z, w): the first of its z-y'-x'' (tf's) Euler angles.

    The closed form rather than scipy's Rotation: it runs per odometry sample in road detection and
    the PoseFinder, where Rotation costs about 24 µs against 0.5 µs."""
    x, y, z, w = (float(v) for v in q)
    return math.atan2(2.0 * (w * z + x * y), w * w + x * x - y * y - z * z)  # any norm, as Rotation


def matrix_to_yaw(R: np.ndarray) -> float:
    """The yaw of a rotation matrix (3×3 or 4×4): the first of its z-y'-x'' Euler angles."""
    return float(Rotation.from_matrix(np.asarray(R)[:3, :3]).as_euler("ZYX")[0])


def rpy_to_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """3×3 rotation matrix of URDF roll-pitch-yaw (about the fixed axes x, then y, then z)."""
    return Rotation.from_euler("xyz", [roll, pitch, yaw]).as_matrix()


def transform(pos: Sequence[float] | np.ndarray, quat: Sequence[float] | np.ndarray) -> np.ndarray:
    """4×4 homogeneous transform of a position and a quaternion (x, y, z, w)."""
    T = np.eye(4)
    T[:3, :3] = quat_to_matrix(quat)
    T[:3, 3] = pos
    return T


def planar(x: float, y: float, yaw: float, z: float = 0.0) -> np.ndarray:
    """4×4 homogeneous transform of a planar pose (rotation about z) at height z."""
    T = np.eye(4)
    T[:3, :3] = Rotation.from_euler("z", yaw).as_matrix()
    T[:3, 3] = (x, y, z)
    return T


def planar_pose(x: float, y: float, yaw: float) -> np.ndarray:
    """The planar homogeneous transform (3×3) of a pose x, y, yaw."""
    # per point of a trajectory and per camera frame: two cosines beat a Rotation object (~20 µs)
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, x], [s, c, y], [0.0, 0.0, 1.0]])
