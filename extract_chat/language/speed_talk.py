"""Everyday speed talk: the idioms, complaints and fears that say which way the speed should go.

Why: people rarely say "faster". They say the time it takes ("I could make a cup of tea in
the time this takes", "the cycle time is too long"), compare it with something slow ("like
watching paint dry", "my nan moves quicker than that"), say they are afraid of the speed
("the speed makes me nervous"), or use a register of their own ("it can afford to be a bit
sprightlier", "ease off the throttle"). The embedding scores such lines low, and their
words read as other things: a wait ("I've aged a year waiting"), an object ("the
throttle"), a height ("the cycle time needs to come down"), a distance ("I am afraid of it").

How: the phrases live in one data file, `speed_idioms.txt`, one family per line with the way
it means (`faster`, `slower`, or `none` for words that say no change by themselves). Word
classes (`@person`, `@fear`, `@speed` ...) are defined once in the file and expand inside the
patterns, so a frame ("<the speed> ... makes <a person> <afraid>") covers every filler of its
classes, not the tuning line it came from. The lines of each way are joined into ONE
alternation, compiled once at import: the direction lexicon (`polarity`) claims them before
any other word, so three scans a line is all they cost.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

SPEED_IDIOMS_PATH = Path(__file__).with_name("speed_idioms.txt")
WAYS = {"faster": +1, "slower": -1, "none": 0}
"""The ways a line of the file may name, as `polarity` sides (0: claimed, no way)."""

_CLASS = re.compile(r"@([a-z_]+)")
_BARE_GROUP = re.compile(r"(?<!\\)\((?!\?)")


class SpeedIdiomError(ValueError):
    """A line of `speed_idioms.txt` that cannot be read (a packaging or editing mistake)."""


def _expand(pattern: str, classes: dict[str, str], line_no: int, depth: int = 0) -> str:
    if depth > 5:
        raise SpeedIdiomError(f"speed_idioms.txt line {line_no}: word classes nest too deep")

    def one(m: re.Match) -> str:
        name = m.group(1)
        if name not in classes:
            raise SpeedIdiomError(f"speed_idioms.txt line {line_no}: unknown word class @{name}")
        return f"(?:{_expand(classes[name], classes, line_no, depth + 1)})"

    return _CLASS.sub(one, pattern)


def _regex(pattern: str) -> str:
    """The file's notation as a regular expression: bare groups do not capture, a space is
    any run of spaces, " ?" an optional one."""
    pattern = _BARE_GROUP.sub("(?:", pattern)
    return pattern.replace(" ?", r"\s*").replace(" ", r"\s+")


def parse_speed_idioms(text: str) -> list[tuple[str, int]]:
    """(regular expression, side) per idiom line of the file's `text`, in file order."""
    classes: dict[str, str] = {}
    idioms: list[tuple[str, int]] = []
    for line_no, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("@"):
            name, sep, body = line[1:].partition("=")
            if not sep or not name.strip().isidentifier():
                raise SpeedIdiomError(f"speed_idioms.txt line {line_no}: a word class reads '@name = a|b|c'")
            classes[name.strip()] = body.strip()
            continue
        way, _, pattern = line.partition(" ")
        if way not in WAYS or not pattern.strip():
            raise SpeedIdiomError(f"speed_idioms.txt line {line_no}: start with faster, slower or none, then the pattern")
        regex = _regex(_expand(pattern.strip(), classes, line_no))
        try:
            re.compile(regex)
        except re.error as exc:
            raise SpeedIdiomError(f"speed_idioms.txt line {line_no}: {exc}") from None
        idioms.append((regex, WAYS[way]))
    return idioms


@lru_cache(maxsize=1)
def speed_idioms() -> tuple[tuple[str, int], ...]:
    """One alternation per way (slower, faster, none: that order claims first), from the file."""
    idioms = parse_speed_idioms(SPEED_IDIOMS_PATH.read_text(encoding="utf-8"))
    joined = []
    for side in (-1, +1, 0):
        alternatives = [p for p, s in idioms if s == side]
        if alternatives:
            joined.append(("|".join(f"(?:{p})" for p in alternatives), side))
    return tuple(joined)


@lru_cache(maxsize=1)
def _asides() -> re.Pattern | None:
    joined = dict((side, p) for p, side in speed_idioms())
    return re.compile(rf"\b(?:{joined[0]})\b") if 0 in joined else None


def speed_aside(part: str) -> bool:
    """Whether a part of a line is a `none` idiom of the file ("I'm scared of it", "dad's nervous of
    it"): a feeling about the arm beside the request, whose "it" is the arm, not an object to refer to."""
    aside = _asides()
    return aside is not None and aside.search(" ".join(part.lower().replace("\u2019", "'").split())) is not None


@lru_cache(maxsize=1)
def _all_ways() -> re.Pattern:
    return re.compile("|".join(rf"\b(?:{p})\b" for p, _ in speed_idioms()))


def speed_idiom_spans(low: str) -> list[tuple[int, int]]:
    """Where the file's idioms stand in `low` (lower-cased, space-normalised). For the scope
    check: a word inside one names no unsupported thing and no object ("I've aged a year
    waiting" is no wait, "ease off the throttle" no throttle)."""
    return [m.span() for m in _all_ways().finditer(low)]


@lru_cache(maxsize=1)
def _sided() -> tuple[tuple[re.Pattern, int], ...]:
    return tuple((re.compile(rf"\b(?:{p})\b"), side) for p, side in speed_idioms() if side)


def speed_idiom_side(text: str) -> int:
    """+1 or -1 when the file's idioms in `text` all say that way ("the cycle time is too long": +1),
    else 0 (none, or both ways). An idiom of the file names the speed by itself, so a line or a
    part it reads needs no help from the embedding to know it is about the speed."""
    low = " ".join(text.lower().replace("\u2019", "'").split())
    sides = {side for pattern, side in _sided() if pattern.search(low)}
    return sides.pop() if len(sides) == 1 else 0
