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
from extract_chat.language.speed_talk import speed_idiom_side

SUPPORT_WORDS = ("table", "tabletop", "table top", "floor", "ground", "surface", "counter", "worktop")
"""What the arm works over: no scene object, so no speed near it can be set."""

_PLACE = (r"(?:near|nearer\s+to|close\s+to|closer\s+to|by|around|round|at|past|next\s+to|beside|over|above|"
          r"(?:when|as|once|while)\s+(?:you(?:'re|\s+are)?\s+|it(?:'s|\s+is)?\s+)?(?:get(?:s|ting)?\s+|come(?:s)?\s+|"
          r"(?:is|are)\s+)?(?:close|closer|near|nearer)(?:\s+to)?|"
          r"(?:when|as|before)\s+(?:you\s+|it\s+)?(?:approach|reach|pass|get\s+to)(?:es|ing|s)?|"
          r"approaching|passing|reaching)")


_JOINER = re.compile(r"[,;:]|\b(?:and|then|but|also|plus)\b")
_THAN = re.compile(r"\bthan\s+(?:a|an|some|any)\s.*$")
_SPEED_WORD = re.compile(r"\b(?:slow\w*|fast\w*|quick\w*|speed\w*|pace|rush\w*|hurr\w*|brake\w*|tempo|gentl\w*|"
                         r"eas(?:e|y|ier)|faster|slower|zoom\w*|crawl\w*|race\w*|racing|dawdl\w*|plod\w*|amble\w*|whizz\w*|zip(?:s|ping|py)?)\b")

_MOVE_WORD = re.compile(r"\b(?:up|down|higher|lower|raise|lift|drop|left|right|forwards?|backwards?|back)\b")
"""A move along an axis ("go up 2 cm coming up to the bowl"): an approach beside it is where, as
beside a speed (it moved up AND closer to the bowl: a wrong feature)."""
_COMPARATIVE = re.compile(r"\b(?:closer|nearer)\b")
_JOINED = re.compile(r"\b(?:then|and|also|plus|after\s+that)\b")
_DISTANCE_WORD = re.compile(r"\b(?:closer|nearer|further|farther|away|clear|room|space|distance|gap)\b")


def _said_as(name: str, object_names: Sequence[str]) -> tuple[str, ...]:
    """How a name is said: whole, or by its head when no other name has that head ("the jug" for the water jug; round
    19's sweep: "as it passes the jug, slower" slowed the whole motion). A support word is said whole ("top speed" is no
    table top)."""
    low = name.lower()
    head = low.split()[-1] if low.split() else low
    if head == low or name in SUPPORT_WORDS or sum(1 for n in object_names if n.lower().split()[-1:] == [head]) != 1:
        return (low,)
    return (low, head)


def speed_place(text: str, object_names: Sequence[str]) -> str | None:
    """The object (or support word) a speed request is tied to ("slower near the mouth":
    "mouth"), or None. Only within the clause that says the speed: in "slower, and closer to
    the table" the table belongs to a change of its own."""
    low = " ".join(text.lower().split())
    # round 14: what a comparison likens the speed to is no place ("slower than a saturday queue at my counter, speed
    # it up" was refused: the speed tied to the counter)
    clauses = [_THAN.sub("", c) for c in _JOINER.split(low)]
    for i, clause in enumerate(clauses):
        if not _SPEED_WORD.search(clause):
            continue
        # a clause that only says where, just before or after it, is its place too: "by her mouth, go slower"
        beside = [c for c in (clauses[i - 1] if i else "", clauses[i + 1] if i + 1 < len(clauses) else "")
                  if c.strip() and not _SPEED_WORD.search(c)]
        for name in object_names:
            where = (rf"{_PLACE}\s+(?:the\s+|my\s+|your\s+|his\s+|her\s+|their\s+)?"
                     rf"(?:{'|'.join(re.escape(n) for n in _said_as(name, object_names))})\b")
            if compiled(rf"\b{where}").search(clause) or any(compiled(rf"^\s*{where}\s*$").match(c) for c in beside):
                return name
    return None


