"""check_robot's checks: recorded samples (stamps, frame ids, message fields) against the vehicle
interface (interface_spec). ROS-free: the rosbag reading and the live subscription (robot_recording)
only fill a Recording, so every verdict here is testable with hand-made inputs.
"""
from __future__ import annotations

import enum
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from carolo_bringup.interface_spec import InterfaceSpec, TfSpec, TopicSpec

# D's length per distortion model (sensor_msgs/CameraInfo, image_geometry)
DISTORTION_LENGTHS = {"plumb_bob": (5,), "rational_polynomial": (8, 12, 14), "equidistant": (4,)}
# message fields a check reads, copied off each message so a Recording holds no images
SAMPLED_FIELDS = ("child_frame_id", "width", "height", "encoding", "distortion_model", "K", "D", "P")


@dataclass(frozen=True)
class Sample:
    received: float              # s, the receiver's clock: bag record time, or ROS time at the callback
    stamp: float                 # s, header.stamp
    frame_id: str
    fields: Mapping[str, object] = field(default_factory=dict)


@dataclass
class TopicRecord:
    topic: str
    type: str
    samples: list[Sample] = field(default_factory=list)


@dataclass(frozen=True)
class TfEdge:
    parent: str
    child: str
    static: bool
    publishers: frozenset[str] = frozenset()


@dataclass
class Recording:
    duration: float                              # s the recording covers
    topics: dict[str, TopicRecord]               # by absolute topic name
    tf: list[TfEdge]
    subscribers: dict[str, list[str]] | None = None   # by topic, live only (a bag has none)


class Level(enum.IntEnum):
    OK = 0
    WARN = 1
    ERROR = 2


@dataclass(frozen=True)
class Finding:
    item: str
    level: Level
    message: str
    fix: str = ""

    def line(self) -> str:
        tag = {Level.OK: "ok", Level.WARN: "WARN", Level.ERROR: "ERROR"}[self.level]
        text = f"{tag:5} {self.item}: {self.message}"
        return text + (f"\n      fix: {self.fix}" if self.fix and self.level != Level.OK else "")


def ok(item: str, message: str) -> Finding:
    return Finding(item, Level.OK, message)


def sample_of(msg: object, received: float) -> Sample:
    """The fields the checks read, from any message (duck-typed: a genpy message or a stand-in)."""
    header = getattr(msg, "header", None)
    stamp = header.stamp.to_sec() if header is not None else math.nan
    frame_id = header.frame_id if header is not None else ""
    fields = {name: _plain(getattr(msg, name)) for name in SAMPLED_FIELDS if hasattr(msg, name)}
    return Sample(received=received, stamp=stamp, frame_id=frame_id, fields=fields)


def _plain(value: object) -> object:
    return tuple(value) if isinstance(value, list | tuple) else value


# --- one topic -------------------------------------------------------------------------------------

def remap_hint(spec: TopicSpec) -> str:
    arg = f" and robot.launch {spec.launch_arg}:=<topic>" if spec.launch_arg else ""
    return f"if the driver publishes it elsewhere: check_robot {spec.name}:=<topic>{arg}"


def check_presence(spec: TopicSpec, record: TopicRecord | None, duration: float) -> Finding:
    item = f"{spec.topic}"
    level = Level.ERROR if spec.required else Level.WARN
    if record is None:
        return Finding(item, level, "not published", f"start its driver; {remap_hint(spec)}")
    if not record.samples:
        return Finding(item, level, f"advertised ({record.type}) but no message in {duration:.1f} s",
                       "the driver is up but does not publish: check its device and log")
    return ok(item, f"{len(record.samples)} messages in {duration:.1f} s")


def check_type(spec: TopicSpec, record: TopicRecord) -> Finding:
    item = f"{spec.topic} type"
    if record.type != spec.type:
        return Finding(item, Level.ERROR, f"{record.type}, expected {spec.type}",
                       f"publish {spec.type} (the stack's subscribers drop other types)")
    return ok(item, record.type)


def measured_rate(times: Sequence[float]) -> float | None:
    """Messages per second over the span of the receipt times; None below two messages or a zero span."""
    if len(times) < 2:
        return None
    span = max(times) - min(times)
    return (len(times) - 1) / span if span > 0 else None


def check_rate(spec: TopicSpec, samples: Sequence[Sample], tolerance: float) -> Finding:
    item = f"{spec.topic} rate"
    rate = measured_rate([s.received for s in samples])
    if rate is None:
        return Finding(item, Level.ERROR, f"{len(samples)} message(s): no rate, expected {spec.rate:g} Hz",
                       "record longer (--duration) or make the driver publish continuously")
    text = f"{rate:.1f} Hz, expected {spec.rate:g} Hz"
    if rate < (1 - tolerance) * spec.rate:
        return Finding(item, Level.ERROR, text + " (too slow)",
                       "raise the driver's rate parameter; check its CPU load and the link (USB, network)")
    if rate > (1 + tolerance) * spec.rate:
        return Finding(item, Level.WARN, text + " (faster than the interface)",
                       "lower the driver's rate, or set the rate in a copy of robot_interface.yaml")
    return ok(item, text)


