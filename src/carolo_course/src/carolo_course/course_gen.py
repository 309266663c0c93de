"""Random, valid Carolo-style courses and obstacle scenarios (ROS-free).

A course is a closed loop starting with a straight at the origin (where the robot starts). Its arcs
turn by exactly ±360° in total: "main" curves in the loop's direction plus one or two "counter"
curves, each placed right after a main curve with at most a short straight between them (an
S-bend). Straights between the arcs get random lengths except two, whose lengths are solved from the
2×2 linear system that makes the end position meet the start (the end position is linear in the
straight lengths because the headings only depend on the arcs). Candidates are rejected and redrawn
until the length, a tight and a wide curve, and the clearance between non-adjacent parts of the road
all hold.

Clearance rule: two centre-line points at least `s_min` apart along the loop must be at least
D = 2·lane_width + margin apart. By Schur's comparison theorem a curve whose curvature is at most
1/R_min has a chord of at least 2·R_min·sin(Δs / (2·R_min)) for Δs ≤ π·R_min, so with
s_min = 2·R_min·asin(D / (2·R_min)) the rule can only fail where the road really comes back to
itself (never inside one curve of the allowed radii), and where it holds the two road bands keep
`margin` of off-road between them.

Obstacle rule (see `passable` and `ScenarioParams.min_right_radius`): the robot passes an obstacle
on the other lane, so the free corridor between the obstacle footprint (its edges sampled, which in
a curve includes the bulge of the chord faces) and the far road border must take the robot's swept
width (a disc robot sweeps its diameter on any path, a differential drive has no minimum turning
radius) plus clearances, and the footprint must lie inside its own lane. For the ArloBot
(0.449 m) and obstacles of at most 0.35 m width this corridor is ≈ 1.15 m even on the inner lane
of a 2 m curve, so passing a right-lane obstacle is physically possible on every allowed radius
(the oracle driver passes such obstacles in 2 m curves in the simulator without contact). Hence
right-lane obstacles are allowed in tight curves by default; `min_right_radius` (e.g. 2.5 m)
keeps them out of curves tighter than that as a policy, for runs that should avoid that case.

Harder cases (options; the defaults give the courses they always gave, seed for seed):
- `CourseParams.min_radius` down to 1.5 m. The lane width stays 0.9 m, so the right lane of a
  1.5 m curve has 1.95 m radius in a left curve and 1.05 m in a right one, and the inner road edge
  (marking outside) 0.575 m. The clearance rule still holds: D = 2.8 m < 2·1.5 m, so
  s_min = 3·asin(2.8 / 3) ≈ 3.61 m, and no curve of the allowed radii brings two points that far
  apart along the loop closer than D; the passability rule samples each footprint, so an
  obstacle that a 1.5 m curve leaves no corridor beside is refused as before.
- `CourseParams.s_bend_gap = (0, 0)` (`tight_s_bends()`): every S-bend without a straight between
  its two curves.
- `ScenarioParams.placement = "curves"`: every obstacle in a curve (its centre on an arc) or right
  after one (its footprint on the straight, a curve ending at most `after_curve` m behind it),
  both kinds if there are at least two obstacles.
- `ScenarioParams.slalom_spacing > 0`: the obstacles form one slalom, lanes alternating from the
  right lane, each `slalom_spacing` (rounded up to the s grid) after the previous one; the slalom's
  own spacing replaces `min_spacing`.
- `random_roadside`: roadside objects (see carolo_course.roadside) off the road, on both sides.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from carolo_course.geometry import wrap_angle
from carolo_course.roadside import KIND_SIZES, SIDES, parse_roadside, roadside_problem
from carolo_course.track import Track, parse_track

LANE_MODES = ("right", "left", "mixed")
PLACEMENTS = ("anywhere", "curves")


@dataclass(frozen=True)
class CourseParams:
    """Shape of the generated courses; the defaults follow Carolo-Cup-like courses."""

    lane_width: float = 0.9            # m, each lane
    marking_width: float = 0.05        # m
    middle_dash: tuple[float, float] = (0.4, 0.4)
    min_length: float = 35.0           # m, total centre-line length
    max_length: float = 80.0
    min_radius: float = 2.0            # m, centre line (right lane inner edge at 2.0 - 0.9 m in right curves)
    max_radius: float = 8.0
    tight_radius: float = 3.0          # at least one curve with a radius of at most this
    wide_radius: float = 5.0           # and at least one of at least this
    radius_step: float = 0.25          # radii are multiples of this
    angle_step: int = 15               # deg, arc angles are multiples of this
    min_arc_angle: int = 30            # deg
    max_arc_angle: int = 180
    max_counter_angle: int = 120       # deg, curves against the loop's direction (the S-bends)
    max_counter_curves: int = 2
    max_main_curves: int = 7
    start_straight: tuple[float, float] = (3.0, 10.0)  # m, the first straight (robot start); also the
    #                                                    "straight of at least 3 m" the course must have
    straight: tuple[float, float] = (0.5, 6.0)        # m, other straights between curves
    p_no_straight: float = 0.3         # chance that two curves follow each other directly
    s_bend_gap: tuple[float, float] = (0.0, 1.0)      # m, straight inside an S-bend (0: none)
    min_closing_straight: float = 0.5  # m, the two solved straights
    max_closing_straight: float = 15.0
    min_closing_angle: float = 30.0    # deg, between the headings of the two solved straights
    clearance_margin: float = 1.0      # m of off-road between non-adjacent parts of the road
    sample_step: float = 0.1           # m, centre-line sampling of the clearance check
    max_tries: int = 5000


def tight_s_bends(p: CourseParams) -> CourseParams:
    """The course parameters with every S-bend's two curves joined directly (no straight between)."""
    return replace(p, s_bend_gap=(0.0, 0.0))


