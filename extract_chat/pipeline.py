"""One correction, end to end, without any UI: features -> deformation -> robot stage.

`apply_matches` chains the chosen features on the current trajectory (a compound
correction applies its parts in order); `make_executable` asks the robot stage for a
timed joint trajectory and raises `InfeasibleTrajectory` (naming the waypoint) when the
robot cannot do it, in which case callers keep the previous trajectory.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType

import numpy as np

from extract_chat.deformation import registry
from extract_chat.deformation.distance import (
    DEFAULT_RADIUS,
    MIN_DISTANCE_TOLERANCE,
    closest_distance,
    format_gap,
    surface_gap,
)
from extract_chat.deformation.registry import AmountReport, DeformRequest, DeformResult
from extract_chat.language.matcher import FeatureMatch
from extract_chat.scene import Scene, Trajectory


@dataclass(frozen=True)
class Step:
    match: FeatureMatch
    result: DeformResult


@dataclass(frozen=True)
class Applied:
    trajectory: Trajectory
    state: Mapping[str, float]
    steps: tuple[Step, ...]

    @property
    def effect(self) -> str:
        return "; ".join(s.result.effect for s in self.steps)

    @property
    def notes(self) -> tuple[str, ...]:
        return tuple(n for s in self.steps for n in s.result.notes)


def apply_matches(
    scene: Scene,
    trajectory: Trajectory,
    matches: Sequence[FeatureMatch],
    state: Mapping[str, float] | None = None,
) -> Applied:
    """Apply each feature to the result of the one before (pure: inputs untouched); two or
    more distance changes by an amount are solved together (`_joint_distances`)."""
    applied = _apply_in_order(scene, trajectory, matches, state)
    return _joint_distances(scene, trajectory, matches, state, applied)


JOINT_ITERATIONS = 6
"""Rounds of `_joint_distances` at most (it converges in 2-3 when the objects are apart)."""
JOINT_TOLERANCE = 0.05
"""A distance change counts as met within this part of its amount (or `MIN_DISTANCE_TOLERANCE`)."""
JOINT_MAX_SCALE = 3.0
"""No part is pushed by more than this many times its amount: past it the two pull against each other."""


_JOINT_OWN_AMOUNT = re.compile(r", so the closest approach changes by [^;]*? asked$")


def _joint_distances(scene: Scene, trajectory: Trajectory, matches: Sequence[FeatureMatch],
                     state: Mapping[str, float] | None, applied: Applied) -> Applied:
    """Two changes of distance by an amount to different objects in one line ("further from the cup
    by 2 cm and 4 cm closer to the apple"), each measured on the path the whole line gives.

    Why: applied in order, the second acts within the paper's radius around its object, which
    can hold the first one's closest point too: the closer-to-the-apple push pulled the path back
    towards the cup, and the cup ended 1.2 cm CLOSER, while the reply said 14.7 -> 16.7 cm (what
    the first step alone did). Here each part's amount is corrected by what the whole line still
    misses, a few rounds (`JOINT_ITERATIONS`); the records and effects are the whole line's, and a
    part still short (the two pull against each other) is capped and says so."""
    idx = [i for i, m in enumerate(matches) if m.feature.template.deformation == "object_distance"
           and m.amount is not None and m.min_distance is None and m.factor is None and m.feature.object is not None]
    moves = [i for i, m in enumerate(matches) if m.feature.template.deformation == "cartesian"]
    joint = len(idx) >= 2 and len({matches[i].feature.object.ref for i in idx}) >= 2
    if not joint and not (len(idx) == 1 and moves):
        # (one distance change beside a move by an amount, "up 0.1 and further from the crane by
        # 0.05": the move shifts the closest approach too, 0.02 of the 0.05 was reached, said as met)
        return applied
    objects = {i: matches[i].feature.object for i in idx}
    start = trajectory.positions
    sign = {i: 1.0 if float(matches[i].feature.template.params.get("sign", 1)) >= 0 else -1.0 for i in idx}
    target = {i: sign[i] * float(matches[i].amount) for i in idx}
    before = {i: closest_distance(start, objects[i].position) for i in idx}

    def net(a: Applied) -> dict[int, float]:
        return {i: closest_distance(a.trajectory.positions, objects[i].position) - before[i] for i in idx}

    def tol(i: int) -> float:
        return max(MIN_DISTANCE_TOLERANCE, JOINT_TOLERANCE * abs(target[i]))

    def miss(reached: dict[int, float]) -> float:
        return max(abs(reached[i] - target[i]) / max(abs(target[i]), 1e-9) for i in idx)

    def run(signed: dict[int, float]) -> tuple[Applied, dict[int, float]]:
        trial = list(matches)
        for i in idx:
            trial[i] = replace(matches[i], amount=signed[i] / sign[i])
        candidate = _apply_in_order(scene, trajectory, trial, state)
        return candidate, net(candidate)

    def within_box(signed: dict[int, float], delta: dict[int, float]) -> dict[int, float]:
        """The step `delta` shortened so that each part keeps its own way and is at most
        `JOINT_MAX_SCALE` times its amount (along the step, so the parts stay in proportion)."""
        t = 1.0
        for i in idx:
            low, high = (0.1 if joint else 0.0) * abs(target[i]), JOINT_MAX_SCALE * abs(target[i])
            here, move = signed[i] * sign[i], delta[i] * sign[i]  # the push along the part's own way
            if here + move > high:
                t = min(t, (high - here) / move)
            elif here + move < low:
                t = min(t, (here - low) / -move)
        t = max(t, 0.0)
        return {i: signed[i] + t * delta[i] for i in idx}

    def met(got: dict[int, float]) -> bool:
        return all(abs(got[i] - target[i]) <= tol(i) for i in idx)

    reached = net(applied)
    best, best_reached = applied, reached
    signed = dict(target)
    for _ in range(JOINT_ITERATIONS):  # each part by what it still misses: enough when the parts barely interact
        if met(reached):
            break
        signed = within_box(signed, {i: target[i] - reached[i] for i in idx})
        candidate, reached = run(signed)
        if miss(reached) < miss(best_reached):
            best, best_reached = candidate, reached
    reached = net(applied)
    if not met(best_reached):
        # how each part's push moves every closest approach (one trial push per part), then chord
        # steps of Newton's method on it: the parts act on each other, so one at a time diverges
        signed = dict(target)
        jac = np.zeros((len(idx), len(idx)))
        for col, j in enumerate(idx):
            step = 0.5 * target[j]
            _, moved = run({**signed, j: signed[j] + step})
            jac[:, col] = [(moved[i] - reached[i]) / step for i in idx]
        if abs(np.linalg.det(jac)) > 1e-6:
            for _ in range(JOINT_ITERATIONS):
                delta = np.linalg.solve(jac, [target[i] - reached[i] for i in idx])
                step = None
                for t in (1.0, 0.5, 0.25):  # the best of three lengths: a part that cannot go further spoils a full step
                    tried = within_box(signed, {i: t * float(d) for i, d in zip(idx, delta, strict=True)})
                    candidate, got = run(tried)
                    if miss(got) < miss(step[2] if step else reached):
                        step = (tried, candidate, got)
                if step is None:
                    break
                signed, candidate, reached = step
                if miss(reached) < miss(best_reached):
                    best, best_reached = candidate, reached
                if all(abs(reached[i] - target[i]) <= tol(i) for i in idx):
                    break
    if not joint and best is not applied:
        # a move and a distance change: the solved path may keep the distance by taking the move back near
        # the object; the one that misses its amounts least is kept (in order, or solved)
        def worst(a: Applied, got: dict[int, float]) -> float:
            shifts = _shifts(scene, start, a.trajectory.positions, matches, moves, matches[idx[0]])
            return max(miss(got), *(max(0.0, 1 - shifts[j] / asked) for j, asked in _asked_shifts(a, moves).items()))
        if worst(applied, net(applied)) < worst(best, best_reached):
            best, best_reached = applied, net(applied)
    units = scene.units
    final = best.trajectory.positions
    steps = list(best.steps)
    for i in idx:
        obj, got = objects[i], best_reached[i]
        short = sign[i] * got < abs(target[i]) - tol(i)
        over = not joint and sign[i] * got > abs(target[i]) * (1 + JOINT_TOLERANCE) + tol(i)
        others = " and ".join(objects[j].readable for j in idx if j != i)
        if not joint:
            others = " and ".join(f"move {matches[j].feature.template.params.get('direction', '')}".rstrip()
                                  for j in moves)
        why = ""
        if short:
            why = (f"the change for {others} in the same line pulls the path back near {obj.readable}, so its closest "
                   f"approach changes by {format_gap(abs(got), units)} of the {format_gap(abs(target[i]), units)} asked"
                   if joint else
                   f"the {others} in the same line takes the path nearer {obj.readable}, so its closest approach "
                   f"changes by {format_gap(abs(got), units)} of the {format_gap(abs(target[i]), units)} asked")
        elif over:
            why = (f"the {others} in the same line already takes the path that far from {obj.readable}: its closest "
                   f"approach changes by {format_gap(abs(got), units)}, more than the {format_gap(abs(target[i]), units)} "
                   "asked")
        report = AmountReport("distance_change", target[i], got, units, capped=short or over, why=why)
        effect = (f"closest approach to {obj.readable}'s surface {format_gap(surface_gap(start, obj), units)} -> "
                  f"{format_gap(surface_gap(final, obj), units)} (the whole line)")
        # the step's own words of its amount are about the push tried, not what was asked: the whole line's replace them
        notes = tuple(_JOINT_OWN_AMOUNT.sub("", n) for n in steps[i].result.notes if not n.startswith("the closest approach to"))
        result = replace(steps[i].result, amount=report, effect=effect, notes=(*notes, why) if why else notes)
        steps[i] = Step(matches[i], result)
    if not joint:
        steps = _moves_kept(scene, start, final, matches, steps, moves, matches[idx[0]])
    return Applied(best.trajectory, best.state, tuple(steps))


FULL_WEIGHT_FROM = 4
"""The first full-weight waypoint of a cartesian shift (after the start ramp; issue 15's measure)."""
SHIFT_TOLERANCE = 0.2
"""A move short of its amount by more than this part (issue 15's 20%) is reported capped."""


def _asked_shifts(applied: Applied, moves: Sequence[int]) -> dict[int, float]:
    reports = {j: applied.steps[j].result.amount for j in moves}
    return {j: r.asked for j, r in reports.items() if r is not None and r.kind == "shift" and r.asked > 0}


def _shifts(scene: Scene, start: np.ndarray, final: np.ndarray, matches: Sequence[FeatureMatch],
            moves: Sequence[int], distance: FeatureMatch) -> dict[int, float]:
    """Each move's shift along its way: the median over the full-weight waypoints, those outside
    the distance change's radius when there are a few (issue 15's measure)."""
    obj = distance.feature.object
    radius = float(distance.feature.template.params.get("radius", DEFAULT_RADIUS))
    outside = np.linalg.norm(start[FULL_WEIGHT_FROM:] - obj.position, axis=1) > radius
    out = {}
    for j in moves:
        way = matches[j].feature.template.params.get("direction")
        if not way:
            continue
        shift = ((final - start) @ scene.frame.direction(way))[FULL_WEIGHT_FROM:]
        if np.count_nonzero(outside) >= 3:
            shift = shift[outside]
        out[j] = float(np.median(shift)) if len(shift) else 0.0
    return out


def _moves_kept(scene: Scene, start: np.ndarray, final: np.ndarray, matches: Sequence[FeatureMatch],
                steps: list[Step], moves: Sequence[int], distance: FeatureMatch) -> list[Step]:
    """Each move's shift as the whole line left it (the median over the full-weight waypoints,
    those outside the distance change's radius when there are a few): "lower it 3 cm and 2 cm
    further from the apple", with the apple under most of the path, keeps the path up near the
    apple, so it moved down 0.1 cm of the 3 cm while the reply said "Down 3.0 cm". Short by more
    than `SHIFT_TOLERANCE`: capped, and the reason says which change takes it back."""
    obj = distance.feature.object
    shifts = _shifts(scene, start, final, matches, moves, distance)
    out = list(steps)
    for j in moves:
        report = steps[j].result.amount
        way = matches[j].feature.template.params.get("direction")
        if report is None or report.kind != "shift" or j not in shifts or report.asked <= 0:
            continue
        got = shifts[j]
        if got >= report.asked * (1 - SHIFT_TOLERANCE):
            continue
        why = (f"the change for {obj.readable} in the same line holds the path back near it, so it moves {way} "
               f"{format_gap(max(got, 0.0), scene.units)} of the {format_gap(report.asked, scene.units)} asked")
        result = replace(steps[j].result, amount=replace(report, reached=got, capped=True, why=why),
                         notes=(*steps[j].result.notes, why))
        out[j] = Step(matches[j], result)
    return out


def _apply_in_order(
    scene: Scene,
    trajectory: Trajectory,
    matches: Sequence[FeatureMatch],
    state: Mapping[str, float] | None = None,
) -> Applied:
    """Each feature applied to the result of the one before."""
    state = MappingProxyType(dict(state or {}))
    steps = []
    for m in matches:
        result = registry.apply(
            DeformRequest(m.feature, scene, trajectory, intensity=m.intensity, amount=m.amount, state=state,
                          factor=m.factor, min_distance=m.min_distance)
        )
        trajectory, state = result.trajectory, MappingProxyType(dict(result.state))
        steps.append(Step(m, result))
    return Applied(trajectory, state, tuple(steps))
