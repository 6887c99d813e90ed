"""A simile after a change says how it should look, not another change: "a touch higher, like lifting a gather".

Why: round 13's validation set had "a touch higher, like lifting a gather" refused as a grasp ("lifting") and
"go lower, like skimming the bottom of the wall" refused for an absent wall: the simile's verb and its things were
read as requests. A trailing "like <verb>-ing ..." clause, after a part that already names a way, is left out (and
said). Where the simile IS the request ("it's like watching paint dry": a speed idiom) no way stands before it, and
the line is left as it is.
"""

from __future__ import annotations

import re

_WAY = re.compile(
    r"\b(?:higher|lower|up|down|left|right|closer|nearer|further|farther|away|faster|slower|quicker|forwards?|"
    r"backwards?|raise|lift|drop|speed\s+up|slow\s+down)\b", re.IGNORECASE)
_TRAILING_SIMILE = re.compile(
    r"^(?P<main>.*?\S)\s*,?\s+(?P<simile>(?:just\s+)?like\s+(?:you'?re\s+|you\s+are\s+|it'?s\s+|its\s+|it\s+is\s+|"
    r"someone\s+|somebody\s+)?[a-z]+ing\b[^,.;!?]*)[.!]*\s*$",
    re.IGNORECASE,
)


def drop_trailing_simile(text: str) -> tuple[str, str | None]:
    """(the line without a trailing simile, a note), or (text, None)."""
    m = _TRAILING_SIMILE.match(text)
    if m is None or not _WAY.search(m.group("main")):
        return text, None
    return m.group("main").rstrip(" ,"), f"left out {m.group('simile')!r}: a simile of how the change should look"
