"""carolo_course.geometry against independent references: rotation matrices built by hand from
cosines and sines, and round trips over random angles (hypothesis)."""
from __future__ import annotations

import math

import numpy as np
import pytest
from carolo_course.geometry import (
    matrix_to_quat,
    matrix_to_yaw,
    planar,
    planar_pose,
    quat_to_matrix,
    quat_to_yaw,
    rpy_to_matrix,
    transform,
    wrap_angle,
    yaw_to_quat,
)
from hypothesis import assume, given
from hypothesis import strategies as st

ANGLE = st.floats(-4 * math.pi, 4 * math.pi, allow_nan=False)
# pitch away from ±90°, where roll and yaw are not unique
PITCH = st.floats(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3)
UNIT = st.floats(-1.0, 1.0)


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def axis_angle_quat(axis: np.ndarray, angle: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by angle about a unit axis (the textbook definition)."""
    x, y, z = axis * math.sin(angle / 2)
    return x, y, z, math.cos(angle / 2)


def test_elementary_quaternions_give_the_hand_built_matrices() -> None:
    a = 0.7
    for axis, reference in ((np.array([1.0, 0, 0]), rot_x), (np.array([0, 1.0, 0]), rot_y),
                            (np.array([0, 0, 1.0]), rot_z)):
        np.testing.assert_allclose(quat_to_matrix(axis_angle_quat(axis, a)), reference(a), atol=1e-12)


def test_quaternion_order_is_x_y_z_w() -> None:
    np.testing.assert_allclose(quat_to_matrix((0.0, 0.0, 0.0, 1.0)), np.eye(3))
    # 180° about x: (1, 0, 0, 0) in ROS order
    np.testing.assert_allclose(quat_to_matrix((1.0, 0.0, 0.0, 0.0)), np.diag([1.0, -1.0, -1.0]), atol=1e-12)
    assert yaw_to_quat(math.pi / 2) == pytest.approx((0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)))


def test_known_values() -> None:
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(-0.25) == -0.25
    assert abs(wrap_angle(math.pi)) == pytest.approx(math.pi)
    # the camera's optical frame in its link (URDF convention: z forward, x right, y down)
    optical = rpy_to_matrix(-math.pi / 2, 0.0, -math.pi / 2)
    np.testing.assert_allclose(optical @ [0, 0, 1], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(optical @ [1, 0, 0], [0, -1, 0], atol=1e-12)
    np.testing.assert_allclose(optical @ [0, 1, 0], [0, 0, -1], atol=1e-12)


@given(ANGLE, PITCH, ANGLE)
def test_rpy_is_yaw_then_pitch_then_roll_about_fixed_axes(roll: float, pitch: float, yaw: float) -> None:
    np.testing.assert_allclose(rpy_to_matrix(roll, pitch, yaw), rot_z(yaw) @ rot_y(pitch) @ rot_x(roll), atol=1e-12)


@given(ANGLE, PITCH, ANGLE)
def test_matrix_quaternion_round_trip(roll: float, pitch: float, yaw: float) -> None:
    R = rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)
    q = matrix_to_quat(R)
    assert q[3] >= 0.0 and math.isclose(sum(c * c for c in q), 1.0, rel_tol=1e-12)
    np.testing.assert_allclose(quat_to_matrix(q), R, atol=1e-12)
    assert math.isclose(math.cos(quat_to_yaw(q) - yaw), 1.0, abs_tol=1e-12)
    assert math.isclose(math.cos(matrix_to_yaw(R) - yaw), 1.0, abs_tol=1e-12)


@given(ANGLE)
def test_yaw_quaternion_round_trip(yaw: float) -> None:
    q = yaw_to_quat(yaw)
    assert q == pytest.approx(axis_angle_quat(np.array([0.0, 0.0, 1.0]), yaw), abs=1e-15)
    back = quat_to_yaw(q)
    assert -math.pi <= back <= math.pi and math.isclose(math.cos(back - yaw), 1.0, abs_tol=1e-12)
    np.testing.assert_allclose(quat_to_matrix(q), rot_z(yaw), atol=1e-12)


@given(UNIT, UNIT, UNIT, st.floats(0.0, 1.0), st.floats(0.1, 10.0))
def test_unnormalised_quaternions_are_normalised(x: float, y: float, z: float, w: float, scale: float) -> None:
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if n < 1e-3:
        return
    unit = (x / n, y / n, z / n, w / n)
    np.testing.assert_allclose(quat_to_matrix([scale * c for c in unit]), quat_to_matrix(unit), atol=1e-12)


@given(ANGLE)
def test_wrap_angle_is_the_same_direction_within_pi(a: float) -> None:
    w = wrap_angle(a)
    assert -math.pi <= w <= math.pi
    assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-12) and math.sin(w) == pytest.approx(math.sin(a), abs=1e-12)


@given(st.floats(-5, 5), st.floats(-5, 5), ANGLE)
def test_homogeneous_transforms(x: float, y: float, yaw: float) -> None:
    T = transform((x, y, 0.3), yaw_to_quat(yaw))
    np.testing.assert_allclose(T, planar(x, y, yaw, 0.3), atol=1e-12)
    np.testing.assert_allclose(T[:3, :3], rot_z(yaw), atol=1e-12)
    P = planar_pose(x, y, yaw)
    np.testing.assert_allclose(P[:2, :2], rot_z(yaw)[:2, :2], atol=1e-12)
    np.testing.assert_allclose(P @ [1.0, 0.0, 1.0], [x + math.cos(yaw), y + math.sin(yaw), 1.0], atol=1e-12)


@given(st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0), st.floats(-1.0, 1.0))
def test_closed_form_yaw_is_the_heading_of_the_rotated_x_axis(x: float, y: float, z: float, w: float) -> None:
    """Against scipy's rotation of the x axis, for any norm; where that axis stands vertical (pitch ±90°,
    gimbal lock) no heading is defined and any Euler convention picks a yaw arbitrarily."""
    from scipy.spatial.transform import Rotation

    assume(math.sqrt(x * x + y * y + z * z + w * w) > 1e-3)  # no rotation defined
    axis = Rotation.from_quat([x, y, z, w]).apply([1.0, 0.0, 0.0])
    assume(math.hypot(axis[0], axis[1]) > 1e-6)
    reference = math.atan2(axis[1], axis[0])
    assert math.isclose(math.cos(quat_to_yaw((x, y, z, w)) - reference), 1.0, abs_tol=1e-9)


@given(ANGLE, st.floats(-1.5, 1.5), ANGLE)
def test_closed_form_yaw_equals_scipys_euler_yaw_away_from_gimbal_lock(roll: float, pitch: float, yaw: float) -> None:
    from scipy.spatial.transform import Rotation

    q = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_quat()
    assert math.isclose(math.cos(quat_to_yaw(q) - yaw), 1.0, abs_tol=1e-9)
