"""robot_check's verdicts on hand-made samples, against what each check must find analytically."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import pytest
from carolo_bringup.interface_spec import InterfaceSpec, TopicSpec, load_spec, resolve
from carolo_bringup.robot_check import (
    Level,
    Recording,
    Sample,
    TfEdge,
    TopicRecord,
    check_camera,
    check_chain,
    check_clock_offset,
    check_cmd_vel,
    check_distortion,
    check_frame,
    check_image_size,
    check_intrinsics,
    check_monotonic,
    check_rate,
    check_recording,
    check_tf,
    exit_code,
    first_decrease,
    measured_rate,
    parents,
    reaches,
    sample_of,
)

INTERFACE = Path(__file__).resolve().parents[1] / "config" / "robot_interface.yaml"
K = (400.0, 0.0, 320.0, 0.0, 400.0, 240.0, 0.0, 0.0, 1.0)
P = (400.0, 0.0, 320.0, 0.0, 0.0, 400.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0)
CAMERA_INFO = {"width": 640, "height": 480, "K": K, "P": P, "distortion_model": "plumb_bob", "D": (0.0,) * 5}
SCAN = TopicSpec(name="scan", topic="/scan", type="sensor_msgs/LaserScan", rate=10.0, frame_id="hokuyo_link")
ROBOT_EDGES = [TfEdge("map", "odom", True, frozenset({"/slam"})),
               TfEdge("odom", "base_footprint", False, frozenset({"/ekf_se"})),
               TfEdge("base_footprint", "base_link", True, frozenset({"/robot_state_publisher"}))] + [
    TfEdge("base_link", f, True, frozenset({"/robot_state_publisher"})) for f in ("hokuyo_link", "imu_link")] + [
    TfEdge("base_link", "camera_link", True, frozenset({"/robot_state_publisher"})),
    TfEdge("camera_link", "camera_optical_frame", True, frozenset({"/robot_state_publisher"}))]


@pytest.fixture(scope="module")
def spec() -> InterfaceSpec:
    return load_spec(INTERFACE)


def stream(rate: float, seconds: float, frame: str = "f", lag: float = 0.01, t0: float = 100.0,
           **fields: object) -> list[Sample]:
    """Messages at exactly `rate`, each received `lag` s after its stamp."""
    n = round(rate * seconds) + 1
    return [Sample(received=t0 + i / rate + lag, stamp=t0 + i / rate, frame_id=frame, fields=fields)
            for i in range(n)]


def good_recording(spec: InterfaceSpec) -> Recording:
    topics = {}
    for t in spec.topics:
        fields: dict[str, object] = {"child_frame_id": t.child_frame_id} if t.child_frame_id else {}
        if t.name == spec.info:
            fields = CAMERA_INFO
        if t.name == spec.image:
            fields = {"width": 640, "height": 480, "encoding": "bgr8"}
        topics[t.topic] = TopicRecord(t.topic, t.type, stream(t.rate, 5.0, t.frame_id or "", **fields))
    return Recording(duration=5.0, topics=topics, tf=ROBOT_EDGES, subscribers={"/cmd_vel": ["/ekf_se", "/base"]})


def test_the_shipped_interface_has_the_contract_rates(spec: InterfaceSpec) -> None:
    rates = {t.name: t.rate for t in spec.topics}
    assert rates == {"scan": 10.0, "camera/image_raw": 30.0, "camera/camera_info": 30.0, "imu/data": 100.0,
                     "encoder_odom": 50.0, "joint_states": 50.0}
    assert spec.sensor_frames() == ["camera_optical_frame", "hokuyo_link", "imu_link"]
    assert spec.tf.edges() == [("map", "odom"), ("odom", "base_footprint"), ("base_footprint", "base_link")]


def test_remapping_moves_a_topic() -> None:
    assert resolve("scan", {"scan": "/lidar/scan"}) == "/lidar/scan"
    assert resolve("scan", {"/scan": "lidar/scan"}) == "/lidar/scan"
    assert resolve("imu/data", {"scan": "/lidar/scan"}) == "/imu/data"
    assert load_spec(INTERFACE, {"scan": "/lidar/scan"}).topic("scan").topic == "/lidar/scan"


def test_measured_rate_is_messages_per_span() -> None:
    assert measured_rate([0.0, 0.1, 0.2, 0.3]) == pytest.approx(10.0)
    assert measured_rate([5.0]) is None
    assert measured_rate([1.0, 1.0]) is None


@pytest.mark.parametrize(("rate", "level"), [(10.0, Level.OK), (8.5, Level.OK), (7.0, Level.ERROR),
                                             (11.5, Level.OK), (13.0, Level.WARN)])
def test_rate_within_the_tolerance(rate: float, level: Level) -> None:
    # tolerance 0.2 around 10 Hz: below 8 Hz an error, above 12 Hz a warning
    assert check_rate(SCAN, stream(rate, 4.0), 0.2).level == level


def test_a_single_message_has_no_rate() -> None:
    finding = check_rate(SCAN, stream(10.0, 0.0), 0.2)
    assert finding.level == Level.ERROR and "1 message" in finding.message


def test_first_decrease_finds_repeats_and_steps_back() -> None:
    assert first_decrease([1.0, 2.0, 3.0]) is None
    assert first_decrease([1.0, 2.0, 2.0, 3.0]) == 2
    assert first_decrease([1.0, 3.0, 2.0, 4.0]) == 2


def test_non_monotonic_and_zero_stamps_are_errors() -> None:
    samples = stream(10.0, 1.0)
    swapped = samples[:3] + [samples[4], samples[3]] + samples[5:]
    finding = check_monotonic(SCAN, swapped)
    assert finding.level == Level.ERROR and "1 time(s), first at message 4" in finding.message
    zero = [Sample(received=1.0, stamp=0.0, frame_id="hokuyo_link")] + samples
    assert "zero" in check_monotonic(SCAN, zero).message
    assert check_monotonic(SCAN, samples).level == Level.OK


def test_stamps_far_from_the_clock() -> None:
    assert check_clock_offset(SCAN, stream(10.0, 1.0, lag=0.05), 0.5).level == Level.OK
    ahead = check_clock_offset(SCAN, stream(10.0, 1.0, lag=-2.0), 0.5)
    assert ahead.level == Level.ERROR and "ahead" in ahead.fix and "-2000 ms" in ahead.message
    old = check_clock_offset(SCAN, stream(10.0, 1.0, lag=0.8), 0.5)
    assert old.level == Level.ERROR and "old" in old.fix


def test_frame_ids() -> None:
    assert check_frame("scan frame", ["hokuyo_link"] * 3, "hokuyo_link").level == Level.OK
    wrong = check_frame("scan frame", ["laser", "laser"], "hokuyo_link")
    assert wrong.level == Level.ERROR and "'laser'" in wrong.message and "'hokuyo_link'" in wrong.fix
    assert check_frame("scan frame", ["hokuyo_link", "/hokuyo_link"], "hokuyo_link").level == Level.ERROR


def test_camera_matrix() -> None:
    assert check_intrinsics("K", CAMERA_INFO).level == Level.OK
    assert check_intrinsics("K", {**CAMERA_INFO, "K": (0.0,) * 9}).level == Level.ERROR
    assert check_intrinsics("K", {**CAMERA_INFO, "P": (0.0,) * 12}).level == Level.ERROR


@pytest.mark.parametrize(("model", "length", "level"), [
    ("plumb_bob", 5, Level.OK), ("plumb_bob", 4, Level.ERROR), ("plumb_bob", 0, Level.WARN),
    ("rational_polynomial", 8, Level.OK), ("equidistant", 4, Level.OK), ("equidistant", 5, Level.ERROR),
    ("fisheye_magic", 5, Level.ERROR)])
def test_distortion_length_fits_the_model(model: str, length: int, level: Level) -> None:
    assert check_distortion("D", {"distortion_model": model, "D": (0.1,) * length}).level == level


def test_camera_info_size_must_match_the_images() -> None:
    images = stream(30.0, 0.2, width=640, height=480)
    assert check_image_size("size", CAMERA_INFO, images).level == Level.OK
    wrong = check_image_size("size", CAMERA_INFO, stream(30.0, 0.2, width=1280, height=720))
    assert wrong.level == Level.ERROR and "1280x720" in wrong.message
    assert check_image_size("size", {**CAMERA_INFO, "width": 0}, images).level == Level.ERROR


def test_camera_checks_of_a_recording(spec: InterfaceSpec) -> None:
    rec = good_recording(spec)
    assert {f.level for f in check_camera(spec, rec)} == {Level.OK}
    rec.topics["/camera/image_raw"].samples = stream(30.0, 0.5, "camera_optical_frame", width=640, height=480,
                                                     encoding="bayer_rggb8")
    bad = [f for f in check_camera(spec, rec) if f.level != Level.OK]
    assert [f.item for f in bad] == ["/camera/image_raw encoding"]


def test_tf_tree_walks() -> None:
    parent_of = parents(ROBOT_EDGES)
    assert reaches("camera_optical_frame", "map", parent_of)
    assert not reaches("base_link", "camera_link", parent_of)
    assert not reaches("a", "c", {"a": {"b"}, "b": {"a"}})      # a cycle ends the walk


def test_rep105_chain(spec: InterfaceSpec) -> None:
    assert {f.level for f in check_tf(spec, ROBOT_EDGES)} == {Level.OK}
    without_slam_and_ekf = [e for e in ROBOT_EDGES if e.parent not in ("map", "odom")]
    found = {f.item: f for f in check_chain(spec.tf, parents(without_slam_and_ekf))}
    assert found["tf map -> odom"].level == Level.WARN          # no SLAM: no map frame
    assert found["tf odom -> base_footprint"].level == Level.ERROR and "EKF" in found["tf odom -> base_footprint"].fix
    assert found["tf base_footprint -> base_link"].level == Level.OK


def test_two_parents_and_two_publishers_are_errors(spec: InterfaceSpec) -> None:
    driver_odom = TfEdge("odom", "base_footprint", False, frozenset({"/base_driver"}))
    items = {f.item for f in check_tf(spec, ROBOT_EDGES + [driver_odom]) if f.level == Level.ERROR}
    assert items == {"tf odom -> base_footprint"}
    wheel_odom = TfEdge("wheel_odom", "base_footprint", False, frozenset({"/base_driver"}))
    items = {f.item for f in check_tf(spec, ROBOT_EDGES + [wheel_odom]) if f.level == Level.ERROR}
    assert items == {"tf base_footprint"}


def test_an_unconnected_sensor_frame(spec: InterfaceSpec) -> None:
    edges = [e for e in ROBOT_EDGES if e.child != "imu_link"]
    bad = [f for f in check_tf(spec, edges) if f.level != Level.OK]
    assert [f.item for f in bad] == ["tf imu_link"] and bad[0].level == Level.ERROR


def test_cmd_vel_needs_a_drive(spec: InterfaceSpec) -> None:
    assert check_cmd_vel(spec, None).level == Level.OK              # a bag: not checkable
    assert check_cmd_vel(spec, {"/cmd_vel": ["/ekf_se"]}).level == Level.ERROR
    assert check_cmd_vel(spec, {"/cmd_vel": ["/ekf_se", "/simulator"]}).message == "/simulator"


def test_a_good_recording_passes(spec: InterfaceSpec) -> None:
    findings = check_recording(spec, good_recording(spec))
    assert [f.line() for f in findings if f.level != Level.OK] == []
    assert exit_code(findings) == 0


def test_a_missing_topic_fails_with_its_remap_hint(spec: InterfaceSpec) -> None:
    rec = good_recording(spec)
    del rec.topics["/scan"]
    bad = [f for f in check_recording(spec, rec) if f.level != Level.OK]
    assert [(f.item, f.level) for f in bad] == [("/scan", Level.ERROR)]
    assert "scan_topic:=" in bad[0].fix
    assert exit_code(bad) == 1


def test_a_missing_optional_topic_only_warns(spec: InterfaceSpec) -> None:
    rec = good_recording(spec)
    del rec.topics["/joint_states"]
    findings = check_recording(spec, rec)
    assert [(f.item, f.level) for f in findings if f.level != Level.OK] == [("/joint_states", Level.WARN)]
    assert exit_code(findings) == 0


def test_sample_of_reads_header_and_fields() -> None:
    stamp = SimpleNamespace(to_sec=lambda: 12.5)
    msg = SimpleNamespace(header=SimpleNamespace(stamp=stamp, frame_id="odom"), child_frame_id="base_footprint",
                          K=[1.0, 2.0], pose=object())
    sample = sample_of(msg, 12.6)
    assert (sample.stamp, sample.frame_id, sample.received) == (12.5, "odom", 12.6)
    assert sample.fields == {"child_frame_id": "base_footprint", "K": (1.0, 2.0)}
