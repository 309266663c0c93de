#!/usr/bin/env python3
"""The C++ camera renderer draws what the Python reference draws (run by camera_renderer.test).

The test node plays the simulator: it publishes the camera scenes (slam_obstacles: the obstacles of
obstacles_right and roadside objects, noise off; the same course with noise) and triggers at robot
poses beside and in front of obstacles and turned towards roadside objects, then compares every
frame with carolo_sim.camera's rendering of the same pose, and with the Python node's frame.
"""
from __future__ import annotations

import math
import os
import subprocess
import tempfile
import threading
import unittest
from pathlib import Path

import numpy as np
import roslib.packages
import rospkg
import rospy
import rostest
from carolo_course.config import load_robot_config
from carolo_course.geometry import matrix_to_quat, planar, rpy_to_matrix
from carolo_course.track import load_scenario
from carolo_sim.camera import ROADSIDE_RGB
from carolo_sim.camera_scene import camera_scene, renderer_from_scene
from carolo_testing.waiting import wait_until
from geometry_msgs.msg import Pose, PoseArray
from sensor_msgs.msg import CameraInfo, Image

WALL_TIMEOUT = 30.0
OPTICAL = rpy_to_matrix(-math.pi / 2, 0, -math.pi / 2)
DARK = (50.0, 51.0)  # s of trigger time with a covered lens


def pose_msg(T: np.ndarray) -> Pose:
    p = Pose()
    p.position.x, p.position.y, p.position.z = (float(v) for v in T[:3, 3])
    q = matrix_to_quat(T[:3, :3])
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = q
    return p




class Camera:
    """One renderer under test: its scene parameter, trigger publisher and received frames."""

    def __init__(self, ns: str, scene: dict) -> None:
        self.scene = scene
        rospy.set_param(f"{ns}simulator/camera_scene", scene)
        self.reference, self.obstacles, _ = renderer_from_scene(scene)
        self.frames: dict[float, Image] = {}
        self.infos: dict[float, CameraInfo] = {}
        self.lock = threading.Lock()
        rospy.Subscriber(f"{ns}camera/image_raw", Image, self._on_image, queue_size=50, buff_size=1 << 24)
        rospy.Subscriber(f"{ns}camera/camera_info", CameraInfo, self._on_info, queue_size=50)
        self.pub = rospy.Publisher(f"{ns}simulator/camera_trigger", PoseArray, queue_size=50)
        wait_until(lambda: self.pub.get_num_connections() > 0, f"{ns}camera_renderer to subscribe its trigger",
                   WALL_TIMEOUT)

    def _on_image(self, m: Image) -> None:
        with self.lock:
            self.frames[round(m.header.stamp.to_sec(), 6)] = m

    def _on_info(self, m: CameraInfo) -> None:
        with self.lock:
            self.infos[round(m.header.stamp.to_sec(), 6)] = m

    def shoot(self, t: float, T_wc: np.ndarray, T_wb: np.ndarray, n_poses: int = 2) -> Image | None:
        msg = PoseArray()
        msg.header.stamp = rospy.Time.from_sec(t)
        msg.header.frame_id = "world"
        msg.poses = [pose_msg(T_wc), pose_msg(T_wb)][:n_poses]
        self.pub.publish(msg)
        if n_poses != 2:
            return None
        key = round(t, 6)
        wait_until(lambda: key in self.frames and key in self.infos, f"the frame of t={t}", WALL_TIMEOUT)
        img = self.frames[key]
        return np.frombuffer(img.data, np.uint8).reshape(img.height, img.width, 3)


class CameraRendererTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        rospy.init_node("rt_camera_renderer")
        ws = Path(rospkg.RosPack().get_path("carolo_description"))
        cls.cfg = load_robot_config(ws / "config" / "arlobot.yaml")
        cls.scenario = load_scenario("slam_obstacles")
        cls.cache = Path(tempfile.mkdtemp(prefix="camera_scene_"))
        cls.cfg.camera.noise_sigma = 0.0
        clean = camera_scene(cls.scenario, cls.cfg, seed=0, cache_dir=cls.cache)
        clean["dark_windows"] = [list(DARK)]
        cls.clean = Camera("/", clean)
        cls.python_node = Camera("/py/", clean)
        cls.cfg.camera.noise_sigma = 0.02
        cls.noisy = Camera("/noisy/", camera_scene(cls.scenario, cls.cfg, seed=3, cache_dir=cls.cache))
        cls.t = 1.0

    def mount(self) -> np.ndarray:
        g = self.cfg.geometry
        mount = np.eye(4)
        mount[:3, :3] = rpy_to_matrix(0, g.camera_pitch, 0) @ OPTICAL
        mount[:3, 3] = (g.camera_x, 0, g.camera_height)
        return mount

    def roadside_poses(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Robot poses in the right lane 1.5 m before every third roadside object (both sides),
        turned 0.6 rad towards it."""
        tr, mount = self.scenario.track, self.mount()
        out = []
        for ob in self.scenario.roadside[::3]:
            x, y, yaw = (float(v[0]) for v in tr.pose_at(ob.s - 1.5, tr.lane_offset("right")))
            T_wb = planar(x, y, yaw + (0.6 if ob.side == "left" else -0.6))
            out.append((T_wb @ mount, T_wb))
        return out

    def poses(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Robot poses in the right lane from 1.5 m before to beside each obstacle, some yawed."""
        tr, mount = self.scenario.track, self.mount()
        out = []
        for ob in self.scenario.obstacles:
            for ds, lane, dyaw in ((-1.5, "right", 0.0), (-0.7, "right", 0.25), (-0.45, "left", -0.3),
                                   (0.0, "left", 0.0)):
                x, y, yaw = (float(v[0]) for v in tr.pose_at(ob.s + ds, tr.lane_offset(lane)))
                T_wb = planar(x, y, yaw + dyaw)
                out.append((T_wb @ mount, T_wb))
        return out

    @classmethod
    def next_t(cls) -> float:
        """A fresh exposure time (unittest makes a new instance per test: the count is the class's)."""
        cls.t += 1.0 / 30.0
        return cls.t

    def test_frames_equal_the_python_reference(self) -> None:
        worst = 1.0
        for T_wc, T_wb in self.poses() + self.roadside_poses():
            img = self.clean.shoot(self.next_t(), T_wc, T_wb)
            ref = self.clean.reference.render(T_wc, T_wb, self.clean.obstacles)
            same = float(np.all(img == ref, axis=2).mean())
            worst = min(worst, same)
            # the obstacle is in view in some frames: the comparison covers the boxes too
            self.assertGreaterEqual(same, 0.999, f"only {same:.4%} of the pixels equal the reference")
        rospy.loginfo(f"camera_renderer: worst frame {worst:.6%} of the pixels equal to the reference")

    def test_python_node_draws_the_same_frames(self) -> None:
        for T_wc, T_wb in self.poses()[::3]:
            t = self.next_t()
            cpp = self.clean.shoot(t, T_wc, T_wb)
            py = self.python_node.shoot(t, T_wc, T_wb)
            same = float(np.all(cpp == py, axis=2).mean())
            self.assertGreaterEqual(same, 0.999, f"only {same:.4%} of the pixels equal between the nodes")

    def test_obstacles_are_in_view(self) -> None:
        colour = np.array([190, 120, 60])
        seen = 0
        for T_wc, T_wb in self.poses()[:8]:
            img = self.clean.shoot(self.next_t(), T_wc, T_wb)
            shade = img.astype(float) / colour
            seen += int(np.any(np.all(np.abs(shade - shade[..., :1]) < 0.02, axis=2) & (img[..., 0] > 80)))
        self.assertGreaterEqual(seen, 4, "the poses are meant to look at the boxes")

    def test_roadside_objects_are_in_view(self) -> None:
        shades = [np.floor(np.array(ROADSIDE_RGB) * (0.6 + 0.1 * k)) for k in range(1, 5)]
        for T_wc, T_wb in self.roadside_poses():
            img = self.clean.shoot(self.next_t(), T_wc, T_wb)
            drawn = int(np.any([np.all(img == s, axis=2) for s in shades], axis=0).sum())
            self.assertGreater(drawn, 100, "the poses are meant to look at the roadside objects")

    def test_camera_info_is_the_pinhole_model(self) -> None:
        T_wc, T_wb = self.poses()[0]
        t = self.next_t()
        self.clean.shoot(t, T_wc, T_wb)
        info = self.clean.infos[round(t, 6)]
        K = self.clean.reference.camera.K
        np.testing.assert_allclose(np.array(info.K).reshape(3, 3), K, atol=1e-9)
        self.assertEqual((info.width, info.height), (self.clean.reference.camera.width,
                                                     self.clean.reference.camera.height))
        self.assertEqual(info.header.frame_id, "camera_optical_frame")
        self.assertEqual(self.clean.frames[round(t, 6)].encoding, "rgb8")

    def test_dark_window_gives_black_frames_and_ends(self) -> None:
        T_wc, T_wb = self.poses()[0]
        self.assertFalse(self.clean.shoot(DARK[0] + 0.5, T_wc, T_wb).any())
        self.assertTrue(self.clean.shoot(DARK[1] + 0.5, T_wc, T_wb).any())

    def test_malformed_trigger_is_dropped_and_the_node_carries_on(self) -> None:
        T_wc, T_wb = self.poses()[0]
        bad_t = self.next_t()
        self.clean.shoot(bad_t, T_wc, T_wb, n_poses=1)
        img = self.clean.shoot(self.next_t(), T_wc, T_wb)
        self.assertIsNotNone(img)
        stamps = sorted(self.clean.frames)
        self.assertFalse(round(bad_t, 6) in self.clean.frames, f"a frame for the malformed trigger at {bad_t} "
                                                               f"(frames at {stamps[-5:]})")

    def test_noise_has_the_configured_sigma(self) -> None:
        T_wc, T_wb = self.poses()[0]
        ref = self.clean.reference.render(T_wc, T_wb, self.clean.obstacles).astype(float)
        a = self.noisy.shoot(self.next_t(), T_wc, T_wb).astype(float)
        b = self.noisy.shoot(self.next_t(), T_wc, T_wb).astype(float)
        road = ref[..., 0] == 20  # far from saturation at sigma 0.02
        d = (a - ref)[road]
        self.assertAlmostEqual(float(d.mean()), 0.0, delta=0.1)
        self.assertAlmostEqual(float(d.std()), 0.02 * 255, delta=0.02 * 255 * 0.05)
        self.assertGreater(float(np.abs(a - b).sum()), 0.0, "two frames carry the same noise")

    def test_bad_scene_stops_the_node_naming_the_field(self) -> None:
        scene = dict(self.clean.scene, texture=str(self.cache / "missing.png"))
        rospy.set_param("/bad/simulator/camera_scene", scene)
        found = roslib.packages.find_node("carolo_sim", "camera_renderer")
        self.assertTrue(found, "camera_renderer binary not found")
        proc = subprocess.run([found[0], "__name:=bad_camera_renderer"], capture_output=True, text=True, timeout=60,
                              env=dict(os.environ, ROS_NAMESPACE="/bad"))
        self.assertEqual(proc.returncode, 1)
        self.assertIn("/bad/simulator/camera_scene/texture", proc.stdout + proc.stderr)


if __name__ == "__main__":
    rostest.rosrun("carolo_sim", "camera_renderer", CameraRendererTest)
