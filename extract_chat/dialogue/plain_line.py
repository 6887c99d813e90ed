"""One way to flatten a typed line before a dialogue reader's regex reads it.

Why: `local_scope`, `scene_questions` and `undo_talk` each wrote their own one-liner for this
(lower case, the typographic apostrophe as "'", runs of spaces as one), differing only in
which punctuation they drop; a fix to one (the apostrophe) did not reach the others."""

from __future__ import annotations

import re


def plain_line(text: str, drop: str = "") -> str:
    """`text` in lower case, "\u2019" as "'", each character of `drop` as a space, single-spaced."""
    text = text.lower().replace("\u2019", "'")
    if drop:
        text = re.sub(f"[{re.escape(drop)}]", " ", text)
    return " ".join(text.split())
