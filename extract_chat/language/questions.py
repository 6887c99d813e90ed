"""The one builder of clarifying questions: which options to offer and how to ask.

The matcher puts this question in `MatchResult.question` (what `match --json` prints) and
the dialogue asks the same words and reads a number against the same options, so the
chat and `match` never ask differently about the same line. How to *answer* (a number,
"no", "cancel") is the dialogue's business and is added there.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING

from extract_chat.features.model import Feature, fill_object

if TYPE_CHECKING:
    from extract_chat.language.matcher import Candidate

OPPOSITE_OPTIONS = 2
"""An opposite tie offers just the pair."""
OTHER_OPTIONS = 3
"""Any other question offers the top three features."""

NO_FEATURES_QUESTION = "This task has no features for this scene."


def clarification_options(candidates: Sequence[Candidate], reason: str | None) -> tuple[Candidate, ...]:
    """The options a question offers: the opposite pair, or the top three distinct features."""
    n = OPPOSITE_OPTIONS if reason == "opposites" else OTHER_OPTIONS
    seen: list[Candidate] = []
    for c in candidates:
        if all(c.feature.id != s.feature.id for s in seen):
            seen.append(c)
        if len(seen) == n:
            break
    return tuple(seen)


def clarifying_question(reason: str | None, options: Sequence[Feature], *, named: Iterable[str] = ()) -> str:
    """The question for a line the matcher will not act on alone.

    `reason`: the matcher's ("opposites", "low_confidence", "several_objects",
    "no_features"); `named`: for "several_objects", the objects the line names."""
    if reason == "no_features" or not options:
        return NO_FEATURES_QUESTION
    listed = ", ".join(f"{i}) {describe(f)}" for i, f in enumerate(options, 1))
    if reason == "opposites":
        head = "That could go either way."
    elif reason == "several_objects":
        head = f"You named {' and '.join(sorted(named))}, and I move relative to one object at a time."
    else:
        head = "I'm not sure what you mean."
    return f"{head} Did you mean {listed}?"


def which_object_question(options: Sequence[Feature], labels: Sequence[str]) -> str:
    """Which of several same-named objects: each named by its most telling description."""
    name = options[0].object.name if options and options[0].object is not None else "object"
    listed = ", ".join(f"{i}) {label}" for i, label in enumerate(labels, 1))
    return f"There is more than one {name}. Which one do you mean: {listed}?"


def describe(feature: Feature) -> str:
    """The feature in words a person would use ("keep further away from the bowl")."""
    text = feature.template.description or feature.template.id.replace("_", " ")
    if feature.object is not None:
        if feature.object.label and feature.object.ref != feature.object.name:  # one of several cups
            return text.replace("the {obj}", "{obj}").replace("{obj}", feature.object.label)
        return fill_object(text.replace("{obj}", "the {obj}"), feature.object.name)
    return text
