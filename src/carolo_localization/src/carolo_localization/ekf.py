"""Planar extended Kalman filter with robot_localization's motion model, control term and update rules.

State (two_d_mode): x, y, yaw in the world frame; vx, vy, vyaw and ax, ay in the body frame.
Nothing here knows ROS: the node feeds `Measurement`s and control commands with stamps in seconds.

Ordering rule for late data (documented in the README):
- a measurement not newer than the previous one of the same source is rejected;
- a measurement older than the filter time is, with `smooth_lagged_data`, fused after rewinding the
  filter to the last state before it (if that state is within `history_length`), and otherwise rejected.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from carolo_course.geometry import wrap_angle

X, Y, YAW, VX, VY, VYAW, AX, AY = range(8)
STATE_SIZE = 8
STATE_NAMES = ("x", "y", "yaw", "vx", "vy", "vyaw", "ax", "ay")

# robot_localization's 15-variable order; in two_d_mode only these map to the planar state.
RL_VARIABLES = (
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
)
RL_TO_STATE = {0: X, 1: Y, 5: YAW, 6: VX, 7: VY, 11: VYAW, 12: AX, 13: AY}
# robot_localization's control_config order: vx vy vz vroll vpitch vyaw.
CONTROL_VARIABLES = ("vx", "vy", "vz", "vroll", "vpitch", "vyaw")
CONTROL_TO_STATE = {0: VX, 1: VY, 5: VYAW}

# A timeout forecast is integrated in steps of this length [s], at most FORECAST_MAX_STEPS of them.
# s a measurement's stamp may lie ahead of its arrival: clocks of machines kept in step by chrony
# differ by milliseconds; a stamp further ahead is a driver's fault (issue 15's fuzz harness)
MAX_STAMP_AHEAD = 1.0
FORECAST_STEP = 0.02
# A source's stamps further apart than this many of its usual periods (a running mean) count as a gap.
GAP_PERIODS = 5.0
PERIOD_SMOOTHING = 0.05
# |vx| [m/s] above which a robot predicted on a timed-out command counts as moving.
MOVING_SPEED = 0.05
FORECAST_MAX_STEPS = 50

# robot_localization clamps tiny measurement variances so S stays invertible.
MIN_MEASUREMENT_VARIANCE = 1e-9

_NO_COMMAND = (0.0,) * STATE_SIZE

# The Jacobian entries that are dt: yaw from vyaw, vx from ax, vy from ay.
_DT_ENTRIES = (np.array([YAW, VX, VY]), np.array([VYAW, AX, AY]))


@dataclass
class Measurement:
    """Values of some state variables (`indices`) with their covariance, at `stamp` [s]."""

    stamp: float
    source: str
    indices: np.ndarray
    values: np.ndarray
    covariance: np.ndarray
    mahalanobis_threshold: float = math.inf


@dataclass
class ControlParams:
    """robot_localization's control parameters, arrays over the planar state (VX, VY, VYAW used)."""

    enabled: np.ndarray = field(default_factory=lambda: np.zeros(STATE_SIZE, dtype=bool))
    timeout: float = 0.2
    acceleration_limits: np.ndarray = field(default_factory=lambda: np.ones(STATE_SIZE))
    deceleration_limits: np.ndarray = field(default_factory=lambda: np.ones(STATE_SIZE))
    acceleration_gains: np.ndarray = field(default_factory=lambda: np.ones(STATE_SIZE))
    deceleration_gains: np.ndarray = field(default_factory=lambda: np.ones(STATE_SIZE))


@dataclass
class FilterParams:
    process_noise: np.ndarray
    initial_covariance: np.ndarray
    use_control: bool = False
    control: ControlParams = field(default_factory=ControlParams)
    sensor_timeout: float = 0.02
    smooth_lagged_data: bool = False
    history_length: float = 0.0


def default_process_noise() -> np.ndarray:
    """robot_localization's default process noise, planar variables."""
    return np.diag([0.05, 0.05, 0.06, 0.025, 0.025, 0.02, 0.01, 0.01])


