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

A minimum distance ("at least 20 cm from the vase") is a target, not a change: the
closest approach from the object's surface (its bounding sphere) to the path, segments
between waypoints included, must reach it. D is found by a few corrections of the same
push (the closest point may move along the path as it is pushed); the first waypoint
never moves, so a start nearer than the target limits what can be reached, and the
result says so (`AmountReport`). A path already that far is left alone.
"""

from __future__ import annotations

import numpy as np

from extract_chat.deformation.profiles import (
    START_RAMP_WAYPOINTS,
    falloff,
    format_length,
    start_ramp,
)
from extract_chat.deformation.registry import AmountReport, DeformRequest, DeformResult, register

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


def _offsets_and_distances(positions: np.ndarray, center: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(positions - center, each waypoint's distance to center): `np.linalg.norm(.., axis=1)`'s
    own arithmetic (the square root of the row sums of squares, bit for bit) without its Python
    layers, worked out once per path and reused (a distance change read them three times)."""
    offsets = positions - center[None, :]
    return offsets, np.sqrt(np.add.reduce(offsets * offsets, axis=1))


def closest_distance(positions: np.ndarray, center: np.ndarray) -> float:
    return float(np.min(_offsets_and_distances(positions, center)[1]))


def path_distance(positions: np.ndarray, center: np.ndarray) -> float:
    """Closest distance from `center` to the polyline through `positions` (segments too)."""
    a, b = positions[:-1], positions[1:]
    ab = b - a
    t = np.einsum("ij,ij->i", center[None, :] - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    # np.clip's value without its Python layers (it differs at most in the sign of a zero t,
    # which moves no foot point)
    foot = a + np.minimum(np.maximum(t, 0.0), 1.0)[:, None] * ab
    return float(_offsets_and_distances(foot, center)[1].min())


def surface_gap(positions: np.ndarray, obj) -> float:
    """The path's closest approach to `obj`'s surface (its bounding sphere), segments
    between waypoints included; negative inside it [scene units]. Every closest-approach
    figure a person reads is this one (effects, notes, "is it safe?"), the quantity "at
    least 20 cm from the vase" is stated in, so the same thing never shows two numbers."""
    return path_distance(positions, obj.position) - obj.size_radius_m


def format_gap(gap: float, units: str) -> str:
    """A `surface_gap` for people: "4.0 cm", or "2.5 cm inside it" when the path enters the
    object's bounding sphere (the feeding spoon in the bowl)."""
    return format_length(gap, units) + (" inside it" if gap < 0 else "")


MIN_DISTANCE_TOLERANCE = 1e-3
PINNED_HEADLINE_FRACTION = 0.25
"""When the start's closest approach moves by less than this part of what moved past the start (a
"more" on a push the start already pins: "18.0 cm -> 18.0 cm"), the headline gives the change past
the start instead (amounts11)."""
"""A minimum distance counts as reached within this much [scene units]."""
MIN_DISTANCE_ITERATIONS = 8
MIN_DISTANCE_RAMP_PUSH = 2.0
"""At most this many times the push the full-weight part needs, to bring the start ramp
to a minimum distance too (`_reach_minimum`)."""


def _push(positions: np.ndarray, center: np.ndarray, sign: float, change: float, outer: float,
          limit: float, measured: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[np.ndarray, bool]:
    """The paper's force for a closest-distance change `change`; True when the clearance stopped it.
    `measured`: `_offsets_and_distances(positions, center)` when the caller has it already."""
    offsets, d = measured if measured is not None else _offsets_and_distances(positions, center)
    weight = falloff(d, float(d.min()), outer) * start_ramp(len(positions))
    delta = sign * change * weight
    stopped = False
    if sign < 0:
        room = np.maximum(d - limit, 0.0)
        stopped = bool(np.any(-delta > room + 1e-12))
        delta = -np.minimum(-delta, room)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.where(d[:, None] > 1e-9, offsets / d[:, None], 0.0)
    return positions + delta[:, None] * unit, stopped


@register("object_distance")
def object_distance(request: DeformRequest) -> DeformResult:
    obj = request.obj
    if obj is None:
        raise ValueError("object_distance needs a scene-specific feature")
    traj = request.trajectory
    units = request.scene.units
    params = request.params
    sign = 1.0 if float(params.get("sign", 1)) >= 0 else -1.0
    radius = float(params.get("radius", DEFAULT_RADIUS))
    change = request.amount if request.amount is not None else request.intensity * DEFAULT_CHANGE
    change = float(change)
    if change < 0:  # a negative weight means the opposite direction
        sign, change = -sign, -change

    center = obj.position
    positions = traj.positions
    measured = _offsets_and_distances(positions, center)
    d_min = float(np.min(measured[1]))
    notes: list[str] = []
    outer = radius
    if d_min + MIN_BAND_FRACTION * radius > radius:
        outer = d_min + MIN_BAND_FRACTION * radius
        where = "beyond" if d_min >= radius else "near the edge of"
        notes.append(
            f"the path passes {format_gap(surface_gap(positions, obj), units)} from {obj.readable}'s surface, "
            f"{where} the {format_length(radius, units)} radius around its centre; "
            f"acted on the part nearest to it (radius grown to {format_length(outer, units)})"
        )
    limit = clearance(request)
    report = None
    stopped = False
    if request.min_distance is not None:
        new_positions, report = _reach_minimum(request, positions, outer, notes, measured)
    else:
        new_positions, stopped = _push(positions, center, sign, change, outer, limit, measured)
        if stopped:
            notes.append(f"stopped at {obj.readable}'s clearance "
                         f"({format_gap(limit - obj.size_radius_m, units)} from its surface)")
    new_d = _offsets_and_distances(new_positions, center)[1]
    after = float(np.min(new_d))
    # the closest point is now where the robot starts (or on the ramp away from it)
    start_limits = (sign > 0 and after < d_min + change - 1e-6
                    and np.argmin(new_d) < START_RAMP_WAYPOINTS)
    moved_past_start = None
    if request.min_distance is None and start_limits:
        # what did move: the closest approach past the start's ramp ("18.0 cm -> 18.0 cm" alone
        # read as if nothing had changed)
        first = min(START_RAMP_WAYPOINTS, len(positions) - 2)
        rest_before = path_distance(positions[first:], center) - obj.size_radius_m
        rest_after = path_distance(new_positions[first:], center) - obj.size_radius_m
        past = (f"; past the start, the closest approach goes {format_gap(rest_before, units)} -> "
                f"{format_gap(rest_after, units)}" if rest_after - rest_before > MIN_DISTANCE_TOLERANCE else "")
        if past:
            moved_past_start = (rest_before, rest_after)
        notes.append(f"the start of the path, where the robot is now, stays "
                     f"{format_gap(surface_gap(new_positions, obj), units)} from {obj.readable}'s surface{past}")
    if request.amount is not None and request.min_distance is None:
        reached = after - d_min
        short = sign * reached < change - max(MIN_DISTANCE_TOLERANCE, 0.02 * change)
        if short and not notes:
            notes.append(f"the closest approach to {obj.readable} changes by {format_length(reached, units)}: "
                         "pushed further, another part of the path becomes the closest")
        elif short and (start_limits or stopped):  # how much of the amount that leaves, not only where it stops
            notes[-1] += (f", so the closest approach changes by {format_length(abs(reached), units)} of the "
                          f"{format_length(change, units)} asked")
        why = notes[-1] if short and notes else ""
        report = AmountReport("distance_change", sign * change, reached, units, capped=short and bool(why), why=why)
    # from the surface, as "is it safe?" and "at least 20 cm from" say it (`surface_gap`); the
    # amount record's change is the same from the centre or the surface
    effect = (f"closest approach to {obj.readable}'s surface {format_gap(surface_gap(positions, obj), units)} -> "
              f"{format_gap(surface_gap(new_positions, obj), units)}")
    moved = float(np.max(sign * (new_d - measured[1]))) if len(new_d) else 0.0
    if moved_past_start is not None and (surface_gap(new_positions, obj) - surface_gap(positions, obj)
                                         < PINNED_HEADLINE_FRACTION * (moved_past_start[1] - moved_past_start[0])):
        # amounts11: when the start pins the closest approach where it was, the headline says what moved
        # ("18.0 cm -> 18.0 cm" alone, on a "more", read as if nothing had changed); the start's gap follows
        effect = (f"closest approach to {obj.readable}'s surface past the start {format_gap(moved_past_start[0], units)} "
                  f"-> {format_gap(moved_past_start[1], units)} (the start stays "
                  f"{format_gap(surface_gap(new_positions, obj), units)})")
    elif abs(after - d_min) < MIN_DISTANCE_TOLERANCE and moved > MIN_DISTANCE_TOLERANCE:
        # the closest point is held by a clearance: "5.5 cm -> 5.5 cm" alone read as if nothing had
        # moved, while the path around it did
        effect = (f"closest approach to {obj.readable}'s surface stays {format_gap(surface_gap(new_positions, obj), units)}"
                  f"; the path near it comes {'further off' if sign > 0 else 'closer'} by up to "
                  f"{format_length(moved, units)}")
    return DeformResult(
        trajectory=traj.with_positions(new_positions),
        effect=effect,
        state=request.state,
        measures={"closest_before": d_min, "closest_after": after, "radius": outer},
        notes=tuple(notes),
        amount=report,
    )


def _reach_minimum(request: DeformRequest, positions: np.ndarray, outer: float,
                   notes: list[str], measured: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, AmountReport]:
    """Push away until the path's closest approach to the surface is the target (or the
    fixed start stops it); the notes say which. `measured`: `_offsets_and_distances` of
    `positions`, which every push below starts from."""
    obj = request.obj
    units = request.scene.units
    center, surface = obj.position, obj.size_radius_m
    target = float(request.min_distance)
    current = path_distance(positions, center) - surface
    shown = format_length(target, units)
    if current >= target - MIN_DISTANCE_TOLERANCE:
        notes.clear()  # nothing moves, so how it would have moved is no news
        notes.append(f"the path already keeps at least {shown} from {obj.readable}'s surface "
                     f"(closest approach {format_gap(current, units)})")
        return positions, AmountReport("min_distance", target, current, units)
    change = target - current
    new = positions
    # The start and its ramp (where the robot is now) move little or not at all, so the
    # target is sought on the rest; what the start leaves short is reported below.
    first = min(START_RAMP_WAYPOINTS, len(positions) - 2)
    for _ in range(MIN_DISTANCE_ITERATIONS):
        new, _ = _push(positions, center, 1.0, change, outer, 0.0, measured)
        rest = path_distance(new[first:], center) - surface
        if rest >= target - MIN_DISTANCE_TOLERANCE / 2:
            break
        change += target - rest + MIN_DISTANCE_TOLERANCE / 4
    # The ramp's waypoints (and the segments between them and the rest) move less: when the
    # start itself is far enough, push harder until they keep the target too, up to
    # `MIN_DISTANCE_RAMP_PUSH` times the push the rest needed, so a path that only comes
    # close in its ramp is not reported as stopped by the start (it was not).
    reached = path_distance(new, center) - surface
    most = change * MIN_DISTANCE_RAMP_PUSH
    if float(np.linalg.norm(positions[0] - center)) - surface >= target:
        for _ in range(MIN_DISTANCE_ITERATIONS):
            if reached >= target - MIN_DISTANCE_TOLERANCE / 2 or change >= most:
                break
            change = min(most, change + target - reached + MIN_DISTANCE_TOLERANCE / 4)
            harder, _ = _push(positions, center, 1.0, change, outer, 0.0, measured)
            better = path_distance(harder, center) - surface
            if better <= reached:
                break
            new, reached = harder, better
    reached = path_distance(new, center) - surface
    rest = path_distance(new[first:], center) - surface
    capped = reached < target - MIN_DISTANCE_TOLERANCE
    why = ""
    if capped:
        start = float(np.linalg.norm(positions[0] - center)) - surface
        rest_text = (f"the rest keeps at least {shown}" if rest >= target - MIN_DISTANCE_TOLERANCE
                     else f"the rest reaches {format_length(rest, units)}")
        why = (f"near the start of the path, where the robot is now ({format_gap(start, units)} from "
               f"{obj.readable}'s surface), the closest approach stays {format_gap(reached, units)}; {rest_text}")
        notes.append(why)
    else:
        notes.append(f"at least {shown} from {obj.readable}'s surface (was {format_gap(current, units)})")
    return new, AmountReport("min_distance", target, reached, units, capped=capped, why=why)
