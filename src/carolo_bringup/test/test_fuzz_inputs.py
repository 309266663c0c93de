"""Malformed and hostile messages (issue 15): the table of cases below is published, one case at a
time, to the input topics of the running nodes (test/launch/fuzz_nodes.launch: the EKF, the shadow
filter, road detection, markfreespace and the PoseFinder, on a static odom frame) while
valid inputs keep flowing. For every case: the node is still running, logged no callback exception,
and, when the message must be dropped (a case with a `field`), said so in a WARN (or worse) log
naming that field; all the nodes' outputs stay finite for the whole run and keep coming after it.
"""
from __future__ import annotations

import copy
import math
import os
from collections.abc import Callable
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif("ROS_PACKAGE_PATH" not in os.environ,
                                reason="ROS environment not sourced: run through `make test` or tools/run.sh")

CASE_TIMEOUT = 6.5   # s; above the nodes' 5 s warning throttle: a repeated cause is still reported once
FEED_RATE = 10.0     # Hz of the valid inputs
RECOVERY_TIME = 10.0  # s for the outputs to follow the valid inputs again after the cases
ACCEPTED_TIME = 1.5  # s a case the node may use runs: its outputs and any exception log arrive meanwhile
FAR_FUTURE = 4.0e9   # s since the epoch (year 2096): inside rospy.Time's range
NAN, INF = math.nan, math.inf


# ---- valid inputs --------------------------------------------------------------------------------

def now():  # noqa: ANN201 - rospy.Time, imported lazily (the module is collected without ROS)
    import rospy

    return rospy.Time.now()


def scan(frame: str = "hokuyo_link", beams: int = 360):  # noqa: ANN201 - LaserScan
    from sensor_msgs.msg import LaserScan

    msg = LaserScan(angle_min=-math.pi, angle_increment=2 * math.pi / beams, range_min=0.05, range_max=10.0,
                    ranges=[2.0] * beams, intensities=[1.0] * beams)
    msg.angle_max = msg.angle_min + msg.angle_increment * (beams - 1)
    msg.header.stamp, msg.header.frame_id = now(), frame
    return msg


def road_line(offset: float):  # noqa: ANN201 - RoadLine: y = offset on x in [0.3, 2.5]
    from geometry_msgs.msg import Point

    from carolo_msgs.msg import RoadLine

    xs = [0.3 + 0.1 * i for i in range(23)]
    return RoadLine(points=[Point(x, offset, 0.0) for x in xs], coefficients=[offset, 0.0], x_min=xs[0],
                    x_max=xs[-1], confidence=1.0, valid=True)


def road():  # noqa: ANN201 - Road: the robot in the middle of the right lane of a straight road
    from carolo_msgs.msg import Road

    msg = Road(found=True, lineLeft=road_line(1.35), lineMiddle=road_line(0.45), lineRight=road_line(-0.45),
               laneLeft=road_line(0.9), laneRight=road_line(0.0), laneWidthLeft=0.9, laneWidthRight=0.9)
    msg.header.stamp, msg.header.frame_id = now(), "base_footprint"
    return msg


def camera_info():  # noqa: ANN201 - CameraInfo of the simulated camera (640x480, hfov 2.41 rad)
    from sensor_msgs.msg import CameraInfo

    f = 320.0 / math.tan(2.40855 / 2)
    msg = CameraInfo(width=640, height=480, distortion_model="plumb_bob", D=[0.0] * 5,
                     K=[f, 0, 320, 0, f, 240, 0, 0, 1], R=[1, 0, 0, 0, 1, 0, 0, 0, 1],
                     P=[f, 0, 320, 0, 0, f, 240, 0, 0, 0, 1, 0])
    msg.header.stamp, msg.header.frame_id = now(), "camera_optical_frame"
    return msg


def image():  # noqa: ANN201 - a dark mono8 frame
    from sensor_msgs.msg import Image

    msg = Image(height=480, width=640, encoding="mono8", step=640, data=bytes(640 * 480))
    msg.header.stamp, msg.header.frame_id = now(), "camera_optical_frame"
    return msg


