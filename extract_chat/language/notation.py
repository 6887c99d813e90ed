"""Axis notation ("+z a bit", "go -x", "positive y"), read as the direction word it names.

Why: people who work with robots say which way as a signed axis. The direction lexicon
(`polarity`) reads words, and a sign before a letter is no word (its word boundaries do
not even see "+z"), so "+z a bit" was refused as out of scope. The letters map onto the
features' own axes, by their ids: z_cart_increase is up, x_cart_increase forward,
y_cart_increase right (the manipulation pack's convention), so "+y" is "right".

Only a sign glued to a lone letter x, y or z, or "positive"/"negative" before one, counts:
"x-ray" and "a z-score" have a letter followed by a hyphen and a word, not a sign, and
"the x- and y-axes" names axes. A signed amount counts on a named axis too ("z +2 cm",
"-0.05 in z", "-3 cm along the y axis"): the sign is then the number's.
"""

from __future__ import annotations

import re

WORDS = {("z", "+"): "up", ("z", "-"): "down", ("x", "+"): "forward", ("x", "-"): "back",
         ("y", "+"): "right", ("y", "-"): "left"}
"""(axis letter, sign) -> the direction word the features use for it."""

_SIGNED = re.compile(
    r"(?<![\w+-])(?:(?P<sign>[+-])\s?(?P<axis>[xyz])|(?P<axis2>[xyz])\s?(?P<sign2>[+-])|"
    r"(?:(?:in|along|on|towards?|toward)\s+(?:the\s+)?)?(?P<word>positive|negative|plus|minus)\s+(?P<axis3>[xyz]))(?![\w+-]|-\w|\s*(?:and|or|,|/)\s*[xyz]\b|\s*ax[ie]s\b)",
    re.IGNORECASE,
)


_AXIS_THEN_SIGNED_AMOUNT = re.compile(r"(?<![\w+-])(?P<axis>[xyz])\s*[:=]?\s*(?P<sign>[+-])\s*(?=\.?\d)", re.IGNORECASE)
""""z +2 cm", "y: -3cm", "x=+0.1": an axis letter, then a signed amount (the sign is the number's,
so `_SIGNED` did not see it and the line was out of scope)."""
_SIGNED_AMOUNT_ON_AXIS = re.compile(
    r"(?<![\w+-])(?P<sign>[+-])\s*(?P<amount>\.?\d[\d.,]*\s*[a-z\"]*)\s+(?:in|along|on)\s+(?:the\s+)?(?P<axis>[xyz])"
    r"(?:[\s-]*ax[ie]s)?\b", re.IGNORECASE)
""""+2 cm in z", "-3 cm along the y axis": a signed amount on a named axis."""


def read_axis_notation(text: str) -> tuple[str, str | None]:
    """(text with each signed axis replaced by its direction word, a note or None)."""
    said: list[str] = []

    def word(m: re.Match) -> str:
        if m.group("word"):
            axis, sign = m.group("axis3").lower(), "+" if m.group("word").lower() in ("positive", "plus") else "-"
        else:
            axis = (m.group("axis") or m.group("axis2")).lower()
            sign = m.group("sign") or m.group("sign2")
        meant = WORDS[(axis, sign)]
        said.append(f"{m.group(0)!r} as {meant!r}")
        return meant

    def amount_first(m: re.Match) -> str:
        meant = WORDS[(m.group("axis").lower(), m.group("sign"))]
        said.append(f"{m.group(0)!r} as {meant!r}")
        return f"{m.group('amount').strip()} {meant}"

    def axis_first(m: re.Match) -> str:
        meant = WORDS[(m.group("axis").lower(), m.group("sign"))]
        said.append(f"{m.group(0).strip()!r} as {meant!r}")
        return f"{meant} "

    out = _SIGNED_AMOUNT_ON_AXIS.sub(amount_first, text)
    out = _AXIS_THEN_SIGNED_AMOUNT.sub(axis_first, out)
    out = _SIGNED.sub(word, out)
    if not said:
        return text, None
    return out, "read axis notation " + ", ".join(said)
