"""A line corrected by its own speaker ("more to the left no wait sorry i mean right"), read as what was
meant: the last said wins (issue 14).

Why: people type as they speak and mend a slip in the same line. Read whole, the mended line held both
ways ("left" and "right": asked as opposites) or a word of another category ("no wait" was refused as a
pause along the way). The repair markers are a closed class ("no wait", "sorry, i mean", "or rather",
"scratch that", "make that", "i meant"); what follows them replaces what they mend:
- a way alone on the axis the first part changed ("..., no wait, down", "..., sorry i mean slower"):
  that way in place of the first one, its other words kept ("a bit faster, i mean slower" is "a bit
  slower");
- a scene object alone ("closer to the cup, no sorry, the bowl"): that object in place of the first;
- a whole change ("further from the apple, scratch that, closer to it"): that change alone, when the
  first part changed one thing only.
Anything else (a repair with no way and no object, a way negated on either side, a first part of two
changes mended by a whole new one) is left as typed, so the line asks or is refused as before: a repair
the reader cannot place is never guessed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.polarity import LOCATIVE, named_objects, read_polarity

_WAYS = "up|down|left|right|forwards?|backwards?|closer|nearer|further|farther|higher|lower|faster|slower|quicker"
_WAY_WORD = rf"(?:{_WAYS})\b"
"""A way said alone: what a bare "no" or "actually" must be followed by to mend the line."""
_ORDER_WORD = rf"(?:move|go|bring|take|get|put|shift|more|less|{_WAYS})\b"
"""An order or a way: what a bare "i mean" after a comma must be followed by."""
_REPAIR = re.compile(
    r"(?:\s*[,;.!\u2014]+\s*|\s+-+\s+|\s+)(?:(?:oh|er|erm|uh|um|hmm|ah)\s*,?\s+)?"
    r"(?:no+,?\s+wait|wait,?\s+no+|wait,?\s+(?:sorry|actually)|no+,?\s+sorry|sorry,?\s+no+|"
    r"(?:no+,?\s+|wait,?\s+)?sorry,?\s+i\s+mean(?:t)?|no+,?\s+i\s+mean(?:t)?|i\s+meant|or\s+rather|scratch\s+that|"
    r"make\s+that|correction|no+,?\s+actually|actually,?\s+no+|oops|whoops|my\s+bad|sorry|"
    # round 21 (set 21, after its measurement): "lower... on second thought, higher" asked
    r"on\s+second\s+thoughts?|on\s+reflection|second\s+thoughts|"
    # round 22 (val22): a question answered "no" by its asker, before what is meant ("slow down? no, hurry up past
    # the belisha beacon" slowed everything down as well)
    r"(?:(?<=\?)|(?<=\?\s))(?:no+|nope|nah)(?=\s*[,.!;:]\s*\S)|"
    # round 14: a bare "i mean" after a comma, before an order ("fast forward a bit, i mean move it forward")
    # (round 23, val23: or with a comma after it, "slower, i mean, faster" asked)
    rf"(?<=[,;])\s*i\s+mean(?=\s*,?\s+{_ORDER_WORD})|"
    # round 17 (val17): a bare "no" or "actually" between commas, before a way ("left, no, right", "go up, um,
    # actually down"); not before a limit ("slow down, no faster than a walk" keeps "no faster than")
    rf"(?:(?<=[,;.])|(?<=[,;.]\s))(?:no+|nay|actually)(?=\s*,?\s*(?:a\s+(?:bit|little|touch)\s+|(?:to|towards)\s+the\s+)?{_WAY_WORD}(?!\s+than\b)))\b"
    r"(?:\s*,?\s*(?:i\s+mean(?:t)?|sorry|actually|no+|wait)\b)*\s*[,:;.!\u2014-]*\s*",
    re.IGNORECASE)
"""A marker of a repair between what was said and what replaces it."""
_CUE = re.compile(r"\b(?:wait|sorry|mean|meant|rather|scratch|make\s+that|correction|actually|oops|whoops|bad|no+|nope|nah|nay|second|"
                  r"reflection)\b",
                  re.IGNORECASE)
_RIGHT_FIRST = re.compile(r"right\s*[,;]")
"""A mended line that opens with "right,": read alone it could be "OK, ..."; here it is the way that mends one."""
_AMOUNT = re.compile(r"\d|\b(?:one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|fifteen|twenty|half|"
                     r"an?\s+(?:inch|cm|mm|centimet(?:re|er)|millimet(?:re|er)))\b", re.IGNORECASE)
"""A repair that says its amount restates the change (`_mend`)."""
_SHORT_WORDS = 5
"""A repair of at most this many words that says a way of the same axis mends that way only."""


_GIVEN_UP = re.compile(r"(?:\bi\s+(?:just\s+)?(?:don'?t|do\s+not)\s+know|\bdunno|\bnot\s+sure|\bno\s+idea|\bi\s+give\s+up|"
                       r"\bwhatever|\bi\s+can'?t\s+decide)\W*$")
"""A speaker who gives up after mending the line: nothing said last is meant, so no repair is read."""


def read_self_repair(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line as meant, a note) or (text, None) when it holds no repair this reader can place."""
    if not _CUE.search(text):
        return text, None  # the cheap test first: most lines mend nothing
    low = " ".join(text.lower().replace("\u2019", "'").split())
    found = list(_REPAIR.finditer(low))
    if not found or _GIVEN_UP.search(low):
        return text, None  # round 21 (set 21): "higher, no lower, no higher... oh I don't know" went UP: no last word
    m = found[-1]
    first, repair = low[:m.start()].strip(" ,;.!?-"), low[m.end():].strip(" ,;.!-")
    if not first or not repair:
        return text, None
    said = f"{m.group(0).strip(' ,;.!-')!r} mends the line: the last said wins"
    if len(found) > 1:
        # round 17 (val17): "lfet, no rigth, I mean rihgt": the first part mends itself before the last repair
        first = read_self_repair(first, names)[0]
    mended = _mend(first, repair, names)
    if mended is None:
        return text, None
    if _RIGHT_FIRST.match(mended):
        mended = "go " + mended  # "left, no, right, and ...": the "right" that mends a way is a way, not "OK"
    return mended, f"{said} (read as {mended!r})"