def covariance(n: int, value: float = 0.01) -> list[float]:
    return [value if i % (n + 1) == 0 else 0.0 for i in range(n * n)]


def encoder_odom():  # noqa: ANN201 - Odometry: 0.5 m/s ahead
    from nav_msgs.msg import Odometry

    msg = Odometry(child_frame_id="base_footprint")
    msg.header.stamp, msg.header.frame_id = now(), "odom"
    msg.pose.pose.orientation.w = 1.0
    msg.pose.covariance = covariance(6)
    msg.twist.twist.linear.x = 0.5
    msg.twist.covariance = covariance(6)
    return msg


def imu():  # noqa: ANN201 - Imu: level, not turning
    from sensor_msgs.msg import Imu

    msg = Imu()
    msg.header.stamp, msg.header.frame_id = now(), "imu_link"
    msg.orientation.w = 1.0
    msg.orientation_covariance = covariance(3)
    msg.angular_velocity_covariance = covariance(3)
    msg.linear_acceleration_covariance = covariance(3)
    return msg


def cmd_vel():  # noqa: ANN201 - Twist
    from geometry_msgs.msg import Twist

    msg = Twist()
    msg.linear.x = 0.5
    return msg


# ---- the cases -----------------------------------------------------------------------------------

def edited(make: Callable, edit: Callable) -> Callable:
    """A factory of `make()` changed in place by `edit`."""
    def build():  # noqa: ANN202 - genpy message
        msg = make()
        edit(msg)
        return msg
    return build


def assign(path: str, value: object) -> Callable:
    """An edit setting the dotted attribute `path` to (a copy of) `value`."""
    def edit(msg: object) -> None:
        *parents, last = path.split(".")
        for name in parents:
            msg = getattr(msg, name)
        setattr(msg, last, copy.copy(value))
    return edit


def far_future(msg: object) -> None:
    msg.header.stamp.secs = int(FAR_FUTURE)


def far_past(msg: object) -> None:
    msg.header.stamp.secs, msg.header.stamp.nsecs = 1, 0


def scan_cases(node: str, topic: str, limits_dropped: bool = False, uses_tf: bool = True) -> list:
    """LaserScan cases, shared by the shadow filter, markfreespace and the PoseFinder; `limits_dropped`:
    the node drops a scan with an infinite range_max (the shadow filter: it would pass it on);
    `uses_tf`: the node looks the scan's pose up, so a stamp far ahead is dropped ("ahead of the clock")."""
    from carolo_testing.fuzz import Case

    return [
        Case(f"{node}: NaN angle_increment", node, topic, edited(scan, assign("angle_increment", NAN)),
             "angle_increment"),
        Case(f"{node}: zero angle_increment", node, topic, edited(scan, assign("angle_increment", 0.0)),
             "angle_increment"),
        Case(f"{node}: NaN angle_min", node, topic, edited(scan, assign("angle_min", NAN)), "angle_min"),
        Case(f"{node}: inf range_max", node, topic, edited(scan, assign("range_max", INF)),
             "range_max" if limits_dropped else None),
        Case(f"{node}: empty ranges", node, topic, edited(scan, assign("ranges", []))),
        Case(f"{node}: 10 intensities for 360 ranges", node, topic, edited(scan, assign("intensities", [1.0] * 10))),
        Case(f"{node}: NaN, inf and 1e30 ranges", node, topic,
             edited(scan, assign("ranges", [NAN, INF, -INF, 1e30, -1.0] * 72))),
        Case(f"{node}: empty frame_id", node, topic, edited(scan, assign("header.frame_id", ""))),
        Case(f"{node}: unknown frame_id", node, topic, edited(scan, assign("header.frame_id", "nowhere"))),
        Case(f"{node}: stamp far in the future", node, topic, edited(scan, far_future), "ahead" if uses_tf else None),
        Case(f"{node}: stamp far in the past", node, topic, edited(scan, far_past)),
    ]


