"""A countdown before a request ("three, two, one, and up a bit"), read as no amount.

Why: round 23's validation set had people counting down to a change ("ten, nine... oh skip it, just make it faster",
"five... four... slower near the apple, go"). The amount reader took each number for an amount with no unit and the
line asked "how much?" of a count that measures nothing. A countdown is two or more whole numbers, each one less
than the one before, each followed by a comma, a dash or an ellipsis (a pause), with an optional "and" or "go"
after; it is left out, and said so. One number alone ("three, and up a bit") or numbers that do not count down by
one ("3, 5 cm higher") stay, so an amount is never lost.
"""

from __future__ import annotations

import re

from extract_chat.language.intensity import _UNITS_WORDS

_COUNTED_WORDS = _UNITS_WORDS[:11]
"""The number words a countdown is said in, "zero" to "ten" (the amount reader's own list)."""
_COUNT = r"(?:\d{1,2}|" + "|".join(_COUNTED_WORDS) + r")"
_PAUSE = r"\s*(?:,|\.{2,}|\u2026|-+|\u2013|\u2014)\s*"
_COUNTDOWN = re.compile(rf"(?<![\w.])(?P<run>(?:{_COUNT}{_PAUSE}){{2,}})(?:(?:and|go|liftoff|lift-off|blast\s+off)\b{_PAUSE}?\s*)?",
                        re.IGNORECASE)


def _value(word: str) -> int:
    return int(word) if word.isdigit() else _COUNTED_WORDS.index(word.lower())


def _counts_down(run: str) -> bool:
    """Whether the numbers of `run` go down by one each time ("three, two, one"; "10... 9..."): a count, no amount."""
    values = [_value(w) for w in re.findall(_COUNT, run, re.IGNORECASE)]
    return len(values) >= 2 and all(a - b == 1 for a, b in zip(values, values[1:], strict=False))


def drop_countdown(text: str, names=()) -> tuple[str, str | None]:
    """(the line without its countdown, a note), or (text, None) when it has none. `names` is unused: the matcher's
    early readers share one signature."""
    found: list[str] = []

    def drop(m: re.Match) -> str:
        if not _counts_down(m.group("run")):
            return m.group(0)
        found.append(" ".join(m.group(0).split()).strip(" ,"))
        return " "

    out = _COUNTDOWN.sub(drop, text)
    if not found:
        return text, None
    out = " ".join(out.split()).strip(" ,")
    if not out:
        return text, None
    return out, "left out the countdown " + ", ".join(map(repr, found)) + ": a count, no amount"
