"""A speed change said for one place, in a task pack that can only change the speed of
the whole motion.

The feeding pack has "feed faster" and "feed slower" but no speed near an object, so
"slow down when you get close to my mouth" matched "feed slower" and slowed the whole
feeding motion, replying "OK: feed slower": half the request (the place) was dropped
without a word. The matcher now refuses such a line and offers the whole-motion change
(`Matcher._local_speed_check`)."""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.patterns import compiled

_PLACE = (r"(?:near|nearer\s+to|close\s+to|closer\s+to|by|around|at|past|next\s+to|beside|over|above|"
          r"(?:when|as|once|while)\s+(?:you(?:'re|\s+are)?\s+|it(?:'s|\s+is)?\s+)?(?:get(?:s|ting)?\s+|come(?:s)?\s+|"
          r"(?:is|are)\s+)?(?:close|closer|near|nearer)(?:\s+to)?|"
          r"(?:when|as|before)\s+(?:you\s+|it\s+)?(?:approach|reach|pass|get\s+to)(?:es|ing|s)?|"
          r"approaching|passing|reaching)")


def speed_place(text: str, object_names: Sequence[str]) -> str | None:
    """The scene object a speed request is tied to ("slower near the mouth": "mouth"), or None."""
    low = " ".join(text.lower().split())
    for name in object_names:
        pattern = compiled(rf"\b{_PLACE}\s+(?:the\s+|my\s+|your\s+|his\s+|her\s+|their\s+)?{re.escape(name.lower())}\b")
        if pattern.search(low):
            return name
    return None
