"""Conversions between ROS messages and the plain types of markfreespace.core."""
from __future__ import annotations

import numpy as np
from geometry_msgs.msg import Point32, TransformStamped
from sensor_msgs import point_cloud2
from sensor_msgs.msg import ChannelFloat32, PointCloud, PointCloud2
from std_msgs.msg import Header

from markfreespace.core import CHANNELS, Discs, Line, Road


def line_from_msg(msg) -> Line:
    return Line(tuple(msg.coefficients), float(msg.x_min), float(msg.x_max), bool(msg.valid))


def road_from_msg(msg) -> Road:
    """carolo_msgs/Road -> core.Road."""
    return Road(
        found=bool(msg.found),
        left=line_from_msg(msg.lineLeft),
        middle=line_from_msg(msg.lineMiddle),
        right=line_from_msg(msg.lineRight),
        lane_width_left=float(msg.laneWidthLeft),
        lane_width_right=float(msg.laneWidthRight),
    )


def transform_matrix(transform: TransformStamped) -> np.ndarray:
    """4x4 homogeneous matrix of a geometry_msgs/TransformStamped."""
    t = transform.transform.translation
    q = transform.transform.rotation
    x, y, z, w = q.x, q.y, q.z, q.w
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    matrix = np.eye(4)
    matrix[:3, :3] = rotation
    matrix[:3, 3] = (t.x, t.y, t.z)
    return matrix


def xyz_cloud(header: Header, points: np.ndarray) -> PointCloud2:
    """PointCloud2 with float32 x, y, z fields."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    return point_cloud2.create_cloud_xyz32(header, points.tolist())


def disc_cloud(header: Header, discs: Discs) -> PointCloud:
    """The dynamic cost layer's PointCloud: one point per disc, channels named as it expects."""
    cloud = PointCloud(header=header)
    cloud.points = [Point32(float(x), float(y), 0.0) for x, y in discs.xy]
    values = (discs.radius, discs.max_cost, discs.min_cost)
    cloud.channels = [ChannelFloat32(name, [float(v) for v in column])
                      for name, column in zip(CHANNELS, values, strict=True)]
    return cloud
