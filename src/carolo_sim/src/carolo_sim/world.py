"""The pybullet world: ground plane, static obstacle boxes and the URDF robot driven by its wheels.

Nothing here knows ROS: the simulator node calls step() and reads the sensor models.
"""
from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
import pybullet as pb
from carolo_sim.config import RobotConfig
from carolo_sim.geometry import matrix_to_quat, planar, transform
from carolo_sim.lidar import LidarModel
from carolo_sim.track import Obstacle, Scenario
from pybullet_utils.bullet_client import BulletClient

GROUP_WORLD, GROUP_ROBOT = 1, 2
ROOT_FRAME = "base_footprint"


class RobotDescriptionError(ValueError):
    pass


def strip_footprint(urdf_xml: str) -> tuple[str, str, float]:
    """Removes the root `base_footprint` link (massless, Bullet would weld it to the world).

    Returns the URDF rooted at base_footprint's child, that child's name and its height.
    """
    try:
        root = ET.fromstring(urdf_xml)
    except ET.ParseError as e:
        raise RobotDescriptionError(f"robot_description: not valid XML: {e}") from e
    joint = next((j for j in root.findall("joint") if j.find("parent") is not None
                  and j.find("parent").get("link") == ROOT_FRAME), None)
    if joint is None:
        raise RobotDescriptionError(f"robot_description: no joint with parent link '{ROOT_FRAME}'")
    child = joint.find("child").get("link")
    origin = joint.find("origin")
    z = float(origin.get("xyz", "0 0 0").split()[2]) if origin is not None else 0.0
    root.remove(joint)
    for link in root.findall("link"):
        if link.get("name") == ROOT_FRAME:
            root.remove(link)
    return ET.tostring(root, encoding="unicode"), child, z


@dataclass
class Box:
    """A static box in the world (obstacles, walls for tests)."""

    x: float
    y: float
    yaw: float
    length: float
    width: float
    height: float
    name: str = "box"

    @staticmethod
    def from_obstacle(o: Obstacle, name: str) -> Box:
        return Box(o.x, o.y, o.yaw, o.length, o.width, o.height, name)


@dataclass
class DriveState:
    v_cmd: float = 0.0
    w_cmd: float = 0.0
    v: float = 0.0
    w: float = 0.0
    last_cmd_time: float = -math.inf


@dataclass
class EncoderState:
    ticks: np.ndarray = field(default_factory=lambda: np.zeros(2, dtype=np.int64))
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    v: float = 0.0
    w: float = 0.0
    t: float = 0.0


