"""Benchmark metrics: DTW, the cartesian sweep, the closest approach (accuracy is the
judge's: tests/unit/test_judge.py)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from dtw import dtw

from extract_chat.evaluation import generator, groundtruth, metrics


@pytest.fixture(scope="module")
def trajs() -> np.ndarray:
    rng = np.random.default_rng(21)
    return np.stack([generator.random_trajectory(rng) for _ in range(6)])


def _ramp_shift(traj: np.ndarray, axis: int, weights) -> np.ndarray:
    """Test-local cartesian deformation: shift along `axis` by 0.03 * w, ramping in over
    the first 5 waypoints (first waypoint fixed). (K, N, 4) for K weights."""
    weights = np.atleast_1d(np.asarray(weights, dtype=float))
    ramp = np.minimum(np.arange(len(traj)) / 5.0, 1.0)
    out = np.repeat(traj[None], weights.size, axis=0)
    out[:, :, axis] += 0.03 * weights[:, None] * ramp[None, :]
    return out


# --- DTW -----------------------------------------------------------------------------


def test_dtw_matches_a_hand_computed_1d_case():
    # cost |a_i - b_j|: [[0, 2], [1, 1], [2, 0]]; best path (0,0) (1,0)/(1,1) (2,1): 0 + 1 + 0
    assert metrics.dtw_distance([[0.0], [1.0], [2.0]], [[0.0], [2.0]]) == pytest.approx(1.0)


def test_dtw_matches_a_hand_computed_2d_case():
    a = [[0.0, 0.0], [1.0, 0.0]]
    b = [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0]]
    # cost rows [0, 1, sqrt2], [1, sqrt2, 1]; D row 0: 0, 1, 1 + sqrt2;
    # D row 1: 1, sqrt2 + min(0, 1, 1) = sqrt2, 1 + min(1 + sqrt2, sqrt2, 1) = 2
    assert metrics.dtw_distance(a, b) == pytest.approx(2.0)
    assert metrics.dtw_distance(b, a) == pytest.approx(2.0)
    assert metrics.dtw_distance(a, a[:1]) == pytest.approx(1.0)
    assert math.isclose(metrics.dtw_distance([[0.0, 0.0]], b), 0.0 + 1.0 + math.sqrt(2))


@pytest.mark.parametrize("n, m", [(40, 40), (40, 25), (7, 13), (1, 5)])
def test_dtw_agrees_with_dtw_python(n, m):
    rng = np.random.default_rng(n * 100 + m)
    a = rng.normal(size=(n, 4))
    b = rng.normal(size=(m, 4))
    ref = dtw(a, b, dist_method="euclidean", step_pattern="symmetric1", distance_only=True)
    assert metrics.dtw_distance(a, b) == pytest.approx(ref.distance, rel=1e-12)


def test_dtw_of_a_trajectory_with_itself_is_zero(trajs):
    assert metrics.dtw_distance(trajs[0], trajs[0]) == 0.0


def test_batch_dtw_equals_single_dtw(trajs):
    rng = np.random.default_rng(2)
    candidates = trajs[None, 0] + rng.normal(scale=0.05, size=(300, 40, 4))  # > one chunk
    batch = metrics.dtw_batch(candidates, trajs[1])
    single = [metrics.dtw_distance(c, trajs[1]) for c in candidates[::37]]
    np.testing.assert_allclose(batch[::37], single, rtol=1e-12)
    pairs = metrics.dtw_pairs(candidates[:6], trajs)
    np.testing.assert_allclose(
        pairs, [metrics.dtw_distance(c, t) for c, t in zip(candidates[:6], trajs, strict=True)]
    )


# --- cartesian sweep -------------------------------------------------------------------


def test_sweep_weights_run_from_minus_to_plus_2_5_with_an_exact_zero():
    assert metrics.SWEEP_WEIGHTS.size == 51
    assert metrics.SWEEP_WEIGHTS[0] == -2.5 and metrics.SWEEP_WEIGHTS[-1] == 2.5
    assert 0.0 in metrics.SWEEP_WEIGHTS


@pytest.mark.parametrize("direction, expected_sign", [((0, 0, 1.0), 1.0), ((0, 0, -1.0), -1.0)])
def test_sweep_finds_the_sign_of_a_ground_truth_shift(trajs, direction, expected_sign):
    """An up (down) ground-truth output is explained by a positive (negative) z weight."""
    for traj in trajs:
        judged = groundtruth.cartesian_ground_truth(traj, direction)
        w = metrics.cartesian_sweep_weight(
            lambda t, weights: _ramp_shift(t, 2, weights), traj, judged, batched=True
        )
        assert np.sign(w) == expected_sign
        assert 1.5 <= abs(w) <= 2.5  # ~0.066 shift / 0.03 per unit weight


def test_sweep_one_weight_at_a_time_gives_the_same_answer(trajs):
    judged = groundtruth.cartesian_ground_truth(trajs[2], (1.0, 0.0, 0.0))
    batched = metrics.cartesian_sweep_weight(
        lambda t, weights: _ramp_shift(t, 0, weights), trajs[2], judged, batched=True
    )
    single = metrics.cartesian_sweep_weight(lambda t, w: _ramp_shift(t, 0, w)[0], trajs[2], judged)
    assert single == batched > 0


def test_sweep_of_an_unchanged_output_is_zero(trajs):
    w = metrics.cartesian_sweep_weight(
        lambda t, weights: _ramp_shift(t, 1, weights), trajs[3], trajs[3], batched=True
    )
    assert w == 0.0


def test_ties_are_resolved_towards_zero():
    costs = np.ones(metrics.SWEEP_WEIGHTS.size)
    assert metrics.best_weight(costs) == 0.0
    costs[:3] = 0.5
    assert metrics.best_weight(costs) == -2.3


def test_sweep_over_many_samples_equals_one_by_one(trajs):
    axes = [0, 1, 2, 0, 1, 2]
    signs = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0]
    judged = np.stack(
        [
            groundtruth.cartesian_ground_truth(t, np.eye(3)[a] * s)
            for t, a, s in zip(trajs, axes, signs, strict=True)
        ]
    )
    candidates = np.stack(
        [_ramp_shift(t, a, metrics.SWEEP_WEIGHTS) for t, a in zip(trajs, axes, strict=True)]
    )
    many = metrics.sweep_best_weights(candidates, judged)
    one_by_one = [
        metrics.best_weight(metrics.dtw_batch(c, j))
        for c, j in zip(candidates, judged, strict=True)
    ]
    np.testing.assert_array_equal(many, one_by_one)
    np.testing.assert_array_equal(np.sign(many), signs)


# --- closest approach ----------------------------------------------------------------


def test_closest_distance_ignores_the_speed_column():
    traj = np.array([[0.0, 0.0, 0.0, 9.0], [0.3, 0.0, 0.0, -9.0]])
    assert metrics.closest_distance(traj, [0.2, 0.0, 0.1]) == pytest.approx(math.sqrt(0.02))
