"""The vehicle interface check_robot expects (config/robot_interface.yaml), ROS-free."""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml


@dataclass(frozen=True)
class TopicSpec:
    name: str                    # the interface's name (robot_interface.yaml), e.g. "scan"
    topic: str                   # where it is looked for: absolute, after the user's remapping
    type: str
    rate: float                  # Hz
    frame_id: str | None = None
    child_frame_id: str | None = None
    required: bool = True
    launch_arg: str = ""


@dataclass(frozen=True)
class CmdVelSpec:
    topic: str
    type: str
    stack_subscribers: frozenset[str]
    launch_arg: str = ""


@dataclass(frozen=True)
class TfSpec:
    chain: tuple[str, ...]
    optional_edges: frozenset[tuple[str, str]]
    robot_frame: str

    def edges(self) -> list[tuple[str, str]]:
        return list(zip(self.chain, self.chain[1:], strict=False))


@dataclass(frozen=True)
class InterfaceSpec:
    topics: tuple[TopicSpec, ...]
    image: str                   # interface names of the camera pair
    info: str
    encodings: frozenset[str]
    cmd_vel: CmdVelSpec
    tf: TfSpec
    rate_tolerance: float
    max_stamp_offset: float
    source: str = ""             # the file it was read from, for the report
    remaps: Mapping[str, str] = field(default_factory=dict)

    def topic(self, name: str) -> TopicSpec:
        return next(t for t in self.topics if t.name == name)

    def sensor_frames(self) -> list[str]:
        return sorted({t.frame_id for t in self.topics if t.frame_id and t.frame_id not in self.tf.chain})


def absolute(name: str) -> str:
    """ROS names relative to the root namespace (check_robot runs there), as a bag stores them."""
    return name if name.startswith("/") else "/" + name


def resolve(name: str, remaps: Mapping[str, str]) -> str:
    """`scan:=/lidar/scan` style remapping; keys and values may be relative or absolute."""
    by_absolute = {absolute(k): v for k, v in remaps.items()}
    return absolute(by_absolute.get(absolute(name), name))


def parse_spec(data: Mapping, remaps: Mapping[str, str] | None = None, source: str = "") -> InterfaceSpec:
    remaps = dict(remaps or {})
    topics = tuple(
        TopicSpec(name=name, topic=resolve(name, remaps), type=t["type"], rate=float(t["rate"]),
                  frame_id=t.get("frame_id"), child_frame_id=t.get("child_frame_id"),
                  required=bool(t.get("required", True)), launch_arg=t.get("launch_arg", ""))
        for name, t in data["topics"].items())
    c = data["cmd_vel"]
    cmd_vel = CmdVelSpec(topic=resolve(c["topic"], remaps), type=c["type"],
                         stack_subscribers=frozenset(c.get("stack_subscribers", ())),
                         launch_arg=c.get("launch_arg", ""))
    t = data["tf"]
    tf = TfSpec(chain=tuple(t["chain"]), optional_edges=frozenset(tuple(e) for e in t.get("optional_edges", ())),
                robot_frame=t["robot_frame"])
    cam = data["camera"]
    return InterfaceSpec(topics=topics, image=cam["image"], info=cam["info"], encodings=frozenset(cam["encodings"]),
                         cmd_vel=cmd_vel, tf=tf, rate_tolerance=float(data["rate_tolerance"]),
                         max_stamp_offset=float(data["max_stamp_offset"]), source=source, remaps=remaps)


def load_spec(path: Path, remaps: Mapping[str, str] | None = None) -> InterfaceSpec:
    return parse_spec(yaml.safe_load(path.read_text()), remaps, source=str(path))

