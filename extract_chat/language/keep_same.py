"""A part that keeps one dimension as it is, beside a change of another: "faster but keep
the same path", "higher, keeping the speed as it is".

Why: "faster but keep the same path" was refused as a part that refers to something it
cannot tell ("the same"), though a speed change leaves the path where it is: the part asks
for nothing the other part would break. Such a part is dropped with a note when the other
parts change only other dimensions (a speed change keeps the path, a move keeps the speed);
when they change the dimension it keeps ("higher but keep the same path"), the line pulls two
ways and is left to the usual question."""

from __future__ import annotations

import re

_WHAT = {"path": "place", "route": "place", "line": "place", "track": "place", "trajectory": "place",
         "shape": "place", "position": "place", "positions": "place", "height": "place", "places": "place",
         "speed": "speed", "pace": "speed", "timing": "speed", "tempo": "speed", "speeds": "speed"}
_WORDS = "|".join(sorted(_WHAT, key=len, reverse=True))
_KEEP = re.compile(
    r"^(?:(?:but|and|while|just|please|though|otherwise)\s+)*(?:"
    rf"(?:keep|keeping|leave|leaving|stick\s+to|sticking\s+to|with)\s+(?:the\s+|its\s+|it'?s\s+)?(?:same\s+|current\s+)?(?P<a>{_WORDS})"
    r"(?:\s+(?:the\s+same|as\s+(?:it\s+is|it\s+was|before|now)|unchanged|alone|where\s+it\s+is))?"
    rf"|(?:don'?t|do\s+not|without)\s+(?:change|changing|touch|touching|alter|altering)\s+(?:the\s+|its\s+)?(?P<b>{_WORDS})"
    rf"|(?:the\s+)?(?:same|current)\s+(?P<c>{_WORDS})(?:\s+(?:please|though|otherwise))?"
    r")(?:\s+(?:please|though|otherwise|as\s+well|too))*\s*$",
    re.IGNORECASE,
)


def kept_dimension(part: str) -> str | None:
    """"place" or "speed" for a part that only keeps that dimension as it is, else None."""
    hit = _KEEP.match(" ".join(part.lower().strip(" ,.;!").split()))
    if hit is None:
        return None
    return _WHAT[(hit.group("a") or hit.group("b") or hit.group("c")).lower()]
