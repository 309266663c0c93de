"""Random courses and scenarios: every generated file loads, closes, keeps its road apart from itself
(brute force on the sampled road borders) and places obstacles by the rules; seeds are reproducible."""
from __future__ import annotations

import dataclasses
import hashlib
import math
import subprocess
import sys
from pathlib import Path

import carolo_course.course_gen as cg
import numpy as np
import pytest
from carolo_course.track import Scenario, Track, load_scenario, load_track, parse_track

SEEDS = range(50)
LANE_OF_SEED = ("right", "left", "mixed")
N_OBSTACLES = 5
FAR_DS = 4.0  # m along the centre line beyond which two road-border points must be a lane width apart
SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "random_scenario"


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> dict[int, Scenario]:
    root = tmp_path_factory.mktemp("courses")
    return {seed: load_scenario(str(cg.write(root / f"seed{seed}", seed, N_OBSTACLES, LANE_OF_SEED[seed % 3])))
            for seed in SEEDS}


def cyclic(d: np.ndarray, length: float) -> np.ndarray:
    return np.abs(np.remainder(d + length / 2, length) - length / 2)


def border_min_distance(tr: Track, far_ds: float, step: float = 0.05) -> float:
    """Brute force: the smallest distance between points of the two road borders (each with itself
    and with the other) whose centre-line arc lengths are at least far_ds apart."""
    n = int(math.ceil(tr.length / step))
    s = np.arange(n) * (tr.length / n)
    borders = [np.column_stack(tr.pose_at(s, off)[:2]) for off in (-tr.lane_width, tr.lane_width)]
    far = cyclic(s[:, None] - s[None, :], tr.length) >= far_ds
    best = math.inf
    for i, j in ((0, 0), (1, 1), (0, 1)):  # (1, 0) is the transpose of (0, 1)
        a, b = borders[i], borders[j]
        d = np.hypot(a[:, None, 0] - b[None, :, 0], a[:, None, 1] - b[None, :, 1])
        best = min(best, float(d[far].min()))
    return best


def dogbone(radius: float) -> dict:
    """Two 10 m straights joined by half circles: the centre lines of the straights are 2·radius apart."""
    return cg.track_dict([{"straight": 10.0}, {"arc": {"radius": radius, "angle": 180}},
                          {"straight": 10.0}, {"arc": {"radius": radius, "angle": 180}}], cg.CourseParams())


def test_generated_courses_load_close_and_have_the_carolo_features(generated: dict[int, Scenario]) -> None:
    for seed, sc in generated.items():
        tr = sc.track
        assert 35.0 <= tr.length <= 80.0, seed
        x, y, yaw = tr.segments[-1].end  # the loader already refused gaps > 1 cm; the generator is exact
        assert math.hypot(x, y) < 1e-6 and abs(math.remainder(yaw, 2 * math.pi)) < 1e-9, seed
        radii = [1 / abs(seg.curvature) for seg in tr.segments if seg.curvature]
        assert 2.0 - 1e-9 <= min(radii) <= 3.0 and 5.0 <= max(radii) <= 8.0 + 1e-9, (seed, radii)
        assert any(seg.curvature > 0 for seg in tr.segments), seed
        assert any(seg.curvature < 0 for seg in tr.segments), seed
        assert max(seg.length for seg in tr.segments if seg.curvature == 0) >= 3.0, seed
        assert tr.curvature_at(sc.robot_s)[0] == 0.0  # the robot starts on a straight
        turn = sum(seg.curvature * seg.length for seg in tr.segments)
        assert abs(abs(turn) - 2 * math.pi) < 1e-9, seed
        kinds = [seg.curvature for seg in tr.segments]
        s_bend = any(a * b < 0 for a, b in zip(kinds, kinds[1:], strict=False)) or any(
            kinds[i - 1] * kinds[i + 1] < 0 and kinds[i] == 0 and tr.segments[i].length <= 1.0
            for i in range(1, len(kinds) - 1))
        assert s_bend, (seed, kinds)


