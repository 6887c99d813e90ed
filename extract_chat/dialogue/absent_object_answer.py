""""the cup then" right after "further from the glass" was refused because the scene has no
glass: the refused line again, with the object the person names now.

Why: the refusal lists the objects the scene has, so the natural next line names one of them
("the cup then", "ok the cup", "i meant the jug"); it was read alone, as a line with no way,
and asked "closer to, further from or slower near the cup?". Only right after such a refusal,
only a line that is an object name with filler words, and only the one absent word is swapped,
so the way the person asked for is kept as they said it."""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.unsupported import ABSENT

_ABSENT_NOTE = re.compile(rf"^{re.escape(ABSENT)}: '(?P<word>[^']+)'$")
_FILLER = (r"(?:ok|okay|oh|so|then|well|right|sorry|no|nope|actually|fine|alright|please|pls|instead|i\s+meant|i\s+mean|"
           r"meant|try|use|what\s+about|how\s+about|do|it|that|with|for)")


def absent_word(turn: dict) -> str | None:
    """The absent object a refused turn named ("glass"), or None when it was refused for
    another reason (or not refused)."""
    if turn.get("decision") != "refused":
        return None
    found = [m.group("word") for n in turn.get("notes") or () if (m := _ABSENT_NOTE.match(str(n)))]
    return found[0] if len(found) == 1 else None


def named_instead(text: str, names: Sequence[str]) -> str | None:
    """The one scene object a line names with nothing else but filler words ("the cup
    then", "ok, the water jug"), or None."""
    line = " ".join(re.sub(r"[,.!?;:]", " ", text.lower()).split())
    for name in sorted(names, key=len, reverse=True):
        pattern = rf"^(?:{_FILLER}\s+)*(?:the\s+|that\s+|my\s+)?{re.escape(name.lower())}(?:\s+{_FILLER})*$"
        if re.match(pattern, line):
            return name
    return None


def with_object(utterance: str, absent: str, name: str) -> str | None:
    """The refused line with the absent word replaced by `name`, or None when the word is
    not in it as a whole word."""
    swapped, count = re.subn(rf"\b{re.escape(absent)}\b", name, utterance, count=1, flags=re.IGNORECASE)
    return swapped if count else None
