"""A line read as a correction: match it, ask when the matcher is unsure, or apply it.

Applying runs the deformations (`pipeline.apply_matches`), refuses a change that changes
nothing, plans it for the robot (a trajectory the robot cannot do is refused and the
previous one kept), and only then makes it the current step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from extract_chat.deformation.profiles import format_length
from extract_chat.deformation.speed import LATTE_FORMATS
from extract_chat.dialogue import learning, planning, questions
from extract_chat.dialogue.followups import Change
from extract_chat.dialogue.history import Snapshot, changed
from extract_chat.dialogue.turns import Reply
from extract_chat.errors import InfeasibleTrajectory
from extract_chat.language.intensity import parse_modifiers
from extract_chat.language.matcher import FeatureMatch, MatchResult
from extract_chat.language.questions import describe
from extract_chat.pipeline import apply_matches

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session


def correct(session: Session, text: str, *, learn_from: str | None = None, answer_to: int | None = None,
            **instead) -> Reply:
    """Match the line; refuse it (out of scope), ask about it, or apply it.

    `learn_from`: the words first said, when this line explains them (offered for learning);
    `answer_to`: the turn whose question this line answers; `instead`: `apply`'s
    replace_last / resolved_from / explanation, when it replaces the change in effect."""
    result = session.matcher.match(text, session.scene, last_object=last_object(session))
    if result.reason == "unsupported":
        return refuse_unsupported(session, text, result, answer_to=answer_to)
    if result.reason == "unclear_part":
        return session.reply("refused", result.question, match=result, utterance=text, decision="refused",
                             reason="unclear_part", answer_to=answer_to)
    if result.out_of_scope:
        said = f"That's not something I can do to the motion. {result.question}"
        return session.reply("refused", said, match=result, utterance=text, decision="out_of_scope",
                             reason="out_of_scope", answer_to=answer_to,
                             amounts=asked_amounts(text, "out_of_scope", said, session.scene, status="refused"))
    if result.needs_clarification and result.reason in AMOUNT_REASONS:
        return ask_amount(session, text, result, answer_to=answer_to)
    if result.needs_clarification:
        return ask(session, text, result, learn_from=learn_from, answer_to=answer_to)
    return apply(session, text, result, result.features, learn_from=learn_from, answer_to=answer_to, **instead)


AMOUNT_REASONS = ("amount", "amount_unit")
"""The matcher's reasons for asking about an amount rather than about the feature."""


def ask_amount(session: Session, text: str, result: MatchResult, *, answer_to: int | None = None,
               replaces: int | None = None) -> Reply:
    """Ask about an amount the feature cannot use as said; for a bare number on a metric
    scene the next line may be just the unit ("cm"), which completes this utterance
    (`replaces`: a replacement's turn, "no, 3": the completed line replaces its change)."""
    if result.reason == "amount_unit":
        words = result.utterance if replaces is not None else text
        session._pending = questions.UnitQuestion(words, len(session.turns), replaces=replaces)
    return session.reply("question", result.question, match=result, utterance=text, decision="clarified",
                         reason=result.reason, answer_to=answer_to, kind="followup" if replaces is not None else "correction",
                         resolved_from=replaces,
                         amounts=asked_amounts(text, result.reason, result.question, session.scene))


def asked_amounts(text: str, reason: str, question: str, scene, status: str = "asked") -> list[dict]:
    """The turn record of amounts asked about (or refused with the whole line): each
    one's words, `status`, and the question or refusal (why it was not used as said)."""
    mods = parse_modifiers(text, [o.name for o in scene.objects])
    return [{"words": w, "status": status, "reason": reason, "why": question} for w in mods.words[: mods.count]]


def last_object(session: Session) -> str | None:
    """The id of the object of the last turn that had one: what "it" / "that one" means."""
    for turn in reversed(session.turns):
        for feature in reversed(turn.get("features") or []):
            if feature.get("object_id") or feature.get("object"):
                return feature.get("object_id") or feature.get("object")
    return None


def refuse_unsupported(session: Session, text: str, result: MatchResult, *, answer_to: int | None = None) -> Reply:
    """Nothing of the line is applied (all or nothing); when some parts could be done,
    offer them: a yes applies exactly those (`engine`), anything else drops the offer."""
    parts = list(result.unsupported)
    if result.offer:
        session._pending = questions.OfferRest(text, result, result.offer, len(session.turns))
        return session.reply("question", f"{result.question} {questions.LEARN_HINT}", match=result, utterance=text,
                             decision="offered", reason="unsupported", answer_to=answer_to, notes=parts)
    return session.reply("refused", result.question, match=result, utterance=text, decision="refused",
                         reason="unsupported", answer_to=answer_to, notes=parts,
                         amounts=asked_amounts(text, "unsupported", result.question, session.scene, status="refused"))


