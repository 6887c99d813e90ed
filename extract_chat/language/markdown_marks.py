"""Markdown's marks read as the plain words they wrap ("**1.25x** the current speed" is "1.25x the current speed").

Why: people who write in chat tools and issue trackers all day type Markdown without thinking: bold or italic for
the word that matters, backticks round a value, a bullet before each request. Set 19 (after its measurement) had
"**1.25x** the current speed" ask which way (the factor's "x" was glued to the asterisks), "**up** by `5 cm`" and
"it should go `faster`".
The marks carry no meaning for the motion, so they are taken off: bold and italic (`**`, `__`, a single `*` or `_`
round a word), backticks, and a bullet or a numbered item opening the line. A lone "*" (a footnote, "5*2") and an
underscore inside a word ("water_jug") stay.
"""

from __future__ import annotations

import re

_WRAPPED = re.compile(r"(\*\*|__|`+)(?=\S)(.+?)(?<=\S)\1")
_SINGLE = re.compile(r"(?<![\w*])([*_])(?=[^\s*_])([^*_\n]+?)(?<=[^\s*_])\1(?![\w*])")
_BULLET = re.compile(r"^\s*(?:[-*+\u2022]|\d{1,2}[.)])\s+(?=\S)")


def strip_markdown(text: str) -> str:
    """The line without its Markdown marks (`matcher.clean_utterance` calls it: the marks mean nothing for the
    motion, so no note is kept)."""
    if not any(c in text for c in "*_`-+\u2022") and not text[:1].isdigit():
        return text
    return _BULLET.sub("", _SINGLE.sub(lambda m: m.group(2), _WRAPPED.sub(lambda m: m.group(2), text)))
