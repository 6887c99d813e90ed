"""A line read as a correction: match it, ask when the matcher is unsure, or apply it.

Applying runs the deformations (`pipeline.apply_matches`), refuses a change that changes
nothing, plans it for the robot (a trajectory the robot cannot do is refused and the
previous one kept), and only then makes it the current step.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import TYPE_CHECKING

from extract_chat.deformation.profiles import format_length
from extract_chat.deformation.speed import LATTE_FORMATS
from extract_chat.dialogue import amounts, followups, learning, local_scope, planning, questions
from extract_chat.dialogue.followups import Change
from extract_chat.dialogue.history import Snapshot, changed
from extract_chat.dialogue.thing_measures import thing_measure_words
from extract_chat.dialogue.turns import Reply
from extract_chat.errors import InfeasibleTrajectory
from extract_chat.language.matcher import FeatureMatch, MatchResult
from extract_chat.language.polarity import named_objects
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
    alone = followups.without_same_amount(text, session.current.change)
    if alone is not None and (result.out_of_scope or result.needs_clarification):
        # "now right by the same amount": the direction alone is matched; `same_amount` gives the amount
        retry = session.matcher.match(alone, session.scene, last_object=last_object(session))
        if not retry.out_of_scope and not retry.needs_clarification:
            result = retry
    if result.reason == "unsupported":
        return refuse_unsupported(session, text, result, answer_to=answer_to)
    if result.reason == "unclear_part":
        return session.reply("refused", result.question, match=result, utterance=text, decision="refused",
                             reason="unclear_part", answer_to=answer_to)
    if result.out_of_scope:
        said = f"That's not something I can do to the motion. {result.question}"
        return session.reply("refused", said, match=result, utterance=text, decision="out_of_scope",
                             reason="out_of_scope", answer_to=answer_to,
                             amounts=amounts.asked_amounts(text, "out_of_scope", said, session.scene, status="refused"))
    if result.needs_clarification and result.reason in AMOUNT_REASONS:
        return ask_amount(session, text, result, answer_to=answer_to)
    if result.needs_clarification:
        return ask(session, text, result, learn_from=learn_from, answer_to=answer_to)
    last = session.current.change
    features = session.matcher.index(session.scene).features
    matches, there = followups.speed_there(text, result.features, last, features,
                                           [o.name for o in session.scene.objects])
    matches, how = followups.like_last(matches, last)
    how = "; ".join(h for h in (there, how) if h)
    if not how:  # "the same but to the left" after "go up 3 cm": 3 cm to the left
        matches, how, question = followups.same_amount(text, matches, last)
        if question:
            return session.reply("question", f"I can't tell how much: {question}.", match=result, utterance=text,
                                 decision="clarified", reason="amount", answer_to=answer_to,
                                 amounts=amounts.asked_amounts(text, "amount", question, session.scene))
    if how and not instead:  # "higher still" after "go up 2 cm": 2 cm more, not the plain 7 cm step
        instead = {"resolved_from": last.turn_index, "explanation": f"{text!r}: {how}"}
    return apply(session, text, result, matches, learn_from=learn_from, answer_to=answer_to, **instead)


SCALE_LIMIT_NOTE = "at the fastest speed scale allowed"
"""The start of `deformation.speed`'s note for a factor beyond its scale limit."""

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
    elif result.reason == "amount" and _numberless(session, text) is not None:
        words, unit = _numberless(session, text)  # "how many cm?": "3 cm" (or "3") answers it
        session._pending = questions.UnitQuestion(text, len(session.turns), replaces=replaces, count_for=words,
                                                  count_unit=unit)
    elif result.reason == "amount" and (thing := thing_measure_words(text, [o.name for o in session.scene.objects])):
        session._pending = questions.UnitQuestion(text, len(session.turns), replaces=replaces, count_for=thing)
    elif result.reason == "amount" and session.scene.units != "m":
        words = result.utterance if replaces is not None else text
        length = _the_one_length(session, words)
        if length is not None:  # "'5 cm' has no meaning here; say a plain number": "0.1" answers it
            session._pending = questions.UnitQuestion(words, len(session.turns), replaces=replaces,
                                                      number_for=length)
    return session.reply("question", result.question, match=result, utterance=text, decision="clarified",
                         reason=result.reason, answer_to=answer_to, kind="followup" if replaces is not None else "correction",
                         resolved_from=replaces,
                         amounts=amounts.asked_amounts(text, result.reason, result.question, session.scene))