def ask(session: Session, text: str, result: MatchResult, *, learn_from: str | None = None,
        answer_to: int | None = None, replaces: int | None = None) -> Reply:
    """Put the matcher's question to the person and remember its options for the answer
    (`replaces`: the turn a replacement's answer replaces the change of; its words,
    "no, I meant ...", are not offered for learning)."""
    session._pending = questions.Clarify(learn_from or text, result, questions.options(result), len(session.turns),
                                         session.scene, learnable=replaces is None, replaces=replaces)
    return session.reply("question", questions.question_text(result), match=result, utterance=text,
                         decision="clarified", reason=result.reason, question=None, answer_to=answer_to,
                         kind="followup" if replaces is not None else "correction", resolved_from=replaces)


def apply(session: Session, text: str, result: MatchResult | None, matches: Sequence[FeatureMatch], *,
          learn_from: str | None = None, answer_to: int | None = None, kind: str = "correction",
          resolution: Sequence[str] = (), replace_last: bool = False, resolved_from: int | None = None,
          explanation: str | None = None, capped_from: tuple[dict, str] | None = None) -> Reply:
    """Apply the matches to the current trajectory as one new step (or refuse, keeping it).

    `resolution`: how the object instance was read from an answer ("'2' = cup#2");
    `replace_last`: apply them instead of the change in effect, to what it was applied to,
    as one step (a take-back, the other way, "no, left"); `resolved_from` and
    `explanation`: the turn a follow-up was read against, and how, for the reply and record;
    `capped_from`: an accepted offer of part of an amount ({feature id: amount asked}, why).

    A length the robot stage cannot do whole is cut to the largest part it can
    (`shrink_to_feasible`): applied, capped, from `APPLY_SHRUNK_FRACTION` of it; offered
    as a question below that; refused below `MIN_SHRUNK_FRACTION`."""
    before = session.timeline.base if replace_last else session.current
    if before is None:
        raise ValueError("replace_last needs a change in effect")
    applied = apply_matches(session.scene, before.trajectory, matches, before.state)
    context = {"resolved_from": resolved_from, "explanation": explanation}
    features = [m.to_json() for m in matches]
    if not changed(before, applied.trajectory, applied.state):
        why = "; ".join(applied.notes) or "the path is already there"
        return session.reply("refused", f"That would not change the motion ({why}), so I left it as it is.",
                             match=result, utterance=text, decision="refused", reason="no change", kind=kind,
                             effect=applied.effect, answer_to=answer_to, features=features,
                             notes=list(applied.notes), amounts=amount_records(applied.steps, None, None, status="refused"),
                             **context)
    asked_by_feature, cap_why = capped_from or ({}, "")  # an accepted offer of part of an amount
    said = tuple(matches)
    try:
        plan = planning.plan(session, applied.trajectory)
    except InfeasibleTrajectory as err:
        shrunk = shrink_to_feasible(session, before, matches, str(err))
        if shrunk is None:
            reason = f"The robot can't do that: {err}. I kept the previous trajectory."
            return session.reply("refused", reason, match=result, utterance=text, decision="rejected", kind=kind,
                                 reason=str(err), effect=applied.effect, answer_to=answer_to, executable=False,
                                 features=features, amounts=amount_records(applied.steps, None, None,
                                                                           status="refused", why=str(err)),
                                 **context)
        asked_by_feature = {m.feature.id: m.amount for m in matches if m.amount is not None}
        *done, cap_why, fraction = shrunk
        if fraction < APPLY_SHRUNK_FRACTION:  # much less than asked: offer it, move nothing yet
            return offer_shrunk(session, text, result, done, str(err), fraction, asked_by_feature, kind=kind,
                                answer_to=answer_to, replace_last=replace_last, context=context)
        matches, applied, plan = done
        features = [m.to_json() for m in matches]
    trajectory = planning.reached(session, applied.trajectory)
    if not changed(before, trajectory, applied.state):
        why = "the robot already runs at its fastest speed there"
        return session.reply("refused", f"That would not change the motion ({why}), so I left it as it is.",
                             match=result, utterance=text, decision="refused", reason="no change", kind=kind,
                             effect=applied.effect, answer_to=answer_to, features=features,
                             notes=[why], amounts=amount_records(applied.steps, None, None, status="refused", why=why),
                             **context)
    amounts = amount_records(applied.steps, before.plan, plan, before.trajectory.positions)
    for rec in amounts:  # the amounts the robot stage made smaller: asked as said, reached as done
        if rec.get("feature") in asked_by_feature and rec["kind"] in ("shift", "distance_change"):
            asked = asked_by_feature[rec["feature"]]
            rec.update(asked=asked if rec["kind"] == "shift" else math.copysign(abs(asked), rec["asked"]),
                       capped=True, why=cap_why, status="capped")
    native = session.scene.source_format not in LATTE_FORMATS
    effect = reached_effect(applied.steps, amounts, before.plan if native else None, plan,
                            before.trajectory.positions)
    change = Change(len(session.turns), text, tuple(matches))
    snapshot = Snapshot(trajectory, applied.state, plan, effect, change=change)
    if replace_last:
        session.timeline.replace_last(snapshot)
    else:
        session.timeline.push(snapshot)
    units = session.scene.units
    names = " then ".join(describe(m.feature) + how_much(m, units) for m in said)  # as asked; the effect: as done
    head = f"{explanation[0].upper() + explanation[1:]}." if explanation else f"OK: {names}."
    text_out = f"{head} {effect[0].upper() + effect[1:]}."
    notes = list(applied.notes) + [a["why"] for a in amounts if a["capped"] and a["why"] not in applied.notes]
    notes += [m.amount_note for m in matches if m.amount_note and m.amount_note not in notes]
    resolution = [*(result.resolution if result is not None else ()), *resolution]
    if resolution:  # which cup, and why ("'the left cup' = cup#1, 30 cm left of cup#2")
        text_out += " (" + "; ".join(resolution) + ".)"
    told = [n for n in notes if n not in effect]
    if told:
        text_out += " Note: " + "; ".join(told) + "."
    if plan is not None:
        text_out += f" Executable, {plan.duration_s:.1f} s."
        plan_notes = [n for n in getattr(plan, "notes", ())
                      if not (ROBOT_CAP_WHY in effect and n.startswith("speed scale capped"))]
        if plan_notes:
            text_out += " (" + "; ".join(plan_notes) + ")"
    text_out += learning.offer(session, learn_from, matches)
    measures = {k: float(v) for step in applied.steps for k, v in step.result.measures.items()}
    return session.reply("applied", text_out, match=result, utterance=text, decision="applied", kind=kind,
                         effect=applied.effect, answer_to=answer_to, features=features,
                         measures=measures, notes=[*resolution, *notes], amounts=amounts,
                         executable=None if session.robot is None else True,
                         duration_s=None if plan is None else plan.duration_s, **context)


