"""Sensor conversion: masks, frames, non-finite fields, IMU mounting and gravity, relative/differential."""

from __future__ import annotations

import math

import numpy as np
import pytest
from carolo_course.geometry import matrix_to_yaw, quat_to_matrix
from carolo_localization.ekf import AX, AY, VX, VY, VYAW, YAW, X, Y
from carolo_localization.sensors import GRAVITY, ImuConverter, OdometryConverter, SensorConfig
from scipy.spatial.transform import Rotation


def mask(*names: str) -> list[bool]:
    order = [
        "x",
        "y",
        "z",
        "roll",
        "pitch",
        "yaw",
        "vx",
        "vy",
        "vz",
        "vroll",
        "vpitch",
        "vyaw",
        "ax",
        "ay",
        "az",
    ]
    return [n in names for n in order]


def quat_yaw(yaw: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def quat_axis(axis: np.ndarray, angle: float) -> tuple[float, float, float, float]:
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    s = math.sin(angle / 2)
    return (a[0] * s, a[1] * s, a[2] * s, math.cos(angle / 2))


def rot_z(yaw: float) -> np.ndarray:
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


IDENTITY = (np.eye(3), np.zeros(3))
COV6 = list(np.diag([0.01, 0.02, 1.0, 1.0, 1.0, 0.03]).reshape(-1))


def frames(table: dict) -> callable:
    return lambda f: table.get(f)


def odom_convert(
    conv: OdometryConverter,
    stamp: float = 1.0,
    pose=(1.0, 2.0, 0.3),
    twist=(0.5, 0.0, 0.2),
    frame: str = "odom",
    child: str = "base_footprint",
):
    return conv.convert(
        stamp,
        frame,
        child,
        (pose[0], pose[1], 0.0),
        quat_yaw(pose[2]),
        COV6,
        (twist[0], twist[1], 0.0),
        (0.0, 0.0, twist[2]),
        COV6,
    )


def test_odometry_mask_selects_twist_variables() -> None:
    conv = OdometryConverter(
        SensorConfig("odom0", "encoder_odom", mask("vx", "vy", "vyaw")),
        "odom",
        frames({"base_footprint": IDENTITY}),
    )
    out = odom_convert(conv)
    assert not out.problems
    assert len(out.measurements) == 1
    m = out.measurements[0]
    assert m.source == "odom0 twist"
    assert list(m.indices) == [VX, VY, VYAW]
    np.testing.assert_allclose(m.values, [0.5, 0.0, 0.2])
    np.testing.assert_allclose(np.diagonal(m.covariance), [0.01, 0.02, 0.03])


def test_odometry_pose_in_world_frame() -> None:
    conv = OdometryConverter(SensorConfig("odom0", "t", mask("x", "y", "yaw")), "odom", frames({}))
    m = odom_convert(conv).measurements[0]
    assert list(m.indices) == [X, Y, YAW]
    np.testing.assert_allclose(m.values, [1.0, 2.0, 0.3])


def test_unknown_frames_are_dropped_naming_the_frame() -> None:
    conv = OdometryConverter(SensorConfig("odom0", "t", mask("x", "vx")), "odom", frames({}))
    out = odom_convert(conv, frame="map", child="wheel_frame")
    assert not out.measurements
    texts = " ".join(p.text for p in out.problems)
    assert "'map'" in texts and "'wheel_frame'" in texts
    imu = ImuConverter(SensorConfig("imu0", "imu/data", mask("yaw")), frames({}))
    out = imu.convert(0.0, "imu_lnk", quat_yaw(0.0), [0.01] * 9, (0, 0, 0), [0.01] * 9, (0, 0, 0), [0.01] * 9)
    assert not out.measurements and "'imu_lnk'" in out.problems[0].text


def test_nonfinite_fields_are_dropped_one_by_one() -> None:
    conv = OdometryConverter(
        SensorConfig("odom0", "t", mask("vx", "vy", "vyaw")), "odom", frames({"base_footprint": IDENTITY})
    )
    out = odom_convert(conv, twist=(math.nan, 0.0, math.inf))
    assert len(out.measurements) == 1
    assert list(out.measurements[0].indices) == [VY]
    assert {p.key for p in out.problems} == {"odom0 twist vx nonfinite", "odom0 twist vyaw nonfinite"}
    bad_cov = list(COV6)
    bad_cov[7] = math.nan  # variance of vy
    out = conv.convert(
        2.0, "odom", "base_footprint", (0, 0, 0), quat_yaw(0), COV6, (0.5, 0, 0), (0, 0, 0.1), bad_cov
    )
    assert list(out.measurements[0].indices) == [VX, VYAW]


def test_twist_in_offset_rotated_frame_is_moved_to_base() -> None:
    """A sensor 0.3 m ahead, rotated 90°: its own velocity includes the lever arm ω × r."""
    r = np.array([0.3, 0.0, 0.0])
    conv = OdometryConverter(
        SensorConfig("odom0", "t", mask("vx", "vy", "vyaw")),
        "odom",
        frames({"sensor": (rot_z(math.pi / 2), r)}),
    )
    v_base, omega = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 0.5])
    v_sensor_base = v_base + np.cross(omega, r)
    v_sensor = rot_z(math.pi / 2).T @ v_sensor_base  # expressed in the sensor's axes
    out = conv.convert(
        0.0, "odom", "sensor", (0, 0, 0), quat_yaw(0), COV6, tuple(v_sensor), (0, 0, 0.5), COV6
    )
    m = out.measurements[0]
    np.testing.assert_allclose(m.values, [1.0, 0.0, 0.5], atol=1e-12)
    # Rotating by 90° swaps the x and y variances.
    np.testing.assert_allclose(np.diagonal(m.covariance)[:2], [0.02, 0.01])


