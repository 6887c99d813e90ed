"""A clamped cubic spline (at rest at both ends) through joint waypoints, in NumPy.

Why not `scipy.interpolate.CubicSpline`: importing `scipy.interpolate` costs 0.3-0.5 s
on this project's 2-core target, and the robot stage needs a spline for the very first
trajectory, so every start of the chat paid it before the first correction. This is the
textbook moment formulation of the same spline (one tridiagonal solve per set of
waypoints); `tests/unit/test_spline.py` checks it against SciPy's `CubicSpline(...,
bc_type="clamped")`, which stays the reference.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ClampedCubic:
    """Piecewise cubic through (`knots[i]`, `values[i]`) with zero first derivative at
    both ends. `coefficients` is (4, N-1, nq) as SciPy's `CubicSpline.c`: on segment i,
    c[0] x^3 + c[1] x^2 + c[2] x + c[3] with x = t - knots[i]."""

    knots: np.ndarray
    coefficients: np.ndarray

    def at_knots(self, derivative: int) -> np.ndarray:
        """The spline's `derivative`-th derivative (1 or 2) at every knot, (N, nq)."""
        c = self.coefficients
        h = np.diff(self.knots)[:, None]
        if derivative == 1:
            last = 3.0 * c[0, -1] * h[-1] ** 2 + 2.0 * c[1, -1] * h[-1] + c[2, -1]
            return np.vstack([c[2], last])
        if derivative == 2:
            last = 6.0 * c[0, -1] * h[-1] + 2.0 * c[1, -1]
            return np.vstack([2.0 * c[1], last])
        raise ValueError("derivative must be 1 or 2")


def clamped_cubic(knots: np.ndarray, values: np.ndarray) -> ClampedCubic:
    """The clamped cubic spline through `values` (N, nq) at increasing `knots` (N,), N >= 2.

    Unknowns are the second derivatives M at the knots. Interior rows:
    h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = 6 (d[i] - d[i-1]), with d the
    segment slopes; the end rows set the first derivative to zero. The matrix is
    strictly diagonally dominant, so the Thomas algorithm (no pivoting) is stable."""
    t = np.asarray(knots, dtype=float)
    q = np.asarray(values, dtype=float)
    if q.ndim != 2 or t.shape != (len(q),) or len(q) < 2:
        raise ValueError("need N >= 2 knots and (N, nq) values")
    h = np.diff(t)
    if not np.all(h > 0):
        raise ValueError("knots must increase")
    n = len(t)
    slope = np.diff(q, axis=0) / h[:, None]  # (N-1, nq)
    lower = np.zeros(n)
    diag = np.empty(n)
    upper = np.zeros(n)
    rhs = np.empty_like(q)
    diag[0], upper[0], rhs[0] = 2.0 * h[0], h[0], 6.0 * slope[0]
    diag[-1], lower[-1], rhs[-1] = 2.0 * h[-1], h[-1], -6.0 * slope[-1]
    if n > 2:
        lower[1:-1] = h[:-1]
        diag[1:-1] = 2.0 * (h[:-1] + h[1:])
        upper[1:-1] = h[1:]
        rhs[1:-1] = 6.0 * (slope[1:] - slope[:-1])
    moments = _solve_tridiagonal(lower, diag, upper, rhs)
    m0, m1 = moments[:-1], moments[1:]
    hh = h[:, None]
    coefficients = np.stack([
        (m1 - m0) / (6.0 * hh),
        0.5 * m0,
        slope - hh * (2.0 * m0 + m1) / 6.0,
        q[:-1],
    ])
    return ClampedCubic(t, coefficients)


def _solve_tridiagonal(lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """x with lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i] (every column of rhs)."""
    n = len(diag)
    c = np.empty(n)
    d = np.empty_like(rhs)
    c[0] = upper[0] / diag[0]
    d[0] = rhs[0] / diag[0]
    for i in range(1, n):
        denominator = diag[i] - lower[i] * c[i - 1]
        c[i] = upper[i] / denominator
        d[i] = (rhs[i] - lower[i] * d[i - 1]) / denominator
    x = np.empty_like(rhs)
    x[-1] = d[-1]
    for i in range(n - 2, -1, -1):
        x[i] = d[i] - c[i] * x[i + 1]
    return x
