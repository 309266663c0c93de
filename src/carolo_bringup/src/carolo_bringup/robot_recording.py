"""check_robot's ROS side: a Recording from a bag or from the live system. Thin glue; the checks are
in robot_check (ROS-free)."""
from __future__ import annotations

import threading
import time
from pathlib import Path

from carolo_bringup.interface_spec import InterfaceSpec
from carolo_bringup.robot_check import Recording, Sample, TfEdge, TopicRecord, sample_of

TF_TOPICS = ("/tf", "/tf_static")


def tf_edges(msg: object, static: bool, publisher: str) -> list[TfEdge]:
    return [TfEdge(t.header.frame_id, t.child_frame_id, static, frozenset([publisher]) if publisher else frozenset())
            for t in msg.transforms]


def merge_edges(edges: list[TfEdge]) -> list[TfEdge]:
    """One edge per (parent, child, static) with all its publishers: a tf stream repeats each edge."""
    merged: dict[tuple[str, str, bool], set[str]] = {}
    for e in edges:
        merged.setdefault((e.parent, e.child, e.static), set()).update(e.publishers)
    return [TfEdge(p, c, s, frozenset(pubs)) for (p, c, s), pubs in sorted(merged.items())]


def read_bag(path: Path, spec: InterfaceSpec) -> Recording:
    """Receipt time = the bag's record time (the recorder's clock: sim time when it ran in a simulation)."""
    import rosbag

    wanted = [t.topic for t in spec.topics] + list(TF_TOPICS)
    with rosbag.Bag(str(path)) as bag:
        types = {name: info.msg_type for name, info in bag.get_type_and_topic_info().topics.items()}
        records = {name: TopicRecord(name, types[name]) for name in wanted if name in types and name not in TF_TOPICS}
        edges: list[TfEdge] = []
        for topic, msg, t, header in bag.read_messages(topics=wanted, return_connection_header=True):
            if topic in TF_TOPICS:
                edges += tf_edges(msg, topic == "/tf_static", header.get("callerid", ""))
            else:
                records[topic].samples.append(sample_of(msg, t.to_sec()))
        duration = bag.get_end_time() - bag.get_start_time() if bag.get_message_count() else 0.0
    return Recording(duration=duration, topics=records, tf=merge_edges(edges), subscribers=None)


class LiveRecorder:
    """Subscribes every interface topic the master knows (with its advertised type) and /tf, /tf_static."""

    def __init__(self, spec: InterfaceSpec) -> None:
        import rosgraph
        import rospy
        from roslib.message import get_message_class
        from tf2_msgs.msg import TFMessage

        self.lock = threading.Lock()
        self.master = rosgraph.Master(rospy.get_name())
        advertised = dict(self.master.getTopicTypes())
        self.records = {t.topic: TopicRecord(t.topic, advertised[t.topic])
                        for t in spec.topics if t.topic in advertised}
        self.edges: list[TfEdge] = []
        # a deep queue and a buffer for whole camera frames: a late callback must not drop messages (rate)
        self.subs = [rospy.Subscriber(name, get_message_class(rec.type), self._on_message, name, queue_size=200,
                                      buff_size=1 << 24)
                     for name, rec in self.records.items() if get_message_class(rec.type) is not None]
        self.subs += [rospy.Subscriber(name, TFMessage, self._on_tf, name == "/tf_static", queue_size=200)
                      for name in TF_TOPICS]

    def _on_message(self, msg: object, topic: str) -> None:
        import rospy

        sample: Sample = sample_of(msg, rospy.get_rostime().to_sec())
        with self.lock:
            self.records[topic].samples.append(sample)

    def _on_tf(self, msg: object, static: bool) -> None:
        publisher = msg._connection_header.get("callerid", "")  # rospy sets it on every received message
        with self.lock:
            self.edges += tf_edges(msg, static, publisher)

    def stop(self) -> Recording:
        for sub in self.subs:
            sub.unregister()
        subscribed = self.master.getSystemState()[1]     # [[topic, [node, ...]], ...]
        with self.lock:
            return Recording(duration=0.0, topics=self.records, tf=merge_edges(self.edges),
                             subscribers={name: list(nodes) for name, nodes in subscribed})


def wait_for_clock(timeout: float) -> None:
    """With use_sim_time, ROS time is 0 until the first /clock: receipt times would all be 0."""
    import rospy

    deadline = time.monotonic() + timeout
    while rospy.get_rostime().is_zero():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise RuntimeError(f"use_sim_time is true but no /clock within {timeout} s: start the simulator "
                               "or set use_sim_time false")
        time.sleep(0.01)


def record_live(spec: InterfaceSpec, duration: float) -> Recording:
    """`duration` s of wall time; the Recording's duration is the ROS time that passed (sim time in a simulation)."""
    import rospy

    rospy.init_node("check_robot", anonymous=True, disable_signals=True)
    wait_for_clock(10.0)
    start = rospy.get_rostime().to_sec()
    recorder = LiveRecorder(spec)
    deadline = time.monotonic() + duration
    while time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    recording = recorder.stop()
    recording.duration = rospy.get_rostime().to_sec() - start
    return recording
