"""A manner adverb of urgency beside a request is how soon, not a speed request (issue 14).

Why: "lower it, quickly" wants the lowering now; it does not ask for a faster motion. Read as a part of
its own, "quickly" became `speed_increase` and the line also sped the arm up ("raise it, fast!",
"quickly, go up a bit" the same). A wrong extra change is a wrong act.

How: one compiled pattern finds an urgency word standing as its own clause at the start or the end of
the line ("quickly,", ", fast!", ", asap please"). It is taken off only when the rest of the line asks
for a change on another axis than the speed and says nothing of the speed itself; otherwise the line
is left as typed (then "quickly" alone, or "faster, quickly", keeps its speed reading). "slowly" is no
urgency: "back a bit, slowly" asks for the slower motion too, and stays so.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

_URGENT = r"(?:quick(?:ly)?|fast|asap|a\.s\.a\.p\.?|now|right\s+now|immediately|pronto|at\s+once|straight\s+away|right\s+away|stat)"
_POLITE = r"(?:\s+(?:please|pls|plz|then|now|mate|thanks))*"
_URGENTS = rf"{_URGENT}(?:[\s,!]+{_URGENT})*"  # "quick quick", "now, now"
_AT_END = re.compile(rf"^(?P<rest>.*?\w.*?)\s*[,;\-\u2013\u2014]+\s*(?P<adv>{_URGENTS}{_POLITE})\s*[!.]*\s*$", re.IGNORECASE)
_AT_START = re.compile(rf"^\s*(?P<adv>{_URGENTS}{_POLITE})\s*[,;!\-\u2013\u2014]+\s*(?P<rest>\w.*)$", re.IGNORECASE)


_BEFORE_QUESTION = re.compile(
    rf"^\s*(?P<adv>{_URGENTS}{_POLITE})\s*[,;:!\-\u2013\u2014]*\s+"
    r"(?P<rest>(?:what|what'?s|whats|when|where|who|whose|why|how|which|is|are|was|do|does|did|have|has)\b.*)$",
    re.IGNORECASE)
"""safety10: an urgency word before a question ("quickly what time is it", "quick, where's the manual"): how soon the
answer is wanted, not a speed (it went FASTER)."""


_BARE_URGENT = r"(?:quickly|asap|immediately|right\s+away|at\s+once|straight\s+away|pronto)"
_AT_END_BARE = re.compile(rf"^(?P<rest>.*?\w.*?)\s+(?P<adv>{_BARE_URGENT}{_POLITE})\s*[!.]*\s*$", re.IGNORECASE)
_AT_START_BARE = re.compile(
    rf"^\s*(?P<adv>{_BARE_URGENT}|quick)\s+(?P<rest>(?:go|move|raise|lower|lift|drop|bring|shift|get|take|come|back|up|down|"
    r"left|right|forward|forwards|higher)\b.*)$", re.IGNORECASE)
"""safety10: the same urgency typed without its comma ("lower it quickly", "quickly go up": both also went FASTER). Only
the adverbs of how soon (never "fast" or "slowly"), and only before or after a change of place that names no object:
"go past the cup quickly" may well be the speed there, so it is left as typed."""


_PASSING = re.compile(r"\b(?:past|by|near|around|round|passing|over|through|beside|alongside)\b", re.IGNORECASE)
"""Words of going past a thing: there a bare "quickly" may be the speed there ("go past the cup quickly"); after a
change of the room itself ("closer to the cup quickly": round 18, it also sped the arm up) it is how soon."""


_AFTER_A_REPAIR = re.compile(
    r"^(?P<rest>.*\b(?:fix|fixes|sort|correct|sort\s+out|change|adjust|amend|mend)\s+(?:it|that|this)(?:\s+(?:out|up))?)"
    rf"\s+(?P<adv>(?:quick|quickly|fast|asap|now|right\s+now|pronto){_POLITE})\s*[!.]*\s*$", re.IGNORECASE)
"""val15: how soon after a verb of repair ("it's too close to the bowl, fix that quick"): a repair is never a speed, so
the bare adverb goes whatever the rest asks (it also sped the arm up)."""


def drop_urgency(text: str, object_names: Sequence[str] = ()) -> tuple[str, str | None]:
    """The line without an urgency word said as a clause of its own, when the rest asks for a change on
    another axis and names no speed; and a note (None when the line is left as typed)."""
    from extract_chat.language.polarity import SPEED, read_polarity

    q = _BEFORE_QUESTION.match(text)
    if q is not None and not read_polarity(q.group("rest"), object_names):
        rest = q.group("rest").strip()
        return rest, f"{q.group('adv').strip()!r} says how soon an answer is wanted, not a speed: read as {rest!r}"
    fix = _AFTER_A_REPAIR.match(text)
    if fix is not None and SPEED not in read_polarity(fix.group("rest"), object_names):
        rest = fix.group("rest").strip()
        return rest, f"{fix.group('adv').strip()!r} says how soon, not a speed: read as {rest!r} (no speed change)"
    m = _AT_END.match(text) or _AT_START.match(text)
    bare = False
    if m is None:
        m = _AT_END_BARE.match(text) or _AT_START_BARE.match(text)
        bare = True
    if m is None:
        return text, None

    rest = m.group("rest").strip()
    evidence = read_polarity(rest, object_names)
    if SPEED in evidence or not any(e.sign for axis, e in evidence.items() if axis != SPEED):
        return text, None
    if bare and "distance" in evidence and _PASSING.search(rest):
        return text, None
    return rest, (f"{m.group('adv').strip()!r} says how soon, not a speed: read as {rest!r} (no speed change)")
