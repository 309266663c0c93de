"""Random courses and scenarios: every generated file loads, closes, keeps its road apart from itself
(brute force on the sampled road borders) and places obstacles by the rules; seeds are reproducible."""
from __future__ import annotations

import dataclasses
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
