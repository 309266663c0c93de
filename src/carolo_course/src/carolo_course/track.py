"""Road courses and scenarios from YAML: the centre line as straight and arc segments.

Frame: a course is laid out in the `world` frame starting at the origin heading along +x. The
centre line is the dashed middle marking; the right lane centre is lane_width/2 to its right, the
right border lane_width to its right (lane widths are measured between marking centre lines).
"""
from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from carolo_course.faults import FAULT_SCHEMA, Fault
from carolo_course.geometry import wrap_angle
from carolo_course.roadside import ROADSIDE_SCHEMA, Block, RoadsideObject, parse_roadside, roadside_problem
from carolo_course.schema import Schema, SchemaError, read_yaml, validate, with_defaults

PKG_DIR = Path(__file__).resolve().parents[2]
TRACK_DIR = PKG_DIR / "tracks"
SCENARIO_DIR = PKG_DIR / "scenarios"

CLOSURE_POS_TOL = 0.01  # m
CLOSURE_YAW_TOL = math.radians(0.5)

LANES = {"right": -1.0, "left": 1.0}

# -- the YAML contract (README.md shows it with examples) -----------------------------------------
NUMBER: Schema = {"type": "number"}
POSITIVE: Schema = {"type": "number", "exclusiveMinimum": 0}
LANE: Schema = {"enum": list(LANES), "default": "right"}
SEGMENT_SCHEMA: Schema = {
    "description": "one piece of centre line: {straight: length} or {arc: {radius, angle}}",
    "type": "object", "minProperties": 1, "maxProperties": 1, "additionalProperties": False,
    "properties": {
        "straight": {**POSITIVE, "description": "m"},
        "arc": {"type": "object", "additionalProperties": False, "required": ["radius", "angle"],
                "properties": {"radius": {**POSITIVE, "description": "m, of the centre line"},
                               "angle": {"type": "number", "not": {"const": 0}, "description": "deg, + = left"}}},
    },
}
TRACK_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False, "required": ["lane_width", "segments"],
    "properties": {
        "name": {"type": "string", "description": "defaults to the file name"},
        "lane_width": {**POSITIVE, "description": "m between the centre lines of neighbouring markings"},
        "marking_width": {**POSITIVE, "default": 0.05},
        "middle_dash": {"type": "array", "items": POSITIVE, "minItems": 2, "maxItems": 2, "default": [0.4, 0.4],
                        "description": "[dash, gap] in m"},
        "closed": {"type": "boolean", "default": True},
        "segments": {"type": "array", "minItems": 1, "items": SEGMENT_SCHEMA},
    },
}
OBSTACLE_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False, "required": ["s"],
    "properties": {
        "s": {**NUMBER, "description": "m of arc length of its centre"}, "lane": LANE,
        "length": {**POSITIVE, "default": 0.4}, "width": {**POSITIVE, "default": 0.3},
        "height": {**POSITIVE, "default": 0.3},
        "offset": {**NUMBER, "default": 0.0, "description": "m to the left of the lane centre"},
    },
}
ROBOT_START_SCHEMA: Schema = {
    "type": ["object", "null"], "additionalProperties": False,
    "properties": {"s": {**NUMBER, "default": 0.0}, "lane": LANE, "offset": {**NUMBER, "default": 0.0}},
}
SCENARIO_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False, "required": ["track"],
    "properties": {
        "name": {"type": "string", "description": "defaults to the file name"},
        "description": {"type": "string"},
        "track": {"type": "string", "description": "a shipped track name or a file relative to the scenario"},
        "robot": ROBOT_START_SCHEMA,
        "obstacles": {"type": ["array", "null"], "items": OBSTACLE_SCHEMA},
        "roadside": {"type": ["array", "null"], "items": ROADSIDE_SCHEMA,
                     "description": "objects beside the road (carolo_course.roadside)"},
        "faults": {"type": ["array", "null"], "items": FAULT_SCHEMA},
    },
}


class CourseError(SchemaError):
    """A track or scenario file is malformed; the message names the file and field."""


