"""Undo said in words that name how many changes, or which one: "undo both", "undo the last
two", "undo the left one".

Why: "can you undo both" after two moves down was refused as out of scope, and "undo the left
one" after "up 2 cm" then "left 2 cm" asked "did you mean 1) move left, 2) move right, 3) move
back?", a question about a motion the person wanted gone. The history is a stack (`history`),
so a named change is undone when it is the last one, and otherwise the reply says how many
undos reach it; nothing is taken out of the middle of the stack, since the later changes were
made on top of it."""

from __future__ import annotations

import re
from dataclasses import dataclass

from extract_chat.dialogue.plain_line import plain_line
from extract_chat.dialogue.way_words import WAY_WORDS, names_change

_COUNT_WORDS = {"one": 1, "1": 1, "both": 2, "two": 2, "2": 2, "three": 3, "3": 3, "four": 4, "4": 4, "twice": 2}
_LEAD = r"^(?:(?:ok|okay|so|please|now|then|and|hmm|actually|no|can\s+you|could\s+you|pls)\s+)*"
_UNDO_VERB = r"(?:undo|revert|take\s+back|scrap|remove|drop)"
_UNDO_COUNT = re.compile(
    _LEAD + _UNDO_VERB + r"\s+(?:"
    r"(?P<both>both)(?:\s+of\s+(?:them|those|these|the\s+changes))?"
    r"|(?:the\s+)?(?:last|previous)\s+(?P<n1>two|three|four|[234])(?:\s+(?:changes|ones|steps|moves))?"
    r"|(?:those|these|the)\s+(?P<n2>two|three|four|[234])(?:\s+(?:changes|ones|steps|moves))?"
    r"|(?P<n3>two|three|four|[234])\s+(?:changes|steps|moves|times)"
    r"|(?P<twice>twice)"
    r"|(?:them|those|these)\s+(?P<both2>both)"
    # "no, undo one", "undo just 1" (refused as out of scope)
    r"|(?:just\s+|only\s+)?(?P<one>one|1)(?:\s+(?:change|step|move|time))?"
    r")(?:\s+(?:please|pls|thanks))*[\s.!?]*$",
    re.IGNORECASE,
)
_UNDO_NAMED = re.compile(
    _LEAD + _UNDO_VERB + r"\s+(?:the|that|my)\s+(?P<what>[a-z]+(?:\s+[a-z]+)?)\s+(?:one|change|move|bit|step)"
    r"(?:\s+(?:please|pls|thanks))*[\s.!?]*$",
    re.IGNORECASE,
)
@dataclass(frozen=True)
class UndoRequest:
    count: int | None = None
    """How many changes to take back ("undo both": 2), or None for a named one."""
    named: str | None = None
    """The word naming the change ("left" of "undo the left one")."""


def read_undo(text: str) -> UndoRequest | None:
    """The undo a line asks for by count or by name, or None (plain "undo" is `followups`')."""
    line = plain_line(text, ",;")
    hit = _UNDO_COUNT.match(line)
    if hit is not None:
        word = next(g for g in (hit.group("both"), hit.group("both2"), hit.group("n1"), hit.group("n2"),
                                hit.group("n3"), hit.group("twice"), hit.group("one")) if g)
        return UndoRequest(count=_COUNT_WORDS[word])
    hit = _UNDO_NAMED.match(line)
    if hit is not None and hit.group("what") not in ("last", "previous", "other", "first"):
        return UndoRequest(named=hit.group("what"))
    return None


_KEEP_ONLY = re.compile(
    r"^(?:(?:ok|okay|so|now|then|no|sorry|actually|hmm|wait)\s+)*(?:i\s+meant\s+|i\s+want\s+|keep\s+)?"
    r"(?:only|just)\s+(?:keep\s+)?(?:the|that|my)\s+(?P<what>[a-z]+(?:\s+[a-z]+)?)\s+(?:one|change)"
    r"(?:\s+(?:please|pls|thanks|then))*[\s.!?]*$", re.IGNORECASE)


def read_keep_only(text: str) -> str | None:
    """"now only the cup one" after two changes: the word naming the one change to keep, or
    None. (After "slower near the bowl", "and slower near the cup", it did the cup's change a
    second time.) `followups._ONLY_PART` reads the same wording for one part of a compound change
    in effect; they stay two readers: this one needs "the/that/my ... one/change" (it is read
    before the follow-ups, whenever two changes are in effect, so a looser "just the cup" would
    take lines that are fresh corrections), that one is looser but only asked when the last
    change has several parts, on the follow-ups' own normalised text."""
    hit = _KEEP_ONLY.match(plain_line(text, ",;"))
    return hit.group("what") if hit is not None else None


def steps_back_to(steps_newest_first: list[list[str]], named: str) -> int | None:
    """How many undos take back the newest change that `named` names (1 = the last change),
    or None when no change in effect is named so. Each step is given by its words: its label
    and its features' descriptions (`way_words.names_change`)."""
    words = named.split()
    word = next((w for w in words if w in WAY_WORDS), words[-1])
    for k, descriptions in enumerate(steps_newest_first, start=1):
        if names_change(word, descriptions):
            return k
    return None


_MISREAD = re.compile(
    r"^(?:(?:no|nope|nah|oh|hmm+|um|sorry|wait|ugh|argh)\s+)*(?:(?:that'?s|thats|that\s+is|that\s+was|it'?s|its)\s+)?"
    r"(?:not\s+what\s+i\s+(?:meant|wanted|asked\s+for|said|asked)|wrong|the\s+wrong\s+(?:thing|change)"
    r"|you\s+(?:misunderstood|got\s+it\s+wrong|got\s+that\s+wrong)|(?:i\s+)?didn'?t\s+(?:mean|want|ask\s+for)\s+that)"
    r"(?:\s+(?:at\s+all|though|mate|sorry|please))*[\s.!?]*$", re.IGNORECASE)


def says_misread(text: str) -> bool:
    """"that's not what I meant", "no that's wrong": the last change was a misreading. (It
    was refused as out of scope, and the misread change stayed in effect.)"""
    return bool(_MISREAD.match(plain_line(text, ",;")))
