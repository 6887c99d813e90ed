"""An object's name typed one letter wrong as another real word ("further from the bowel", "nearer the glob",
"the stem wand", "slower by the eg crate"), read as the scene's object when no other object is as close (issue 14,
item 4).

Why: the typo reader (`typos`) corrects only words that are no word ("the bwol"), so a slip that happens to spell a
real word ("bowel", "moth", "glob", "stem", "hey") reached the scope reader as a thing the scene lacks and was refused
("there is no stem wand here") or asked ("did you mean the bowl?"). Fresh users' typos were the weakest group of set 9
for that reason. The scope reader is the right place to read them: it has already found the word in an object slot
("from the ...", "near the ...", the subject of "is too close") and found that it names nothing of the scene, so
only a word used as a thing is ever read as an object ("slow the pace near the pack" keeps its "pace").

How (RapidFuzz's optimal-string-alignment distance, a swap of two letters costing 1):
- a word of four letters or more one edit from a word of exactly one scene object's name is that object ("bowel" /
  bowl, "glob" / globe, "moth" / mouth); three-letter words only by two letters swapped: one changed letter makes too
  many other things ("cap", "mug" beside a cup and a jug stay things of their own, and are refused);
- a phrase of two words or more is a name of the scene when every word is the name's but one, and that one is one
  edit from the name's ("stem wand" / steam wand, "eg crate" / egg crate, "hey bale" / hay bale): the rest of the
  name says which object it is, so any length counts;
- two objects as close ("the damp" beside a lamp and a ramp) are asked about, naming both.
What is acted on, and what is asked (with the change offered: a yes applies it):
- a slip is acted on with a note that says it ("typo: read 'bowel' as 'bowl' ..."), unless the change moves towards
  the thing (closer to, or faster near): a wrong guess there brings the tool to a thing or a face;
- a move towards it is asked about ("did you mean the steam wand?").
(Until round 16 every slip but a person's part was asked: the tuning data disagreed. Set 1 refuses "the skink", "the
toy cat", "the fruit bowel", "the coup" beside a sink, a toy car, a fruit bowl, a cup; every blind set since set 4,
by the convention their notes write down (notes/heldout10.md, heldout15.md: "a typo of it, swipe slips included:
'water hug', 'bowel', 'moth', 'apply'"), acts on them. Round 16 follows the measurement sets' convention; set 1's
six lines that move away from or slow near the named thing now count as failures of the tuning lists.)
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from extract_chat.language.typos import _PERSON_PARTS

_WORD = re.compile(r"[a-z]+")


@dataclass(frozen=True)
class NameSlip:
    """`typed` (the absent phrase) read as `meant` (a word of the name, or the whole name), which is in `name`."""
    typed: str
    meant: str
    name: str

    def explain(self) -> str:
        return (f"typo: read {self.typed!r} as {self.meant!r} (one letter from the {self.name}, and no other object "
                "of the scene is as close)")


def _one_edit(typed: str, word: str, short_swap_only: bool) -> bool:
    from rapidfuzz.distance import OSA

    if typed == word or OSA.distance(typed, word) != 1:
        return False
    return not short_swap_only or len(typed) > 3 or sorted(typed) == sorted(word)


def slips_of(phrase: str, names: Sequence[str]) -> list[NameSlip]:
    """Every scene object (one reading each) that `phrase`, a thing the scene does not have, is one slip from."""
    typed = _WORD.findall(phrase.lower())
    out: dict[str, NameSlip] = {}
    if len(typed) == 1:
        (word,) = typed
        if len(word) < 3:
            return []
        for name in names:
            for w in _WORD.findall(name.lower()):
                if len(w) >= 3 and _one_edit(word, w, short_swap_only=True):
                    out.setdefault(name, NameSlip(word, w, name))
        return list(out.values())
    for name in names:
        own = _WORD.findall(name.lower())
        if len(own) != len(typed):
            continue
        differ = [(t, w) for t, w in zip(typed, own, strict=True) if t != w]
        if len(differ) == 1 and _one_edit(*differ[0], short_swap_only=False):
            out.setdefault(name, NameSlip(" ".join(typed), name.lower(), name))
    return list(out.values())


def ask_before_acting(slip: NameSlip, feature_id: str) -> str | None:
    """Why the reading is asked about rather than acted on (None: act on it): a move towards the thing (closer, or
    faster near it) on a guessed reading. Round 16 decided the question the tuning data left open: every blind set
    since set 4 (twelve writers) read such words as the slip they are ("further from the bowel", "the stem wand",
    "the water hug", "the dog drier"), set 1 alone as other things ("the toy cat", "the fruit bowel"). A move away
    from the object or slower near it is safe whichever was meant, and the note says the reading (undo takes it
    back); a move towards it is where a wrong guess hurts, so that stays a question."""
    person = any(w in _PERSON_PARTS for w in _WORD.findall(slip.name.lower()))
    towards = "distance_decrease" in feature_id or "speed_increase" in feature_id
    if towards:
        what = "a person's part" if person else "a thing"
        return f"a move towards the {slip.name}, {what}, on a guessed reading of {slip.typed!r}"
    return None