@dataclass(frozen=True)
class RoadsideParams:
    distance: tuple[float, float] = (0.2, 0.8)     # m from the road edge, multiples of 0.05
    wall_length: tuple[float, float] = (1.0, 3.0)  # m, multiples of 0.5
    gap: float = 1.0                               # m along s between objects on the same side
    max_tries: int = 200                           # per object


@dataclass(frozen=True)
class ScenarioParams:
    robot_s: float = 0.0
    robot_lane: str = "right"
    min_spacing: float = 4.0           # m along s between obstacle centres (cyclic)
    start_clear: float = 3.0           # m after the robot's start without obstacles (footprint edge)
    behind_clear: float = 1.0          # m behind the robot's start without obstacles
    length: tuple[float, float] = (0.3, 0.5)  # m, along the lane
    width: tuple[float, float] = (0.25, 0.35)
    height: tuple[float, float] = (0.2, 0.3)
    min_right_radius: float = 0.0      # m, no right-lane obstacle where the centre radius is smaller
    #                                    (0: none excluded; passing is possible on every radius >= 2 m)
    curve_window: float = 0.5          # m before/after the footprint in which that radius counts
    placement: str = "anywhere"        # "anywhere": on straights and in curves; "curves": in and right after curves
    after_curve: float = 1.0           # m, "right after a curve": at most this from the curve's end to the footprint
    slalom_spacing: float = 0.0        # m between the obstacles of a slalom (0: no slalom)
    robot_width: float = 0.449         # m, swept width of the robot (ArloBot: base diameter)
    pass_clearance: float = 0.05       # m, each side of the robot when passing
    s_step: float = 0.05               # m, grid of obstacle positions
    max_tries: int = 200


# ---------------------------------------------------------------------------------------------
# courses


def _round_to(x: float, step: float) -> float:
    return round(round(x / step) * step, 6)


def _heading_unit(h: float) -> np.ndarray:
    return np.array([math.cos(h), math.sin(h)])