_UNIT_AT_END = re.compile(r"(?P<unit>centimet(?:er|re)s?|millimet(?:er|re)s?|inch(?:es)?|cms?|mms?|m|feet|foot|ft)\s*$",
                          re.IGNORECASE)


def _numberless(session: Session, text: str) -> tuple[str, str] | None:
    """The words and unit of the line's one amount that has a unit but no number ("a few cm",
    "centimetres" alone), when that is what the question asks about; else None."""
    from extract_chat.language.intensity import find_quantities

    found = find_quantities(text, [o.name for o in session.scene.objects])
    if len(found) != 1 or found[0].kind != "unclear" or not found[0].note.lower().startswith(("how many", "'")):
        return None
    unit = _UNIT_AT_END.search(found[0].words)
    if unit is None or "how many" not in found[0].note.lower() or found[0].words not in text:
        return None
    return found[0].words, unit.group("unit")


def _the_one_length(session: Session, text: str) -> str | None:
    """The words of the line's only amount when it is a length ("5 cm"), else None."""
    from extract_chat.language.intensity import parse_modifiers

    mods = parse_modifiers(text, [o.name for o in session.scene.objects])
    if mods.count != 1 or mods.amount_m is None or not mods.words or mods.words[0] not in text:
        return None
    return mods.words[0]


def last_object(session: Session) -> str | None:
    """The id of the object of the last turn that had one: what "it" / "that one" means.

    A turn that changed nothing counts by the one object its words name: after "grab the
    cup" (refused), "ok then move closer to it" is about the cup, as a person means it."""
    names = [o.name for o in session.scene.objects]
    for turn in reversed(session.turns):
        for feature in reversed(turn.get("features") or []):
            if feature.get("object_id") or feature.get("object"):
                return feature.get("object_id") or feature.get("object")
        named = named_objects(turn.get("utterance") or "", names) if turn.get("kind") != "command" else []
        if len(named) == 1 and session.scene.find_object(named[0]) is not None:
            return session.scene.find_object(named[0]).ref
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
                         amounts=amounts.asked_amounts(text, "unsupported", result.question, session.scene, status="refused"))


NOT_LEARNABLE_REASONS = ("opposites", "unclear_part")
"""Questions whose answer says which part was meant, not what the words mean."""
NOT_LEARNABLE_FINDINGS = ("unsure_slip",)
"""Round 20: a slip of two direction words ("lsower": slower or lower) answered is that line's slip, not a phrase: the
next "lsower" may be the other word."""


def ask(session: Session, text: str, result: MatchResult, *, learn_from: str | None = None,
        answer_to: int | None = None, replaces: int | None = None) -> Reply:
    """Put the matcher's question to the person and remember its options for the answer
    (`replaces`: the turn a replacement's answer replaces the change of; its words,
    "no, I meant ...", are not offered for learning)."""
    if result.offer:
        # the learned reader's best reading, offered ("my best reading is to move up: do that?",
        # `language.second_reading`): a yes applies exactly it, a no leaves the motion, anything else is a new line
        session._pending = questions.OfferRest(text, result, result.offer, len(session.turns),
                                               replace_last=replaces is not None, resolved_from=replaces)
        return session.reply("question", result.question, match=result, utterance=text, decision="offered",
                             reason=result.reason, answer_to=answer_to,
                             kind="followup" if replaces is not None else "correction", resolved_from=replaces)
    # a line whose parts pull opposite ways, or one with an unclear part, is never a phrase for the
    # option chosen ("go left then right", answered "just left", offered to learn it as "move left")
    learnable = (replaces is None and result.reason not in NOT_LEARNABLE_REASONS
                 and result.finding not in NOT_LEARNABLE_FINDINGS)
    session._pending = questions.Clarify(learn_from or text, result, questions.options(result), len(session.turns),
                                         session.scene, learnable=learnable, replaces=replaces)
    return session.reply("question", questions.question_text(result), match=result, utterance=text,
                         decision="clarified", reason=result.reason, question=None, answer_to=answer_to,
                         kind="followup" if replaces is not None else "correction", resolved_from=replaces)


