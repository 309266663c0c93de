"""The pybullet world: ground plane, static obstacle and roadside boxes and the URDF robot driven by its wheels.

Nothing here knows ROS: the simulator node calls step() and reads the sensor models.
"""
from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np
import pybullet as pb
from carolo_course.config import RobotConfig
from carolo_course.geometry import transform, wrap_angle
from carolo_course.roadside import Block
from carolo_course.track import Obstacle, Scenario
from carolo_sim.lidar import LidarModel
from pybullet_utils.bullet_client import BulletClient

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Pose = tuple[Vec3, Quat]


def rotate(R: tuple[float, ...], v: Vec3) -> Vec3:
    """R·v for a row-major 3x3 rotation (pybullet's getMatrixFromQuaternion)."""
    return (R[0] * v[0] + R[1] * v[1] + R[2] * v[2], R[3] * v[0] + R[4] * v[1] + R[5] * v[2],
            R[6] * v[0] + R[7] * v[1] + R[8] * v[2])


def rotate_back(R: tuple[float, ...], v: Vec3) -> Vec3:
    """Rᵀ·v: a world vector in the rotated frame."""
    return (R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
            R[2] * v[0] + R[5] * v[1] + R[8] * v[2])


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


@dataclass(frozen=True)
class Box(Block):
    """A static box in the world (obstacles, roadside objects, walls for tests): a course's block
    with the name a contact reports."""

    name: str = "box"

    @staticmethod
    def from_obstacle(o: Obstacle, name: str) -> Box:
        return Box.from_block(o.block(), name)

    @staticmethod
    def from_block(b: Block, name: str) -> Box:
        return Box(b.x, b.y, b.yaw, b.length, b.width, b.height, name)


def scenario_boxes(scenario: Scenario) -> list[Box]:
    """The scenario's static bodies: `obstacle_<i>` on the road, `roadside_<i>` beside it (all the
    blocks of a wall carry its name, so a contact names the object)."""
    boxes = [Box.from_obstacle(o, f"obstacle_{i}") for i, o in enumerate(scenario.obstacles)]
    boxes += [Box.from_block(b, f"roadside_{i}") for i, ob in enumerate(scenario.roadside) for b in ob.blocks]
    return boxes


@dataclass
class DriveState:
    v_cmd: float = 0.0
    w_cmd: float = 0.0
    v: float = 0.0
    w: float = 0.0
    last_cmd_time: float = -math.inf


