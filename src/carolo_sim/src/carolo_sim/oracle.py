"""The oracle driver: pure pursuit on the true right-lane centre line, passing right-lane obstacles
on the left lane. It knows the ground truth and is the baseline the navigation stack is measured
against."""
from __future__ import annotations

import math
from dataclasses import dataclass

from carolo_course.track import Scenario


@dataclass
class PursuitParams:
    speed: float = 0.7            # m/s
    lookahead: float = 0.7        # m
    pass_before: float = 1.6      # m before a right-lane obstacle the lane change is complete
    pass_after: float = 1.0       # m after it the robot returns
    transition: float = 1.0       # m over which the target offset changes lanes
    max_angular: float = 2.0      # rad/s


def _smoothstep(x: float) -> float:
    x = min(max(x, 0.0), 1.0)  # floats, not numpy: numpy's scalar clip costs more than the pursuit
    return x * x * (3 - 2 * x)


class OracleDriver:
    def __init__(self, scenario: Scenario, params: PursuitParams | None = None) -> None:
        self.sc = scenario
        self.p = params or PursuitParams()
        tr = scenario.track
        self.right = tr.lane_offset("right")
        self.left = tr.lane_offset("left")
        self.blocking = [o.s for o in scenario.obstacles if o.lane == "right"]
        self._segment: int | None = None  # of the last projection: the robot moves along the course

    def target_offset(self, s: float) -> float:
        """Lateral target at arc length s: the right lane, the left one beside right-lane obstacles."""
        p, tr = self.p, self.sc.track
        weight = 0.0
        for so in self.blocking:
            d = s - so
            if tr.closed:
                d = math.remainder(d, tr.length)
            enter = _smoothstep((d + p.pass_before + p.transition) / p.transition)
            leave = 1.0 - _smoothstep((d - p.pass_after) / p.transition)
            weight = max(weight, min(enter, leave))
        return self.right + weight * (self.left - self.right)

    def command(self, x: float, y: float, yaw: float) -> tuple[float, float]:
        tr, p = self.sc.track, self.p
        s, _, self._segment = tr.project_near(x, y, self._segment)
        st = s + p.lookahead
        tx, ty, _ = tr.pose_at(st, self.target_offset(st))
        dx, dy = float(tx[0]) - x, float(ty[0]) - y
        alpha = math.atan2(dy, dx) - yaw
        dist = max(math.hypot(dx, dy), 1e-3)
        curvature = 2.0 * math.sin(alpha) / dist
        w = min(max(p.speed * curvature, -p.max_angular), p.max_angular)
        return p.speed, w