def line_edit(line: str, attr: str, value: object) -> Callable:
    return assign(f"{line}.{attr}", value)


def road_cases(node: str, topic: str, future_field: str | None) -> list:
    """Road cases, shared by markfreespace and the PoseFinder; `future_field`: what the warning about a
    road stamped far ahead names (None: the road is used or ignored without one)."""
    from carolo_testing.fuzz import Case

    return [
        Case(f"{node}: NaN coefficients", node, topic,
             edited(road, line_edit("lineRight", "coefficients", [NAN, 0.0]))),
        Case(f"{node}: valid line without coefficients", node, topic,
             edited(road, line_edit("lineMiddle", "coefficients", []))),
        Case(f"{node}: 1e300 coefficients", node, topic,
             edited(road, line_edit("laneRight", "coefficients", [1e300, 1e300, 1e300]))),
        Case(f"{node}: x_min above x_max", node, topic, edited(road, line_edit("lineLeft", "x_min", 9.0))),
        Case(f"{node}: inf x_max", node, topic, edited(road, line_edit("laneLeft", "x_max", INF))),
        Case(f"{node}: NaN point", node, topic,
             edited(road, lambda m: setattr(m.lineRight.points[3], "y", NAN))),
        Case(f"{node}: no points on a valid line", node, topic, edited(road, line_edit("laneRight", "points", []))),
        Case(f"{node}: NaN and negative lane widths", node, topic,
             edited(road, lambda m: (setattr(m, "laneWidthLeft", NAN), setattr(m, "laneWidthRight", -1.0)))),
        Case(f"{node}: unknown frame_id", node, topic, edited(road, assign("header.frame_id", "nowhere")),
             "nowhere"),
        Case(f"{node}: stamp far in the future", node, topic, edited(road, far_future), future_field),
    ]


def all_cases() -> list:
    return perception_cases() + ekf_cases()


def perception_cases() -> list:
    from carolo_testing.fuzz import Case

    rd = "/road_detection"
    return [
        *scan_cases("/scan_shadow_filter", "scan", limits_dropped=True, uses_tf=False),
        *scan_cases("/markfreespace", "fuzz/scan_filtered"),
        *road_cases("/markfreespace", "fuzz/road", None),   # older than max_road_age from every scan
        *scan_cases("/posefinder", "fuzz/scan_filtered"),
        *road_cases("/posefinder", "fuzz/road", "ahead"),
        Case(f"{rd}: image data shorter than step*height", rd, "camera/image_raw",
             edited(image, assign("data", bytes(1000))), "data"),
        Case(f"{rd}: unknown encoding", rd, "camera/image_raw", edited(image, assign("encoding", "yuv9")), "encoding"),
        Case(f"{rd}: empty image", rd, "camera/image_raw",
             edited(image, lambda m: (setattr(m, "width", 0), setattr(m, "height", 0), setattr(m, "data", b""))),
             "0x0"),
        Case(f"{rd}: step below width", rd, "camera/image_raw", edited(image, assign("step", 10)), "step"),
        Case(f"{rd}: empty frame_id", rd, "camera/image_raw", edited(image, assign("header.frame_id", "")),
             "''"),
        Case(f"{rd}: unknown frame_id", rd, "camera/image_raw", edited(image, assign("header.frame_id", "nowhere")),
             "nowhere"),
        Case(f"{rd}: stamp far in the future", rd, "camera/image_raw", edited(image, far_future)),
        Case(f"{rd}: camera_info with zero K", rd, "camera/camera_info", edited(camera_info, assign("K", [0.0] * 9)),
             "K"),
        Case(f"{rd}: camera_info with NaN K", rd, "camera/camera_info", edited(camera_info, assign("K", [NAN] * 9)),
             "K"),
        Case(f"{rd}: camera_info of another size", rd, "camera/camera_info",
             edited(camera_info, lambda m: (setattr(m, "width", 320), setattr(m, "height", 10))), "camera_info"),
    ]


