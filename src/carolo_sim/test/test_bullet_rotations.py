"""The simulator's per-message conversions with Bullet give what carolo_course.geometry gives."""
from __future__ import annotations

import math

import numpy as np
import pybullet as pb
import pytest
from carolo_course.geometry import quat_to_yaw, rpy_to_matrix, yaw_to_quat
from hypothesis import given
from hypothesis import strategies as st

ANGLE = st.floats(-math.pi, math.pi)


@given(ANGLE)
def test_bullet_yaw_quaternion_is_yaw_to_quat(yaw: float) -> None:
    assert pb.getQuaternionFromEuler((0.0, 0.0, yaw)) == pytest.approx(yaw_to_quat(yaw), abs=1e-12)


@given(ANGLE, st.floats(-1.5, 1.5), ANGLE)
def test_bullet_yaw_of_a_quaternion_is_quat_to_yaw(roll: float, pitch: float, yaw: float) -> None:
    q = pb.getQuaternionFromEuler((roll, pitch, yaw))
    assert pb.getEulerFromQuaternion(q)[2] == pytest.approx(quat_to_yaw(q), abs=1e-9)
    matrix = np.reshape(pb.getMatrixFromQuaternion(q), (3, 3))
    np.testing.assert_allclose(matrix, rpy_to_matrix(roll, pitch, yaw), atol=1e-9)
