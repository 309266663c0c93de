"""A table-driven fuzz harness for running nodes (issue 15, "Malformed and hostile messages").

A `Case` publishes one malformed message to one input topic of one node, repeatedly, while a
`Feeder` keeps the nodes' valid inputs flowing. `run_case` then reports what the node did: whether it
logged a warning naming the case's field (a drop must be reported), whether it logged a callback
exception, and the outputs (`OutputWatch`) are checked for non-finite numbers throughout.
"""
from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import genpy
import rospy
from rosgraph_msgs.msg import Log
from sensor_msgs import point_cloud2
from sensor_msgs.msg import LaserScan, PointCloud2

FLOAT_TYPES = {"float32", "float64"}
# LaserScan ranges and intensities may hold inf and NaN by REP 117 (no return, invalid beam)
REP117_ARRAYS = {(LaserScan, "ranges"), (LaserScan, "intensities")}


@dataclass(frozen=True)
class Case:
    """`message()` is published to `topic` of `node`; `field` is what a warning about it must name
    (None: the message is valid enough to be used, and only finite outputs are required)."""

    name: str
    node: str
    topic: str
    message: Callable[[], genpy.Message]
    field: str | None = None


@dataclass
class CaseResult:
    case: Case
    warnings: list[str] = field(default_factory=list)     # the node's WARN+ logs while the case ran
    exceptions: list[str] = field(default_factory=list)   # its logs of callback exceptions

    @property
    def reported(self) -> bool:
        key = (self.case.field or "").lower()
        return any(key in w.lower() for w in self.warnings)


def nonfinite_fields(msg: genpy.Message, prefix: str = "") -> list[str]:
    """Paths of the float fields of `msg` (nested, arrays, PointCloud2 float fields) that are NaN or inf."""
    if isinstance(msg, PointCloud2):
        return cloud_nonfinite(msg, prefix)
    bad = []
    for name, kind in zip(msg.__slots__, msg._slot_types, strict=True):
        value = getattr(msg, name)
        path = f"{prefix}{name}"
        base = kind.split("[", 1)[0]
        if (type(msg), name) in REP117_ARRAYS:
            continue
        if base in FLOAT_TYPES:
            values = value if "[" in kind else [value]
            if not all(math.isfinite(v) for v in values):
                bad.append(path)
        elif isinstance(value, genpy.Message):
            bad += nonfinite_fields(value, path + ".")
        elif isinstance(value, (list, tuple)) and value and isinstance(value[0], genpy.Message):
            for i, item in enumerate(value):
                bad += nonfinite_fields(item, f"{path}[{i}].")
    return bad


def cloud_nonfinite(msg: PointCloud2, prefix: str = "") -> list[str]:
    names = [f.name for f in msg.fields]
    for point in point_cloud2.read_points(msg, field_names=names):
        if not all(math.isfinite(v) for v in point if isinstance(v, float)):
            return [f"{prefix}data ({', '.join(names)})"]
    return []


class LogWatch:
    """/rosout_agg, kept per node name (each log's `name`)."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.logs: list[tuple[float, Log]] = []
        self.sub = rospy.Subscriber("/rosout_agg", Log, self._on_log, queue_size=1000)

    def _on_log(self, msg: Log) -> None:
        with self.lock:
            self.logs.append((time.monotonic(), msg))

    def since(self, t0: float, node: str, level: int = Log.WARN) -> list[str]:
        with self.lock:
            return [m.msg for t, m in self.logs if t >= t0 and m.name == node and m.level >= level]


@dataclass
class Output:
    topic: str
    msg_type: type
    publisher: str                    # the node whose messages are checked (callerid)
    # what a message must satisfy once the valid inputs flow again after the cases (None: anything)
    recovered: Callable[[genpy.Message], bool] | None = None
    received: int = 0
    last: genpy.Message | None = None
    nonfinite: list[str] = field(default_factory=list)


class OutputWatch:
    """The outputs of the nodes under test; every message is checked for non-finite fields."""

    def __init__(self, outputs: list[Output]) -> None:
        self.outputs = outputs
        self.case = "baseline"
        self.subs = [rospy.Subscriber(o.topic, o.msg_type, self._on_msg, o, queue_size=50) for o in outputs]

    def _on_msg(self, msg: genpy.Message, out: Output) -> None:
        if msg._connection_header.get("callerid") != out.publisher:
            return  # the test's own publications on a shared topic
        out.received += 1
        out.last = msg
        bad = nonfinite_fields(msg)
        line = f"{self.case}: {out.topic} {', '.join(bad)}"
        if bad and line not in out.nonfinite:  # once per case, topic and fields
            out.nonfinite.append(line)

    def counts(self) -> dict[str, int]:
        return {o.topic: o.received for o in self.outputs}

    def unrecovered(self, timeout: float) -> list[str]:
        """After the cases, with valid inputs only: the outputs that did not come again, or whose newest
        message within `timeout` s does not satisfy their `recovered`."""
        self.case = "after the cases"
        before = self.counts()

        def recovered(o: Output) -> bool:
            return o.received > before[o.topic] and (o.recovered is None or o.recovered(o.last))

        deadline = time.monotonic() + timeout
        while not all(recovered(o) for o in self.outputs) and time.monotonic() < deadline:
            time.sleep(0.1)
        return [f"after the cases: {o.topic} " + ("stopped" if o.received == before[o.topic] else
                                                  f"did not recover: {o.last}")[:300]
                for o in self.outputs if not recovered(o)]


class Feeder:
    """Publishes the valid inputs (topic -> message factory) at `rate` Hz in a thread until stop()."""

    def __init__(self, publishers: dict[str, rospy.Publisher], messages: dict[str, Callable[[], genpy.Message]],
                 rate: float) -> None:
        self.publishers, self.messages, self.period = publishers, messages, 1.0 / rate
        self.done = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self) -> None:
        while not self.done.is_set() and not rospy.is_shutdown():
            for topic, make in self.messages.items():
                self.publishers[topic].publish(make())
            self.done.wait(self.period)

    def stop(self) -> None:
        self.done.set()
        self.thread.join()


def run_case(case: Case, publisher: rospy.Publisher, logs: LogWatch, timeout: float, accepted_time: float,
             period: float = 0.2) -> CaseResult:
    """Publishes the case's message every `period` s until the node reports it (a WARN+ log naming
    the field; a throttled warning may take its throttle period) or `timeout`; an accepted case
    (field None) runs `accepted_time` s, long enough for its outputs and any exception's log."""
    t0 = time.monotonic()
    result = CaseResult(case)
    duration = timeout if case.field is not None else accepted_time
    while time.monotonic() - t0 < duration and not rospy.is_shutdown():
        publisher.publish(case.message())
        time.sleep(period)
        result.warnings = logs.since(t0, case.node)
        if case.field is not None and result.reported:
            break
    time.sleep(period)  # the last publication's logs
    result.warnings = logs.since(t0, case.node)
    result.exceptions = [m for m in logs.since(t0, case.node, Log.ERROR) if "bad callback" in m or "Traceback" in m]
    return result
