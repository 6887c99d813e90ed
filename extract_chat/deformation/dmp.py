"""A discrete dynamic movement primitive (DMP), one per axis, learned from one demonstration.

ExTraCT changes the bite size "by scaling up the weight of the DMP". This module is the
DMP; `feeding.py` decides which part of the motion it models and how far to scale.

Why our own ~150 lines rather than a package (e.g. `movement-primitives`): we need one
specific, testable property -- scaling the forcing-term weights scales the motion's
*departure from a straight chord* and nothing else -- and a package's formulation
(goal-scaled forcing `f * (g - y0)`, which blows up or flips when an axis barely moves
between start and goal) would have to be worked around anyway. The maths is small.

The formulation (time normalised: the demonstration takes 1 unit, its N waypoints are
taken as equally spaced in time; real timing is the robot stage's job):

    canonical system   x(t) = exp(-alpha_x t)                       (phase, 1 -> ~0.01)
    chord              c(t) = y0 + (g - y0) m(t),  m = 10t^3 - 15t^4 + 6t^5 (minimum jerk)
    transformation     y'' = alpha (beta (c - y) + (c' - y')) + c'' + f(x)
    forcing term       f(x) = x * sum_k psi_k(x) w_k / sum_k psi_k(x),
                       psi_k(x) = exp(-h_k (x - c_k)^2)   (Gaussians, centres even in time)

With f = 0 and a start at rest the system follows the chord exactly (its attractor moves
along the chord, with the chord's velocity and acceleration fed forward), so the weights
encode only the demonstration's departure from the chord -- for a scoop, the dip into
the food. The system is linear in the weights, so a rollout at weight scale s is
`rollout(0) + s * (rollout(1) - rollout(0))` (tested); `feeding.py` uses that to find
its limits quickly. The phase gate `x` makes f vanish at the end, so every rollout
converges to the goal.

Weights are fit by locally weighted regression (one weighted least-squares problem per
basis function, closed form) to the forcing the demonstration needs, computed from a
cubic spline through the waypoints. The rollout integrates with RK4 on a grid
`SUBSTEPS` times finer than the waypoints. Measured on the bundled feeding scene: the
rollout at scale 1 reproduces the demonstration within `REPRODUCTION_TOLERANCE_M`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from extract_chat.errors import UserInputError

ALPHA = 25.0
"""Spring-damper gain alpha [1/time]; beta = alpha / 4 makes it critically damped."""
BETA = ALPHA / 4.0
ALPHA_X = float(np.log(100.0))
"""Canonical decay: the phase falls from 1 to 0.01 over the movement."""
MIN_BASIS = 10
"""Fewest basis functions; by default a DMP gets one per waypoint (at least this many)."""
SUBSTEPS = 20
"""Integration (and fitting) steps per waypoint interval."""
BASIS_OVERLAP = 0.5
"""Gaussian width as a fraction of the spacing between neighbouring centres (in phase)."""
REPRODUCTION_TOLERANCE_M = 0.002
"""Max position error of a scale-1 rollout against its demonstration [m] (the tests hold
the bundled demonstrations to it; the brief asked for < 5 mm)."""


def min_jerk(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The minimum-jerk blend m(t) and its first two derivatives for t in [0, 1]."""
    t = np.clip(t, 0.0, 1.0)
    m = t**3 * (10 - 15 * t + 6 * t**2)
    dm = 30 * t**2 * (1 - t) ** 2
    ddm = 60 * t * (1 - t) * (1 - 2 * t)
    return m, dm, ddm