def ekf_cases() -> list:
    from carolo_testing.fuzz import Case

    ekf = "/ekf_se"
    odom, imu_t, cmd = "encoder_odom", "imu/data", "cmd_vel"
    return [
        Case(f"{ekf}: NaN twist", ekf, odom, edited(encoder_odom, assign("twist.twist.linear.x", NAN))),
        Case(f"{ekf}: NaN twist covariance", ekf, odom, edited(encoder_odom, assign("twist.covariance", [NAN] * 36))),
        Case(f"{ekf}: 1e30 m/s", ekf, odom, edited(encoder_odom, assign("twist.twist.linear.x", 1e30))),
        Case(f"{ekf}: odometry stamp far in the future", ekf, odom, edited(encoder_odom, far_future), "ahead"),
        Case(f"{ekf}: odometry stamp far in the past", ekf, odom, edited(encoder_odom, far_past)),
        Case(f"{ekf}: odometry in an unknown frame", ekf, odom,
             edited(encoder_odom, assign("child_frame_id", "nowhere"))),
        Case(f"{ekf}: zero quaternion", ekf, imu_t, edited(imu, assign("orientation.w", 0.0))),
        Case(f"{ekf}: non-unit quaternion", ekf, imu_t, edited(imu, assign("orientation.w", 2.0))),
        Case(f"{ekf}: NaN quaternion", ekf, imu_t, edited(imu, assign("orientation.x", NAN))),
        Case(f"{ekf}: NaN angular velocity", ekf, imu_t, edited(imu, assign("angular_velocity.z", NAN))),
        Case(f"{ekf}: 1e30 angular velocity", ekf, imu_t, edited(imu, assign("angular_velocity.z", 1e30))),
        Case(f"{ekf}: NaN orientation covariance", ekf, imu_t,
             edited(imu, assign("orientation_covariance", [NAN] * 9))),
        Case(f"{ekf}: empty imu frame_id", ekf, imu_t, edited(imu, assign("header.frame_id", ""))),
        Case(f"{ekf}: imu in an unknown frame", ekf, imu_t, edited(imu, assign("header.frame_id", "nowhere"))),
        Case(f"{ekf}: imu stamp far in the future", ekf, imu_t, edited(imu, far_future), "ahead"),
        Case(f"{ekf}: NaN cmd_vel", ekf, cmd, edited(cmd_vel, assign("linear.x", NAN)), "cmd_vel"),
        Case(f"{ekf}: inf cmd_vel", ekf, cmd, edited(cmd_vel, assign("angular.z", INF)), "cmd_vel"),
        Case(f"{ekf}: 1e30 cmd_vel", ekf, cmd, edited(cmd_vel, assign("linear.x", 1e30))),
    ]


# ---- the runs ------------------------------------------------------------------------------------

def perception_io() -> tuple[dict, list]:
    from carolo_testing.fuzz import Output
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import LaserScan, PointCloud, PointCloud2

    from carolo_msgs.msg import Road

    feed = {"scan": scan, "fuzz/scan_filtered": scan, "fuzz/road": road, "camera/camera_info": camera_info,
            "camera/image_raw": image}
    outputs = [Output("scan_filtered", LaserScan, "/scan_shadow_filter"),
               Output("roadDetection/road", Road, "/road_detection"),
               Output("NavPointData", PointCloud2, "/markfreespace"),
               Output("RoadPointCloud2", PointCloud2, "/markfreespace"),
               Output("points", PointCloud, "/markfreespace"),
               Output("posefinder/goal", PoseStamped, "/posefinder")]
    return feed, outputs


def ekf_io() -> tuple[dict, list]:
    from carolo_testing.fuzz import Output
    from nav_msgs.msg import Odometry

    return ({"encoder_odom": encoder_odom, "imu/data": imu, "cmd_vel": cmd_vel},
            [Output("odometry/filtered", Odometry, "/ekf_se",
                    lambda m: abs(m.twist.twist.linear.x - encoder_odom().twist.twist.linear.x) < 0.1)])


def all_io() -> tuple[dict, list]:
    (feed_p, out_p), (feed_e, out_e) = perception_io(), ekf_io()
    return {**feed_p, **feed_e}, out_p + out_e


