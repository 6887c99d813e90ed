"""Sentence particles that carry no request: Singlish "lah", "leh", "lor", "hor", "sia".

Why: both round-12 blind sets had Singaporean English, and "keep at least 16 cm off the cup lah"
was refused as an absent object, "the cup lah" (the particle read as part of the name). These
words are no English words and never a direction or a thing, so they are left out before any
other reader, and the notes say so. Only at the end of a clause (before a comma, a full stop,
"?" or "!", or the end of the line), where the particle stands."""

from __future__ import annotations

import re

_PARTICLE = re.compile(r"(?:\s*,)?\s+(lah|la|leh|lor|hor|sia|alle|bre)\b(?=\s*(?:[,.!?]|$))", re.IGNORECASE)
"""Round 14 (its validation set) added a Malayalam tag, "alle" ("keep some distance alle"), and the Serbian "bre" ("closer
to the apple bre"): both were read as part of an object's name, an absent object, and refused."""


def drop_particles(text: str) -> tuple[str, str | None]:
    """(the text without its sentence particles, a note), or (text, None) when it has none."""
    found = [m.group(1).lower() for m in _PARTICLE.finditer(text)]
    if not found:
        return text, None
    kept = _PARTICLE.sub("", text)
    return kept, f"left out the sentence particle{'s' if len(found) > 1 else ''} {', '.join(repr(f) for f in found)}"