def check_frame(item: str, seen: Iterable[str], expected: str, field_name: str = "header.frame_id") -> Finding:
    frames = sorted(set(seen))
    if frames != [expected]:
        shown = ", ".join(repr(f) for f in frames)
        return Finding(item, Level.ERROR, f"{field_name} {shown}, expected '{expected}' (the URDF's frame)",
                       f"set the driver's frame parameter to '{expected}' (no leading '/': tf2 rejects it)")
    return ok(item, f"'{expected}'")


def first_decrease(stamps: Sequence[float]) -> int | None:
    """Index of the first stamp not later than the one before, or None when strictly increasing."""
    return next((i for i in range(1, len(stamps)) if stamps[i] <= stamps[i - 1]), None)


def check_monotonic(spec: TopicSpec, samples: Sequence[Sample]) -> Finding:
    item = f"{spec.topic} stamps"
    stamps = [s.stamp for s in samples]
    if any(math.isnan(t) or t <= 0 for t in stamps):
        return Finding(item, Level.ERROR, "header.stamp is zero (or missing)",
                       "stamp each message with the time of the measurement (ros::Time::now() at capture)")
    i = first_decrease(stamps)
    if i is not None:
        count = sum(stamps[k] <= stamps[k - 1] for k in range(1, len(stamps)))
        return Finding(item, Level.ERROR,
                       f"not increasing: {count} time(s), first at message {i} "
                       f"({stamps[i - 1]:.6f} -> {stamps[i]:.6f})",
                       "stamp in the driver's own (one) clock; no reordering queue between device and publisher")
    return ok(item, "increasing")


