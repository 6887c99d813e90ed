"""A line that first rules one thing out and then says what it means: the line read as what it means.

Why: the first clause holds direction words that are not wanted, and read as a part of its own it was done
(round 20, val20): "I don't mean nearer the bowl, I mean nearer the apple" also went FURTHER from the bowl (the
negated "nearer"), "it doesn't have to be fast, it has to be further from the pot" also went SLOWER; others asked
where the second clause says it all ("it doesn't need to go up, it's already too high, lower", "no need to lift
anything, just go higher", "should it go left? no. right, a little"; a state denied and another said, "it's not too low,
it's too fast", is `denied_state`'s), and "not as slow as that" (a state denied by comparison) is "not so slow".

Each form needs a second clause that says the change (a "too"-state, a way word or an order): a line with only the
denial ("I don't mean nearer the bowl") is left as it is, for the other readers (a denial alone changes nothing).
"""

from __future__ import annotations

import re

_WAY = (r"(?:higher|lower|closer|nearer|further|farther|faster|slower|quicker|up|down|left|right|forwards?|back|"
        r"away|too\s+\w+|so\s+\w+|more|less)")

_FORMS = (
    # "I don't mean nearer the bowl, I mean nearer the apple"; "not nearer the bowl I mean, ..." is left alone
    re.compile(r"^\s*(?:no[,\s]+)?i\s+(?:don'?t|do\s+not|didn'?t|did\s+not)\s+mean\s+[^,;.!?]{1,60}[,;.!]\s*(?:but\s+|rather\s+)?"
               r"(?P<rest>(?:i\s+(?:mean|meant)\s+)?.*\b" + _WAY + r"\b.*)$"),
    # "it doesn't have to be fast, it has to be further from ...", "it doesn't need to go up, it's already too high"
    re.compile(r"^\s*(?:it|the\s+(?:arm|spoon|robot|path|motion))\s+(?:(?:doesn'?t|does\s+not|don'?t)\s+(?:have|need)\s+to|needn'?t|need\s+not)\s+"
               r"(?:go|be|get|move)\b[^,;.!?]{0,50}[,;.!]\s*(?:but\s+|rather\s+|instead\s+)?"
               r"(?P<rest>.*\b" + _WAY + r"\b.*)$"),
    # "no need to lift anything, just go higher"
    re.compile(r"^\s*(?:there'?s\s+)?no\s+need\s+to\s+[^,;.!?]{1,50}[,;.!]\s*(?P<rest>(?:just|only|simply|but)\s+.*\b" + _WAY
               + r"\b.*)$"),
    # "should it go left? no. right, a little": a question answered no, then the answer
    re.compile(r"^\s*(?:should|shall|do|does|can|could|would|will|must)\s+(?:it|i|we|you)\s+[^?]{1,40}\?\s*(?:no|nope|nah)\b"
               r"[\s.,!]+(?P<rest>.*\b" + _WAY + r"\b.*)$"),
)
_BARE_WAY = re.compile(r"^(?P<way>higher|lower|up|down|left|right|forwards?|back)\b(?=\s*(?:,|$|a\s+(?:little|bit|touch|tad)))")
"""The answer opening with a bare way word: said as an order ("right, a little" alone opens with "right", also "OK")."""


_NOT_AS = re.compile(r"(?:^|(?<=[,;.!?]\s))(?:(?:but|and|please|just)\s+)?not\s+(?:quite\s+)?as\s+"
                     r"(?P<state>slow|fast|quick|high|low|close|near|far)\s+as\s+(?:that|this)\b(?!\s+(?:one|time|run|morning))")
"""A state denied by comparison with how it is, said as an order: "not as slow as that" is "not so slow" (it asked).
Not a statement ("it's not as fast as before" complains that it is slower now) and not another time."""


def read_contrast(text: str, names: object = None) -> tuple[str, str | None]:
    """(the line as what it means, a note), or the line unchanged and None when it has no such form."""
    low = " ".join(text.lower().replace("\u2019", "'").split())
    if _NOT_AS.search(low):
        out = _NOT_AS.sub(lambda m: f"not so {m.group('state')}", low)
        return out, f"read {text!r} as {out!r}: the state denied"
    for form in _FORMS:
        m = form.match(low)
        if m is None:
            continue
        rest = m.group("rest").strip()
        bare = _BARE_WAY.match(rest)
        if bare is not None:
            rest = "go " + rest
        return rest, f"read {text!r} as {rest!r}: the first part rules out what the rest corrects"
    return text, None
