"""An aside in brackets around a request, read as an aside: "it's too slow (I think it's the default speed) so faster
please", "keep further from the cup (the cup, not the bowl)", "(two things) slower, and further from the bowl".

Why: people put their asides in brackets, and the readers below read every word of a line as part of the request: the
aside's "speed" made "too slow ... faster" a pair of opposite ways, "(two things)" an amount with no unit, "not the
bowl)" a part that names an object with no change. An aside in brackets is dropped when it says no way of its own
(no direction word) and names no scene object the rest of the line does not name already ("the cup, not the bowl"
only says which of the named things is meant). Anything else in brackets stays, so "slower (and further from the
bowl)" is still two changes, and "(near the vase)" beside a kitchen scene is still an absent thing.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.polarity import mask_objects, named_objects, read_polarity
from extract_chat.language.unsupported import absent_objects, find_unsupported

_ASIDE = re.compile(r"\s*\(([^()]{1,80})\)\s*")
_KEPT = re.compile(r"^\s*(?:and|also|plus|then|or)\b|\d|\b(?:one|two|three|four|five|six|seven|eight|nine|ten|half|"
                   r"quarter|third|inch|inches|cm|mm|percent)\b(?!\s+things?\b)|\b(?:not|no|never|nope|kidding|jk|lol|joke|sarcasm|/s)\b(?!\s+the\b)"
                   r"|\bnot\s+the\b(?=.*,)|\?", re.IGNORECASE)
"""An aside that adds a part ("(and rotate the hand)"), says how much ("higher (3 cm)"), takes the line back or marks
it as a joke ("very fast. (not)"), or asks: never dropped. ("the cup, not the bowl" says which thing is meant: `_ONLY_WHICH`.)"""
_ONLY_WHICH = re.compile(r"^(?:\s*(?:(?:the|not|i|mean|just|only|a|an|and|or|but|that|this|one)\b|[,;:.!?-]))*\s*$",
                         re.IGNORECASE)
"""What is left of an aside that only says which named thing is meant, once its object names are taken out."""


def read_brackets(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line without its asides in brackets, a note), or (text, None) when it has none this reader drops."""
    if "(" not in text:
        return text, None
    dropped: list[str] = []

    def drop(m: re.Match[str]) -> str:
        inside = m.group(1)
        rest = text[:m.start()] + " " + text[m.end():]
        if any(e.hits for e in read_polarity(inside, names).values()) or absent_objects(mask_objects(inside, names), names) \
                or find_unsupported(inside) or _KEPT.search(inside):
            return m.group(0)  # a way, a place, a thing or an act of its own, a "not", an "and": part of the request
        inner, outer = named_objects(inside, names), named_objects(rest, names)
        if inner:
            bare = inside.lower()
            for name in sorted(names, key=len, reverse=True):
                bare = bare.replace(name.lower(), " ")
            first = min(inner, key=lambda n: inside.lower().find(n.lower()))  # the thing meant is said first
            if not outer or first not in outer or not _ONLY_WHICH.match(bare):
                return m.group(0)
        dropped.append(inside.strip())
        return " "

    out = _ASIDE.sub(drop, text)
    if not dropped:
        return text, None
    out = " ".join(out.split()).strip(" ,")
    out = re.sub(r"\s+,", ",", out)
    return out, "read the words in brackets as an aside: " + ", ".join(repr(d) for d in dropped)


_COMMA_HEDGE = re.compile(
    r"(?P<verb>\b(?:be|is|was|seems|looks|feels|sounds)|'s)\s*,\s*(?P<hedge>(?:just\s+|only\s+)?"
    r"(?:possibly|perhaps|maybe|arguably|conceivably|probably|i\s+think|i\s+guess|i\s+suppose|i'd\s+say|i\s+fear|"
    r"if\s+anything|frankly|honestly|to\s+be\s+(?:fair|honest)|dare\s+i\s+say|in\s+my\s+(?:opinion|view)))\s*,\s*(?=[a-z])",
    re.IGNORECASE)
"""A hedge set off by commas between a verb of being and what it says ("it might be, just possibly, a shade close to
the water jug"; round 22, set 22 after its measurement). The commas cut the description from its subject ("a shade
close to the water jug" alone reads as an order: it went CLOSER), so the hedge is read as in brackets: said, but no
clause of its own."""


def join_comma_hedge(text: str, names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line with a comma-hedge after a verb of being read inline, a note), or (text, None). `names` is unused:
    the matcher's early readers share one signature."""
    hedges = [" ".join(m.group("hedge").split()) for m in _COMMA_HEDGE.finditer(text)]
    if not hedges:
        return text, None
    out = _COMMA_HEDGE.sub(lambda m: f"{m.group('verb')} {m.group('hedge')} ", text)
    return " ".join(out.split()), "read the hedge between commas as an aside: " + ", ".join(map(repr, hedges))
