"""Intensity words and explicit amounts: how much, separate from which feature.

LaTTe's grammar uses w = 0.7 for "a bit"/"a little", 1.5 for "much"/"a lot"/"very" and
1.0 otherwise; we add "slightly", "way", "a tiny bit", ... An explicit amount sets the
magnitude instead. Amounts come in five kinds, and every number in a correction must be
one of them, so none is silently lost (`Modifiers.count`, `Modifiers.unknown`):

- a length with a unit ("5 cm lower", "two inches back", "half an inch"), in metres;
- a bare number ("up 0.2"): scene units on LaTTe files, whose units are normalised; on
  metric scenes the matcher asks for the unit;
- a speed factor, new speed / old speed ("half the speed" 0.5, "twice as fast" 2,
  "three times slower" 1/3, "slow down by half" 0.5, "20% faster" 1.2);
- a minimum distance ("at least 20 cm from the vase", "keep 15 cm away from X", "never
  closer than 10 cm to X"): a target for the closest approach, not a change ("move 4 cm
  away from X", without keep/stay/at least, is a change);
- a number with a unit we cannot use ("90 degrees", "2 kg", "3 seconds"): asked about.

A factor and a minimum distance also say which way ("half as fast" is slower even though
it says "fast"; "at least ... from" is further even though "at" reads as closer), so they
come with `implied` direction evidence and a `residual` text without their words, which
is what the direction lexicon should read.

Two intensity words need care because they also carry meaning: "far" is an intensity
only before a comparative or a direction ("far higher", "far away"); in "too far from the
cup" it is the correction itself and must reach the embedding. "much" after "so"/"too"
is a complaint ("stop rising so much"), not a request for a big change. A small word wins
over a large one that merely strengthens it ("very slightly" is small).

`strip_modifiers` removes these words before the utterance is embedded: template
phrases carry no intensities or numbers, and "drive a lot closer to X" embeds nearer
"closer to X" without them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from extract_chat.language.polarity import DISTANCE, SPEED

W_SMALL, W_PLAIN, W_LARGE = 0.7, 1.0, 1.5

_SMALL = (r"(?:just\s+)?a\s+(?:little\s+|tiny\s+|wee\s+)?bit|a\s+little|slightly|a\s+tad|somewhat|a\s+touch|"
          r"marginally|a\s+smidge|a\s+hair|barely")
_LARGE = (r"a\s+lot|(?<!so\s)(?<!too\s)much|very|way|far(?=\s+(?:more|less|too|away|\w+er)\b)|lots|really|"
          r"significantly|a\s+great\s+deal|considerably|heaps|loads|tons|hugely|substantially")
_SMALL_RE = re.compile(rf"\b(?:{_SMALL})\b", re.IGNORECASE)
_LARGE_RE = re.compile(rf"\b(?:{_LARGE})\b", re.IGNORECASE)

_NUMBER_WORDS = {
    "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
    "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20, "thirty": 30,
    "forty": 40, "fifty": 50, "half a": 0.5, "half an": 0.5, "a": 1, "an": 1,
}
_BARE_WORDS = {k: v for k, v in _NUMBER_WORDS.items() if k not in ("a", "an", "one", "half a", "half an")}
"""Number words that count as a number on their own ("go up two"); "a", "one" do not."""
_UNITS_M = {
    "mm": 0.001, "millimeter": 0.001, "millimetre": 0.001, "millimeters": 0.001, "millimetres": 0.001,
    "cm": 0.01, "centimeter": 0.01, "centimetre": 0.01, "centimeters": 0.01, "centimetres": 0.01,
    "m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0,
    "inch": 0.0254, "inches": 0.0254, '"': 0.0254,
}
_OTHER_UNITS = (r"degrees?|deg|°|radians?|rad|kg|kilos?|kilograms?|grams?|g|lbs?|pounds?|seconds?|secs?|s|"
                r"minutes?|mins?|ms|milliseconds?|hz|newtons?|n|steps?|points?|waypoints?|units?")
_DIGITS = r"\d+(?:\.\d+)?|\.\d+"
_WORDS = "|".join(sorted(map(re.escape, _NUMBER_WORDS), key=len, reverse=True))
_BARE_WORDS_RE = "|".join(sorted(map(re.escape, _BARE_WORDS), key=len, reverse=True))
_UNIT = "|".join(sorted((re.escape(u) for u in _UNITS_M if u != '"'), key=len, reverse=True))

_LENGTH_RE = re.compile(
    rf"(?<![\w.])(?P<num>{_DIGITS}|{_WORDS})\s*-?\s*(?P<unit>(?:{_UNIT})\b|\")", re.IGNORECASE)
_OTHER_RE = re.compile(rf"(?<![\w.])(?P<num>{_DIGITS}|{_BARE_WORDS_RE})\s*-?\s*(?P<unit>(?:{_OTHER_UNITS})\b|°)",
                       re.IGNORECASE)
_BARE_RE = re.compile(rf"(?<![\w.])(?P<num>{_DIGITS}|{_BARE_WORDS_RE})(?![\w.]*\d)\b", re.IGNORECASE)

_FAST = r"fast(?:er)?|quick(?:er|ly)?|speedy|speedier|rapid(?:ly)?"
_SLOW = r"slow(?:er|ly)?"
_TIMES = rf"(?P<n>{_DIGITS}|{_BARE_WORDS_RE}|one\s+and\s+a\s+half)\s*(?:x|times)"
_FACTOR_PATTERNS: list[tuple[re.Pattern, object]] = [
    (re.compile(rf"\b(?:twice|double)\s+(?:as\s+)?(?:{_FAST})(?:\s+as\s+(?:now|before|that))?\b"
                r"|\b(?:twice|double)\s+the\s+(?:speed|pace)\b", re.I), 2.0),
    (re.compile(rf"\b(?:twice|double)\s+as\s+(?:{_SLOW})\b", re.I), 0.5),
    (re.compile(rf"\bhalf\s+(?:the\s+)?(?:speed|pace|as\s+(?:{_FAST}))\b", re.I), 0.5),
    (re.compile(rf"(?<![\w.]){_TIMES}\s+(?:as\s+)?(?P<dir>{_FAST}|{_SLOW})\b", re.I), "times"),
    (re.compile(rf"(?<![\w.])(?:by\s+)?(?P<n>{_DIGITS}|{_BARE_WORDS_RE})\s*(?:%|percent\b|per\s+cent\b)"
                rf"(?:\s+(?P<dir>{_FAST}|{_SLOW}))?", re.I), "percent"),
    (re.compile(r"\bby\s+(?:a\s+|one\s+)?half\b(?!\s+an?\b)", re.I), "half"),
]
_SLOWER_WORDS = re.compile(rf"\b(?:{_SLOW}|reduce[sd]?|cut|decrease[sd]?|lower|drop|less)\b", re.I)
_FASTER_WORDS = re.compile(rf"\b(?:{_FAST}|speed\s+up|increase[sd]?|raise|more|boost)\b", re.I)
_SPEED_CONTEXT = re.compile(rf"\b(?:speed|pace|velocity|{_FAST}|{_SLOW}|slow\s+down|speed\s+up)\b", re.I)

_MIN_BEFORE = re.compile(
    r"(?:at\s+least|no\s+less\s+than|not\s+less\s+than|a\s+minimum\s+of|minimum(?:\s+of)?|"
    r"(?:never|not|no)\s+(?:get\s+|come\s+|go\s+|move\s+|be\s+)?(?:any\s+)?(?:closer|nearer)\s+than|"
    r"(?:keep|stay|remain|be|hold|maintain)(?:\s+(?:it|the\s+(?:arm|gripper|path|robot)))?|"
    r"(?:keep|maintain|hold)\s+(?:a\s+)?(?:distance|clearance|gap)\s+of)\s*$", re.I)
_MIN_AFTER = re.compile(r"^\s*(?:(?:away|clear)\s+)?(?:from|of|to)\b", re.I)
_CHANGE_WORDS = re.compile(r"\b(?:more|less|further|farther|closer|nearer|extra)\b", re.I)

_REPEAT = re.compile(
    r"^(?:(?:and|please|ok|okay|so|just|now|then|go|move)\s+)*(?:by\s+)?(?:another|more|again|extra|further)?"
    r"\s*(?:<n>)\s*(?:more|again|extra|further)?(?:\s+(?:please|again|more))*$", re.I)


@dataclass(frozen=True)
class Quantity:
    """One amount found in the text: what kind, its value, and where it is."""

    kind: str
    """length | number | factor | unknown"""
    value: float
    words: str
    span: tuple[int, int]
    at_least: bool = False
    """A minimum distance ("at least 20 cm from"); the span then covers its words."""


@dataclass(frozen=True)
class Modifiers:
    intensity: float = W_PLAIN
    amount_m: float | None = None
    """A length with a unit, in metres (a change, or the minimum when `at_least`)."""
    words: tuple[str, ...] = ()
    """The words that set intensity or amount, as typed (for explanations)."""
    number: float | None = None
    """A bare number without a unit (a change, or the minimum when `at_least`)."""
    factor: float | None = None
    """A speed factor: new speed / old speed."""
    at_least: bool = False
    unknown: str | None = None
    """The words of an amount whose unit no feature uses ("90 degrees")."""
    count: int = 0
    """How many amounts the text holds; more than one for one feature is asked about."""
    repeat: bool = False
    """The text is an amount and "more"/"another"/"again" only ("5 cm more"): a follow-up
    that repeats the previous correction by this amount."""
    implied: tuple[tuple[str, int], ...] = ()
    """Direction evidence (axis, side) the amount's words carry ("half as fast": slower)."""
    residual: str = ""
    """The text without the factor / minimum-distance words, for the direction lexicon."""

    @property
    def has_amount(self) -> bool:
        return self.count > 0


