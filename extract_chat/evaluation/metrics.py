"""Benchmark metrics: LaTTe's DTW, the paper's weight sweep, closest approach.

Why it is built this way:
- DTW is the cost LaTTe reports: cumulative Euclidean cost over steps (1,0), (0,1),
  (1,1), all weight 1, not normalised (dtw-python's `symmetric1`; a test checks both
  agree). The cartesian accuracy sweeps 51 weights per sample, so DTW is computed for
  many pairs at once: the dynamic programme runs over anti-diagonals (79 for 40 x 40),
  each one a few numpy operations on all pairs together. The cells of one diagonal are
  stored skewed, batch last, so every step is contiguous slicing, no fancy indexing.
- Accuracy is not here: the judge (`judge.py`) reads the change off each sample's
  ground truth. The paper judged cartesian samples by the sign of the sweep weight that
  best reproduces our own output, which grades our deformation with itself; the sweep
  survives only as a DTW figure (`scoring.best_w_sweep`).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

SWEEP_WEIGHTS = np.arange(-25, 26) / 10.0
"""w from -2.5 to 2.5 in steps of 0.1, with an exact 0.0 in the middle."""
PAIRS_PER_CHUNK = 256
"""DTW pairs per batch: small enough that a 40 x 40 batch stays in cache (128..512 measured
fastest among 64..1024, ~1.3 ms per 51-weight sweep)."""


def _as_trajectory(arr, what: str) -> np.ndarray:
    out = np.asarray(arr, dtype=float)
    if out.ndim == 1:
        out = out[:, None]
    if out.ndim != 2 or out.shape[0] == 0:
        raise ValueError(f"{what}: expected an N x D array, got shape {out.shape}")
    return out


def _dtw_chunk(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """DTW costs of pairs a[k] (N, D) and b[k] (M, D) for every k: (K,)."""
    n_pairs, n, _ = a.shape
    m = b.shape[1]
    # Euclidean cost of every cell, batch last: (N, M, K); summed one coordinate at a
    # time, which is several times faster than one big (K, N, M, D) difference
    a_t = a.transpose(2, 1, 0)  # (D, N, K)
    b_t = b.transpose(2, 1, 0)  # (D, M, K)
    cost_t = np.zeros((n, m, n_pairs))
    for dim in range(a.shape[2]):
        diff = a_t[dim][:, None, :] - b_t[dim][None, :, :]
        diff *= diff
        cost_t += diff
    np.sqrt(cost_t, out=cost_t)
    # skewed[k, i] = cost of cell (i, j = k - i) in the 1-based padded table, inf outside
    skewed = np.full((n + m + 1, n + 1, n_pairs), np.inf)
    for i in range(1, n + 1):
        skewed[i + 1 : i + m + 1, i] = cost_t[i - 1]
    before_prev = np.full((n + 1, n_pairs), np.inf)  # diagonal k - 2
    before_prev[0] = 0.0  # R[0, 0]
    prev = np.full((n + 1, n_pairs), np.inf)  # diagonal k - 1
    for k in range(2, n + m + 1):
        cur = np.empty((n + 1, n_pairs))
        cur[0] = np.inf  # R[0, k]
        body = cur[1:]
        # R[i, j] = c[i, j] + min(R[i-1, j], R[i, j-1], R[i-1, j-1])
        np.minimum(prev[:-1], prev[1:], out=body)
        np.minimum(body, before_prev[:-1], out=body)
        body += skewed[k, 1:]
        before_prev, prev = prev, cur
    return prev[n].copy()


def dtw_pairs(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """DTW cost of each pair (a[k], b[k]); a (K, N, D), b (K, M, D) -> (K,)."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.ndim != 3 or b.ndim != 3 or a.shape[0] != b.shape[0] or a.shape[2] != b.shape[2]:
        raise ValueError(f"expected (K, N, D) and (K, M, D), got {a.shape} and {b.shape}")
    out = np.empty(a.shape[0])
    for start in range(0, a.shape[0], PAIRS_PER_CHUNK):
        stop = start + PAIRS_PER_CHUNK
        out[start:stop] = _dtw_chunk(a[start:stop], b[start:stop])
    return out


