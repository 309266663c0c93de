"""The synthetic road both slam_node rostests drive along (imported from the tests' own directory)."""
from __future__ import annotations


def road_points(robot_x: float) -> list[tuple[float, float, float]]:
    """Two solid lines and a dashed centre line ahead of the robot, in the robot frame."""
    points = []
    for k in range(170):
        x = 0.3 + 0.01 * k
        points += [(x, -0.2, 0.0), (x, 0.6, 0.0)]
        if (robot_x + x) % 0.4 < 0.2:
            points.append((x, 0.2, 0.0))
    return points