def _mend(first: str, repair: str, names: Sequence[str]) -> str | None:
    before = {a: e for a, e in read_polarity(first, names).items() if e.sign}
    after = read_polarity(repair, names)
    signed = {a: e for a, e in after.items() if e.sign}
    if any(h.flipped for e in (*before.values(), *after.values()) for h in e.hits):
        return None  # "not so far left, no wait, right": which way the repair turns is not clear
    first_objects, repair_objects = named_objects(first, names), named_objects(repair, names)
    if len(signed) == 1 and len(repair.split()) <= _SHORT_WORDS and not repair_objects:
        axis, way = next(iter(signed.items()))
        old = before.get(axis)
        if old is None:
            return repair if len(before) == 1 else None  # "left, no wait, higher": the other change instead
        if len(before) == 1 and _AMOUNT.search(repair):
            # round 19 (val19): the way with its amount said again ("left 2 cm, sorry, left 3 cm"; "left 2 cm, sorry,
            # right 3 cm" was "right 2 cm", the amount mended lost): the whole change restated, the last said wins
            return repair
        if old.sign == way.sign:
            # "right, i mean right": the same way said again, the line kept; "left, no wait, more left": no way
            # mended, unclear what changes
            return first if repair == way.hits[-1].words == old.hits[-1].words else None
        hit, new = old.hits[-1], way.hits[-1]
        if hit.start < 0 or new.start < 0 or first[hit.start:hit.start + len(hit.words)] != hit.words:
            return None
        return first[:hit.start] + new.words + first[hit.start + len(hit.words):]
    only_where = all(h.words in LOCATIVE for e in after.values() for h in e.hits)
    if only_where and len(repair_objects) == 1 and len(first_objects) == 1 and repair_objects != first_objects \
            and len(repair.split()) <= len(repair_objects[0].split()) + 3:
        # "faster near the cup, sorry, near the bowl": the place mended, the change kept (read alone, "near the
        # bowl" was a distance: closer to the bowl)
        old_name, new_name = first_objects[0].lower(), repair_objects[0]
        at = first.rfind(old_name)
        if at < 0 or (at and first[at - 1].isalnum()) or first[at + len(old_name):at + len(old_name) + 1].isalnum():
            return None  # the name said by its head only ("the jug" for "water jug"): not placed, so not mended
        return first[:at] + new_name + first[at + len(old_name):]
    if signed and len(before) <= 1:
        return repair  # a whole change in place of one change
    return None

