"""Conversions between ROS messages and the plain types of road_detection."""
from __future__ import annotations

import numpy as np
from geometry_msgs.msg import Point, TransformStamped
from sensor_msgs.msg import Image, PointCloud2, PointField
from std_msgs.msg import Header

from carolo_msgs.msg import Road as RoadMsg
from carolo_msgs.msg import RoadLine
from road_detection.road_output import Line, Road


def transform_matrix(tf: TransformStamped) -> np.ndarray:
    t, q = tf.transform.translation, tf.transform.rotation
    x, y, z, w = q.x, q.y, q.z, q.w
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = t.x, t.y, t.z
    return T


def ground_point(x: float, y: float) -> Point:
    """A z = 0 Point without genpy's keyword-argument constructor (5x faster, hundreds per frame)."""
    p = Point.__new__(Point)
    p.x, p.y, p.z = x, y, 0.0
    return p


def line_msg(line: Line) -> RoadLine:
    msg = RoadLine()
    msg.valid = line.valid
    if not line.valid:
        return msg
    msg.points = [ground_point(x, y) for x, y in line.points.tolist()]
    msg.coefficients = list(line.coefficients)
    msg.x_min, msg.x_max = line.x_min, line.x_max
    msg.confidence = line.confidence
    return msg


def road_msg(header: Header, road: Road) -> RoadMsg:
    msg = RoadMsg(header=header, found=road.found)
    if not road.found:
        return msg
    msg.lineLeft, msg.lineMiddle, msg.lineRight = (line_msg(road.left), line_msg(road.middle),
                                                   line_msg(road.right))
    msg.laneLeft, msg.laneRight = line_msg(road.lane_left), line_msg(road.lane_right)
    msg.laneWidthLeft, msg.laneWidthRight = road.width_left, road.width_right
    return msg


def line_from_msg(msg: RoadLine) -> Line:
    pts = np.array([[p.x, p.y] for p in msg.points]).reshape(-1, 2)
    return Line(bool(msg.valid), pts, list(msg.coefficients), float(msg.x_min), float(msg.x_max),
                float(msg.confidence))


def road_from_msg(msg: RoadMsg) -> Road:
    return Road(bool(msg.found), line_from_msg(msg.lineLeft), line_from_msg(msg.lineMiddle),
                line_from_msg(msg.lineRight), line_from_msg(msg.laneLeft), line_from_msg(msg.laneRight),
                float(msg.laneWidthLeft), float(msg.laneWidthRight))


def mono_image(header: Header, img: np.ndarray) -> Image:
    msg = Image(header=header, height=img.shape[0], width=img.shape[1], encoding="mono8", step=img.shape[1])
    msg.data = np.ascontiguousarray(img).tobytes()
    return msg


def cloud(header: Header, xy: np.ndarray, labels: np.ndarray | None = None) -> PointCloud2:
    """PointCloud2 of ground points (z = 0), optionally with a float32 `line` field (0 left, 1 middle,
    2 right)."""
    n = xy.shape[0]
    fields = [PointField("x", 0, PointField.FLOAT32, 1), PointField("y", 4, PointField.FLOAT32, 1),
              PointField("z", 8, PointField.FLOAT32, 1)]
    cols = 3
    if labels is not None:
        fields.append(PointField("line", 12, PointField.FLOAT32, 1))
        cols = 4
    data = np.zeros((n, cols), np.float32)
    data[:, :2] = xy
    if labels is not None:
        data[:, 3] = labels
    return PointCloud2(header=header, height=1, width=n, fields=fields, is_bigendian=False,
                       point_step=4 * cols, row_step=4 * cols * n, data=data.tobytes(), is_dense=True)