def test_generated_roads_do_not_touch_themselves(generated: dict[int, Scenario]) -> None:
    for seed, sc in generated.items():
        assert border_min_distance(sc.track, FAR_DS) >= sc.track.lane_width, seed


def test_the_brute_force_border_check_catches_a_road_running_into_itself() -> None:
    tight = parse_track(dogbone(1.0), "dogbone")  # borders of the two straights 0.2 m apart
    assert border_min_distance(tight, FAR_DS) == pytest.approx(0.2, abs=0.01)
    assert cg.min_separation(tight, cg.separation_min_ds(0.9, 1.0, 1.0)) == pytest.approx(2.0, abs=0.01)
    # straights 4 m apart (2.2 m between the facing borders); the closest far pair is on the inner
    # border (radius 1.1 m) of a half circle: a chord of 2 * 1.1 * sin(FAR_DS / (2 * 2))
    wide = parse_track(dogbone(2.0), "dogbone")
    assert border_min_distance(wide, FAR_DS) == pytest.approx(2.2 * math.sin(FAR_DS / 4), abs=0.02)  # 5 cm grid
    assert cg.course_problems(wide, cg.CourseParams(min_length=20.0, tight_radius=2.0, wide_radius=2.0)) == [
        "needs left and right curves"]


def test_the_generators_clearance_rule_accepts_the_shipped_default_course() -> None:
    assert cg.course_problems(load_track("default"), cg.CourseParams()) == []


def test_obstacles_keep_their_spacing_lanes_sizes_and_start_clearance(generated: dict[int, Scenario]) -> None:
    for seed, sc in generated.items():
        tr, obs = sc.track, sc.obstacles
        assert len(obs) == N_OBSTACLES, seed
        s = np.array([o.s for o in obs])
        gaps = cyclic(s[:, None] - s[None, :], tr.length)[~np.eye(len(s), dtype=bool)]
        assert gaps.min() >= 4.0 - 1e-9, (seed, s)
        lanes = {o.lane for o in obs}
        assert lanes == ({"right", "left"} if LANE_OF_SEED[seed % 3] == "mixed" else {LANE_OF_SEED[seed % 3]}), seed
        curved = tr.curvature_at(s) != 0
        assert curved.any() and not curved.all(), (seed, s)  # on straights and in curves
        for o in obs:
            assert 0.3 <= o.length <= 0.5 and 0.25 <= o.width <= 0.35 and 0.2 <= o.height <= 0.3, seed
            ahead = np.remainder(o.s - sc.robot_s, tr.length)
            assert ahead - o.length / 2 >= 3.0 - 1e-9 and ahead + o.length / 2 <= tr.length - 1.0 + 1e-9, seed
            _, off = tr.project(o.corners()[:, 0], o.corners()[:, 1])
            inner, outer = sorted((0.0, tr.lane_offset(o.lane) * 2))
            assert np.all((off > inner) & (off < outer)), (seed, o)  # inside its lane


def test_same_seed_same_files_different_seeds_different_courses(tmp_path: Path,
                                                                generated: dict[int, Scenario]) -> None:
    a, b = cg.write(tmp_path / "a", 7, 4, "mixed"), cg.write(tmp_path / "b", 7, 4, "mixed")
    for name in ("track.yaml", "scenario.yaml"):
        assert (a.parent / name).read_bytes() == (b.parent / name).read_bytes()
    courses = {tuple((round(seg.length, 9), seg.curvature) for seg in sc.track.segments) for sc in generated.values()}
    assert len(courses) == len(generated)
    c = cg.write(tmp_path / "c", 8, 4, "mixed")
    assert (a.parent / "track.yaml").read_text() != (c.parent / "track.yaml").read_text()