def control_acceleration(
    velocity: float,
    command: float,
    acceleration_limit: float,
    acceleration_gain: float,
    deceleration_limit: float,
    deceleration_gain: float,
) -> float:
    """Acceleration the controller would apply to reach `command` from `velocity`.

    Slowing down (towards zero, or through zero to the other sign) uses the deceleration limit and gain.
    """
    error = command - velocity
    decelerating = abs(command) < abs(velocity) or command * velocity < 0.0
    limit, gain = (
        (deceleration_limit, deceleration_gain) if decelerating else (acceleration_limit, acceleration_gain)
    )
    return min(max(gain * error, -limit), limit)


class PlanarEkf:
    """The filter equations: predict with the control term, correct with a Mahalanobis gate."""

    def __init__(self, process_noise: np.ndarray, initial_covariance: np.ndarray) -> None:
        self.process_noise = np.asarray(process_noise, dtype=float)
        self.state = np.zeros(STATE_SIZE)
        self.covariance = np.array(initial_covariance, dtype=float)
        self._identity = np.eye(STATE_SIZE)
        self._jacobian = np.eye(STATE_SIZE)

    def predict(
        self,
        dt: float,
        control_accel: Sequence[float] | None = None,
        control_mask: Sequence[bool] | None = None,
    ) -> None:
        """Advance by dt seconds; controlled variables get the control acceleration (robot_localization)."""
        s = self.state
        # Plain floats for the scalar work; one array for the Jacobian (element-wise numpy access is slow).
        x, y, yaw, vx, vy, vyaw, ax, ay = s.tolist()
        if control_accel is not None and control_mask is not None:
            if control_mask[VX]:
                ax = float(control_accel[VX])
            if control_mask[VY]:
                ay = float(control_accel[VY])
            if control_mask[VYAW]:
                vyaw += float(control_accel[VYAW]) * dt
        cy, sy = math.cos(yaw), math.sin(yaw)
        half_dt2 = 0.5 * dt * dt
        f = self._jacobian
        f[:2] = (
            (1.0, 0.0, (-sy * vx - cy * vy) * dt + (-sy * ax - cy * ay) * half_dt2, cy * dt, -sy * dt, 0.0,
             cy * half_dt2, -sy * half_dt2),
            (0.0, 1.0, (cy * vx - sy * vy) * dt + (cy * ax - sy * ay) * half_dt2, sy * dt, cy * dt, 0.0,
             sy * half_dt2, cy * half_dt2),
        )  # fmt: skip
        f[_DT_ENTRIES] = dt
        s[:] = (
            x + (cy * vx - sy * vy) * dt + (cy * ax - sy * ay) * half_dt2,
            y + (sy * vx + cy * vy) * dt + (sy * ax + cy * ay) * half_dt2,
            wrap_angle(yaw + vyaw * dt),
            vx + ax * dt,
            vy + ay * dt,
            vyaw,
            ax,
            ay,
        )
        p = f @ self.covariance @ f.T
        p += self.process_noise * dt
        self.covariance = p

    def correct(self, m: Measurement) -> tuple[bool, float]:
        """Fuse m unless its squared Mahalanobis distance reaches threshold²; (accepted, distance²)."""
        idx = m.indices
        if len(idx) == 1:
            return self._correct_scalar(m)
        r = np.array(m.covariance, dtype=float)
        r.flat[:: len(idx) + 1] = np.maximum(np.abs(r.diagonal()), MIN_MEASUREMENT_VARIANCE)
        innovation = m.values - self.state[idx]
        for k, i in enumerate(idx.tolist()):
            if i == YAW:
                innovation[k] = wrap_angle(innovation[k])
        p = self.covariance
        pht = p[:, idx]
        s_inv = np.linalg.inv(pht[idx, :] + r)
        distance2 = float(innovation @ s_inv @ innovation)
        if distance2 >= m.mahalanobis_threshold * m.mahalanobis_threshold:
            return False, distance2
        gain = pht @ s_inv
        self.state += gain @ innovation
        self.state[YAW] = wrap_angle(self.state[YAW])
        # Joseph form (I - KH) P (I - KH)^T + K R K^T keeps P symmetric positive definite even with a
        # suboptimal gain; with H selecting idx, (I - KH) P = P - K P[idx] and A (I - KH)^T = A - A[:, idx] K^T.
        a = p - gain @ p[idx, :]
        self.covariance = a - a[:, idx] @ gain.T + gain @ r @ gain.T
        return True, distance2

    def _correct_scalar(self, m: Measurement) -> tuple[bool, float]:
        """correct() for a measurement of one variable: S, the gain and the Joseph form without matrices."""
        i = int(m.indices[0])
        r = max(abs(float(m.covariance[0, 0])), MIN_MEASUREMENT_VARIANCE)
        state = self.state
        innovation = float(m.values[0]) - float(state[i])
        if i == YAW:
            innovation = wrap_angle(innovation)
        p = self.covariance
        s = float(p[i, i]) + r
        distance2 = innovation * innovation / s
        if distance2 >= m.mahalanobis_threshold * m.mahalanobis_threshold:
            return False, distance2
        gain = p[:, i] / s
        state += gain * innovation
        state[YAW] = wrap_angle(state[YAW])
        column = gain[:, None]
        a = p - column * p[i]
        a -= a[:, i, None] * gain
        a += column * (r * gain)
        self.covariance = a
        return True, distance2


