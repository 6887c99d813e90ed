"""Cartesian features: shift the whole path along a direction the person names.

    deformed_i = initial_i + w * A * ramp(i) * u

`u` is the world vector of the template's semantic direction (right/left/forward/back/
up/down), resolved by the scene's `Frame`, so "left" means the person's left in every
frame. `A` is 0.07 scene units (7 cm in metric scenes), the size of LaTTe's ground-truth
cartesian change (0.068 on average); an explicit amount ("5 cm lower") replaces w * A.
`ramp` is 0 at the first waypoint (the robot is there) and full from the fifth on.
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.profiles import format_length, start_ramp
from extract_chat.deformation.registry import AmountReport, DeformRequest, DeformResult, register

DEFAULT_SHIFT = 0.07
"""Shift of a plain (w = 1) cartesian correction, in scene units."""


def shift_vector(request: DeformRequest) -> tuple[np.ndarray, float]:
    direction = str(request.params.get("direction", ""))
    u = request.scene.frame.direction(direction)
    magnitude = request.amount if request.amount is not None else request.intensity * DEFAULT_SHIFT
    return u, float(magnitude)


def shift_profile(n: int) -> np.ndarray:
    return start_ramp(n)


@register("cartesian")
def cartesian(request: DeformRequest) -> DeformResult:
    traj = request.trajectory
    u, magnitude = shift_vector(request)
    offsets = magnitude * shift_profile(len(traj))[:, None] * u[None, :]
    new_positions = traj.positions + offsets
    direction = str(request.params["direction"])
    word = direction if magnitude >= 0 else {"up": "down", "down": "up", "left": "right", "right": "left",
                                              "forward": "back", "back": "forward"}[direction]
    effect = f"{word} {format_length(magnitude, request.scene.units)}"
    report = None
    if request.amount is not None:  # the full-weight waypoints move by exactly the amount
        report = AmountReport("shift", float(request.amount), magnitude, request.scene.units)
    return DeformResult(
        trajectory=traj.with_positions(new_positions),
        effect=effect,
        state=request.state,
        measures={"shift": magnitude},
        amount=report,
    )


def sweep(positions: np.ndarray, direction: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """The cartesian deformation for many weights at once: (K, N, 3), for the paper's
    accuracy sweep (w from -2.5 to 2.5)."""
    profile = shift_profile(len(positions))
    return positions[None] + (weights[:, None, None] * DEFAULT_SHIFT) * profile[None, :, None] * direction[None, None, :]