def test_relative_and_differential_pose() -> None:
    rel = OdometryConverter(
        SensorConfig("odom0", "t", mask("x", "y", "yaw"), relative=True), "odom", frames({})
    )
    first = odom_convert(rel, pose=(5.0, 5.0, math.pi / 2)).measurements[0]
    np.testing.assert_allclose(first.values, [0.0, 0.0, 0.0], atol=1e-12)
    second = odom_convert(rel, stamp=2.0, pose=(5.0, 6.0, math.pi / 2)).measurements[0]
    np.testing.assert_allclose(second.values, [1.0, 0.0, 0.0], atol=1e-12)  # 1 m straight ahead

    diff = OdometryConverter(
        SensorConfig("odom0", "t", mask("x", "y", "yaw"), differential=True), "odom", frames({})
    )
    assert not odom_convert(diff, stamp=1.0, pose=(0.0, 0.0, math.pi / 2)).measurements
    m = odom_convert(diff, stamp=1.5, pose=(0.0, 0.5, math.pi / 2 + 0.1)).measurements[0]
    assert list(m.indices) == [VX, VY, VYAW]
    np.testing.assert_allclose(m.values, [1.0, 0.0, 0.2], atol=1e-12)


def test_imu_mounting_yaw_rate_and_gravity() -> None:
    """IMU mounted upside down (180° about x) and yawed 90°; the body yaws at 0.4 rad/s, heading 0.5."""
    mount = rot_z(math.pi / 2) @ np.array([[1.0, 0, 0], [0, -1.0, 0], [0, 0, -1.0]])
    body_yaw = 0.5
    world_base = rot_z(body_yaw)
    world_imu = world_base @ mount
    w, x, y, z = _matrix_to_quaternion(world_imu)
    omega_imu = mount.T @ np.array([0.0, 0.0, 0.4])
    accel_base = np.array([0.3, -0.1, 0.0])
    specific_force_imu = mount.T @ (accel_base + world_base.T @ np.array([0.0, 0.0, GRAVITY]))
    cfg = SensorConfig(
        "imu0", "imu/data", mask("yaw", "vyaw", "ax", "ay"), remove_gravitational_acceleration=True
    )
    conv = ImuConverter(cfg, frames({"imu_link": (mount, np.zeros(3))}))
    out = conv.convert(
        0.0,
        "imu_link",
        (x, y, z, w),
        [0.01] * 9,
        tuple(omega_imu),
        [0.02] * 9,
        tuple(specific_force_imu),
        [0.03] * 9,
    )
    assert not out.problems
    by_source = {m.source: m for m in out.measurements}
    assert by_source["imu0 pose"].values[0] == pytest.approx(body_yaw)
    assert by_source["imu0 twist"].values[0] == pytest.approx(0.4)
    np.testing.assert_allclose(by_source["imu0 acceleration"].values, accel_base[:2], atol=1e-9)
    assert list(by_source["imu0 acceleration"].indices) == [AX, AY]


def test_imu_without_orientation_and_relative_yaw() -> None:
    cfg = SensorConfig("imu0", "imu/data", mask("yaw", "vyaw"), relative=True)
    conv = ImuConverter(cfg, frames({"imu_link": IDENTITY}))
    no_orientation = [-1.0] + [0.0] * 8
    out = conv.convert(
        0.0, "imu_link", (0, 0, 0, 0), no_orientation, (0, 0, 0.1), [0.01] * 9, (0, 0, 0), [0.0] * 9
    )
    assert [m.source for m in out.measurements] == ["imu0 twist"]
    assert not out.problems
    conv.convert(1.0, "imu_link", quat_yaw(2.0), [0.01] * 9, (0, 0, 0), [0.01] * 9, (0, 0, 0), [0.0] * 9)
    out = conv.convert(
        2.0, "imu_link", quat_yaw(2.3), [0.01] * 9, (0, 0, 0), [0.01] * 9, (0, 0, 0), [0.0] * 9
    )
    assert out.measurements[0].values[0] == pytest.approx(0.3)


