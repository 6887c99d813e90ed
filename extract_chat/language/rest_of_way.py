""""Everywhere else" after a speed near a thing: the rest of the way is the whole motion (scope11).

Why: the features change the speed of the whole motion and, separately, the speed near an
object; a line that asks one speed near a thing and the other speed overall is two features
("slower by the apple but quicker overall" applies both, the local one winning near the
apple). People say the second part as "everywhere else", "elsewhere" or "for the rest of the
way", and the scope check refused those as "everywhere except near an object", a change it
cannot make ("slower near the tulip crate, quicker everywhere else" was refused).

The rest of the way means the whole motion only when the exception is itself a change said:
one part of the line names a scene object with a speed one way, and the part with "everywhere
else" asks the other way and names no object, joined by "but" or a comma (with "and" the convention
of `unsupported`'s "except" holds: a second thought, refused). Then its words are read as "overall". Alone
("faster everywhere else", "slower everywhere but around the bowl"), with the same way twice,
or with a height or a distance near the thing ("higher near the cup, lower elsewhere": no
height near an object), nothing is rewritten and the line is refused as before.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.compound import split_clauses
from extract_chat.language.polarity import SPEED, named_objects, read_polarity

_REST = re.compile(
    r"\b(?:everywhere\s+else|elsewhere|(?:for|on|along|over|in)\s+the\s+rest(?:\s+of\s+(?:the\s+)?(?:way|path|route|run|"
    r"motion|movement|trip|time))?|the\s+rest\s+of\s+(?:the\s+)?(?:way|path|route|run|motion|movement|trip))\b", re.I)


def _speed_sign(part: str, names: Sequence[str]) -> int:
    evidence = read_polarity(part, names)
    speed = evidence.get(SPEED)
    others = [a for a, e in evidence.items() if e.sign and a != SPEED]
    return 0 if speed is None or others else speed.sign


def read_rest_of_way(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(`text` with "everywhere else" read as "overall", a note) when a speed near a scene
    object is said beside the other speed for the rest of the way; (`text`, None) otherwise."""
    rest = list(_REST.finditer(text))
    if len(rest) != 1 or re.search(r"\band\b", text[:rest[0].start()], re.I):
        # "gentle round the jug, and faster elsewhere": said with "and" it is a second thought about the
        # rest of the way, refused as before (`unsupported`, "except"); with "but" or a comma, two changes
        return text, None
    parts = split_clauses(text)
    if len(parts) < 2:
        return text, None
    with_rest = [p for p in parts if _REST.search(p)]
    if len(with_rest) != 1 or named_objects(with_rest[0], names):
        return text, None
    way = _speed_sign(with_rest[0], names)
    if not way:
        return text, None
    others = [p for p in parts if p is not with_rest[0]]
    local = [p for p in others if named_objects(p, names) and _speed_sign(p, names) == -way]
    if not local or any(_speed_sign(p, names) == way for p in others):
        return text, None
    m = rest[0]
    said = m.group(0)
    return (f"{text[:m.start()]}overall{text[m.end():]}",
            f"read {said!r} as 'overall': the speed near the {named_objects(local[0], names)[0]} is said beside it")
