"""A level of something abstract said "high" or "low": "a high risk of contact", "the chance of it hitting the jug is
unacceptably high", "my hopes are high".

Round 21 (val21): such a "high" is no height of the path (two lines also went UP), and the noun is no scene object
("the risk is too high near the cup" was refused as an absent object 'risk'). The level is read as "great" or
"small", which names no axis, so the rest of the line decides. A speed said high or low ("the speed is too high")
is not touched: it is the speed.
"""

from __future__ import annotations

import re

ABSTRACT_NOUNS = frozenset("""
risk risks chance chances odds probability likelihood danger hazard hopes stakes tension stress pressure price
prices cost costs bill score scores error errors noise volume temperature battery confidence morale demand
standards expectations priority uncertainty variance threat
""".split())
"""Things whose level is said high or low but that are neither a height nor an object of a scene."""

_NOUN = "|".join(sorted(ABSTRACT_NOUNS, key=len, reverse=True))
_DEGREE = r"(?:(?:unacceptably|too|very|way|really|quite|rather|pretty|far|much|so|dangerously|worryingly|a\s+bit|" \
          r"still|getting|kind\s+of|kinda|awfully|extremely|incredibly|fairly|already)\s+)*"
_BEFORE_NOUN = re.compile(rf"\b(?P<level>high|low)(?P<gap>(?:est|er)?\s+)(?P<noun>{_NOUN})\b", re.IGNORECASE)
_SAID_OF_NOUN = re.compile(
    rf"\b(?P<noun>{_NOUN})\b(?P<between>[^,.;:!?]*?\b(?:is|are|was|were|'s|seems|looks|feels|stays|remains|gets|"
    rf"got)\s+{_DEGREE})(?P<level>high|low)(?:er)?\b",
    re.IGNORECASE)

_ROOM_ON_THE_SIDE = re.compile(
    r"\b(?P<noun>distance|clearance|gap|separation|margin)(?P<of>\s+(?:to|from|between|of)\s+[^,.;:!?]*?)?"
    r"\s+(?:is|'s|seems|looks|was|stays|remains)\b[^,.;:!?]*?\bon\s+the\s+(?P<level>high|low)\s+side\b",
    re.IGNORECASE)
"""A distance said "on the low side": round 22 (val22), "the distance to the water jug is an outlier on the low
side, increase it" went UP. It is the distance that is small, and "too small" is how the rest of the line reads it."""


def _size(level: str) -> str:
    return "great" if level.lower() == "high" else "small"


def read_abstract_levels(text: str) -> tuple[str, str | None]:
    """(the line with an abstract thing's "high"/"low" read as "great"/"small", a note), or (text, None)."""
    out = _BEFORE_NOUN.sub(lambda m: f"{_size(m['level'])} {m['noun']}", text)
    out = _SAID_OF_NOUN.sub(lambda m: f"{m['noun']}{m['between']}{_size(m['level'])}", out)
    out = _ROOM_ON_THE_SIDE.sub(lambda m: f"{m['noun']}{m['of'] or ''} is too {_size(m['level'])}", out)
    if out == text:
        return text, None
    return out, f"read a level of something abstract as no height: {out!r}"