def test_passable_matches_the_corridor_width_on_a_straight() -> None:
    tr = load_track("default")  # s = 5: the 10 m straight
    q = cg.ScenarioParams()
    # right-lane obstacle 0.3 m wide: free corridor from its left face (-0.45 + 0.15) to the left
    # border's inner marking edge (0.9 - 0.025) = 1.175 m; the robot needs robot_width + 2 * 0.05
    ok = dataclasses.replace(q, robot_width=1.07)
    too_wide = dataclasses.replace(q, robot_width=1.08)
    assert cg.passable(tr, 5.0, "right", 0.4, 0.3, ok) and not cg.passable(tr, 5.0, "right", 0.4, 0.3, too_wide)
    # the footprint must stay inside its lane's markings (0.9 - 2 * 0.025 = 0.85 m)
    assert cg.passable(tr, 5.0, "left", 0.4, 0.84, q) and not cg.passable(tr, 5.0, "left", 0.4, 0.86, q)
    # the ArloBot passes even on the inner lane of the 2 m hairpin (s = 26)
    assert tr.curvature_at(26.0)[0] == pytest.approx(0.5)
    assert cg.passable(tr, 26.0, "right", 0.5, 0.35, q) and cg.passable(tr, 26.0, "left", 0.5, 0.35, q)


def test_bad_requests_fail_clearly() -> None:
    track = cg.random_track(np.random.default_rng(1))
    with pytest.raises(ValueError, match="lane must be one of"):
        cg.random_scenario(np.random.default_rng(1), track, 3, "middle")
    with pytest.raises(RuntimeError, match="could not place 30 obstacles"):
        cg.random_scenario(np.random.default_rng(1), track, 30, "right", cg.ScenarioParams(max_tries=3))
    assert cg.random_scenario(np.random.default_rng(1), track, 0)["obstacles"] == []


def test_the_script_writes_a_loadable_scenario_and_prints_its_path(tmp_path: Path) -> None:
    out = subprocess.run([sys.executable, str(SCRIPT), "--seed", "3", "--obstacles", "4", "--lane", "left",
                          "--out", str(tmp_path / "s3")], capture_output=True, text=True, check=True)
    path = Path(out.stdout.strip())
    assert path == tmp_path / "s3" / "scenario.yaml"
    sc = load_scenario(str(path))
    assert len(sc.obstacles) == 4 and {o.lane for o in sc.obstacles} == {"left"}
    assert (path.parent / "track.yaml").read_text() == (
        cg.write(tmp_path / "again", 3, 4, "left").parent / "track.yaml").read_text()


def test_min_right_radius_keeps_right_lane_obstacles_out_of_tight_curves() -> None:
    tight_by_default = 0
    for seed in range(20):
        track = cg.random_track(np.random.default_rng(seed))
        tr = parse_track(track, "t")
        for q, allowed in ((cg.ScenarioParams(), 0.0), (cg.ScenarioParams(min_right_radius=2.5), 2.5)):
            sc = cg.random_scenario(np.random.default_rng(seed), track, 5, "mixed", q)
            for o in sc["obstacles"]:
                half = o["length"] / 2 + q.curve_window
                k = np.abs(tr.curvature_at(np.linspace(o["s"] - half, o["s"] + half, 41))).max()
                if o["lane"] == "right" and allowed:
                    assert k <= 1 / allowed + 1e-9, (seed, o)
                tight_by_default += o["lane"] == "right" and not allowed and k > 1 / 2.5
    assert tight_by_default > 0  # by default tight curves are not excluded (passing is possible there)


# -- the harder cases (issue 14) ------------------------------------------------------------------
HARD_SEEDS = range(20)
HARD_COURSE = cg.tight_s_bends(cg.CourseParams(min_radius=1.5))
IN_CURVES = cg.ScenarioParams(placement="curves")
# sha256 prefixes of the files of write(seed=7, 4 obstacles, "mixed") by the generator before it had options
PINNED_SEED_7 = {"track.yaml": "8505f24a081b0a6a", "scenario.yaml": "a1ea5bb7674b0641"}


@pytest.fixture(scope="module")
def hard(tmp_path_factory: pytest.TempPathFactory) -> dict[int, Scenario]:
    root = tmp_path_factory.mktemp("hard")
    return {seed: load_scenario(str(cg.write(root / f"seed{seed}", seed, N_OBSTACLES, "mixed", HARD_COURSE, IN_CURVES,
                                             n_roadside=8)))
            for seed in HARD_SEEDS}


