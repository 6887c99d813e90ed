"""Asking the person and reading their answer; nothing here changes the trajectory.

The matcher decides *whether* to ask, and `language.questions` words the question and
picks its options (the same for `match --json`); this module adds how to answer and
reads the answer: a number or ordinal ("2", "the second"), yes (the first option), no
(say it differently), cancel, or something else (the engine matches it: the option's own
words pick it, anything else is a rephrasing).
"""

from __future__ import annotations

from dataclasses import dataclass

from extract_chat.features.model import Feature
from extract_chat.language.answers import CANCEL, NO, YES, answer_word, option_number
from extract_chat.language.intensity import parse_modifiers, with_unit
from extract_chat.language.matcher import FeatureMatch, MatchResult, resolve_amount
from extract_chat.language.questions import clarification_options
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
    """"2 what? cm, mm, m or inches?" is open: the answer completes the utterance."""

    utterance: str
    turn_index: int


@dataclass(frozen=True)
class OfferRest:
    """"I can't pause, but I can keep further from the vase: do that?" is open (issue 14).

    The line was refused whole (all or nothing); a yes applies the parts it could do,
    anything but yes or no is read as a new line."""

    utterance: str
    result: MatchResult
    offer: tuple[FeatureMatch, ...]
    turn_index: int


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
    """"choose" (`match` is the chosen option), "no", "cancel", or "other" (words to match)."""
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
    so the options win over other readings ("right" is the cup on the right, not yes)."""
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
    if choice is None and word in YES:
        choice = 1
    if choice is not None:
        match, problem = chosen_match(pending, pending.options[choice - 1])
        return ClarifyAnswer("choose", match, problem)
    if word in NO:
        return ClarifyAnswer("no")
    if word in CANCEL:
        return ClarifyAnswer("cancel")
    return ClarifyAnswer("other")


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


def chosen_match(pending: Clarify, feature: Feature) -> tuple[FeatureMatch, str | None]:
    """The picked option as a match; a question applies nothing, so how much comes from the
    words that raised it ("a bit", "5 cm", "twice as fast"), read for this option
    (`resolve_amount`); the second value says why an amount cannot be used for it."""
    names = [] if pending.scene is None else [o.name for o in pending.scene.objects]
    m = parse_modifiers(pending.utterance, names)
    score = next((c.score for c in pending.result.candidates if c.feature.id == feature.id), 0.0)
    how, problem = ({"amount": m.amount_m}, None) if pending.scene is None else resolve_amount(m, feature, pending.scene)
    match = FeatureMatch(feature, score, feature.phrases[0], intensity=m.intensity, text=pending.utterance,
                         amount_words=", ".join(m.words[: m.count]), **how)
    return match, None if problem is None else problem[1]


def complete_unit(pending: UnitQuestion, text: str) -> str | None:
    """The utterance with the unit the answer names ("cm"), or None if it names none."""
    return with_unit(pending.utterance, text)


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
    if word in YES:
        return True
    if word in NO or word in CANCEL:
        return False
    return None