@dataclass(frozen=True)
class DiscreteDMP:
    """A learned discrete DMP over D axes.

    `start`, `goal` (D,) and `start_velocity` (D,) [units, units per movement duration]
    come from the demonstration; `weights` (D, K) are the forcing-term weights;
    `centres`, `widths` (K,) the basis functions in phase.
    """

    start: np.ndarray
    goal: np.ndarray
    start_velocity: np.ndarray
    weights: np.ndarray
    centres: np.ndarray
    widths: np.ndarray

    @classmethod
    def fit(cls, positions: np.ndarray, n_basis: int | None = None) -> DiscreteDMP:
        """Learn from waypoints (N x D), taken as equally spaced over a unit duration.

        The rollout starts with the demonstration's own initial velocity, so a segment
        cut from the middle of a motion joins the waypoints before it without a kink.
        `n_basis` defaults to one Gaussian per waypoint (at least `MIN_BASIS`): LWR's
        error is largest where the motion stops, and shrinks as the basis narrows.
        """
        demo = np.asarray(positions, dtype=float)
        if demo.ndim != 2 or len(demo) < 4:
            raise UserInputError(f"a DMP needs at least 4 waypoints (N x D), got shape {demo.shape}")
        if n_basis is None:
            n_basis = max(MIN_BASIS, len(demo))
        if n_basis < 2:
            raise UserInputError(f"a DMP needs at least 2 basis functions, got {n_basis}")
        n = len(demo)
        t_demo = np.linspace(0.0, 1.0, n)
        from scipy.interpolate import CubicSpline  # here: scipy.interpolate costs ~0.3 s to import

        spline = CubicSpline(t_demo, demo, axis=0)
        t = _fine_times(n)
        y, dy, ddy = spline(t), spline(t, 1), spline(t, 2)

        centres = np.exp(-ALPHA_X * np.linspace(0.0, 1.0, n_basis))
        spacing = np.abs(np.diff(centres))
        spacing = np.append(spacing, spacing[-1])
        widths = 1.0 / (BASIS_OVERLAP * spacing) ** 2

        start, goal = demo[0], demo[-1]
        c, dc, ddc = _chord(start, goal, t)
        f_target = ddy - ddc - ALPHA * (BETA * (c - y) + (dc - dy))  # (M, D)

        x = np.exp(-ALPHA_X * t)  # (M,)
        psi = np.exp(-widths[None, :] * (x[:, None] - centres[None, :]) ** 2)  # (M, K)
        # Locally weighted regression of f = x * w_k under each psi_k (normalised
        # mixture at rollout; fitting each w_k on its own is the usual LWR choice).
        num = (psi * x[:, None]).T @ f_target  # (K, D)
        den = (psi * x[:, None] ** 2).sum(axis=0)  # (K,)
        weights = (num / np.maximum(den, 1e-12)[:, None]).T  # (D, K)
        return cls(
            start=_frozen(start),
            goal=_frozen(goal),
            start_velocity=_frozen(dy[0]),
            weights=_frozen(weights),
            centres=_frozen(centres),
            widths=_frozen(widths),
        )

    @property
    def n_axes(self) -> int:
        return len(self.start)

    def forcing(self, t: np.ndarray, weight_scale: float = 1.0) -> np.ndarray:
        """f at normalised times t (M,) -> (M, D), with the weights multiplied by the scale."""
        x = np.exp(-ALPHA_X * np.asarray(t, dtype=float))
        psi = np.exp(-self.widths[None, :] * (x[:, None] - self.centres[None, :]) ** 2)
        mix = psi / np.maximum(psi.sum(axis=1, keepdims=True), 1e-300)
        return x[:, None] * (mix @ (weight_scale * self.weights).T)

    def rollout(self, n_samples: int, weight_scale: float = 1.0) -> np.ndarray:
        """Integrate over the unit duration; positions at n_samples equally spaced times.

        The first row is exactly `start`. Pure: returns a new read-only array.
        """
        if n_samples < 2:
            raise UserInputError(f"a rollout needs at least 2 samples, got {n_samples}")
        if not np.isfinite(weight_scale):
            raise UserInputError(f"weight scale must be finite, got {weight_scale}")
        t = _fine_times(n_samples)
        dt = t[1] - t[0]
        # Forcing and chord at every RK4 stage time (steps and half steps).
        t_half = np.linspace(0.0, 1.0, 2 * (len(t) - 1) + 1)
        f = self.forcing(t_half, weight_scale)
        c, dc, ddc = _chord(self.start, self.goal, t_half)

        def accel(k: int, y: np.ndarray, v: np.ndarray) -> np.ndarray:
            return ALPHA * (BETA * (c[k] - y) + (dc[k] - v)) + ddc[k] + f[k]

        y = self.start.astype(float).copy()
        v = self.start_velocity.astype(float).copy()
        out = np.empty((len(t), self.n_axes))
        out[0] = y
        for i in range(len(t) - 1):
            k0, k1, k2 = 2 * i, 2 * i + 1, 2 * i + 2
            a1 = accel(k0, y, v)
            y2, v2 = y + 0.5 * dt * v, v + 0.5 * dt * a1
            a2 = accel(k1, y2, v2)
            y3, v3 = y + 0.5 * dt * v2, v + 0.5 * dt * a2
            a3 = accel(k1, y3, v3)
            y4, v4 = y + dt * v3, v + dt * a3
            a4 = accel(k2, y4, v4)
            y = y + dt / 6.0 * (v + 2 * v2 + 2 * v3 + v4)
            v = v + dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4)
            out[i + 1] = y
        return _frozen(out[::SUBSTEPS])


def _fine_times(n_samples: int) -> np.ndarray:
    return np.linspace(0.0, 1.0, (n_samples - 1) * SUBSTEPS + 1)


def _chord(start: np.ndarray, goal: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, ...]:
    m, dm, ddm = min_jerk(t)
    span = (goal - start)[None, :]
    return start[None, :] + m[:, None] * span, dm[:, None] * span, ddm[:, None] * span


def _frozen(arr: np.ndarray) -> np.ndarray:
    out = np.array(arr, dtype=float)
    out.setflags(write=False)
    return out