SHRINK_STEPS = 7
"""Halvings when looking for the largest part of an amount the robot can do (1/128)."""
MIN_SHRUNK_FRACTION = 0.2
"""Less than this part of the amount doable: refused, nothing offered."""
APPLY_SHRUNK_FRACTION = 0.8
"""At least this part doable: applied, capped, with the reason and the value reached (it
is within 20% of what was said); less: offered as a question, nothing moves until yes."""


def shrink_to_feasible(session: Session, before: Snapshot, matches: Sequence[FeatureMatch], err: str):
    """The largest part of the explicit lengths ("5 cm lower") the robot can do, found
    by halving, when the whole is infeasible: (matches, applied, plan, why) or None
    (no explicit length, or less than `MIN_SHRUNK_FRACTION` doable). Every candidate
    goes through the robot stage, so what is applied never violates a limit."""
    scalable = [m.amount is not None and m.factor is None and m.min_distance is None
                and m.feature.template.deformation in ("cartesian", "object_distance") for m in matches]
    if not any(scalable) or session.robot is None:
        return None
    lo, hi, best = 0.0, 1.0, None
    for _ in range(SHRINK_STEPS):
        mid = (lo + hi) / 2
        trial = [replace(m, amount=m.amount * mid) if ok else m for m, ok in zip(matches, scalable, strict=True)]
        applied = apply_matches(session.scene, before.trajectory, trial, before.state)
        try:
            plan = planning.plan(session, applied.trajectory)
        except InfeasibleTrajectory:
            hi = mid
            continue
        lo, best = mid, (tuple(trial), applied, plan)
    if best is None or lo < MIN_SHRUNK_FRACTION:
        return None
    why = f"capped by the robot: all of it fails ({err}), {100 * lo:.0f}% of it is done"
    return (*best, why, lo)