@dataclass
class Rejection:
    source: str
    stamp: float
    reason: str


@dataclass
class CycleReport:
    fused: int = 0
    rejections: list[Rejection] = field(default_factory=list)
    rewound: bool = False
    predicted_without_measurement: bool = False
    # (source, seconds) where a source's consecutive stamps lie more than GAP_PERIODS of its usual periods
    # (and sensor_timeout) apart: messages lost before the filter (a queue overflowing, a dropped link).
    stamp_gaps: list[tuple[str, float]] = field(default_factory=list)
    # Filter time [s] spent predicting a moving robot with a command older than control_timeout
    # (robot_localization then predicts a stop; if the base still drives, the estimate falls behind).
    stale_control_seconds: float = 0.0


class LocalizationFilter:
    """Queues measurements and controls, fuses them in stamp order, rewinds for late data, times out."""

    def __init__(self, params: FilterParams) -> None:
        self.params = params
        self.ekf = PlanarEkf(params.process_noise, params.initial_covariance)
        self.initialized = False
        self.time = 0.0
        # The estimate to publish: the filter's, or its forecast after a sensor timeout.
        self.output_time = 0.0
        self.output_state = self.ekf.state
        self.output_covariance = self.ekf.covariance
        self._queue: list[tuple[float, int, Measurement]] = []
        self._sequence = 0
        self._last_stamp_by_source: dict[str, float] = {}
        self._last_arrival_by_source: dict[str, float] = {}
        # History for smooth_lagged_data: after fusing _history[i] the filter was _snapshots[i].
        self._history: list[Measurement] = []
        self._snapshots: list[tuple[float, np.ndarray, np.ndarray]] = []
        self._control_stamps: list[float] = []
        self._controls: list[tuple[float, ...]] = []  # (vx, vy, vz, vroll, vpitch, vyaw, ...) by state index
        # Per controlled variable (state index, acceleration limit, gain, deceleration limit, gain) as floats.
        c = params.control
        self._controlled = tuple(
            (i, float(c.acceleration_limits[i]), float(c.acceleration_gains[i]),
             float(c.deceleration_limits[i]), float(c.deceleration_gains[i]))
            for i in (VX, VY, VYAW) if c.enabled[i]
        )  # fmt: skip
        self._control_mask = tuple(bool(e) for e in c.enabled)
        self._stamp_gaps: list[tuple[str, float]] = []
        self._period_by_source: dict[str, float] = {}
        self._stale_control_seconds = 0.0

    # -- inputs -------------------------------------------------------------------------------
    def enqueue(self, m: Measurement, arrival: float | None = None) -> Rejection | None:
        """Queue m for the next cycle; a message not newer than its source's previous one is rejected,
        and so is one stamped more than MAX_STAMP_AHEAD s after its `arrival` (it would otherwise
        become the previous stamp and every later, correct message of its source would be rejected)."""
        previous = self._last_stamp_by_source.get(m.source)
        self._last_arrival_by_source[m.source] = m.stamp if arrival is None else arrival
        if arrival is not None and m.stamp > arrival + MAX_STAMP_AHEAD:
            return Rejection(
                m.source,
                m.stamp,
                f"stamp {m.stamp:.4f} is {m.stamp - arrival:.1f} s ahead of its arrival ({arrival:.4f})",
            )
        if previous is not None and m.stamp <= previous:
            return Rejection(
                m.source,
                m.stamp,
                f"stamp {m.stamp:.4f} is not newer than the previous {m.source} message ({previous:.4f})",
            )
        if previous is not None:
            self._note_interval(m.source, m.stamp - previous)
        self._last_stamp_by_source[m.source] = m.stamp
        self._queue.append((m.stamp, self._sequence, m))
        self._sequence += 1
        return None

    def _note_interval(self, source: str, interval: float) -> None:
        """Track the source's usual period; an interval far beyond it (and beyond sensor_timeout) is a gap."""
        period = self._period_by_source.get(source)
        if period is not None and interval > max(GAP_PERIODS * period, self.params.sensor_timeout):
            self._stamp_gaps.append((source, interval))
            return  # a gap does not count towards the usual period
        self._period_by_source[source] = interval if period is None else period + PERIOD_SMOOTHING * (interval - period)

    def set_control(self, stamp: float, command: Sequence[float]) -> None:
        """A velocity command (vx, vy, vyaw) valid from `stamp` on."""
        u = [0.0] * STATE_SIZE
        u[VX], u[VY], u[VYAW] = (float(c) for c in command)
        i = bisect.bisect_right(self._control_stamps, stamp)
        self._control_stamps.insert(i, stamp)
        self._controls.insert(i, tuple(u))

    def silent_sources(self, now: float, timeout: float) -> list[tuple[str, float]]:
        """Sources that delivered before but nothing for `timeout` seconds: (source, silence)."""
        return [(s, now - t) for s, t in self._last_arrival_by_source.items() if now - t > timeout]

    # -- filter cycle -------------------------------------------------------------------------
    def update(self, now: float) -> CycleReport:
        """Fuse everything queued (oldest first); if nothing arrived for sensor_timeout, forecast to `now`."""
        report = CycleReport(stamp_gaps=self._stamp_gaps)
        self._stamp_gaps = []
        # (stamp, sequence, m): the sequence is unique, so tuple order is stamp, then arrival
        pending, self._queue = self._queue, []
        pending.sort()
        if pending and self.initialized and pending[0][0] < self.time:
            pending = self._handle_late(pending, report)
        for _, _, m in pending:
            self._fuse(m, report)
        self.output_time, self.output_state, self.output_covariance = (
            self.time, self.ekf.state, self.ekf.covariance)
        last_arrival = max(self._last_arrival_by_source.values(), default=-math.inf)
        if self.initialized and now > self.time and now - last_arrival >= self.params.sensor_timeout:
            self._forecast(now)
            report.predicted_without_measurement = True
        self._prune()
        report.stale_control_seconds, self._stale_control_seconds = self._stale_control_seconds, 0.0
        return report

    def _forecast(self, t: float) -> None:
        """Output predicted to t; the filter itself stays at its last measurement so that data merely
        delayed in transport is still fused in order (robot_localization commits this prediction)."""
        saved = (self.time, self.ekf.state.copy(), self.ekf.covariance.copy(), self._stale_control_seconds)
        # Steps so the control term re-evaluates the command along the way; at most 50 per forecast.
        steps = max(1, min(FORECAST_MAX_STEPS, math.ceil((t - self.time) / FORECAST_STEP)))
        start = self.time
        for k in range(1, steps + 1):
            self._predict_to(start + (t - start) * k / steps)
        self.output_time, self.output_state, self.output_covariance = t, self.ekf.state, self.ekf.covariance
        self.time, self.ekf.state, self.ekf.covariance, self._stale_control_seconds = saved

    def _handle_late(
        self, pending: list[tuple[float, int, Measurement]], report: CycleReport
    ) -> list[tuple[float, int, Measurement]]:
        """Rewind for late measurements within the history; reject the ones that cannot be fused."""
        can_rewind = self.params.smooth_lagged_data and bool(self._history)
        oldest_kept = self._history[0].stamp if can_rewind else self.time
        kept = []
        for entry in pending:
            stamp, _, m = entry
            if stamp < oldest_kept:
                why = (
                    "older than the kept history (history_length)"
                    if self.params.smooth_lagged_data
                    else "smooth_lagged_data is off"
                )
                report.rejections.append(
                    Rejection(
                        m.source,
                        stamp,
                        f"stamp {stamp:.4f} is {self.time - stamp:.4f} s older than the "
                        f"filter time {self.time:.4f} ({why})",
                    )
                )
            else:
                kept.append(entry)
        if not kept or kept[0][0] >= self.time:
            return kept
        stamps = [h.stamp for h in self._history]
        i = bisect.bisect_right(stamps, kept[0][0]) - 1
        self.time, state, cov = self._snapshots[i]
        self.ekf.state = state.copy()
        self.ekf.covariance = cov.copy()
        replay = [(h.stamp, -1, h) for h in self._history[i + 1 :]]
        del self._history[i + 1 :]
        del self._snapshots[i + 1 :]
        report.rewound = True
        return sorted(replay + kept, key=lambda e: (e[0], e[1]))

    def _fuse(self, m: Measurement, report: CycleReport) -> None:
        if not self.initialized:
            self._initialize(m)
            report.fused += 1
            self._remember(m)
            return
        self._predict_to(m.stamp)
        accepted, distance2 = self.ekf.correct(m)
        if accepted:
            report.fused += 1
        else:
            report.rejections.append(
                Rejection(
                    m.source,
                    m.stamp,
                    f"Mahalanobis distance {math.sqrt(distance2):.2f} exceeds the rejection "
                    f"threshold {m.mahalanobis_threshold:g}",
                )
            )
        self._remember(m)

    def _initialize(self, m: Measurement) -> None:
        """robot_localization starts at the first measurement: its variables and covariance are taken."""
        self.ekf.state[m.indices] = m.values
        cov = self.ekf.covariance
        cov[np.ix_(m.indices, m.indices)] = m.covariance
        self.time = m.stamp
        self.initialized = True

    def _remember(self, m: Measurement) -> None:
        if self.params.smooth_lagged_data:
            self._history.append(m)
            self._snapshots.append((self.time, self.ekf.state.copy(), self.ekf.covariance.copy()))

    def _predict_to(self, t: float) -> None:
        dt = t - self.time
        if dt <= 0.0:
            return
        if self.params.use_control:
            accel, stale = self._control_acceleration(t)
            if stale and abs(float(self.ekf.state[VX])) > MOVING_SPEED:
                self._stale_control_seconds += dt
            self.ekf.predict(dt, accel, self._control_mask)
        else:
            self.ekf.predict(dt)
        self.time = t

    def command_at(self, t: float) -> tuple[tuple[float, ...], bool]:
        """The latest command issued at or before t (by state index), or zero if it is older than
        control_timeout; and whether it is such a timed-out one (commands were given, but too long ago)."""
        i = bisect.bisect_right(self._control_stamps, t) - 1
        if i < 0:
            return _NO_COMMAND, False
        if t - self._control_stamps[i] >= self.params.control.timeout:
            return _NO_COMMAND, True
        return self._controls[i], False

    def _control_acceleration(self, t: float) -> tuple[list[float], bool]:
        """The control term's acceleration by state index at t (plain floats), and command_at's stale flag."""
        u, stale = self.command_at(t)
        accel = [0.0] * STATE_SIZE
        state = self.ekf.state.tolist()
        for i, acc_limit, acc_gain, dec_limit, dec_gain in self._controlled:
            accel[i] = control_acceleration(state[i], u[i], acc_limit, acc_gain, dec_limit, dec_gain)
        return accel, stale

    def _prune(self) -> None:
        """Forget controls and history older than the horizon behind the filter (not the clock) time."""
        now = self.time
        horizon = now - max(self.params.history_length, self.params.control.timeout)
        n = bisect.bisect_left(self._control_stamps, horizon) - 1
        if n > 0:
            del self._control_stamps[:n]
            del self._controls[:n]
        if self._history:
            keep_from = 0
            limit = now - self.params.history_length
            while keep_from < len(self._history) - 1 and self._history[keep_from + 1].stamp < limit:
                keep_from += 1
            if keep_from:
                del self._history[:keep_from]
                del self._snapshots[:keep_from]
