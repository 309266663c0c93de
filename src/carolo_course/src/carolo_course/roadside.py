"""Roadside objects: boxes, posts and walls standing beside the road (the SLAM tests' landmarks).

An object is placed by the arc length `s` of its centre, the `side` of the road and its `distance`
from the road edge: the outer edge of the outer marking (lane_width + marking_width / 2 from the
centre line) to the object's near face. A box or a post is one block aligned with the road at s; a
wall covers the centre-line arc lengths s ± length / 2 and follows the curve as a chain of short
blocks (`WALL_PIECE` of centre line each). Every block must lie off the road: each point of its
footprint's outline at least `OFF_ROAD_MARGIN` beyond the outer marking's edge of the whole course
(the nearest part of the road, which in a hairpin need not be the part the object stands beside).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from carolo_course.schema import Schema

if TYPE_CHECKING:
    from carolo_course.track import Track

SIDES = {"right": -1.0, "left": 1.0}
KIND_SIZES = {  # m: length along the road, width across it, height (the defaults of each kind)
    "box": {"length": 0.4, "width": 0.4, "height": 0.4},
    "post": {"length": 0.1, "width": 0.1, "height": 0.6},
    "wall": {"length": 3.0, "width": 0.1, "height": 0.4},
}
OFF_ROAD_MARGIN = 0.1  # m beyond the outer marking's edge that a roadside object keeps free
WALL_PIECE = 0.2       # m of centre line per block of a wall
OUTLINE_STEP = 0.02    # m between the checked points of a footprint's outline

POSITIVE: Schema = {"type": "number", "exclusiveMinimum": 0}
ROADSIDE_SCHEMA: Schema = {
    "type": "object", "additionalProperties": False, "required": ["s"],
    "properties": {
        "s": {"type": "number", "description": "m of arc length of its centre"},
        "side": {"enum": list(SIDES), "default": "right"},
        "distance": {"type": "number", "minimum": 0, "default": 0.3,
                     "description": "m from the outer edge of the outer marking to its near face"},
        "kind": {"enum": list(KIND_SIZES), "default": "box"},
        "length": {**POSITIVE, "description": "m along the road (a wall: of centre-line arc length)"},
        "width": {**POSITIVE, "description": "m across the road"},
        "height": POSITIVE,
    },
    # the sizes default by kind; a missing kind is a box
    "allOf": [{"if": {"properties": {"kind": {"const": kind}}, **({} if kind == "box" else {"required": ["kind"]})},
               "then": {"properties": {k: {"default": v} for k, v in sizes.items()}}}
              for kind, sizes in KIND_SIZES.items()],
}


def roadside_defaults(kind: str) -> dict[str, Any]:
    """The schema's defaults of an object of this kind (side, distance and its sizes)."""
    out = {k: p["default"] for k, p in ROADSIDE_SCHEMA["properties"].items() if "default" in p}
    for rule in ROADSIDE_SCHEMA["allOf"]:
        if rule["if"]["properties"]["kind"]["const"] == kind:
            out.update({k: p["default"] for k, p in rule["then"]["properties"].items()})
    return out


@dataclass(frozen=True)
class Block:
    """A static box on the ground: centre x, y, heading yaw, and its size."""

    x: float
    y: float
    yaw: float
    length: float
    width: float
    height: float

    def corners(self) -> np.ndarray:
        """Footprint corners (4×2) in the world frame, counter-clockwise."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hl, hw = self.length / 2, self.width / 2
        local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
        return local @ np.array([[c, s], [-s, c]]) + np.array([self.x, self.y])

    def outline(self, step: float = OUTLINE_STEP) -> np.ndarray:
        """Points (N×2) along the footprint's edges at most `step` apart, corners included."""
        corners = self.corners()
        pts = []
        for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
            n = max(1, int(math.ceil(float(np.linalg.norm(b - a)) / step)))
            t = np.arange(n)[:, None] / n
            pts.append(a + t * (b - a))
        return np.vstack(pts)


