"""The speed sweep's summary against hand-counted figures of constructed runs."""
from __future__ import annotations

import pytest
from carolo_eval.sweep import Course, markdown_table, parse, parse_seeds, summarise


def run(status="completed", lap: float | list[float] = 80.0, speed=0.7, dep=0, col=0, merge=None, score=84.0,
        merges=0, avoid=0) -> dict:
    laps = lap if isinstance(lap, list) else [lap]
    return {"status": status, "lap_times_s": laps, "mean_speed_mps": speed, "lane_departures": dep,
            "collisions": col, "max_merge_distance_m": merge, "free_drive_score_m": score,
            "merges_within_2m": merges, "avoidances_total": avoid}


def test_seed_lists() -> None:
    assert parse_seeds("1-3,9") == [1, 2, 3, 9]
    assert parse_seeds("5") == [5]
    with pytest.raises(ValueError, match="backwards"):
        parse_seeds("4-2")
    with pytest.raises(ValueError, match="no seed"):
        parse_seeds(",")


def test_summary_counts_completed_runs_only() -> None:
    runs = [run(lap=[78.0, 82.0], speed=0.70, dep=1, merge=0.9, merges=5, avoid=5, score=79.0),
            run(lap=70.0, speed=0.80, col=2, merge=1.4, merges=4, avoid=5, score=96.0),
            {"status": "failed", "error": "no ground truth"},
            run(status="time limit", lap=500.0, dep=7)]
    row = summarise(1.1, runs)
    assert row["courses"] == 4 and row["completed"] == 2
    assert row["mean_lap_time_s"] == pytest.approx((78.0 + 82.0 + 70.0) / 3, abs=0.005)  # over all laps
    assert row["mean_speed_mps"] == pytest.approx(0.75)
    assert row["mean_free_drive_score_m"] == pytest.approx(87.5)
    assert (row["lane_departures"], row["collisions"]) == (1, 2)
    assert row["worst_merge_m"] == pytest.approx(1.4)
    assert (row["merges_within_2m"], row["avoidances"]) == (9, 10)
    table = markdown_table([row])
    assert "| 1.1 m/s | 2 / 4 | 76.67 s |" in table and "| 9 / 10 | 1.4 m |" in table
    empty = summarise(0.7, [{"status": "failed"}])
    assert empty["completed"] == 0 and empty["mean_lap_time_s"] is None
    assert "| – |" in markdown_table([empty])


def test_course_generator_arguments_and_cli() -> None:
    assert Course(3, "none").generator_args() == ["--seed", "3", "--obstacles", "0"]
    assert Course(3, "slalom").generator_args() == ["--seed", "3", "--slalom"]
    assert Course(4, "left").generator_args() == ["--seed", "4", "--lane", "left"]
    assert Course(5, "right", ("--min-radius", "1.5")).generator_args() == ["--seed", "5", "--min-radius", "1.5",
                                                                            "--lane", "right"]
    a = parse(["--speeds", "0.7", "1.2", "--seeds", "2-4"])
    assert a.speeds == [0.7, 1.2] and a.seed_list == [2, 3, 4] and a.laps == 2
    assert parse(["--laps", "3"]).laps == 3
    assert parse(["--course-options", "--min-radius 1.5 --s-bends tight"]).course_option_list == (
        "--min-radius", "1.5", "--s-bends", "tight")
    with pytest.raises(SystemExit):
        parse(["--laps", "0"])
    with pytest.raises(SystemExit):
        parse(["--speeds", "0"])
    with pytest.raises(SystemExit):
        parse(["--resume"])  # nothing to resume without --out
    assert parse(["--resume", "--out", "/tmp/x"]).resume
    assert parse([]).result == "speed_sweep" and parse(["--result", "sweep_hard"]).result == "sweep_hard"
    with pytest.raises(SystemExit):
        parse(["--result", "../elsewhere"])


def test_resume_takes_finished_runs_with_the_same_laps(tmp_path, monkeypatch) -> None:
    """A run directory with metrics.json of as many laps is taken as it is (run_scenario is not started);
    one of another lap count, or none at all, is run."""
    import json

    import carolo_eval.sweep as sweep
    course = Course(7, "right")
    started: list[list[str]] = []

    def fake_run(cmd, **kwargs):
        started.append(cmd)
        raise RuntimeError("not to be run")

    monkeypatch.setattr(sweep.subprocess, "run", fake_run)
    run_dir = sweep.run_dir_of(course, 1.2, tmp_path)
    run_dir.mkdir()
    (run_dir / "metrics.json").write_text(json.dumps({**run(speed=1.05), "laps_requested": 1}))
    assert sweep.run_one(course, 1.2, 1.0, tmp_path, laps=1, resume=True)["mean_speed_mps"] == 1.05
    assert not started
    for laps, resume in ((2, True), (1, False)):
        with pytest.raises(RuntimeError):
            sweep.run_one(course, 1.2, 1.0, tmp_path, laps=laps, resume=resume)
    assert len(started) == 2
    assert sweep.finished_run(tmp_path / "missing", 1) is None
