"""The speed sweep (issue 14): for each maximum speed, `--laps` laps on each of a set of random courses, and a
table of what the robot achieves (lap time, free-drive score, departures, collisions, worst merge), so a
team sees where its robot's safe limit lies. The summary is free of ROS; `run` drives run_scenario.

    rosrun carolo_eval speed_sweep --speeds 0.7 0.9 1.1 1.2 --seeds 1-10 [--obstacles right] [--laps 2] [--rtf 1]
        [--course-options "--min-radius 1.5 --s-bends tight --obstacles-in-curves"]

The free-drive score counts the first 120 s: a shorter run scores only the distance it drove.
"""
from __future__ import annotations

import argparse
import json
import shlex
import subprocess
from dataclasses import dataclass
from pathlib import Path

OBSTACLE_MODES = ("none", "right", "left", "mixed", "slalom")


@dataclass(frozen=True)
class Course:
    seed: int
    obstacles: str
    options: tuple[str, ...] = ()  # further random_scenario options (the harder courses)

    def generator_args(self) -> list[str]:
        args = ["--seed", str(self.seed), *self.options]
        if self.obstacles == "none":
            return args + ["--obstacles", "0"]
        if self.obstacles == "slalom":
            return args + ["--slalom"]
        return args + ["--lane", self.obstacles]


def parse_seeds(text: str) -> list[int]:
    """"1-10" or "1,4,7" (or both: "1-3,9")."""
    seeds: list[int] = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = (int(v) for v in part.split("-", 1))
            if hi < lo:
                raise ValueError(f"--seeds {text!r}: range {part!r} runs backwards")
            seeds += range(lo, hi + 1)
        elif part:
            seeds.append(int(part))
    if not seeds:
        raise ValueError(f"--seeds {text!r}: no seed")
    return seeds


def summarise(speed: float, runs: list[dict]) -> dict:
    """One row of the table from the metrics of the runs at one speed (a failed run counts as not
    completed; its figures are left out of the means)."""
    done = [m for m in runs if m.get("status") == "completed"]
    merges = [m["max_merge_distance_m"] for m in done if m.get("max_merge_distance_m") is not None]
    lap_times = [t for m in done for t in m.get("lap_times_s", [])]
    scores = [m["free_drive_score_m"] for m in done if m.get("free_drive_score_m") is not None]
    return {
        "max_vel_x": speed,
        "courses": len(runs),
        "completed": len(done),
        "mean_lap_time_s": round(sum(lap_times) / len(lap_times), 2) if lap_times else None,
        "mean_speed_mps": round(sum(m["mean_speed_mps"] for m in done) / len(done), 3) if done else None,
        "mean_free_drive_score_m": round(sum(scores) / len(scores), 2) if scores else None,
        "lane_departures": sum(m.get("lane_departures", 0) for m in done),
        "collisions": sum(m.get("collisions", 0) for m in done),
        "worst_merge_m": max(merges) if merges else None,
        "merges_within_2m": sum(m.get("merges_within_2m", 0) for m in done),
        "avoidances": sum(m.get("avoidances_total", 0) for m in done),
    }


def markdown_table(rows: list[dict]) -> str:
    head = ("| max speed | completed | lap time | mean speed | free-drive score | departures | collisions "
            "| merged within 2 m | worst merge |\n|---|---|---|---|---|---|---|---|---|")
    lines = [head]
    for r in rows:
        def f(v, unit=""):
            return "–" if v is None else f"{v}{unit}"
        lines.append(f"| {r['max_vel_x']} m/s | {r['completed']} / {r['courses']} | {f(r['mean_lap_time_s'], ' s')} "
                     f"| {f(r['mean_speed_mps'], ' m/s')} | {f(r['mean_free_drive_score_m'], ' m')} "
                     f"| {r['lane_departures']} | {r['collisions']} | {r['merges_within_2m']} / {r['avoidances']} "
                     f"| {f(r['worst_merge_m'], ' m')} |")
    return "\n".join(lines)


def run_dir_of(course: Course, speed: float, out: Path) -> Path:
    return out / f"v{speed}_seed{course.seed}_{course.obstacles}"


def finished_run(run_dir: Path, laps: int) -> dict | None:
    """The metrics of a run already in `run_dir` with the same number of laps (a resumed sweep), else None."""
    metrics = run_dir / "metrics.json"
    if not metrics.exists():
        return None
    m = json.loads(metrics.read_text())
    return m if m.get("laps_requested") == laps else None


def run_one(course: Course, speed: float, rtf: float, out: Path, laps: int = 1, resume: bool = False) -> dict:
    """Generate the course, run `laps` laps at `speed`; the metrics (status 'failed' if run_scenario could
    not start). With `resume`, a run already in `out` with as many laps is taken as it is."""
    run_dir = run_dir_of(course, speed, out)
    if resume and (done := finished_run(run_dir, laps)) is not None:
        return done
    course_dir = out / f"seed{course.seed}_{course.obstacles}"
    subprocess.run(["rosrun", "carolo_course", "random_scenario", *course.generator_args(), "--out", str(course_dir)],
                   check=True, capture_output=True, text=True)
    proc = subprocess.run(["rosrun", "carolo_eval", "run_scenario", str(course_dir / "scenario.yaml"),
                           "--laps", str(laps), "--rtf", str(rtf), "--out", str(run_dir), "--no-bag",
                           "--arg", f"max_vel_x:={speed}"],
                          capture_output=True, text=True)
    metrics = run_dir / "metrics.json"
    if proc.returncode not in (0, 3) or not metrics.exists():
        return {"status": "failed", "error": proc.stderr[-500:]}
    return json.loads(metrics.read_text())


def parse(argv: list[str] | None = None) -> argparse.Namespace:
    ap = argparse.ArgumentParser(prog="speed_sweep", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.7, 0.9, 1.1, 1.2], help="max_vel_x values [m/s]")
    ap.add_argument("--seeds", default="1-10", help="random_scenario seeds: 1-10, 1,4,7 (default 1-10)")
    ap.add_argument("--obstacles", choices=OBSTACLE_MODES, default="right", help="obstacles of the courses")
    ap.add_argument("--laps", type=int, default=2, help="laps per run (default 2: the free-drive score needs 120 s)")
    ap.add_argument("--rtf", type=float, default=1.0, help="real-time factor (default 1: the robot's rates)")
    ap.add_argument("--out", type=Path, default=None, help="directory of the runs (default: a temporary one)")
    ap.add_argument("--resume", action="store_true", help="take the runs already in --out (same laps) as they are")
    ap.add_argument("--result", default="speed_sweep",
                    help="name of the result in bench-results (default speed_sweep: bench-results/speed_sweep.json)")
    ap.add_argument("--course-options", default="", help="more random_scenario options, one string "
                    "(e.g. \"--min-radius 1.5 --s-bends tight --obstacles-in-curves\")")
    a = ap.parse_args(argv)
    a.course_option_list = tuple(shlex.split(a.course_options))
    try:
        a.seed_list = parse_seeds(a.seeds)
    except ValueError as e:
        ap.error(str(e))
    if a.laps < 1:
        ap.error("--laps must be at least 1")
    if not a.result or "/" in a.result:
        ap.error(f"--result {a.result!r}: a file name without a directory")
    if a.resume and a.out is None:
        ap.error("--resume needs --out (the directory of the runs to resume)")
    if any(v <= 0 for v in a.speeds):
        ap.error("--speeds must be positive")
    return a