def test_the_defaults_still_give_the_courses_they_gave(tmp_path: Path) -> None:
    """Pinned: the files of seed 7 (4 obstacles, mixed) as the generator wrote them before the options."""
    path = cg.write(tmp_path, 7, 4, "mixed")
    digest = {name: hashlib.sha256((path.parent / name).read_bytes()).hexdigest()[:16]
              for name in ("track.yaml", "scenario.yaml")}
    assert digest == PINNED_SEED_7


def test_tight_courses_close_keep_apart_and_honour_the_minimum_radius(hard: dict[int, Scenario]) -> None:
    smallest = []
    for seed, sc in hard.items():
        tr = sc.track
        x, y, yaw = tr.segments[-1].end
        assert math.hypot(x, y) < 1e-6 and abs(math.remainder(yaw, 2 * math.pi)) < 1e-9, seed
        radii = [1 / abs(seg.curvature) for seg in tr.segments if seg.curvature]
        assert min(radii) >= 1.5 - 1e-9, (seed, radii)
        smallest.append(min(radii))
        assert border_min_distance(tr, FAR_DS) >= tr.lane_width, seed
        assert cg.course_problems(tr, HARD_COURSE) == [], seed
    assert smallest.count(1.5) >= 3  # the option reaches its limit, not only the old 2 m


def test_tight_s_bends_have_no_straight_between_their_curves(hard: dict[int, Scenario]) -> None:
    for seed, sc in hard.items():
        k = [seg.curvature for seg in sc.track.segments]
        turn = np.sign(sum(seg.curvature * seg.length for seg in sc.track.segments))
        counter = [i for i, c in enumerate(k) if c * turn < 0]
        assert counter, seed
        for i in counter:  # a curve against the loop's direction follows a curve with the loop, directly
            assert k[i - 1] * turn > 0, (seed, k)


def in_curve(tr: Track, s: float) -> bool:
    return tr.curvature_at(s)[0] != 0


def right_after_curve(tr: Track, s: float, length: float, window: float) -> bool:
    """The footprint on a straight, a curve at most `window` behind its rear edge (sampled 1 cm)."""
    on_straight = not np.any(tr.curvature_at(np.linspace(s - length / 2, s + length / 2, 50)))
    return on_straight and bool(np.any(tr.curvature_at(s - length / 2 - np.arange(0.0, window + 1e-9, 0.01))))


def test_obstacles_in_curves_are_in_or_right_after_curves(hard: dict[int, Scenario]) -> None:
    for seed, sc in hard.items():
        tr = sc.track
        kinds = []
        for o in sc.obstacles:
            kinds.append("in" if in_curve(tr, o.s) else "after" if right_after_curve(tr, o.s, o.length, 1.0) else "")
            _, off = tr.project(o.corners()[:, 0], o.corners()[:, 1])
            inner, outer = sorted((0.0, tr.lane_offset(o.lane) * 2))
            assert np.all((off > inner) & (off < outer)), (seed, o)  # inside its lane
        assert set(kinds) == {"in", "after"}, (seed, kinds)
        s = np.array([o.s for o in sc.obstacles])
        assert cyclic(s[:, None] - s[None, :], tr.length)[~np.eye(len(s), dtype=bool)].min() >= 4.0 - 1e-9


@pytest.mark.parametrize("course", [cg.CourseParams(), HARD_COURSE], ids=["default", "tight"])
def test_slalom_obstacles_alternate_lanes_at_the_spacing(course: cg.CourseParams) -> None:
    q = cg.ScenarioParams(slalom_spacing=3.0)
    for seed in range(8):
        rng = np.random.default_rng(seed)
        track = cg.random_track(rng, course)
        tr = parse_track(track, "t")
        obs = cg.random_scenario(rng, track, 5, "right", q)["obstacles"]
        assert [o["lane"] for o in obs] == ["right", "left", "right", "left", "right"], seed
        assert np.diff([o["s"] for o in obs]) == pytest.approx([3.0] * 4), seed
        for o in obs:
            assert cg.passable(tr, o["s"], o["lane"], o["length"], o["width"], q), (seed, o)
            assert 3.0 - o["length"] / 2 <= o["s"] <= tr.length - 1.0 - o["length"] / 2, (seed, o)
    spaced = cg.random_scenario(np.random.default_rng(0), load_track("default"), 4, params=cg.ScenarioParams(
        slalom_spacing=3.52))["obstacles"]
    assert np.diff([o["s"] for o in spaced]) == pytest.approx([3.55] * 3)  # rounded up to the 5 cm grid


