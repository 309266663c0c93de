"""The trajectory error against analytic cases and a brute-force search over the alignment."""
from __future__ import annotations

import math

import numpy as np
from carolo_eval.trajectory import Alignment, absolute_trajectory_error, align_rigid, interpolate
from hypothesis import given, settings
from hypothesis import strategies as st


def circuit(n: int = 400) -> tuple[np.ndarray, np.ndarray]:
    t = np.linspace(0.0, 40.0, n)
    return t, np.column_stack([3.0 * np.cos(t / 6.0) + 0.2 * t, 2.0 * np.sin(t / 4.0)])


@given(st.floats(-math.pi, math.pi), st.floats(-20, 20), st.floats(-20, 20))
def test_a_rigidly_moved_trajectory_aligns_back_exactly(theta: float, tx: float, ty: float) -> None:
    t, truth = circuit()
    moved = Alignment(theta, (tx, ty)).apply(truth)
    # the estimate is the truth seen from a frame moved by (theta, t): the inverse motion brings it back
    err = absolute_trajectory_error(t, moved, t, truth)
    assert err is not None and err.rms < 1e-9
    back = err.alignment.apply(moved)
    np.testing.assert_allclose(back, truth, atol=1e-9)


def test_the_alignment_is_the_least_squares_one_brute_force() -> None:
    rng = np.random.default_rng(3)
    t, truth = circuit(200)
    est = Alignment(0.7, (1.0, -2.0)).apply(truth) + rng.normal(0.0, 0.05, truth.shape)
    best = align_rigid(est, truth)
    cost = np.sum((best.apply(est) - truth) ** 2)
    for theta in np.linspace(-math.pi, math.pi, 721):
        c, s = math.cos(theta), math.sin(theta)
        rotated = est @ np.array([[c, s], [-s, c]])
        shift = truth.mean(axis=0) - rotated.mean(axis=0)   # the optimal translation for this rotation
        assert np.sum((rotated + shift - truth) ** 2) >= cost - 1e-9


def test_white_noise_gives_its_own_rms() -> None:
    rng = np.random.default_rng(11)
    t, truth = circuit(20000)
    sigma = 0.03
    est = Alignment(-1.2, (4.0, 0.5)).apply(truth) + rng.normal(0.0, sigma, truth.shape)
    err = absolute_trajectory_error(t, est, t, truth)
    # the 2-D error's rms is sigma * sqrt(2); three fitted parameters of 20000 samples shift it by far less
    assert abs(err.rms - sigma * math.sqrt(2.0)) < 0.002


@settings(max_examples=30)
@given(st.floats(0.0, 1.0))
def test_truth_is_interpolated_at_the_estimates_stamps(phase: float) -> None:
    t, truth = circuit(4000)
    t_est = np.arange(0.5 + phase, 39.0, 0.37)
    exact = np.column_stack([3.0 * np.cos(t_est / 6.0) + 0.2 * t_est, 2.0 * np.sin(t_est / 4.0)])
    err = absolute_trajectory_error(t_est, exact, t, truth)
    assert err.rms < 1e-4   # the linear interpolation's error on a 100 Hz truth of this curvature


def test_stamps_outside_the_truth_are_not_extrapolated() -> None:
    t, truth = circuit()
    at, inside = interpolate(t, truth, np.array([-1.0, 0.0, 20.0, 40.0, 41.0]))
    assert inside.tolist() == [False, True, True, True, False]
    assert at.shape == (3, 2)
    assert absolute_trajectory_error(np.array([50.0, 60.0]), np.zeros((2, 2)), t, truth) is None
