"""Which way a correction points, read from its words: a small lexicon per opposite pair.

Why: sentence embeddings barely see direction. cos("Stay further away from X", "Stay
closer to X") is 0.97 with our model, and the paper's own failures ("Go to the upper
part" -> down, "Move to the cake" -> further) are of this kind; negations and complaints
("don't go any higher", "too close to the cup") are worse, because the embedding sees
"higher" and "close". The embedding is good at telling *which pair* (vertical, lateral,
depth, object distance, speed) and *which object*; these words are good at telling
*which side*. The matcher combines the two (see `Matcher._decide`).

How: every pattern names an axis and a side (+1: up, right, forward, further, faster).
Longer patterns claim their words first, so "speed up" is speed, not vertical, and
"back off" is distance, not depth; "closer to the table" is vertical (the table is the
support surface, not an object). A hit is flipped by a negation or a complaint before
it in the same clause ("not", "don't", "stop", "never", "no", "less", "too"): "too
high" means go lower. Distance words count only in a clause that names a scene object,
and weak words ("to", "at") only when nothing stronger speaks for that axis. An axis
whose hits disagree is *contradictory* (sign 0): the matcher asks rather than guess.

Axes are tied to templates by their deformation and parameters, not by id, so any pack
built on the same deformations (e.g. feeding's speed) gets the same reading.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

VERTICAL, LATERAL, DEPTH, DISTANCE, SPEED = "vertical", "lateral", "depth", "distance", "speed"
BITE = "bite"
"""Feeding's bite size: only read where the pack has bite features, so a generic "more"
never moves a manipulation path."""

_SURFACE = r"(?:the\s+)?(?:table(?:\s*top)?|surface|floor|ground)"

# (pattern, axis or None for "claims the words, means nothing", side, weak)
_LEXICON: list[tuple[str, str | None, int, bool]] = [
    # phrases that would otherwise be misread
    (r"speed(?:s|ing)?\s+(?:it\s+)?up|hurry\s+up|pick\s+up\s+the\s+pace|step\s+on\s+it", SPEED, +1, False),
    (r"slow(?:s|ing)?\s+(?:it\s+)?down|calm\s+down|ease\s+off(?:\s+the\s+speed)?|take\s+(?:it\s+slow|your\s+time)", SPEED, -1, False),
    (r"back(?:ing)?\s+(?:off|away)", DISTANCE, +1, False),
    (r"back(?:ing)?\s+up", DEPTH, -1, False),
    (r"right\s+(?:up\s+to|next\s+to|by|now|away|there|here|above|over)|all\s+right|that's\s+right", None, 0, False),
    (r"(?:keep|stay|go)\s+(?:it\s+)?(?:nice\s+and\s+)?(?:off|clear)|steer\s+clear|give\s+\w+(?:\s+\w+)?\s+(?:more\s+|some\s+|plenty\s+of\s+|a\s+(?:wide\s+|wider\s+)?)?(?:room|space|berth)", DISTANCE, +1, False),
    # the support surface means vertical
    (rf"(?:(?:further|farther)\s+(?:away\s+)?from|away\s+from|above|over|off)\s+{_SURFACE}", VERTICAL, +1, False),
    (rf"(?:(?:closer|close|near|nearer)(?:\s+to)?|towards?|hug(?:s|ging)?|along|onto|on|down\s+to|to)\s+{_SURFACE}", VERTICAL, -1, False),
    # distance, as phrases
    (r"(?:more|bigger|larger|greater|wider|increase(?:d)?(?:\s+the)?|keep\s+(?:your|a|some|the))\s+(?:distance|room|space|gap|clearance|berth)", DISTANCE, +1, False),
    (r"(?:less|smaller|shorter|decrease(?:d)?(?:\s+the)?|reduce(?:d)?(?:\s+the)?)\s+(?:distance|room|space|gap|clearance)", DISTANCE, -1, False),
    (r"next\s+to|up\s+to|get\s+to|come\s+to|go\s+by", DISTANCE, -1, False),
    # height, speed, as phrases
    (r"(?:more|increase(?:\s+the)?|greater)\s+(?:height|altitude|elevation)", VERTICAL, +1, False),
    (r"(?:less|reduce(?:\s+the)?|decrease(?:\s+the)?|lower\s+the)\s+(?:height|altitude|elevation)", VERTICAL, -1, False),
    (r"(?:more|increase(?:\s+the)?)\s+(?:speed|pace|velocity)", SPEED, +1, False),
    (r"(?:less|reduce(?:\s+the)?|decrease(?:\s+the)?|lower\s+the)\s+(?:speed|pace|velocity)", SPEED, -1, False),
    # single words
    (r"up(?:wards?)?|higher|high|raise[sd]?|raising|rise[sn]?|rising|rose|lift(?:s|ed|ing)?|top|upper|elevate[sd]?|elevating|ascend(?:s|ing)?|taller", VERTICAL, +1, False),
    (r"down(?:wards?)?|lower(?:s|ed|ing)?|low|bottom|descend(?:s|ing)?|drop(?:s|ped|ping)?|dip(?:s|ped|ping)?|sink(?:s|ing)?", VERTICAL, -1, False),
    (r"right(?:wards?)?|starboard", LATERAL, +1, False),
    (r"left(?:wards?)?|port", LATERAL, -1, False),
    (r"forwards?|front|ahead|advance[sd]?|onwards?", DEPTH, +1, False),
    (r"back(?:wards?)?|behind|rear|retreat(?:s|ing)?", DEPTH, -1, False),
    (r"further|farther|away|avoid(?:s|ed|ing)?|clear|distant|far|apart|wide(?:r|ly)?|around", DISTANCE, +1, False),
    (r"closer|close(?:ly)?|near(?:er|by|ly)?|towards?|approach(?:es|ed|ing)?|hug(?:s|ging)?|beside|touch(?:es|ing)?|brush(?:es|ing)?|reach(?:es|ing)?|tight(?:er|ly)?", DISTANCE, -1, False),
    (r"to|at|by|past", DISTANCE, -1, True),
    (r"faster|fast|quick(?:er|ly)?|hurry|hurried|rush(?:ed|ing)?|rapid(?:ly)?|swift(?:ly)?|speedier|quicken|accelerate", SPEED, +1, False),
    (r"slower|slow(?:ly|ing)?|gentl[ey]|gentler|careful(?:ly)?|sluggish(?:ly)?|dawdl\w*|leisurely|decelerate|crawl(?:ing)?", SPEED, -1, False),
    (r"bigger|larger|deeper|heap(?:ing|ed)?|fuller|generous|(?:more|much)\s+(?:food|of\s+it)", BITE, +1, False),
    (r"smaller|shallower|fewer|lighter|tin(?:y|ier)|skimp\w*|less\s+(?:food|of\s+it)", BITE, -1, False),
]
_COMPILED = [(re.compile(rf"\b(?:{p})\b"), axis, side, weak) for p, axis, side, weak in _LEXICON]

_NEGATOR = re.compile(
    r"\b(?:not|no|never|nor|without|stop(?:s|ped)?|quit|less|too|don'?t|doesn'?t|didn'?t|isn'?t|aren'?t|"
    r"wasn'?t|won'?t|shouldn'?t|mustn'?t|can'?t|cannot)\b|n't\b"
)
_CLAUSE_BREAK = re.compile(r"[,;.!?]|\b(?:but|and|then|instead|rather|also|plus)\b")
NEGATION_WINDOW_WORDS = 6
"""A negation flips direction words up to this many words after it (same clause)."""


@dataclass(frozen=True)
class Hit:
    axis: str
    side: int
    """+1 or -1 after any flip."""
    words: str
    flipped: bool
    weak: bool
    clause: int


@dataclass(frozen=True)
class Evidence:
    axis: str
    sign: int
    """+1, -1, or 0 when the words disagree."""
    hits: tuple[Hit, ...]

    def explain(self) -> str:
        parts = [f"'{h.words}'" + (" (negated)" if h.flipped else "") for h in self.hits]
        return ", ".join(parts)


def _normalise(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


def _clause_of(text: str) -> list[int]:
    """The clause index of every character."""
    out = [0] * (len(text) + 1)
    clause, last = 0, 0
    for m in _CLAUSE_BREAK.finditer(text):
        for i in range(last, m.start()):
            out[i] = clause
        clause += 1
        last = m.start()
    for i in range(last, len(text) + 1):
        out[i] = clause
    return out


def mentions_object(text: str, name: str) -> bool:
    """Whether the text names the object (any word of its name but articles, any case)."""
    text = _normalise(text)
    words = [w for w in re.findall(r"[a-z0-9']+", name.lower()) if w not in ("the", "a", "an")]
    return bool(words) and any(re.search(rf"\b{re.escape(w)}s?\b", text) for w in words)


def named_objects(text: str, names: Iterable[str]) -> list[str]:
    """The objects a text names, strictly enough to tell "several objects" apart.

    A name counts when it appears whole ("tobacco shop"), or by its last word (the head
    noun: "the jug" for "water jug") when that word is not inside a name that appears
    whole: "further from the tobacco shop" does not also name the "shoe shop"."""
    text = _normalise(text)
    names = list(dict.fromkeys(names))
    spans: list[tuple[int, int]] = []
    whole: list[str] = []
    for name in names:
        words = [w for w in re.findall(r"[a-z0-9']+", name.lower()) if w not in ("the", "a", "an")]
        if not words:
            continue
        m = re.search(r"\b" + r"[\s-]+".join(re.escape(w) for w in words) + r"s?\b", text)
        if m:
            whole.append(name)
            spans.append(m.span())
    out = list(whole)
    for name in names:
        if name in whole:
            continue
        words = [w for w in re.findall(r"[a-z0-9']+", name.lower()) if w not in ("the", "a", "an")]
        if not words:
            continue
        for m in re.finditer(rf"\b{re.escape(words[-1])}s?\b", text):
            if not any(a <= m.start() < b for a, b in spans):
                out.append(name)
                break
    return out


def _mentions_object(clause_text: str, object_names: Iterable[str]) -> bool:
    return any(mentions_object(clause_text, name) for name in object_names)


def find_hits(text: str, object_names: Iterable[str] = ()) -> list[Hit]:
    """Direction words in reading order, flipped where negated, distance only near objects."""
    text = _normalise(text)
    taken = [False] * len(text)
    clause = _clause_of(text)
    raw: list[tuple[int, int, str | None, int, bool]] = []
    for pattern, axis, side, weak in _COMPILED:
        for m in pattern.finditer(text):
            if any(taken[m.start():m.end()]):
                continue
            for i in range(m.start(), m.end()):
                taken[i] = True
            raw.append((m.start(), m.end(), axis, side, weak))
    raw.sort()
    negations = [(m.start(), m.end()) for m in _NEGATOR.finditer(text) if not any(taken[m.start():m.end()])]
    names = tuple(object_names)
    clause_texts: dict[int, str] = {}
    for i, c in enumerate(clause[: len(text)]):
        clause_texts[c] = clause_texts.get(c, "") + text[i]
    hits: list[Hit] = []
    for start, end, axis, side, weak in raw:
        if axis is None:
            continue
        c = clause[start]
        if axis == DISTANCE and not _mentions_object(clause_texts.get(c, ""), names):
            continue
        flipped = False
        for n_start, n_end in negations:
            if n_end <= start and clause[n_start] == c:
                between = len(text[n_end:start].split())
                if between <= NEGATION_WINDOW_WORDS:
                    flipped = True
        hits.append(Hit(axis, -side if flipped else side, text[start:end], flipped, weak, c))
    return hits


def read_polarity(text: str, object_names: Iterable[str] = ()) -> dict[str, Evidence]:
    """Per axis: which side the words point to (0: they disagree). Silent axes are absent."""
    by_axis: dict[str, list[Hit]] = {}
    for hit in find_hits(text, object_names):
        by_axis.setdefault(hit.axis, []).append(hit)
    out: dict[str, Evidence] = {}
    for axis, hits in by_axis.items():
        strong = [h for h in hits if not h.weak]
        used = strong or hits
        sides = {h.side for h in used}
        out[axis] = Evidence(axis, sides.pop() if len(sides) == 1 else 0, tuple(used))
    return out


_CARTESIAN = {"up": (VERTICAL, +1), "down": (VERTICAL, -1), "right": (LATERAL, +1),
              "left": (LATERAL, -1), "forward": (DEPTH, +1), "back": (DEPTH, -1)}


def template_side(deformation: str, params: Mapping[str, object]) -> tuple[str, int] | None:
    """The (axis, side) a template moves along, from its deformation; None: no lexicon."""
    if deformation == "cartesian":
        return _CARTESIAN.get(str(params.get("direction")))
    sign = params.get("sign")
    if not isinstance(sign, int | float) or sign == 0:
        return None
    side = 1 if sign > 0 else -1
    if deformation == "object_distance":
        return (DISTANCE, side)
    if deformation == "speed":
        return (SPEED, side)
    if deformation == "bite_size":
        return (BITE, side)
    return None