def _number(raw: str) -> float:
    raw = " ".join(raw.lower().split())
    if raw == "one and a half":
        return 1.5
    if raw in _NUMBER_WORDS:
        return float(_NUMBER_WORDS[raw])
    return float(raw)


def _free(taken: list[bool], span: tuple[int, int]) -> bool:
    return not any(taken[span[0]:span[1]])


def _take(taken: list[bool], span: tuple[int, int]) -> None:
    for i in range(*span):
        taken[i] = True


def _factor_value(kind: object, m: re.Match, text: str) -> float | None:
    if isinstance(kind, float):
        return kind
    if kind == "times":
        n = _number(m.group("n"))
        if n <= 0:
            return None
        return n if re.match(_FAST, m.group("dir"), re.I) else 1.0 / n
    direction = m.groupdict().get("dir")
    slower = bool(re.match(_SLOW, direction, re.I)) if direction else None
    if slower is None:
        if not _SPEED_CONTEXT.search(text):
            return None
        down, up = bool(_SLOWER_WORDS.search(text)), bool(_FASTER_WORDS.search(text))
        if down == up:
            return None
        slower = down
    if kind == "half":
        return 0.5 if slower else 1.5
    p = _number(m.group("n")) / 100.0
    return 1.0 - p if slower else 1.0 + p


