"""A bare number or "no" when no question is open: an answer to nothing.

One reading for the chat (`engine.Session`) and `correct` (which chains lines as the chat
does): say what is missing instead of "That's not something I can do to the motion" with
the whole feature list, which is what both used to reply."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class StrayAnswer:
    kind: str
    """"info" (nothing to act on) or "question" (a "no" to the change in effect: what instead?)."""
    text: str


def stray_answer(text: str, current_label: str | None, example: str = "go a bit lower") -> StrayAnswer | None:
    """The reply to `text` when it is a bare option number or a bare "no" (None otherwise).
    `current_label`: the change in effect ("up 7.0 cm"), None when nothing was changed;
    `example`: a line this task takes, for the hint."""
    from extract_chat.language.answers import NO, answer_word

    word = answer_word(text)
    if word.isdigit():
        return StrayAnswer("info", f"There is no open question for '{word}' to answer. Say how the motion "
                                   f"should change (e.g. '{example}').")
    if word in NO:
        if current_label is None:
            return StrayAnswer("info", "There is no change to say no to. Say how the motion should change "
                                       f"(e.g. '{example}').")
        return StrayAnswer("question", f"What should be different about '{current_label}'? Say it "
                                       "(e.g. 'no, lower'), or 'undo' to take it back.")
    return None
