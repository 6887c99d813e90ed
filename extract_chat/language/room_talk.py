"""What a complaint about the room around a thing wants, read into the words the lexicon knows.

Why: the room the arm keeps from a thing is often judged rather than asked for. "it gives the bowl a
huge wide margin for no reason", "don't give the toast rack such a wide berth", "the big distance from
the apple is not necessary", "there's no need for such a big margin around the cup": the room is
named, then judged excessive by words after it ("for no reason", "is not necessary") or before it
("no need for", a refused giving of "such a" room). The direction lexicon (`polarity`) reads the room
noun as the wish (further) or, said of what the arm does, cannot tell, so such lines asked or went the
wrong way ("its giving the cup a wide berth for no reason" moved FURTHER). A thing said to be far from
the path ("the drill press is miles from the path") is the same complaint from the other side, and
"ease off the egg timer" is room from it, not a speed. Each is rewritten here, once, into the plain
complaint ("too much room", "it's too far from the drill press", "back off the egg timer"), so every
later reader decides as for the plain words.

Only a room noun phrase with a judgement of excess in the same sentence is read; a size alone ("give it
a huge berth") is the wish and is left as typed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.patterns import compiled

_ROOM_NOUN = r"(?P<noun>room|space|distance|gap|margin|berth|clearance|buffer|leeway|cushion|detour|swerve|arc)"
_SIZE = (r"(?:wide|big|huge|massive|large|enormous|giant|generous|broad|vast|long|great|ridiculous|crazy|silly|"
         r"insane|mega|whopping|wide\s+old)")
_MEASURE = (r"(?:a\s+(?:country\s+)?mile|miles|acres|oceans|an\s+ocean|a\s+sea|seas|a\s+ton|tons|heaps|a\s+world|worlds|"
            r"a\s+mountain|mountains|buckets|a\s+football\s+field|a\s+metre|a\s+meter)\s+of")
"""A room measured in hyperbole ("a mile of space", "acres of room"): excess when the arm gives it."""
_QUANT = (rf"(?P<quant>{_MEASURE}|such\s+an?|so\s+much|so\s+big\s+an?|this\s+much|that\s+much|all\s+that|all\s+this|an?|the|that|this|"
          r"some|lots\s+of|loads\s+of|a\s+lot\s+of|plenty\s+of|tons\s+of|(?:its|their)\s+own)")
_ROOM_NP = re.compile(
    rf"\b(?:{_QUANT}\s+)?(?:(?:really|very|super|so|such|a|an)\s+)*(?P<size>(?:{_SIZE}\s+){{0,3}}){_ROOM_NOUN}\b",
    re.IGNORECASE)
"""A room noun with its quantity and size words: "a huge wide margin", "such a wide berth", "so much room"."""
_EXCESS_AFTER = re.compile(
    r"(?P<gap>(?:\s+[\w']+){0,6}?)(?P<judged>\s*,?\s*(?:and\s+|which\s+|that\s+)?(?:"
    r"for\s+no\s+(?:good\s+|real\s+|apparent\s+|obvious\s+|particular\s+)?reason(?:\s+at\s+all)?|for\s+nothing|"
    r"(?:there'?s\s+)?no\s+need(?:\s+for\s+(?:that|it|this|all\s+that))?|"
    r"(?:(?:is|are|was|it'?s|its|that'?s)\s+)?(?:not|isn'?t|aren'?t|wasn'?t|never)\s+(?:really\s+|at\s+all\s+|even\s+)?"
    r"(?:necessary|needed|required|called\s+for|warranted)|"
    r"(?:(?:is|it'?s|its|that'?s)\s+)?(?:unnecessary|needless|pointless|overkill|excessive|(?:a\s+)?(?:bit\s+)?(?:much|silly)|"
    r"a\s+waste)|"
    r"(?:which|that|it)\s+(?:it\s+)?(?:doesn'?t|does\s+not|don'?t|do\s+not|really\s+doesn'?t)\s+(?:really\s+)?need"
    r"(?:\s+(?:that|it|this|all\s+that))?))"
    r"(?=\s*(?:$|[,.;!?]|\b(?:and|so|but|just|hug|get|go|come|move|bring|please|pls|honestly|really)\b))",
    re.IGNORECASE)
"""A judgement of excess after the room (and its object): "... for no reason", "..., is not necessary"."""
_NO_NEED_BEFORE = re.compile(r"(?:\b(?:there'?s|there\s+is|there\s+was)\s+)?\bno\s+need\s+(?:for|of)\s+$", re.IGNORECASE)
""""there's no need for such a big margin": the need denied, right before the room."""
_REFUSED_GIVING = re.compile(
    r"\b(?:don'?t|do\s+not|never|stop|quit|no\s+more|not)\s+(?:\w+\s+)?(?:giv\w*|leav\w*|keep\w*|mak\w*|allow\w*)\s+"
    r"(?:(?:it|them|the|that|this|her|his|their|my|your)\s+)?(?:[\w']+\s+){0,2}$", re.IGNORECASE)
"""A refused giving right before the room ("don't give the toast rack such a wide berth"): counts
only with a quantity of excess ("such a", "so much", "that much", "all that")."""
_WHY_GIVING = re.compile(r"\b(?:why|how\s+come)(?:'s|\s+(?:does|do|did|is|must|would|has))?\s+(?:it|the\s+(?:arm|robot|path|spoon))\s+"
                         r"(?:(?:have|has|need|needs|got)\s+to\s+)?(?:\w+\s+){0,2}$", re.IGNORECASE)
"""A giving asked why, right before the room ("why does it make such a huge detour round the apple"): with a
quantity of excess, the room is judged too much."""
_EXCESS_QUANT = re.compile(r"such\s+an?|so\s+much|so\s+big\s+an?|this\s+much|that\s+much|all\s+(?:that|this)", re.IGNORECASE)
_SENTENCE_END = re.compile(r"[.;!?]|\bbut\b")

_FAR = (r"(?P<far>miles|a\s+mile|a\s+long\s+way|ages|way\s+off|way\s+away|a\s+country\s+mile|a\s+million\s+miles|"
        r"so\s+far|(?:way\s+|far\s+|much\s+)?too\s+far)")
_FROM_PATH = (r"(?:\s+(?:away|off|out))?(?:\s+from\s+(?:the\s+(?:path|arm|robot|motion|gripper|spoon|tool|route|trajectory|"
              r"hand)|it|us|everything|where\s+it\s+(?:goes|passes)|(?:the\s+)?(?P=obj)))?")
"""From the path, or from the thing itself ("the bowl is miles away from it": the pronoun reader has already
written "it" as the bowl)."""
_STATE_VERB = (r"(?:'s|\s+is|\s+sits|\s+stays|\s+seems|\s+looks|\s+feels|\s+ends\s+up|\s+was|\s+remains)\s+"
               r"(?:(?:still|always|just|like|basically|literally|so|way|really|honestly)\s+)*")
_FAR_AFTER = r"(?=\s*(?:$|[,.;!?]|\b(?:and|but|so|bring|get|go|come|move|pull|please|can|could|lol)\b))"

_DETOUR_VERB = (r"(?:swerve|loop|swing|swung|go|goes|went|arc|curve|circle|detour|veer|bend|bent|sweep|swept|swoop|steer|"
                r"travel|pass|skirt|track|stay|stays|stayed|keep|keeps|kept|head|wander|drift|dodge|avoid)(?:s|es|ed|d|ing)?")
_DETOUR = (r"\b(?:it|the\s+(?:arm|robot|path|spoon|tool|motion|gripper|route))\s+(?:\w+ly\s+|always\s+|still\s+|just\s+)?"
           rf"(?:is\s+|'s\s+)?{_DETOUR_VERB}\s+(?P<far>miles|a\s+(?:country\s+)?mile|way|way\s+wide|really\s+wide|so\s+wide|"
           r"wide|ages|so\s+far|far|a\s+long\s+way)\s+(?:out\s+|wide\s+|off\s+|over\s+)?"
           r"(?:round|around|past|of|from|away\s+from|clear\s+of|outside|by)\s+(?:the\s+|that\s+|this\s+)?(?P<obj>{objects})\b")
"""The arm said to pass a thing by a far way ("it swerves miles round the jug", "it detours way out around the
apple"): hyperbole ("miles", "a mile") is the complaint itself; "way", "wide", "far" only with a judgement of
excess in the line ("for no reason", "pointless"). What the arm does only: "swing miles round the jug" asks it."""
_EXCESS_ANYWHERE = re.compile(
    r"\bfor\s+no\s+(?:good\s+|real\s+|apparent\s+|obvious\s+|particular\s+)?reason|\bno\s+need\b|\bpointless|\bneedless|"
    r"\bunnecessar|\bdoesn'?t\s+need|\bdoes\s+not\s+need|\boverkill|\bwast(?:e|es|ing)\b|\bwhy\b|\bexcessive|\bover\s+the\s+top",
    re.IGNORECASE)
_HYPERBOLE = re.compile(r"miles|a\s+(?:country\s+)?mile", re.IGNORECASE)

_RISK = re.compile(r"\b(?:(?:sail(?:s|ed|ing)?|going|goes|runs|running)\s+)?too\s+close\s+to\s+the\s+wind", re.IGNORECASE)
"""Sailing too close to the wind ("its sailing too close to the wind round the jug"): said of the path by a
thing, too close to it (the "wind" was refused as an absent object). Said as "cutting it fine", which the
lexicon reads as a distance only in a clause that names a thing. Other idioms of risk ("playing with fire
near the cup") may be the speed as well: they are left as typed."""
_EASE_OFF = r"\b(?P<verb>ease|eases|eased|easing)\s+off\s+(?:of\s+)?"
_CUES = ("room", "space", "distance", "gap", "margin", "berth", "clearance", "buffer", "leeway", "cushion", "mile",
         "way", "wide", "detour", "swerve", "arc", "lean", "stretch", "cran", "reach", "pull",
         "long way", "ages", "way off", "way away", "far", "ease", "wind")


def _object_pattern(names: Sequence[str]) -> str | None:
    alts = sorted({re.escape(n.lower()) for n in names if n.strip()}, key=len, reverse=True)
    return "|".join(alts) or None


def read_room_talk(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with judged room and far things said plainly, a note) or (text, None)."""
    low = text.lower()
    if not any(c in low for c in _CUES):
        return text, None  # the cheap test first
    said: list[str] = []
    out = _judged_room(text, said)
    objects = _object_pattern(names)
    if (objects is not None and ("far" in low or "mile" in low or "way" in low or "ages" in low)
            and _THING_FAR_TAIL.search(out) is not None):
        far = compiled(rf"\b(?:the\s+|her\s+|his\s+|their\s+)?(?P<obj>{objects}){_STATE_VERB}{_FAR}{_FROM_PATH}{_FAR_AFTER}",
                       re.IGNORECASE)

        def far_thing(m: re.Match) -> str:
            plain = f"it's too far from the {m.group('obj')}"
            said.append(f"{m.group(0)!r} as {plain!r}")
            return plain

        out = far.sub(far_thing, out)
    if objects is not None and any(w in low for w in ("mile", "way", "wide", "far", "ages")):
        out = _far_detour(out, names, said)
    if objects is not None and any(w in low for w in ("long way", "mile", "way off", "far")):
        out = _tool_far(out, names, said)
    if "mouth" in (n.lower() for n in names) and any(w in low for w in _REACH_CUES):
        out = _person_reaches(out, names, said)
    if objects is not None and "ease" in low and _EASE_OFF_WORDS.search(out) is not None:
        ease = compiled(rf"{_EASE_OFF}(?P<det>(?:the|that|this|her|his)\s+)?(?P<obj>{objects})\b", re.IGNORECASE)

        def backed_off(m: re.Match) -> str:
            plain = f"back off {m.group('det') or 'the '}{m.group('obj')}"
            said.append(f"{m.group(0)!r} as {plain!r}")
            return plain

        out = ease.sub(backed_off, out)
    if "wind" in low:
        def risky(m: re.Match) -> str:
            said.append(f"{m.group(0)!r} as 'cutting it fine'")
            return "cutting it fine"

        out = _RISK.sub(risky, out)
    if not said:
        return text, None
    return out, "read the room said of a thing: " + ", ".join(said)


def _far_detour(text: str, names: Sequence[str], said: list[str]) -> str:
    """"it swerves miles round the jug (for no reason)" -> "it's too far from the jug"."""
    from extract_chat.language.near_talk import object_alternation

    objects = object_alternation(names)
    if objects is None:
        return text
    judged = _EXCESS_ANYWHERE.search(text) is not None

    def far(m: re.Match) -> str:
        if not (judged or _HYPERBOLE.fullmatch(m.group("far"))):
            return m.group(0)
        plain = f"it's too far from the {m.group('obj').lower()}"
        said.append(f"{m.group(0)!r} as {plain!r}")
        return plain

    if _DETOUR_HEAD.search(text) is None:
        return text
    return compiled(_DETOUR.format(objects=objects), re.IGNORECASE).sub(far, text)


_TOOL_FAR = (r"\b(?:it|the\s+(?:arm|robot|spoon|fork|tool|gripper|path))(?:'s|\s+is|\s+(?:\w+ly\s+|always\s+|still\s+|just\s+)?"
             r"(?:stays|stayed|sits|sat|stops|stopped|ends\s+up|ended\s+up|hovers|hovered|hangs|hung|pulls\s+up|halts|waits|"
             r"remains|is\s+staying|is\s+stopping|keeps|kept|comes|came|gets|got))\s+"
             r"(?:(?:still|always|just|like|basically|literally|so|really)\s+)*"
             r"(?P<far>miles|a\s+mile|a\s+long\s+way|ages|way|so\s+far|far|a\s+good\s+way|a\s+fair\s+way|a\s+fair\s+bit|well)\s+"
             r"(?:off|from|away\s+from|short\s+of|out\s+from|back\s+from)\s+(?:the\s+|her\s+|his\s+|their\s+|that\s+|this\s+)?"
             r"(?P<obj>{objects})\b")
"""The tool said to stay a far way off a thing ("the spoon stays a long way off his mouth", "it stops miles from
her mouth"): too far from it (what it does; "stay a long way off the cup" is asked and left as typed)."""
_SLOT = "(?P<obj>{objects})"
_DETOUR_HEAD = re.compile(_DETOUR.split(_SLOT)[0].format(), re.IGNORECASE)
_TOOL_FAR_HEAD = re.compile(_TOOL_FAR.split(_SLOT)[0].format(), re.IGNORECASE)
_THING_FAR_TAIL = re.compile(_STATE_VERB + _FAR, re.IGNORECASE)
_EASE_OFF_WORDS = re.compile(_EASE_OFF, re.IGNORECASE)
"""The words before (or after) the thing in each pattern built per scene, compiled once: every match of the
scene's pattern holds a match of them, so a line without one needs no pattern of its own scene's names (a
LaTTe run has new names on nearly every sample: building them was a tenth of `correct --each`)."""
_REACH_CUES = ("lean", "stretch", "cran", "reach", "pull")
_PERSON_REACHES = re.compile(
    r"\b(?:he|she|they|dad|mum|mom|grandma|grandpa|nan|the\s+patient)(?:\s+(?:has|have|had|needs?|keeps?|kept|is)|\s*'s)\s+"
    r"(?:got\s+)?(?:to\s+)?(?:always\s+|still\s+|really\s+)?(?:lean|leaning|stretch|stretching|crane|craning|reach|reaching)\b"
    # (scope9: "right in", "all the way forward": the degree is the reaching's; left behind, "she has to lean right in"
    # also moved RIGHT)
    # (round 20: not "leaning right back", a recoil: its "right" was left behind and moved RIGHT)
    r"(?!\s+(?:(?:right|all\s+the\s+way|way)\s+)?(?:back|away|backwards|off|from)\b)(?:\s+(?:right\s+|all\s+the\s+way\s+|way\s+)?(?:in|forward|forwards|over|out|his\s+neck(?:\s+out)?|her\s+neck(?:\s+out)?|their\s+neck(?:\s+out)?))?"
    r"(?:\s+(?:to\s+(?:reach|get)(?:\s+(?:it|the\s+spoon|the\s+food|the\s+bite|the\s+fork))?|for\s+(?:it|the\s+spoon|the\s+food)))?",
    re.IGNORECASE)
"""The person fed reaching for the spoon ("he has to lean", "she keeps stretching to reach it"): the spoon
stops too far from the mouth. Only in a scene with a mouth, and only when the line names no other thing."""
_PERSON_RECOILS = re.compile(
    r"\b(?:he|she|they|dad|mum|mom|grandma|grandpa|nan|the\s+patient)\s+(?:(?:has|have|had|needs?|keeps?|kept|is|'s)\s+)?"
    r"(?:got\s+)?(?:to\s+)?(?:always\s+|still\s+|really\s+)?(?:lean|leans|leaned|leaning|pull|pulls|pulled|pulling|draw|draws|drew|"
    r"drawing|tilt|tilts|tilted|tilting)\b\s*(?:(?:her|his|their)\s+head\s+)?(?:(?:right|all\s+the\s+way|way)\s+)?"
    r"(?:back|away|backwards)\b"
    # not "he pulls back when the spoon gets near his mouth, it's too fast": a reaction with its moment,
    # the reason of the complaint beside it (read as a distance, its "when" became a condition: refused)
    r"(?!\s+when\b)",
    re.IGNORECASE)
"""The person fed leaning back or away from the spoon ("she has to lean back"): it comes too close to the
mouth ("lean back" read as the robot's way went BACK)."""


_HEIGHT_ASKED = re.compile(r"\b(?:lower|down|higher|up|raise|lift|drop|height)\b", re.IGNORECASE)
_DISTANCE_ASKED = re.compile(r"\b(?:closer|nearer|(?:further|farther)(?!\s+(?:down|up)\b)|away|towards?|close\s+to|"
                             r"near\s+(?:the|his|her|their)|(?:from|off)\s+(?:the|his|her|their)\s+mouth)\b", re.IGNORECASE)
"""A height, and a distance, asked for after the person fed leans back (`_person_reaches`)."""


def _tool_far(text: str, names: Sequence[str], said: list[str]) -> str:
    """"the spoon stays a long way off his mouth" -> "it's too far from the mouth"."""
    from extract_chat.language.near_talk import object_alternation

    objects = object_alternation(names)
    if objects is None:
        return text

    def far(m: re.Match) -> str:
        plain = f"it's too far from the {m.group('obj').lower()}"
        said.append(f"{m.group(0)!r} as {plain!r}")
        return plain

    if _TOOL_FAR_HEAD.search(text) is None:
        return text
    return compiled(_TOOL_FAR.format(objects=objects), re.IGNORECASE).sub(far, text)


def _person_reaches(text: str, names: Sequence[str], said: list[str]) -> str:
    """"he has to stretch to reach the spoon" -> "it's too far from the mouth" (feeding: the one person's mouth);
    beside a complaint that says so already, the reaching is its reason and is dropped."""
    from extract_chat.language.near_talk import object_alternation

    objects = object_alternation([n for n in names if n.lower() != "mouth"])
    if objects is not None and compiled(rf"\b(?:{objects})\b", re.IGNORECASE).search(text):
        return text  # another thing named: the reach may be towards it
    m, way = _PERSON_REACHES.search(text), "far from"
    if m is None:
        m, way = _PERSON_RECOILS.search(text), "close to"
    if m is None:
        return text
    # a complaint or a request beside the reaching that says what it wants already ("..., bring it closer to
    # her mouth": read as "too far" with its "right in" left over, it also moved RIGHT)
    complaint = (r"\btoo\s+far\s+(?:from|off)\s+(?:the\s+|his\s+|her\s+|their\s+)?mouth\b"
                 r"|\b(?:closer|nearer)\s+to\s+(?:the\s+|his\s+|her\s+|their\s+)?mouth\b" if way == "far from" else
                 r"\btoo\s+(?:close|near)\b|\b(?:further|farther)\s+(?:away\s+)?from\s+(?:the\s+|his\s+|her\s+|their\s+)?mouth\b")
    if re.search(complaint, text, re.IGNORECASE) and re.search(r"\bmouth\b", text, re.IGNORECASE):
        rest = (text[:m.start()] + text[m.end():]).strip(" ,;.")
        rest = re.sub(r"\s*(?:,|\band\b)\s*$", "", rest).strip(" ,;.")
        said.append(f"{m.group(0)!r} dropped: the reason of the complaint beside it")
        return rest
    rest = text[m.end():]
    if way == "close to" and _HEIGHT_ASKED.search(rest) and not _DISTANCE_ASKED.search(rest):
        # round 22 (set 22, after its measurement): "he leans back in his chair, so bring the spoon down" also went
        # further from the mouth: leaning back beside a height asked for is why the height (`postures.leaning`)
        return text
    plain = f"it's too {way} the mouth"
    said.append(f"{m.group(0)!r} as {plain!r}")
    return text[:m.start()] + plain + text[m.end():]


def _judged_room(text: str, said: list[str]) -> str:
    """Each room noun phrase judged excessive, said as "too much <noun>" (the judgement after it dropped)."""
    for m in reversed(list(_ROOM_NP.finditer(text))):
        before = text[:m.start()]
        quant = m.group("quant") or ""
        if re.search(r"\btoo\s+(?:much\s+)?$|\bmore\s+$|\bless\s+$|\bextra\s+$", before, re.IGNORECASE):
            continue  # "too much room", "more room": already plain
        sentence_end = _SENTENCE_END.search(text, m.end())
        limit = sentence_end.start() if sentence_end is not None else len(text)
        after = _EXCESS_AFTER.match(text, m.end(), limit) if m.end() <= limit else None
        noun = m.group("noun").lower()
        plain = f"too much {'room' if noun in ('detour', 'swerve', 'arc') else noun}"  # a detour judged is room
        if after is not None:
            gap = after.group("gap")
            if re.search(r"\b(?:more|less|than|enough|but)\b", gap, re.IGNORECASE):
                continue
            said.append(f"{text[m.start():after.end()]!r} as {plain + gap!r}")
            text = text[:m.start()] + plain + gap + text[after.end():]
            continue
        need = _NO_NEED_BEFORE.search(before)
        if need is not None:
            said.append(f"{text[need.start():m.end()]!r} as {plain!r}")
            text = text[:need.start()] + plain + text[m.end():]
            continue
        if _EXCESS_QUANT.fullmatch(quant.strip()) and (_REFUSED_GIVING.search(before) or _WHY_GIVING.search(before)):
            said.append(f"{text[m.start():m.end()]!r} as {plain!r}")
            text = text[:m.start()] + plain + text[m.end():]
    return text
