"""A part of a scene object named with the object is the object (issue 14).

Why: people point at the part they fear for: "it's scraping the cup handle", "too close to the rim of
the bowl", "mind the jug's spout". The scene knows the cup, not its handle, and the part's word read
as something else: "handle" and "stalk" as verbs of other tasks (refused), "rim" as nothing (asked),
and "its dipping too close to the bowl rim" went UP. The distance is kept from the whole object's
surface anyway, so the object is what the line means.

How: per scene's names (once, cached), one compiled pattern over "<name> <part>", "<name>'s <part>"
and "the <part> of the <name>", for a closed list of part nouns that are no direction or place word
(rim, handle, lid, spout ...; not "top", "side", "front", "back", "bottom": "over the top of the bowl"
says where; not "neck": "breathing down the cup's neck" is an idiom of crowding). The part is taken off and the note says so; a part word without a scene object's name
beside it is left alone.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import lru_cache

PARTS = ("rim", "rims", "brim", "lip", "edge", "edges", "handle", "handles", "lid", "lids", "spout", "stalk", "stem",
         "stems", "base", "cap", "knob", "wall", "walls", "corner", "corners", "contents", "skin", "leaf",
         "leaves", "tip", "surface", "body", "nozzle", "strap", "straps", "buttons", "screen", "lens")
"""Nouns for a part of a thing, never a direction word or a place word of their own."""
_PART = "(?:" + "|".join(sorted(PARTS, key=len, reverse=True)) + ")"
_ANY_PART = re.compile(rf"\b{_PART}\b", re.IGNORECASE)
"""A part noun as a word: every match of `_pattern` holds one (after a space or a word boundary, before a
word boundary), so a line without one is left alone before its scene's pattern is built (a LaTTe run has
new names on nearly every sample: building the pattern was a fifth of `correct --each`)."""


@lru_cache(maxsize=256)
def _pattern(names: tuple[str, ...]) -> re.Pattern | None:
    alternatives = sorted({n.lower() for n in names if n.strip()}, key=len, reverse=True)
    if not alternatives:
        return None
    name = "(?:" + "|".join(re.escape(n).replace(r"\ ", r"\s+") for n in alternatives) + ")"
    return re.compile(
        rf"\b(?P<name>{name})(?:'s|\u2019s|s')?\s+{_PART}\b(?!\s+of\b)"
        rf"|\b(?:the\s+(?:(?:top|bottom|upper|lower|outer|inner|front|back|far|near|left|right)\s+)?)?{_PART}\s+of\s+"
        rf"(?P<det>the|that|this|its|your|my)\s+(?P<name2>{name})\b",
        re.IGNORECASE)


def read_object_parts(text: str, object_names: Sequence[str]) -> tuple[str, str | None]:
    """The text with "<object> <part>" / "the <part> of the <object>" read as the object, and a note (None when
    nothing was read)."""
    if _ANY_PART.search(text) is None:
        return text, None
    pattern = _pattern(tuple(object_names))
    if pattern is None:
        return text, None
    said: list[str] = []

    def one(m: re.Match) -> str:
        said.append(m.group(0))
        if m.group("name") is not None:
            return m.group("name")
        return f"{m.group('det')} {m.group('name2')}"

    fixed = pattern.sub(one, text)
    if not said:
        return text, None
    return fixed, "a part of an object is the object: " + ", ".join(repr(s) for s in said)
