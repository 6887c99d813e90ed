"""The generator's random paths: splined random walks, normalised like LaTTe's.

Why it is its own module: both the sample generator and the ground truth's
calibration (`groundtruth.measure`) draw these paths, and the generator also needs the
ground truth; with the paths here, neither of those two imports the other's caller
(no cycle between `generator` and `groundtruth`).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import make_interp_spline

N_WAYPOINTS = 40
HALF_RANGE_M = 0.3
"""Positions and generator speeds lie in [-0.3, 0.3]."""
WALK_STEPS = (50, 100)
CONTROL_POINTS = (3, 15)
ROUND_DECIMALS = 6


def _normalise(values: np.ndarray) -> np.ndarray:
    """(p - min) / largest extent * 0.6 - 0.3, per column min: largest axis spans
    exactly [-0.3, 0.3], the others start at -0.3."""
    low = values.min(axis=0)
    extent = float((values.max(axis=0) - low).max())
    return (values - low) / extent * (2 * HALF_RANGE_M) - HALF_RANGE_M


def _splined_walk(rng: np.random.Generator, n_dims: int) -> np.ndarray:
    """A unit-step random walk along the axes, splined through a few of its points and
    resampled to 40, normalised; redrawn in the (rare) case it does not move."""
    while True:
        n_steps = int(rng.integers(*WALK_STEPS))
        axes = rng.integers(0, n_dims, n_steps)
        signs = rng.choice((-1.0, 1.0), n_steps)
        steps = np.zeros((n_steps, n_dims))
        steps[np.arange(n_steps), axes] = signs
        walk = np.vstack([np.zeros((1, n_dims)), np.cumsum(steps, axis=0)])
        n_ctrl = int(rng.integers(*CONTROL_POINTS))
        idx = np.round(np.linspace(0, n_steps, n_ctrl)).astype(int)
        t_ctrl = np.linspace(0.0, 1.0, n_ctrl)
        spline = make_interp_spline(t_ctrl, walk[idx], k=min(3, n_ctrl - 1))
        curve = spline(np.linspace(0.0, 1.0, N_WAYPOINTS))
        if np.ptp(curve, axis=0).max() > 1e-9:
            return _normalise(curve)


def random_trajectory(rng: np.random.Generator) -> np.ndarray:
    """A 40 x 4 generator-format trajectory: splined 3-D walk and its own speed walk."""
    xyz = _splined_walk(rng, 3)
    speed = _splined_walk(rng, 1)
    return np.round(np.hstack([xyz, speed]), ROUND_DECIMALS)
