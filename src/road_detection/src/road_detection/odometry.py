"""Odometry poses at image stamps, the same live and in a bag replay."""
from __future__ import annotations

import bisect
import math
import threading
from collections import deque

import numpy as np
from carolo_course.geometry import planar_pose, quat_to_yaw, wrap_angle


class OdometryBuffer:
    """Recent odometry poses (from an Odometry topic or the odom -> base tf). The pose at an image
    stamp is the newest sample at or before it, extrapolated with the velocity of the last two: it
    never waits for later samples and does not depend on whether they already arrived, so a bag
    replay reproduces the live run."""

    def __init__(self, max_age: float = 0.1, length: int = 200) -> None:
        self.max_age = max_age
        self.t: deque[float] = deque(maxlen=length)
        self.pose: deque[tuple[float, float, float]] = deque(maxlen=length)
        self.lock = threading.Lock()

    def add(self, t: float, x: float, y: float, yaw: float) -> None:
        with self.lock:
            if self.t and t <= self.t[-1]:
                if t < self.t[-1] - 1.0:  # time jumped back (bag restarted): start over
                    self.t.clear()
                    self.pose.clear()
                else:
                    return
            self.t.append(t)
            self.pose.append((x, y, yaw))

    def add_odometry(self, msg) -> None:  # noqa: ANN001 - nav_msgs/Odometry
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        self.add(msg.header.stamp.to_sec(), p.x, p.y, yaw_of(q))

    def at(self, t: float) -> np.ndarray | None:
        with self.lock:
            i = bisect.bisect_right(self.t, t) - 1
            if i < 0 or t - self.t[i] > self.max_age:
                return None
            x, y, a = self.pose[i]
            if i >= 1:
                (x0, y0, a0), dt = self.pose[i - 1], self.t[i] - self.t[i - 1]
                f = (t - self.t[i]) / max(dt, 1e-9)
                x, y, a = x + f * (x - x0), y + f * (y - y0), a + f * wrap_angle(a - a0)
        return planar_pose(x, y, a)


def yaw_of(q) -> float:  # noqa: ANN001 - geometry_msgs/Quaternion
    return quat_to_yaw((q.x, q.y, q.z, q.w))


class ConstantVelocity:
    """The last odometry increment as a velocity, to predict frames that come without odometry."""

    def __init__(self, max_gap: float = 0.5) -> None:
        self.max_gap = max_gap
        self.v = np.zeros(3)  # forward, left [m/s], yaw rate [rad/s] in the robot frame

    def observe(self, inc: np.ndarray, dt: float) -> None:
        if dt > 1e-6:
            self.v = np.array([inc[0, 2], inc[1, 2], math.atan2(inc[1, 0], inc[0, 0])]) / dt

    def predict(self, dt: float) -> np.ndarray | None:
        if not 0.0 < dt <= self.max_gap:
            return None
        x, y, a = self.v * dt
        return planar_pose(x, y, a)
