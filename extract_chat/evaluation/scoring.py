"""The DTW figures of the benchmark, batched over a chunk of samples.

Why it is built this way:
- DTW to the ground truth is LaTTe's metric and reads the ground truth by itself; it
  sits beside the judge's accuracy (`judge.py`), never inside it.
- Two references make a DTW readable: copying the input (`dtw_input`), and for
  cartesian samples the same path change moved to another axis (`dtw_wrong_axis`,
  what a swapped axis would have scored).
- The paper's "best w" sweep stays as a DTW figure only: our cartesian deformation of
  the input along the ground truth's dominant axis for w in -2.5..2.5, and the DTW to
  the ground truth of the best one (`dtw_best_w`). It says how close our deformation's
  shape can get at the best weight, a floor for our cartesian DTW. Aimed at our own
  output (as the paper's accuracy did) it would only find our own weight again, so it
  is not used to decide anything.
- Every DTW of a chunk goes through one batched call (`metrics.dtw_pairs`).
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.cartesian import sweep
from extract_chat.evaluation import metrics


def as_rows4(traj) -> np.ndarray:
    """(N, 4) xyz + speed (zeros when the trajectory has none): LaTTe's DTW columns."""
    speed = np.zeros(len(traj)) if traj.speed is None else np.asarray(traj.speed, dtype=float)
    return np.column_stack([traj.positions, speed])


def wrong_axis(input_rows: np.ndarray, output_rows: np.ndarray) -> np.ndarray:
    """The same path change moved to another axis (x -> y -> z -> x): what a swapped
    axis in the cartesian deformation would have produced."""
    out = np.array(input_rows, dtype=float, copy=True)
    out[:, :3] += np.roll(output_rows[:, :3] - input_rows[:, :3], 1, axis=1)
    return out


def cartesian_candidates(input_rows: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Our cartesian deformation of the input for every sweep weight, speed kept: (K, N, 4)."""
    shifted = sweep(input_rows[:, :3], np.asarray(direction, dtype=float), metrics.SWEEP_WEIGHTS)
    speed = np.broadcast_to(input_rows[None, :, 3:], (shifted.shape[0], input_rows.shape[0], 1))
    return np.concatenate([shifted, speed], axis=2)


def dominant_axis(input_rows: np.ndarray, truth_rows: np.ndarray) -> np.ndarray:
    """Unit vector (+1 on one axis) of the ground truth's largest mean shift."""
    axis = int(np.argmax(np.abs((truth_rows[:, :3] - input_rows[:, :3]).mean(axis=0))))
    return np.eye(3)[axis]


def best_w_sweep(inputs: np.ndarray, truths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The paper's sweep aimed at the ground truth, for (S, N, 4) inputs and truths:
    per sample the weight along +axis (the truth's dominant one) whose cartesian
    deformation is closest by DTW, and that DTW. Returns ((S,), (S,))."""
    candidates = np.stack([cartesian_candidates(i, dominant_axis(i, t)) for i, t in zip(inputs, truths, strict=True)])
    n_samples, n_weights = candidates.shape[:2]
    targets = np.broadcast_to(truths[:, None], candidates.shape)
    costs = metrics.dtw_pairs(
        candidates.reshape(n_samples * n_weights, *candidates.shape[2:]),
        targets.reshape(n_samples * n_weights, *candidates.shape[2:]),
    ).reshape(n_samples, n_weights)
    best = np.argmin(costs, axis=1)
    return metrics.SWEEP_WEIGHTS[best], costs[np.arange(n_samples), best]


def dtw_figures(inputs: np.ndarray, outputs: np.ndarray, truths: np.ndarray, cartesian: np.ndarray) -> dict:
    """DTW to the ground truth of our outputs and of the inputs (S,); for the samples
    where `cartesian` (S,) bool is set also the wrong-axis variant and the best-w sweep
    (NaN elsewhere). Arrays are (S, N, 4)."""
    n = len(inputs)
    out = {
        "dtw": metrics.dtw_pairs(outputs, truths),
        "dtw_input": metrics.dtw_pairs(inputs, truths),
        "dtw_wrong_axis": np.full(n, np.nan),
        "best_w": np.full(n, np.nan),
        "dtw_best_w": np.full(n, np.nan),
    }
    cart = np.flatnonzero(cartesian)
    if cart.size:
        swapped = np.stack([wrong_axis(inputs[k], outputs[k]) for k in cart])
        out["dtw_wrong_axis"][cart] = metrics.dtw_pairs(swapped, truths[cart])
        out["best_w"][cart], out["dtw_best_w"][cart] = best_w_sweep(inputs[cart], truths[cart])
    return out
