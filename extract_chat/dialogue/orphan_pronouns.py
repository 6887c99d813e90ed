"""An object pronoun with nothing to point back to: "closer to it" as the first line.

Why: with no object named yet in the conversation, "closer to it" was refused as "not something
I can do to the motion" (the matcher finds no direction once "to it" is read as a landmark it
cannot place), although "closer" alone asks "relative to which object?". The engine looks for
the missing part in the line without the pronoun's phrase, so it asks which object, and the
answer completes it; the turn keeps the words as typed. Only a question comes of it, never a
motion."""

from __future__ import annotations

import re

_ORPHAN = re.compile(r"\s+(?:to|from|of|near|around|by|past|towards?|off)\s+(?:it|that|this|that\s+one|this\s+one|them)\b")


def without_orphan_pronoun(text: str) -> str | None:
    """The line without its object pronoun phrase ("closer to it" -> "closer"), or None when
    it has none."""
    low = " ".join(text.lower().split())
    out = _ORPHAN.sub("", low, count=1)
    return out if out != low and out.strip() else None