def offer_shrunk(session: Session, text: str, result, done, err: str, fraction: float, asked_by_feature: dict, *,
                 kind: str, answer_to, replace_last: bool, context: dict) -> Reply:
    """"The robot can't go 12 cm lower (...); it can go 6.6 cm: do that?" A yes applies
    exactly the offered matches (`questions.OfferRest`); anything else drops it."""
    matches, applied, plan = done
    why = f"capped by the robot: all of it fails ({err}), {100 * fraction:.0f}% of it is done"
    session._pending = questions.OfferRest(text, result, tuple(matches), len(session.turns),
                                           replace_last=replace_last, resolved_from=context.get("resolved_from"),
                                           capped_from=(asked_by_feature, why))
    records = amount_records(applied.steps, None, None, status="asked", why=f"the robot cannot do all of it ({err})")
    for rec in records:
        if rec.get("feature") in asked_by_feature:
            rec["asked"] = math.copysign(abs(asked_by_feature[rec["feature"]]), rec["asked"])
    question = (f"The robot can't do all of that ({err}). It can do {100 * fraction:.0f}% of it "
                f"({applied.effect}): do that? {questions.LEARN_HINT}")
    return session.reply("question", question, match=result, utterance=text, decision="offered", reason="capped",
                         kind=kind, effect=applied.effect, answer_to=answer_to, features=[m.to_json() for m in matches],
                         amounts=records, **context)


SPEED_CAP_TOLERANCE = 0.05
"""A whole-motion speed factor whose planned duration ratio is off by more than this
(relative) while the robot stage capped the scale counts as capped by the robot."""


def amount_records(steps, plan_before, plan_after, positions_before=None, *, status: str = "applied",
                   why: str = "") -> list[dict]:
    """One record per explicit amount: its words, the feature, asked and reached, whether
    (and why) it was capped, `status` (applied | capped | refused) and `note` (how the
    words were read: approximate, a range). A speed factor is measured where it matters
    on a robot, from the plans before and after: the ratio of the durations for the whole
    motion, of the two segment times around the waypoint closest to the object for a
    local one (`positions_before` locates it)."""
    out = []
    for step in steps:
        report = step.result.amount
        if report is None:
            continue
        rec = {"words": step.match.amount_words, "feature": step.match.feature.id, **report.to_json()}
        if report.kind == "speed_factor" and plan_before is not None and plan_after is not None:
            reached = planned_speed_ratio(plan_before, plan_after, step.match.feature.object, positions_before)
            if reached is not None:
                rec["reached"] = reached
                if plan_after.speed_capped and abs(reached / report.asked - 1) > SPEED_CAP_TOLERANCE:
                    rec["capped"] = True
                    rec["why"] = ROBOT_CAP_WHY
        rec["status"] = status if status != "applied" else ("capped" if rec.get("capped") else "applied")
        if why and not rec.get("why"):
            rec["why"] = why
        rec["note"] = step.match.amount_note
        out.append(rec)
    return out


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
        if rec is not None and rec["capped"] and rec["why"] == ROBOT_CAP_WHY:
            effect = _capped_speed(rec["reached"], rec["asked"], where)
        elif (rec is None and "speed_change" in step.result.measures
              and plan_before is not None and plan_after is not None and plan_after.speed_capped):
            asked = float(step.result.measures["speed_change"])
            reached = planned_speed_ratio(plan_before, plan_after, obj, positions_before)
            if reached is not None and asked > 0 and abs(reached / asked - 1) > SPEED_CAP_TOLERANCE:
                effect = _capped_speed(reached, asked, where)
        parts.append(effect)
    return "; ".join(parts)


def _capped_speed(reached: float, asked: float, where: str = "") -> str:
    way = f"{'faster' if reached > 1 else 'slower'} x{reached:.2f}"
    if round(reached, 2) == 1:
        way = "the same speed"
    return f"{way}{where} (asked x{asked:.2f}: {ROBOT_CAP_WHY})"


def how_much(m: FeatureMatch, units: str = "m") -> str:
    """How much, in words, for the reply ("by 5 cm", "(a bit)", "(x0.5)", "(at least 20 cm)")."""
    if m.min_distance is not None:
        return f" (at least {format_length(m.min_distance, units)})"
    if m.factor is not None:
        return f" (x{m.factor:.2g})"
    if m.amount is not None:
        return f" by {format_length(m.amount, units)}"
    if m.intensity < 1:
        return " (a bit)"
    if m.intensity > 1:
        return " (a lot)"
    return ""
