"""Speed features: change how fast the path is followed, never the path itself.

Two meanings of the speed column, chosen by the scene's format:
- LaTTe scenes carry a normalised speed value that may be negative (generator:
  [-0.3, 0.3]), so the change is additive: speed + s * w * 0.1.
- Native scenes carry a speed *scale* per waypoint (1 = the robot's nominal speed; the
  robot stage turns it into timing, capped at the joint limits), so the change is a
  factor: scale * 1.5 ** (s * w).
For a feature tied to an object the change is weighted by a smooth bump that is 1 at
the waypoint closest to the object and falls to 0 at radius r (0.3) from it; its factor
is reported there, where it is whole ("twice as fast near the cup" reads x2.00).

Explicit amounts: a factor f ("half the speed", "three times faster") multiplies the
native scale (scale * f ** bump), within [MIN_SCALE, MAX_SCALE]; on LaTTe files it
multiplies the speed value shifted to be non-negative (the generator's values lie in
[-0.3, 0.3], the derived samples' in [0, 0.6]), so "half the speed" halves it. A bare
number on a LaTTe file ("faster by 0.2") is the additive change itself. The robot stage
may cap the native scale further (its hard limits); the dialogue reports the reached
factor from the planned durations.
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.profiles import falloff
from extract_chat.deformation.registry import AmountReport, DeformRequest, DeformResult, register

ADDITIVE_STEP = 0.1
"""LaTTe-format change for w = 1 [normalised speed units]."""
SCALE_BASE = 1.5
"""Native-format factor for w = 1."""
MIN_SCALE, MAX_SCALE = 0.1, 4.0
LOCAL_RADIUS = 0.3
LATTE_FORMATS = ("latte-generator", "latte-sample")
LATTE_SPEED_OFFSET = {"latte-generator": 0.3, "latte-sample": 0.0}
"""Added to a LaTTe speed value to make it non-negative (0 = standing still)."""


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
    mask = weight > 0.5
    # near an object, the change is said (and reported) where it is full: at the closest waypoint
    peak = np.zeros(len(traj), dtype=bool)
    peak[int(np.argmax(weight))] = True
    at = mask if request.obj is None else peak
    notes: list[str] = []
    report = None
    where = "" if request.obj is None else f" near {request.obj.readable}"
    factor = request.factor
    if request.scene.source_format in LATTE_FORMATS:
        before = np.zeros(len(traj)) if traj.speed is None else traj.speed
        if factor is not None:
            offset = LATTE_SPEED_OFFSET.get(request.scene.source_format, 0.0)
            after = (before + offset) * factor ** weight - offset
            base = float(np.mean(before[at] + offset))
            reached = float(np.mean(after[at] + offset)) / base if base > 1e-9 else 1.0
            why = "" if base > 1e-9 else "the speed value is 0 here, so a factor cannot change it"
            if why:
                notes.append(why)
            report = AmountReport("speed_factor", factor, reached, "x", capped=bool(why), why=why)
        else:
            step = request.amount if request.amount is not None else w * ADDITIVE_STEP
            after = before + sign * float(step) * weight
            if request.amount is not None:
                report = AmountReport("speed_change", sign * float(step), float(np.mean(after[at] - before[at])),
                                      request.scene.units)
        change = float(np.mean(after[at] - before[at]))
        effect = f"speed {'+' if change >= 0 else '-'}{abs(change):.2f}{where}"
    else:
        before = np.ones(len(traj)) if traj.speed is None else traj.speed
        exponent = sign * w * weight
        wanted = before * (factor ** weight if factor is not None else SCALE_BASE ** exponent)
        after = np.clip(wanted, MIN_SCALE, MAX_SCALE)
        why = ""
        if np.any(after != wanted):
            fast = bool(np.any(wanted > MAX_SCALE))
            limit = "fastest" if fast else "slowest"
            why = f"at the {limit} speed scale allowed (x{MAX_SCALE if fast else MIN_SCALE:g})"
            notes.append(why)
        ratio = float(np.mean(after[at]) / np.mean(before[at]))
        effect = f"{'faster' if ratio >= 1 else 'slower'} x{ratio:.2f}{where}"
        change = ratio
        if factor is not None:
            capped = abs(ratio / factor - 1) > 0.01
            report = AmountReport("speed_factor", factor, ratio, "x", capped=capped and bool(why), why=why)
    return DeformResult(
        trajectory=traj.with_speed(after),
        effect=effect,
        state=request.state,
        measures={"speed_change": change},
        notes=tuple(notes),
        amount=report,
    )
