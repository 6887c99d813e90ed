"""An object pronoun with nothing to point back to: "closer to it" as the first line.

Why: with no object named yet in the conversation, "closer to it" was refused as "not something
I can do to the motion" (the matcher finds no direction once "to it" is read as a landmark it
cannot place), although "closer" alone asks "relative to which object?". The engine looks for
the missing part in the line without the pronoun's phrase, so it asks which object, and the
answer completes it; the turn keeps the words as typed. Only a question comes of it, never a
motion. "go up to it" is an approach ("closer", which object?), not "go up": the pronoun's phrase
taken off left "go up", and the question offered up / down / back."""

from __future__ import annotations

import re

_APPROACH = re.compile(
    r"\b(?:go|goes|going|come|comes|coming|move|moving|head|get|walk|sidle|creep|edge|inch|drift|swing|steer|bring\s+it|"
    r"take\s+it)\s+(?:(?:right|all\s+the\s+way|straight|a\s+bit|a\s+little)\s+)?up\s+(?:close\s+|closer\s+|near\s+)?"
    r"(?:to|towards?|beside|next\s+to|alongside)\s+(?:it|that|this|that\s+one|this\s+one|them)\b")
"""Coming up to a thing ("go up to it", "sidle up to that"): an approach, not a move up."""
_ORPHAN = re.compile(r"\s+(?:to|from|of|near|around|by|past|towards?|off)\s+(?:it|that|this|that\s+one|this\s+one|them)\b")


_ORPHAN_PLACE = re.compile(
    r"\b(?:near|around|round|by|past|beside|next\s+to|close\s+to|at|when\s+(?:it'?s\s+|it\s+is\s+)?(?:near|passing|by))\s+"
    r"(?:it|that|this|that\s+one|this\s+one|them)"
    r"(?=\s*(?:[,.!?;]|$|(?:please|pls|then|too|thanks|though|now|again|only|and|but)\b))")


def names_orphan_place(text: str) -> bool:
    """"slower near it", "speed up around that": a place said only by a pronoun (with nothing
    named earlier, it points at no object: the change must not go along the whole path in silence)."""
    return bool(_ORPHAN_PLACE.search(" ".join(text.lower().replace("\u2019", "'").split())))


def without_orphan_pronoun(text: str) -> str | None:
    """The line without its object pronoun phrase ("closer to it" -> "closer"), or None when
    it has none."""
    low = " ".join(text.lower().split())
    out = _APPROACH.sub("move closer", low, count=1)
    if out != low:
        return out
    out = _ORPHAN.sub("", low, count=1)
    return out if out != low and out.strip() else None
