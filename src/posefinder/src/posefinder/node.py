"""ROS glue of the PoseFinder: road and map in, tf for the odom pose, move_base goals out."""
from __future__ import annotations

import threading
from typing import Any

import actionlib
import numpy as np
import rospy
import tf2_ros
from carolo_course.geometry import quat_to_yaw, yaw_to_quat
from carolo_params.ros import checked, run_node
from dynamic_reconfigure.server import Server
from geometry_msgs.msg import PoseStamped, Quaternion
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid
from nav_msgs.msg import Path as PathMsg
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

from carolo_msgs.msg import Road as RoadMsg
from carolo_msgs.msg import RoadLine
from posefinder import params
from posefinder.cfg import PoseFinderConfig
from posefinder.core import LINE_NAMES, Goal, LineInput, Params, PoseFinder, RoadInput
from posefinder.geometry import Pose2D
from posefinder.map_goal import Grid

WARN_PERIOD = 5.0
# s a stamp may lie ahead of the clock: tf has nothing newer than now, and a lookup about 2e9 s ahead
# (a stamp in 2096, issue 15's fuzz harness) killed the node inside tf2 (SIGSEGV)
MAX_STAMP_AHEAD = 10.0
PATH_PREVIEW = 6.0  # m of predicted lane centre published for rviz


def yaw_of(q: Quaternion) -> float:
    return quat_to_yaw((q.x, q.y, q.z, q.w))


def quaternion(yaw: float) -> Quaternion:
    return Quaternion(*yaw_to_quat(yaw))


def pose_of(transform) -> Pose2D:
    t = transform.transform
    return Pose2D(t.translation.x, t.translation.y, yaw_of(t.rotation))


def line_input(msg: RoadLine) -> LineInput:
    pts = np.array([[p.x, p.y] for p in msg.points], float).reshape(-1, 2)
    return LineInput(bool(msg.valid), pts, tuple(msg.coefficients), float(msg.x_min), float(msg.x_max))


def road_input(msg: RoadMsg) -> RoadInput:
    return RoadInput(bool(msg.found), {n: line_input(getattr(msg, n)) for n in LINE_NAMES},
                     float(msg.laneWidthLeft), float(msg.laneWidthRight))


def scan_points(msg: LaserScan, max_range: float) -> np.ndarray | None:
    """The scan's points (N×2) in its own frame within [range_min, min(range_max, max_range)];
    None for a scan whose angles are not finite or whose increment is zero."""
    if not all(np.isfinite([msg.angle_min, msg.angle_increment])) or msg.angle_increment == 0.0:
        return None
    ranges = np.asarray(msg.ranges, float)
    angles = msg.angle_min + msg.angle_increment * np.arange(ranges.size)
    keep = np.isfinite(ranges) & (ranges >= msg.range_min) & (ranges <= min(msg.range_max, max_range))
    return np.column_stack([ranges[keep] * np.cos(angles[keep]), ranges[keep] * np.sin(angles[keep])])


def grid_of(msg: OccupancyGrid) -> Grid | None:
    info = msg.info
    if info.width * info.height != len(msg.data) or info.resolution <= 0:
        return None
    o = info.origin
    return Grid(np.asarray(msg.data, dtype=np.int16).reshape(info.height, info.width), float(info.resolution),
                Pose2D(o.position.x, o.position.y, yaw_of(o.orientation)))


