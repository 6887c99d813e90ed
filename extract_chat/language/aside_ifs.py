"""The "if"s that set no condition on the path: asides around a request (scope11).

Why: the scope check refuses every "if" it cannot show to be polite (`unsupported`,
"conditional"), and people hang an "if" on many things that are no rule for the arm:
- an apology or excuse for their own words: "sorry if this is a dumb question, but ...",
  "forgive me if that sounds picky";
- the hearer's ability or leave, in any spelling: "if ye can", "if u dont mind", "if
  you're able", "if that's not asking too much";
- a consequence that is the reason for the request, said as a statement with its own
  subject: "keep off the tuning fork, it rings if touched", "faster, my boss will kill me
  if it takes this long", "the kids get restless if it drags".
Each was refused as "cannot follow conditions", though the request beside it is one the
features make. A real rule keeps its "if": one that opens its clause ("if it gets near
the cup, slow down"), one hung on an order or a modal ("slow down if the bowl is full",
"it should go faster if ..."), and any whose words point another way than the rest of
the line ("careful, she screams if it goes faster" beside no speed request stays refused).

`aside_if_starts` finds them; `blank_aside_ifs` blanks their "if" (same length, so the
starts of the other cues stay) before `unsupported.find_unsupported` reads the text.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.polarity import read_polarity

_IF = re.compile(r"\bif\b")
_BOUNDARY = re.compile(r"[,;:.!?]|\s-\s|\b(?:but|so|because|cos|cause|coz|and|then|or)\b")
"""Where a clause ends: punctuation or a joiner (the aside is the clause its "if" is in)."""

_APOLOGY = re.compile(
    r"(?:^|\b)(?:(?:i'?m|im|i\s+am|so|very|really|terribly|awfully|truly)\s+)*(?:sorry|apologies|forgive\s+me|pardon\s+me|"
    r"excuse\s+me|my\s+bad|no\s+offen[cs]e|bear\s+with\s+me|don'?t\s+laugh|dont\s+laugh|don'?t\s+judge(?:\s+me)?)"
    r"(?:\s+(?:in\s+advance|though|mate|guys|all))?\s*$")
"""The host of an "if" that excuses the speaker's own words ("sorry if", "forgive me if")."""

_YOU = r"(?:you|u|ya|ye|yah|yea|youse|yous|y'?all|thee)"
_LEAVE = re.compile(
    r"^\s*(?:" + _YOU + r"\s+(?:can|could|are\s+able|can\s+manage|could\s+manage|manage|don'?t\s+mind|dont\s+mind|do\s+not\s+mind|"
    r"wouldn'?t\s+mind|would\s+not\s+mind|would|will|please|like|want|wish|have\s+(?:a\s+)?(?:time|minute|moment|second|sec|"
    r"chance)|get\s+(?:a\s+)?(?:chance|moment|minute|sec))|(?:you'?re|youre|ur|you\s+are|ye\s+are|yer)\s+able|"
    r"(?:it'?s|its|that'?s|thats|it\s+is|that\s+is)\s+not\s+(?:asking\s+too\s+much|too\s+much\s+(?:to\s+ask|trouble|bother))|"
    r"not\s+too\s+much\s+(?:to\s+ask|trouble|bother)|at\s+all|poss(?:ible)?|feasible|doable)\b(?:\s+(?:do\s+it|manage\s+it|"
    r"please|pls|thanks|mate|at\s+all))*\s*$")
"""The whole clause after a polite "if": the hearer's ability or leave ("if ye can", "if u dont mind")."""

_SUBJECT = re.compile(
    r"^(?:(?:oh|well|honestly|seriously|also|plus|like|and)\s+)*(?:it|it'?ll|itll|it\s+will|it'?d|he|he'?ll|she|she'?ll|they|"
    r"they'?ll|i|i'?ll|ill|we|we'?ll|people|everyone|everybody|someone|somebody|nobody|"
    r"(?:the|my|our|your|his|her|their|this|that|these|those)\s+[a-z']+(?:\s+[a-z']+)?)\s+[a-z']+")
"""A clause that starts with its own subject and verb: a statement, not an order ("it rings", "my boss will")."""
_ASKING_HOST = re.compile(
    r"\b(?:should|shouldn'?t|must|mustn'?t|could|can|would|'d|ought|needs?\s+to|has\s+to|have\s+to|want|wants|wanted|"
    r"need|needs|prefer|prefers|like|likes|wish|please|pls|make|let|try)\b")
"""A host that asks for the act ("it should slow down if ...", "i want it slower if ..."): its "if" is a rule."""


def _signs(text: str, names: Sequence[str]) -> set[tuple[str, int]]:
    return {(axis, e.sign) for axis, e in read_polarity(text, names).items() if e.sign}


def aside_if_starts(low: str, names: Sequence[str] = ()) -> list[int]:
    """Where an "if" in `low` (lower-cased, spaces normalised) sets no condition on the path."""
    out: list[int] = []
    for m in _IF.finditer(low):
        before = [b.end() for b in _BOUNDARY.finditer(low, 0, m.start())]
        start = before[-1] if before else 0
        after = _BOUNDARY.search(low, m.end())
        end = after.start() if after else len(low)
        host, clause = low[start:m.start()].strip(), low[m.end():end].strip()
        if _LEAVE.match(clause):
            out.append(m.start())  # "a touch higher if ye can", "if u dont mind, lower": leave asked
            continue
        if not host:
            continue  # "if it gets near the cup, slow down": the "if" opens its clause, a rule
        rest = f"{low[:start]} , {low[end:]}"
        wanted = _signs(rest, names)
        if not wanted:
            continue  # nothing else asked: the "if" may be the request's own condition
        apology = bool(_APOLOGY.search(host))
        consequence = bool(_SUBJECT.match(host)) and not _ASKING_HOST.search(host)
        if not (apology or consequence):
            continue
        if not _signs(f"{host} if {clause}", names) <= wanted:
            continue  # its words point another way than the request: refused as before
        out.append(m.start())
    return out


def blank_aside_ifs(text: str, names: Sequence[str] = ()) -> str:
    """`text` with the "if" of every aside blanked ("~~", same length; found in its lower case)."""
    low = text.lower()
    if "if" not in low or len(low) != len(text):
        return text
    for s in aside_if_starts(low, names):
        text = f"{text[:s]}~~{text[s + 2:]}"
    return text
