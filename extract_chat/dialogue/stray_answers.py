"""A bare number or "no" when no question is open: an answer to nothing.

One reading for the chat (`engine.Session`) and `correct` (which chains lines as the chat
does): say what is missing instead of "That's not something I can do to the motion" with
the whole feature list, which is what both used to reply."""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class StrayAnswer:
    kind: str
    """"info" (nothing to act on) or "question" (a "no" to the change in effect: what instead?)."""
    text: str


_GREETING = re.compile(r"^\W*(?:hi+|hello+|hey+|hiya|howdy|yo|good\s+(?:morning|afternoon|evening)|greetings|"
                       r"hi\s+there|hello\s+there|hey\s+there)(?:\s+(?:robot|there|all|everyone|buddy|mate))?\W*$",
                       re.IGNORECASE)
""""hi", "hello robot", "good morning": the first thing many people type (it was refused as "That's
not something I can do to the motion" with the whole feature list)."""
_HESITATION = re.compile(r"^\W*(?:(?:h+m+|u+h+m*|u+m+|e+r+m*|a+h+|o+k+a*y*|well)[\s,.]+)*(?:h+m+|u+h+m*|u+m+|e+r+m*|a+h+|"
                         r"o+k+a*y*\s+h+m+|well|let\s+me\s+think|hang\s+on|one\s+(?:sec|second|moment)|"
                         r"just\s+a\s+(?:sec|second|moment)|"
                         # "hmm not sure" was refused as out of scope
                         r"(?:i'?m\s+|i\s+am\s+)?(?:not\s+(?:so\s+|too\s+|really\s+|quite\s+)?sure|unsure)(?:\s+(?:yet|now|really))?|"
                         r"i\s+(?:don'?t|do\s+not|dunno)\s+know(?:\s+yet)?|dunno|no\s+idea|let\s+me\s+see|"
                         r"(?:i'?m\s+|i\s+am\s+)?thinking)\W*$", re.IGNORECASE)
""""hmm", "um", "let me think": thinking aloud, not a request (refused as out of scope)."""


def is_hesitation(text: str) -> bool:
    """"hmm", "not sure", "let me think": no answer and no request (an open question stays open)."""
    return bool(_HESITATION.match(text))


def stray_answer(text: str, current_label: str | None, example: str = "go a bit lower") -> StrayAnswer | None:
    """The reply to `text` when it is a bare option number or a bare "no" (None otherwise).
    `current_label`: the change in effect ("up 7.0 cm"), None when nothing was changed;
    `example`: a line this task takes, for the hint."""
    from extract_chat.language.answers import NO, answer_word

    if _GREETING.match(text):
        return StrayAnswer("info", f"Hello. Tell me how the arm's motion should change (e.g. '{example}'); "
                                   "'what can you do?' lists what I can change.")
    if _HESITATION.match(text):
        undo = f", or 'undo' to take back '{current_label}'" if current_label is not None else ""
        return StrayAnswer("info", f"Take your time. Say how the motion should change (e.g. '{example}'){undo}.")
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
