"""`check_robot --bag` on small bags written with the rosbag API: one as the interface wants it and
one per fault made on purpose. Each faulty bag must fail (exit 1) on exactly the item it breaks."""
from __future__ import annotations

import os
import subprocess
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pytest

T0 = 1000.0          # s, the bag's first stamp
SECONDS = 2.0
RECORD_LAG = 0.005   # s between a stamp and its record time
WIDTH, HEIGHT = 64, 48
RATES = {"/scan": 10.0, "/camera/image_raw": 30.0, "/camera/camera_info": 30.0, "/imu/data": 100.0,
         "/encoder_odom": 50.0, "/joint_states": 50.0, "/tf": 50.0}
FRAMES = {"/scan": "hokuyo_link", "/camera/image_raw": "camera_optical_frame",
          "/camera/camera_info": "camera_optical_frame", "/imu/data": "imu_link", "/encoder_odom": "odom",
          "/joint_states": ""}
STATIC_TF = {"/carolo_slam": [("map", "odom")],
             "/robot_state_publisher": [("base_footprint", "base_link"), ("base_link", "hokuyo_link"),
                                        ("base_link", "imu_link"), ("base_link", "camera_link"),
                                        ("camera_link", "camera_optical_frame")]}


@dataclass
class Faults:
    missing: tuple[str, ...] = ()
    frames: dict[str, str] = field(default_factory=dict)
    rates: dict[str, float] = field(default_factory=dict)
    zero_camera_info: bool = False
    swapped_stamps: str = ""                 # a topic whose 5th and 6th stamps change places
    renamed: dict[str, str] = field(default_factory=dict)


def message(topic: str, frame: str, zero_camera_info: bool) -> object:
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import CameraInfo, Image, Imu, JointState, LaserScan

    if topic == "/scan":
        return LaserScan(angle_min=-1.0, angle_max=1.0, angle_increment=0.2, range_max=4.0, ranges=[1.0] * 11)
    if topic == "/camera/image_raw":
        return Image(width=WIDTH, height=HEIGHT, encoding="mono8", step=WIDTH, data=bytes(WIDTH * HEIGHT))
    if topic == "/camera/camera_info":
        fx = 0.0 if zero_camera_info else 50.0
        return CameraInfo(width=WIDTH, height=HEIGHT, distortion_model="plumb_bob", D=[0.0] * 5,
                          K=[fx, 0, WIDTH / 2, 0, fx, HEIGHT / 2, 0, 0, 1 if fx else 0],
                          R=[1, 0, 0, 0, 1, 0, 0, 0, 1], P=[fx, 0, WIDTH / 2, 0, 0, fx, HEIGHT / 2, 0, 0, 0, 1, 0])
    if topic == "/imu/data":
        imu = Imu()
        imu.orientation.w = 1.0
        return imu
    if topic == "/encoder_odom":
        odom = Odometry(child_frame_id="base_footprint")
        odom.pose.pose.orientation.w = 1.0
        return odom
    if topic == "/joint_states":
        return JointState(name=["left_wheel_joint", "right_wheel_joint"], position=[0.0, 0.0])
    raise ValueError(topic)


def transform(parent: str, child: str, stamp: object) -> object:
    from geometry_msgs.msg import TransformStamped

    t = TransformStamped(child_frame_id=child)
    t.header.frame_id, t.header.stamp = parent, stamp
    t.transform.rotation.w = 1.0
    return t


def stamps(topic: str, faults: Faults) -> list[float]:
    rate = faults.rates.get(topic, RATES[topic])
    times = [T0 + i / rate for i in range(int(SECONDS * rate) + 1)]
    if topic == faults.swapped_stamps:
        times[4], times[5] = times[5], times[4]
    return times