@dataclass
class RoadsideObject:
    s: float
    side: str
    distance: float
    kind: str
    length: float
    width: float
    height: float
    blocks: list[Block] = field(default_factory=list)

    def describe(self) -> str:
        return f"{self.kind} at s={self.s:g} m, {self.side}"


def _centre_offset(track: Track, ob: RoadsideObject) -> float:
    """Signed left offset of the object's centre line from the road's centre line."""
    edge = track.lane_width + track.marking_width / 2
    return SIDES[ob.side] * (edge + ob.distance + ob.width / 2)


def _wall_blocks(track: Track, ob: RoadsideObject, offset: float) -> list[Block]:
    """Chords of the wall's centre line, each lengthened by width·tan(turn/2) at both ends so that
    neighbours close the wedge between them on the outer face of a curve."""
    n = max(1, int(math.ceil(ob.length / WALL_PIECE - 1e-9)))
    s = ob.s - ob.length / 2 + np.linspace(0.0, ob.length, n + 1)
    x, y, yaw = track.pose_at(s, offset)
    blocks = []
    for i in range(n):
        chord = math.hypot(x[i + 1] - x[i], y[i + 1] - y[i])
        turn = abs(math.remainder(float(yaw[i + 1] - yaw[i]), 2 * math.pi))
        blocks.append(Block(float(x[i] + x[i + 1]) / 2, float(y[i] + y[i + 1]) / 2,
                            math.atan2(y[i + 1] - y[i], x[i + 1] - x[i]),
                            chord + ob.width * math.tan(turn / 2), ob.width, ob.height))
    return blocks


def place(track: Track, ob: RoadsideObject) -> list[Block]:
    offset = _centre_offset(track, ob)
    if ob.kind == "wall":
        return _wall_blocks(track, ob, offset)
    x, y, yaw = track.pose_at(ob.s, offset)
    return [Block(float(x[0]), float(y[0]), float(yaw[0]), ob.length, ob.width, ob.height)]


def road_clearance(track: Track, blocks: list[Block]) -> float:
    """m between the objects' footprints and the outer edge of the road's outer marking, anywhere
    on the course (negative: on the road); from the outlines, at most OUTLINE_STEP apart."""
    pts = np.vstack([b.outline() for b in blocks])
    _, off = track.project(pts[:, 0], pts[:, 1])
    return float(np.abs(off).min() - (track.lane_width + track.marking_width / 2))


def crosses_curve_centre(track: Track, ob: RoadsideObject) -> bool:
    """A wall on the inside of a curve tighter than its own offset would fold over itself."""
    if ob.kind != "wall":
        return False
    s = ob.s - ob.length / 2 + np.linspace(0.0, ob.length, 4 * int(math.ceil(ob.length / WALL_PIECE)) + 1)
    far_side = _centre_offset(track, ob) + SIDES[ob.side] * ob.width / 2
    return bool(np.any(track.curvature_at(s) * far_side >= 1.0))


def roadside_problem(track: Track, ob: RoadsideObject) -> str | None:
    """Why the object may not stand where it is, or None."""
    if crosses_curve_centre(track, ob):
        return "the wall reaches past the centre of the curve it stands inside"
    clearance = road_clearance(track, ob.blocks)
    if clearance < OFF_ROAD_MARGIN - 1e-9:
        return (f"{clearance:.3f} m from the road edge (the outer marking) at its closest, needs at least "
                f"{OFF_ROAD_MARGIN} m: roadside objects stand off the road")
    return None


def parse_roadside(item: dict[str, Any], track: Track) -> RoadsideObject:
    """A validated `roadside` item with its blocks placed (not yet checked against the road)."""
    d = {**roadside_defaults(item.get("kind", "box")), **item}
    ob = RoadsideObject(float(d["s"]), d["side"], float(d["distance"]), d["kind"], float(d["length"]),
                        float(d["width"]), float(d["height"]))
    ob.blocks = place(track, ob)
    return ob