def apply(session: Session, text: str, result: MatchResult | None, matches: Sequence[FeatureMatch], *,
          learn_from: str | None = None, answer_to: int | None = None, kind: str = "correction",
          resolution: Sequence[str] = (), replace_last: bool = False, resolved_from: int | None = None,
          explanation: str | None = None, capped_from: tuple[dict, str] | None = None,
          take_back: bool = False) -> Reply:
    """Apply the matches to the current trajectory as one new step (or refuse, keeping it).

    `resolution`: how the object instance was read from an answer ("'2' = cup#2");
    `replace_last`: apply them instead of the change in effect, to what it was applied to,
    as one step (a take-back, the other way, "no, left"); `resolved_from` and
    `explanation`: the turn a follow-up was read against, and how, for the reply and record;
    `capped_from`: an accepted offer of part of an amount ({feature id: amount asked}, why);
    `take_back`: "less" / "too much": the result must not go further than the change it
    takes back (`_take_back_overshoot`).

    A length the robot stage cannot do whole is cut to the largest part it can
    (`amounts.shrink_to_feasible`): applied, capped, from `amounts.APPLY_SHRUNK_FRACTION` of it; offered
    as a question below that; refused below `MIN_SHRUNK_FRACTION`."""
    before = session.timeline.base if replace_last else session.current
    if before is None:
        raise ValueError("replace_last needs a change in effect")
    applied = apply_matches(session.scene, before.trajectory, matches, before.state)
    context = {"resolved_from": resolved_from, "explanation": explanation}
    features = [m.to_json() for m in matches]
    # a replacement that lands on the step before the change it replaces ("no, only 10 cm"
    # after "at least 12 cm", where the path was already 10.1 cm away) does change the motion
    back_to_base = replace_last and changed(session.current, applied.trajectory, applied.state)
    if not changed(before, applied.trajectory, applied.state) and not back_to_base:
        why = "; ".join(applied.notes) or "the path is already there"
        return session.reply("refused", f"That would not change the motion ({why}), so I left it as it is.",
                             match=result, utterance=text, decision="refused", reason="no change", kind=kind,
                             effect=applied.effect, answer_to=answer_to, features=features,
                             notes=list(applied.notes), amounts=amounts.refused_records(applied.steps, why),
                             **context)
    asked_by_feature, cap_why = capped_from or ({}, "")  # an accepted offer of part of an amount
    said = tuple(matches)
    smaller_note = None
    try:
        plan = planning.plan(session, applied.trajectory)
    except InfeasibleTrajectory as err:
        shrunk = amounts.shrink_to_feasible(session, before, matches, str(err))
        vague = amounts.shrink_vague(session, before, matches) if shrunk is None else None
        if shrunk is not None:
            asked_by_feature = {m.feature.id: m.amount for m in matches if m.amount is not None}
            *done, cap_why, fraction, limit = shrunk
            if fraction < amounts.APPLY_SHRUNK_FRACTION:  # much less than asked: offer it, move nothing yet
                return offer_shrunk(session, text, result, done, (str(err), limit), fraction, asked_by_feature,
                                    kind=kind, answer_to=answer_to, replace_last=replace_last, context=context)
            matches, applied, plan = done
        elif vague is not None:  # "go lower" said no amount: a smaller step is still what was said
            matches, applied, plan, fraction, _ = vague
            smaller_note = amounts.smaller_step_note(str(err), fraction)
        else:
            reason = f"The robot can't do that: {err}. I kept the previous trajectory."
            return session.reply("refused", reason, match=result, utterance=text, decision="rejected", kind=kind,
                                 reason=str(err), effect=applied.effect, answer_to=answer_to, executable=False,
                                 features=features, amounts=amounts.refused_records(applied.steps, str(err)),
                                 **context)
        features = [m.to_json() for m in matches]
    # an explicit speed factor runs as said where it is measured (the timing is coupled along the path)
    matches, applied, plan, asked_factors = amounts.reach_speed_factors(session, before, matches, applied, plan)
    trajectory = planning.reached(session, applied.trajectory)
    if not changed(before, trajectory, applied.state) and not back_to_base:
        why = amounts.speed_limit_why(session, before, matches)
        return session.reply("refused", f"That would not change the motion ({why}), so I left it as it is.",
                             match=result, utterance=text, decision="refused", reason="no change", kind=kind,
                             effect=applied.effect, answer_to=answer_to, features=features,
                             notes=[why], amounts=amounts.refused_records(applied.steps, why), **context)
    overshoot = _take_back_overshoot(session, matches, plan) if take_back else None
    if overshoot is not None:
        return session.reply("refused", overshoot, match=result, utterance=text, decision="refused",
                             reason="take-back would go further", kind=kind, effect=applied.effect,
                             answer_to=answer_to, features=features, notes=[overshoot],
                             amounts=amounts.refused_records(applied.steps, overshoot), **context)
    records = amounts.amount_records(applied.steps, before.plan, plan, before.trajectory.positions,
                                     asked_factors=asked_factors)
    beyond = amounts.factor_out_of_reach(records)
    if beyond is not None:  # "go 50 times faster": not that change capped, nothing like it
        return session.reply("refused", f"I can't do that: {beyond}. I kept the previous trajectory.",
                             match=result, utterance=text, decision="refused", reason="factor out of reach", kind=kind,
                             effect=applied.effect, answer_to=answer_to, features=features, notes=[beyond],
                             amounts=amounts.refused_records(applied.steps, beyond), **context)
    for rec in records:  # the amounts the robot stage made smaller: asked as said, reached as done
        if rec.get("feature") in asked_by_feature and rec["kind"] in ("shift", "distance_change"):
            asked = asked_by_feature[rec["feature"]]
            rec.update(asked=asked if rec["kind"] == "shift" else math.copysign(abs(asked), rec["asked"]),
                       capped=True, why=cap_why, status="capped")
    native = session.scene.source_format not in LATTE_FORMATS
    effect = amounts.reached_effect(applied.steps, records, before.plan if native else None, plan,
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
    notes = list(applied.notes) + [a["why"] for a in records if a["capped"] and a["why"] not in applied.notes]
    if smaller_note is not None:
        notes.insert(0, smaller_note)
    notes += [m.amount_note for m in matches if m.amount_note and m.amount_note not in notes]
    whole = local_scope.whole_path_note(text, matches, [o.name for o in session.scene.objects])
    if whole is not None:
        notes.append(whole)
    resolution = [*(result.resolution if result is not None else ()), *resolution]
    if resolution:  # which cup, and why ("'the left cup' = cup#1, 30 cm left of cup#2")
        text_out += " (" + "; ".join(resolution) + ".)"
    # a scale the deformation stopped at (x4) says nothing when the robot capped it lower (x1.26)
    told = [n for n in notes if n not in effect
            and not (amounts.ROBOT_CAP_WHY in effect and n.startswith(SCALE_LIMIT_NOTE))]
    if told:
        text_out += " Note: " + "; ".join(told) + "."
    if plan is not None:
        text_out += f" Executable, {plan.duration_s:.1f} s."
        plan_notes = [n for n in getattr(plan, "notes", ())
                      if not (amounts.ROBOT_CAP_WHY in effect and n.startswith("speed scale capped"))]
        if plan_notes:
            text_out += " (" + "; ".join(plan_notes) + ")"
    text_out += learning.offer(session, learn_from, matches)
    measures = {k: float(v) for step in applied.steps for k, v in step.result.measures.items()}
    return session.reply("applied", text_out, match=result, utterance=text, decision="applied", kind=kind,
                         effect=effect, answer_to=answer_to, features=features,  # as done, like the reply
                         measures=measures, notes=[*resolution, *notes], amounts=records,
                         executable=None if session.robot is None else True,
                         duration_s=None if plan is None else plan.duration_s, **context)


def _take_back_overshoot(session: Session, matches: Sequence[FeatureMatch], plan) -> str | None:
    """Why a take-back of a speed change would not take anything back, or None.

    The robot stage caps a speed-up at what the limits allow: "much faster" reached x1.26 of
    the x1.84 asked, and "less" (x1.36 asked) was capped at x1.26 again, so nothing changed
    while the reply said it took some back. A take-back whose motion is not slower than the
    speed-up it takes back (or not faster than the slow-down), by the plan's duration, is
    refused, with what to say instead."""
    current = session.current.plan
    if plan is None or current is None:
        return None
    sides = {m.feature.template.id for m in matches}
    faster = any("speed_increase" in t for t in sides)
    slower = any("speed_decrease" in t for t in sides)
    if faster == slower:
        return None
    took_back = (plan.duration_s > current.duration_s + 1e-3) if faster else (plan.duration_s < current.duration_s - 1e-3)
    if took_back:
        return None
    way = "faster" if faster else "slower"
    result = "leave it as fast as now" if faster else "leave it as slow as now"
    if abs(plan.duration_s - current.duration_s) > 1e-3:
        result = f"make it {way} than now"
    return (f"Taking some back would {result} ({current.duration_s:.2f} s -> {plan.duration_s:.2f} s): the robot's "
            f"limits had already capped the change ({session.current.label}). I left it as it is; say 'undo' to take "
            f"the change back whole, or give the speed you want (e.g. '10% {way}').")


def offer_shrunk(session: Session, text: str, result, done, errors: tuple[str, str], fraction: float,
                 asked_by_feature: dict, *, kind: str, answer_to, replace_last: bool, context: dict) -> Reply:
    """"The robot can't go 12 cm lower (...); it can go 6.6 cm: do that?" A yes applies
    exactly the offered matches (`questions.OfferRest`); anything else drops it. `errors`:
    what fails with all of it, and what fails with more than the part offered."""
    matches, applied, plan = done
    err, limit = errors
    why = amounts.cap_why(err, limit, fraction)
    session._pending = questions.OfferRest(text, result, tuple(matches), len(session.turns),
                                           replace_last=replace_last, resolved_from=context.get("resolved_from"),
                                           capped_from=(asked_by_feature, why))
    records = amounts.amount_records(applied.steps, None, None, status="asked", why=why)
    for rec in records:
        if rec.get("feature") in asked_by_feature:
            rec["asked"] = math.copysign(abs(asked_by_feature[rec["feature"]]), rec["asked"])
    beyond = "" if limit == err else f"; more than {100 * fraction:.0f}% of it fails too ({limit})"
    question = (f"The robot can't do all of that ({err}){beyond}. It can do {100 * fraction:.0f}% of it "
                f"({applied.effect}): do that? {questions.LEARN_HINT}")
    return session.reply("question", question, match=result, utterance=text, decision="offered", reason="capped",
                         kind=kind, effect=applied.effect, answer_to=answer_to, features=[m.to_json() for m in matches],
                         amounts=records, **context)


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
