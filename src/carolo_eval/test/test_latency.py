"""carolo_eval.latency against chains constructed with known stage durations."""
from __future__ import annotations

import numpy as np
import pytest
from carolo_eval.latency import STAGES, EventTimes, chains, summary


def constructed(detect: float, plan_after: float, cmd_period: float) -> tuple[EventTimes, np.ndarray]:
    """Frames at 30 Hz detected `detect` later, goals at 2 Hz, a plan `plan_after` after each goal, commands
    on a `cmd_period` grid offset by 3 ms; and the expected stage rows, found by scanning the construction."""
    exposures = np.arange(0.0, 10.0, 1 / 30)
    received = exposures + detect
    goals = np.arange(0.52, 9.0, 0.5)
    plans = goals + plan_after
    commands = np.arange(0.003, 11.0, cmd_period)
    expected = []
    for e, r in zip(exposures, received, strict=True):
        later = [g for g in goals if g >= r]
        if not later:
            continue
        g = later[0]
        p = g + plan_after
        c = min(c for c in commands if c >= p)
        expected.append((detect, g - r, plan_after, c - p, c - e))
    return EventTimes(exposures, received, goals, plans, commands), np.asarray(expected)


@pytest.mark.parametrize("detect,plan_after,cmd_period", [(0.012, 0.1, 0.1), (0.0, 0.0, 0.05), (0.03, 0.25, 0.1)])
def test_stages_match_the_construction(detect: float, plan_after: float, cmd_period: float) -> None:
    ev, expected = constructed(detect, plan_after, cmd_period)
    rows = chains(ev)
    assert rows.shape == expected.shape
    np.testing.assert_allclose(rows, expected, atol=1e-9)
    np.testing.assert_allclose(rows[:, :4].sum(axis=1), rows[:, 4], atol=1e-9)  # the stages add up


def test_frames_without_a_goal_plan_or_command_after_them_are_left_out() -> None:
    ev = EventTimes(np.array([0.0, 1.0, 2.5]), np.array([0.01, 1.01, 2.51]), np.array([0.5, 2.0]),
                    np.array([0.6, 2.1]), np.array([0.7]))
    rows = chains(ev)
    assert rows.shape == (1, len(STAGES))  # 1.0: its goal's plan has no command after it; 2.5: no goal after it
    np.testing.assert_allclose(rows[0], [0.01, 0.49, 0.1, 0.1, 0.7], atol=1e-9)


def test_summary_reports_median_and_p95_in_ms() -> None:
    rows = np.tile(np.arange(1, 101, dtype=float)[:, None] / 1000.0, (1, len(STAGES)))
    s = summary(rows)
    assert s["chains"] == 100
    assert s["total"] == {"median_ms": 50.5, "p95_ms": pytest.approx(95.05, abs=0.05)}
    assert summary(np.zeros((0, len(STAGES))))["total"] is None
