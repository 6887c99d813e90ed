"""What became of each explicit amount: its turn record, the value the robot reached, and
the largest part of a length the robot stage can do.

Why a module of its own: an amount is judged by what the robot really does, not by what
the deformation asked for ("twice as fast" the xArm6 caps at x1.26, "go 12 cm lower" into
the cup's clearance), so the records are read off the plans, and the capping searches
plans; the correction flow (`corrections`) only decides what to say and whether to move.
Every record has `status`: applied | capped | refused | asked.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from extract_chat.deformation.speed import SCALE_BASE
from extract_chat.dialogue import planning
from extract_chat.errors import InfeasibleTrajectory
from extract_chat.language.intensity import parse_modifiers
from extract_chat.language.matcher import FeatureMatch
from extract_chat.pipeline import apply_matches

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session
    from extract_chat.dialogue.history import Snapshot


def asked_amounts(text: str, reason: str, question: str, scene, status: str = "asked", *,
                  whole_line: bool = False) -> list[dict]:
    """The turn record of amounts asked about (or refused with the whole line): each
    one's words, `status`, and the question or refusal (why it was not used as said).
    `whole_line`: the line is itself the amount ("half that" of the change in effect),
    recorded as such when it holds no amount words of its own."""
    mods = parse_modifiers(text, [o.name for o in scene.objects])
    words = list(mods.words[: mods.count]) or ([text] if whole_line else [])
    return [{"words": w, "status": status, "reason": reason, "why": question} for w in words]


SHRINK_STEPS = 7
"""Halvings when looking for the largest part of an amount the robot can do (1/128)."""
MIN_SHRUNK_FRACTION = 0.2
"""Less than this part of the amount doable: refused, nothing offered."""
APPLY_SHRUNK_FRACTION = 0.8
"""At least this part doable: applied, capped, with the reason and the value reached (it
is within 20% of what was said); less: offered as a question, nothing moves until yes."""


def _largest_feasible(scene, plan_of, before: Snapshot, matches: Sequence[FeatureMatch], scalable: Sequence[bool],
                      scaled, err: str):
    """Halving search for the largest fraction of the scalable matches the robot stage
    accepts: (lo, best, limit), best = (matches, applied, plan) or None. `scaled(m, k)` is
    `m` at fraction k; `plan_of(trajectory)` is the robot stage (raises
    InfeasibleTrajectory). Every candidate goes through it, so what is applied never
    violates a limit."""
    lo, hi, best, limit = 0.0, 1.0, None, err
    for _ in range(SHRINK_STEPS):
        mid = (lo + hi) / 2
        trial = [scaled(m, mid) if ok else m for m, ok in zip(matches, scalable, strict=True)]
        applied = apply_matches(scene, before.trajectory, trial, before.state)
        try:
            plan = plan_of(applied.trajectory)
        except InfeasibleTrajectory as failed:
            hi, limit = mid, str(failed)
            continue
        lo, best = mid, (tuple(trial), applied, plan)
    return lo, best, limit


def shrink_to_feasible(session: Session, before: Snapshot, matches: Sequence[FeatureMatch], err: str):
    """The largest part of the explicit lengths ("5 cm lower") the robot can do, found
    by halving, when the whole is infeasible: (matches, applied, plan, why, fraction,
    what fails beyond that fraction) or None
    (no explicit length, or less than `MIN_SHRUNK_FRACTION` doable)."""
    scalable = [m.amount is not None and m.factor is None and m.min_distance is None
                and m.feature.template.deformation in ("cartesian", "object_distance") for m in matches]
    if not any(scalable) or session.robot is None:
        return None
    lo, best, limit = _largest_feasible(session.scene, lambda t: planning.plan(session, t), before, matches,
                                        scalable, lambda m, k: replace(m, amount=m.amount * k), err)
    if best is None or lo < MIN_SHRUNK_FRACTION:
        return None
    return (*best, cap_why(err, limit, lo), lo, limit)


VAGUE_MIN_FRACTION = 0.3
"""A step said without an amount ("go lower") is done smaller when the whole step fails,
down to this fraction of it: "lower" holds for any length, so a smaller step still does
what was said; below it the reply refuses (the robot can barely move that way)."""


def shrink_vague(session: Session, before: Snapshot, matches: Sequence[FeatureMatch]):
    """The largest part of a step said without any amount ("go lower", "a bit left") the
    robot can do, by halving its weight: (matches, applied, plan, fraction, what fails
    beyond it) or None. Only when no part of the line gave an amount, factor or minimum
    (those are the person's numbers: `shrink_to_feasible` offers them instead)."""
    if session.robot is None:
        return None
    return shrink_vague_planned(session.scene, lambda t: planning.plan(session, t), before, matches)


def shrink_vague_planned(scene, plan_of, before: Snapshot, matches: Sequence[FeatureMatch]):
    """`shrink_vague` for any robot stage `plan_of(trajectory)` (raises
    InfeasibleTrajectory): the chat's session and `correct`'s planner share it, so the
    two shrink the same steps to the same part."""
    if any(m.amount is not None or m.factor is not None or m.min_distance is not None for m in matches):
        return None
    scalable = [m.feature.template.deformation in ("cartesian", "object_distance") for m in matches]
    if not any(scalable):
        return None
    lo, best, limit = _largest_feasible(scene, plan_of, before, matches, scalable,
                                        lambda m, k: replace(m, intensity=m.intensity * k), "")
    if best is None or lo < VAGUE_MIN_FRACTION:
        return None
    return (*best, lo, limit)


def smaller_step_note(err: str, fraction: float) -> str:
    """What a reply says of a step done smaller (`shrink_vague`): the chat's and `correct`'s words."""
    return (f"the usual step fails ({err}), so this is a smaller one ({100 * fraction:.0f}% of it), "
            "the most the robot can do there")


def cap_why(err: str, limit: str, fraction: float) -> str:
    """Why only `fraction` of a length is done: what fails with all of it, and, when that
    is another limit, what stops more than the part done (the one that really caps it:
    "go 5 cm lower" twice fails at the table, but the wrist passing the bowl stops it at
    32%)."""
    why = f"capped by the robot: all of it fails ({err})"
    if limit != err:
        why += f", and more than {100 * fraction:.0f}% fails ({limit})"
    return f"{why}; {100 * fraction:.0f}% of it is done"


SPEED_CAP_TOLERANCE = 0.05
"""A whole-motion speed factor whose planned duration ratio is off by more than this
(relative) while the robot stage capped the scale counts as capped by the robot."""


def amount_records(steps, plan_before, plan_after, positions_before=None, *, status: str = "applied",
                   why: str = "", asked_factors: dict | None = None) -> list[dict]:
    """One record per explicit amount: its words, the feature, asked and reached, whether
    (and why) it was capped, `status` (applied | capped | refused) and `note` (how the
    words were read: approximate, a range). A speed factor is measured where it matters
    on a robot, from the plans before and after: the ratio of the durations for the whole
    motion, of the two segment times around the waypoint closest to the object for a
    local one (`positions_before` locates it). `asked_factors` ({feature id: factor}): the
    factors said, where `reach_speed_factors` gave the deformation another scale."""
    out = []
    for step in steps:
        report = step.result.amount
        if report is None:
            continue
        rec = {"words": step.match.amount_words, "feature": step.match.feature.id, **report.to_json()}
        if report.kind == "speed_factor" and asked_factors and step.match.feature.id in asked_factors:
            rec["asked"] = asked_factors[step.match.feature.id]
        if report.kind == "speed_factor" and plan_before is not None and plan_after is not None:
            reached = planned_speed_ratio(plan_before, plan_after, step.match.feature.object, positions_before)
            if reached is not None:
                rec["reached"] = reached
                if abs(reached / rec["asked"] - 1) > SPEED_CAP_TOLERANCE and (plan_after.speed_capped
                                                                              or not rec.get("capped")):
                    rec["capped"] = True
                    rec["why"] = ROBOT_CAP_WHY if plan_after.speed_capped else TIMING_WHY
        rec["status"] = status if status != "applied" else ("capped" if rec.get("capped") else "applied")
        if why and not rec.get("why"):
            rec["why"] = why
        rec["note"] = step.match.amount_note
        out.append(rec)
    return out


def factor_out_of_reach(records: Sequence[dict]) -> str | None:
    """Why a speed factor the robot can do almost none of is refused, or None: the part of it
    reached, on the factor's own (log) scale, is below `MIN_SHRUNK_FRACTION`, as for a length.
    "go 50 times faster" ran x1.26 and said "capped": 6% of the change asked is not that
    change capped, it is another request. Factors up to about x3 the demo's xArm6 reaches
    at x1.26 (21% of the way) stay applied and capped, with the reason."""
    for rec in records:
        asked, reached = rec.get("asked"), rec.get("reached")
        if rec.get("kind") != "speed_factor" or not rec.get("capped") or not asked or not reached:
            continue
        if asked <= 0 or reached <= 0 or abs(np.log(asked)) < 1e-9:
            continue
        part = np.log(reached) / np.log(asked)
        if part < MIN_SHRUNK_FRACTION:
            way = "faster" if asked > 1 else "slower"
            most = f"x{reached:.2f}" if abs(reached - 1) > 5e-3 else "no change at all"
            return (f"x{asked:.3g} {way} is far beyond what the robot can do here: the most it reaches is {most} "
                    f"({rec.get('why') or ROBOT_CAP_WHY}), {100 * max(part, 0):.0f}% of that change; say a factor it "
                    f"can do, e.g. 'x{max(reached, 1.05) if asked > 1 else min(reached, 0.95):.2f} {way}'")
    return None


NOTHING_DONE = {"shift": 0.0, "distance_change": 0.0, "speed_change": 0.0, "speed_factor": 1.0}
"""What a refused amount reached, by kind: nothing changed (a minimum distance has no
such value: the path's closest approach, unchanged, is in the reply when it matters)."""


def refused_records(steps, why: str) -> list[dict]:
    """The records of a refused line's amounts: asked as said, reached nothing (the motion
    was kept), `why` the reason the reply gives; not `capped` (nothing was applied)."""
    out = amount_records(steps, None, None, status="refused", why=why)
    for rec in out:
        rec.update(reached=NOTHING_DONE.get(rec["kind"]), capped=False, why=why)
    return out


def speed_limit_why(session: Session, before: Snapshot, matches: Sequence[FeatureMatch]) -> str:
    """Why a speed change the robot stage leaves as it was changes nothing, with the value:
    the robot already runs at its fastest (slowest) there, at x1.26 of the scene's own
    speed (the plans of the first and the current step), capped by its limits."""
    faster = all(float(m.feature.template.params.get("sign", 1)) >= 0 if m.factor is None else m.factor >= 1
                 for m in matches if m.feature.template.deformation == "speed")
    why = f"the robot already runs at its {'fastest' if faster else 'slowest'} speed there"
    first, obj = session.initial, next((m.feature.object for m in matches if m.feature.object is not None), None)
    if first.plan is None or before.plan is None:
        return why
    ratio = planned_speed_ratio(first.plan, before.plan, obj, first.trajectory.positions)
    if ratio is None:
        return why
    return f"{why}: x{ratio:.2f} of the original speed, {ROBOT_CAP_WHY}"


def planned_speed_ratio(plan_before, plan_after, obj=None, positions_before=None) -> float | None:
    """New speed / old speed as the robot runs it: durations for the whole motion; near
    an object, the two segments around its closest waypoint (None when unknown)."""
    if obj is None:
        return plan_before.duration_s / plan_after.duration_s
    if positions_before is None:
        return None
    closest = int(np.argmin(np.linalg.norm(positions_before - obj.position[None, :], axis=1)))
    t0, t1 = np.diff(plan_before.waypoint_times_s), np.diff(plan_after.waypoint_times_s)
    segments = [i for i in (closest - 1, closest) if 0 <= i < len(t0)]
    after = float(np.sum(t1[segments]))
    return float(np.sum(t0[segments])) / after if segments and after > 0 else None


ROBOT_CAP_WHY = "capped by the robot's limits"
"""The reason of a whole-motion speed factor the robot stage capped (its `why`)."""
TIMING_WHY = "the closest the robot's timing comes to it on this path"
"""The reason of a speed factor the robot stage did not cap but whose planned ratio stays
off after `reach_speed_factors` (the plan's timing is coupled along the path)."""
SPEED_REACH_TOLERANCE = 0.02
"""A planned speed ratio within this (relative) of the factor asked is left as it is."""
SPEED_REACH_TRIES = 3
"""Re-plans at most to bring a speed factor's planned ratio to the factor asked."""


def _speed_steps(matches: Sequence[FeatureMatch]) -> list[int]:
    return [i for i, m in enumerate(matches) if m.feature.template.deformation == "speed"]


def _retuned(m: FeatureMatch, correction: float) -> FeatureMatch:
    """`m` asking the robot for `correction` times the ratio it asked for: a factor
    scales; a step said without one ("slower") moves its weight on the scale's exponent
    (the deformation's ratio is SCALE_BASE ** (sign * w)), kept positive."""
    if m.factor is not None:
        return replace(m, factor=float(m.factor) * correction)
    sign = 1.0 if float(m.feature.template.params.get("sign", 1)) >= 0 else -1.0
    weight = float(m.intensity) + sign * float(np.log(correction) / np.log(SCALE_BASE))
    return replace(m, intensity=max(weight, MIN_RETUNED_WEIGHT))


MIN_RETUNED_WEIGHT = 0.05
"""A step said without a factor is never retuned to no change (or the other way)."""


def reach_speed_factors(session: Session, before: Snapshot, matches: Sequence[FeatureMatch], applied, plan):
    """The matches, applied and plan with each speed step's scale adjusted until the
    robot runs the ratio the step asked for (within `SPEED_REACH_TOLERANCE`): the factor
    said ("half the speed"), or the deformation's own ratio for a step said without one
    ("slower": x0.67), as the judge and the record measure it: durations for the whole
    motion, the segments around the closest waypoint near an object. Why: the planner's
    timing is coupled along the path, so a scale of x0.5 near the bowl in a line that also
    bends the path near the apple ran at x0.61 there while the reply said x0.50. Each try
    goes through the robot stage; the best feasible one is kept, and the matches keep what
    was said (a follow-up repeats the person's factor, not the scale that reached it).
    Returns (matches, applied, plan, {feature id: factor asked})."""
    steps = _speed_steps(matches)
    asked = {matches[i].feature.id: float(matches[i].factor) for i in steps if matches[i].factor is not None}
    if (not steps or plan is None or before.plan is None or session.scene.source_format != "native"
            or plan.speed_capped):
        return matches, applied, plan, asked
    positions = before.trajectory.positions
    targets = [float(matches[i].factor) if matches[i].factor is not None
               else float(applied.steps[i].result.measures.get("speed_change", 0.0)) for i in steps]
    if any(t <= 0 for t in targets):
        return matches, applied, plan, asked

    def ratios(p) -> list[float] | None:
        out = [planned_speed_ratio(before.plan, p, matches[i].feature.object, positions) for i in steps]
        return None if any(r is None or r <= 0 for r in out) else out

    def miss(rs: list[float]) -> float:
        return max(abs(np.log(r / t)) for r, t in zip(rs, targets, strict=True))

    current = ratios(plan)
    if current is None:
        return matches, applied, plan, asked
    best = (miss(current), list(matches), applied, plan)
    trial = list(matches)
    for _ in range(SPEED_REACH_TRIES):
        if best[0] <= np.log1p(SPEED_REACH_TOLERANCE):
            break
        for r, t, i in zip(current, targets, steps, strict=True):
            trial[i] = _retuned(trial[i], t / r)
        candidate = apply_matches(session.scene, before.trajectory, trial, before.state)
        try:
            planned = planning.plan(session, candidate.trajectory)
        except InfeasibleTrajectory:
            break
        current = ratios(planned)
        if current is None or planned.speed_capped:
            break
        if miss(current) < best[0]:
            best = (miss(current), list(trial), candidate, planned)
    _, done, applied, plan = best
    said = [replace(m, factor=matches[i].factor, intensity=matches[i].intensity) if i in steps else m
            for i, m in enumerate(done)]
    return said, applied, plan, asked


def reached_effect(steps, amounts: list[dict], plan_before=None, plan_after=None, positions_before=None) -> str:
    """The effect for the reply, with the value reached first: a speed change the robot
    capped reads "faster x1.26 (asked x2.00: capped by the robot's limits)" instead of the
    deformation's "faster x2.00" (the scale it asked the robot for); near an object, the
    same with "near the cup", measured at the closest waypoint. With an explicit factor
    the amount record holds both; a plain "go faster" on a native scene is measured the
    same way, from the plans (`plan_before` None: not measured)."""
    records = iter(amounts)
    parts = []
    for step in steps:
        effect = step.result.effect
        obj = step.match.feature.object
        where = "" if obj is None else f" near {obj.readable}"
        rec = next(records) if step.result.amount is not None else None
        if rec is not None and rec["capped"] and rec["why"] in (ROBOT_CAP_WHY, TIMING_WHY):
            effect = _capped_speed(rec["reached"], rec["asked"], where, rec["why"])
        elif rec is not None and rec["kind"] == "speed_factor" and plan_before is not None and "reached" in rec:
            effect = f"{'faster' if rec['reached'] >= 1 else 'slower'} x{rec['reached']:.2f}{where}"  # as it runs
        elif (rec is None and "speed_change" in step.result.measures
              and plan_before is not None and plan_after is not None and plan_after.speed_capped):
            asked = float(step.result.measures["speed_change"])
            reached = planned_speed_ratio(plan_before, plan_after, obj, positions_before)
            if reached is not None and asked > 0 and abs(reached / asked - 1) > SPEED_CAP_TOLERANCE:
                effect = _capped_speed(reached, asked, where)
        elif rec is None and "speed_change" in step.result.measures and plan_before is not None \
                and plan_after is not None:  # "slower" on a robot: the ratio as it runs
            reached = planned_speed_ratio(plan_before, plan_after, obj, positions_before)
            if reached is not None:
                effect = f"{'faster' if reached >= 1 else 'slower'} x{reached:.2f}{where}"
        parts.append(effect)
    return "; ".join(parts)


def _capped_speed(reached: float, asked: float, where: str = "", why: str = ROBOT_CAP_WHY) -> str:
    way = f"{'faster' if reached > 1 else 'slower'} x{reached:.2f}"
    if round(reached, 2) == 1:
        way = "the same speed"
    return f"{way}{where} (asked x{asked:.2f}: {why})"
