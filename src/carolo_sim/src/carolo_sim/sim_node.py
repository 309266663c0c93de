"""ROS glue of the simulator: parameters in, sensor topics, /clock, tf and ground truth out."""
from __future__ import annotations

import collections
import math
import threading
import time
from pathlib import Path

import numpy as np
import pybullet as pb
import rospy
from carolo_course.config import RobotConfig, resolve_robot_config
from carolo_course.faults import SENSORS, FaultSchedule
from carolo_course.geometry import yaw_to_quat
from carolo_course.roadside import Block
from carolo_course.track import Obstacle, Scenario, load_scenario
from carolo_sim.camera_scene import camera_scene
from carolo_sim.ros_time import drop_own_clock_subscription, set_own_time
from carolo_sim.scheduler import RateSchedule
from carolo_sim.world import SimWorld
from geometry_msgs.msg import Point, Pose, PoseArray, TransformStamped, Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Imu, JointState, LaserScan
from std_msgs.msg import ColorRGBA, Float64, String
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

from carolo_msgs.msg import Contact, Contacts

RTF_LOG_PERIOD = 10.0  # s of sim time between achieved real-time-factor reports


def stamp(t: float) -> rospy.Time:
    return rospy.Time.from_sec(t)


def pose_msg(position: tuple[float, float, float], quat: tuple[float, float, float, float]) -> Pose:
    p = Pose()
    p.position.x, p.position.y, p.position.z = position
    o = p.orientation
    o.x, o.y, o.z, o.w = quat
    return p


