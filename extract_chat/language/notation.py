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

from extract_chat.language.patterns import sub_saying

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
        return WORDS[(axis, sign)]

    # these two say the direction word, not what the words became (the amount kept, a space): no `sub_saying`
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
    out = sub_saying(_SIGNED, out, word, said)
    if not said:
        return text, None
    return out, "read axis notation " + ", ".join(said)


# --- a technician's verbs and sign words on an axis letter ("bump the z up", "drop the z height a touch",
# "increase x a bit", "z plus a little", "offset it negative in z", "more z", "add 2 cm to z") ----------
# Why: set 7's technicians named the axis by its letter and said the way with a verb of amount or a sign
# word after the letter; the lexicon reads neither ("bump the z" was refused as a contact, "drop the z" as
# putting something down, "z plus a little" as out of scope). The letter only counts where it is
# plainly an axis: with a verb of amount before it ("raise z", "bump the z"), a sign word after it
# ("z plus", "the z up"), "in/along z" after a sign word, or "more/less" before it. Up and down said of
# a letter are its value ("bring x down" is less x: x has no height, and the plain reading moved the path
# DOWN); "higher"/"lower" are heights, so they count on z only. A signed verb and a sign word that
# disagree ("raise the z down") are left as typed (and ask).
_AXIS_LETTER = r"(?<![\w.+'-])(?P<ax>[xyz])(?![\w'+-]|\.\w)"
_AXIS_NOUN = r"(?:[\s-]+(?:height|axis|value|position|pos|coordinate|coord|offset|level|direction|component))?"
_AXIS_DET = r"(?:(?:the|its|your|that|this|our)\s+)?"
_PLUS_VERBS = r"increase[sd]?|increasing|raise[sd]?|raising|bump(?:s|ed|ing)?|boost(?:s|ed|ing)?|up|lift(?:s|ed|ing)?|grow|add\s+(?:a\s+(?:bit|touch|tad|little|smidge|hair)|some|more)\s+to"
_MINUS_VERBS = r"decrease[sd]?|decreasing|lower(?:s|ed|ing)?|reduce[sd]?|reducing|drop(?:s|ped|ping)?|cut|trim|shrink|lessen"
_PLAIN_VERBS = (r"nudge[sd]?|nudging|push(?:es|ed)?|bring|move[sd]?|shift(?:s|ed)?|take|knock|put|set|offset|tweak|adjust|"
                r"send|go|come|bump(?:s|ed|ing)?")
_VERB_ON_AXIS = re.compile(
    rf"\b(?:(?P<plus>{_PLUS_VERBS})|(?P<minus>{_MINUS_VERBS})|(?P<plain>{_PLAIN_VERBS}))\s+(?:(?:it|things|everything|the\s+path)\s+)?"
    rf"(?:(?P<pre>up|down)\s+)?(?:(?:in|along|on)\s+)?{_AXIS_DET}{_AXIS_LETTER}{_AXIS_NOUN}"
    r"(?!\s+(?:is|are|was|do|does|did|would|not|u|you|so|dont|don't|cant|can't|isnt|isn't|r|wont|won't)\b)"
    r"(?:\s+(?P<part>up|down|higher|lower|plus|minus|positive|negative|\+|-)(?![\w'-]))?", re.IGNORECASE)
""""bump the z up", "drop the z height", "increase x", "raise z", "nudge the z up", "knock the z down"."""
_AXIS_THEN_SIGN = re.compile(
    rf"(?<![\w'-])(?:(?P<det>the|its|your)\s+)?{_AXIS_LETTER}{_AXIS_NOUN}\s+(?P<part>up|down|higher|lower|plus|minus|positive|negative)"
    r"(?![\w'-])(?!\s+(?:to|from|of|the|and|or)\b)", re.IGNORECASE)
""""z plus a little", "z up a touch", "the z down a hair", "x minus a bit" (not "x and y")."""
_SIGN_IN_AXIS = re.compile(
    rf"\b(?P<part>positive|negative|plus|minus|up|down|higher|lower)\s+(?:in|along|on)\s+{_AXIS_DET}{_AXIS_LETTER}{_AXIS_NOUN}",
    re.IGNORECASE)
""""offset it negative in z", "shift it positive in x", "up in z"."""
_MORE_AXIS = re.compile(
    rf"\b(?:(?P<plus>more|extra)|(?P<minus>less))\s+{_AXIS_LETTER}{_AXIS_NOUN}(?=\s*(?:$|[,.!?;]|please|pls|plz|thanks|now|\d|"
    r"(?:a\s+)?(?:bit|touch|tad|little|smidge|hair|notch)\b|on\b|in\b|across\b|over\b|for\b))", re.IGNORECASE)