_PATH_PART = (r"(?:(?:the|that|this|its|a)\s+)(?:(?:final|last|end|first|early|next|short|little|whole|tricky|slow|fast|"
              r"quick)\s+)*(?:bit|part|stretch|section|segment|leg|portion|piece|stage|phase|approach|run|pass|"
              r"patch|length|chunk|end\s+part|home\s+stretch)(?:\s+of\s+(?:the\s+)?(?:path|motion|move|movement|run|way))?")
_AT_THING = (r"(?:(?:where|when)\s+(?:it|you)\s+(?:passes|pass|goes|go|gets|get|comes|come)\s+(?:past|by|near|close\s+to|to)?|"
             r"(?:that\s+(?:goes|passes|runs)\s+)?(?:by|near|past|around|round|at|beside|next\s+to|close\s+to|to|towards?|"
             r"into|up\s+to|over|alongside))\s+(?:the|her|his|their|my|your)\s+")


def path_parts_at_objects(low: str, object_names: Sequence[str]) -> list[tuple[int, int, str]]:
    """(start, end, object) of each part of the path said by a scene object ("the final bit by her
    mouth", "the stretch by the cup", "the part where it passes the bowl") in `low` (lower case).

    Why: such a part is where the object is, so a speed said of it is the speed near that object,
    not a speed over time ("slow the final bit" alone is, and stays refused), and its noun ("the
    stretch") is no object missing from the scene."""
    out = []
    for name in object_names:
        said = "|".join(dict.fromkeys(re.escape(n) for n in (name.lower(), name.lower().split()[-1])))
        pattern = compiled(rf"\b{_PATH_PART}\s+{_AT_THING}(?:{said})\b")
        out.extend((m.start(), m.end(), name) for m in pattern.finditer(low))
    return out


_APPROACH_CUES = ("com", "head", "getting", "gets", "nearing", "closing", "way", "approach", "moving", "moves",
                  "reach", "drawing", "going", "goes", "toward")
_APPROACH = (
    r"(?:(?:as|when|while|once|where)\s+(?:it(?:'s|\s+is)?|you(?:'re|\s+are)?|the\s+arm(?:'s|\s+is)?)\s+"
    r"(?:com(?:e|es|ing)|head(?:s|ing)?|mov(?:e|es|ing)|go(?:es|ing)?|get(?:s|ting)?)"
    r"|coming|heading|moving|going|getting)"
    r"(?:\s+(?:up|in|over|down|back|across|round|around))?"
    r"\s+(?:to|towards?|into|in\s+to|up\s+to|for|close\s+to|closer\s+to|near(?:er)?(?:\s+to)?)"
    r"|(?:as\s+(?:it|you)\s+)?(?:nearing|reaching|approach(?:es|ing)?|closing\s+in\s+on|drawing\s+near(?:\s+to)?)"
    r"|(?:on|in|during)\s+(?:the|its|the\s+arm's|her|his)\s+(?:way|approach|run)(?:\s+(?:up|in|over|down|across))?"
    r"\s+(?:to|towards?|into|in\s+to|up\s+to)"
    # round 23 (val23): a comparative of speed and "towards" the thing ("slower towards her mouth") also moved closer
    r"|(?<=\bslower\s)towards?|(?<=\bfaster\s)towards?|(?<=\bquicker\s)towards?|(?<=\bslowly\s)towards?"
    r"|(?<=\bgentler\s)towards?|(?<=\bsofter\s)towards?|(?<=\bcalmer\s)towards?")
"""A motion towards a thing said as a stretch of the path: "coming up to her mouth", "as it
comes in towards the bowl", "heading for the cup", "on the way up to the jug", "slower towards her mouth"."""
_DET = r"(?:the|her|his|their|my|your|its|that)\s+"


