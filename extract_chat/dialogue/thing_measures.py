"""A length said by the size of a thing ("a hand's width", "a couple of fingers"): ask, then use the answer.

Why: issue 15's units are mm, cm, m and inches. "Up a hand's width" has no agreed size (a
child's hand, a robot's), so the assistant asks "How much is 'a hand's width'?" instead of
guessing. Until now the answer ("4 cm") was read as a new line and refused as out of scope,
so the amount was lost after the question that asked for it. This keeps the question open
as a `UnitQuestion` whose `count_for` is the thing's words: the answer replaces them and the
completed line ("move it up 4 cm") is matched as if said whole.
"""

from __future__ import annotations

from extract_chat.language.intensity import THING_MEASURE_NOTE, find_quantities


def thing_measure_words(text: str, object_names) -> str | None:
    """The words of the line's one length said by a thing's size, when that is its only
    amount and the words stand in the line as said; else None."""
    found = find_quantities(text, list(object_names))
    if len(found) != 1 or found[0].kind != "unclear" or not found[0].note.startswith(THING_MEASURE_NOTE):
        return None
    words = found[0].words
    if words in text:
        return words
    low = text.lower().find(words.lower())
    return text[low:low + len(words)] if low >= 0 else None