@dataclass
class EncoderState:
    ticks: tuple[int, int] = (0, 0)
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
        self.boxes = scenario_boxes(scenario) + list(extra_boxes or [])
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
        self._imu_prev_vel: Vec3 | None = None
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
        self._base_in_com_pq = pb.invertTransform(info[3], info[4])
        self._footprint_in_base_pq = ((0.0, 0.0, -self.base_z), (0.0, 0.0, 0.0, 1.0))
        # from the centre of mass to the base_footprint origin, in the base frame
        com = info[3]
        self._com_to_footprint = (-com[0], -com[1], -self.base_z - com[2])
        self.link_offsets_pq = self._fixed_link_offsets()

    def _fixed_link_offsets(self) -> dict[str, Pose]:
        """Poses of the rigidly attached links relative to the base link (URDF link frames)."""
        base_inv = pb.invertTransform(*self.base_link_pq())
        out = {}
        for name, idx in self.links.items():
            if idx < 0:
                continue
            st = self.bc.getLinkState(self.robot, idx, computeForwardKinematics=True)
            out[name] = pb.multiplyTransforms(*base_inv, st[4], st[5])
        return out

    # -- state ----------------------------------------------------------------------------
    # Poses as (position, quaternion) tuples composed by Bullet: the sensors ask for them hundreds
    # of times a simulated second, where 4x4 numpy products cost more than the physics step.
    def base_link_pq(self) -> Pose:
        """The URDF frame of the base link (Bullet reports the base's centre of mass)."""
        pos, orn = self.bc.getBasePositionAndOrientation(self.robot)
        return pb.multiplyTransforms(pos, orn, *self._base_in_com_pq)

    def footprint_pq(self) -> Pose:
        return pb.multiplyTransforms(*self.base_link_pq(), *self._footprint_in_base_pq)

    def link_pq(self, name: str) -> Pose:
        return pb.multiplyTransforms(*self.base_link_pq(), *self.link_offsets_pq[name])

    def base_link_pose(self) -> np.ndarray:
        return transform(*self.base_link_pq())

    def footprint_pose(self) -> np.ndarray:
        return transform(*self.footprint_pq())

    def link_pose(self, name: str) -> np.ndarray:
        return transform(*self.link_pq(name))

    def pose2d(self) -> tuple[float, float, float]:
        (x, y, _), q = self.footprint_pq()
        return x, y, pb.getEulerFromQuaternion(q)[2]  # Bullet's yaw (= quat_to_yaw): 1/70 of its time

    def body_twist(self) -> tuple[Vec3, Vec3]:
        """Linear velocity of the base_footprint origin and angular velocity, in the base frame."""
        lin, ang = self.bc.getBaseVelocity(self.robot)
        R = pb.getMatrixFromQuaternion(self.base_link_pq()[1])
        r = rotate(R, self._com_to_footprint)
        v = (lin[0] + ang[1] * r[2] - ang[2] * r[1], lin[1] + ang[2] * r[0] - ang[0] * r[2],
             lin[2] + ang[0] * r[1] - ang[1] * r[0])
        return rotate_back(R, v), rotate_back(R, ang)

    # -- actuation and stepping -------------------------------------------------------------
    def command(self, v: float, w: float) -> None:
        d = self.cfg.drive
        self.drive.v_cmd = min(max(float(v), -d.max_linear_velocity), d.max_linear_velocity)
        self.drive.w_cmd = min(max(float(w), -d.max_angular_velocity), d.max_angular_velocity)
        self.drive.last_cmd_time = self.t

    def _drive_update(self) -> None:
        d, s = self.cfg.drive, self.drive
        if self.t - s.last_cmd_time > d.cmd_timeout:
            s.v_cmd = s.w_cmd = 0.0
        dv = d.max_linear_acceleration * self.dt
        dw = d.max_angular_acceleration * self.dt
        # plain floats: numpy's scalar clip costs more than the rest of the update
        s.v += min(max(s.v_cmd - s.v, -dv), dv)
        s.w += min(max(s.w_cmd - s.w, -dw), dw)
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

    def _wheel_ticks(self) -> tuple[int, int]:
        tpr = self.cfg.encoder.ticks_per_revolution
        left, right = self.bc.getJointStates(self.robot, self.wheel_joints)
        return math.floor(left[0] / (2 * math.pi) * tpr), math.floor(right[0] / (2 * math.pi) * tpr)

    def wheel_states(self) -> tuple[list[float], list[float]]:
        """Positions and velocities of the left and right wheel joints."""
        states = self.bc.getJointStates(self.robot, self.wheel_joints)
        return [s[0] for s in states], [s[1] for s in states]

    def update_encoder_odometry(self) -> EncoderState:
        """Integrates the wheel encoder ticks since the last call with the nominal odometry model."""
        e, g, c = self.encoder, self.cfg.geometry, self.cfg.encoder
        ticks = self._wheel_ticks()
        d_ticks = (ticks[0] - e.ticks[0], ticks[1] - e.ticks[1])
        e.ticks = ticks
        per_tick = 2 * math.pi * g.wheel_radius / c.ticks_per_revolution
        dl = d_ticks[0] * per_tick
        dr = d_ticks[1] * per_tick / c.diameter_ratio
        ds = (dl + dr) / 2
        dyaw = (dr - dl) / (g.wheel_separation / c.separation_factor)
        e.x += ds * math.cos(e.yaw + dyaw / 2)
        e.y += ds * math.sin(e.yaw + dyaw / 2)
        e.yaw = wrap_angle(e.yaw + dyaw)
        dt = self.t - e.t
        if dt > 0:
            e.v, e.w = ds / dt, dyaw / dt
        e.t = self.t
        return e

    def imu(self) -> tuple[Quat, Vec3, Vec3]:
        """Orientation (world), angular velocity and specific force in the imu_link frame, noisy."""
        c = self.cfg.imu
        _, q = self.link_pq("imu_link")
        R = pb.getMatrixFromQuaternion(q)
        lin, ang = self.bc.getBaseVelocity(self.robot)
        prev = self._imu_prev_vel
        period = self.t - self._imu_prev_t if prev is not None else 0.0
        if period > 0:
            acc_w = ((lin[0] - prev[0]) / period, (lin[1] - prev[1]) / period, (lin[2] - prev[2]) / period + 9.81)
        else:
            acc_w = (0.0, 0.0, 9.81)
        self._imu_prev_vel, self._imu_prev_t = lin, self.t
        n = self.rng.standard_normal(8).tolist()
        if period > 0:
            self.gyro_bias += c.gyro_bias_walk * math.sqrt(period) * n[7]
        g = rotate_back(R, ang)
        sg = c.angular_velocity_noise
        gyro = (g[0] + sg * n[0], g[1] + sg * n[1], g[2] + sg * n[2] + self.gyro_bias)
        a = rotate_back(R, acc_w)
        sa = c.linear_acceleration_noise
        accel = (a[0] + sa * n[3], a[1] + sa * n[4], a[2] + sa * n[5])
        half = 0.5 * c.orientation_noise * n[6]  # a yaw error about the sensor's z axis
        _, q_noisy = pb.multiplyTransforms((0, 0, 0), q, (0, 0, 0), (0.0, 0.0, math.sin(half), math.cos(half)))
        return q_noisy, gyro, accel

    def close(self) -> None:
        self.bc.disconnect()
        self.ray_bc.disconnect()