""""more z please", "a bit less x"."""
_AXIS_STATE = re.compile(
    rf"\b(?:the|its|your)\s+{_AXIS_LETTER}{_AXIS_NOUN}(?:\s+(?:is|looks|seems|sits|was|feels)|\s*'s)\s+"
    r"(?P<deg>(?:(?:a\s+)?(?:bit|touch|tad|little|smidge|fair\s+bit|lot)|slightly|way|far|much|quite|really|very|still)\s+)?"
    r"(?:too\s+)?(?:(?P<low>low|small|short|little|under)|(?P<high>high|big|large|over|much))\b", re.IGNORECASE)
""""the z is a bit low" (raise it), "the x value is too big" (lower it): the state said, the other way wanted."""
_AMOUNT_TO_AXIS = re.compile(
    rf"\b(?:(?P<plus>add)|(?P<minus>take|subtract|knock|shave))\s+(?P<amount>(?:a\s+)?(?:bit|touch|tad|little|smidge|hair|"
    r"notch|couple\s+of\s+\w+|few\s+\w+)|some|\.?\d[\d.,]*\s*(?:mm|cm|m|in|inch|inches|millimet(?:er|re)s?|centimet(?:er|re)s?)?)\s+"
    rf"(?:(?P<to>to|onto)|off|from|away\s+from)\s+{_AXIS_DET}{_AXIS_LETTER}{_AXIS_NOUN}", re.IGNORECASE)
""""add 2 cm to z", "take a bit off the z height", "subtract a touch from y"."""
_SIGN = {"up": "+", "higher": "+", "plus": "+", "positive": "+", "+": "+",
         "down": "-", "lower": "-", "minus": "-", "negative": "-", "-": "-"}
_CUE = re.compile(r"(?<![\w.+'-])[xyz](?![\w'+-])", re.IGNORECASE)


def _way_on_axis(axis: str, verb_sign: str | None, part: str | None) -> str | None:
    """The direction word for a verb's sign and a sign word on an axis, or None when they
    disagree or say nothing (up/down say a way on z only)."""
    part_sign = None
    if part is not None:
        p = part.lower()
        if p in ("higher", "lower") and axis != "z":
            return None  # "x higher" says a height, not more x
        part_sign = _SIGN[p]
    if verb_sign is not None and part_sign is not None and verb_sign != part_sign:
        return None
    sign = verb_sign or part_sign
    return None if sign is None else WORDS[(axis, sign)]


def read_axis_words(text: str) -> tuple[str, str | None]:
    """(text with a technician's verb or sign word on an axis letter replaced by the direction
    word, a note) or (text, None)."""
    if _CUE.search(text) is None:
        return text, None  # no lone x, y or z: the cheap test first
    said: list[str] = []
    disagree: list[str] = []

    def verb_first(m: re.Match) -> str | None:
        sign = "+" if m.group("plus") else "-" if m.group("minus") else None
        if m.group("plain") and m.group("plain").lower().startswith("bump") and not (m.group("part") or m.group("pre")):
            sign = "+"  # "bump the z" alone is an increase
        part = m.group("part") or m.group("pre")
        meant = _way_on_axis(m.group("ax").lower(), sign, part)
        if meant is None:
            disagree.append(m.group(0))
            return None
        return f"go {meant}"

    def sign_after(m: re.Match) -> str | None:
        meant = _way_on_axis(m.group("ax").lower(), None, m.group("part"))
        return None if meant is None else f"go {meant}"

    def more_less(m: re.Match) -> str:
        return f"go {WORDS[(m.group('ax').lower(), '+' if m.group('plus') else '-')]}"

    def state(m: re.Match) -> str:
        meant = WORDS[(m.group("ax").lower(), "+" if m.group("low") else "-")]
        deg = (m.group("deg") or "").strip()
        deg = deg if deg.lower() in ("a bit", "a touch", "a tad", "a little", "slightly", "a fair bit", "a lot", "bit") else ""
        return f"go {meant} {deg}".strip()

    def amount(m: re.Match) -> str | None:
        meant = WORDS[(m.group("ax").lower(), "+" if m.group("plus") else "-")]
        if m.group("plus") and not m.group("to") or m.group("minus") and m.group("to"):
            return None  # "add 2 cm from z", "take 2 cm to z": no way said
        return f"go {meant} {m.group('amount')}"

    out = sub_saying(_AMOUNT_TO_AXIS, text, amount, said)
    out = sub_saying(_AXIS_STATE, out, state, said)
    out = sub_saying(_VERB_ON_AXIS, out, verb_first, said)
    if disagree:
        return text, None  # "raise the z down": the words disagree, the line stays as typed (and asks)
    out = sub_saying(_SIGN_IN_AXIS, out, sign_after, said)
    out = sub_saying(_AXIS_THEN_SIGN, out, sign_after, said)
    out = sub_saying(_MORE_AXIS, out, more_less, said)
    if not said:
        return text, None
    return out, "read an axis said by its letter: " + ", ".join(said)