def check_clock_offset(spec: TopicSpec, samples: Sequence[Sample], max_offset: float) -> Finding:
    """Stamps close to the receiver's clock: a large lag is latency, a stamp ahead is a clock difference."""
    item = f"{spec.topic} stamp vs clock"
    lags = [s.received - s.stamp for s in samples if not math.isnan(s.stamp)]
    if not lags:
        return Finding(item, Level.ERROR, "no header stamps", "publish a message type with a header")
    worst = max(lags, key=abs)
    median = sorted(lags)[len(lags) // 2]
    text = f"receipt - stamp: median {1000 * median:.0f} ms, worst {1000 * worst:.0f} ms"
    if abs(worst) > max_offset:
        fix = ("the stamp is ahead of the receiver: synchronise the machines' clocks (chrony)" if worst < 0 else
               "the stamp is old: synchronise the clocks (chrony) or reduce the driver's buffering; "
               "a bag replayed without --clock shows this too")
        return Finding(item, Level.ERROR, f"{text}, allowed {1000 * max_offset:.0f} ms", fix)
    return ok(item, text)


def check_topic(spec: TopicSpec, record: TopicRecord | None, duration: float, rate_tolerance: float,
                max_stamp_offset: float) -> list[Finding]:
    presence = check_presence(spec, record, duration)
    if presence.level != Level.OK or record is None:
        return [presence]
    found = [presence, check_type(spec, record), check_rate(spec, record.samples, rate_tolerance)]
    if spec.frame_id is not None:
        found.append(check_frame(f"{spec.topic} frame", (s.frame_id for s in record.samples), spec.frame_id))
    if spec.child_frame_id is not None:
        found.append(check_frame(f"{spec.topic} child frame",
                                 (str(s.fields.get("child_frame_id", "")) for s in record.samples),
                                 spec.child_frame_id, "child_frame_id"))
    found += [check_monotonic(spec, record.samples), check_clock_offset(spec, record.samples, max_stamp_offset)]
    return found


# --- the camera --------------------------------------------------------------------------------------

def check_intrinsics(item: str, info: Mapping[str, object]) -> Finding:
    K = tuple(info.get("K", ()))
    if len(K) != 9 or not (K[0] > 0 and K[4] > 0 and K[8] == 1):
        return Finding(item, Level.ERROR, f"K {list(K)} is no camera matrix (fx, fy > 0, K[8] = 1)",
                       "calibrate (rosrun camera_calibration cameracalibrator.py) and give the driver the "
                       "result (its camera_info_url)")
    P = tuple(info.get("P", ()))
    if len(P) != 12 or not (P[0] > 0 and P[5] > 0):
        return Finding(item, Level.ERROR, f"P {list(P)} has no focal lengths",
                       "the calibration file's projection_matrix is missing: recalibrate or copy K into P")
    return ok(item, f"fx {K[0]:.1f}, fy {K[4]:.1f}, cx {K[2]:.1f}, cy {K[5]:.1f}")


def check_distortion(item: str, info: Mapping[str, object]) -> Finding:
    model, D = str(info.get("distortion_model", "")), tuple(info.get("D", ()))
    if not D:
        # image_geometry reads an empty D as no distortion; a real lens rarely has none
        return Finding(item, Level.WARN, f"no distortion coefficients ({model or 'no model'}): taken as undistorted",
                       "publish the calibration's distortion_coefficients (camera_calibration's result)")
    if model not in DISTORTION_LENGTHS:
        return Finding(item, Level.ERROR, f"distortion_model '{model}' unknown",
                       "use plumb_bob (camera_calibration's default), rational_polynomial or equidistant")
    if len(D) not in DISTORTION_LENGTHS[model]:
        return Finding(item, Level.ERROR, f"{model} with {len(D)} coefficients, expected "
                       f"{' or '.join(map(str, DISTORTION_LENGTHS[model]))}",
                       "publish the calibration's distortion_coefficients as they are")
    return ok(item, f"{model}, D {[round(float(d), 4) for d in D]}")


def check_image_size(item: str, info: Mapping[str, object], images: Sequence[Sample]) -> Finding:
    size = (info.get("width", 0), info.get("height", 0))
    if not (size[0] and size[1]):
        return Finding(item, Level.ERROR, f"camera_info size {size[0]}x{size[1]}",
                       "the calibration's image_width/image_height are missing")
    sizes = sorted({(s.fields.get("width"), s.fields.get("height")) for s in images})
    wrong = [f"{w}x{h}" for w, h in sizes if (w, h) != size]
    if wrong:
        return Finding(item, Level.ERROR, f"images are {', '.join(wrong)}, camera_info {size[0]}x{size[1]}",
                       "calibrate at the resolution the driver streams, or set the driver to the calibrated one")
    return ok(item, f"{size[0]}x{size[1]} as the images")


def check_encoding(item: str, images: Sequence[Sample], encodings: Iterable[str]) -> Finding:
    allowed = set(encodings)
    seen = sorted({str(s.fields.get("encoding", "")) for s in images})
    wrong = [e for e in seen if e not in allowed]
    if wrong:
        return Finding(item, Level.ERROR,
                       f"encoding {', '.join(wrong)}; road_detection reads {', '.join(sorted(allowed))}",
                       "set the driver's pixel format (e.g. bgr8 or mono8), or debayer with image_proc")
    return ok(item, ", ".join(seen))


def check_camera(spec: InterfaceSpec, recording: Recording) -> list[Finding]:
    """camera_info sanity (the latest message, a driver publishes one calibration) against the images."""
    info_rec = recording.topics.get(spec.topic(spec.info).topic)
    image_rec = recording.topics.get(spec.topic(spec.image).topic)
    if not info_rec or not info_rec.samples or info_rec.type != spec.topic(spec.info).type:
        return []                                   # reported by check_topic
    info, item = info_rec.samples[-1].fields, spec.topic(spec.info).topic
    found = [check_intrinsics(f"{item} K/P", info), check_distortion(f"{item} D", info)]
    if image_rec and image_rec.samples:
        found += [check_image_size(f"{item} size", info, image_rec.samples),
                  check_encoding(f"{image_rec.topic} encoding", image_rec.samples, spec.encodings),
                  check_frame(f"{item} frame = image frame", (s.frame_id for s in info_rec.samples),
                              image_rec.samples[-1].frame_id)]
    return found


# --- tf (REP 105) -------------------------------------------------------------------------------------

def parents(edges: Iterable[TfEdge]) -> dict[str, set[str]]:
    found: dict[str, set[str]] = {}
    for e in edges:
        found.setdefault(e.child, set()).add(e.parent)
    return found


def reaches(frame: str, ancestor: str, parent_of: Mapping[str, set[str]]) -> bool:
    """Whether walking up from `frame` (each frame has one parent in a tree) arrives at `ancestor`."""
    seen = set()
    while frame not in seen:
        if frame == ancestor:
            return True
        seen.add(frame)
        ups = parent_of.get(frame)
        if not ups:
            return False
        frame = next(iter(sorted(ups)))
    return False                                    # a cycle


def check_single_parents(parent_of: Mapping[str, set[str]]) -> list[Finding]:
    return [Finding(f"tf {child}", Level.ERROR, f"has {len(ups)} parents: {', '.join(sorted(ups))}",
                    "tf is a tree: one publisher per frame; switch off the driver's tf if the EKF or "
                    "robot_state_publisher publishes the same frame")
            for child, ups in sorted(parent_of.items()) if len(ups) > 1]


def check_single_publishers(edges: Iterable[TfEdge]) -> list[Finding]:
    by_edge: dict[tuple[str, str], set[str]] = {}
    for e in edges:
        by_edge.setdefault((e.parent, e.child), set()).update(e.publishers)
    return [Finding(f"tf {p} -> {c}", Level.ERROR, f"published by {', '.join(sorted(pubs))}",
                    "one node per transform: e.g. the driver's odom tf off (robot.launch's EKF publishes "
                    "odom -> base_footprint)")
            for (p, c), pubs in sorted(by_edge.items()) if len(pubs) > 1]


def edge_fix(parent: str, child: str) -> str:
    return {("map", "odom"): "carolo_slam publishes it (robot.launch slam:=true); without SLAM no map frame",
            ("odom", "base_footprint"): "start robot.launch: its EKF publishes it (the driver must not)",
            }.get((parent, child), "robot_state_publisher publishes it from the URDF: start robot.launch "
                                   "(description:=true) and check robot_description")


def check_chain(tf: TfSpec, parent_of: Mapping[str, set[str]]) -> list[Finding]:
    found = []
    for parent, child in tf.edges():
        item = f"tf {parent} -> {child}"
        ups = parent_of.get(child, set())
        if parent in ups:
            found.append(ok(item, "present"))
        elif ups:
            found.append(Finding(item, Level.ERROR, f"{child}'s parent is {', '.join(sorted(ups))}",
                                 f"REP 105: {child} hangs below {parent}; {edge_fix(parent, child)}"))
        else:
            level = Level.WARN if (parent, child) in tf.optional_edges else Level.ERROR
            found.append(Finding(item, level, "missing", edge_fix(parent, child)))
    return found


def check_sensor_frames(tf: TfSpec, frames: Iterable[str], parent_of: Mapping[str, set[str]]) -> list[Finding]:
    return [ok(f"tf {frame}", f"reachable from {tf.robot_frame}") if reaches(frame, tf.robot_frame, parent_of) else
            Finding(f"tf {frame}", Level.ERROR, f"not connected to {tf.robot_frame}",
                    "the URDF must hold the sensor's link (robot_state_publisher publishes it), or a "
                    "static_transform_publisher")
            for frame in frames]


def check_tf(spec: InterfaceSpec, edges: Sequence[TfEdge]) -> list[Finding]:
    if not edges:
        return [Finding("tf", Level.ERROR, "no transforms on /tf or /tf_static",
                        "start robot.launch (robot_state_publisher, the EKF)")]
    parent_of = parents(edges)
    return (check_single_parents(parent_of) + check_single_publishers(edges) + check_chain(spec.tf, parent_of)
            + check_sensor_frames(spec.tf, spec.sensor_frames(), parent_of))


# --- the drive -----------------------------------------------------------------------------------------

def check_cmd_vel(spec: InterfaceSpec, subscribers: Mapping[str, list[str]] | None) -> Finding:
    item = f"{spec.cmd_vel.topic} subscriber"
    if subscribers is None:
        return ok(item, "not checked (a bag records no subscribers)")
    drives = sorted(set(subscribers.get(spec.cmd_vel.topic, [])) - spec.cmd_vel.stack_subscribers)
    if not drives:
        arg = f" (robot.launch {spec.cmd_vel.launch_arg}:=<topic>)" if spec.cmd_vel.launch_arg else ""
        return Finding(item, Level.ERROR, "no drive subscribes it",
                       f"start the motor driver; if it listens elsewhere, remap{arg}")
    return ok(item, ", ".join(drives))


# --- all -------------------------------------------------------------------------------------------

def check_recording(spec: InterfaceSpec, recording: Recording) -> list[Finding]:
    found: list[Finding] = []
    for topic in spec.topics:
        found += check_topic(topic, recording.topics.get(topic.topic), recording.duration,
                             spec.rate_tolerance, spec.max_stamp_offset)
    return found + check_camera(spec, recording) + check_tf(spec, recording.tf) + [
        check_cmd_vel(spec, recording.subscribers)]


def exit_code(findings: Iterable[Finding]) -> int:
    """1 when any check failed; warnings do not fail."""
    return int(any(f.level == Level.ERROR for f in findings))


def summary(findings: Sequence[Finding]) -> str:
    counts = {level: sum(f.level == level for f in findings) for level in Level}
    return (f"check_robot: {counts[Level.OK]} ok, {counts[Level.WARN]} warning(s), "
            f"{counts[Level.ERROR]} error(s)")