def test_generated_roadside_objects_stand_off_the_road_on_both_sides(hard: dict[int, Scenario]) -> None:
    for seed, sc in hard.items():
        tr = sc.track
        assert len(sc.roadside) == 8 and {o.side for o in sc.roadside} == {"right", "left"}, seed
        pts = np.vstack([b.corners() for o in sc.roadside for b in o.blocks])
        _, off = tr.project(pts[:, 0], pts[:, 1])  # the loader checked the outlines; here the corners
        assert np.abs(off).min() >= tr.lane_width + tr.marking_width / 2, seed


def test_harder_options_refuse_what_they_cannot_do() -> None:
    track = cg.random_track(np.random.default_rng(1))
    with pytest.raises(ValueError, match="placement must be one of"):
        cg.random_scenario(np.random.default_rng(1), track, 3, params=cg.ScenarioParams(placement="everywhere"))
    with pytest.raises(ValueError, match="a slalom needs"):
        cg.random_scenario(np.random.default_rng(1), track, 3, params=cg.ScenarioParams(slalom_spacing=3.0,
                                                                                        placement="curves"))
    with pytest.raises(RuntimeError, match="a slalom 30.0 m apart"):
        cg.random_scenario(np.random.default_rng(1), track, 5, params=cg.ScenarioParams(slalom_spacing=30.0,
                                                                                        max_tries=3))


def test_the_script_takes_the_harder_options(tmp_path: Path) -> None:
    out = subprocess.run([sys.executable, str(SCRIPT), "--seed", "5", "--obstacles", "4", "--min-radius", "1.5",
                          "--s-bends", "tight", "--slalom", "--slalom-spacing", "3.5", "--roadside", "6",
                          "--out", str(tmp_path / "s5")], capture_output=True, text=True, check=True)
    sc = load_scenario(out.stdout.strip())
    assert [o.lane for o in sc.obstacles] == ["right", "left", "right", "left"] and len(sc.roadside) == 6
    assert min(1 / abs(seg.curvature) for seg in sc.track.segments if seg.curvature) >= 1.5
    bad = subprocess.run([sys.executable, str(SCRIPT), "--slalom", "--obstacles-in-curves", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "not allowed with" in bad.stderr


def test_the_shipped_slalom_and_tight_scenarios() -> None:
    slalom = load_scenario("slalom")
    s = [o.s for o in slalom.obstacles]
    assert len(s) >= 4 and min(np.diff(s)) >= 3.0
    assert [o.lane for o in slalom.obstacles] == ["right", "left"] * (len(s) // 2) + ["right"] * (len(s) % 2)
    tight = load_scenario("tight")
    tr = tight.track
    radii = [1 / abs(seg.curvature) for seg in tr.segments if seg.curvature]
    assert min(radii) == pytest.approx(1.5) and border_min_distance(tr, FAR_DS) >= tr.lane_width
    k = [seg.curvature for seg in tr.segments]
    assert any(a * b < 0 for a, b in zip(k, k[1:], strict=False))  # an S-bend without a straight
    where = [in_curve(tr, o.s) or right_after_curve(tr, o.s, o.length, 1.0) for o in tight.obstacles]
    assert all(where) and any(in_curve(tr, o.s) for o in tight.obstacles)
    q = cg.ScenarioParams()
    for sc in (slalom, tight):
        assert all(cg.passable(sc.track, o.s, o.lane, o.length, o.width, q) for o in sc.obstacles), sc.name
