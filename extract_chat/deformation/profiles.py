"""Smooth weight profiles shared by the deformation functions.

All are C1 (continuous with a continuous slope), so a deformed path has no kinks where a
force starts or stops, and all are pure numpy on arrays of any length.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

START_RAMP_WAYPOINTS = 4
"""The shift grows from 0 at the first waypoint to full at this index (LaTTe's ground
truth is flat from about the 5th waypoint on)."""


def smoothstep(t: np.ndarray) -> np.ndarray:
    """3t^2 - 2t^3 on [0, 1], clamped outside: 0 -> 0, 1 -> 1, zero slope at both ends."""
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def start_ramp(n: int, ramp_waypoints: int = START_RAMP_WAYPOINTS) -> np.ndarray:
    """Weights (n,) rising smoothly from 0 at waypoint 0 to 1 at `ramp_waypoints`.

    The first waypoint is where the robot is, so it never moves. Read-only and made once
    per length (every correction of a path reads it)."""
    return _start_ramp(n, ramp_waypoints)


@lru_cache(maxsize=256)
def _start_ramp(n: int, ramp_waypoints: int) -> np.ndarray:
    k = max(1, min(ramp_waypoints, n - 1))
    ramp = smoothstep(np.arange(n) / k)
    ramp.setflags(write=False)
    return ramp


def falloff(d: np.ndarray, inner: float, outer: float) -> np.ndarray:
    """1 for d <= inner, smoothly down to 0 at d >= outer (a C1 bump in distance)."""
    if outer <= inner:
        return (d <= inner).astype(float)
    return 1.0 - smoothstep((d - inner) / (outer - inner))


def format_length(value: float, units: str) -> str:
    """A length for people: centimetres for metric scenes, plain numbers otherwise."""
    if units == "m":
        return f"{abs(value) * 100:.1f} cm"
    return f"{abs(value):.3f} {units}".rstrip()
