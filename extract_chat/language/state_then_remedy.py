"""How it is, then what to do: "dead slow, quicker" is "quicker".

Why: round 13's validation set had "dead slwo our kid, quikcer", "betam slwo, faster plz", "proper slow
this, quicker, and a tad to the left" and "boy this thing slow for so, make it go faster": a bare state
("slow", with no "too" and no "it's") then its remedy. The rules read a bare "slow" as the order "go
slow", saw it beside "quicker" and asked which way (opposites). A person reads the first clause as the
complaint and the comparative as the order. So where a clause holds only a bare state word and a later
clause the comparative of the OTHER end of that axis, the state's clause is left out (and said).

Only the two ends of one axis (slow/fast, low/high, close/far), only a state word not in a comparative
("slower, faster" is two orders), with no negation in its clause ("not slow, faster" is left to the
rules), and only when the state's clause has no other direction word.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.axis_ends import ENDS
from extract_chat.language.intensity import _UNITS_WORDS

_STATE = {word: end for word, end in ENDS.items() if end[0] in ("speed", "height", "distance")}
"""Only the axes with a comparative remedy below: "left" and "back" are orders, not states, in a bare clause."""
_REMEDY = {"faster": ("speed", 1), "quicker": ("speed", 1), "slower": ("speed", -1), "higher": ("height", 1),
           "lower": ("height", -1), "closer": ("distance", -1), "nearer": ("distance", -1), "further": ("distance", 1),
           "farther": ("distance", 1)}
_REMEDY_PHRASES = (
    (re.compile(r"\b(?:speed\s+(?:it\s+|things\s+)?up|hurry(?:\s+(?:it|things))?(?:\s+up)?|quicken|pick\s+up\s+(?:the\s+)?(?:speed|pace))\b"),
     ("speed", 1)),
    (re.compile(r"\b(?:slow\s+(?:it\s+|things\s+)?down|ease\s+(?:it\s+)?off|calm\s+(?:it\s+)?down)\b"), ("speed", -1)),
    (re.compile(r"\b(?:(?:bring|move|put|take|get)\s+it\s+down|lower\s+it|drop\s+it)\b"), ("height", -1)),
    (re.compile(r"\b(?:(?:bring|move|put|take|get)\s+it\s+up|raise\s+it|lift\s+it)\b"), ("height", 1)),
)
"""Round 15: a remedy said as a verb ("wicked slow, the soup's getting cold, speed it up"; "very high, bring it
down"): the line asked which way (opposites), as with a comparative before round 15."""
_DIRECTION = re.compile(r"\b(?:up|down|left|right|forwards?|backwards?|away|towards?|raise|drop|lift|speed\s+up|"
                        r"slow\s+down|hurry|rush|" + "|".join((*_STATE, *_REMEDY)) + r")\b")
_NEGATION = re.compile(r"\b(?:not|no|never|nothing|isn'?t|wasn'?t|don'?t|doesn'?t|without)\b|n't\b")
_CLAUSE = re.compile(r"[^,;.!?]+[,;.!?]*")
_DASH = re.compile(r"\s+[-\u2013\u2014]+\s+")


def _names_an_object(low: str, object_names: Sequence[str]) -> bool:
    """Whether a lower-cased clause names a scene object by its whole name."""
    return any(re.search(rf"\b{re.escape(n.lower())}\b", low) for n in object_names)


def _words(clause: str) -> list[str]:
    return re.findall(r"[a-z']+", clause.lower())


_PLACE = re.compile(r"\b(?:near|by|past|around|round|at|over|under|beside|next|there|here|when|where|while|time|"
                    r"start\w*|begin\w*|first|initially|early|then|later|after|before|end\w*|finish\w*)\b")
"""A state said of a place or a moment ("slow near the cup, faster after it", "start off slow, then pick up the
pace": a speed profile, refused) is no complaint about the whole motion."""
_WHILE_IT_MOVES = re.compile(r"\bwhile\s+(?:it\s+(?:is\s+)?|it'?s\s+)?(?:mov|run|go|travel)\w*")
"""The whole motion's time ("slow enough to paint a whole fascia while it moves, faster"; round 19, val19: it asked):
no moment of the path."""


_COUNTED = re.compile(r"\d|\b(?:" + "|".join((*_UNITS_WORDS[1:11], "first", "second", "third", "firstly", "secondly")) + r")\b")
"""A first clause that counts ("one, it's high. two, it's high. lower it"): a point of a list, no greeting."""


def read_state_then_remedy(text: str, object_names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line without its bare state clause, a note), or (text, None). A dash between spaces ends a clause too
    (round 19's sweep: "really low - lift it" asked)."""
    clauses = [c for c in _CLAUSE.findall(_DASH.sub(", ", text)) if c.strip(" ,;.!?")]
    if len(clauses) > 2 and len(_words(clauses[0])) <= 2 and not _DIRECTION.search(clauses[0].lower()) \
            and not _NEGATION.search(clauses[0].lower()) and not _names_an_object(clauses[0].lower(), object_names) \
            and not _COUNTED.search(clauses[0].lower()):
        clauses = clauses[1:]  # round 23 (val23): a greeting or an address first ("bey, this thing moving slow, faster")
    if len(clauses) < 2:
        return text, None
    first = clauses[0]
    states = [w for w in _words(first) if w in _STATE]
    low = first.lower()
    if len(states) != 1 or _NEGATION.search(low) or len(_DIRECTION.findall(low)) != 1 or _PLACE.search(_WHILE_IT_MOVES.sub(" ", low)) \
            or _names_an_object(low, object_names):
        return text, None
    if re.search(r"\b(?:too|so|way|much|far)\s+(?:\w+\s+)?" + states[0], first.lower()):
        return text, None  # "too slow" / "so slow": the complaint frames read it already
    if re.search(rf"\b{states[0]}\s+(?:down|up|it|things|everything|for)\b", low):
        return text, None  # round 15: "slow down for 3 seconds, then speed up" is an order (a profile), no state
        # ("proper slow this, quicker" is Yorkshire's "this is proper slow": "this" after it stays a state)
    axis, sign = _STATE[states[0]]
    rest = "".join(clauses[1:])
    low_rest = rest.lower()
    found = [(m.start(), _REMEDY[m.group(0)]) for m in re.finditer(r"[a-z']+", low_rest) if m.group(0) in _REMEDY]
    found += [(m.start(), end) for pattern, end in _REMEDY_PHRASES for m in pattern.finditer(low_rest)]
    remedies = [end for _, end in sorted(found, key=lambda f: f[0])]
    if not remedies or remedies[0] != (axis, -sign) or _NEGATION.search(clauses[1].lower()):
        return text, None
    out = rest.strip(" ,;")
    return out, f"read {first.strip(' ,;.!?')!r} as how it is now, and {out!r} as the change asked"


_REACTION = re.compile(
    r"^\s*(?:(?:oh|well|so|look|see|hmm+|ah)[,\s]+)?"
    r"(?:he|she|they|grandma|granny|grandad|grandpa|nan|mum|mom|dad|(?:the|my|our|his|her)\s+(?:patient|child|kid|baby|"
    r"client|resident|son|daughter|mum|mom|dad|father|mother|husband|wife|gran|nan|grandma|grandad|old\s+man|"
    r"old\s+lady|lady|man|woman|boy|girl))"
    r"\s+(?:(?:keeps|kept|is|was|just|always)\s+)?"
    r"(?:lean|leans|leaned|leant|leaning|pull|pulls|pulled|pulling|flinch|flinches|flinched|flinching|back|backs|backed|"
    r"backing|shy|shies|shied|turn|turns|turned|turning|jerk|jerks|jerked|recoil|recoils|recoiled|draw|draws|drew|"
    r"shrink|shrinks|shrank|move|moves|moved|lurch|lurches|lurched)"
    r"\s+(?:(?:right|a\s+bit|a\s+little|slightly|sharply)\s+)?(?:away|back|off)"
    r"(?:\s+from\s+(?:it|the\s+\w+|that|this))?(?:\s+(?:sharply|quickly|suddenly|again|a\s+bit|a\s+little|every\s+time))?"
    r"\s*(?:[,;:!]|\.(?!\d)|\s+-|\s+so)\s*(?P<rest>\S.*)$",
    re.IGNORECASE)
"""A person's reaction opening the line, then what to do ("he leans away, the spoon should pull back towards the
robot a bit"; "she flinches back, lower it"): the reaction is why, the rest is the change asked. Read alone, the
person going away was read as a distance ("further from her mouth") and done beside the change asked (val17)."""


def drop_reaction_before_remedy(text: str) -> tuple[str, str | None]:
    """(the line without a person's reaction that opens it, a note), or (text, None) when the rest asks no way."""
    m = _REACTION.match(text)
    if m is None:
        return text, None
    rest = m.group("rest").strip()
    if not _DIRECTION.search(rest.lower()) and not re.search(r"\b(?:back|forward|forwards|closer|further|farther)\b",
                                                             rest.lower()):
        return text, None  # "she leans away, poor thing": the reaction is the complaint itself
    said = text[:m.start("rest")].strip(" ,;:.!-")
    return rest, f"read {said!r} as the person's reaction, why the change is asked, and {rest!r} as the change"


NEVER_THE_MOTION_DID = re.compile(
    r"^(?:the|my|our|your|those|these|all\s+the)\s+(?:stage\s+|house\s+|street\s+|(?!robot|arm)[a-z]+'s\s+)?"
    # (round 21, val21: "the umpire's finger goes up, but I want the arm down a bit" asked)
    r"(?:finger|fingers|flag|flags|scoreboard|lights|lighting|curtains?|music|sun|"
    r"rain|weather|traffic|audience|crowd|queue|photos|pictures|tide|sea|prices|kids|children|dogs?|cats?|sheep|ewes|"
    r"lambs|cattle|horses?|neighbours|guests)"
    # (round 19, set 19: where it was, "the traffic on Woodward was so slow this morning" went FASTER)
    r"(?:\s+(?:on|in|at|along|outside|round|around)\s+(?:the\s+)?[a-z0-9-]+(?:\s+[a-z]+)?)?"
    r"\s+(?:(?:all|just|really|always)\s+)?(?:went|came|go|goes|come|comes|got|get|"
    r"gets|fell|fall|falls|rose|rise|rises|ran|run|runs|was|were|is|are|[a-z]+ed)\b", re.IGNORECASE)
"""Round 19 (val19): a thing that is never the motion doing something ("the lights went down too fast in the last
scene" went DOWN and SLOWER): its ways and speeds are its own. Only things no arm's run is named for (a job's name,
"the routine went too fast", is the motion)."""
_CLAUSE_END = re.compile(r"\s*(?:[,;:!]|\.(?!\d)|\s-|\bso\b(?=\s+(?:please|can|could|would|go|move|make|bring|"
                         r"slow\s+(?:it|things|down)|speed\s+(?:it|things|up)|lower|raise|lift|get|keep|back|give|take|ease|"
                         r"drop)\b))\s*")
"""Where the other thing's clause ends: a mark, a dash, or "so" before an order (never the degree: "was so slow")."""


def _other_thing(text: str, object_names: Sequence[str]) -> re.Match[str] | None:
    """The opening "<thing never the motion> <verb>" of the line (`NEVER_THE_MOTION_DID`), or None, and None too when
    a scene object is named by one of its words."""
    m = NEVER_THE_MOTION_DID.match(text)
    if m is None or any(w in m.group(0).lower().split() for n in object_names for w in n.lower().split()):
        return None
    return m


def drop_other_thing_before_order(text: str, object_names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line without its opening clause about a thing that is never the motion, a note), or (text, None): "the
    lights went down too fast, slow it down" is "slow it down" (round 19: it also went DOWN). Only when the rest asks a
    way, and only for a thing no scene object is named for."""
    m = _other_thing(text, object_names)
    if m is None:
        return text, None
    brk = _CLAUSE_END.search(text, m.end())
    if brk is None:
        return text, None
    rest = text[brk.end():].strip()
    if not rest or not (_DIRECTION.search(rest.lower()) or re.search(r"\b(?:back|forward|forwards)\b", rest.lower())):
        return text, None
    said = text[:brk.start()].strip()
    return rest, f"read {said!r} as how another thing is (never the motion), and {rest!r} as the change"


def only_other_thing(text: str, object_names: Sequence[str] = ()) -> bool:
    """Whether the whole line says how a thing that is never the motion is or went ("the lights went down too fast in
    the last scene", "the traffic on Woodward was so slow this morning"), in one clause: no change is asked."""
    low = " ".join(text.lower().split())
    m = _other_thing(low, object_names)
    return m is not None and _CLAUSE_END.search(low, m.end()) is None


_SLOW_PICTURE = re.compile(
    r"(?<!no\s)\b(?:slower|more\s+slowly)\s+than\b|\b(?:as\s+)?slow\s+as\b|\bno\s+(?:faster|quicker)\s+than\b|"
    r"\b(?:crawl|creep|plod|dawdl|trundl|ambl|saunter|mosey|drag|lumber|inch)\w*\b[^,;.!?]*\blike\b")
_FAST_PICTURE = re.compile(
    r"(?<!no\s)\b(?:faster|quicker)\s+than\b|\b(?:as\s+)?(?:fast|quick)\s+as\b|\bno\s+slower\s+than\b|"
    r"\b(?:zip|zoom|whizz|whiz|rac|tear|hurtl|bomb|belt|pelt|rocket|career|barrel)\w*\b[^,;.!?]*\blike\b")
_OTHER_AXIS = re.compile(r"\b(?:up|down|left|right|high|higher|low|lower|forwards?|backwards?|back|close|closer|near|"
                         r"nearer|far|further|farther|away|towards?|bigger|smaller)\b")
_SPEED_ORDER = (
    (re.compile(r"\b(?:faster|quicker|speed\s+(?:it\s+|things\s+|this\s+)?up|hurry(?:\s+(?:it|things))?(?:\s+up)?|quicken|"
                r"pick\s+(?:it\s+|things\s+)?up|pick\s+up\s+(?:the\s+)?(?:speed|pace)|get\s+(?:on\s+with\s+it|a\s+move\s+on|"
                r"a\s+wriggle\s+on|(?:it\s+)?moving|going)|step\s+on\s+it|put\s+your\s+foot\s+down|chop\s+chop)\b"), 1),
    (re.compile(r"\b(?:slower|slow\s+(?:it\s+|things\s+|this\s+)?down|ease\s+(?:it\s+)?off|calm\s+(?:it\s+)?down|"
                r"take\s+it\s+easy|steady\s+on|easy\s+does\s+it)\b"), -1),
)


_THAN_THE_ARM = re.compile(r"\b(?:faster|quicker|slower|more\s+slowly)\s+than\s+(?:this|that|you|it|the\s+(?:arm|robot|machine|"
                           r"thing|spoon|motion))\b")
"""Another thing compared with the arm: the picture is of the arm the other way round."""


def _order_sign(clause: str) -> int | None:
    """The speed way a clause orders (+1 faster, -1 slower), None for none or both."""
    signs = {sign for pattern, sign in _SPEED_ORDER if pattern.search(clause)}
    return signs.pop() if len(signs) == 1 else None


def _picture_and_order(text: str, object_names: Sequence[str]) -> tuple[list[str], int, str, int, int] | None:
    """(the clauses, the picture's index, the picture, the way it complains of: +1 wants faster, the way the order
    after it asks) for the first clause that pictures the speed with an order right after it; None when there is
    none."""
    clauses = [c for c in _CLAUSE.findall(_DASH.sub(", ", text)) if c.strip(" ,;.!?")]
    for i, clause in enumerate(clauses[:-1]):
        low = clause.lower()
        slow, fast = _SLOW_PICTURE.search(low), _FAST_PICTURE.search(low)
        if _THAN_THE_ARM.search(low):
            slow, fast = fast, slow  # "i've had hecklers faster than this arm": the arm is the slow one
        bare = re.sub(r"\b(?:no\s+)?(?:faster|quicker|slower|more\s+slowly)\s+than\b", " ", low)
        if bool(slow) == bool(fast) or _OTHER_AXIS.search(low) or _order_sign(bare) is not None:
            continue
        if _names_an_object(low, object_names) or _NEGATION.search(bare):
            continue
        ordered = _order_sign(clauses[i + 1].lower())
        if ordered is None or _NEGATION.search(clauses[i + 1].lower()):
            return None
        return clauses, i, clause, 1 if slow else -1, ordered
    return None


def speed_picture_at_odds(text: str, object_names: Sequence[str] = ()) -> str | None:
    """The picture of the speed when the order right after it asks the other way ("slow as a tortoise, ease off",
    "faster than a greyhound, get it moving"), else None. Round 21's sweep: such lines went against the order (the
    picture's complaint won), 92 of 1,704 contradictory lines; the two ways cannot both be meant, so the matcher asks."""
    found = _picture_and_order(text, object_names)
    if found is None:
        return None
    _, _, clause, wanted, ordered = found
    return clause.strip(" ,;.!?") if ordered != wanted else None


def read_speed_picture_then_order(text: str, object_names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line without a clause that pictures the speed as it is, a note), or (text, None).

    Round 21 (val21): "slower than grout curing, get on with it", "slow as a wet shed, get it moving" (went SLOWER),
    "it's no faster than a hearse, speed it up", "zipping about like it's late for the footy, slow it down": a
    comparison or simile says how fast it is now, and the order after it says which way. The picture's clause is left
    out only when the next clause orders the speed the way the picture complains of (slow -> faster, fast -> slower),
    and the picture names no scene object and no other axis; a picture at odds with its order is left to the rules."""
    found = _picture_and_order(text, object_names)
    if found is None:
        return text, None
    clauses, i, clause, wanted, ordered = found
    if ordered != wanted:
        return text, None  # at odds: `speed_picture_at_odds`, and the matcher asks
    leading = "".join(clauses[:i])
    if not (_DIRECTION.search(leading.lower()) or _OTHER_AXIS.search(leading.lower())
            or _names_an_object(leading.lower(), object_names)):
        leading = ""  # "lovely, it dawdles like it's on holiday. speed up": the opener went with the picture (sarcasm)
    out = (leading + "".join(clauses[i + 1:])).strip(" ,;")
    # after a picture of slowness, "get it moving" is the speed's (alone, its "moving" is no way: the sweep's lines asked)
    out = re.sub(r"\bget\s+(it\s+|things\s+)?(moving|going)\b(?!\s+faster)", r"get \1\2 faster", out)
    return out, f"read {clause.strip(' ,;.!?')!r} as a picture of the speed as it is, and {out!r} as the change"
