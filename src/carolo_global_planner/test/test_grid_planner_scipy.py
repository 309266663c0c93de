"""The global planner's path cost against scipy's Dijkstra on the same graph and cost model.

The graph is rebuilt here from the documented model (grid_planner.h): 8 (or 4) neighbours, step
cost neutral_cost + cost_factor * cost, blocked from lethal_cost on, unknown (255) as
lethal_cost - 1, edge weight = mean of the two step costs times the step length in cells, the
start cell always free. The planner runs through its CLI (plan_grid_cli).
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

NEUTRAL = 50.0
LETHAL = 253
RES = 0.05
ORIGIN = (-4.5, -4.5)


def planner_cli() -> Path:
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        candidate = Path(prefix) / "lib" / "carolo_global_planner" / "plan_grid_cli"
        if candidate.is_file():
            return candidate
    raise FileNotFoundError("plan_grid_cli not found under CMAKE_PREFIX_PATH: build "
                            "carolo_global_planner and source its devel space")


def step_costs(costs: np.ndarray, factor: float, allow_unknown: bool) -> np.ndarray:
    step = NEUTRAL + factor * costs.astype(float)
    step[costs >= LETHAL] = np.nan
    step[costs == 255] = NEUTRAL + factor * (LETHAL - 1) if allow_unknown else np.nan
    return step


def reference_cost(costs: np.ndarray, start: tuple[int, int], goal: tuple[int, int], factor: float,
                   eight: bool = True, allow_unknown: bool = True) -> float:
    h, w = costs.shape
    step = step_costs(costs, factor, allow_unknown)
    step[start[1], start[0]] = NEUTRAL
    index = np.arange(h * w).reshape(h, w)
    moves = [(1, 0), (0, 1), (1, 1), (1, -1)] if eight else [(1, 0), (0, 1)]
    rows, cols, weights = [], [], []
    for dx, dy in moves:
        ys = slice(max(0, -dy), h - max(0, dy))
        xs = slice(0, w - dx)
        ys2 = slice(max(0, dy), h - max(0, -dy))
        xs2 = slice(dx, w)
        a, b = step[ys, xs], step[ys2, xs2]
        weight = 0.5 * (a + b) * np.hypot(dx, dy)
        ok = np.isfinite(weight)
        rows.append(index[ys, xs][ok])
        cols.append(index[ys2, xs2][ok])
        weights.append(weight[ok])
    r, c, wt = np.concatenate(rows), np.concatenate(cols), np.concatenate(weights)
    graph = coo_matrix((wt, (r, c)), shape=(h * w, h * w)).tocsr()
    dist = dijkstra(graph, directed=False, indices=index[start[1], start[0]])
    return float(dist[index[goal[1], goal[0]]])


def run_planner(costs: np.ndarray, start: tuple[int, int], goal: tuple[int, int], *options: str) -> dict:
    h, w = costs.shape
    header = f"{w} {h} {RES} {ORIGIN[0]} {ORIGIN[1]}\n".encode()

    def centre(cell: tuple[int, int]) -> list[str]:
        return [str(ORIGIN[0] + (cell[0] + 0.5) * RES), str(ORIGIN[1] + (cell[1] + 0.5) * RES)]

    args = [str(planner_cli()), *centre(start), *centre(goal), *options]
    grid = header + costs.astype(np.uint8).tobytes()
    proc = subprocess.run(args, input=grid, capture_output=True, timeout=60, check=True)
    lines = proc.stdout.decode().splitlines()
    out = dict(line.split(" ", 1) if " " in line else (line, "") for line in lines)
    return {"status": out["status"], "cost": float(out["cost"]),
            "cells": [int(c) for c in out["cells"].split()]}


def random_costs(rng: np.random.Generator, h: int, w: int) -> np.ndarray:
    costs = np.where(rng.random((h, w)) < 0.5, rng.integers(0, 253, (h, w)), 0)
    # Lethal blobs and unknown patches, like obstacles and unseen areas of a rolling window.
    for _ in range(12):
        cx, cy, r = rng.integers(0, w), rng.integers(0, h), rng.integers(2, 8)
        yy, xx = np.ogrid[:h, :w]
        costs[(xx - cx) ** 2 + (yy - cy) ** 2 <= r * r] = rng.choice([254, 253, 255])
    return costs


@pytest.mark.parametrize("dijkstra_mode", [False, True])
@pytest.mark.parametrize("factor", [1.0, 0.3])
def test_path_cost_within_one_percent_of_scipy(dijkstra_mode: bool, factor: float) -> None:
    rng = np.random.default_rng(7)
    compared = 0
    for _ in range(12):
        h, w = int(rng.integers(40, 90)), int(rng.integers(40, 90))
        costs = random_costs(rng, h, w)
        start = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        goal = (int(rng.integers(0, w)), int(rng.integers(0, h)))
        costs[goal[1], goal[0]] = 0
        expected = reference_cost(costs, start, goal, factor)
        options = ["--factor", str(factor)] + (["--dijkstra"] if dijkstra_mode else [])
        result = run_planner(costs, start, goal, *options)
        if not np.isfinite(expected):
            assert result["status"] == "fail"
            continue
        assert result["status"] == "ok"
        assert result["cells"][0] == start[1] * w + start[0]
        assert result["cells"][-1] == goal[1] * w + goal[0]
        assert abs(result["cost"] - expected) <= 0.01 * expected
        compared += 1
    assert compared >= 8


def test_four_connected_and_known_only_match_scipy() -> None:
    rng = np.random.default_rng(11)
    for _ in range(6):
        costs = random_costs(rng, 60, 60)
        start, goal = (2, 3), (55, 50)
        costs[goal[1], goal[0]] = 0
        expected = reference_cost(costs, start, goal, 1.0, eight=False, allow_unknown=False)
        result = run_planner(costs, start, goal, "--four-connected", "--no-unknown")
        if np.isfinite(expected):
            assert result["status"] == "ok"
            assert abs(result["cost"] - expected) <= 0.01 * expected
            assert all(costs.flat[c] != 255 for c in result["cells"])
        else:
            assert result["status"] == "fail"


def test_full_size_window_matches_scipy() -> None:
    """The 9 x 9 m / 0.05 m rolling window of the stack, a lane with a lethal obstacle and lane cost."""
    costs = np.zeros((180, 180), dtype=np.int64)
    costs[:, 100:] = 120             # the left lane, made expensive by the dynamic layer
    costs[60:80, 60:95] = 254        # an obstacle on the right lane
    start, goal = (80, 5), (80, 170)
    expected = reference_cost(costs, start, goal, 1.0)
    for options in ([], ["--dijkstra"]):
        result = run_planner(costs, start, goal, *options)
        assert result["status"] == "ok"
        assert abs(result["cost"] - expected) <= 0.01 * expected