def write_bag(path: Path, faults: Faults) -> Path:
    import rosbag
    import rospy
    from tf2_msgs.msg import TFMessage

    with rosbag.Bag(str(path), "w") as bag:
        for publisher, edges in STATIC_TF.items():
            msg = TFMessage([transform(p, c, rospy.Time.from_sec(T0)) for p, c in edges])
            write_from(bag, publisher, "/tf_static", msg, T0)
        for t in stamps("/tf", faults):
            write_from(bag, "/ekf_se", "/tf", TFMessage([transform("odom", "base_footprint", rospy.Time.from_sec(t))]),
                       t + RECORD_LAG)
        for topic in FRAMES:
            if topic in faults.missing:
                continue
            # the record time follows the sequence (the recorder's clock) even where a stamp goes back
            for i, t in enumerate(stamps(topic, faults)):
                msg = message(topic, "", faults.zero_camera_info)
                msg.header.stamp = rospy.Time.from_sec(t)
                msg.header.frame_id = faults.frames.get(topic, FRAMES[topic])
                record = T0 + i / faults.rates.get(topic, RATES[topic]) + RECORD_LAG
                bag.write(faults.renamed.get(topic, topic), msg, rospy.Time.from_sec(record))
    return path


def write_from(bag: object, publisher: str, topic: str, msg: object, record: float) -> None:
    """With a connection header naming the publisher (check_robot finds two nodes publishing one transform)."""
    import rospy

    header = {"topic": topic, "type": msg._type, "md5sum": msg._md5sum, "message_definition": msg._full_text,
              "callerid": publisher}
    bag.write(topic, msg, rospy.Time.from_sec(record), connection_header=header)


@dataclass
class Verdict:
    code: int
    out: str

    def errors(self) -> set[str]:
        return {line[6:].split(": ")[0] for line in self.out.splitlines() if line.startswith("ERROR ")}


@pytest.fixture()
def check_bag(tmp_path: Path) -> Iterator[Callable[..., Verdict]]:
    if "ROS_PACKAGE_PATH" not in os.environ:
        pytest.skip("ROS environment not sourced: run through `make test` or tools/run.sh")

    def run(faults: Faults, *args: str) -> Verdict:
        bag = write_bag(tmp_path / "sensors.bag", faults)
        proc = subprocess.run(["rosrun", "carolo_bringup", "check_robot", "--bag", str(bag), *args],
                              capture_output=True, text=True, timeout=120)
        return Verdict(proc.returncode, proc.stdout + proc.stderr)

    yield run


def test_a_correct_bag_is_all_ok(check_bag: Callable[..., Verdict]) -> None:
    verdict = check_bag(Faults())
    assert verdict.code == 0 and not verdict.errors(), verdict.out
    assert "WARN" not in verdict.out, verdict.out
    assert "0 warning(s), 0 error(s)" in verdict.out


@pytest.mark.parametrize(("faults", "expected"), [
    (Faults(missing=("/imu/data",)), {"/imu/data"}),
    (Faults(frames={"/scan": "laser"}), {"/scan frame"}),
    (Faults(zero_camera_info=True), {"/camera/camera_info K/P"}),
    (Faults(rates={"/scan": 5.0}), {"/scan rate"}),
    (Faults(swapped_stamps="/encoder_odom"), {"/encoder_odom stamps"}),
], ids=["missing_topic", "wrong_frame", "zero_camera_info", "slow_rate", "non_monotonic_stamps"])
def test_a_faulty_bag_fails_on_its_fault(check_bag: Callable[..., Verdict], faults: Faults, expected: set[str]) -> None:
    verdict = check_bag(faults)
    assert verdict.code == 1, verdict.out
    assert verdict.errors() == expected, verdict.out
    assert "fix: " in verdict.out


def test_a_remapped_topic_is_found_where_it_is_said_to_be(check_bag: Callable[..., Verdict]) -> None:
    faults = Faults(renamed={"/scan": "/lidar/scan"})
    assert check_bag(faults).errors() == {"/scan"}
    verdict = check_bag(faults, "scan:=/lidar/scan")
    assert verdict.code == 0, verdict.out