class SimulatorNode:
    def __init__(self) -> None:
        scenario_ref = rospy.get_param("~scenario", "default")
        config_path = rospy.get_param("~robot_config", "")
        overrides = rospy.get_param("~config_overrides", {}) or {}
        self.rtf = float(rospy.get_param("~real_time_factor", 1.0))
        self.duration = float(rospy.get_param("~duration", 0.0))
        self.publish_odom_tf = bool(rospy.get_param("~publish_odom_tf", False))
        self.camera_enabled = bool(rospy.get_param("~camera_enabled", True))
        self.odom_frame = rospy.get_param("~odom_frame", "odom")
        self.base_frame = rospy.get_param("~base_frame", "base_footprint")
        seed = int(rospy.get_param("~seed", 0))
        dt = float(rospy.get_param("~physics_dt", 0.005))
        if self.rtf < 0 or not math.isfinite(self.rtf):
            raise ValueError(f"~real_time_factor must be >= 0 (0 = as fast as possible), got {self.rtf}")
        if not 0.0005 <= dt <= 0.02:
            raise ValueError(f"~physics_dt must be within [0.0005, 0.02] s, got {dt}")
        if not config_path:
            raise ValueError("~robot_config is empty: the robot config file (carolo_description/config/arlobot.yaml)")
        self.scenario: Scenario = load_scenario(scenario_ref)
        self.cfg: RobotConfig = resolve_robot_config(config_path, overrides)
        urdf = rospy.get_param("robot_description", "")
        if not urdf:
            raise ValueError("parameter 'robot_description' is empty: launch carolo_description first")
        self.world = SimWorld(self.scenario, self.cfg, urdf, seed=seed, dt=dt)
        self.lock = threading.Lock()
        self.faults = {k: FaultSchedule(self.scenario.faults, k) for k in SENSORS}
        self._setup_publishers()
        rospy.Subscriber("cmd_vel", Twist, self._on_cmd_vel, queue_size=5, tcp_nodelay=True)
        # the camera renderer acknowledges each frame with its camera_info; the simulation runs ahead of
        # a frame by at most two camera periods, so a slow renderer slows the simulation instead of
        # dropping frames
        self.frame_done = threading.Condition()
        self.triggers: collections.deque[float] = collections.deque(maxlen=2)
        self.last_frame = -1.0
        self.camera_ack_timeout = float(rospy.get_param("~camera_ack_timeout", 2.0))
        self.sub_frames = rospy.Subscriber("camera/camera_info", CameraInfo, self._on_frame, queue_size=2,
                                           tcp_nodelay=True)
        c = self.cfg
        self.sched = {
            "clock": RateSchedule(float(rospy.get_param("~clock_rate", 200.0))),
            "scan": RateSchedule(c.lidar.rate),
            "camera": RateSchedule(c.camera.rate if self.camera_enabled else 0.0),
            "imu": RateSchedule(c.imu.rate),
            "odom": RateSchedule(c.encoder.rate),
            "gt": RateSchedule(float(rospy.get_param("~ground_truth_rate", 50.0))),
        }
        if self.camera_enabled:
            cache = rospy.get_param("~texture_cache_dir", "")
            scene = camera_scene(self.scenario, self.cfg, seed, Path(cache) if cache else None)
            rospy.set_param("~camera_scene", scene)
        rospy.set_param("~course/length", float(self.scenario.track.length))
        rospy.set_param("~course/source", self.scenario.source)
        self.achieved_rtf = 0.0
        imu = self.cfg.imu

        def diag(values: list[float]) -> list[float]:
            return np.diag(values).flatten().tolist()

        self._cov = {
            "imu_orientation": diag([imu.orientation_noise ** 2] * 3),
            "imu_gyro": diag([imu.angular_velocity_noise ** 2] * 3),
            "imu_accel": diag([imu.linear_acceleration_noise ** 2] * 3),
            # planar robot: z, roll and pitch are not measured (large variances, as diff-drive drivers do)
            "odom_pose": diag([0.01, 0.01, 1e6, 1e6, 1e6, 0.05]),
            "odom_twist": diag([0.001, 0.001, 1e6, 1e6, 1e6, 0.01]),
        }
        self.clock_count = 0
        self.cost = {k: [0, 0.0] for k in ("step", "scan", "camera", "camera_wait", "imu", "odom", "ground_truth")}

    def _setup_publishers(self) -> None:
        sync = bool(rospy.get_param("~synchronous_publishing", True))

        def pub(name: str, typ: type, q: int | None = 5, latch: bool = False) -> rospy.Publisher:
            # rospy's queued publisher hands every message to a writer thread per subscriber, a thread
            # switch per message and subscriber that costs more than the simulation itself at high
            # real-time factors; written synchronously, a slow reader throttles the simulation instead
            # (subscribers read into their own queues, so this stays rare).
            return rospy.Publisher(name, typ, queue_size=None if sync else q, tcp_nodelay=True, latch=latch)

        self.pub_clock = pub("/clock", Clock, 20)
        self.pub_scan = pub("scan", LaserScan)
        self.pub_camera_trigger = pub("~camera_trigger", PoseArray, 2)
        self.pub_imu = pub("imu/data", Imu, 20)
        self.pub_odom = pub("encoder_odom", Odometry, 10)
        self.pub_joints = pub("joint_states", JointState, 10)
        self.pub_gt = pub("ground_truth/odom", Odometry, 10)
        self.pub_contacts = pub("ground_truth/contacts", Contacts, 10)
        self.pub_rtf = pub("~real_time_factor", Float64, 1)
        self.pub_stats = pub("~stats", String, 1, latch=True)
        self.pub_course = pub("ground_truth/course", MarkerArray, 1, latch=True)
        self.pub_tf = pub("/tf", TFMessage, 100)

    def _on_cmd_vel(self, msg: Twist) -> None:
        v, w = msg.linear.x, msg.angular.z
        if not (math.isfinite(v) and math.isfinite(w)):
            rospy.logwarn_throttle(2.0, f"cmd_vel: ignoring a non-finite command (v={v}, w={w})")
            return
        with self.lock:
            self.world.command(v, w)

    # -- main loop --------------------------------------------------------------------------
    def _wait_for_camera(self, timeout: float) -> None:
        """Time starts once the camera renderer is connected, so frames exist from t = 0."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if self.pub_camera_trigger.get_num_connections() > 0 and self.sub_frames.get_num_connections() > 0:
                return
            time.sleep(0.01)
        if not rospy.is_shutdown():
            rospy.logwarn(f"simulator: no camera renderer connected within {timeout} s (wall); starting without it")

    def run(self) -> None:
        self.pub_course.publish(self.course_markers())
        if self.camera_enabled:
            self._wait_for_camera(float(rospy.get_param("~camera_connect_timeout", 30.0)))
        w = self.world
        wall0 = time.monotonic()
        log_wall, log_sim = wall0, 0.0
        while not rospy.is_shutdown():
            c0 = time.perf_counter()
            with self.lock:
                w.step()
            self._account("step", c0)
            t = w.t
            self._publish_due(t)
            if self.rtf > 0:
                ahead = t / self.rtf - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
            if t - log_sim >= RTF_LOG_PERIOD:
                now = time.monotonic()
                self.achieved_rtf = (t - log_sim) / max(now - log_wall, 1e-9)
                rospy.loginfo(f"simulator: t={t:.1f} s, achieved real-time factor {self.achieved_rtf:.2f}")
                self.pub_rtf.publish(Float64(self.achieved_rtf))
                self.pub_stats.publish(String(self.stats_json(t)))
                log_wall, log_sim = now, t
            if self.duration > 0 and t >= self.duration:
                rospy.loginfo(f"simulator: duration {self.duration} s reached")
                break

    def _account(self, what: str, since: float) -> None:
        c = self.cost[what]
        c[0] += 1
        c[1] += time.perf_counter() - since

    def stats_json(self, t: float) -> str:
        import json
        return json.dumps({"sim_time": t, "real_time_factor": self.achieved_rtf,
                           "cpu_seconds": time.process_time(),
                           "ms_per_call": {k: 1000 * v[1] / v[0] for k, v in self.cost.items() if v[0]},
                           "calls": {k: v[0] for k, v in self.cost.items()}, "clock_published": self.clock_count})

    def _publish_due(self, t: float) -> None:
        s = self.sched
        if s["clock"].due(t):
            now = stamp(t)
            self.pub_clock.publish(Clock(clock=now))
            self.clock_count += 1
            set_own_time(now)
        for key, cost_key, fault, publish in (("odom", "odom", "encoder", self._publish_odometry),
                                              ("imu", "imu", "imu", self._publish_imu),
                                              ("gt", "ground_truth", None, self._publish_ground_truth),
                                              ("scan", "scan", "lidar", self._publish_scan)):
            if s[key].due(t):
                if fault is not None and self.faults[fault].active(t):
                    continue
                c0 = time.perf_counter()
                publish(t)
                self._account(cost_key, c0)
        if s["camera"].due(t) and self.camera_enabled:
            c0 = time.perf_counter()
            if self._publish_camera(t):
                self._account("camera", c0)
        if self.world.contacts:
            self._publish_contacts(t)

    def _publish_scan(self, t: float) -> None:
        c = self.cfg.lidar
        msg = LaserScan()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = "hokuyo_link"
        msg.angle_min, msg.angle_max = c.angle_min, c.angle_max
        msg.angle_increment = self.world.lidar.increment
        msg.time_increment = 0.0
        msg.scan_time = 1.0 / c.rate
        msg.range_min, msg.range_max = c.range_min, c.range_max
        msg.ranges = self.world.scan().astype(np.float32).tolist()
        self.pub_scan.publish(msg)

    def _on_frame(self, msg: CameraInfo) -> None:
        with self.frame_done:
            self.last_frame = max(self.last_frame, msg.header.stamp.to_sec())
            self.frame_done.notify_all()

    def _wait_for_frames(self) -> None:
        """Until the frame before the last trigger is out (two in flight at most)."""
        if self.sub_frames.get_num_connections() == 0 or len(self.triggers) < self.triggers.maxlen:
            return
        oldest = self.triggers[0]
        c0 = time.perf_counter()
        with self.frame_done:
            if not self.frame_done.wait_for(lambda: self.last_frame >= oldest - 1e-6, timeout=self.camera_ack_timeout):
                rospy.logwarn_throttle(10.0, f"simulator: camera frame of t={oldest:.3f} s not rendered "
                                             f"within {self.camera_ack_timeout} s (wall); not waiting for it")
        self._account("camera_wait", c0)

    def _publish_camera(self, t: float) -> bool:
        """The exposure pose for carolo_sim/camera_renderer, which renders and publishes the frame."""
        if self.pub_camera_trigger.get_num_connections() == 0:
            return False
        self._wait_for_frames()
        w = self.world
        msg = PoseArray()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = "world"
        msg.poses = [pose_msg(*w.link_pq("camera_optical_frame")), pose_msg(*w.footprint_pq())]
        self.pub_camera_trigger.publish(msg)
        self.triggers.append(t)
        return True

    def _publish_imu(self, t: float) -> None:
        q, gyro, accel = self.world.imu()
        msg = Imu()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = "imu_link"
        msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w = q
        msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z = gyro
        msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z = accel
        msg.orientation_covariance = self._cov["imu_orientation"]
        msg.angular_velocity_covariance = self._cov["imu_gyro"]
        msg.linear_acceleration_covariance = self._cov["imu_accel"]
        self.pub_imu.publish(msg)

    def _publish_odometry(self, t: float) -> None:
        w = self.world
        e = w.update_encoder_odometry()
        msg = Odometry()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = self.odom_frame
        msg.child_frame_id = self.base_frame
        msg.pose.pose.position.x, msg.pose.pose.position.y = e.x, e.y
        # per message: Bullet's conversion (0.2 µs) instead of yaw_to_quat's Rotation (13 µs), same quaternion
        q = pb.getQuaternionFromEuler((0.0, 0.0, e.yaw))
        o = msg.pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        msg.pose.covariance = self._cov["odom_pose"]
        msg.twist.twist.linear.x, msg.twist.twist.angular.z = e.v, e.w
        msg.twist.covariance = self._cov["odom_twist"]
        self.pub_odom.publish(msg)
        pos, vel = w.wheel_states()
        js = JointState()
        js.header.stamp = msg.header.stamp
        js.name = ["left_wheel_joint", "right_wheel_joint"]
        js.position, js.velocity = pos, vel
        self.pub_joints.publish(js)
        if self.publish_odom_tf:
            tfm = TransformStamped()
            tfm.header = msg.header
            tfm.child_frame_id = self.base_frame
            tfm.transform.translation.x, tfm.transform.translation.y = e.x, e.y
            r = tfm.transform.rotation
            r.x, r.y, r.z, r.w = q
            self.pub_tf.publish(TFMessage([tfm]))

    def _publish_ground_truth(self, t: float) -> None:
        w = self.world
        v, om = w.body_twist()
        msg = Odometry()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = "world"
        msg.child_frame_id = "base_footprint_truth"
        msg.pose.pose = pose_msg(*w.footprint_pq())
        msg.twist.twist.linear.x, msg.twist.twist.linear.y, msg.twist.twist.linear.z = v
        msg.twist.twist.angular.x, msg.twist.twist.angular.y, msg.twist.twist.angular.z = om
        self.pub_gt.publish(msg)

    def _publish_contacts(self, t: float) -> None:
        msg = Contacts()
        msg.header.stamp = stamp(t)
        msg.header.frame_id = "world"
        for body, link, pos, force in self.world.contacts:
            msg.contacts.append(Contact(body=body, robot_link=link, position=Point(*pos), normal_force=force))
        self.pub_contacts.publish(msg)

    def course_markers(self) -> MarkerArray:
        """The true course in the odom frame (odom starts at the robot's start pose), for rviz."""
        tr = self.scenario.track
        x0, y0, yaw0 = self.world.start
        c, s = math.cos(-yaw0), math.sin(-yaw0)
        arr = MarkerArray()

        def to_odom(pts: np.ndarray) -> list[Point]:
            d = pts - np.array([x0, y0])
            return [Point(c * a - s * b, s * a + c * b, 0.0) for a, b in d]

        for i, (name, off) in enumerate(tr.markings().items()):
            m = Marker()
            m.header.frame_id = self.odom_frame
            m.ns, m.id, m.type, m.action = "course_" + name, i, Marker.LINE_STRIP, Marker.ADD
            m.scale.x = tr.marking_width
            m.color = ColorRGBA(0.9, 0.9, 0.9, 0.8)
            m.pose.orientation.w = 1.0
            pts = tr.sample(0.05, off)
            if name == "middle":
                m.type = Marker.LINE_LIST
                s_mid = (np.arange(len(pts) - 1) + 0.5) * tr.length / (len(pts) - 1)
                on = tr.dash_on(s_mid)
                pts = np.stack([pts[:-1][on], pts[1:][on]], axis=1).reshape(-1, 2)
            m.points = to_odom(pts)
            arr.markers.append(m)
        def cube(ns: str, i: int, ob: Obstacle | Block, color: ColorRGBA) -> Marker:
            m = Marker()
            m.header.frame_id = self.odom_frame
            m.ns, m.id, m.type, m.action = ns, i, Marker.CUBE, Marker.ADD
            p = to_odom(np.array([[ob.x, ob.y]]))[0]
            m.pose.position = Point(p.x, p.y, ob.height / 2)
            q = yaw_to_quat(ob.yaw - yaw0)
            m.pose.orientation.x, m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w = q
            m.scale.x, m.scale.y, m.scale.z = ob.length, ob.width, ob.height
            m.color = color
            return m

        for i, ob in enumerate(self.scenario.obstacles):
            arr.markers.append(cube("obstacles", i, ob, ColorRGBA(0.75, 0.47, 0.23, 1.0)))
        blocks = [b for ob in self.scenario.roadside for b in ob.blocks]
        for i, b in enumerate(blocks):
            arr.markers.append(cube("roadside", i, b, ColorRGBA(0.43, 0.55, 0.67, 1.0)))
        return arr


def main() -> None:
    rospy.init_node("simulator")
    drop_own_clock_subscription()
    try:
        node = SimulatorNode()
    except ValueError as e:
        rospy.logfatal(f"simulator: {e}")
        raise SystemExit(1) from e
    node.run()
    node.world.close()