def _arc_displacement(h: float, radius: float, angle_deg: float) -> np.ndarray:
    k = math.copysign(1.0 / radius, angle_deg)
    h1 = h + math.radians(angle_deg)
    return np.array([(math.sin(h1) - math.sin(h)) / k, -(math.cos(h1) - math.cos(h)) / k])


def _split_angle(rng: np.random.Generator, total: int, n: int, lo: int, hi: int, step: int) -> list[int] | None:
    """n multiples of `step` in [lo, hi] summing to `total`, or None if that is impossible."""
    units, ulo, uhi = total // step, lo // step, hi // step
    if not n * ulo <= units <= n * uhi:
        return None
    parts = [ulo] * n
    for _ in range(units - n * ulo):
        free = [i for i in range(n) if parts[i] < uhi]
        parts[free[int(rng.integers(len(free)))]] += 1
    return [p * step for p in parts]


def _random_radius(rng: np.random.Generator, lo: float, hi: float, step: float) -> float:
    # skewed towards tight curves so that the course stays within its length range
    return min(hi, max(lo, _round_to(lo + (hi - lo) * rng.random() ** 2, step)))


def _random_arcs(rng: np.random.Generator, p: CourseParams) -> list[tuple[float, int]] | None:
    """(radius, signed angle deg) in driving order; the angles sum to ±360."""
    direction = 1 if rng.random() < 0.5 else -1
    n_counter = int(rng.integers(1, p.max_counter_curves + 1))
    counter = _split_angle(rng, int(rng.integers(p.min_arc_angle // p.angle_step,
                                                  n_counter * p.max_counter_angle // p.angle_step + 1))
                           * p.angle_step, n_counter, p.min_arc_angle, p.max_counter_angle, p.angle_step)
    if counter is None:
        return None
    main_total = 360 + sum(counter)
    n_lo = max(2, math.ceil(main_total / p.max_arc_angle))
    if n_lo > p.max_main_curves:
        return None
    main = _split_angle(rng, main_total, int(rng.integers(n_lo, p.max_main_curves + 1)),
                        p.min_arc_angle, p.max_arc_angle, p.angle_step)
    if main is None:
        return None
    rng.shuffle(main)
    radii = [_random_radius(rng, p.min_radius, p.max_radius, p.radius_step) for _ in main + counter]
    radii[0] = _random_radius(rng, p.min_radius, p.tight_radius, p.radius_step)
    radii[1] = _round_to(rng.uniform(p.wide_radius, p.max_radius), p.radius_step)
    order = [(r, direction * a) for r, a in zip(radii[:len(main)], main, strict=True)]
    order = [order[i] for i in rng.permutation(len(order))]
    for r, a in zip(radii[len(main):], counter, strict=True):
        # right after a main curve (an S-bend), never right after another counter curve
        spots = [i + 1 for i in range(len(order)) if order[i][1] * direction > 0]
        order.insert(spots[int(rng.integers(len(spots)))], (r, -direction * a))
    return order


def _straight_lengths(rng: np.random.Generator, arcs: list[tuple[float, int]], p: CourseParams) -> list[float]:
    """Straight i comes before arc i; straight 0 is the start straight."""
    out = [_round_to(rng.uniform(*p.start_straight), 0.1)]
    for i in range(1, len(arcs)):
        if arcs[i][1] * arcs[0][1] < 0:  # a counter curve: the S-bend after a main curve
            gap = rng.uniform(*p.s_bend_gap)
            out.append(0.0 if gap < 0.3 else _round_to(gap, 0.1))
        elif rng.random() < p.p_no_straight:
            out.append(0.0)
        else:
            out.append(_round_to(rng.uniform(*p.straight), 0.1))
    return out


def _close(rng: np.random.Generator, arcs: list[tuple[float, int]], straights: list[float],
           p: CourseParams) -> list[float] | None:
    """Replace two straights (not the start straight, not inside an S-bend) by the lengths that
    close the loop exactly; None if no pair gives lengths within the limits."""
    headings, h = [], 0.0
    end = np.zeros(2)
    for (r, a), length in zip(arcs, straights, strict=True):
        headings.append(h)
        end += length * _heading_unit(h) + _arc_displacement(h, r, a)
        h += math.radians(a)
    free = [i for i in range(1, len(arcs)) if arcs[i][1] * arcs[0][1] > 0]  # not into a counter curve
    options = []
    for ii, i in enumerate(free):
        for j in free[ii + 1:]:
            if abs(math.sin(headings[i] - headings[j])) < math.sin(math.radians(p.min_closing_angle)):
                continue
            rest = end - straights[i] * _heading_unit(headings[i]) - straights[j] * _heading_unit(headings[j])
            m = np.column_stack([_heading_unit(headings[i]), _heading_unit(headings[j])])
            li, lj = np.linalg.solve(m, -rest)
            if all(p.min_closing_straight <= v <= p.max_closing_straight for v in (li, lj)):
                options.append((i, j, float(li), float(lj)))
    if not options:
        return None
    i, j, li, lj = options[int(rng.integers(len(options)))]
    out = list(straights)
    out[i], out[j] = li, lj
    return out


def track_dict(segments: list[dict], p: CourseParams, name: str = "random") -> dict:
    return {"name": name, "lane_width": p.lane_width, "marking_width": p.marking_width,
            "middle_dash": list(p.middle_dash), "closed": True, "segments": segments}


def _segments(arcs: list[tuple[float, int]], straights: list[float]) -> list[dict]:
    segs: list[dict] = []
    for (r, a), length in zip(arcs, straights, strict=True):
        if length > 0:
            segs.append({"straight": length})
        segs.append({"arc": {"radius": r, "angle": a}})
    return segs


def separation_min_ds(lane_width: float, margin: float, min_radius: float) -> float:
    """Arc length beyond which two centre-line points must keep 2·lane_width + margin apart."""
    d = 2 * lane_width + margin
    if d >= 2 * min_radius:
        return math.pi * min_radius
    return 2 * min_radius * math.asin(d / (2 * min_radius))


def min_separation(track: Track, min_ds: float, step: float = 0.1) -> float:
    """Smallest distance between sampled centre-line points that are at least min_ds apart along s
    (cyclically on a closed course); inf if there are no such pairs."""
    n = max(2, int(math.ceil(track.length / step)))
    s = np.arange(n) * (track.length / n)
    x, y, _ = track.pose_at(s)
    d = np.hypot(x[:, None] - x[None, :], y[:, None] - y[None, :])
    ds = np.abs(s[:, None] - s[None, :])
    if track.closed:
        ds = np.minimum(ds, track.length - ds)
    far = ds >= min_ds
    return float(d[far].min()) if far.any() else math.inf


def course_problems(track: Track, p: CourseParams) -> list[str]:
    """Why a course breaks the generator's rules (empty if it is valid)."""
    problems = []
    if not p.min_length <= track.length <= p.max_length:
        problems.append(f"length {track.length:.2f} m outside [{p.min_length}, {p.max_length}]")
    radii = [1 / abs(seg.curvature) for seg in track.segments if seg.curvature]
    if not radii or min(radii) < p.min_radius - 1e-9 or max(radii) > p.max_radius + 1e-9:
        problems.append(f"radii {radii} outside [{p.min_radius}, {p.max_radius}]")
    elif min(radii) > p.tight_radius or max(radii) < p.wide_radius:
        problems.append(f"no curve with radius <= {p.tight_radius} m or none >= {p.wide_radius} m")
    if not (any(seg.curvature > 0 for seg in track.segments) and any(seg.curvature < 0 for seg in track.segments)):
        problems.append("needs left and right curves")
    if max((seg.length for seg in track.segments if seg.curvature == 0), default=0.0) < p.start_straight[0]:
        problems.append(f"no straight of at least {p.start_straight[0]} m")
    x, y, yaw = track.segments[-1].end
    if math.hypot(x, y) > 1e-6 or abs(wrap_angle(yaw)) > 1e-9:
        problems.append(f"does not close: end ({x:.3g}, {y:.3g}, {yaw:.3g})")
    if not problems:
        need = 2 * p.lane_width + p.clearance_margin
        got = min_separation(track, separation_min_ds(p.lane_width, p.clearance_margin, p.min_radius),
                             p.sample_step)
        if got < need:
            problems.append(f"road comes within {got:.2f} m of itself (needs {need:.2f} m)")
    return problems


def random_track(rng: np.random.Generator, params: CourseParams | None = None, name: str = "random") -> dict:
    """A closed course as a track-file mapping (see carolo_course.track). Raises RuntimeError if no
    valid course was found within params.max_tries candidates."""
    p = params or CourseParams()
    for _ in range(p.max_tries):
        arcs = _random_arcs(rng, p)
        if arcs is None:
            continue
        straights = _close(rng, arcs, _straight_lengths(rng, arcs, p), p)
        if straights is None:
            continue
        data = track_dict(_segments(arcs, straights), p, name)
        if not course_problems(parse_track(data, f"<{name}>"), p):
            return data
    raise RuntimeError(f"no valid course in {p.max_tries} candidates; relax the CourseParams")


# ---------------------------------------------------------------------------------------------
# obstacles


def _footprint_offsets(track: Track, s: np.ndarray, lane: str, length: float, width: float) -> np.ndarray:
    """Signed left offsets (n_s × m) of points along the edges of obstacle footprints centred on the
    lane at arc lengths s (the edge points, not only the corners: a chord face bulges in a curve)."""
    x0, y0, yaw = track.pose_at(s, track.lane_offset(lane))
    t = np.linspace(-0.5, 0.5, 11)
    local = np.vstack([np.column_stack([t * length, np.full_like(t, w * width)]) for w in (-0.5, 0.5)]
                      + [np.column_stack([np.full_like(t, e * length), t * width]) for e in (-0.5, 0.5)])
    c, si = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    px = x0[:, None] + local[None, :, 0] * c - local[None, :, 1] * si
    py = y0[:, None] + local[None, :, 0] * si + local[None, :, 1] * c
    _, off = track.project(px.ravel(), py.ravel())
    return off.reshape(px.shape)


def _passable_mask(track: Track, s: np.ndarray, lane: str, length: float, width: float,
                   q: ScenarioParams) -> np.ndarray:
    if s.size == 0:
        return np.zeros(0, dtype=bool)
    off = _footprint_offsets(track, s, lane, length, width)
    w, m = track.lane_width, track.marking_width / 2
    lo, hi = off.min(axis=1), off.max(axis=1)
    if lane == "right":
        inside = (lo >= -w + m) & (hi <= -m)
        corridor = (w - m) - hi
    else:
        inside = (lo >= m) & (hi <= w - m)
        corridor = lo - (-w + m)
    return inside & (corridor >= q.robot_width + 2 * q.pass_clearance)


def passable(track: Track, s: float, lane: str, length: float, width: float, q: ScenarioParams) -> bool:
    """The footprint lies within its lane (inside the markings) and the other lane leaves a corridor
    for the robot's swept width plus clearance on both sides."""
    return bool(_passable_mask(track, np.array([float(s)]), lane, length, width, q)[0])


def _cyclic(d: np.ndarray | float, length: float) -> np.ndarray:
    return np.abs(np.remainder(np.asarray(d) + length / 2, length) - length / 2)


def _candidates(track: Track, lane: str, length: float, width: float, q: ScenarioParams) -> np.ndarray:
    n = int(track.length / q.s_step)
    s = np.round(np.arange(n) * q.s_step, 6)
    ahead = np.remainder(s - q.robot_s, track.length)
    s = s[(ahead - length / 2 >= q.start_clear) & (ahead + length / 2 <= track.length - q.behind_clear)]
    if lane == "right" and q.min_right_radius > 0:
        half = length / 2 + q.curve_window
        k = np.abs(track.curvature_at((s[:, None] + np.linspace(-half, half, 21)[None, :]).ravel()))
        s = s[k.reshape(s.size, -1).max(axis=1) * q.min_right_radius <= 1.0 + 1e-12]
    return s[_passable_mask(track, s, lane, length, width, q)]


def _both_then_random(rng: np.random.Generator, n: int, options: tuple[str, str]) -> list[str]:
    """n random choices in random order, containing both options if n >= 2."""
    out = [options[i] for i in rng.permutation(2)][:n] + [options[int(rng.integers(2))] for _ in range(n - 2)]
    return [out[i] for i in rng.permutation(n)]


def _lanes(rng: np.random.Generator, n: int, mode: str) -> list[str]:
    if mode not in LANE_MODES:
        raise ValueError(f"lane must be one of {', '.join(LANE_MODES)}, got {mode!r}")
    if mode != "mixed":
        return [mode] * n
    return _both_then_random(rng, n, ("right", "left"))


def _after_curve_mask(track: Track, s: np.ndarray, length: float, q: ScenarioParams) -> np.ndarray:
    """Footprints centred at s that stand on a straight with a curve ending at most q.after_curve
    behind their rear edge."""
    half = length / 2
    on_straight = np.abs(track.curvature_at(np.concatenate([s - half, s, s + half]))).reshape(3, -1).max(axis=0) == 0
    behind = s[:, None] - half - np.linspace(0.0, q.after_curve, 21)[None, :]
    curve_behind = (track.curvature_at(behind.ravel()).reshape(behind.shape) != 0).any(axis=1)
    return on_straight & curve_behind


def _pool(track: Track, cand: np.ndarray, kind: str, length: float, q: ScenarioParams) -> np.ndarray:
    """The candidates for an obstacle of this kind. "straight" and "curve" (the default placement)
    fall back to the other if there is none; "in_curve" and "after_curve" do not."""
    curved = track.curvature_at(cand) != 0
    if kind == "in_curve":
        return cand[curved]
    if kind == "after_curve":
        return cand[_after_curve_mask(track, cand, length, q)]
    return cand[curved] if kind == "curve" and curved.any() else cand[~curved] if (~curved).any() else cand


def _dims(rng: np.random.Generator, q: ScenarioParams) -> dict[str, float]:
    return {k: round(float(rng.uniform(*getattr(q, k))), 2) for k in ("length", "width", "height")}


def _scenario_dict(tr: Track, q: ScenarioParams, track_ref: str, placed: list[dict]) -> dict:
    placed.sort(key=lambda o: o["s"])
    return {"name": tr.name, "track": track_ref, "robot": {"s": q.robot_s, "lane": q.robot_lane}, "obstacles": placed}


def _spread(rng: np.random.Generator, tr: Track, lanes: list[str], q: ScenarioParams) -> list[dict] | None:
    """One try at obstacles at least min_spacing apart, of the placement's kinds."""
    options = ("in_curve", "after_curve") if q.placement == "curves" else ("straight", "curve")
    placed: list[dict] = []
    for olane, kind in zip(lanes, _both_then_random(rng, len(lanes), options), strict=True):
        dims = _dims(rng, q)
        cand = _candidates(tr, olane, dims["length"], dims["width"], q)
        if placed and cand.size:
            taken = np.array([o["s"] for o in placed])
            cand = cand[_cyclic(cand[:, None] - taken[None, :], tr.length).min(axis=1) >= q.min_spacing]
        pick = _pool(tr, cand, kind, dims["length"], q) if cand.size else cand
        if not pick.size:
            return None
        placed.append({"s": float(pick[int(rng.integers(pick.size))]), "lane": olane, **dims})
    return placed


def slalom_lanes(n: int) -> list[str]:
    return ["right" if i % 2 == 0 else "left" for i in range(n)]


def _slalom(rng: np.random.Generator, tr: Track, n: int, q: ScenarioParams) -> list[dict] | None:
    """One try at a slalom: n obstacles of alternating lanes (the first on the right), each
    slalom_spacing (rounded up to the s grid) after the previous; the first at a random start
    where every one of them is a valid position."""
    step = int(math.ceil(q.slalom_spacing / q.s_step - 1e-9))
    lanes = slalom_lanes(n)
    dims = [_dims(rng, q) for _ in lanes]
    n_grid = int(tr.length / q.s_step)
    valid = np.ones(n_grid, bool)
    for i, (olane, d) in enumerate(zip(lanes, dims, strict=True)):
        ok = np.zeros(n_grid + i * step, bool)
        ok[np.round(_candidates(tr, olane, d["length"], d["width"], q) / q.s_step).astype(int)] = True
        valid &= ok[i * step:i * step + n_grid]
    starts = np.nonzero(valid)[0]
    if not starts.size:
        return None
    first = int(starts[int(rng.integers(starts.size))])
    return [{"s": round((first + i * step) * q.s_step, 6), "lane": olane, **d}
            for i, (olane, d) in enumerate(zip(lanes, dims, strict=True))]


def random_scenario(rng: np.random.Generator, track: dict | Track, n_obstacles: int, lane: str = "right",
                    params: ScenarioParams | None = None, track_ref: str = "track.yaml") -> dict:
    """A scenario mapping with n_obstacles on `lane` (right|left|mixed: both lanes), on straights
    and in curves (or in and right after curves: q.placement "curves"), at least min_spacing apart
    along s and clear of the robot's start; with q.slalom_spacing > 0, one slalom instead (the
    lanes alternate whatever `lane` says)."""
    q = params or ScenarioParams()
    if q.placement not in PLACEMENTS:
        raise ValueError(f"placement must be one of {', '.join(PLACEMENTS)}, got {q.placement!r}")
    if q.slalom_spacing < 0 or (q.slalom_spacing > 0 and q.placement != "anywhere"):
        raise ValueError("a slalom needs slalom_spacing > 0 and places its obstacles itself (placement 'anywhere')")
    tr = track if isinstance(track, Track) else parse_track(track, "<generated>")
    lanes = _lanes(rng, n_obstacles, lane)
    for _ in range(q.max_tries):
        placed = _slalom(rng, tr, n_obstacles, q) if q.slalom_spacing > 0 else _spread(rng, tr, lanes, q)
        if placed is not None:
            return _scenario_dict(tr, q, track_ref, placed)
    what = f"a slalom {q.slalom_spacing} m apart" if q.slalom_spacing > 0 else f"{q.min_spacing} m apart"
    raise RuntimeError(f"could not place {n_obstacles} obstacles ({lane}) on the {tr.length:.1f} m course "
                       f"{what} in {q.max_tries} tries")


def random_roadside(rng: np.random.Generator, track: dict | Track, n: int, params: RoadsideParams | None = None
                    ) -> list[dict]:
    """n roadside objects of random kinds on both sides, each off the road (roadside_problem) and
    `gap` clear along s of the others on its side; sorted by s."""
    r = params or RoadsideParams()
    tr = track if isinstance(track, Track) else parse_track(track, "<generated>")
    placed: list[tuple[dict, float]] = []  # item and its length along s
    kinds, sides = list(KIND_SIZES), list(SIDES)
    for i in range(n):
        for _ in range(r.max_tries):
            kind = kinds[int(rng.integers(len(kinds)))]
            item = {"s": round(float(rng.uniform(0.0, tr.length)), 2), "side": sides[i % 2],
                    "distance": _round_to(rng.uniform(*r.distance), 0.05), "kind": kind}
            if kind == "wall":
                item["length"] = _round_to(rng.uniform(*r.wall_length), 0.5)
            length = item.get("length", KIND_SIZES[kind]["length"])
            crowded = any(o["side"] == item["side"] and float(_cyclic(o["s"] - item["s"], tr.length))
                          < (length + olen) / 2 + r.gap for o, olen in placed)
            if not crowded and roadside_problem(tr, parse_roadside(item, tr)) is None:
                placed.append((item, length))
                break
        else:
            raise RuntimeError(f"could not place {n} roadside objects on the {tr.length:.1f} m course "
                               f"{r.gap} m apart in {r.max_tries} tries each")
    return sorted((o for o, _ in placed), key=lambda o: o["s"])


# ---------------------------------------------------------------------------------------------
# files


def _num(v: Any) -> str:
    return repr(float(v)) if isinstance(v, float) else str(v)


def _flow(d: dict) -> str:
    return "{" + ", ".join(f"{k}: {_flow(v) if isinstance(v, dict) else _num(v)}" for k, v in d.items()) + "}"


def track_yaml(data: dict, comment: str = "") -> str:
    lines = [f"# {c}" for c in comment.splitlines()]
    lines += [f"name: {data['name']}", f"lane_width: {_num(data['lane_width'])}",
              f"marking_width: {_num(data['marking_width'])}",
              f"middle_dash: [{', '.join(_num(v) for v in data['middle_dash'])}]",
              f"closed: {'true' if data['closed'] else 'false'}", "segments:"]
    for seg in data["segments"]:
        (kind, val), = seg.items()
        lines.append(f"  - {kind}: {_flow(val) if isinstance(val, dict) else _num(val)}")
    return "\n".join(lines) + "\n"


def scenario_yaml(data: dict, comment: str = "") -> str:
    lines = [f"# {c}" for c in comment.splitlines()]
    lines += [f"name: {data['name']}", f"track: {data['track']}", f"robot: {_flow(data['robot'])}"]
    lines += ["obstacles:"] + [f"  - {_flow(o)}" for o in data["obstacles"]] if data["obstacles"] else \
        ["obstacles: []"]
    if data.get("roadside"):
        lines += ["roadside:"] + [f"  - {_flow(o)}" for o in data["roadside"]]
    return "\n".join(lines) + "\n"


def write(out_dir: str | Path, seed: int, n_obstacles: int = 5, lane: str = "right",
          course: CourseParams | None = None, scenario: ScenarioParams | None = None, n_roadside: int = 0,
          roadside: RoadsideParams | None = None) -> Path:
    """Writes out_dir/track.yaml and out_dir/scenario.yaml (referencing track.yaml) for `seed`;
    returns the scenario path. The same arguments always give the same files."""
    rng = np.random.default_rng(seed)
    name = f"random_{seed}"
    tdata = random_track(rng, course, name)
    sdata = random_scenario(rng, tdata, n_obstacles, lane, scenario)
    sdata["name"] = name
    if n_roadside:  # drawn after the obstacles: without roadside objects the files stay as they were
        sdata["roadside"] = random_roadside(rng, tdata, n_roadside, roadside)
    tr = parse_track(tdata, name)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    head = f"Generated by carolo_course.course_gen, seed {seed}: {tr.length:.3f} m closed course."
    (out / "track.yaml").write_text(track_yaml(tdata, head))
    path = out / "scenario.yaml"
    q = scenario or ScenarioParams()
    what = f"a slalom of {n_obstacles} obstacles {q.slalom_spacing} m apart" if q.slalom_spacing > 0 else \
        f"{n_obstacles} obstacles, lane {lane}" + (", in and right after curves" if q.placement == "curves" else "")
    path.write_text(scenario_yaml(sdata, f"Generated by carolo_course.course_gen, seed {seed}: {what}."
                                  + (f" {n_roadside} roadside objects." if n_roadside else "")))
    return path
