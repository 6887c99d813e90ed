"""Real words that a phone's autocorrect (or a slip) put in place of a direction word, read as that word only in a
slot where the real word cannot stand (issue 14, item 4).

Why: the typo reader (`typos`) corrects only words that are no word ("hgiher"), so a slip that spells a real word
reached the policy as that word: "go a bit lover" (lower) and "more to the tight" (right) were refused, "go faster
ducking thing" (autocorrect's swear word) was read as a drop in height ("ducking") and asked. The near-miss list
(`typos.NEAR_MISS_WORDS`) keeps such words themselves everywhere else: "my lover is here", "a tight fit", "the
closet door" and "my father built it" never move, because no slot below fits them.

The slots (one compiled pattern each; RapidFuzz's optimal-string-alignment distance, never a hand-written one):
- after a small amount that takes no noun ("a bit", "a touch", "slightly"; not "a little", "much": `_SMALL`), with no owner or article
  before it ("my little lover" is a person), and before the clause's end or a word that follows a comparative
  ("please", "near", "than", "and"): only a comparative fits there, so a real word one edit from exactly one of
  the comparatives of direction, room and speed ("lover" / lower, "closet" / closer, "father" / farther, "slowed" /
  slower) is that comparative;
- a side slot ("to the ...", "over to the ..."): a real word one letter from "right" or "left" where that letter
  was typed with the key beside it on a QWERTY keyboard ("tight", "fight": t and f sit beside r) is the side; "to
  the light" (l is far from r) and "to the lift" (a place) stay;
- autocorrect's swear words ("ducking", "ducken") before a word that names the robot or a degree ("ducking thing",
  "ducking slow") are an intensifier, read as "damn"; the verb ("stop ducking under the lamp") stays.
A word of a scene object's name is never read (a "lover" or a "tower" in the scene is a thing). Each reading is
reported as a typo (`typos.Correction`) for the result's notes.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

COMPARATIVES = {"lower": "down", "higher": "up", "closer": "nearer", "nearer": "nearer", "further": "away",
                "farther": "away", "faster": "faster", "quicker": "faster", "slower": "slower"}
"""The comparatives a degree slot takes -> what they mean (two spellings of one meaning are one reading)."""

SIDES = ("right", "left")

_SMALL = (r"(?:a\s+(?:(?:little|tiny|wee)\s+)?bit|a\s+(?:tad|touch|smidge|smidgen|hair|fraction)|bit|tad|slightly|"
          r"somewhat|abit)")
"""Amounts that take a comparative and no noun ("a bit lover"): "a little", "much", "a lot" and "way" are left out,
as they take a noun too ("a little closet", "too much power", "by the way, lover")."""
_AFTER_COMPARATIVE = (r"(?=\s*(?:$|[,.!?;:)]|(?:please|pls|plz|now|thanks|thx|than|and|then|but|near|by|around|past|"
                      r"over|to|from|at|for|on|when|this|there|here|again|still|too|sorry|if|autocorrect)\b))")
_DEGREE_SLOT = re.compile(rf"(?<![A-Za-z'])(?P<pre>(?<!\bmy\s)(?<!\byour\s)(?<!\bher\s)(?<!\bhis\s)(?<!\bthe\s)"
                          rf"(?<!\bour\s)(?<!\btheir\s){_SMALL}\s+)(?P<word>[a-z]+){_AFTER_COMPARATIVE}", re.IGNORECASE)
_SIDE_SLOT = re.compile(r"(?P<pre>\b(?:to|towards?|over\s+to)\s+(?:the|your|my|its)\s+)(?P<word>[a-z]+)"
                        r"(?=\s*(?:$|[,.!?;:]|(?:a\s+(?:bit|little|tad|touch)|slightly|please|pls|plz|now|more|side|"
                        r"again|and|then|thanks)\b))", re.IGNORECASE)
_SWEAR = re.compile(r"\b(?:ducking|duckin|ducken)(?=\s+(?:thing|things|robot|arm|machine|bot|hell|slow|fast|quick|"
                    r"close|near|far|high|low|useless|stupid)\b)", re.IGNORECASE)


def _a_comparative_of_its_own(word: str) -> bool:
    """Whether `word` looks like another adjective's comparative ("fatter", "tower" from "tow"): it fits the slot
    as itself ("a bit fatter"), so it stays. "lover" and "father" have no stem that is a word."""
    from extract_chat.language.typos import is_real_word

    if word.endswith("ier"):
        return True
    if not word.endswith("er") or len(word) < 5:
        return False
    stem = word[:-2]
    return (len(stem) >= 3 and is_real_word(stem)) or (stem[-1] == stem[-2] and is_real_word(stem[:-1]))


def _one_comparative(word: str) -> str | None:
    """The comparative one edit from `word`, when all such comparatives mean one thing."""
    from rapidfuzz.distance import OSA

    if _a_comparative_of_its_own(word):
        return None

    near = [c for c in COMPARATIVES if OSA.distance(word, c) == 1]
    return near[0] if near and len({COMPARATIVES[c] for c in near}) == 1 else None


def _neighbour_key_side(word: str) -> str | None:
    """The side one letter from `word`, that letter typed with the key beside the side's own ("tight")."""
    from extract_chat.language.typos import _neighbour_keys

    for side in SIDES:
        if len(word) != len(side):
            continue
        diff = [(a, b) for a, b in zip(word, side, strict=True) if a != b]
        if len(diff) == 1 and _neighbour_keys(*diff[0]):
            return side
    return None


def read_autocorrected(text: str, object_names: Iterable[str] = ()) -> tuple[str, list[tuple[str, str]]]:
    """The text with each autocorrected real word in its slot read as the direction word, and (typed, meant) per
    reading (see the module docstring)."""
    from extract_chat.language.typos import _direction_targets, is_real_word

    named = {w for n in object_names for w in re.findall(r"[a-z]+", n.lower())}
    targets = _direction_targets()
    fixes: list[tuple[str, str]] = []

    def slot(reader):
        def one(m: re.Match) -> str:
            typed = m.group("word")
            low = typed.lower()
            if low in named or low in targets or not is_real_word(low):
                return m.group(0)  # a direction word already, a name, or a non-word (the typo reader's)
            meant = reader(low)
            if meant is None:
                return m.group(0)
            fixes.append((typed, meant))
            return m.group("pre") + meant
        return one

    text = _DEGREE_SLOT.sub(slot(_one_comparative), text)
    text = _SIDE_SLOT.sub(slot(_neighbour_key_side), text)

    def swear(m: re.Match) -> str:
        fixes.append((m.group(0), "damn"))
        return "damn"

    return _SWEAR.sub(swear, text), fixes