def _mask(text: str, object_names) -> str:
    """The text with object names blanked (same length), so "cup 2" or "three-toed sloth"
    holds no amount."""
    for name in sorted(object_names, key=len, reverse=True):
        if name.strip():
            text = re.sub(re.escape(name), lambda m: " " * len(m.group(0)), text, flags=re.IGNORECASE)
    return text


def find_quantities(text: str, object_names=()) -> list[Quantity]:
    """Every amount in the text, in reading order (see the module docstring); numbers
    inside object names ("cup 2") are not amounts."""
    text = _mask(text, object_names)
    taken = [False] * len(text)
    found: list[Quantity] = []
    for pattern, kind in _FACTOR_PATTERNS:
        for m in pattern.finditer(text):
            if not _free(taken, m.span()):
                continue
            value = _factor_value(kind, m, text)
            if value is None:
                if kind in ("percent", "half"):  # "by 20%", "by half" of something that is not speed
                    _take(taken, m.span())
                    found.append(Quantity("unknown", 0.5 if kind == "half" else _number(m.group("n")),
                                          m.group(0).strip(), m.span()))
                continue
            _take(taken, m.span())
            found.append(Quantity("factor", value, m.group(0).strip(), m.span()))
    for m in _LENGTH_RE.finditer(text):
        if not _free(taken, m.span()):
            continue
        _take(taken, m.span())
        unit = m.group("unit").lower()
        found.append(Quantity("length", _number(m.group("num")) * _UNITS_M[unit], m.group(0).strip(), m.span()))
    for regex, kind in ((_OTHER_RE, "unknown"), (_BARE_RE, "number")):
        for m in regex.finditer(text):
            if not _free(taken, m.span()):
                continue
            _take(taken, m.span())
            found.append(Quantity(kind, _number(m.group("num")), m.group(0).strip(), m.span()))
    found.sort(key=lambda q: q.span)
    return [_with_role(q, text) for q in found]