def node_pids(master_uri: str, nodes: set[str]) -> dict[str, int]:
    """Each node's pid, asked from its XML-RPC server (found through the master)."""
    import xmlrpc.client

    import rosgraph

    master = rosgraph.Master("/fuzz_pids", master_uri=master_uri)
    return {name: xmlrpc.client.ServerProxy(master.lookupNode(name)).getPid("/fuzz")[2] for name in nodes}


def fuzz(io: tuple[dict, list], cases: list, log: Path) -> list[str]:
    """Runs `cases` against fuzz_nodes.launch; returns the failures, one line each."""
    import psutil
    import rospy
    from carolo_testing.fuzz import Feeder, LogWatch, OutputWatch
    from carolo_testing.session import LaunchSession
    feed, outputs = io
    launch = Path(__file__).parent / "launch" / "fuzz_nodes.launch"
    with LaunchSession("", str(launch), {}, log) as session:
        session.wait_for_master(timeout=60.0)
        rospy.init_node("fuzz", anonymous=True, disable_signals=True)
        logs, watch = LogWatch(), OutputWatch(outputs)
        classes = {**{t: type(f()) for t, f in feed.items()}, **{c.topic: type(c.message()) for c in cases}}
        pubs = {t: rospy.Publisher(t, k, queue_size=10) for t, k in classes.items()}
        static_tf = publish_odom_frame()
        feeder = Feeder(pubs, feed, FEED_RATE)
        try:
            wait_for_outputs(outputs, 90.0)
            pids = node_pids(session.uri, {c.node for c in cases})
            failures = [f for case in cases for f in check_case(case, pubs, logs, watch)]
            failures += watch.unrecovered(RECOVERY_TIME)
            failures += [f"{name} (pid {pid}) died" for name, pid in pids.items() if not psutil.pid_exists(pid)]
        finally:
            feeder.stop()
            static_tf.unregister()
            rospy.signal_shutdown("fuzz done")
    return failures + [bad for o in outputs for bad in o.nonfinite]


def publish_odom_frame():  # noqa: ANN201 - the latched rospy.Publisher (kept alive by the caller)
    """odom -> base_footprint, identity, on /tf_static (Debian's tf2_ros has no static_transform_publisher)."""
    import rospy
    from geometry_msgs.msg import TransformStamped
    from tf2_msgs.msg import TFMessage

    tf = TransformStamped(child_frame_id="base_footprint")
    tf.header.stamp, tf.header.frame_id = now(), "odom"
    tf.transform.rotation.w = 1.0
    pub = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
    pub.publish(TFMessage([tf]))
    return pub


def wait_for_outputs(outputs: list, timeout: float) -> None:
    """The baseline works: every output has come (else a case's drop would prove nothing)."""
    from carolo_testing.waiting import wait_until

    try:
        wait_until(lambda: all(o.received for o in outputs), "every output", timeout)
    except AssertionError as e:
        raise AssertionError(f"{e}; silent: {[o.topic for o in outputs if not o.received]}") from None


def check_case(case: object, pubs: dict, logs: object, watch: object) -> list[str]:
    from carolo_testing.fuzz import run_case

    watch.case = case.name
    result = run_case(case, pubs[case.topic], logs, CASE_TIMEOUT, ACCEPTED_TIME)
    print(f"case {case.name}: {len(result.warnings)} warnings", flush=True)
    failures = [f"{case.name}: callback exception: {e.splitlines()[0]}" for e in result.exceptions]
    if case.field is not None and not result.reported:
        failures.append(f"{case.name}: dropped without a warning naming '{case.field}' (warnings: {result.warnings})")
    return failures


def test_nodes_survive_malformed_inputs(tmp_path: Path) -> None:
    cases = all_cases()
    failures = fuzz(all_io(), cases, tmp_path / "fuzz_nodes.log")
    print(f"{len(cases)} cases")
    assert not failures, f"{len(failures)} failures of {len(cases)} cases:\n" + "\n".join(failures)
