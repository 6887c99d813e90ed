"""Hashtags read as the words they join ("#grabthecup" is "grab the cup", "#slower" is "slower").

Why: set 20 (after its measurement) had "#faster #grabthecup" applied as faster alone: the joined words were one
unknown word, so the grasp the line also asks for was never seen and half the line was done in silence. A tag is
split into dictionary words, fewest words first; a tag that splits no way is left as its letters (without the "#").
"""

from __future__ import annotations

import functools
import re

_TAG = re.compile(r"(?<![\w&])#([A-Za-z][A-Za-z']{0,40})\b")
_MAX_WORD = 12
_NEXT_TAG = re.compile(r"(?<=[A-Za-z'])\s+#(?=[A-Za-z])")
"""A tag after another is a part of its own ("#faster #grabthecup": "faster, grab the cup")."""
_AS_TWO = {"pickup": "pick up", "setdown": "set down", "putdown": "put down", "slowdown": "slow down",
           "speedup": "speed up", "backoff": "back off"}
"""Nouns the fewest-words split finds that a tag means as the verb and its particle ("#pickupthecup")."""
_SHORT_WORDS = frozenset("a i to of the it up on in at by no so me my an as is be do go".split())
"""The only words of one or two letters a tag is split into: "#slowre" is no "slow re" (it went FASTER, "slow" read
alone as the complaint); left whole, the typo reader reads it as "slower"."""


@functools.lru_cache(maxsize=4096)
def _words(letters: str) -> tuple[str, ...] | None:
    """`letters` as the fewest dictionary words, or None."""
    from extract_chat.language.typos import is_real_word

    best: list[tuple[str, ...] | None] = [()] + [None] * len(letters)
    for end in range(1, len(letters) + 1):
        for start in range(max(0, end - _MAX_WORD), end):
            piece, before = letters[start:end], best[start]
            if before is None or (len(piece) <= 2 and piece not in _SHORT_WORDS):
                continue
            if not is_real_word(piece):
                continue
            if best[end] is None or len(before) + 1 < len(best[end]):
                best[end] = (*before, piece)
    return best[-1]


def read_hashtags(text: str) -> str:
    """The line with each hashtag read as its words (`matcher.clean_utterance` calls it; no note: a tag's words are
    the words the person typed)."""
    if "#" not in text:
        return text

    def split(m: re.Match[str]) -> str:
        letters = m.group(1)
        words = _words(letters.lower())
        return " ".join(_AS_TWO.get(w, w) for w in words) if words else letters

    return _TAG.sub(split, _NEXT_TAG.sub(", #", text))