def _matrix_to_quaternion(r: np.ndarray) -> tuple[float, float, float, float]:
    """(w, x, y, z) via the axis-angle of r (independent of the module's quaternion code)."""
    angle = math.acos(max(-1.0, min(1.0, (np.trace(r) - 1) / 2)))
    if abs(angle - math.pi) < 1e-6:
        axis = np.sqrt(np.maximum((np.diagonal(r) + 1) / 2, 0.0))
        # choose signs from the off-diagonal entries
        if r[0, 1] < 0:
            axis[1] = -axis[1]
        if r[0, 2] < 0:
            axis[2] = -axis[2]
    else:
        axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (2 * math.sin(angle))
    x, y, z, w = quat_axis(axis, angle)
    return w, x, y, z


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    return quat_to_matrix(rng.normal(size=4))


def test_imu_float_path_matches_the_rotation_matrices() -> None:
    """Yaw, yaw rate and their variances for random mounts and orientations against R_world_imu R_mountᵀ,
    R ω and R C Rᵀ built with scipy (carolo_course); near gimbal lock and with a NaN rate too."""
    rng = np.random.default_rng(8)
    config = SensorConfig("imu0", "imu/data", mask("yaw", "vyaw"))
    for k in range(300):
        mount = random_rotation(rng)
        conv = ImuConverter(config, frames({"imu_link": (mount, rng.normal(size=3))}))
        if k % 50 == 0:  # the base frame pitched by 90° (gimbal lock): R_world_imu = R_y(90°) R_mount
            world_imu = quat_to_matrix(quat_axis(np.array([0.0, 1.0, 0.0]), math.pi / 2)) @ mount
            q = Rotation.from_matrix(world_imu).as_quat()
        else:
            q = rng.normal(size=4)
        omega = rng.normal(size=3)
        if k % 7 == 0:
            omega[k % 3] = math.nan
        a = rng.normal(size=(3, 3))
        cov = a @ a.T
        out = conv.convert(1.0, "imu_link", tuple(q), list(cov.ravel()), tuple(omega), list(cov.ravel()),
                           (0, 0, 0), [0.0] * 9)  # fmt: skip
        by_index = {int(m.indices[0]): m for m in out.measurements}
        yaw_m = by_index[YAW]
        assert yaw_m.values[0] == pytest.approx(matrix_to_yaw(quat_to_matrix(q) @ mount.T), abs=1e-12)
        expected_cov = mount @ cov @ mount.T
        assert yaw_m.covariance[0, 0] == pytest.approx(expected_cov[2, 2], rel=1e-12)
        rate = (mount @ np.nan_to_num(omega))[2]
        if np.isfinite(omega).all():
            assert by_index[VYAW].values[0] == pytest.approx(rate, abs=1e-12)
            assert by_index[VYAW].covariance[0, 0] == pytest.approx(expected_cov[2, 2], rel=1e-12)
        else:  # the NaN component feeds the yaw rate of a random mount: dropped, named
            assert VYAW not in by_index and "vyaw = nan" in out.problems[0].text


def test_odometry_twist_path_matches_the_rigid_body_formula() -> None:
    """Random frames with a lever arm: v_base = R v + [r]× R ω, ω_base = R ω and R₆ C R₆ᵀ, the fused block."""
    rng = np.random.default_rng(9)
    for fields in (("vx", "vy", "vyaw"), ("vx", "vyaw"), ("vy",)):
        config = SensorConfig("odom0", "t", mask(*fields))
        for _ in range(50):
            rotation, lever = random_rotation(rng), rng.normal(size=3)
            conv = OdometryConverter(config, "odom", frames({"wheel": (rotation, lever)}))
            v, w = rng.normal(size=3), rng.normal(size=3)
            a = rng.normal(size=(6, 6))
            cov = a @ a.T
            out = conv.convert(1.0, "odom", "wheel", (0, 0, 0), quat_yaw(0), COV6, tuple(v), tuple(w),
                               list(cov.ravel()))  # fmt: skip
            (m,) = out.measurements
            skew = np.array([[0.0, -lever[2], lever[1]], [lever[2], 0.0, -lever[0]], [-lever[1], lever[0], 0.0]])
            twist_base = np.concatenate([rotation @ v + skew @ rotation @ w, rotation @ w])
            rot6 = np.kron(np.eye(2), rotation)
            rows = [{"vx": 0, "vy": 1, "vyaw": 5}[f] for f in fields]
            assert list(m.indices) == [{"vx": VX, "vy": VY, "vyaw": VYAW}[f] for f in fields]
            np.testing.assert_allclose(m.values, twist_base[rows], atol=1e-12)
            np.testing.assert_allclose(m.covariance, (rot6 @ cov @ rot6.T)[np.ix_(rows, rows)], atol=1e-12)
