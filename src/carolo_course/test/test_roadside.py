"""Roadside objects: schema errors name file and field, placement against analytic geometry, walls
without gaps, and every shipped roadside object off the road (brute force over the centre line)."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from carolo_course.roadside import OFF_ROAD_MARGIN, Block
from carolo_course.track import SCENARIO_DIR, CourseError, Track, load_scenario

SLAM_SCENARIOS = ("slam_road_only", "slam_roadside", "slam_obstacles")


def scenario(tmp_path: Path, roadside: str, track: str = "default") -> Path:
    p = tmp_path / "bad_scenario.yaml"
    p.write_text(f"track: {track}\nroadside:\n{roadside}")
    return p


@pytest.mark.parametrize(("roadside", "message"), [
    ("  - {side: left}\n", "field 'roadside[0].s': missing"),
    ("  - {s: 3, kind: tree}\n", "field 'roadside[0].kind': must be 'box', 'post' or 'wall', got 'tree'"),
    ("  - {s: 3}\n  - {s: 5, side: middle}\n", "field 'roadside[1].side': must be 'right' or 'left', got 'middle'"),
    ("  - {s: 3, distance: -0.2}\n", "field 'roadside[0].distance': must be >= 0, got -0.2"),
    ("  - {s: 3, kind: wall, length: 0}\n", "field 'roadside[0].length': must be > 0, got 0"),
    ("  - {s: 3, offset: 1.0}\n", "field 'roadside[0].offset': unknown field"),
    ("  - {s: 3, height: true}\n", "field 'roadside[0].height': expected a finite number, got True"),
])
def test_malformed_roadside_names_file_and_field(tmp_path: Path, roadside: str, message: str) -> None:
    with pytest.raises(CourseError, match=re.escape(f"bad_scenario.yaml: {message}")):
        load_scenario(str(scenario(tmp_path, roadside)))


@pytest.mark.parametrize(("roadside", "message"), [
    # on the straight: 5 cm beyond the marking is inside the 10 cm margin
    ("  - {s: 5, distance: 0.3}\n  - {s: 5, side: left, distance: 0.05}\n",
     "field 'roadside[1]': box at s=5 m, left: 0.050 m from the road edge"),
    # a long box on the inside of the 2 m curve: its chord's ends swing onto the road
    ("  - {s: 25.9, side: left, distance: 0.12, length: 1.6}\n", "field 'roadside[0]': box at s=25.9 m, left: "),
    # a wall inside the 2 m curve deeper than the curve's centre
    ("  - {s: 25.9, side: left, distance: 1.0, kind: wall, length: 2.0}\n",
     "field 'roadside[0]': wall at s=25.9 m, left: the wall reaches past the centre of the curve"),
])
def test_a_roadside_object_on_the_road_is_an_error_naming_it(tmp_path: Path, roadside: str, message: str) -> None:
    with pytest.raises(CourseError, match=re.escape(f"bad_scenario.yaml: {message}")):
        load_scenario(str(scenario(tmp_path, roadside)))


def test_an_object_beside_one_part_of_the_road_may_not_stand_on_another(tmp_path: Path) -> None:
    # inside circle10 (centre (0, 10), road from radius 9.075 to 10.925): 18.875 m from the inner
    # edge puts the box's centre 10 m beyond the circle's centre, on the opposite part of the road
    with pytest.raises(CourseError, match=re.escape("field 'roadside[0]': box at s=0 m, left: -")):
        load_scenario(str(scenario(tmp_path, "  - {s: 0, side: left, distance: 18.875}\n", "circle10")))
    sc = load_scenario(str(scenario(tmp_path, "  - {s: 0, side: left, distance: 8.0}\n", "circle10")))
    b = sc.roadside[0].blocks[0]
    assert (b.x, b.y) == pytest.approx((0.0, 0.925 + 8.0 + 0.2))  # 0.875 m short of the circle centre


def test_kinds_take_their_default_sizes_and_stand_beside_the_straight(tmp_path: Path) -> None:
    sc = load_scenario(str(scenario(tmp_path, "  - {s: 5}\n  - {s: 6, side: left, kind: post, distance: 0.5}\n"
                                               "  - {s: 8, kind: wall, distance: 0.2}\n")))
    box, post, wall = sc.roadside
    assert (box.side, box.distance, box.kind, box.length, box.width, box.height) == ("right", 0.3, "box", 0.4, 0.4, 0.4)
    assert (post.length, post.width, post.height) == (0.1, 0.1, 0.6)
    assert (wall.length, wall.width, wall.height) == (3.0, 0.1, 0.4)
    edge = 0.9 + 0.05 / 2  # the outer edge of the outer marking
    (b,), (p,) = box.blocks, post.blocks
    assert (b.x, b.y, b.yaw) == pytest.approx((5.0, -(edge + 0.3 + 0.2), 0.0))
    assert (p.x, p.y, p.yaw) == pytest.approx((6.0, edge + 0.5 + 0.05, 0.0))
    # the wall on the straight: 15 pieces of 0.2 m from x = 6.5 to 9.5, near face 0.2 m off the edge
    corners = np.vstack([blk.corners() for blk in wall.blocks])
    assert len(wall.blocks) == 15
    assert corners[:, 0].min() == pytest.approx(6.5) and corners[:, 0].max() == pytest.approx(9.5)
    assert corners[:, 1].max() == pytest.approx(-(edge + 0.2)) and corners[:, 1].min() == pytest.approx(-(edge + 0.3))


def inside_any(pts: np.ndarray, blocks: list[Block], tol: float = 1e-9) -> np.ndarray:
    """Whether each point lies in the footprint of some block (in the block's own frame)."""
    hit = np.zeros(len(pts), bool)
    for b in blocks:
        c, s = math.cos(b.yaw), math.sin(b.yaw)
        d = pts - np.array([b.x, b.y])
        along, across = d[:, 0] * c + d[:, 1] * s, -d[:, 0] * s + d[:, 1] * c
        hit |= (np.abs(along) <= b.length / 2 + tol) & (np.abs(across) <= b.width / 2 + tol)
    return hit


@pytest.mark.parametrize("side", ["right", "left"])
def test_a_wall_follows_the_curve_without_gaps(tmp_path: Path, side: str) -> None:
    """Around circle10 (radius 10 about (0, 10)): the wall's blocks cover its whole band, the outer
    and inner faces included, and stay within a sagitta of it."""
    sc = load_scenario(str(scenario(tmp_path, f"  - {{s: 10, side: {side}, kind: wall, length: 6.0, width: 0.2,"
                                              f" distance: 0.4}}\n", "circle10")))
    (wall,) = sc.roadside
    near = 10.0 + (1 if side == "right" else -1) * (0.925 + 0.4)
    far = near + (0.2 if side == "right" else -0.2)
    lo, hi = sorted((near, far))
    ang = -math.pi / 2 + (10.0 + np.linspace(-3.0, 3.0, 601)) / 10.0  # the centre line's polar angle
    sagitta = 0.25 ** 2 / (8 * lo)  # of a block's chord (at most 0.25 m) in the curve: the faces are straight
    for radius in np.linspace(lo + sagitta, hi - sagitta, 5):
        band = np.column_stack([radius * np.cos(ang), 10.0 + radius * np.sin(ang)])
        assert inside_any(band, wall.blocks).all(), radius
    corners = np.vstack([b.corners() for b in wall.blocks])
    r = np.hypot(corners[:, 0], corners[:, 1] - 10.0)
    assert r.min() >= lo - sagitta and r.max() <= hi + sagitta


def centre_line_distance(track: Track, pts: np.ndarray, step: float = 0.01) -> np.ndarray:
    """Brute force: each point's distance to the nearest of the centre-line points `step` apart."""
    s = np.arange(0.0, track.length, step)
    x, y, _ = track.pose_at(s)
    line = np.column_stack([x, y])
    return np.array([np.hypot(*(line - p).T).min() for p in pts])


def footprint_grid(b: Block, step: float = 0.02) -> np.ndarray:
    """Points covering the whole footprint (edges included) at most `step` apart."""
    u = np.linspace(-0.5, 0.5, int(math.ceil(b.length / step)) + 1) * b.length
    v = np.linspace(-0.5, 0.5, int(math.ceil(b.width / step)) + 1) * b.width
    uu, vv = (a.ravel() for a in np.meshgrid(u, v))
    c, s = math.cos(b.yaw), math.sin(b.yaw)
    return np.column_stack([b.x + uu * c - vv * s, b.y + uu * s + vv * c])


def test_every_shipped_roadside_object_stands_off_the_road() -> None:
    shipped = [load_scenario(str(p)) for p in sorted(SCENARIO_DIR.glob("*.yaml"))]
    with_roadside = [sc for sc in shipped if sc.roadside]
    assert {sc.name for sc in with_roadside} >= {"slam_roadside", "slam_obstacles"}
    for sc in with_roadside:
        tr = sc.track
        edge = tr.lane_width + tr.marking_width / 2
        for i, ob in enumerate(sc.roadside):
            pts = np.vstack([footprint_grid(b) for b in ob.blocks])
            # the nearest centre-line sample is within 5 mm of the nearest centre-line point
            assert centre_line_distance(tr, pts).min() >= edge + OFF_ROAD_MARGIN - 0.005, (sc.name, i)


def test_the_slam_scenarios_are_the_thesis_tests() -> None:
    road, roadside, obstacles = (load_scenario(n) for n in SLAM_SCENARIOS)
    assert not road.roadside and not road.obstacles
    assert not roadside.obstacles and len(obstacles.obstacles) >= 4
    assert [vars(o) | {"blocks": None} for o in roadside.roadside] == [
        vars(o) | {"blocks": None} for o in obstacles.roadside]
    objects = roadside.roadside
    assert {o.side for o in objects} == {"right", "left"} and {o.kind for o in objects} == {"box", "post", "wall"}
    for side in ("right", "left"):  # every few metres on each side, all the way round
        s = np.sort([o.s for o in objects if o.side == side])
        gaps = np.diff(np.concatenate([s, [s[0] + roadside.track.length]]))
        assert gaps.max() <= 5.0, side