class PoseFinderNode:
    """In: roadDetection/road, scan (the lidar: obstacles in the lane), map (optional), tf odom →
    base_footprint (the EKF's odometry).
    Out: goals to the move_base action at `rate`; ~goal (PoseStamped), ~prediction (Path),
    ~method (String) for rviz and tests."""

    def __init__(self, settings: params.NodeSettings, finder_params: Params) -> None:
        self.goal_frame = settings.goal_frame
        self.base_frame = settings.base_frame
        self.map_frame = settings.map_frame
        self.tf_timeout = settings.tf_timeout
        self.lock = threading.Lock()
        self.finder = PoseFinder(finder_params)
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.client = actionlib.SimpleActionClient(settings.action, MoveBaseAction)
        self.goal_pub = rospy.Publisher("~goal", PoseStamped, queue_size=2)
        self.path_pub = rospy.Publisher("~prediction", PathMsg, queue_size=2)
        self.method_pub = rospy.Publisher("~method", String, queue_size=2)
        self.timer: rospy.Timer | None = None
        self.timer_rate = 0.0
        # a bad request (e.g. min_goal_dist above GoalDist) is rejected and the old values stay
        self.reconfigure = Server(PoseFinderConfig, checked(self.validate_reconfigure, self.apply_params))
        rospy.Subscriber("roadDetection/road", RoadMsg, self.on_road, queue_size=2)
        rospy.Subscriber("map", OccupancyGrid, self.on_map, queue_size=1)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=1)

    def validate_reconfigure(self, config: dict[str, Any]) -> Params:
        return params.finder_params(config.get, PoseFinderConfig)

    def apply_params(self, finder_params: Params) -> None:
        with self.lock:
            self.finder.params = finder_params
            rate = finder_params.rate
        if rate != self.timer_rate:
            if self.timer is not None:
                self.timer.shutdown()
            # reset: a clock jumping back (restarted simulation) must not end the timer thread
            self.timer = rospy.Timer(rospy.Duration(1.0 / rate), self.on_timer, reset=True)
            self.timer_rate = rate

    def lookup(self, target: str, source: str, stamp: rospy.Time) -> Pose2D | None:
        ahead = stamp.to_sec() - rospy.get_time()
        if ahead > MAX_STAMP_AHEAD:
            rospy.logwarn_throttle(WARN_PERIOD, f"posefinder: stamp {stamp.to_sec():.3f} of '{source}' is "
                                   f"{ahead:.0f} s ahead of the clock; dropped")
            return None
        try:
            return pose_of(self.tf_buffer.lookup_transform(target, source, stamp, rospy.Duration(self.tf_timeout)))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
                tf2_ros.InvalidArgumentException) as e:  # the last: an empty frame_id
            rospy.logwarn_throttle(WARN_PERIOD, f"posefinder: no transform {target} -> {source} at "
                                   f"{stamp.to_sec():.3f}: {e}")
            return None

    def on_road(self, msg: RoadMsg) -> None:
        if msg.header.frame_id and msg.header.frame_id != self.base_frame:
            rospy.logwarn_throttle(WARN_PERIOD, f"posefinder: road in frame '{msg.header.frame_id}', expected "
                                   f"'{self.base_frame}'; dropped")
            return
        fit_pose = self.lookup(self.goal_frame, self.base_frame, msg.header.stamp)
        if fit_pose is None:
            return
        with self.lock:
            self.finder.update_road(road_input(msg), fit_pose, msg.header.stamp.to_sec())

    def on_scan(self, msg: LaserScan) -> None:
        with self.lock:
            reach = self.finder.params.GoalDist + self.finder.params.obstacle_goal_margin
        points = scan_points(msg, reach)
        if points is None:
            rospy.logwarn_throttle(WARN_PERIOD, f"posefinder: scan with angle_min {msg.angle_min} and "
                                   f"angle_increment {msg.angle_increment}; dropped")
            return
        sensor = self.lookup(self.goal_frame, msg.header.frame_id, msg.header.stamp)
        if sensor is None:
            return
        with self.lock:
            self.finder.update_obstacles(sensor.to_parent(points), msg.header.stamp.to_sec())

    def on_map(self, msg: OccupancyGrid) -> None:
        grid = grid_of(msg)
        if grid is None:
            rospy.logwarn_throttle(WARN_PERIOD, f"posefinder: map of {msg.info.width}x{msg.info.height} cells "
                                   f"with {len(msg.data)} values or resolution {msg.info.resolution}; dropped")
            return
        with self.lock:
            self.finder.update_map(grid, msg.header.stamp.to_sec())

    def on_timer(self, _event) -> None:
        try:
            self.tick()
        except Exception as e:  # an exception would end the timer thread: never a goal (or a cancel) again
            rospy.logerr_throttle(WARN_PERIOD, f"posefinder: goal tick failed: {e!r}; cancelling the goal")
            with self.lock:
                cancel = self.finder.disengage()
            if cancel:
                self.client.cancel_all_goals()

    def tick(self) -> None:
        """The decision is the core's (`PoseFinder.step`); here it is carried out."""
        now = rospy.Time.now()
        robot = self.lookup(self.goal_frame, self.base_frame, rospy.Time(0))
        odom_to_map = None
        if robot is not None and self.finder.grid is not None:
            odom_to_map = self.lookup(self.map_frame, self.goal_frame, rospy.Time(0))
        with self.lock:
            decision = self.finder.step(robot, now.to_sec(), odom_to_map)
            prediction = self.finder.prediction if self.finder.prediction_valid(now.to_sec()) else None
        if decision.cancel:
            rospy.logwarn(f"posefinder: {decision.reason}; cancelling the goal")
            self.client.cancel_all_goals()
        if decision.goal is None:
            self.method_pub.publish(String("none"))
            return
        if decision.resumed:
            rospy.loginfo(f"posefinder: sending goals ({decision.goal.method})")
        self.send(decision.goal, now)
        if prediction is not None and self.path_pub.get_num_connections():
            self.publish_prediction(prediction.paths[0], robot, now)

    def send(self, goal: Goal, now: rospy.Time) -> None:
        target = MoveBaseGoal()
        target.target_pose.header.frame_id = self.goal_frame
        target.target_pose.header.stamp = now
        target.target_pose.pose.position.x = goal.x
        target.target_pose.pose.position.y = goal.y
        target.target_pose.pose.orientation = quaternion(goal.yaw)
        if not self.client.wait_for_server(rospy.Duration(0.01)):
            rospy.logwarn_throttle(WARN_PERIOD, "posefinder: move_base action server not available yet")
        else:
            self.client.send_goal(target)
        self.goal_pub.publish(target.target_pose)
        self.method_pub.publish(String(goal.method))

    def publish_prediction(self, path, robot: Pose2D, now: rospy.Time) -> None:
        msg = PathMsg()
        msg.header.frame_id, msg.header.stamp = self.goal_frame, now
        for x, y in path.sample(robot.x, robot.y, PATH_PREVIEW):
            ps = PoseStamped()
            ps.header = msg.header
            ps.pose.position.x, ps.pose.position.y = float(x), float(y)
            ps.pose.orientation.w = 1.0
            msg.poses.append(ps)
        self.path_pub.publish(msg)


def main() -> None:
    run_node("posefinder", lambda get: params.startup(get, PoseFinderConfig),
             lambda startup: PoseFinderNode(*startup))