def read_approach_place(text: str, object_names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with an approach to a scene object said as "near" it, a note) or (text, None),
    in a line that says a speed ("half speed coming up to her mouth").

    Why: the approach there is where the speed applies, not a request to come closer. Cut at
    its participle, "coming up to her mouth" was a change of its own and moved the path INTO
    the mouth while slowing everywhere (a wrong feature). Said as "near the mouth" it is the
    speed near the mouth, the feature the line asks for. A line without a speed word is left
    as it is ("keep coming up to the bowl" is about distance)."""
    low = text.lower()
    if not object_names or not any(c in low for c in _APPROACH_CUES) or not (_SPEED_WORD.search(low)
                                                                             or _MOVE_WORD.search(low)):
        return text, None
    said = "|".join(dict.fromkeys(p for n in object_names for p in (re.escape(n.lower()), re.escape(n.lower().split()[-1]))))
    pattern = compiled(rf"\b(?:{_APPROACH})\s+(?P<det>{_DET})?(?P<obj>{said})\b", re.IGNORECASE)
    hits = list(pattern.finditer(text))
    if len(hits) != 1:
        return text, None
    hit = hits[0]
    rest = text[:hit.start()] + text[hit.end():]
    speed = _SPEED_WORD.search(rest.lower()) is not None
    if not speed and not (_MOVE_WORD.search(rest.lower()) and not _DISTANCE_WORD.search(rest.lower())
                          and not _JOINED.search(rest.lower()) and not _COMPARATIVE.search(hit.group(0).lower())):
        # "go up, then keep coming up to the bowl", "lower, going nearer the box": two changes
        return text, None  # the speed word was inside the approach ("as it speeds up to the bowl")
    plain = f"near {hit.group('det') or 'the '}{hit.group('obj')}"
    out = text[:hit.start()] + plain + text[hit.end():]
    return out, f"read {hit.group(0)!r} as the place of the {'speed' if speed else 'move'}: {plain!r}"


_STRETCH_CUES = ("getting", "going", "coming", "heading", "moving", "swinging", "travel", "making", "reaching",
                 "passing", "approaching", "nearing", "to reach", "to get")
"""Words one of which a stretch of the path said by a participle holds (the cheap test first)."""
_STRETCH = (r"(?P<verb>(?:getting|going|coming|heading|moving|swinging|travel+ing|making\s+its\s+way)\s+"
            r"(?:(?:up|over|down|back|out)\s+)?(?:to|towards?|past|by|round|around|into|near|over)|"
            r"reaching|passing|approaching|nearing|"
            # (round 16: the infinitive, "the spoon is too slow to reach the mouth" also went CLOSER)
            r"to\s+reach|to\s+get\s+(?:to|near))\s+(?P<det>the|his|her|their|my|your|its)\s+")
_MANNER_STRETCH = (r"(?P<verb>(?:rush|race|zoom|hurtle|speed|charge|whizz|whiz|barrel|career|crawl|creep|dawdle|plod|trundle|"
                   r"lumber|dither|amble|mosey|hurry|dash|bomb|fly)(?:s|es|ing|ed)?|flies|flew|tearing|tears)\s+"
                   r"(?:(?P<particle>up|in|over|down|along|back|right|straight|all\s+the\s+way)\s+)?(?:to|towards?|past|by|into|at|near|"
                   r"round|around|up\s+to)\s+(?P<det>the|his|her|their|my|your|its)\s+")
"""asks10: a manner of moving said with its way to a thing ("it's rushing towards the apple", "it crawls up to the
bowl", "it races past the cup"): the speed of that stretch of the path. Cut between the verb and its "towards", the
place was a part of its own and moved the path CLOSER ("its rushing towards the apple, stay further off")."""
_MANNER_SUBJECT = re.compile(r"\b(?:it|it'?s|it\s+is|its|it\s+keeps|it\s+always|the\s+(?:arm|robot|spoon|gripper|motion)"
                             r"(?:'s|\s+is|\s+keeps)?)\s+(?:(?:\w+ly|always|just|still|kind\s+of|kinda|sort\s+of)\s+)?$")
"""Only said of the arm, as what it does: an order ("hurry to the cup") is left to the other readers."""
_MANNER_CUES = ("rush", "rac", "zoom", "hurtl", "speed", "charg", "whiz", "barrel", "career", "crawl", "creep", "dawdl",
                "plod", "trundl", "lumber", "dither", "ambl", "mosey", "hurr", "dash", "bomb", "fl", "tear")
_STRETCH_HEAD = re.compile(rf"\s+{_STRETCH}", re.IGNORECASE)
"""The stretch up to the thing, compiled once: a line without it needs no pattern of its scene's names (a
LaTTe run has new names on nearly every sample)."""
_MANNER_HEAD = re.compile(rf"\b{_MANNER_STRETCH}", re.IGNORECASE)
"""The manner and its way up to the thing, compiled once (as `_STRETCH_HEAD`)."""
_NOT_BEFORE_STRETCH = re.compile(r"(?:^|\s)(?:before|after|when|while|whilst|until|till|on|by|from|without|of|for|"
                                 r"keep|keeps|kept|stop|stops|start|starts|avoid|avoids|quit|try|trying)$")
_CLAUSE_END = re.compile(r"[,;:.!?]|\b(?:and|but|then|so|because|cause|cos)\b")


def read_speed_stretch(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with a stretch of the path said by a participle put as 'when passing', a note), or
    (text, None).

    Why: a speed said of the time it takes to get somewhere ("way too slow getting to his mouth",
    "it takes ages getting past the jug", "too quick reaching the bowl") is the speed near that
    object. The clause splitter cut the participle off as a part of its own, and "getting to his
    mouth" moved the path CLOSER beside the speed change. Only right after a speed word of the same
    clause (no comma between: "it's slow, getting close to the cup" stays two parts), and never
    after a word that makes the participle a time or an object of its own ("slow down before
    reaching the cup", "keep going past the cup")."""
    low = text.lower()
    if not names:
        return text, None
    said = sorted({w for n in names if n.strip() for w in (n.lower(), n.lower().split()[-1])}, key=len, reverse=True)
    if any(c in low for c in _MANNER_CUES) and _MANNER_HEAD.search(text) is not None:
        manner = compiled(rf"\b{_MANNER_STRETCH}(?P<obj>{'|'.join(re.escape(w) for w in said)})\b", re.IGNORECASE)
        m = manner.search(text)
        if m is not None and _MANNER_SUBJECT.search(low[:m.start()]):
            up = " up" if (m.group("particle") or "").lower() == "up" and m.group("verb").lower().startswith(("speed", "hurr")) else ""
            # round 15: "could it speed up around the bowl?" lost its "up" ("speed when passing the bowl" asked)
            plain = f"{m.group('verb')}{up} when passing {m.group('det')} {m.group('obj')}"
            return (text[:m.start()] + plain + text[m.end():],
                    f"read {m.group(0).strip()!r} as {plain!r}: the stretch of the path the speed is said of")
    if not any(c in low for c in _STRETCH_CUES) or _STRETCH_HEAD.search(text) is None:
        return text, None  # every match below starts so: no scene pattern to build for this line
    pattern = compiled(rf"\s+{_STRETCH}(?P<obj>{'|'.join(re.escape(w) for w in said)})\b", re.IGNORECASE)
    for m in pattern.finditer(text):
        before = low[:m.start()]
        ends = [e.end() for e in _CLAUSE_END.finditer(before)]
        clause = before[ends[-1] if ends else 0:]
        if _NOT_BEFORE_STRETCH.search(clause) or not clause.strip():
            continue
        if not _SPEED_WORD.search(clause) and not speed_idiom_side(clause) != 0:
            continue
        plain = f" when passing {m.group('det')} {m.group('obj')}"
        return (text[:m.start()] + plain + text[m.end():],
                f"read {m.group(0).strip()!r} as {plain.strip()!r}: the stretch of the path the speed is said of")
    return text, None


_NO_SUDDEN = re.compile(
    r"\b(?:no|not\s+any|without)\s+(?:more\s+)?(?:sudden|quick|fast|jerky|rapid|abrupt|hasty|hurried|jarring|violent)\s+"
    r"(?:moves|movements|motions|jerks|jolts|lunges|swings|turns)\s+(?=(?:near|by|around|round|past|beside|next\s+to|close\s+to)"
    r"\s+(?:the\s+|her\s+|his\s+)?[a-z])", re.IGNORECASE)


def read_no_sudden_moves(text: str) -> tuple[str, str | None]:
    """(the line with "no sudden moves near the X" read as "slower near the X", a note), or (text, None).

    Round 20's note: "no sudden moves near the jug" also went FURTHER from the jug ("no ... near" read as "not near").
    Quick moves ruled out at a place ask for slowness there; the place is only where."""
    m = _NO_SUDDEN.search(text)
    if m is None:
        return text, None
    out = text[:m.start()] + "slower " + text[m.end():]
    return out, f"read {m.group(0).strip()!r} as 'slower': quick moves ruled out where they are said"
