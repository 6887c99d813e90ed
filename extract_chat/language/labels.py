"""Terse notes that name what to change, then a separator, then which way: "speed: down",
"height - a bit more", "distance to the cup: more", "gap from the bowl -> smaller".

Why: the label is the axis and the words after the separator only the side. Read apart,
the side word says another axis: "speed: down" was read as the height word "down" (the
colon preface was dropped as a preface, `Matcher._after_colon`), "speed - up a bit"
moved the path up, and "height: a bit more" or "distance to the cup: more" asked, since
"more" alone says no axis. The label is joined back to its side here, in the words the
direction lexicon (`polarity`) reads for that axis ("slower", "higher", "further from
the cup"), before anything else reads the line.

Only a whole line of the shape LABEL SEPARATOR SIDE [amount words] is read: the label is
one of the axis nouns below (with "the", and for distance an object after "to"/"from"/
"around"), the side one word of a closed list. Anything else is left as typed.
"""

from __future__ import annotations

import re

_UP = {"up", "more", "higher", "increase", "increased", "raise", "raised", "bigger", "greater", "larger", "plus",
       "faster", "quicker", "further", "farther", "wider"}
_DOWN = {"down", "less", "lower", "decrease", "decreased", "reduce", "reduced", "smaller", "minus", "slower",
         "closer", "nearer", "narrower", "tighter"}
_SPEED_LABEL = r"(?:speed|pace|tempo|velocity)"
_HEIGHT_LABEL = r"(?:height|altitude|elevation)"
_ROOM_LABEL = r"(?:distance|gap|room|space|clearance|margin)"
_SEPARATOR = r"\s*(?::|-{1,2}>?|=>?|\u2192|\u2013|\u2014)\s*"
_LABEL = re.compile(
    rf"^\s*(?:the\s+)?(?:(?P<speed>{_SPEED_LABEL})|(?P<height>{_HEIGHT_LABEL})|"
    rf"(?P<room>{_ROOM_LABEL})\s+(?:to|from|around|round|off|of|with)\s+(?P<obj>(?:the\s+)?[a-z][a-z' -]*?))"
    rf"{_SEPARATOR}(?P<side>.+?)\s*[.!]*\s*$",
    re.IGNORECASE,
)
_SIDE = re.compile(r"^(?P<pre>(?:(?:a|just\s+a)\s+)?(?:bit|little|tad|touch|lot|notch|smidge|fair\s+bit|good\s+bit)?\s*"
                   r"(?:more\s+)?)(?P<word>[a-z]+)(?P<post>(?:\s+(?:a\s+)?(?:bit|little|tad|touch|notch|lot|please|pls|"
                   r"thanks|than\s+now|than\s+that|than\s+before))*)$", re.IGNORECASE)


# a request wrapped around the note: "please speed: lower", "speed: lower now", "speed: lower, ok?"
_POLITE_WRAP = re.compile(r"^\s*(?:(?:please|pls|just|could\s+you|can\s+you|would\s+you)\s+)+|"
                          r"(?:\s+(?:now|please|pls)|\s*,\s*(?:ok(?:ay)?|right|yeah)\s*\?)+\s*[.!?]*\s*$", re.IGNORECASE)


def read_axis_label(text: str) -> tuple[str, str | None]:
    """(the line as a request on the label's axis, a note) or (text, None) when it is no
    terse label note."""
    m = _LABEL.match(_POLITE_WRAP.sub("", text))
    if m is None:
        return text, None
    side = _SIDE.match(m.group("side").strip())
    if side is None:
        return text, None
    word = side.group("word").lower()
    pre = side.group("pre").strip()
    if word in ("bit", "little", "tad", "touch", "lot", "notch", "smidge") and pre.endswith("more"):
        word, pre = "more", pre[: -len("more")].strip()  # "height: a bit more"
    elif pre.endswith("more") and word not in _UP | _DOWN:
        return text, None
    if word in _UP:
        sign = +1
    elif word in _DOWN:
        sign = -1
    else:
        return text, None
    amount = " ".join(w for w in (pre.removesuffix("more").strip(), side.group("post").strip()) if w)
    if m.group("speed"):
        said = "faster" if sign > 0 else "slower"
    elif m.group("height"):
        said = "higher" if sign > 0 else "lower"
    else:
        obj = m.group("obj").strip()
        obj = obj if obj.lower().startswith("the ") else f"the {obj}"
        said = f"further from {obj}" if sign > 0 else f"closer to {obj}"
    out = f"{amount} {said}".strip() if amount and not amount.startswith(("please", "thanks")) else \
        f"{said} {amount}".strip()
    return out, f"read the note {text.strip()!r} as {out!r} (the label says what to change, the word after it which way)"
