"""A part of a compound line that is nothing but its direction words (scope11).

Why: in a line of several parts, a part that embeds far from every phrase is not acted on
by its direction words alone (`matcher.PART_RESCUE_FLOOR`): such parts were more often a
phrasal verb or an aside around a direction word ("tone that down", "liven it up there",
"it hangs back") than a request. But short everyday parts score low for another reason:
they are too short to embed near a phrase ("calmer", "less rushed", "a couple of notches
to the right", "step forward a notch", "hurry it up", "gentler overall"), and the whole
line then asked although each part says its change plainly.

The class told apart here: once the direction words the lexicon reads (strong hits, one
axis) and the words that only size or carry a change ("a notch", "a touch", "overall",
"it", "move", "please") are taken out, nothing is left. Any other word ("tone", "liven",
"hangs", "reel") keeps the floor, so the asides that made it stay asked.
"""

from __future__ import annotations

import re
from collections.abc import Mapping

_CARRIERS = frozenset("""
a an the it this that them its bit little tiny wee teeny tad touch smidge smidgen hair fraction notch notches
couple few lot lots much way far more less slightly somewhat bit fair amount step steps inch inches degree
of to and just please pls plz now overall everywhere generally throughout whole entire motion movement path
move moving go going get bring take make keep put shift nudge step come set let
it's is too miles mile so very really still rather quite pretty
""".split())
"""Words that only size, place or carry a change: with the direction words gone, a part made
of these alone asked for that change and nothing else. (Round 16, val16: and the complaint's own words, "it's miles
left", "it's too high": the part says one way and nothing else; "it's crawling and it's miles left, sort both"
asked.)"""
_WORD = re.compile(r"[a-z']+")


def said_by_direction_words(part: str, evidence: Mapping[str, object]) -> bool:
    """Whether `part` says one change on one axis with nothing but its direction words and
    carrier words (`evidence`: `polarity.read_polarity` of the part)."""
    signed = [e for e in evidence.values() if getattr(e, "sign", 0)]
    if len(signed) != 1:
        return False
    hits = [h for h in signed[0].hits if not h.weak]
    if not hits:
        return False
    low = " ".join(part.lower().replace("\u2019", "'").split())
    chars = list(low)
    for h in hits:
        words = h.words.lower()
        at = h.start if h.start >= 0 and low.startswith(words, h.start) else low.find(words)
        if at < 0:
            return False
        chars[at:at + len(words)] = " " * len(words)
    left = _WORD.findall("".join(chars))
    return all(w in _CARRIERS for w in left)
