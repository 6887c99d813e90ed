"""Independent ground truth for LaTTe-style corrections: a force relaxation, batched.

Why it is its own module: the benchmark must not grade our deformations with our own
answer key, so nothing here imports `extract_chat.deformation` (a test checks it).
It rebuilds the LaTTe generator's ground truth from the description in
docs/latte-benchmark.md, not from its code.

The relaxation (1000 steps, first waypoint fixed) moves every point by the sum of its
forces times the sample's mean waypoint spacing [m] (of the input, so the step size is
fixed per sample). Where the description leaves room, the readings chosen are:
- spring (k = -0.1): a spring along every segment whose rest length is the segment's
  input length, force k * (length - rest length) along the segment, so the path keeps
  its local spacing while it moves;
- smoothness (k = 0.5): the gradient of the energy k/2 * |second difference|^2 of the
  *displacement* from the input, i.e. -k * D2^T D2 (p - p_input). Two simpler readings
  were measured and rejected: k times the plain second difference (of the displacement:
  the shift rises too slowly, mean 0.063, 95 % only by waypoint 9; of the position:
  the path itself is smoothed, corners move by up to 0.25 with no correction at all).
  On the displacement, a sample with no external force stays exactly the input;
- pull-back: -0.05 * (p - p_input);
- external: dist pushes with constant magnitude 0.005 * s * w along the unit vector
  object -> point for points with 0.05 < distance < locality_factor [m] (s = +1
  further, -1 closer); cartesian pushes 0.004 along the direction on every point.
Everything is vectorised over samples (see `relax`), so a chunk of thousands of
samples relaxes in about a second.

Measured with `python -m extract_chat.evaluation.groundtruth` (`measure`: 400 generator
paths, seed 0; the description's figures in brackets):
- cartesian: shift along the axis, mean over waypoints, 0.066, 5..95 % 0.053..0.074
  [about 0.068, 0.052..0.077]; exactly 0 at waypoint 0; 95 % of the final shift
  reached by waypoint 4 (median) [flat from about the 5th waypoint]; off-axis motion
  at most 0.005 (where the path has a sharp corner), mean 0.0002.
- dist: mean |change of the closest distance| over all samples 0.045 / 0.063 / 0.089
  for w = 0.7 / 1.0 / 1.5 [0.042 / 0.064 / 0.092]; over only the samples whose closest
  point lies inside (0.05, locality) 0.049 / 0.068 / 0.096.

Speed (our own rule, the original labels are unusable): add s * w * 0.1 to the speed
column; a change tied to an object is weighted by a raised-cosine bump that is 1 at the
waypoint closest to the object and 0 from `locality_factor` [m] away from that waypoint.
The path itself is unchanged.
"""

from __future__ import annotations

import numpy as np

from extract_chat.evaluation.paths import random_trajectory

RELAX_STEPS = 1000
SPRING_K = -0.1
SMOOTH_K = 0.5
PULL_BACK_K = -0.05
DIST_FORCE = 0.005
"""Magnitude of the dist push per unit intensity (times s * w)."""
DIST_MIN_M = 0.05
"""Points closer than this to the object feel no dist force [m]."""
CARTESIAN_FORCE = 0.004
SPEED_DELTA = 0.1
"""Speed added per unit intensity (times s * w), in the speed column's units."""


def _as_batch(traj: np.ndarray) -> tuple[np.ndarray, bool]:
    arr = np.asarray(traj, dtype=float)
    if arr.ndim == 2:
        return arr[None], True
    if arr.ndim != 3 or arr.shape[-1] < 3:
        raise ValueError(f"expected (S, N, 4) or (N, 4) trajectories, got {arr.shape}")
    return arr, False


def _per_sample(values, n_samples: int, what: str) -> np.ndarray:
    arr = np.broadcast_to(np.asarray(values, dtype=float), (n_samples,))
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what} must be finite")
    return arr


