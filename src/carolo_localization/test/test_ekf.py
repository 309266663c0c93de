"""The filter core against analytic motion, an independent linear Kalman filter, and its rules."""

from __future__ import annotations

import math

import numpy as np
import pytest
from carolo_localization.ekf import (
    AX,
    MAX_STAMP_AHEAD,
    STATE_SIZE,
    VX,
    VY,
    VYAW,
    YAW,
    ControlParams,
    FilterParams,
    LocalizationFilter,
    Measurement,
    PlanarEkf,
    X,
    Y,
    control_acceleration,
    wrap_angle,
)


def make_filter(**kw) -> LocalizationFilter:
    params = FilterParams(
        process_noise=kw.pop("process_noise", np.diag([1e-4] * 3 + [1e-3] * 3 + [1e-2] * 2)),
        initial_covariance=kw.pop("initial_covariance", np.eye(STATE_SIZE) * 1e-9),
        **kw,
    )
    return LocalizationFilter(params)


def vx_vyaw_control(deceleration: float, gain: float) -> ControlParams:
    """Control of vx and vyaw, timeout 0.3 s, acceleration limit 0.5; the given deceleration and gains."""
    return ControlParams(
        enabled=np.array([False, False, False, True, False, True, False, False]),
        timeout=0.3,
        acceleration_limits=np.full(STATE_SIZE, 0.5),
        deceleration_limits=np.full(STATE_SIZE, deceleration),
        acceleration_gains=np.full(STATE_SIZE, gain),
        deceleration_gains=np.full(STATE_SIZE, gain),
    )


def twist(
    stamp: float, vx: float, vyaw: float, var: float = 1e-4, source: str = "odom0 twist"
) -> Measurement:
    return Measurement(stamp, source, np.array([VX, VY, VYAW]), np.array([vx, 0.0, vyaw]), np.eye(3) * var)


def yaw_meas(stamp: float, yaw: float, var: float = 1e-4, threshold: float = math.inf) -> Measurement:
    return Measurement(
        stamp, "imu0 pose", np.array([YAW]), np.array([wrap_angle(yaw)]), np.array([[var]]), threshold
    )


def test_constant_velocity_matches_straight_line() -> None:
    f = make_filter()
    v, dt, steps = 0.8, 0.02, 500
    for k in range(steps + 1):
        f.enqueue(twist(k * dt, v, 0.0))
        f.update(k * dt)
    t = steps * dt
    assert f.ekf.state[X] == pytest.approx(v * t, abs=0.02)
    assert f.ekf.state[Y] == pytest.approx(0.0, abs=1e-6)
    assert f.ekf.state[VX] == pytest.approx(v, abs=1e-3)


def test_constant_turn_matches_circle() -> None:
    """Wheel twist + IMU yaw of a unicycle on a circle: the estimate stays on the analytic circle."""
    f = make_filter()
    v, w, dt = 0.5, 0.5, 0.01
    radius = v / w
    steps = int(round(2 * math.pi / w / dt))  # one full turn
    worst = 0.0
    for k in range(steps + 1):
        t = k * dt
        f.enqueue(twist(t, v, w))
        f.enqueue(yaw_meas(t, w * t))
        f.update(t)
        expected = np.array([radius * math.sin(w * t), radius * (1 - math.cos(w * t))])
        worst = max(worst, float(np.hypot(*(f.ekf.state[[X, Y]] - expected))))
    assert worst < 0.01 * radius
    assert abs(wrap_angle(f.ekf.state[YAW] - w * steps * dt)) < 1e-3
    # The estimated radius from the trajectory's speed and turn rate.
    assert f.ekf.state[VX] / f.ekf.state[VYAW] == pytest.approx(radius, rel=1e-3)


