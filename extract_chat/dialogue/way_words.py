"""Which change a person means when they name it by its way or its object: "undo the lower
one", "only the faster part", "undo the cup one".

Why one module: the undo by name (`undo_talk`) and "only the X part" of a compound
(`followups`) each had their own map from a way word to the word a change is shown with, and
the two maps had drifted ("speed" named no part at all; "undo the further one" found no change,
since a distance change's label says "closest approach", not "further"). Both now test a word
against the change's own descriptions ("keep further away from the cup", "move faster")."""

from __future__ import annotations

import re
from collections.abc import Iterable

_CANONICAL = {"lower": "down", "higher": "up", "quicker": "faster", "nearer": "closer", "farther": "further",
              "away": "further", "backward": "back", "backwards": "back"}
"""A way word -> the word the feature descriptions use for it (`templates/*.toml`)."""
_DIMENSIONS = {"speed": r"faster|slower", "pace": r"faster|slower", "height": r"up|down", "side": r"left|right",
               "sideways": r"left|right", "depth": r"forward|back", "distance": r"closer|further",
               "bite": r"scoop\s+(?:more|less)", "bites": r"scoop\s+(?:more|less)"}
"""A word that names a dimension, not one way: "only the height" keeps the move down or up."""
WAY_WORDS = frozenset(_CANONICAL) | frozenset(_DIMENSIONS) | {"down", "up", "left", "right", "forward", "back",
                                                              "faster", "slower", "closer", "further"}
"""Words that name a change by its way (any other word is looked for as it is: an object's name)."""


def _pattern(word: str) -> re.Pattern[str]:
    key = _CANONICAL.get(word, word)
    return re.compile(rf"\b(?:{_DIMENSIONS.get(key, re.escape(key))})\b")


def names_change(word: str, descriptions: Iterable[str]) -> bool:
    """Does `word` ("lower", "speed", "cup") name a change described by `descriptions` (its
    features in words and its label)? Whole words only: "up" is not in "cup"."""
    pattern = _pattern(word.lower())
    return any(pattern.search(text.lower()) for text in descriptions)