def relax(
    input_xyz: np.ndarray,
    cartesian_force: np.ndarray,
    obj_pos: np.ndarray,
    dist_force: np.ndarray,
    locality_factor: np.ndarray,
    steps: int = RELAX_STEPS,
) -> np.ndarray:
    """Relax paths (S, N, 3) under the external forces; returns new (S, N, 3) paths.

    cartesian_force (S, 3) is the constant push on every point (0 for dist samples);
    dist_force (S,) is the signed magnitude s * w * 0.005 of the push away from
    obj_pos (S, 3) (0 for cartesian samples), felt inside (0.05, locality_factor) [m].
    Both kinds may share a batch; a batch with no dist force skips that work.

    Speed: the loop runs in float32 on a (N, 3, S) layout, elementwise on contiguous
    rows (3x faster than float64; the displacement differs by < 1e-7, below the 6
    decimals the generator writes). Only elementwise operations, no BLAS product: those
    round each sample the same whatever else shares its batch, so a dataset does not
    depend on how it was chunked.
    """
    p0_f64 = np.asarray(input_xyz, dtype=float)
    n_samples, n_points, _ = p0_f64.shape
    dtype = np.float32
    p0 = np.ascontiguousarray(p0_f64.transpose(1, 2, 0)).astype(dtype)  # (N, 3, S)
    seg0 = p0[1:] - p0[:-1]
    rest_len = np.sqrt(np.einsum("nks,nks->ns", seg0, seg0))  # (N-1, S)
    spacing = rest_len.mean(axis=0)  # (S,), the step size of each sample
    smooth_step = (SMOOTH_K * spacing).astype(dtype)
    pull_back_step = (PULL_BACK_K * spacing).astype(dtype)
    cart_step = (np.asarray(cartesian_force, dtype=float).T * spacing).astype(dtype)  # (3, S)
    spring_step = (SPRING_K * spacing).astype(dtype)
    dist_f = np.asarray(dist_force, dtype=float).reshape(n_samples)
    has_dist = bool(np.any(dist_f != 0))
    dist_step = (dist_f * spacing).astype(dtype)
    obj = np.asarray(obj_pos, dtype=float).reshape(n_samples, 3).T[None].astype(dtype)
    locality = np.asarray(locality_factor, dtype=float).reshape(n_samples).astype(dtype)

    p = p0.copy()
    disp = np.zeros_like(p0)
    for _ in range(steps):
        # smoothness -k D2^T D2 disp, spread from the second differences, + pull-back
        d2 = disp[:-2] - 2.0 * disp[1:-1]
        d2 += disp[2:]
        d2 *= smooth_step
        step = disp * pull_back_step
        step[:-2] -= d2
        step[1:-1] += 2.0 * d2
        step[2:] -= d2
        step += cart_step
        # springs along segments, rest length = input length; force on the far end
        seg = p[1:] - p[:-1]
        seg_len = np.sqrt(np.einsum("nks,nks->ns", seg, seg))
        pull = (seg_len - rest_len) * spring_step / np.maximum(seg_len, 1e-12)
        seg *= pull[:, None]
        step[1:] += seg
        step[:-1] -= seg
        if has_dist:
            away = p - obj
            d = np.sqrt(np.einsum("nks,nks->ns", away, away))
            active = (d > DIST_MIN_M) & (d < locality)
            away *= np.where(active, dist_step / np.maximum(d, 1e-12), 0.0)[:, None]
            step += away
        step[0] = 0.0  # the first waypoint stays where it is
        disp += step
        p += step
    # input + float32 displacement: the first waypoint (and any unforced path) comes
    # back bit-exact, float32 rounding only touches what actually moved
    return p0_f64 + disp.transpose(2, 0, 1).astype(float)


