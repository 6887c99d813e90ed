"""Speed features: change how fast the path is followed, never the path itself.

Two meanings of the speed column, chosen by the scene's format:
- LaTTe scenes carry a normalised speed value that may be negative (generator:
  [-0.3, 0.3]), so the change is additive: speed + s * w * 0.1.
- Native scenes carry a speed *scale* per waypoint (1 = the robot's nominal speed; the
  robot stage turns it into timing, capped at the joint limits), so the change is a
  factor: scale * 1.5 ** (s * w).
For a feature tied to an object the change is weighted by a smooth bump that is 1 at
the waypoint closest to the object and falls to 0 at radius r (0.3) from it.
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.profiles import falloff
from extract_chat.deformation.registry import DeformRequest, DeformResult, register

ADDITIVE_STEP = 0.1
"""LaTTe-format change for w = 1 [normalised speed units]."""
SCALE_BASE = 1.5
"""Native-format factor for w = 1."""
MIN_SCALE, MAX_SCALE = 0.1, 4.0
LOCAL_RADIUS = 0.3
LATTE_FORMATS = ("latte-generator", "latte-sample")


def local_weight(request: DeformRequest) -> np.ndarray:
    """1 everywhere for a whole-motion feature; the bump around the object otherwise."""
    traj = request.trajectory
    obj = request.obj
    if obj is None:
        return np.ones(len(traj))
    d = np.linalg.norm(traj.positions - obj.position[None, :], axis=1)
    radius = float(request.params.get("radius", LOCAL_RADIUS))
    d_min = float(d.min())
    return falloff(d - d_min, 0.0, radius)


@register("speed")
def speed(request: DeformRequest) -> DeformResult:
    traj = request.trajectory
    sign = 1.0 if float(request.params.get("sign", 1)) >= 0 else -1.0
    w = float(request.intensity)
    weight = local_weight(request)
    notes: list[str] = []
    where = "" if request.obj is None else f" near the {request.obj.name}"
    if request.scene.source_format in LATTE_FORMATS:
        before = np.zeros(len(traj)) if traj.speed is None else traj.speed
        after = before + sign * w * ADDITIVE_STEP * weight
        mask = weight > 0.5
        change = float(np.mean(after[mask] - before[mask]))
        effect = f"speed {'+' if change >= 0 else '-'}{abs(change):.2f}{where}"
    else:
        before = np.ones(len(traj)) if traj.speed is None else traj.speed
        factor = SCALE_BASE ** (sign * w * weight)
        wanted = before * factor
        after = np.clip(wanted, MIN_SCALE, MAX_SCALE)
        if np.any(after != wanted):
            limit = "fastest" if sign > 0 else "slowest"
            notes.append(f"at the {limit} speed scale allowed (x{MAX_SCALE if sign > 0 else MIN_SCALE:g})")
        mask = weight > 0.5
        ratio = float(np.mean(after[mask]) / np.mean(before[mask]))
        effect = f"{'faster' if ratio >= 1 else 'slower'} x{ratio:.2f}{where}"
        change = ratio
    return DeformResult(
        trajectory=traj.with_speed(after),
        effect=effect,
        state=request.state,
        measures={"speed_change": change},
        notes=tuple(notes),
    )
