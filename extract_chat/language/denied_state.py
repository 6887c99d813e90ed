"""One state denied and its opposite said: "it's not too low, it's too high" is "it's too high".

Why: every blind set since round 11 had such lines ("it is not too slow, it is too fast", "it's not
far from the apple, it's too close", "it's not too far forward, it's too far back"), and the rules
saw both ways on one axis and asked, every time; the learned reader, which does not read "not",
offered the denied way on all three of set 12's. The line is plain to a person: the second clause
says what is wrong, the first only rules out the other reading. So the denied clause is left out,
and the complaint that is left is read as any complaint is ("too high": lower).

Only when the denial comes first and the second clause says a state of its own: "not too fast, but not too slow
either" (two limits) is left to the rules. The two states may be of two axes (round 20, val20: "it's not too low, it's
too fast" asked; the height is ruled fine, the speed is what is wrong), but never the same end twice ("it's not too
fast, it's too fast" is left alone). An object named in the denied
clause goes with the said one ("it isn't too far from the cup, it's too close" is "it's too close to
the cup"), since leaving the clause out would otherwise drop it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.axis_ends import ENDS

_ENDS = ENDS
_STATE = r"(?:far\s+)?(?:to\s+the\s+)?(?:low|high|slow|fast|quick|close|near|far|left|right|forward|back)"
_SUBJECT = r"(?:it'?s|it\s+is|its|it\s+was|it|the\s+\w+(?:'s|\s+is)?)?"
_DENIED_THEN_SAID = re.compile(
    rf"^(?P<pre>(?:[^,;.]*?[,;.]\s*|(?:honestly|frankly|well|so|ok|okay|no|nah|um+|hmm+|actually)\s+)?)(?P<denied>{_SUBJECT}\s*(?:not|isn'?t|is\s+not|'s\s+not|ain'?t|wasn'?t)\s+"
    rf"(?:(?:too|so|that|very)\s+)?(?P<a>{_STATE})\b(?P<rest>[^,;.]*?))\s*(?:,|;|\.|\bbut\b|-)\s*(?:but\s+|rather\s+|"
    rf"actually\s+|instead\s+)*(?P<said>{_SUBJECT}\s*(?:(?:way|much|far|a\s+bit|a\s+little|slightly)\s+)?too\s+"
    rf"(?P<b>{_STATE})\b.*)$",
    re.IGNORECASE,
)


_SAID_THEN_DENIED = re.compile(
    rf"^(?P<said>{_SUBJECT}\s*(?:(?:way|much|far|a\s+bit|a\s+little|slightly)\s+)?too\s+(?P<b>{_STATE})\b[^,;.]*?)\s*[,;.]\s*"
    rf"(?:but\s+|and\s+)?(?:it'?s\s+|it\s+is\s+|its\s+)?not\s+(?:too|so)\s+(?P<a>{_STATE})\b[^,;.!?]*[.!]*\s*$",
    re.IGNORECASE,
)
"""Round 20 (set 20, after its measurement): the state said, then its other end denied ("it's too far from the water
jug, not too close" asked; "it's too high, not too slow" also went FASTER): the denial only rules out another reading,
as when it comes first."""


_ADDRESS_BETWEEN = re.compile(r",\s*(?:bro|bruv|mate|man|dude|pal|buddy|love|hun|boss|chief|fam|sis|my\s+friend)\s*,",
                              re.IGNORECASE)
"""A word of address between the two clauses ("it's not too slow, bro, it's too fast": set 17, after its measurement,
asked "opposites")."""


def _end(state: str) -> tuple[str, int]:
    return _ENDS[state.lower().split()[-1]]  # "far left" is left, "to the right" right


_UNREACHED = re.compile(
    r"\b(?P<subject>it|the\s+arm|this\s+arm|the\s+robot|this\s+thing)\s+(?:just\s+|still\s+)?"
    r"(?:(?:do|does|did|wo|would)n'?t|dont|wont|never|will\s+not|does\s+not)\s+"
    r"(?:go|goes|get|gets|move|moves|come|comes)\s+any\s+(?P<more>faster|quicker|slower|higher|lower|closer|nearer|"
    r"further|farther)\b(?:\s+(?P<prep>to|from)\b)?(?P<than>\s+than\b[^,;.!?]*)?",
    re.IGNORECASE)
"""A comparative the motion will not reach, said of it: "it don't go no faster than a snail" (read "any" first,
`dialect_words`) complains that it is too slow; "it never gets any closer to the bowl" that it is too far from it.
Round 22 (val22): the rules read "faster" negated beside "speed it up" and asked, or refused a limit. Not "can't go any
higher": what it cannot do is a remark (test_weak_parts), not a complaint of where it is."""
_REACHED_END = {"faster": "slow", "quicker": "slow", "slower": "fast", "higher": "low", "lower": "high",
                "closer": "far", "nearer": "far", "further": "close", "farther": "close"}


def _read_unreached(text: str) -> tuple[str, str | None]:
    m = _UNREACHED.search(text)
    if m is None:
        return text, None
    end = _REACHED_END[m.group("more").lower()]
    prep = {"far": " from", "close": " to"}.get(end, "") if m.group("prep") else ""
    rest = text[m.end():]
    if end in ("slow", "fast"):
        # a factor on "it" after the complaint is the speed's ("..., so double it"): the speed-pronoun reader ran before
        # this complaint existed (val22: "it don't go no faster than half what it should, so double it" lost its 2)
        rest = re.sub(r"\b(double|triple|treble)\s+it\b" if end == "slow" else r"\b(halve)\s+it\b", r"\1 the speed", rest,
                      flags=re.IGNORECASE)
    out = f"{text[:m.start()]}it's too {end}{prep}{rest}"
    return out, f"read {m.group(0).strip()!r} as the state complained of: 'it's too {end}{prep}'"


def read_denied_state(text: str, object_names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with its denied state left out, a note), or (text, None) when it is not of that shape."""
    text, unreached = _read_unreached(text)
    if unreached is not None:
        return text, unreached
    m = _DENIED_THEN_SAID.match(_ADDRESS_BETWEEN.sub(",", text.strip()))
    if m is None:
        after = _SAID_THEN_DENIED.match(text.strip())
        if after is None:
            return text, None
        (axis_a, sign_a), (axis_b, sign_b) = _end(after.group("a")), _end(after.group("b"))
        if axis_a == axis_b and sign_a == sign_b:
            return text, None
        out = after.group("said").strip()
        return out, f"read {text.strip()!r} as {out!r}: the denial after it only rules out another reading"
    (axis_a, sign_a), (axis_b, sign_b) = _end(m.group("a")), _end(m.group("b"))
    if axis_a == axis_b and sign_a == sign_b:
        return text, None
    said = m.group("said").strip()
    if re.search(r"\b(?:not|n't|never)\b", said, re.IGNORECASE):
        return text, None  # "..., it's not too fast either": two limits, no request
    low_said = said.lower()
    named = [n for n in object_names if re.search(rf"\b{re.escape(n.lower())}\b", m.group("rest").lower())]
    if axis_b == "distance" and len(named) == 1 and not any(
            re.search(rf"\b{re.escape(n.lower())}\b", low_said) for n in object_names):
        obj = named[0]
        if re.search(r"\b(?:from|to|of)\s+it\b", said, re.IGNORECASE):
            said = re.sub(r"\b(from|to|of)\s+it\b", rf"\1 the {obj}", said, count=1, flags=re.IGNORECASE)
        else:
            said = f"{said.rstrip(' .!')} {'from' if sign_b > 0 else 'to'} the {obj}"
    out = f"{m.group('pre')}{said}".strip()
    ruled = "only rules out the other way" if axis_a == axis_b else "says what is fine"
    return out, (f"read {text.strip()!r} as {out!r}: {m.group('denied').strip()!r} {ruled}; "
                 f"the state said is what changes")
