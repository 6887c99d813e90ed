"""A request asked as a negative question: "couldn't it be lower?", "can it not hurry up" want lower, and hurry; and a
complaint asked as one ("is it just me or is this painfully slow?").

Why: the negation reader took the "n't" and the "not" of such questions as negating the way after them, so
"couldn't it be lower" went HIGHER and "could it not go faster" SLOWER, the worst failure there is (round 15:
found on the tuning sets' "why is it taking so long, can it not hurry up", "could it not hurry?"). A negative
question about the arm is a suggestion: the speaker asks why it does not do that.

Only these forms are read so: a modal with "n't" before the arm's subject ("couldn't it", "can't you",
"wouldn't the arm"), and "can it not" / "could it not" with "it" or the arm as the subject. "Could YOU not ..."
stays as typed: said to a person it is the polite "please stop" ("could you not swing it left"). A degree word
anywhere after it in its clause ("couldn't it go so fast", "can it not brush past the cup so closely") keeps the
negation: that asks for less of it.
"""

from __future__ import annotations

import re

_DEGREE = r"(?![^,.;:!?]*\b(?:so|that|this|as|too|such|keep|stay)\b)"
_CONTRACTED = re.compile(
    r"\b(?P<modal>can'?t|cannot|couldn'?t|wouldn'?t|won'?t)\s+(?=(?:it|you|we|the\s+(?:arm|robot|spoon|path))\s+" + _DEGREE + r")",
    re.IGNORECASE)
_UNCONTRACTED = {"can't": "can", "cant": "can", "cannot": "can", "couldn't": "could", "couldnt": "could",
                 "wouldn't": "would", "wouldnt": "would", "won't": "will", "wont": "will"}
_NOT_AFTER = re.compile(
    r"\b(?P<modal>can|could)\s+(?P<subject>it|the\s+(?:arm|robot|spoon|path))\s+not\s+" + _DEGREE, re.IGNORECASE)


_JUST_ME = re.compile(
    r"^\s*(?:(?:honestly|seriously|ok|okay|so|um|hmm)\s*,?\s+)?(?:is\s+it\s+(?:just\s+)?me|am\s+i\s+(?:crazy|mad|wrong|imagining\s+it))"
    r"\s*,?\s+or\s+(?P<verb>is|are|was|does|do)\s+(?P<subject>this|that|it|the\s+[a-z]+(?:\s+[a-z]+)?)\s+(?P<rest>[^?]+?)\s*\?*\s*$",
    re.IGNORECASE)
"""Round 15 (set 14, tuning): "is it just me or is this painfully slow?" is a complaint, no question (it was refused as
one): read as "this is painfully slow"."""


def read_rhetorical_request(text: str) -> tuple[str, str | None]:
    """(the line with the question's negation taken out, or its complaint said plainly, a note), or (text, None)."""
    m = _JUST_ME.match(text)
    if m is not None:
        verb = m.group("verb").lower()
        if verb in ("is", "are", "was"):
            out = f"{m.group('subject')} {verb} {m.group('rest')}"
        else:
            out = f"{m.group('subject')} {m.group('rest')}"
        return out, f"read {text!r} as {out!r}: a complaint asked as a question"
    out = _CONTRACTED.sub(lambda m: _UNCONTRACTED[m.group("modal").lower()] + " ", text)
    out = _NOT_AFTER.sub(lambda m: f"{m.group('modal')} {m.group('subject')} ", out)
    if out == text:
        return text, None
    return out, f"read {text!r} as {out!r}: a negative question asks for the change, it does not deny it"
