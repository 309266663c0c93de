"""ROS glue of the simulated camera in Python (`camera_renderer_py`; the C++ `camera_renderer` is
sim.launch's default and draws the same frames): renders a frame for every camera trigger.

The simulator publishes, at the camera rate, the true world poses of the camera's optical frame and
of base_footprint (`simulator/camera_trigger`, a PoseArray stamped with the exposure time). This
node renders the frame for that pose and publishes `camera/image_raw` + `camera/camera_info` with
the same stamp. Rendering in its own process lets the physics and the camera run on two cores; the
frame reaches subscribers one render time after its exposure, as a real camera's does.
"""
from __future__ import annotations

import json
import threading
import time

import numpy as np
import rospy
from carolo_course.faults import FaultSchedule
from carolo_course.geometry import transform
from carolo_sim.camera import PinholeCamera
from carolo_sim.camera_scene import renderer_from_scene
from carolo_sim.ros_time import drop_own_clock_subscription, set_own_time
from geometry_msgs.msg import Pose, PoseArray
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String

STATS_EVERY = 300  # frames between ~stats messages


def pose_matrix(p: Pose) -> np.ndarray:
    q = p.orientation
    return transform((p.position.x, p.position.y, p.position.z), (q.x, q.y, q.z, q.w))


def camera_info_msg(cam: PinholeCamera) -> CameraInfo:
    K = cam.K
    info = CameraInfo()
    info.header.frame_id = "camera_optical_frame"
    info.width, info.height = cam.width, cam.height
    info.distortion_model = "plumb_bob"
    info.D = [0.0] * 5
    info.K = K.flatten().tolist()
    info.R = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    info.P = [K[0, 0], 0, K[0, 2], 0, 0, K[1, 1], K[1, 2], 0, 0, 0, 1, 0]
    return info


def wait_for_scene(name: str, timeout: float) -> dict:
    """The simulator sets its camera scene once it has built the road texture."""
    deadline = time.monotonic() + timeout
    while not rospy.is_shutdown():
        if rospy.has_param(name):
            return rospy.get_param(name)
        if time.monotonic() > deadline:
            break
        time.sleep(0.05)
    raise ValueError(f"{name}: not set within {timeout} s (is the simulator running?)")


class CameraNode:
    def __init__(self) -> None:
        sim = rospy.get_param("~simulator", "simulator")
        scene_name = rospy.resolve_name(f"{sim}/camera_scene")
        scene = wait_for_scene(scene_name, float(rospy.get_param("~scene_timeout", 60.0)))
        self.renderer, self.obstacles, faults = renderer_from_scene(scene, scene_name)
        self.faults = FaultSchedule(faults, "camera")
        self.pinhole = self.renderer.camera
        c = self.pinhole
        self.dark = np.zeros((c.height, c.width, 3), np.uint8)
        self.info = camera_info_msg(self.pinhole)
        # synchronous: a slow reader throttles the camera (and through its acknowledgements the
        # simulation) instead of losing frames
        self.pub_image = rospy.Publisher("camera/image_raw", Image, queue_size=None, tcp_nodelay=True)
        self.pub_info = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=None, tcp_nodelay=True)
        self.pub_stats = rospy.Publisher("~stats", String, queue_size=1, latch=True)
        self.frames, self.busy_s = 0, 0.0
        self.lock = threading.Lock()
        self.trigger_topic = rospy.resolve_name(f"{sim}/camera_trigger")
        rospy.Subscriber(self.trigger_topic, PoseArray, self.on_trigger, queue_size=10, tcp_nodelay=True)

    def on_trigger(self, msg: PoseArray) -> None:
        if len(msg.poses) != 2:
            rospy.logwarn_throttle(5.0, f"camera: {self.trigger_topic} needs 2 poses "
                                        f"(camera, base_footprint), got {len(msg.poses)}; frame dropped")
            return
        c0 = time.perf_counter()
        set_own_time(msg.header.stamp)
        t = msg.header.stamp.to_sec()
        if self.faults.active(t):
            img = self.dark
        else:
            img = self.renderer.render(pose_matrix(msg.poses[0]), pose_matrix(msg.poses[1]), self.obstacles)
        out = Image()
        out.header.stamp = msg.header.stamp
        out.header.frame_id = "camera_optical_frame"
        out.height, out.width = img.shape[:2]
        out.encoding = "rgb8"
        out.step = img.shape[1] * 3
        out.data = img.tobytes()
        self.pub_image.publish(out)
        self.info.header.stamp = msg.header.stamp
        self.pub_info.publish(self.info)
        with self.lock:
            self.frames += 1
            self.busy_s += time.perf_counter() - c0
            if self.frames % STATS_EVERY == 0:
                self.pub_stats.publish(String(json.dumps({
                    "frames": self.frames, "ms_per_frame": 1000 * self.busy_s / self.frames,
                    "cpu_seconds": time.process_time(), "sim_time": t})))


def main() -> None:
    rospy.init_node("camera_renderer")
    drop_own_clock_subscription()  # its time is the exposure stamp of each trigger
    try:
        CameraNode()
    except ValueError as e:
        rospy.logfatal(f"camera_renderer: {e}")
        raise SystemExit(1) from e
    rospy.spin()