def dtw_distance(a: np.ndarray, b: np.ndarray) -> float:
    """LaTTe's DTW: cumulative (not normalised) Euclidean cost of a (N, D) vs b (M, D)."""
    a = _as_trajectory(a, "a")
    b = _as_trajectory(b, "b")
    return float(dtw_pairs(a[None], b[None])[0])


def dtw_batch(candidates: np.ndarray, target: np.ndarray) -> np.ndarray:
    """DTW cost of every candidate (K, N, D) against one target (M, D): (K,)."""
    candidates = np.asarray(candidates, dtype=float)
    target = _as_trajectory(target, "target")
    return dtw_pairs(candidates, np.broadcast_to(target, (candidates.shape[0], *target.shape)))


def best_weight(costs: np.ndarray, weights: np.ndarray = SWEEP_WEIGHTS) -> float:
    """The weight of the lowest cost; among (near-)ties the one closest to 0, so a
    judged output that no weight explains better than another is not given a sign."""
    costs = np.asarray(costs, dtype=float)
    weights = np.asarray(weights, dtype=float)
    tied = costs <= costs.min() + 1e-12 * max(1.0, abs(float(costs.min())))
    tied_weights = weights[tied]
    return float(tied_weights[np.argmin(np.abs(tied_weights))])


def cartesian_sweep_weight(
    deform_fn: Callable[[np.ndarray, float], np.ndarray]
    | Callable[[np.ndarray, np.ndarray], np.ndarray],
    input_traj: np.ndarray,
    judged_traj: np.ndarray,
    weights: np.ndarray = SWEEP_WEIGHTS,
    *,
    batched: bool = False,
) -> float:
    """The sweep weight whose deformation of `input_traj` best matches `judged_traj`.

    deform_fn(input_traj, w) -> (N, D) for one weight, or with batched=True
    deform_fn(input_traj, weights) -> (K, N, D) for all at once (much faster when the
    deformation vectorises). The caller judges the sign; w = 0 means "no direction".
    """
    weights = np.asarray(weights, dtype=float)
    input_traj = _as_trajectory(input_traj, "input_traj")
    judged = _as_trajectory(judged_traj, "judged_traj")
    if batched:
        candidates = np.asarray(deform_fn(input_traj, weights), dtype=float)
    else:
        candidates = np.stack([np.asarray(deform_fn(input_traj, float(w))) for w in weights])
    if candidates.shape[0] != weights.size:
        raise ValueError(
            f"deform_fn gave {candidates.shape[0]} trajectories for {weights.size} weights"
        )
    return best_weight(dtw_batch(candidates, judged), weights)


def sweep_best_weights(
    candidates: np.ndarray, judged: np.ndarray, weights: np.ndarray = SWEEP_WEIGHTS
) -> np.ndarray:
    """Best sweep weight per sample for many samples at once.

    candidates (S, K, N, D): the K sweep deformations of each sample's input;
    judged (S, N, D): the outputs being judged. Returns (S,) weights.
    """
    candidates = np.asarray(candidates, dtype=float)
    judged = np.asarray(judged, dtype=float)
    n_samples, n_weights = candidates.shape[:2]
    targets = np.broadcast_to(judged[:, None], (n_samples, n_weights, *judged.shape[1:]))
    costs = dtw_pairs(
        candidates.reshape(n_samples * n_weights, *candidates.shape[2:]),
        targets.reshape(n_samples * n_weights, *judged.shape[1:]),
    ).reshape(n_samples, n_weights)
    return np.array([best_weight(row, weights) for row in costs])


def closest_distance(traj_xyz: np.ndarray, obj_pos: np.ndarray) -> float:
    """Distance from the object to the trajectory's closest waypoint [m].

    traj_xyz (N, 3) or (N, 4) (a speed column is ignored), obj_pos (3,).
    """
    xyz = _as_trajectory(traj_xyz, "traj_xyz")[:, :3]
    return float(np.linalg.norm(xyz - np.asarray(obj_pos, dtype=float)[:3], axis=1).min())
