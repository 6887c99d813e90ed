"""Object-distance features: push the path away from an object, or pull it closer.

The paper's force acts on waypoints within radius r of the object, along the
waypoint-object direction, and is zero elsewhere. Its shape here:

    d_i      distance of waypoint i to the object, d_min the closest one
    b_i      = falloff(d_i; inner = d_min, outer = r)   1 at the closest waypoint,
               falling smoothly (C1) to 0 at r, so there is no kink at the radius
    delta_i  = s * D * b_i * ramp(i)                    s = +1 further, -1 closer
    p'_i     = p_i + delta_i * (p_i - o) / d_i

D = 0.064 * w scene units (LaTTe's ground truth moves the closest distance by about
0.064 at w = 1), or an explicit amount. So the closest approach changes by exactly D
(unless limited), and nothing beyond r moves. `ramp` keeps the first waypoint fixed.

"Closer" never enters the clearance around the object (its size + 5 cm margin in
metric scenes): each waypoint moves at most to the clearance boundary, and since it
moves along the straight line to the object it cannot overshoot through it.

An object farther than r from every waypoint would make the paper's fixed radius do
nothing at all, which a user reads as "it ignored me". Then, and when the path only
grazes the radius, the radius grows to reach the nearest part of the path
(d_min + r / 3) and the result says so in its notes.
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.profiles import falloff, format_length, start_ramp
from extract_chat.deformation.registry import DeformRequest, DeformResult, register

DEFAULT_RADIUS = 0.3
"""The paper's radius of deformation r [scene units]."""
DEFAULT_CHANGE = 0.064
"""Change of the closest distance for w = 1 [scene units]."""
CLEARANCE_MARGIN_M = 0.05
"""Margin added to an object's size: "closer" stops this far from its surface [m]."""
CLEARANCE_SLACK_M = 0.005
"""Extra room kept beyond that margin, so a path pulled as close as allowed still passes
the robot stage's clearance check (same 5 cm margin) between waypoints too [m]."""
MIN_BAND_FRACTION = 1 / 3
"""The part of the path that moves must reach at least r / 3 beyond the closest point."""


def clearance(request: DeformRequest) -> float:
    obj = request.obj
    assert obj is not None
    if request.scene.units == "m":
        return obj.size_radius_m + CLEARANCE_MARGIN_M + CLEARANCE_SLACK_M
    # LaTTe scenes are normalised; LaTTe's ground truth leaves points within 0.05 alone.
    return 0.05


def closest_distance(positions: np.ndarray, center: np.ndarray) -> float:
    return float(np.min(np.linalg.norm(positions - center[None, :], axis=1)))


@register("object_distance")
def object_distance(request: DeformRequest) -> DeformResult:
    obj = request.obj
    if obj is None:
        raise ValueError("object_distance needs a scene-specific feature")
    traj = request.trajectory
    params = request.params
    sign = 1.0 if float(params.get("sign", 1)) >= 0 else -1.0
    radius = float(params.get("radius", DEFAULT_RADIUS))
    change = request.amount if request.amount is not None else request.intensity * DEFAULT_CHANGE
    change = float(change)
    if change < 0:  # a negative weight means the opposite direction
        sign, change = -sign, -change

    center = obj.position
    offsets = traj.positions - center[None, :]
    d = np.linalg.norm(offsets, axis=1)
    d_min = float(d.min())
    notes: list[str] = []
    outer = radius
    if d_min + MIN_BAND_FRACTION * radius > radius:
        outer = d_min + MIN_BAND_FRACTION * radius
        where = "beyond" if d_min >= radius else "near the edge of"
        notes.append(
            f"the path passes {format_length(d_min, request.scene.units)} from the {obj.name}, "
            f"{where} the {format_length(radius, request.scene.units)} radius; "
            f"acted on the part nearest to it (radius grown to {format_length(outer, request.scene.units)})"
        )
    weight = falloff(d, d_min, outer) * start_ramp(len(traj))
    delta = sign * change * weight
    limit = clearance(request)
    if sign < 0:
        room = np.maximum(d - limit, 0.0)
        if np.any(-delta > room + 1e-12):
            notes.append(f"stopped at the {obj.name}'s clearance ({format_length(limit, request.scene.units)})")
        delta = -np.minimum(-delta, room)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(d[:, None] > 1e-9, offsets / d[:, None], 0.0)
    new_positions = traj.positions + delta[:, None] * unit
    after = closest_distance(new_positions, center)
    if sign > 0 and after < d_min + change - 1e-6 and np.argmin(np.linalg.norm(new_positions - center, axis=1)) == 0:
        notes.append(f"the start of the path, where the robot is now, stays {format_length(after, request.scene.units)} "
                     f"from the {obj.name}")
    units = request.scene.units
    effect = (
        f"closest approach to the {obj.name} {format_length(d_min, units)} -> {format_length(after, units)}"
        if units == "m"
        else f"closest approach to the {obj.name} {d_min:.3f} -> {after:.3f}"
    )
    return DeformResult(
        trajectory=traj.with_positions(new_positions),
        effect=effect,
        state=request.state,
        measures={"closest_before": d_min, "closest_after": after, "radius": outer},
        notes=tuple(notes),
    )
