"""Split a correction into the corrections it chains ("go up, then left").

The paper assumes one feature per correction and lists compound sentences as future
work; 10 of its 15 mapping failures were compounds ("Move away from bottle and then
closer to cup"). Splitting is cheap to propose and easy to get wrong, so this module
only proposes: it cuts at sequence words ("and then", "then", "after that", ";",
", and", "and", ...) and returns the parts. The matcher embeds the whole line and every
part in the same model call, and keeps the split only when each part alone matches
confidently, carries its own direction word, and the parts mean different features;
otherwise the whole line is one correction ("stay between the cup and the bowl",
"nice and slow").
"""

from __future__ import annotations

import re

MAX_PARTS = 4

_SEQUENCE = re.compile(
    r"\s*(?:;|,?\s+and\s+then\s+|,?\s+then\s+|,?\s+after\s+that,?\s+|,?\s+afterwards,?\s+|"
    r",?\s+and\s+also\s+|,?\s+and\s+|,?\s+also\s+|,?\s+plus\s+|,\s+)\s*",
    re.IGNORECASE,
)
_LEADING = re.compile(r"^(?:first(?:ly)?|then|and|also|please)[,\s]+", re.IGNORECASE)


def split_clauses(text: str) -> list[str]:
    """The parts of a possibly compound correction; [text] when there is nothing to cut."""
    parts = [_LEADING.sub("", p.strip(" ,.;")).strip() for p in _SEQUENCE.split(text)]
    parts = [p for p in parts if p]
    if len(parts) < 2 or len(parts) > MAX_PARTS:
        return [text]
    return parts