@dataclass(frozen=True)
class Segment:
    """One piece of centre line; `curvature` is 0 for a straight, ±1/radius for an arc (+ left)."""

    s0: float
    length: float
    curvature: float
    x0: float
    y0: float
    yaw0: float

    def pose(self, ds: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        k = self.curvature
        yaw = self.yaw0 + k * ds
        if k == 0.0:
            return self.x0 + ds * math.cos(self.yaw0), self.y0 + ds * math.sin(self.yaw0), yaw
        x = self.x0 + (np.sin(yaw) - math.sin(self.yaw0)) / k
        y = self.y0 - (np.cos(yaw) - math.cos(self.yaw0)) / k
        return x, y, yaw

    @property
    def end(self) -> tuple[float, float, float]:
        x, y, yaw = self.pose(np.array([self.length]))
        return float(x[0]), float(y[0]), float(yaw[0])

    def project(self, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Arc length within the segment (clamped) and signed left offset of points."""
        k = self.curvature
        if k == 0.0:
            c, s = math.cos(self.yaw0), math.sin(self.yaw0)
            dx, dy = px - self.x0, py - self.y0
            along = np.clip(dx * c + dy * s, 0.0, self.length)
        else:
            cx = self.x0 - math.sin(self.yaw0) / k
            cy = self.y0 + math.cos(self.yaw0) / k
            ang = np.arctan2(py - cy, px - cx)
            start = math.atan2(self.y0 - cy, self.x0 - cx)
            sweep = np.sign(k) * (ang - start)
            sweep = np.mod(sweep + math.pi - self.length * abs(k) / 2, 2 * math.pi) - math.pi
            sweep += self.length * abs(k) / 2
            along = np.clip(sweep / abs(k), 0.0, self.length)
        x, y, yaw = self.pose(along)
        offset = -(px - x) * np.sin(yaw) + (py - y) * np.cos(yaw)
        return along, offset


@dataclass
class Track:
    name: str
    lane_width: float
    marking_width: float
    middle_dash: tuple[float, float]
    closed: bool
    segments: list[Segment]
    source: str = ""

    @property
    def length(self) -> float:
        last = self.segments[-1]
        return last.s0 + last.length

    def _segment_index(self, s: np.ndarray) -> np.ndarray:
        starts = np.array([seg.s0 for seg in self.segments])
        return np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(self.segments) - 1)

    def wrap(self, s: np.ndarray | float) -> np.ndarray:
        s = np.asarray(s, dtype=float)
        return np.mod(s, self.length) if self.closed else np.clip(s, 0.0, self.length)

    def pose_at(self, s: np.ndarray | float, offset: np.ndarray | float = 0.0) -> tuple[np.ndarray, ...]:
        """World x, y and heading of the point at arc length s, `offset` metres to the left."""
        s = np.atleast_1d(self.wrap(s))
        offset = np.broadcast_to(np.asarray(offset, dtype=float), s.shape)
        x, y, yaw = np.empty_like(s), np.empty_like(s), np.empty_like(s)
        idx = self._segment_index(s)
        for i in np.unique(idx):
            m = idx == i
            seg = self.segments[i]
            x[m], y[m], yaw[m] = seg.pose(s[m] - seg.s0)
        return x - offset * np.sin(yaw), y + offset * np.cos(yaw), yaw

    def curvature_at(self, s: np.ndarray | float) -> np.ndarray:
        s = np.atleast_1d(self.wrap(s))
        return np.array([self.segments[i].curvature for i in self._segment_index(s)])

    def lane_offset(self, lane: str) -> float:
        return LANES[lane] * self.lane_width / 2.0

    def project(self, x: np.ndarray | float, y: np.ndarray | float) -> tuple[np.ndarray, np.ndarray]:
        """Arc length and signed left offset from the centre line of the nearest centre-line point."""
        px, py = np.atleast_1d(np.asarray(x, float)), np.atleast_1d(np.asarray(y, float))
        best_s, best_off, _, _ = self._nearest(px, py, range(len(self.segments)))
        return best_s, best_off

    def _nearest(self, px: np.ndarray, py: np.ndarray, segments: Iterable[int]
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Arc length, left offset, distance and segment of the nearest point on the given segments."""
        best_s = np.zeros_like(px)
        best_off = np.zeros_like(px)
        best_dist = np.full_like(px, np.inf)
        best_seg = np.zeros(px.shape, int)
        for i in segments:
            seg = self.segments[i]
            along, off = seg.project(px, py)
            sx, sy, _ = seg.pose(along)
            dist = np.hypot(px - sx, py - sy)
            better = dist < best_dist - 1e-12
            best_s[better] = seg.s0 + along[better]
            best_off[better] = off[better]
            best_dist[better] = dist[better]
            best_seg[better] = i
        return best_s, best_off, best_dist, best_seg

    def project_near(self, x: float, y: float, segment: int | None) -> tuple[float, float, int]:
        """project() of one point that moves along the course: only the segment of its last
        projection and its neighbours are searched (a tenth of the cost on a shipped course). The
        whole course is searched without a last segment, or when the point is more than two lane
        widths from these. Returns arc length, left offset and the segment."""
        n = len(self.segments)
        px, py = np.array([x], float), np.array([y], float)
        if segment is not None:
            near = {(segment + d) % n if self.closed else min(max(segment + d, 0), n - 1) for d in (-1, 0, 1)}
            s, off, dist, seg = self._nearest(px, py, sorted(near))
            if dist[0] <= 2 * self.lane_width:
                return float(s[0]), float(off[0]), int(seg[0])
        s, off, _, seg = self._nearest(px, py, range(n))
        return float(s[0]), float(off[0]), int(seg[0])

    def sample(self, step: float = 0.05, offset: float = 0.0) -> np.ndarray:
        """Polyline (N×2) along the course at a lateral offset."""
        n = max(2, int(math.ceil(self.length / step)) + 1)
        s = np.linspace(0.0, self.length, n)
        x, y, _ = self.pose_at(s if not self.closed else np.minimum(s, self.length - 1e-9), offset)
        return np.column_stack([x, y])

    def markings(self) -> dict[str, float]:
        """Lateral offsets of the three markings."""
        return {"left": self.lane_width, "middle": 0.0, "right": -self.lane_width}

    def dash_on(self, s: np.ndarray) -> np.ndarray:
        dash, gap = self.middle_dash
        return np.mod(s, dash + gap) < dash

    def bounds(self, margin: float) -> tuple[float, float, float, float]:
        pts = np.vstack([self.sample(0.05, o) for o in (-self.lane_width, self.lane_width)])
        return (pts[:, 0].min() - margin, pts[:, 1].min() - margin,
                pts[:, 0].max() + margin, pts[:, 1].max() + margin)


@dataclass
class Obstacle:
    s: float
    lane: str
    length: float
    width: float
    height: float
    offset: float
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0

    def block(self) -> Block:
        """The obstacle's box as it stands on the road."""
        return Block(self.x, self.y, self.yaw, self.length, self.width, self.height)

    def corners(self) -> np.ndarray:
        """Footprint corners (4×2) in the world frame."""
        return self.block().corners()


@dataclass
class Scenario:
    name: str
    track: Track
    robot_s: float
    robot_lane: str
    robot_offset: float
    obstacles: list[Obstacle] = field(default_factory=list)
    source: str = ""
    faults: list[Fault] = field(default_factory=list)
    roadside: list[RoadsideObject] = field(default_factory=list)

    def start_pose(self) -> tuple[float, float, float]:
        off = self.track.lane_offset(self.robot_lane) + self.robot_offset
        x, y, yaw = self.track.pose_at(self.robot_s, off)
        return float(x[0]), float(y[0]), float(yaw[0])


def _err(src: str, fld: str, msg: str) -> CourseError:
    return CourseError(f"{src}: field '{fld}': {msg}")


def _read_yaml(path: Path) -> dict:
    data = read_yaml(path, CourseError)
    if not isinstance(data, dict):
        raise CourseError(f"{path}: expected a mapping at the top level")
    return data


def _resolve(name_or_path: str, directory: Path) -> Path:
    p = Path(name_or_path)
    if p.suffix in (".yaml", ".yml") or p.exists() or "/" in name_or_path:
        return p
    candidate = directory / f"{name_or_path}.yaml"
    if not candidate.exists():
        known = ", ".join(sorted(f.stem for f in directory.glob("*.yaml")))
        raise CourseError(f"'{name_or_path}' is neither a file nor a shipped name (shipped: {known})")
    return candidate


def _segment(item: dict[str, Any], where: str, src: str, lane_width: float) -> tuple[float, float]:
    """Length and curvature of a validated segment; an arc needs room for its inner lane."""
    if "straight" in item:
        return float(item["straight"]), 0.0
    radius, angle = float(item["arc"]["radius"]), float(item["arc"]["angle"])
    if radius <= lane_width:
        raise _err(src, f"{where}.arc.radius",
                   f"{radius} m leaves no room for the inner lane (lane_width {lane_width} m)")
    return radius * math.radians(abs(angle)), math.copysign(1.0 / radius, angle)


def _check_closure(src: str, end: tuple[float, float, float]) -> None:
    x, y, yaw = end
    gap = math.hypot(x, y)
    dyaw = abs(wrap_angle(yaw))
    if gap > CLOSURE_POS_TOL or dyaw > CLOSURE_YAW_TOL:
        raise _err(src, "closed", f"the course does not close: end pose misses the start by {gap:.3f} m "
                   f"and {math.degrees(dyaw):.2f}° (end at x={x:.3f}, y={y:.3f}, "
                   f"yaw={math.degrees(yaw):.2f}°)")


def parse_track(data: Any, src: str) -> Track:
    validate(data, TRACK_SCHEMA, src, CourseError)
    d = with_defaults(data, TRACK_SCHEMA)
    lane_width = float(d["lane_width"])
    segments: list[Segment] = []
    x = y = yaw = s = 0.0
    for i, item in enumerate(d["segments"]):
        length, k = _segment(item, f"segments[{i}]", src, lane_width)
        seg = Segment(s, length, k, x, y, yaw)
        segments.append(seg)
        x, y, yaw = seg.end
        s += length
    if d["closed"]:
        _check_closure(src, (x, y, yaw))
    dash, gap = (float(v) for v in d["middle_dash"])
    return Track(d.get("name", Path(src).stem), lane_width, float(d["marking_width"]), (dash, gap), d["closed"],
                 segments, src)


def load_track(name_or_path: str) -> Track:
    path = _resolve(name_or_path, TRACK_DIR)
    return parse_track(_read_yaml(path), str(path))


def _obstacle(item: dict[str, Any], track: Track) -> Obstacle:
    o = with_defaults(item, OBSTACLE_SCHEMA)
    ob = Obstacle(s=float(o["s"]), lane=o["lane"], length=float(o["length"]), width=float(o["width"]),
                  height=float(o["height"]), offset=float(o["offset"]))
    x, y, yaw = track.pose_at(ob.s, track.lane_offset(ob.lane) + ob.offset)
    ob.x, ob.y, ob.yaw = float(x[0]), float(y[0]), float(yaw[0])
    return ob


def _fault(item: dict[str, Any]) -> Fault:
    return Fault(item["sensor"], float(item["start"]), float(item.get("duration", math.inf)))


def _roadside(items: list[dict[str, Any]], track: Track, src: str) -> list[RoadsideObject]:
    """The placed roadside objects; an error names the first one that is not fully off the road."""
    out = []
    for i, item in enumerate(items):
        ob = parse_roadside(item, track)
        problem = roadside_problem(track, ob)
        if problem:
            raise _err(src, f"roadside[{i}]", f"{ob.describe()}: {problem}")
        out.append(ob)
    return out


def parse_scenario(data: Any, src: str, base_dir: Path) -> Scenario:
    validate(data, SCENARIO_SCHEMA, src, CourseError)
    track_ref = data["track"]
    rel = base_dir / track_ref
    track = load_track(str(rel) if rel.suffix in (".yaml", ".yml") and rel.exists() else track_ref)
    robot = with_defaults(data.get("robot"), ROBOT_START_SCHEMA)
    obstacles = [_obstacle(item, track) for item in data.get("obstacles") or []]
    faults = [_fault(item) for item in data.get("faults") or []]
    roadside = _roadside(data.get("roadside") or [], track, src)
    return Scenario(data.get("name", Path(src).stem), track, float(robot["s"]), robot["lane"],
                    float(robot["offset"]), obstacles, src, faults, roadside)


def load_scenario(name_or_path: str) -> Scenario:
    path = _resolve(name_or_path, SCENARIO_DIR)
    return parse_scenario(_read_yaml(path), str(path), path.parent)
