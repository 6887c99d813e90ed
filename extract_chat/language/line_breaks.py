"""A line typed with its line breaks marked, as verse is: "autumn wind rushes / too fast past the red apple / gently,
slow down there".

Why: round 22 (val22) wrote haiku with a spaced slash between their lines; read as one sentence, each asked or was
refused ("the water jug waits, lonely / hurry past it now" ran one line into the next). A break ends a sentence, so a
spaced slash is read as a full stop. An unspaced one ("up/down", "km/h", "and/or") is left as it is."""

from __future__ import annotations

import re

_BREAK = re.compile(r"(?<=[\w'\"),;:!?])\s+/\s+(?=\w)")


def read_line_breaks(text: str) -> tuple[str, str | None]:
    """(the line with each marked break read as a full stop, a note), or (text, None)."""
    if not _BREAK.search(text):
        return text, None
    out = _BREAK.sub(". ", text)
    out = re.sub(r"[,;:]\.", ".", out)
    return out, f"read each ' / ' as the end of a line of verse: {out!r}"
