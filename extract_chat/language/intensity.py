"""Intensity words and explicit amounts: how much, separate from which feature.

LaTTe's grammar uses w = 0.7 for "a bit"/"a little", 1.5 for "much"/"a lot"/"very" and
1.0 otherwise; we add "slightly", "way", "a tiny bit", ... An explicit amount ("5 cm
lower", "two centimetres to the left") sets the magnitude instead, in metres.

Two words need care because they also carry meaning: "far" is an intensity only before
a comparative or a direction ("far higher", "far away"); in "too far from the cup" it is
the correction itself and must reach the embedding. "much" after "so"/"too" is a
complaint ("stop rising so much"), not a request for a big change. A small word wins over
a large one that merely strengthens it ("very slightly" is small).

`strip_modifiers` removes these words before the utterance is embedded: template
phrases carry no intensities, and "drive a lot closer to X" embeds nearer "closer to X"
without them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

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
    "forty": 40, "fifty": 50, "half a": 0.5, "a": 1, "an": 1,
}
_UNITS_M = {
    "mm": 0.001, "millimeter": 0.001, "millimetre": 0.001, "millimeters": 0.001, "millimetres": 0.001,
    "cm": 0.01, "centimeter": 0.01, "centimetre": 0.01, "centimeters": 0.01, "centimetres": 0.01,
    "m": 1.0, "meter": 1.0, "metre": 1.0, "meters": 1.0, "metres": 1.0,
    "inch": 0.0254, "inches": 0.0254,
}
_NUM = r"(?P<num>\d+(?:[.,]\d+)?|" + "|".join(sorted(map(re.escape, _NUMBER_WORDS), key=len, reverse=True)) + r")"
_UNIT = r"(?P<unit>" + "|".join(sorted(map(re.escape, _UNITS_M), key=len, reverse=True)) + r")"
_AMOUNT_RE = re.compile(rf"\b(?:by\s+)?{_NUM}\s*-?\s*{_UNIT}\b\.?", re.IGNORECASE)


@dataclass(frozen=True)
class Modifiers:
    intensity: float = W_PLAIN
    amount_m: float | None = None
    words: tuple[str, ...] = ()
    """The words that set intensity or amount, as typed (for explanations)."""


def parse_modifiers(text: str) -> Modifiers:
    words: list[str] = []
    amount = None
    m = _AMOUNT_RE.search(text)
    if m:
        raw = m.group("num").lower()
        value = _NUMBER_WORDS.get(raw)
        if value is None:
            value = float(raw.replace(",", "."))
        amount = float(value) * _UNITS_M[m.group("unit").lower()]
        words.append(m.group(0).strip())
    intensity = W_PLAIN
    small, large = _SMALL_RE.search(text), _LARGE_RE.search(text)
    if small:
        intensity = W_SMALL
        words.append(small.group(0))
    elif large:
        intensity = W_LARGE
        words.append(large.group(0))
    return Modifiers(intensity=intensity, amount_m=amount, words=tuple(words))


def strip_modifiers(text: str) -> str:
    """The utterance without intensity words and amounts (what gets embedded)."""
    out = _AMOUNT_RE.sub(" ", text)
    out = _SMALL_RE.sub(" ", out)
    out = _LARGE_RE.sub(" ", out)
    out = " ".join(out.split())
    return out or text.strip()