def _with_role(q: Quantity, text: str) -> Quantity:
    """A length or number is a minimum distance when its words say so."""
    if q.kind not in ("length", "number"):
        return q
    before, after = text[: q.span[0]], text[q.span[1]:]
    tail = _MIN_AFTER.match(after)
    if tail is None:
        return q
    head = _MIN_BEFORE.search(before)
    if head is None:  # "move 4 cm away from X" is a change; "keep 4 cm away from X" a minimum
        return q
    if _CHANGE_WORDS.search(after[: tail.end()]):
        return q
    start = head.start() if head is not None else q.span[0]
    end = q.span[1] + tail.end()
    return Quantity(q.kind, q.value, text[start:end].strip(), (start, end), at_least=True)


def parse_modifiers(text: str, object_names=()) -> Modifiers:
    words: list[str] = []
    quantities = find_quantities(text, object_names)
    intensity = W_PLAIN
    small, large = _SMALL_RE.search(text), _LARGE_RE.search(text)
    if small:
        intensity = W_SMALL
        words.append(small.group(0))
    elif large:
        intensity = W_LARGE
        words.append(large.group(0))
    first = {k: next((q for q in quantities if q.kind == k), None) for k in ("length", "number", "factor", "unknown")}
    at_least = any(q.at_least for q in quantities)
    implied: list[tuple[str, int]] = []
    residual = text
    for q in sorted(quantities, key=lambda q: q.span, reverse=True):
        if q.kind == "factor":
            implied.append((SPEED, 1 if q.value > 1 else -1))
            residual = residual[: q.span[0]] + " speed " + residual[q.span[1]:]
        elif q.at_least:
            implied.append((DISTANCE, 1))
            residual = residual[: q.span[0]] + " away from " + residual[q.span[1]:]
    repeat = False
    if len(quantities) == 1 and quantities[0].kind in ("length", "number") and not quantities[0].at_least:
        q = quantities[0]
        skeleton = " ".join((text[: q.span[0]] + " <n> " + text[q.span[1]:]).split()).strip(" .!")
        repeat = bool(_REPEAT.match(skeleton)) and bool(re.search(r"\b(?:more|another|again|extra|further)\b",
                                                                      skeleton, re.I))
    words[:0] = [q.words for q in quantities]
    return Modifiers(
        intensity=intensity,
        amount_m=first["length"].value if first["length"] else None,
        words=tuple(words),
        number=first["number"].value if first["number"] else None,
        factor=first["factor"].value if first["factor"] else None,
        at_least=at_least,
        unknown=first["unknown"].words if first["unknown"] else None,
        count=len(quantities),
        repeat=repeat,
        implied=tuple(implied),
        residual=" ".join(residual.split()),
    )


def strip_modifiers(text: str, object_names=()) -> str:
    """The utterance without intensity words and numbers (what gets embedded).

    A factor keeps its direction word ("three times slower" -> "slower"), a minimum
    distance becomes "away from"."""
    out = text
    for q in sorted(find_quantities(text, object_names), key=lambda q: q.span, reverse=True):
        if q.kind == "factor":
            keep = "faster" if q.value > 1 else "slower"
        elif q.at_least:
            keep = "away from"
        else:
            keep = ""
        out = out[: q.span[0]] + f" {keep} " + out[q.span[1]:]
    out = re.sub(r"\bby\s*$|\bby\s+(?=[,.;]|$)", " ", out)
    out = _SMALL_RE.sub(" ", out)
    out = _LARGE_RE.sub(" ", out)
    out = " ".join(out.split())
    return out or text.strip()


def with_unit(text: str, unit: str) -> str | None:
    """The text with `unit` put after its bare number ("go up 2", "cm" -> "go up 2 cm");
    None when the text has no bare number or `unit` is not a length unit."""
    unit = " ".join(unit.lower().strip(" .!").split())
    unit = re.sub(r"^(?:in\s+)?(?:the\s+)?", "", unit)
    if unit not in _UNITS_M:
        return None
    for q in find_quantities(text):
        if q.kind == "number":
            m = _BARE_RE.search(text, q.span[0])
            if m is None:
                return None
            return text[: m.end()] + f" {unit}" + text[m.end():]
    return None


UNIT_WORDS = tuple(u for u in _UNITS_M if u != '"')
