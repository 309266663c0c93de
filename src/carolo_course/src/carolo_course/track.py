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
import yaml
from carolo_course.faults import SENSORS, Fault

PKG_DIR = Path(__file__).resolve().parents[2]
TRACK_DIR = PKG_DIR / "tracks"
SCENARIO_DIR = PKG_DIR / "scenarios"

CLOSURE_POS_TOL = 0.01  # m
CLOSURE_YAW_TOL = math.radians(0.5)

TRACK_FIELDS = {"name", "lane_width", "marking_width", "middle_dash", "closed", "segments"}
SCENARIO_FIELDS = {"track", "robot", "obstacles", "name", "description", "faults"}
OBSTACLE_FIELDS = {"s", "lane", "length", "width", "height", "offset"}
LANES = {"right": -1.0, "left": 1.0}


class CourseError(ValueError):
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

    def corners(self) -> np.ndarray:
        """Footprint corners (4×2) in the world frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = self.length / 2, self.width / 2
        local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
        return local @ np.array([[c, s], [-s, c]]) + np.array([self.x, self.y])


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

    def start_pose(self) -> tuple[float, float, float]:
        off = self.track.lane_offset(self.robot_lane) + self.robot_offset
        x, y, yaw = self.track.pose_at(self.robot_s, off)
        return float(x[0]), float(y[0]), float(yaw[0])


def _err(src: str, fld: str, msg: str) -> CourseError:
    return CourseError(f"{src}: field '{fld}': {msg}")


def _number(src: str, fld: str, value: Any, positive: bool = True) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _err(src, fld, f"expected a number, got {value!r}")
    if positive and value <= 0:
        raise _err(src, fld, f"must be > 0, got {value}")
    return float(value)


def _read_yaml(path: Path) -> dict:
    try:
        data = yaml.safe_load(path.read_text())
    except FileNotFoundError as e:
        raise CourseError(f"{path}: file not found") from e
    except yaml.YAMLError as e:
        raise CourseError(f"{path}: malformed YAML: {e}") from e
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


def parse_track(data: dict, src: str) -> Track:
    unknown = set(data) - TRACK_FIELDS
    if unknown:
        raise _err(src, sorted(unknown)[0], f"unknown field (known: {', '.join(sorted(TRACK_FIELDS))})")
    for req in ("lane_width", "segments"):
        if req not in data:
            raise _err(src, req, "missing")
    lane_width = _number(src, "lane_width", data["lane_width"])
    marking_width = _number(src, "marking_width", data.get("marking_width", 0.05))
    dash = data.get("middle_dash", [0.4, 0.4])
    if not isinstance(dash, list) or len(dash) != 2:
        raise _err(src, "middle_dash", f"expected [dash, gap], got {dash!r}")
    dash_t = (_number(src, "middle_dash[0]", dash[0]), _number(src, "middle_dash[1]", dash[1]))
    closed = data.get("closed", True)
    if not isinstance(closed, bool):
        raise _err(src, "closed", f"expected true/false, got {closed!r}")
    raw = data["segments"]
    if not isinstance(raw, list) or not raw:
        raise _err(src, "segments", "expected a non-empty list")
    segments: list[Segment] = []
    x = y = yaw = s = 0.0
    for i, item in enumerate(raw):
        where = f"segments[{i}]"
        if not isinstance(item, dict) or len(item) != 1:
            raise _err(src, where, f"expected one of {{straight: L}} or {{arc: {{radius, angle}}}}, got {item!r}")
        kind, val = next(iter(item.items()))
        if kind == "straight":
            length, k = _number(src, f"{where}.straight", val), 0.0
        elif kind == "arc":
            if not isinstance(val, dict) or set(val) != {"radius", "angle"}:
                raise _err(src, f"{where}.arc", f"expected {{radius, angle}}, got {val!r}")
            radius = _number(src, f"{where}.arc.radius", val["radius"])
            angle = _number(src, f"{where}.arc.angle", val["angle"], positive=False)
            if angle == 0:
                raise _err(src, f"{where}.arc.angle", "must not be 0")
            if radius <= lane_width:
                raise _err(src, f"{where}.arc.radius",
                           f"{radius} m leaves no room for the inner lane (lane_width {lane_width} m)")
            length, k = radius * math.radians(abs(angle)), math.copysign(1.0 / radius, angle)
        else:
            raise _err(src, where, f"unknown segment type '{kind}' (straight, arc)")
        seg = Segment(s, length, k, x, y, yaw)
        segments.append(seg)
        x, y, yaw = seg.end
        s += length
    if closed:
        gap = math.hypot(x, y)
        dyaw = abs(math.remainder(yaw, 2 * math.pi))
        if gap > CLOSURE_POS_TOL or dyaw > CLOSURE_YAW_TOL:
            raise _err(src, "closed", f"the course does not close: end pose misses the start by {gap:.3f} m "
                       f"and {math.degrees(dyaw):.2f}° (end at x={x:.3f}, y={y:.3f}, "
                       f"yaw={math.degrees(yaw):.2f}°)")
    return Track(str(data.get("name", Path(src).stem)), lane_width, marking_width, dash_t, closed,
                 segments, src)


def load_track(name_or_path: str) -> Track:
    path = _resolve(name_or_path, TRACK_DIR)
    return parse_track(_read_yaml(path), str(path))


def parse_scenario(data: dict, src: str, base_dir: Path) -> Scenario:
    unknown = set(data) - SCENARIO_FIELDS
    if unknown:
        raise _err(src, sorted(unknown)[0], f"unknown field (known: {', '.join(sorted(SCENARIO_FIELDS))})")
    if "track" not in data:
        raise _err(src, "track", "missing")
    track_ref = str(data["track"])
    rel = base_dir / track_ref
    track = load_track(str(rel) if rel.suffix in (".yaml", ".yml") and rel.exists() else track_ref)
    robot = data.get("robot", {}) or {}
    if not isinstance(robot, dict) or set(robot) - {"s", "lane", "offset"}:
        raise _err(src, "robot", f"expected {{s, lane, offset}}, got {robot!r}")
    lane = robot.get("lane", "right")
    if lane not in LANES:
        raise _err(src, "robot.lane", f"expected right|left, got {lane!r}")
    robot_s = _number(src, "robot.s", robot.get("s", 0.0), positive=False)
    robot_off = _number(src, "robot.offset", robot.get("offset", 0.0), positive=False)
    obstacles: list[Obstacle] = []
    for i, ob in enumerate(data.get("obstacles", []) or []):
        where = f"obstacles[{i}]"
        if not isinstance(ob, dict):
            raise _err(src, where, f"expected a mapping, got {ob!r}")
        unknown = set(ob) - OBSTACLE_FIELDS
        if unknown:
            raise _err(src, f"{where}.{sorted(unknown)[0]}", "unknown field")
        if "s" not in ob:
            raise _err(src, f"{where}.s", "missing")
        olane = ob.get("lane", "right")
        if olane not in LANES:
            raise _err(src, f"{where}.lane", f"expected right|left, got {olane!r}")
        o = Obstacle(
            s=_number(src, f"{where}.s", ob["s"], positive=False), lane=olane,
            length=_number(src, f"{where}.length", ob.get("length", 0.4)),
            width=_number(src, f"{where}.width", ob.get("width", 0.3)),
            height=_number(src, f"{where}.height", ob.get("height", 0.3)),
            offset=_number(src, f"{where}.offset", ob.get("offset", 0.0), positive=False),
        )
        x, y, yaw = track.pose_at(o.s, track.lane_offset(o.lane) + o.offset)
        o.x, o.y, o.yaw = float(x[0]), float(y[0]), float(yaw[0])
        obstacles.append(o)
    faults = _parse_faults(src, data.get("faults", []) or [])
    return Scenario(str(data.get("name", Path(src).stem)), track, robot_s, lane, robot_off, obstacles, src, faults)


def _parse_faults(src: str, items: Any) -> list[Fault]:
    if not isinstance(items, list):
        raise _err(src, "faults", f"expected a list, got {items!r}")
    out = []
    for i, f in enumerate(items):
        where = f"faults[{i}]"
        if not isinstance(f, dict):
            raise _err(src, where, f"expected a mapping, got {f!r}")
        unknown = set(f) - {"sensor", "start", "duration"}
        if unknown:
            raise _err(src, f"{where}.{sorted(unknown)[0]}", "unknown field (known: duration, sensor, start)")
        if f.get("sensor") not in SENSORS:
            raise _err(src, f"{where}.sensor", f"expected one of {', '.join(SENSORS)}, got {f.get('sensor')!r}")
        if "start" not in f:
            raise _err(src, f"{where}.start", "missing")
        start = _number(src, f"{where}.start", f["start"], positive=False)
        duration = _number(src, f"{where}.duration", f["duration"]) if "duration" in f else math.inf
        out.append(Fault(f["sensor"], start, duration))
    return out


def load_scenario(name_or_path: str) -> Scenario:
    path = _resolve(name_or_path, SCENARIO_DIR)
    return parse_scenario(_read_yaml(path), str(path), path.parent)
