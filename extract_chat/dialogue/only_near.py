""""near the cup only" / "just around the bowl" right after a change of the whole motion:
that change, limited to near the object, instead of it.

Why: after "slower", "near the cup only" was read as a fresh line and moved the path CLOSER to
the cup (a wrong feature), and "make it higher near the bowl" then "i mean only near the bowl"
replaced the move up by "get closer to the bowl". A speed change has a local form (slower near
an object), so it is replaced by that; a move along an axis has none in this feature set, so
the reply says so and nothing moves. "only"/"just" (or "i mean") must be said: "near the cup"
alone after "slower" stays an ordinary line."""

from __future__ import annotations

import re
from collections.abc import Sequence

_NEAR = (r"(?:near|around|round|by|close\s+to|next\s+to|beside|at|when\s+(?:it'?s\s+|it\s+is\s+)?(?:near|passing|"
         r"going\s+past|close\s+to|by)|while\s+(?:passing|near)|as\s+it\s+passes|passing)")
_LEAD = r"^(?:(?:ok|okay|no|sorry|actually|oh|hmm+|well|but|and)\s+)*"


def _pattern(name: str) -> re.Pattern[str]:
    obj = rf"(?:the\s+|that\s+|my\s+)?{re.escape(name.lower())}"
    tail = r"(?:\s+(?:please|pls|then|thanks))*$"
    return re.compile(
        _LEAD + rf"(?:(?:i\s+mean(?:t)?|i\s+said)\s+(?:only\s+|just\s+)?{_NEAR}\s+{obj}(?:\s+only)?"
        rf"|(?:only|just)\s+(?:do\s+it\s+|do\s+that\s+)?{_NEAR}\s+{obj}(?:\s+only)?"
        rf"|{_NEAR}\s+{obj}\s+only)" + tail)


def only_near(text: str, names: Sequence[str]) -> str | None:
    """The object a line limits the last change to ("near the cup only" -> "cup"), or None."""
    line = " ".join(re.sub(r"[,.!?;:]", " ", text.lower()).split())
    for name in sorted(names, key=len, reverse=True):
        if _pattern(name).match(line):
            return name
    return None
