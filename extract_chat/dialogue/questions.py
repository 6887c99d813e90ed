"""Asking the person and reading their answer; nothing here changes the trajectory.

The matcher decides *whether* to ask, and `language.questions` words the question and
picks its options (the same for `match --json`); this module adds how to answer and
reads the answer: a number or ordinal ("2", "the second"), the option's own direction
or object words ("right", "further", "closer please", "the cup"), yes (the first option),
no (say it differently), cancel, or something else (the engine matches it: words that
act on an option pick it, anything else is a new correction and the question is dropped).
Direction and object words are read *before* yes/no, because "right" is both a yes-word
and a direction: answering "left or right?" with "right" means right.

It also builds the questions the matcher does not ask: which way, for a line that names
a change but no direction ("adjust it", "change the distance to the bowl"), and which
object, for a line that says closer/further but names none ("move closer").
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from extract_chat.features.model import Feature
from extract_chat.language.answers import CANCEL, NO, answer_word, means_yes, option_number
from extract_chat.language.intensity import parse_modifiers, with_unit
from extract_chat.language.matcher import FeatureMatch, MatchResult, resolve_amount
from extract_chat.language.polarity import named_objects, read_polarity, template_side
from extract_chat.language.questions import clarification_options, describe
from extract_chat.language.second_reading import NOTE_PREFIX
from extract_chat.scene import Scene

ANSWER_HINT = "(a number, 'no' to say it differently, or 'cancel')"
LEARN_HINT = "(yes/no)"


@dataclass(frozen=True)
class Clarify:
    """A clarifying question is open: which of these features did the person mean?"""

    utterance: str
    result: MatchResult
    options: tuple[Feature, ...]
    turn_index: int
    scene: Scene | None = None
    """The scene asked about: how an amount in the words reads depends on its units."""
    learnable: bool = True
    """False when the words that raised it lack what the answer adds (a direction, an
    object): remembering them for the chosen feature would teach a guess."""
    replaces: int | None = None
    """The turn whose change the answer replaces ("no, I meant sideways" + "left" is left
    INSTEAD of that turn's change, not on top of it); None: the answer adds a change."""
    question: str = ""
    """Our own question's words (which way / which object), asked again after a bare yes."""
    yes_picks_first: bool = True
    """The matcher's "did you mean 1) ..." lists its best guess first, so yes takes it.
    Our own "Which way? 1) down, 2) up" and "which object?" list no guess: a yes says
    nothing about the way or the object, and taking option 1 would move on a coin toss."""


@dataclass(frozen=True)
class Rephrase:
    """The person said "no" to the options; the next line says it in other words."""

    utterance: str
    turn_index: int


@dataclass(frozen=True)
class LearnOffer:
    """"Shall I remember this phrase for this feature?" is open."""

    phrase: str
    feature: Feature


@dataclass(frozen=True)
class UnitQuestion:
    """"2 what? cm, mm, m or inches?" is open: the answer completes the utterance. Or, on
    a normalised-units scene, "'5 cm' has no meaning here; say a plain number": then
    `number_for` holds the length words ("5 cm") a bare number answer ("0.1") replaces."""

    utterance: str
    turn_index: int
    replaces: int | None = None
    """As `Clarify.replaces` ("no, 3" + "cm" replaces the change in effect)."""
    number_for: str | None = None
    suggested_unit: str | None = None
    """The unit the change in effect was said in ("go up 5 cm", "2 more"): a yes means it."""
    count_for: str | None = None
    count_unit: str | None = None
    """"How many cm?" is open (a unit with no number, "a few cm"): the words `count_for` stand
    for the amount the answer gives ("3 cm", or "3" in `count_unit`); it was refused as a line
    of its own, so the amount asked about was lost."""


@dataclass(frozen=True)
class OfferRest:
    """"I can't pause, but I can keep further from the vase: do that?" is open (issue 14).

    The line was refused whole (all or nothing); a yes applies the parts it could do,
    anything but yes or no is read as a new line."""

    utterance: str
    result: MatchResult
    offer: tuple[FeatureMatch, ...]
    turn_index: int
    replace_last: bool = False
    """A yes applies the offer instead of the change in effect (an offer for a follow-up
    that replaces it: "no, 12 cm" the robot can only partly do)."""
    resolved_from: int | None = None
    capped_from: tuple[dict, str] | None = None
    """For an offer of part of an amount: ({feature id: the amount asked}, why it was cut),
    so the applied turn's record says asked, reached and why."""


Pending = Clarify | Rephrase | LearnOffer | UnitQuestion | OfferRest


def options(result: MatchResult) -> tuple[Feature, ...]:
    """The features the question offers, numbered from 1 (the matcher's own options; for
    "which cup?", the same feature on each candidate object)."""
    if result.options:
        by_id = {c.feature.id: c.feature for c in result.candidates}
        return tuple(by_id[i] for i in result.options if i in by_id)
    return tuple(c.feature for c in clarification_options(result.candidates, result.reason))


def question_text(result: MatchResult) -> str:
    """The matcher's question, word for word, and how to answer it."""
    return f"{result.question} {ANSWER_HINT}"


@dataclass(frozen=True)
class ClarifyAnswer:
    kind: str
    """"choose" (`match` is the chosen option), "no", "cancel", "again" (which cup, asked
    again), "which" (a bare yes to a question with no best guess), or "other" (words to match)."""
    match: FeatureMatch | None = None
    problem: str | None = None
    """For "choose": why the words' amount does not fit the chosen option (then ask)."""
    why: str | None = None
    """How a "which cup?" answer was read ("'the left one' = cup#1, ...")."""
    options: tuple[Feature, ...] = ()
    """For "again": the options the answer still fits (asked again)."""


def read_clarify_answer(pending: Clarify, text: str, scene=None) -> ClarifyAnswer:
    """Read an answer to a clarifying question without the matcher.

    "Which cup?" is read against the offered objects first ("the left one", "red", "2"),
    so the options win over other readings ("right" is the cup on the right, not yes).
    Otherwise: a number, no/cancel, the options' own words, then yes. The options' words
    come before the yes-words because "right" is both; no- and cancel-words name no
    direction, so they go first. A yes takes the first option only where the question
    put a best guess first (`Clarify.yes_picks_first`)."""
    if pending.result.reason == "which_object" and scene is not None and pending.options:
        from extract_chat.language.references import read_instance_answer

        objects = [f.object for f in pending.options]
        obj, _why = read_instance_answer(text, objects, scene)
        if obj is not None:
            feature = next(f for f in pending.options if f.object is obj)
            match, problem = chosen_match(pending, feature)
            return ClarifyAnswer("choose", match, problem, why=_why)
        from extract_chat.language.references import answer_fits

        fits = answer_fits(text, objects, scene)
        if fits is not None:  # words about which one, but not one: ask again, never guess
            kept = tuple(f for f in pending.options if any(f.object is o for o in fits)) or pending.options
            return ClarifyAnswer("again", why=_why if fits else f"none of them fits {text.strip()!r}", options=kept)
    word = answer_word(text)
    choice = option_number(word, len(pending.options))
    if choice is not None:
        # "2" is the option's number, not an amount: how much comes from the question's words
        return ClarifyAnswer("choose", *chosen_match(pending, pending.options[choice - 1]))
    if word in NO:
        return ClarifyAnswer("no")
    if word in CANCEL:
        return ClarifyAnswer("cancel")
    picked = option_by_words(text, pending.options, [] if scene is None else [o.name for o in scene.objects])
    if picked is not None:
        return ClarifyAnswer("choose", *chosen_match(pending, picked, text))
    picked = _object_by_place(pending, text, scene)
    if picked is not None:
        return ClarifyAnswer("choose", *chosen_match(pending, picked[0], text), why=picked[1])
    if means_yes(word):
        if not pending.yes_picks_first and len(pending.options) > 1:
            return ClarifyAnswer("which")
        return ClarifyAnswer("choose", *chosen_match(pending, pending.options[0], text))
    return ClarifyAnswer("other")


_ONE = re.compile(r"\b(?:one|thing|object)\b")


def _object_by_place(pending: Clarify, text: str, scene) -> tuple[Feature, str] | None:
    """"the one on the left" to "closer: which object? 1) the cup, 2) the bowl ...": the one
    option whose object the words place (`references.read_instance_answer`: left of, behind,
    nearest to ...). Only when the options are one change for different objects, and the
    answer says "one"/"thing" ("the left one"), so "left" alone stays a direction word. It
    was asked "move left, right or forward?", and a yes applied "move left"."""
    options = pending.options
    if scene is None or len(options) < 2 or not _ONE.search(text.lower()):
        return None
    objects = [f.object for f in options]
    if any(o is None for o in objects) or len({o.ref for o in objects}) != len(objects) \
            or len({f.template.id for f in options}) != 1:
        return None
    from extract_chat.language.references import read_instance_answer

    obj, why = read_instance_answer(text, objects, scene)
    if obj is None:
        return None
    return next(f for f in options if f.object is obj), why


def ask_again(pending: Clarify, answer: ClarifyAnswer, scene) -> tuple[Clarify, str]:
    """"Which cup?" once more, among the options the answer still fits ("the white one"
    with two white cups), each named by what tells these apart."""
    from dataclasses import replace

    from extract_chat.language.questions import which_object_question
    from extract_chat.language.references import describe_options

    labels = describe_options([f.object for f in answer.options], scene)
    question = which_object_question(answer.options, labels)
    result = replace(pending.result, question=question, options=tuple(f.id for f in answer.options))
    text = f"I still can't tell which ({answer.why}). {question} {ANSWER_HINT}"
    return replace(pending, result=result, options=answer.options), text


def _named_by_modifier(text: str, names: Sequence[str]) -> list[str]:
    """"the water one" for the water jug: a word of one name (not its head noun) before "one"
    names that object when it is in no other name; [] otherwise."""
    m = re.search(r"\b([a-z]+)\s+one\b", text.lower())
    if m is None or m.group(1) in ("the", "a", "that", "this", "which", "other", "first", "last", "same", "no", "any"):
        return []
    fits = [n for n in names if m.group(1) in n.lower().split()[:-1]]
    return fits if len(fits) == 1 else []


def option_by_words(text: str, options: Sequence[Feature], object_names: Sequence[str]) -> Feature | None:
    """The one option the answer's direction and object words fit ("right", "further",
    "away from it", "the cup"), or None when they fit none or several."""
    names = list(object_names) or [o.object.name for o in options if o.object is not None]
    named = named_objects(text, names) or _named_by_modifier(text, names)
    pool = [o for o in options if o.object is not None and o.object.name in named] if named else list(options)
    if named and not pool:
        return None
    sided = []
    for option in pool:
        side = template_side(option.template.deformation, option.template.params)
        if side is None:
            continue
        # distance words count next to an object: "further" answers for the option's object
        probe = text if option.object is None or named else f"{text} {option.object.name}"
        evidence = read_polarity(probe, names).get(side[0])
        if evidence is not None and evidence.sign == side[1] and any(not h.weak for h in evidence.hits):
            sided.append(option)
    if len(sided) == 1:
        return sided[0]
    if not sided and named and len(pool) == 1:
        return pool[0]
    return None


def chosen_match(pending: Clarify, feature: Feature, answer: str = "") -> tuple[FeatureMatch, str | None]:
    """The picked option as a match; how much comes from the answer when it says ("up a
    bit"), else from the words that raised the question ("a bit", "5 cm", "twice as
    fast"), read for this option (`resolve_amount`); the second value says why an amount
    cannot be used for it."""
    names = [] if pending.scene is None else [o.name for o in pending.scene.objects]
    m = parse_modifiers(answer, names) if answer else None
    if m is None or not m.words:
        m = parse_modifiers(pending.utterance, names)
    score = next((c.score for c in pending.result.candidates if c.feature.id == feature.id), 0.0)
    how, problem = ({"amount": m.amount_m}, None) if pending.scene is None else resolve_amount(m, feature, pending.scene)
    match = FeatureMatch(feature, score, feature.phrases[0], intensity=m.intensity, text=pending.utterance,
                         amount_words=", ".join(m.words[: m.count]), **how)
    return match, None if problem is None else problem[1]


_BARE_NUMBER = re.compile(r"^\s*\+?(\d+(?:\.\d*)?|\.\d+)\s*(?:units?)?\s*[.!]?\s*$", re.IGNORECASE)


def complete_unit(pending: UnitQuestion, text: str) -> str | None:
    """The utterance with the unit the answer names ("cm"), or with the plain number it
    gives in place of the length words ("go up 5 cm", "0.1" -> "go up 0.1"); None when the
    answer is neither (it is then read as a new line)."""
    if pending.count_for is not None:
        return _with_count(pending, text)
    if pending.number_for is not None:
        number = _BARE_NUMBER.match(text)
        if number is None or pending.number_for not in pending.utterance:
            return None
        return pending.utterance.replace(pending.number_for, number.group(1), 1)
    if pending.suggested_unit is not None and read_yes_no(text) is True:  # "2 what? ... 'yes' = cm"
        return with_unit(pending.utterance, pending.suggested_unit)
    return with_unit(pending.utterance, text)


_COUNT_ANSWER = re.compile(r"^\s*(?:(?:about|around|say|maybe|like|oh|ok|okay|um|uh|erm|just|make\s+it|let'?s\s+say)"
                           r"[\s,]+)*(?P<amount>.+?)[\s,]*(?:please|pls|thanks|then|i\s+guess|i\s+think)?[\s.!]*$",
                           re.IGNORECASE)


def _with_count(pending: UnitQuestion, text: str) -> str | None:
    """`pending.utterance` with its numberless amount replaced by the answer's ("3 cm", "3",
    "about 4 inches"); None when the answer is not one amount of length (a new line)."""
    said = _COUNT_ANSWER.match(text)
    if said is None or pending.count_for not in pending.utterance:
        return None
    answer = said.group("amount")
    mods = parse_modifiers(answer)
    if mods.count != 1 or not mods.words or mods.at_least or mods.factor is not None or mods.unclear:
        return None
    if mods.residual.strip(" .,!"):
        return None  # "3 cm to the left": a line of its own
    if mods.amount_m is None and mods.number is not None and pending.count_unit:
        answer = f"{answer} {pending.count_unit}"
    elif mods.amount_m is None:
        return None
    return pending.utterance.replace(pending.count_for, answer, 1)


def names_an_option(result: MatchResult, pending: Clarify) -> bool:
    """Did the answer, matched on its own, act on exactly one of the offered features?"""
    return (bool(result.features) and len(result.features) == 1
            and result.features[0].feature.id in {f.id for f in pending.options})


def read_yes_no(text: str) -> bool | None:
    """True (yes), False (no or cancel), or None: not an answer, read it as a correction."""
    return read_learn_answer(text)


def read_learn_answer(text: str) -> bool | None:
    """True (remember it), False (don't), or None: not an answer, read it as a correction."""
    word = answer_word(text, " .!")  # "yes?" is not a yes to saving a phrase
    if means_yes(word):
        return True
    if word in NO or word in CANCEL:
        return False
    return None


def which_way_options(result: MatchResult, axis: str | None, named: Sequence[str]) -> tuple[Feature, ...]:
    """For a line with no direction: the likely feature (on the axis or object the words
    name, else the best) and its opposite, plus the next best otherwise (3 at most)."""
    by_id = {c.feature.id: c.feature for c in result.candidates}

    def fits(f: Feature) -> bool:
        side = template_side(f.template.deformation, f.template.params)
        if named and (f.object is None or f.object.name not in named):
            return False
        return axis is None or (side is not None and side[0] == axis)

    best = next((c.feature for c in result.candidates if fits(c.feature)), None)
    if best is None:
        best = result.candidates[0].feature if result.candidates else None
    if best is None:
        return ()
    out = [best]
    opposite = by_id.get(best.opposite_id or "")
    if opposite is not None:
        out.append(opposite)
    if axis is None and not named:
        nxt = next((c.feature for c in result.candidates if c.feature.id not in {f.id for f in out}), None)
        if nxt is not None:
            out.append(nxt)
    return tuple(out)


def which_object_options(features: Sequence[Feature], sign: int, object_names: Sequence[str]) -> tuple[Feature, ...]:
    """For "move closer" / "stay away" without an object: that distance change, per object."""
    out = []
    for name in object_names:
        for f in features:
            side = template_side(f.template.deformation, f.template.params)
            if (f.object is not None and f.object.name == name and f.template.deformation == "object_distance"
                    and side is not None and side[1] == sign):
                out.append(f)
                break
    return tuple(out)


def best_reading(result: MatchResult | None) -> Feature | None:
    """The one change the learned reader offered for this question (`language.second_reading`),
    or None: the chat's own "which way?" lists it first and lets a yes take it."""
    if result is None or len(result.offer) != 1 or not any(n.startswith(NOTE_PREFIX) for n in result.notes):
        return None
    return result.offer[0].feature


def which_way_question(options: Sequence[Feature]) -> str:
    listed = ", ".join(f"{i}) {describe(f)}" for i, f in enumerate(options, 1))
    return f"Which way? Did you mean {listed}?"


def which_object_question(options: Sequence[Feature], lead: str = "Relative to which object?") -> str:
    listed = ", ".join(f"{i}) {describe(f)}" for i, f in enumerate(options, 1))
    return f"{lead} {listed}?"


@dataclass(frozen=True)
class MissingPart:
    """A line that cannot be acted on as it stands: it names no direction or no object."""

    reason: str
    """"no_direction" | "which_object" """
    options: tuple[Feature, ...]
    question: str
    """The question without the answering hint (as `match --json` prints it)."""

    def as_result(self, result: MatchResult) -> MatchResult:
        """The matcher's result turned into this question (for `match` and `correct`)."""
        from dataclasses import replace

        return replace(result, features=(), needs_clarification=True, question=self.question, reason=self.reason,
                       notes=(*result.notes, f"asked: {self.reason.replace('_', ' ')}"))


def missing_part(text: str, result: MatchResult, features: Sequence[Feature], object_names: Sequence[str]
                 ) -> MissingPart | None:
    """"move closer" (which object?) or "adjust it" / "the apple" (which way?): never a
    motion. The same for the chat, `match` and `correct`."""
    from extract_chat.dialogue import followups

    if result.reason == "unsupported":
        return None  # "the vase" with no vase: the scope refusal names what is there
    if _object_read_from_slip(result):
        return None  # words10: "further from the bowel" acted on as the bowl (`language.name_slips`)
    sign = followups.distance_without_object(text, object_names)
    if sign:
        options = which_object_options(features, sign, object_names)
        if options:
            return MissingPart("which_object", options, which_object_question(options))
    if followups.names_change_without_direction(text, object_names):
        if result.out_of_scope and not followups.is_generic_change(text):
            return None
        named = followups.named_objects(text, object_names)
        options = which_way_options(result, followups.vague_axis(text), named)
        if options:
            return MissingPart("no_direction", options, which_way_question(options))
    return None


def _object_read_from_slip(result: MatchResult) -> bool:
    """Whether the matcher acted on an object it read from a slip in the typed name ("typo: read 'bowel' as
    'bowl'"): the line names that object, though not as the scene spells it."""
    read_as = {n.split(" as ", 1)[1].split("'")[1] for n in result.notes
               if n.startswith("typo: read ") and " as '" in n}
    return bool(read_as) and bool(result.features) and all(
        f.feature.object is not None and any(w in read_as or f.feature.object.name.lower() in read_as
                                             for w in f.feature.object.name.lower().split())
        for f in result.features)


def ask_what_is_missing(result: MatchResult, features: Sequence[Feature], object_names: Sequence[str]) -> MatchResult:
    """A fresh match read as the chat reads it: a line naming no direction ("adjust it")
    or no object ("move closer") is a question, never a motion. One function for `match`,
    `correct` and `replay --rematch`, so none of them acts where the chat asked."""
    from extract_chat.dialogue.followups import may_lack_direction

    if result.reason == "no_features" or not may_lack_direction(result.utterance, object_names):
        return result
    missing = missing_part(result.utterance, result, features, object_names)
    return result if missing is None else missing.as_result(result)