class SimWorld:
    def __init__(self, scenario: Scenario, cfg: RobotConfig, urdf_xml: str, seed: int = 0,
                 dt: float = 0.005, extra_boxes: list[Box] | None = None,
                 start_pose: tuple[float, float, float] | None = None) -> None:
        self.scenario = scenario
        self.cfg = cfg
        self.dt = dt
        self.t = 0.0
        self.rng = np.random.default_rng(seed)
        self.bc = BulletClient(connection_mode=pb.DIRECT)
        self.bc.setGravity(0, 0, -9.81)
        self.bc.setTimeStep(dt)
        self.bc.setPhysicsEngineParameter(numSolverIterations=30)
        self._make_ground(self.bc)
        self.boxes = [Box.from_obstacle(o, f"obstacle_{i}") for i, o in enumerate(scenario.obstacles)]
        self.boxes += list(extra_boxes or [])
        self.box_ids: dict[int, str] = {}
        for b in self.boxes:
            self.box_ids[self._make_box(self.bc, b)] = b.name
        # The lidar casts into a copy of the static world: Bullet tests every ray against the robot's
        # own links otherwise, ten times the cost, and the lidar never sees its own robot anyway.
        self.ray_bc = BulletClient(connection_mode=pb.DIRECT)
        self._make_ground(self.ray_bc)
        for b in self.boxes:
            self._make_box(self.ray_bc, b)
        self.start = start_pose if start_pose is not None else scenario.start_pose()
        self._load_robot(urdf_xml)
        self.drive = DriveState()
        self._wheel_targets = (math.nan, math.nan)
        self.encoder = EncoderState()
        self.encoder.ticks = self._wheel_ticks()
        self.lidar = LidarModel(cfg.lidar, self.rng)
        self.gyro_bias = self.rng.normal(0.0, cfg.imu.gyro_bias_sigma)
        self._imu_prev_vel: np.ndarray | None = None
        self._imu_prev_t = 0.0
        self.contacts: list[tuple[str, str, np.ndarray, float]] = []

    # -- construction ---------------------------------------------------------------------
    @staticmethod
    def _make_ground(bc: BulletClient) -> int:
        shape = bc.createCollisionShape(pb.GEOM_PLANE)
        ground = bc.createMultiBody(0, shape)
        bc.changeDynamics(ground, -1, lateralFriction=1.0)
        bc.setCollisionFilterGroupMask(ground, -1, GROUP_WORLD, 0xFF)
        return ground

    @staticmethod
    def _make_box(bc: BulletClient, b: Box) -> int:
        half = [b.length / 2, b.width / 2, b.height / 2]
        shape = bc.createCollisionShape(pb.GEOM_BOX, halfExtents=half)
        body = bc.createMultiBody(0, shape, basePosition=[b.x, b.y, b.height / 2],
                                  baseOrientation=bc.getQuaternionFromEuler([0, 0, b.yaw]))
        bc.setCollisionFilterGroupMask(body, -1, GROUP_WORLD, 0xFF)
        return body

    def _load_robot(self, urdf_xml: str) -> None:
        xml, self.base_name, self.base_z = strip_footprint(urdf_xml)
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
            f.write(xml)
            path = f.name
        x, y, yaw = self.start
        try:
            self.robot = self.bc.loadURDF(path, [x, y, self.base_z + 0.002],
                                          self.bc.getQuaternionFromEuler([0, 0, yaw]),
                                          flags=pb.URDF_USE_INERTIA_FROM_FILE)
        except pb.error as e:
            raise RobotDescriptionError(f"robot_description: pybullet could not load it: {e}") from e
        self.links = {self.base_name: -1}
        self.joints: dict[str, int] = {}
        for j in range(self.bc.getNumJoints(self.robot)):
            info = self.bc.getJointInfo(self.robot, j)
            self.joints[info[1].decode()] = j
            self.links[info[12].decode()] = j
        for name in ("left_wheel_joint", "right_wheel_joint"):
            if name not in self.joints:
                raise RobotDescriptionError(f"robot_description: joint '{name}' missing")
        self.wheel_joints = [self.joints["left_wheel_joint"], self.joints["right_wheel_joint"]]
        g = self.cfg.geometry
        for link, idx in self.links.items():
            self.bc.setCollisionFilterGroupMask(self.robot, idx, GROUP_ROBOT, GROUP_WORLD)
            if "caster" in link:
                self.bc.changeDynamics(self.robot, idx, lateralFriction=0.0, rollingFriction=0.0,
                                       spinningFriction=0.0)
        for j in self.wheel_joints:
            self.bc.changeDynamics(self.robot, j, lateralFriction=g.wheel_mu, spinningFriction=0.001,
                                   rollingFriction=0.0, anisotropicFriction=[1, g.wheel_mu2 / g.wheel_mu, 1])
        for j in range(self.bc.getNumJoints(self.robot)):
            if j not in self.wheel_joints:
                self.bc.setJointMotorControl2(self.robot, j, pb.VELOCITY_CONTROL, force=0)
        info = self.bc.getDynamicsInfo(self.robot, -1)
        self._com_in_base = transform(info[3], info[4])
        self._base_in_com = np.linalg.inv(self._com_in_base)
        self.link_offsets = self._fixed_link_offsets()

    def _fixed_link_offsets(self) -> dict[str, np.ndarray]:
        """Poses of the rigidly attached links relative to the base link (URDF link frames)."""
        T_wb = self.base_link_pose()
        T_bw = np.linalg.inv(T_wb)
        out = {}
        for name, idx in self.links.items():
            if idx < 0:
                continue
            st = self.bc.getLinkState(self.robot, idx, computeForwardKinematics=True)
            out[name] = T_bw @ transform(st[4], st[5])
        return out

    # -- state ----------------------------------------------------------------------------
    def base_link_pose(self) -> np.ndarray:
        """The URDF frame of the base link (Bullet reports the base's centre of mass)."""
        pos, orn = self.bc.getBasePositionAndOrientation(self.robot)
        return transform(pos, orn) @ self._base_in_com

    def footprint_pose(self) -> np.ndarray:
        T = self.base_link_pose()
        return T @ planar(0, 0, 0, -self.base_z)

    def link_pose(self, name: str) -> np.ndarray:
        return self.base_link_pose() @ self.link_offsets[name]

    def pose2d(self) -> tuple[float, float, float]:
        T = self.footprint_pose()
        return float(T[0, 3]), float(T[1, 3]), math.atan2(T[1, 0], T[0, 0])

    def body_twist(self) -> tuple[np.ndarray, np.ndarray]:
        """Linear velocity of the base_footprint origin and angular velocity, in the base frame."""
        lin, ang = self.bc.getBaseVelocity(self.robot)
        R = self.base_link_pose()[:3, :3]
        w = np.array(ang)
        r_fp = R @ (np.array([0, 0, -self.base_z]) - self._com_in_base[:3, 3])
        v_fp = np.array(lin) + np.cross(w, r_fp)
        return R.T @ v_fp, R.T @ w

    # -- actuation and stepping -------------------------------------------------------------
    def command(self, v: float, w: float) -> None:
        d = self.cfg.drive
        self.drive.v_cmd = float(np.clip(v, -d.max_linear_velocity, d.max_linear_velocity))
        self.drive.w_cmd = float(np.clip(w, -d.max_angular_velocity, d.max_angular_velocity))
        self.drive.last_cmd_time = self.t

    def _drive_update(self) -> None:
        d, s = self.cfg.drive, self.drive
        if self.t - s.last_cmd_time > d.cmd_timeout:
            s.v_cmd = s.w_cmd = 0.0
        dv = d.max_linear_acceleration * self.dt
        dw = d.max_angular_acceleration * self.dt
        s.v += float(np.clip(s.v_cmd - s.v, -dv, dv))
        s.w += float(np.clip(s.w_cmd - s.w, -dw, dw))
        g = self.cfg.geometry
        wl = (s.v - s.w * g.wheel_separation / 2) / g.wheel_radius
        wr = (s.v + s.w * g.wheel_separation / 2) / g.wheel_radius
        if (wl, wr) != self._wheel_targets:
            self._wheel_targets = (wl, wr)
            self.bc.setJointMotorControlArray(self.robot, self.wheel_joints, pb.VELOCITY_CONTROL,
                                              targetVelocities=[wl, wr], forces=[d.max_wheel_torque] * 2)

    def step(self) -> None:
        self._drive_update()
        self.bc.stepSimulation()
        self.t += self.dt
        self.contacts = []
        for c in self.bc.getContactPoints(bodyA=self.robot):
            if c[2] in self.box_ids:
                link = next((n for n, i in self.links.items() if i == c[3]), str(c[3]))
                self.contacts.append((self.box_ids[c[2]], link, np.array(c[5]), float(c[9])))

    # -- sensors --------------------------------------------------------------------------
    def scan(self) -> np.ndarray:
        c = self.cfg.lidar
        T = self.link_pose("hokuyo_link")
        dirs2 = self.lidar.directions()
        local = np.column_stack([dirs2, np.zeros(len(dirs2))])
        dirs = local @ T[:3, :3].T
        origin = T[:3, 3]
        start = origin + dirs * 0.0
        end = origin + dirs * c.range_max
        hits = self.ray_bc.rayTestBatch(start.tolist(), end.tolist())
        frac = np.array([h[2] if h[0] >= 0 else np.inf for h in hits])
        return self.lidar.apply(frac * c.range_max)

    def _wheel_ticks(self) -> np.ndarray:
        tpr = self.cfg.encoder.ticks_per_revolution
        states = self.bc.getJointStates(self.robot, self.wheel_joints)
        return np.floor(np.array([s[0] for s in states]) / (2 * math.pi) * tpr).astype(np.int64)

    def wheel_states(self) -> tuple[np.ndarray, np.ndarray]:
        states = self.bc.getJointStates(self.robot, self.wheel_joints)
        return np.array([s[0] for s in states]), np.array([s[1] for s in states])

    def update_encoder_odometry(self) -> EncoderState:
        """Integrates the wheel encoder ticks since the last call with the nominal odometry model."""
        e, g, c = self.encoder, self.cfg.geometry, self.cfg.encoder
        ticks = self._wheel_ticks()
        d_ticks = ticks - e.ticks
        e.ticks = ticks
        per_tick = 2 * math.pi * g.wheel_radius / c.ticks_per_revolution
        dl = d_ticks[0] * per_tick
        dr = d_ticks[1] * per_tick / c.diameter_ratio
        ds = (dl + dr) / 2
        dyaw = (dr - dl) / (g.wheel_separation / c.separation_factor)
        e.x += ds * math.cos(e.yaw + dyaw / 2)
        e.y += ds * math.sin(e.yaw + dyaw / 2)
        e.yaw = math.remainder(e.yaw + dyaw, 2 * math.pi)
        dt = self.t - e.t
        if dt > 0:
            e.v, e.w = ds / dt, dyaw / dt
        e.t = self.t
        return e

    def imu(self) -> tuple[tuple[float, float, float, float], np.ndarray, np.ndarray]:
        """Orientation (world), angular velocity and specific force in the imu_link frame, noisy."""
        c = self.cfg.imu
        R = self.link_pose("imu_link")[:3, :3]
        lin, ang = self.bc.getBaseVelocity(self.robot)
        lin = np.array(lin)
        period = self.t - self._imu_prev_t if self._imu_prev_vel is not None else 0.0
        acc_w = (lin - self._imu_prev_vel) / period if period > 0 else np.zeros(3)
        self._imu_prev_vel, self._imu_prev_t = lin, self.t
        noise = self.rng.standard_normal(8)
        if period > 0:
            self.gyro_bias += c.gyro_bias_walk * math.sqrt(period) * noise[7]
        gyro = R.T @ np.array(ang) + c.angular_velocity_noise * noise[0:3]
        gyro[2] += self.gyro_bias
        accel = R.T @ (acc_w + np.array([0, 0, 9.81])) + c.linear_acceleration_noise * noise[3:6]
        yaw_noise = c.orientation_noise * noise[6]
        cy, sy = math.cos(yaw_noise), math.sin(yaw_noise)
        Rn = R @ np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        return matrix_to_quat(Rn), gyro, accel

    def close(self) -> None:
        self.bc.disconnect()
        self.ray_bc.disconnect()

