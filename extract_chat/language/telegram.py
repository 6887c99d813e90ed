"""A line written as a telegram: "TOO CLOSE CUP STOP MOVE AWAY STOP".

Round 21 (val21): in telegram style "stop" is the full stop, not an order to halt; the scope reader refused all
seven such lines as a pause. Only a line that ends with "stop" and says it at least twice, each time after a word of
its own, or a line in capitals that ends with one STOP after three words or more (`_shouted_single`), is read this way: "please stop", "stop, stop!" and "go left and stop at the cup" keep their stop (and are
refused as a pause, as before).
"""

from __future__ import annotations

import re

_STOP = re.compile(r"\bstop\b[.!]?", re.IGNORECASE)


_GOVERNS_STOP = frozenset({"and", "then", "to", "please", "just", "now", "will", "must", "should", "you", "i", "we", "it",
                           "can", "could", "would", "don't", "dont", "never", "not", "said", "full", "a", "the"})


def _shouted_single(words: list[str]) -> bool:
    """One final STOP in a line in capitals, after at least three words and no mark or word that makes it an order
    ("AT LEAST 15 CM FROM JUG STOP"; not "MOVE LEFT AND STOP", not "GO LEFT, STOP")."""
    letters = [c for w in words for c in w if c.isalpha()]
    before = words[-2]
    return (len(words) >= 4 and sum(c.isupper() for c in letters) >= 0.8 * len(letters)
            and before[-1:].isalnum() and before.lower() not in _GOVERNS_STOP)


def read_telegram(text: str) -> tuple[str, str | None]:
    """(the line with each telegram "stop" read as a full stop, a note), or (text, None)."""
    words = text.strip().rstrip(".!").split()
    if len(words) < 4 or words[-1].lower() != "stop":
        return text, None
    stops = [i for i, w in enumerate(words) if w.lower().rstrip(".!,") == "stop"]
    if any(i == 0 or words[i - 1].lower().rstrip(".!,") == "stop" for i in stops):
        return text, None
    if len(stops) < 2 and not _shouted_single(words):
        return text, None
    out = _STOP.sub(".", text.strip())
    out = re.sub(r"\s+\.", ".", out)
    out = re.sub(r"\.(?=\S)", ". ", out).strip()
    return out, f"read the telegram's 'stop' as a full stop: {out!r}"
