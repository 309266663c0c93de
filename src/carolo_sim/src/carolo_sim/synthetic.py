"""Synthetic camera frames from the simulator's renderer at known poses (tests, benchmark, offline
laps): the camera pose comes from the robot configuration exactly as the URDF builds it."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from carolo_course.config import RobotConfig, load_robot_config
from carolo_course.geometry import planar_pose, rpy_to_matrix
from carolo_course.track import Obstacle, Scenario, load_scenario
from carolo_sim.camera import CameraRenderer, PinholeCamera, RoadTexture

ROBOT_CONFIG = Path(__file__).resolve().parents[3] / "carolo_description" / "config" / "arlobot.yaml"


def camera_in_base(cfg: RobotConfig) -> np.ndarray:
    """base_footprint -> camera_optical_frame as the URDF chains it (camera_link, then optical)."""
    g = cfg.geometry
    link = np.eye(4)
    link[:3, :3] = rpy_to_matrix(0.0, g.camera_pitch, 0.0)
    link[:3, 3] = [g.camera_x, 0.0, g.camera_height]
    optical = np.eye(4)
    optical[:3, :3] = rpy_to_matrix(-math.pi / 2, 0.0, -math.pi / 2)
    return link @ optical


def pose3d(T2: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:2, :2], T[:2, 3] = T2[:2, :2], T2[:2, 2]
    return T


class SyntheticCamera:
    def __init__(self, scenario: str | Scenario = "default", noise: bool = True, seed: int = 0,
                 config: Path = ROBOT_CONFIG) -> None:
        self.scenario = load_scenario(scenario) if isinstance(scenario, str) else scenario
        self.cfg = load_robot_config(config)
        c, g = self.cfg.camera, self.cfg.geometry
        self.camera = PinholeCamera(c.width, c.height, c.hfov)
        self.texture = RoadTexture(self.scenario.track, c.texture_resolution)
        self.renderer = CameraRenderer(self.camera, self.texture, c.noise_sigma if noise else 0.0, seed,
                                       g.base_radius, g.base_z + g.base_height,
                                       roadside=[b for ob in self.scenario.roadside for b in ob.blocks])
        self.T_base_cam = camera_in_base(self.cfg)

    @property
    def K(self) -> np.ndarray:
        return self.camera.K

    def pose_on_track(self, s: float, offset: float, yaw_offset: float = 0.0) -> np.ndarray:
        """Planar world pose (3×3) at arc s, `offset` m left of the centre line, turned by yaw_offset."""
        x, y, yaw = self.scenario.track.pose_at(s, offset)
        return planar_pose(float(x[0]), float(y[0]), float(yaw[0]) + yaw_offset)

    def render(self, T_world_base: np.ndarray, obstacles: list[Obstacle] | None = None) -> np.ndarray:
        Tb = pose3d(T_world_base)
        obs = self.scenario.obstacles if obstacles is None else obstacles
        return self.renderer.render(Tb @ self.T_base_cam, Tb, obs)