def cartesian_ground_truth(input_traj: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Corrected trajectories for "go <direction>": (S, N, 4) or (N, 4) in, same out.

    direction (S, 3) or (3,) is a unit world vector (LaTTe frame: right = +x,
    front = +y, up = +z). Speed is unchanged.
    """
    traj, single = _as_batch(input_traj)
    n_samples = traj.shape[0]
    direction = np.broadcast_to(np.asarray(direction, dtype=float), (n_samples, 3))
    out = traj.copy()
    out[..., :3] = relax(
        traj[..., :3],
        CARTESIAN_FORCE * direction,
        np.zeros((n_samples, 3)),
        np.zeros(n_samples),
        np.ones(n_samples),
    )
    return out[0] if single else out


def distance_ground_truth(
    input_traj: np.ndarray,
    obj_pos: np.ndarray,
    sign: np.ndarray,
    intensity: np.ndarray,
    locality_factor: np.ndarray,
) -> np.ndarray:
    """Corrected trajectories for "further from / closer to" an object (sign +1 / -1).

    obj_pos (S, 3), sign, intensity w and locality_factor [m] per sample (or scalars).
    Speed is unchanged.
    """
    traj, single = _as_batch(input_traj)
    n_samples = traj.shape[0]
    signed = _per_sample(sign, n_samples, "sign") * _per_sample(intensity, n_samples, "intensity")
    out = traj.copy()
    out[..., :3] = relax(
        traj[..., :3],
        np.zeros((n_samples, 3)),
        np.broadcast_to(np.asarray(obj_pos, dtype=float), (n_samples, 3)),
        DIST_FORCE * signed,
        _per_sample(locality_factor, n_samples, "locality_factor"),
    )
    return out[0] if single else out


def locality_bump(traj_xyz: np.ndarray, obj_pos: np.ndarray, locality_factor) -> np.ndarray:
    """Weights (S, N) or (N,): 1 at the waypoint closest to the object, raised cosine to
    0 at `locality_factor` [m] (Euclidean) from that waypoint, 0 beyond."""
    xyz, single = _as_batch(traj_xyz)
    xyz = xyz[..., :3]
    n_samples = xyz.shape[0]
    obj = np.broadcast_to(np.asarray(obj_pos, dtype=float), (n_samples, 3))
    locality = _per_sample(locality_factor, n_samples, "locality_factor")[:, None]
    to_obj = np.linalg.norm(xyz - obj[:, None, :], axis=2)
    closest = xyz[np.arange(n_samples), np.argmin(to_obj, axis=1)]
    r = np.linalg.norm(xyz - closest[:, None, :], axis=2)
    bump = np.where(r < locality, 0.5 * (1.0 + np.cos(np.pi * np.minimum(r / locality, 1.0))), 0.0)
    return bump[0] if single else bump


def speed_ground_truth(
    input_traj: np.ndarray,
    sign: np.ndarray,
    intensity: np.ndarray,
    obj_pos: np.ndarray | None = None,
    locality_factor: np.ndarray | None = None,
) -> np.ndarray:
    """Corrected trajectories for "faster / slower" (sign +1 / -1): speed += s * w * 0.1.

    With obj_pos (S, 3) the change is local: weighted by `locality_bump`. A row of
    obj_pos that is all NaN marks a sample whose change is global, so one batch can mix
    both. The path is unchanged.
    """
    traj, single = _as_batch(input_traj)
    n_samples, n_points = traj.shape[:2]
    delta = (
        SPEED_DELTA
        * _per_sample(sign, n_samples, "sign")
        * _per_sample(intensity, n_samples, "intensity")
    )
    weight = np.ones((n_samples, n_points))
    if obj_pos is not None:
        obj = np.broadcast_to(np.asarray(obj_pos, dtype=float), (n_samples, 3))
        local = ~np.isnan(obj).any(axis=1)
        if local.any():
            if locality_factor is None:
                raise ValueError("a local speed change needs locality_factor")
            loc = _per_sample(locality_factor, n_samples, "locality_factor")
            weight[local] = locality_bump(traj[local], obj[local], loc[local])
    out = traj.copy()
    out[..., 3] += delta[:, None] * weight
    return out[0] if single else out


def measure(n_samples: int = 400, seed: int = 0) -> dict[str, float]:
    """The magnitudes quoted in the module docstring, on fresh generator paths.

    cartesian: shift along the axis (mean over waypoints), its 5th/95th percentiles
    and the first waypoint reaching 95 % of the final shift (median); dist: mean
    |change of the closest distance| per intensity, over samples whose closest
    distance lies inside (0.05, locality) ("inside") and over all samples ("all").
    """
    rng = np.random.default_rng(seed)
    trajs = np.stack([random_trajectory(rng) for _ in range(n_samples)])
    axes = np.eye(3)[rng.integers(0, 3, n_samples)] * rng.choice((-1.0, 1.0), (n_samples, 1))
    moved = cartesian_ground_truth(trajs, axes)[..., :3] - trajs[..., :3]
    along = np.einsum("snk,sk->sn", moved, axes)
    shift = along.mean(axis=1)
    off_axis = np.linalg.norm(moved - along[..., None] * axes[:, None, :], axis=2)
    reached = np.argmax(along >= 0.95 * along[:, -1:], axis=1)
    result = {
        "cart_shift_mean": float(shift.mean()),
        "cart_shift_p5": float(np.percentile(shift, 5)),
        "cart_shift_p95": float(np.percentile(shift, 95)),
        "cart_first_shift": float(np.abs(along[:, 0]).max()),
        "cart_95pct_waypoint_median": float(np.median(reached)),
        "cart_off_axis_max": float(off_axis.max()),
    }
    obj = rng.uniform(-0.3, 0.3, (n_samples, 3))
    locality = rng.uniform(0.3, 0.9, n_samples)
    sign = rng.choice((-1.0, 1.0), n_samples)

    def closest(xyz):
        return np.linalg.norm(xyz[..., :3] - obj[:, None, :], axis=2).min(axis=1)

    before = closest(trajs)
    inside = (before > DIST_MIN_M) & (before < locality)
    for w in (0.7, 1.0, 1.5):
        change = closest(distance_ground_truth(trajs, obj, sign, w, locality)) - before
        result[f"dist_w{w}_inside"] = float(np.abs(change[inside]).mean())
        result[f"dist_w{w}_all"] = float(np.abs(change).mean())
    return result


if __name__ == "__main__":
    for key, value in measure().items():
        print(f"{key:28s} {value:.4f}")
