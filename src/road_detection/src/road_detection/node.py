"""ROS glue of road detection: camera image (+ camera_info, tf, odometry) -> roadDetection/road and
each stage's output on its own topic (published only while someone listens)."""
from __future__ import annotations

import math
import time
from collections import deque

import numpy as np
import rospy
import tf2_ros
from carolo_params.ros import run_node
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, PointCloud2
from std_msgs.msg import Header
from tf2_msgs.msg import TFMessage

from carolo_msgs.msg import Road as RoadMsg
from road_detection.edges import ImageFormatError
from road_detection.odometry import ConstantVelocity, OdometryBuffer, yaw_of
from road_detection.params import Settings, read_settings
from road_detection.pipeline import RoadDetector
from road_detection.ros_io import cloud, mono_image, road_msg, transform_matrix

WARN_PERIOD = 5.0  # s between repeats of one warning


class RoadDetectionNode:
    def __init__(self, settings: Settings) -> None:
        self.crop, self.tracker_params, self.threshold = settings.crop, settings.tracker, settings.edge_threshold
        self.base_frame = settings.base_frame
        self.odom_frame = settings.odom_frame
        self.odom_topic = settings.odom_topic
        self.max_odom_age = settings.max_odom_age
        self.tf = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.detector: RoadDetector | None = None
        self.detector_key: tuple | None = None
        self.info: CameraInfo | None = None
        self.prev_pose: np.ndarray | None = None
        self.prev_stamp = -math.inf
        self.log_period = settings.log_period
        self.next_log = -math.inf
        self.frames = self.found = 0
        self.odom = OdometryBuffer(self.max_odom_age)
        self.motion = ConstantVelocity()
        self.proc_times: deque[float] = deque(maxlen=300)
        self.cpu_times: deque[float] = deque(maxlen=300)
        rospy.on_shutdown(self._log_status)
        self.pub_road = rospy.Publisher("roadDetection/road", RoadMsg, queue_size=5, tcp_nodelay=True)
        self.pub_edges = rospy.Publisher("~image_edges", Image, queue_size=2)
        self.pub_ground = rospy.Publisher("~ground_points", PointCloud2, queue_size=2)
        self.pub_lines = rospy.Publisher("~line_points", PointCloud2, queue_size=2)
        if self.odom_topic:
            rospy.Subscriber(self.odom_topic, Odometry, self.odom.add_odometry, queue_size=50, tcp_nodelay=True)
        else:
            rospy.Subscriber("/tf", TFMessage, self._on_tf, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber("camera/camera_info", CameraInfo, self._on_info, queue_size=1)
        rospy.Subscriber("camera/image_raw", Image, self._on_image, queue_size=1, buff_size=1 << 21,
                         tcp_nodelay=True)

    def _on_info(self, msg: CameraInfo) -> None:
        self.info = msg

    def _ensure_detector(self, img: Image) -> bool:
        info = self.info
        if info is None:
            rospy.logwarn_throttle(WARN_PERIOD, "road_detection: no camera/camera_info yet, dropping images")
            return False
        key = (tuple(info.K), info.width, info.height, img.header.frame_id)
        if self.detector is not None and key == self.detector_key:
            return True
        try:
            # no waiting in the image callback: a publisher writing synchronously (the simulator)
            # would stall on this reader while it waits for time to advance
            tf = self.tf.lookup_transform(self.base_frame, img.header.frame_id, rospy.Time(0))
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException, tf2_ros.ConnectivityException,
                tf2_ros.TimeoutException, tf2_ros.InvalidArgumentException) as e:  # the last: an empty frame_id
            rospy.logwarn_throttle(WARN_PERIOD, f"road_detection: no transform {self.base_frame} <- "
                                   f"'{img.header.frame_id}' (camera pose): {e}")
            return False
        try:
            self.detector = RoadDetector(np.array(info.K).reshape(3, 3), info.width, info.height,
                                         transform_matrix(tf), self.crop, self.tracker_params, self.threshold)
        except ValueError as e:
            rospy.logerr_throttle(WARN_PERIOD, f"road_detection: cannot set up the ground lookup from "
                                  f"camera/camera_info: {e}")
            return False
        self.detector_key = key
        lk = self.detector.lookup
        rospy.loginfo(f"road_detection: ground lookup for {info.width}x{info.height}, crop rows {lk.rows}, "
                      f"cols {lk.cols}, {len(lk.bands)} edge bands, {lk.sample_index.size} sample pixels")
        return True

    def _on_tf(self, msg: TFMessage) -> None:
        for tf in msg.transforms:
            if tf.child_frame_id.lstrip("/") == self.base_frame and tf.header.frame_id.lstrip("/") == self.odom_frame:
                r = tf.transform.rotation
                self.odom.add(tf.header.stamp.to_sec(), tf.transform.translation.x, tf.transform.translation.y,
                              yaw_of(r))

    def _odom_pose(self, stamp: rospy.Time) -> np.ndarray | None:
        pose = self.odom.at(stamp.to_sec())
        if pose is None:
            src = self.odom_topic or f"tf {self.odom_frame} -> {self.base_frame}"
            rospy.logwarn_throttle(WARN_PERIOD, f"road_detection: no odometry ({src}) within {self.max_odom_age} s "
                                   "before the image stamp, tracking without motion")
        return pose

    def _on_image(self, img: Image) -> None:
        wall0, cpu0 = time.perf_counter(), time.thread_time()
        if not self._ensure_detector(img):
            return
        t = img.header.stamp.to_sec()
        if t < self.prev_stamp - 1.0:  # time jumped back (bag restarted): a fresh start
            self.detector.tracker.reset()
            self.prev_pose = None
        pose = self._odom_pose(img.header.stamp)
        inc = None
        if pose is not None and self.prev_pose is not None:
            inc = np.linalg.inv(self.prev_pose) @ pose
            self.motion.observe(inc, t - self.prev_stamp)
        elif self.prev_stamp > -math.inf:
            inc = self.motion.predict(t - self.prev_stamp)  # no odometry: keep the last velocity
        try:
            res = self.detector.process(img.data, img.encoding, img.width, img.height, img.step, inc)
        except ImageFormatError as e:
            rospy.logwarn_throttle(WARN_PERIOD, f"road_detection: dropping camera/image_raw: {e}")
            return
        self.prev_pose, self.prev_stamp = pose, t
        header = Header(stamp=img.header.stamp, frame_id=self.base_frame)
        self.pub_road.publish(road_msg(header, res.road))
        self.proc_times.append(time.perf_counter() - wall0)
        self.cpu_times.append(time.thread_time() - cpu0)
        self._publish_stages(img, header, res)
        self.frames += 1
        self.found += int(res.road.found)
        if t >= self.next_log:
            self.next_log = t + self.log_period
            self._log_status()

    def _log_status(self) -> None:
        if not self.proc_times:
            return
        wall, cpu = 1000 * np.array(self.proc_times), 1000 * np.array(self.cpu_times)
        rospy.loginfo(f"road_detection: found {self.found}/{self.frames} frames; callback of the last "
                      f"{wall.size}: median {np.median(wall):.2f} ms (CPU {np.median(cpu):.2f} ms), "
                      f"p95 {np.percentile(wall, 95):.2f} ms")

    def _publish_stages(self, img: Image, header: Header, res) -> None:  # noqa: ANN001 - FrameResult
        if self.pub_edges.get_num_connections():
            self.pub_edges.publish(mono_image(img.header, res.edges))
        if self.pub_ground.get_num_connections():
            self.pub_ground.publish(cloud(header, res.points))
        if self.pub_lines.get_num_connections() and res.estimate.found:
            parts = [(m.points, np.full(m.points.shape[0], i, np.float32))
                     for i, m in enumerate(res.estimate.markings) if m.seen]
            if parts:
                self.pub_lines.publish(cloud(header, np.vstack([p for p, _ in parts]),
                                             np.concatenate([lab for _, lab in parts])))


def main() -> None:
    run_node("road_detection", read_settings, RoadDetectionNode)