def _reference_kf_step(
    x: np.ndarray, p: np.ndarray, a: np.ndarray, q: np.ndarray, h: np.ndarray, z: np.ndarray, r: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Textbook linear Kalman filter (independent of the module): predict, then the standard update."""
    x = a @ x
    p = a @ p @ a.T + q
    s = h @ p @ h.T + r
    k = p @ h.T @ np.linalg.solve(s, np.eye(len(z)))
    x = x + k @ (z - h @ x)
    p = (np.eye(len(x)) - k @ h) @ p
    return x, p


def test_matches_reference_linear_kalman_filter() -> None:
    """With the heading known exactly (zero variance, no process noise on it) the model is linear.

    The reference uses its own state order (vx, vy, ax, ay, x, y) and its own transition matrix.
    """
    rng = np.random.default_rng(7)
    yaw0 = 0.7
    q_diag = {X: 1e-3, Y: 2e-3, VX: 5e-3, VY: 1e-3, AX: 1e-2, 7: 2e-2}
    q8 = np.zeros((STATE_SIZE, STATE_SIZE))
    for i, v in q_diag.items():
        q8[i, i] = v
    p0 = np.diag([0.5, 0.4, 0.0, 0.3, 0.2, 0.0, 0.1, 0.1])
    f = make_filter(process_noise=q8, initial_covariance=p0.copy())
    f.ekf.state[YAW] = yaw0
    f.initialized = True
    order = [VX, VY, AX, 7, X, Y]  # reference state order
    xr = np.zeros(6)
    pr = p0[np.ix_(order, order)]
    qr = q8[np.ix_(order, order)]
    c, s = math.cos(yaw0), math.sin(yaw0)
    t = 0.0
    variables = [X, Y, VX, VY, AX, 7]
    for _ in range(200):
        dt = float(rng.uniform(0.005, 0.05))
        t += dt
        a = np.eye(6)
        a[0, 2] = a[1, 3] = dt
        a[4, 0], a[4, 1], a[4, 2], a[4, 3] = c * dt, -s * dt, 0.5 * c * dt * dt, -0.5 * s * dt * dt
        a[5, 0], a[5, 1], a[5, 2], a[5, 3] = s * dt, c * dt, 0.5 * s * dt * dt, 0.5 * c * dt * dt
        chosen = sorted(rng.choice(variables, size=int(rng.integers(1, 4)), replace=False).tolist())
        z = rng.normal(0.0, 1.0, len(chosen))
        l_ = rng.normal(0.0, 0.3, (len(chosen), len(chosen)))
        r = l_ @ l_.T + np.eye(len(chosen)) * 0.05
        h = np.zeros((len(chosen), 6))
        for row, var in enumerate(chosen):
            h[row, order.index(var)] = 1.0
        xr, pr = _reference_kf_step(xr, pr, a, qr * dt, h, z, r)
        f.enqueue(Measurement(t, f"s{len(chosen)}", np.array(chosen), z, r))
        f.update(t)
    np.testing.assert_allclose(f.ekf.state[order], xr, atol=1e-8)
    np.testing.assert_allclose(f.ekf.covariance[np.ix_(order, order)], pr, atol=1e-8)
    assert f.ekf.state[YAW] == pytest.approx(yaw0, abs=1e-12)


def test_mahalanobis_gate_rejects_outlier_and_keeps_inlier() -> None:
    f = make_filter(initial_covariance=np.eye(STATE_SIZE) * 0.01)
    f.enqueue(yaw_meas(0.0, 0.0, var=0.01))
    f.update(0.0)
    sigma = math.sqrt(f.ekf.covariance[YAW, YAW] + 0.01)
    f.enqueue(yaw_meas(0.001, 10 * sigma, var=0.01, threshold=3.0))
    report = f.update(0.001)
    assert f.ekf.state[YAW] == pytest.approx(0.0, abs=1e-9)
    assert len(report.rejections) == 1 and "Mahalanobis" in report.rejections[0].reason
    f.enqueue(yaw_meas(0.002, 1 * sigma, var=0.01, threshold=3.0))
    report = f.update(0.002)
    assert not report.rejections
    assert f.ekf.state[YAW] > 0.1 * sigma


def test_sensor_timeout_predicts_and_covariance_grows() -> None:
    f = make_filter(sensor_timeout=0.1)
    f.enqueue(twist(0.0, 1.0, 0.0))
    f.update(0.0)
    p_before = f.ekf.covariance[X, X]
    assert not f.update(0.05).predicted_without_measurement  # not yet timed out
    assert f.output_time == 0.0
    sizes = []
    for now in (0.2, 0.4, 0.6):
        report = f.update(now)
        assert report.predicted_without_measurement
        assert f.output_time == now
        sizes.append(f.output_covariance[X, X])
    assert p_before < sizes[0] < sizes[1] < sizes[2]
    # The growth is the process noise integrated over the gap (velocity known to 1e-4).
    # Growth over the gap t = 0.6 s (continuous time): q_x t + P_vx t² + q_vx t³/3 + q_ax t⁵/20.
    t = 0.6
    expected = 1e-4 * t + 1e-4 * t**2 + 1e-3 * t**3 / 3 + 1e-2 * t**5 / 20
    assert sizes[2] - p_before == pytest.approx(expected, rel=0.05)
    # Dead reckoning continues with the last velocity.
    assert f.output_state[X] == pytest.approx(0.6, abs=1e-6)
    assert f.silent_sources(0.6, 0.5) == [("odom0 twist", pytest.approx(0.6))]
    assert f.silent_sources(0.6, 1.0) == []


def test_forecast_does_not_make_delayed_data_late() -> None:
    """A message delayed in transport after a timeout forecast is fused in order, not dropped."""
    f = make_filter(sensor_timeout=0.1)
    f.enqueue(twist(0.0, 1.0, 0.0), arrival=0.0)
    f.update(0.0)
    f.update(0.3)  # forecast to 0.3
    f.enqueue(twist(0.1, 1.0, 0.0), arrival=0.31)
    report = f.update(0.32)
    assert not report.rejections and report.fused == 1
    assert f.time == 0.1 and f.output_time == 0.1
    assert f.ekf.state[X] == pytest.approx(0.1, abs=1e-6)


def test_a_stamp_far_ahead_of_its_arrival_is_rejected_and_does_not_block_its_source() -> None:
    """Issue 15's fuzz case: one odometry message stamped in 2096 made every later one "not newer"."""
    f = make_filter()
    assert f.enqueue(twist(1.0, 1.0, 0.0), arrival=1.0) is None
    rejection = f.enqueue(twist(4.0e9, 1.0, 0.0), arrival=1.1)
    assert rejection is not None and "ahead of its arrival" in rejection.reason
    assert f.enqueue(twist(1.2, 1.0, 0.0), arrival=1.2) is None   # the source goes on
    assert f.enqueue(twist(1.2 + MAX_STAMP_AHEAD - 0.01, 1.0, 0.0), arrival=1.2) is None   # skew within bounds


def test_out_of_order_without_smoothing_is_rejected_with_reason() -> None:
    f = make_filter()
    f.enqueue(twist(0.0, 1.0, 0.0))
    f.enqueue(yaw_meas(0.1, 0.0))
    f.update(0.1)
    rejection = f.enqueue(twist(0.0, 1.0, 0.0))  # same source, not newer
    assert rejection is not None and "not newer" in rejection.reason
    f.enqueue(twist(0.05, 1.0, 0.0))  # newer for its source, older than the filter
    report = f.update(0.12)
    assert len(report.rejections) == 1
    assert "older than the filter time" in report.rejections[0].reason
    assert "smooth_lagged_data is off" in report.rejections[0].reason


def _drive(f: LocalizationFilter, batches: list[list[Measurement]]) -> None:
    for batch in batches:
        for m in batch:
            f.enqueue(m)
        f.update(max(m.stamp for m in batch))


def test_history_rewind_gives_same_result_as_in_order() -> None:
    rng = np.random.default_rng(3)
    meas = []
    for k in range(100):
        t = 0.01 * k
        meas.append(twist(t, 1.0 + 0.1 * rng.normal(), 0.3 + 0.05 * rng.normal()))
        meas.append(yaw_meas(t + 0.005, 0.3 * (t + 0.005) + 0.01 * rng.normal()))
    in_order = make_filter(smooth_lagged_data=True, history_length=0.5)
    _drive(in_order, [meas[i : i + 4] for i in range(0, len(meas), 4)])
    lagged = make_filter(smooth_lagged_data=True, history_length=0.5)
    # IMU messages arrive one cycle late: each batch holds the wheel twists and the previous IMU ones.
    wheel = [m for m in meas if m.source.startswith("odom")]
    imu = [m for m in meas if m.source.startswith("imu")]
    batches = [wheel[i : i + 2] + imu[max(0, i - 2) : i] for i in range(0, len(wheel), 2)]
    batches.append(imu[-2:])
    rewinds = 0
    for batch in batches:
        for m in batch:
            lagged.enqueue(m)
        rewinds += lagged.update(max(m.stamp for m in batch)).rewound
    assert rewinds > 10
    np.testing.assert_allclose(lagged.ekf.state, in_order.ekf.state, atol=1e-10)
    np.testing.assert_allclose(lagged.ekf.covariance, in_order.ekf.covariance, atol=1e-12)


def test_history_rewind_rejects_beyond_history_length() -> None:
    f = make_filter(smooth_lagged_data=True, history_length=0.2)
    for k in range(100):
        f.enqueue(twist(0.01 * k, 1.0, 0.0))
        f.update(0.01 * k)
    f.enqueue(yaw_meas(0.5, 0.0))  # 0.49 s late, history is 0.2 s
    report = f.update(0.99)
    assert len(report.rejections) == 1 and "history_length" in report.rejections[0].reason


def test_control_acceleration_limits_and_gains() -> None:
    assert control_acceleration(0.0, 1.0, 0.5, 10.0, 0.3, 10.0) == pytest.approx(0.5)
    assert control_acceleration(1.0, 0.0, 0.5, 10.0, 0.3, 10.0) == pytest.approx(-0.3)
    assert control_acceleration(0.5, -0.5, 0.5, 10.0, 0.3, 10.0) == pytest.approx(-0.3)  # through zero
    assert control_acceleration(0.9, 1.0, 0.5, 1.0, 0.3, 1.0) == pytest.approx(0.1)  # gain-limited
    assert control_acceleration(-0.2, -1.0, 0.5, 2.0, 0.3, 2.0) == pytest.approx(-0.5)  # backwards


def test_control_input_ramps_velocity_at_limit_then_times_out() -> None:
    """Only cmd_vel (no velocity sensor): vx follows the command at the acceleration limit.

    After control_timeout without a command the target is zero and vx decelerates at the
    deceleration limit (robot_localization's behaviour, hence the thesis's warning on the timeout).
    """
    control = vx_vyaw_control(deceleration=0.25, gain=100.0)
    f = make_filter(use_control=True, control=control, sensor_timeout=0.01)
    f.enqueue(yaw_meas(0.0, 0.0))
    f.update(0.0)
    dt = 0.01
    for k in range(1, 101):  # 1 s of commands at 100 Hz
        f.set_control(k * dt - dt, (1.0, 0.0, 0.2))
        f.update(k * dt)
    # The output is the forecast from the last measurement (t = 0), integrated in 20 ms steps.
    assert f.output_state[VX] == pytest.approx(0.5, abs=0.01)
    assert f.output_state[VYAW] == pytest.approx(0.2, abs=0.01)  # reached within 0.4 s at 0.5 rad/s²
    vx_peak = f.output_state[VX]
    for k in range(101, 131):  # last command at 0.99 s; still valid until 1.29 s
        f.update(k * dt)
    assert f.output_state[VX] > vx_peak
    vx_at_timeout = f.output_state[VX]
    for k in range(131, 181):
        f.update(k * dt)
    assert f.output_state[VX] == pytest.approx(vx_at_timeout - 0.25 * 0.5, abs=0.03)
    assert f.output_state[VY] == 0.0
    # A new command is reached and held: 3 s at 0.3 m/s end at 0.3 m/s, within one forecast step
    # (4.8 s in at most 50 steps: 0.096 s x 0.25 m/s²).
    for k in range(181, 481):
        f.set_control(k * dt, (0.3, 0.0, 0.0))
        f.update(k * dt)
    assert f.output_state[VX] == pytest.approx(0.3, abs=0.096 * 0.25 + 1e-3)


def test_predict_jacobian_matches_finite_differences() -> None:
    rng = np.random.default_rng(1)
    ekf = PlanarEkf(np.zeros((STATE_SIZE, STATE_SIZE)), np.eye(STATE_SIZE))
    x0 = rng.normal(size=STATE_SIZE)
    dt = 0.05

    def step(x: np.ndarray) -> np.ndarray:
        ekf.state = x.copy()
        ekf.covariance = np.eye(STATE_SIZE)
        ekf.predict(dt)
        return ekf.state.copy()

    step(x0)
    analytic = ekf.covariance.copy()  # F I F^T with zero process noise
    eps = 1e-6
    numeric = np.zeros((STATE_SIZE, STATE_SIZE))
    for j in range(STATE_SIZE):
        d = np.zeros(STATE_SIZE)
        d[j] = eps
        numeric[:, j] = (step(x0 + d) - step(x0 - d)) / (2 * eps)
    np.testing.assert_allclose(analytic, numeric @ numeric.T, atol=1e-6)


def test_yaw_innovation_wraps_around_pi() -> None:
    f = make_filter(initial_covariance=np.eye(STATE_SIZE) * 0.1)
    f.enqueue(yaw_meas(0.0, math.pi - 0.05, var=0.1))
    f.update(0.0)
    f.enqueue(yaw_meas(0.01, -math.pi + 0.05, var=1e-6))
    f.update(0.01)
    assert abs(wrap_angle(f.ekf.state[YAW] - (-math.pi + 0.05))) < 1e-3


def test_stamp_gap_is_reported_once_with_its_length() -> None:
    """A source at 50 Hz that skips 0.5 s: one gap of that length; its usual jitter is no gap."""
    f = make_filter(sensor_timeout=0.1)
    rng = np.random.default_rng(3)
    nominal = [0.02 * k for k in range(50)] + [1.5 + 0.02 * k for k in range(50)]
    stamps = [t + rng.uniform(0.0, 0.006) for t in nominal]
    gaps = []
    for t in stamps:
        f.enqueue(twist(t, 0.5, 0.0))
        gaps += f.update(t).stamp_gaps
    assert len(gaps) == 1
    source, length = gaps[0]
    assert source == "odom0 twist" and length == pytest.approx(stamps[50] - stamps[49], abs=1e-9)


def test_slow_source_is_no_gap() -> None:
    """A 5 Hz source: 0.2 s apart is its period (beyond sensor_timeout, yet not a gap)."""
    f = make_filter(sensor_timeout=0.1)
    gaps = []
    for k in range(30):
        f.enqueue(twist(0.2 * k, 0.5, 0.0))
        gaps += f.update(0.2 * k).stamp_gaps
    assert gaps == []


def test_stale_control_time_is_the_span_predicted_past_the_timeout() -> None:
    """Commands stop at 1 s while the wheels keep reporting 0.5 m/s: the moving robot is predicted on a
    stale command from 1 s + control_timeout on, i.e. for the analytic (2 - 1.3) s."""
    control = vx_vyaw_control(deceleration=0.5, gain=1.0)
    f = make_filter(use_control=True, control=control)
    stale = 0.0
    for k in range(201):
        t = 0.01 * k
        if t <= 1.0:
            f.set_control(t, (0.5, 0.0, 0.0))
        f.enqueue(twist(t, 0.5, 0.0))
        stale += f.update(t).stale_control_seconds
    assert stale == pytest.approx(2.0 - 1.3, abs=0.011)
