"""What worry about the arm coming near a thing wants, said plainly: "it's too close to the X".

Why: people seldom ask for room in the lexicon's words; they say what the arm does and how they feel
about it. "it seems to go awfully near that cup, i do worry", "the arm is going really close to the
apple and i dont like it", "does it have to go so near the apple?", "oh sure, just skim the apple, why
not", "i am afraid he touch it", "nearly knocked the jug flying". The direction lexicon (`polarity`)
reads "near" and "close" after a degree word as a place or as the wish itself, the worry clause as a
part of its own with no direction, the sarcastic contact as a request to touch (refused), and
"flying" as a speed, so such lines asked, were refused, or named two features. Set 8 had a dozen.

The class, read here once, before the other readers, into the plain complaint every later reader
decides alike:
- closeness judged: the arm (or "he", "you") described as going near a named thing with a degree
  word ("awfully near", "really close to"). A degree that is itself a judgement ("dangerously",
  "uncomfortably", "awfully") is enough; a plain one ("really", "so", "very") only with a worry or
  dislike in the line that is not denied ("i'm worried", "i don't like it", "makes me nervous",
  "can it not do that"), or in a question of need ("does it have to go so near the apple?");
- a feared contact: "i'm afraid it'll touch the cup", "scared he hits it" (the thing named, or the
  one thing the line names);
- contact allowed sarcastically: "oh sure, just skim the apple, why not", "graze the cup, what could
  go wrong" (an ironic closing, or an opening "oh sure" / "yeah sure");
- a thing nearly sent flying ("knocked the jug flying": "flying" is the knock's, no speed);
- a worry or dislike clause beside a closeness complaint says nothing more: it is dropped, so the
  complaint is not made "all or nothing" by a part with no direction ("..., i do worry").

Nothing is read when the worry is denied ("i'm not worried, it can go closer"), when no thing of the
scene is named, or when the closeness has no judgement ("it goes really close to the apple,
perfect"): those keep asking.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.patterns import compiled, sub_saying

_CUES = ("near", "close", "worr", "afraid", "scared", "fear", "nervous", "flying", "sure", "why not", "guest",
         "go wrong", "not like", "like it", "like that", "liking", "terrified", "frightened", "concerned", "approaching",
         "skim", "shav", "scrap", "brush", "graz", "kiss", "buzz", "clip", "practically", "nearly", "almost",
         "basically", "virtually", "all but", "pretty much", "literally", "right on")
"""Words one of which every rewrite here needs: the cheap test first."""

_SUBJECT = r"(?:it|he|she|you|the\s+(?:arm|robot|spoon|gripper|tool|path|motion|hand|fork|thing))"
_FILLER = r"(?:(?:always|still|often|just|really|constantly|usually|sometimes|again)\s+)?"
_VERB = (
    r"(?:'s|'re|\s+is|\s+are|\s+was|\s+were)(?:\s+(?:going|getting|coming|passing|swinging|moving|cutting|running|"
    r"sailing|swooping|dipping|drifting|heading|staying|sitting|hanging))?"
    rf"|\s+{_FILLER}(?:goes|gets|comes|passes|swings|moves|cuts|runs|sails|swoops|dips|drifts|heads|stays|sits|hangs|"
    r"went|got|came|passed|swung|moved|ran|go|get|come|pass|swing|move|run|sail|swoop|dip|drift|head|stay|sit|hang|be)"
    rf"|\s+{_FILLER}(?:seems|seemed|tends|tended|has|had|needs|got|gotta|keeps|kept)\s+(?:to\s+)?(?:have\s+to\s+)?"
    r"(?:go|get|come|pass|be|swing|going|getting|coming|passing|swinging)"
    r"|\s+(?:really\s+)?(?:have|has|need|needs|got)\s+to\s+(?:go|get|come|pass|be|swing)"
)
"""What the arm does, said of it ("it's going", "it seems to go", "the arm passes", "it have to go" after
"does": `_NEED_QUESTION`)."""
_JUDGING_DEGREE = (r"dangerously|worryingly|alarmingly|uncomfortably|scarily|perilously|frighteningly|precariously|"
                   r"awfully|terribly|horribly|ridiculously|insanely|stupidly|unnecessarily|needlessly|riskily|"
                   r"nerve-?wrackingly|unsafely|crazy|madly")
"""A degree that is a judgement by itself: "dangerously close" needs no worry beside it."""
_PLAIN_DEGREE = (r"really|very|so|super|pretty|quite|rather|real|proper|incredibly|extremely|seriously|this|that|"
                 r"such|bloody|damn|way|a\s+bit|a\s+little|kind\s+of|kinda|sort\s+of")
_CLOSE = r"(?:close|near)(?:\s+(?:to|by|up\s+to))?|up\s+close\s+(?:to|with)"
_DET = r"(?:the|that|this|his|her|my|your|their|our)\s+"

_WORRY = re.compile(
    r"\b(?:worried|worries|worry|worrying|nervous|scared|afraid|anxious|uneasy|concerned|terrified|frightened|frightening|"
    r"scary|jumpy|twitchy|edgy|on\s+edge|panicky|unnerv\w+|nerve-?wracking|freaks?\s+me\s+out|stresses\s+me\s+out|"
    r"spooks?\s+me|scares?\s+me)\b"
    # asks10: a body's start of fright is the worry said by what the speaker does ("it goes so near the bowl i flinch")
    r"|\b(?:i|we|you)\s+(?:(?:always|just|actually|literally|still)\s+)?(?:flinch|wince|cringe|jump|shudder|tense\s+up|"
    r"hold\s+(?:my|our)\s+breath|can'?t\s+(?:bear\s+to\s+)?(?:look|watch))\b|\bheart\s+in\s+my\s+mouth\b|"
    r"\bon\s+(?:edge|tenterhooks)\b"
    r"|\bi\s+(?:do\s+not|don'?t|really\s+don'?t)\s+(?:really\s+)?(?:like|love|want)\s+(?:it|that|this|how|the\s+way)\b"
    r"|\bi\s+(?:hate|dislike|can'?t\s+stand|am\s+not\s+(?:happy|comfortable)|'m\s+not\s+(?:happy|comfortable))\b"
    r"|\bfor\s+(?:my|our|his|her)\s+liking\b|\bfor\s+comfort\b|\buncomfortable\b"
    r"|\b(?:not|isn'?t)\s+(?:ok|okay|cool|safe|great|good|on)\b"
    r"|\b(?:can|could)\s+(?:it|you|he|she)\s+not\b",
    re.IGNORECASE)
"""A worry or a dislike in the line: what makes a plain degree a complaint."""
_DENIED = re.compile(r"(?:\bnot|n'?t|\bnever|\bno|\bnothing\s+to|\bwithout)\s+(?:\w+\s+)?$", re.IGNORECASE)
"""Before a worry word, denying it: "i'm not worried", "don't worry", "no worries", "nothing to worry about"."""
_OWN_NEGATION = re.compile(r"^(?:i\s+(?:do\s+not|don'?t|really\s+don'?t)|(?:can|could)\s+(?:it|you|he|she)\s+not|"
                           r"i\s+(?:am|'m)\s+not|(?:not|isn'?t))\b", re.IGNORECASE)
"""The dislike forms whose "not" is their own ("i don't like it"): no denial of a worry."""
_NEED_QUESTION = re.compile(
    r"^(?:\w+[,\s]+)?(?:why\s+)?(?:does|do|did|must|has|is|why)\s+(?:it|he|she|you|the\s+(?:arm|robot|spoon))\s+"
    r"(?:really\s+|always\s+)?(?:(?:have|need|got)\s+to\b|need\b|gotta\b|[a-z]+\b)", re.IGNORECASE)
"""A question of need about what the arm does ("does it have to go so near the apple?", "must it pass so
close", "why does it go so close"): with "so" / "that" / "this", a complaint."""
_ASKED_FOR = re.compile(r"\b(?:can|could|would|will|should|shall|may|might|let|make|to|please|pls|if|want|wish|rather|"
                        r"prefer|ok\s+for|fine\s+for|allowed\s+to)\s+$", re.IGNORECASE)
"""Right before the arm's words, a modal, a wish or a condition: the closeness is asked for or allowed, not
described ("can it go really close to the apple", "i'd rather it went really close")."""
_NEED_DEGREE = re.compile(r"^(?:so|that|this|such)\b", re.IGNORECASE)

_FEAR = (r"(?:afraid|scared|worried|terrified|frightened|nervous|concerned|worry|worrying|fear|fearing)\s+(?:that\s+)?"
         rf"(?:{_SUBJECT})\s*(?:'ll\s+|\s+will\s+|\s+might\s+|\s+may\s+|\s+could\s+|\s+would\s+|'d\s+|\s+is\s+going\s+to\s+|"
         r"'s\s+going\s+to\s+|\s+gonna\s+|\s+is\s+gonna\s+|\s+)(?:\w+ly\s+|actually\s+|eventually\s+|one\s+day\s+)?"
         r"(?:touch|hit|bump|knock|clip|graze|brush|scrape|tip|topple|spill|smash|crash|bang|nudge|rub|skim|catch|scratch|"
         r"break|damage|ding|nick|whack|smack|bash|collide|run|ram|take\s+out)(?:es|s|ed|ing)?"
         r"(?:\s+(?:into|against|over|with))?")
"""A feared contact: "afraid it'll touch", "scared he hits", "worry the arm might clip" (learners' "he touch")."""

_IRONY_OPENER = re.compile(r"^\s*(?:(?:oh|yeah|yes|ya|yea|ah|o)\s*,?\s+)+(?:sure|go\s+on|go\s+ahead|by\s+all\s+means|"
                           r"great\s+idea|please\s+do|why\s+not)\b|^\s*sure\s*,?\s+sure\b", re.IGNORECASE)
"""An opening that grants sarcastically: "oh sure,", "yeah go on,", "yeah sure"."""
_IRONY_CLOSER = re.compile(
    r"(?:^|[,;.!?\s])\s*(?:(?:oh\s+)?why\s+not|be\s+my\s+guest|what\s+could\s+(?:possibly\s+)?go\s+wrong|who\s+cares|"
    r"see\s+if\s+i\s+care|knock\s+yourself\s+out|what'?s\s+the\s+worst\s+that\s+could\s+happen|no\s+biggie|"
    r"(?:it'?s|its|it\s+is)\s+not\s+like\s+(?:it'?ll|itll|it\s+will|it\s+would|it\s+could|it\s+can|that\s+will|they'?ll)\b"
    r"[^,.;!?]*)\s*[.!?]*\s*$", re.IGNORECASE)
"""A closing that mocks the request before it ("..., why not", "..., be my guest", "..., it's not like
it'll fall over")."""
_GRANTING = re.compile(r"^\s*(?:(?:oh|yeah|yes|ya|yea|ah|o)\s*,?\s+)*(?:sure|go\s+on|go\s+ahead|by\s+all\s+means|great\s+idea|"
                       r"please\s+do)\s*[,.!]*\s*", re.IGNORECASE)
_CONTACT = (r"(?:(?:just|go\s+ahead\s+and|go\s+on\s+and|why\s+not|feel\s+free\s+to|you\s+might\s+as\s+well|might\s+as\s+well)\s+)?"
            r"(?:skim|brush|graze|clip|bump|hit|smash|bash|knock|scrape|nick|ding|whack|smack|crash|slam|ram|plough|plow|"
            r"run|touch|kiss|scratch|shave|sideswipe|swipe|tap|nudge|rub|bang|take\s+out|wallop|thump|clobber|hug|"
            r"squash|crush|flatten|topple|tip)(?:\s+(?:into|against|past|over|up\s+against))?\s+(?:right\s+)?")
"""A contact asked for (in the mocking frame only): "just skim", "go ahead and brush", "smash into"."""

_ATTITUDE_CLAUSE_END = re.compile(
    r"[,;.!?]|\b(?:and|but|so)\b|(?=\s(?:i|we)\s+(?:(?:always|just|actually|literally)\s+)?(?:flinch|wince|cringe|jump|shudder|"
    r"tense\s+up|hold\s+(?:my|our)\s+breath|can'?t\s+(?:bear\s+to\s+)?(?:look|watch))\b)", re.IGNORECASE)
"""(and, asks10, a fright said with no comma before it: "it gets that close to the apple i hold my breath")"""
_DIRECTION_WORD = re.compile(
    r"\b(?:up|down|left|right|high|higher|low|lower|closer|nearer|further|farther|away|forward|forwards|back|"
    r"backwards|fast|faster|slow|slower|quick|quicker|room|space|more|less|speed|raise|drop|lift)\b", re.IGNORECASE)
_COMPLAINED = re.compile(r"\btoo\s+(?:close|near)\b", re.IGNORECASE)
"""A closeness complaint, typed or read here: a worry beside it adds nothing."""
_FLYING = r"(?P<knock>\b(?:knock|knocks|knocked|knocking|send|sends|sent|sending)\s+(?:{det})?(?:{obj}))\s+flying\b"


def object_alternation(names: Sequence[str]) -> str | None:
    """The names, and the last word of each name of several words ("the jug" for the water jug: the later
    readers bind it as they do when typed)."""
    words = {n.lower().strip() for n in names if n.strip()}
    words |= {w.split()[-1] for w in words if len(w.split()) > 1}
    alts = sorted((re.escape(w).replace(r"\ ", r"\s+") for w in words), key=len, reverse=True)
    return "|".join(alts) or None


def _worry_in(text: str) -> bool:
    """Whether the line holds a worry or dislike that is not denied."""
    for m in _WORRY.finditer(text):
        if _OWN_NEGATION.match(m.group(0)):
            return True
        if not _DENIED.search(text[max(0, m.start() - 24):m.start()]):
            return True
    return False


def read_near_talk(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with worry about a near collision said as "it's too close to the X", a note) or (text, None)."""
    low = text.lower()
    if not any(c in low for c in _CUES):
        return text, None
    objects = object_alternation(names)
    if objects is None:
        return text, None
    said: list[str] = []
    out = _mocked_contact(text, objects, said)
    out = _fast_approaching(out, objects, said)
    out = _grazing_picture(out, objects, said)
    out = _nearly_in(out, objects, said)
    out = _knocked_flying(out, objects, said)
    out = _judged_closeness(out, objects, said)
    out = _feared_contact(out, objects, said)
    out = _drop_attitude(out, said)
    if not said:
        return text, None
    return out, "read worry about a near collision as a complaint of closeness: " + ", ".join(said)


def _mocked_contact(text: str, objects: str, said: list[str]) -> str:
    """"oh sure, just skim the apple, why not" -> "keep further from the apple"."""
    closer = _IRONY_CLOSER.search(text)
    opener = _IRONY_OPENER.match(text)
    if closer is None and opener is None:
        return text
    body_end = closer.start() if closer is not None else len(text)
    body = _GRANTING.sub("", text[:body_end], count=1).strip(" ,.!")
    m = compiled(rf"^{_CONTACT}(?:{_DET})?(?P<obj>{objects})\b(?:\s+(?:over|flying|again|every\s+time|a\s+bit))*$",
                 re.IGNORECASE).match(body)
    if m is None:
        return text
    plain = f"keep further from the {m.group('obj').lower()}"
    said.append(f"{text.strip()!r} (contact granted in mockery) as {plain!r}")
    return plain


_FAST_APPROACHING = (r"\b(?P<subj>it'?s|it\s+is|its|the\s+(?:arm|robot|spoon|gripper)(?:'s|\s+is))\s+"
                     r"(?:(?:really|so|very|just|always|still)\s+)?(?:fast|rapidly|quickly)\s+approaching\s+"
                     r"(?:{det})?(?P<obj>{obj})\b")
"""asks10: "it's fast approaching the cup" is the idiom of nearing, not a speed: "fast" is how soon it gets there
(read as a speed near the cup, ", keep further off" beside it made the line ask)."""
_GRAZING = (r"\b(?:(?P<subj>it'?s|it\s+is|its|it\s+(?:keeps|kept|is\s+always|'s\s+always)|the\s+(?:arm|robot|spoon|gripper)"
            r"(?:'s|\s+is|\s+keeps)?)\s+(?:(?:just|practically|basically|nearly|almost|literally|constantly|always)\s+)?"
            r"(?:skimming|shaving|scraping|brushing|grazing|kissing|buzzing|clipping|jabbing|poking|prodding)"
            # (round 23, set 23 after its measurement: "is it supposed to jab at his mouth like that?", said plainly "it
            # jabs at his mouth like that", asked)
            r"|(?P<subj3>it|the\s+(?:arm|robot|spoon|gripper))\s+(?:(?:just|always|constantly|keeps\s+on)\s+)?"
            r"(?:jabs|pokes|prods|scrapes|skims|grazes|brushes|clips|shaves))"
            r"(?:\s+(?:right\s+)?(?:past|by|round|around|along|against|over|at|into))?\s+(?:{det})?(?P<obj>{obj})\b")
"""asks10: what the arm keeps doing to a thing, said as a picture of contact ("its skimming the jug", "it keeps
shaving past the jug"): the arm passes too close. Only a statement of what it does (a progressive or "keeps"):
an order ("skim the jug") is a request to touch, read elsewhere, and a surface is a height ("skimming the table")."""


_NEARLY_IN = (
    r"\b(?:you'?re|you\s+are|youre|it'?s|it\s+is|its|the\s+(?:arm|robot|spoon|gripper)(?:'s|\s+is))\s+(?:(?:practically|"
    r"nearly|almost|basically|just\s+about|virtually|all\s+but|pretty\s+much|literally|right(?=\s+on\s+top\s+of\b))\s+)+"
    # round 20 (val20): "it's nearly dipping into it" (read as a height: the line asked), "it's right on top of the cup"
    r"(?:(?:dipping|dunking|plunging|sinking|dropping|going|landing|sitting)\s+)?(?:in|inside|into|on\s+top\s+of)\s+"
    r"(?:it|there|(?:{det})?(?:{obj})|the\s+[a-z]+)\b")
"""asks10: the arm "practically in" the thing ("mind the bowl, you're practically in it", "mind the stock pot, you're
nearly in the soup"): too close to the one thing the line names."""


def _nearly_in(text: str, objects: str, said: list[str]) -> str:
    """"you're practically in it" (one thing named in the line) -> "it's too close to the X"."""
    low = text.lower()
    if not any(w in low for w in ("practically", "nearly", "almost", "basically", "just about", "virtually", "all but",
                                  "pretty much", "literally", "right")):
        return text
    named = {n.lower() for n in compiled(rf"\b(?:{objects})\b", re.IGNORECASE).findall(text)}
    if len(named) != 1:
        return text
    (thing,) = named

    return sub_saying(compiled(_NEARLY_IN.format(det=_DET, obj=objects), re.IGNORECASE), text,
                      lambda m: f"it's too close to the {thing}", said)


def _fast_approaching(text: str, objects: str, said: list[str]) -> str:
    """"it's fast approaching the cup" -> "it's getting close to the cup"."""
    if "approaching" not in text.lower():
        return text
    pattern = compiled(_FAST_APPROACHING.format(det=_DET, obj=objects), re.IGNORECASE)

    return sub_saying(pattern, text, lambda m: f"it's getting close to the {m.group('obj').lower()}", said,
                      "nearing, no speed")


_GRAZING_HEAD = re.compile(_GRAZING.split("(?P<obj>{obj})")[0].format(det=_DET), re.IGNORECASE)
"""`_GRAZING` up to the thing, compiled once (as `_CLOSENESS_HEAD`)."""


def _grazing_picture(text: str, objects: str, said: list[str]) -> str:
    """"its skimming the jug", "it keeps shaving past the jug" -> "it's too close to the jug"."""
    if _GRAZING_HEAD.search(text) is None:
        return text  # every match below starts so: no pattern of this scene's names to build
    pattern = compiled(_GRAZING.format(det=_DET, obj=objects), re.IGNORECASE)

    return sub_saying(pattern, text, lambda m: f"it's too close to the {m.group('obj').lower()}", said,
                      "a picture of contact")


def _knocked_flying(text: str, objects: str, said: list[str]) -> str:
    """"nearly knocked the jug flying" -> "nearly knocked the jug over" ("flying" is the knock's, not a speed)."""
    if "flying" not in text.lower():
        return text
    pattern = compiled(_FLYING.format(det=_DET, obj=objects), re.IGNORECASE)

    return sub_saying(pattern, text, lambda m: m.group("knock") + " over", said)


_CLOSENESS_WORDS = (rf"\b{_SUBJECT}(?:{_VERB})\s+(?:(?:even|just|still)\s+)?"
                    rf"(?P<deg>(?:(?:{_JUDGING_DEGREE}|{_PLAIN_DEGREE})\s+){{1,2}})(?:{_CLOSE})\s+")
"""The head of a judged closeness, up to the thing: "it seems to go awfully near "."""
_CLOSENESS_HEAD = re.compile(_CLOSENESS_WORDS, re.IGNORECASE)
"""The head alone, compiled once: every match of the scene's pattern starts with a match of it, so a line
without one needs no scene pattern (a LaTTe run has new names on nearly every sample)."""


def _judged_closeness(text: str, objects: str, said: list[str]) -> str:
    """"it seems to go awfully near that cup" (+ a worry) -> "it's too close to the cup"."""
    low = text.lower()
    if "near" not in low and "close" not in low:
        return text
    if _CLOSENESS_HEAD.search(text) is None:
        return text  # the pattern below starts with these words: without them, no need to build it for this scene
    pattern = compiled(rf"{_CLOSENESS_WORDS}(?:{_DET})?(?P<obj>{objects})\b", re.IGNORECASE)
    worried: bool | None = None
    need = _NEED_QUESTION.match(text)

    def plain(m: re.Match) -> str | None:
        nonlocal worried
        if _ASKED_FOR.search(text[max(0, m.start() - 40):m.start()]):
            return None  # "i'm worried it won't reach, can it go really close to the cup": the closeness asked for
        degree = m.group("deg").strip()
        judging = compiled(rf"\b(?:{_JUDGING_DEGREE})\b", re.IGNORECASE).search(degree) is not None
        if not judging:
            if worried is None:
                worried = _worry_in(text)
            asked = need is not None and need.end() <= m.end() and _NEED_DEGREE.match(degree) is not None
            if not (worried or asked):
                return None
        return f"it's too close to the {m.group('obj').lower()}"

    out = sub_saying(pattern, text, plain, said)
    if out != text and need is not None and need.start() == 0:
        out = out.rstrip(" ?")  # "does it have to go so near the apple?" is no question once said plainly
        lead = re.match(r"^(?:\w+[,\s]+)?(?:why\s+)?(?:does|do|did|must|has|is|why)\s+(?=it's\s+too)", out, re.IGNORECASE)
        if lead is not None:
            out = out[lead.end():]
    return out


def _feared_contact(text: str, objects: str, said: list[str]) -> str:
    """"i'm afraid it'll touch the cup" -> "it's too close to the cup" (with "it", the line's one named thing)."""
    low = text.lower()
    if not any(w in low for w in ("afraid", "scared", "worr", "terrified", "frightened", "nervous", "concerned", "fear")):
        return text
    if _COMPLAINED.search(text):
        return text  # the complaint is said already: the fear is a clause of attitude (`_drop_attitude`)
    pattern = compiled(
        rf"\b(?:(?:i'?m|im|i\s+am|i\s+get|i\s+feel|we'?re|we\s+are)\s+(?:a\s+bit\s+|so\s+|really\s+|very\s+|just\s+)?)?"
        rf"{_FEAR}\s+(?:(?:{_DET})?(?P<obj>{objects})\b|(?P<it>it|them)\b)", re.IGNORECASE)
    named = {n.lower() for n in compiled(rf"\b(?:{objects})\b", re.IGNORECASE).findall(text)}

    def plain(m: re.Match) -> str | None:
        if _DENIED.search(text[max(0, m.start() - 24):m.start()]):
            return None
        obj = m.group("obj")
        if obj is None:
            if len(named) != 1:
                return None
            obj = next(iter(named))
        return f"it's too close to the {obj.lower()}"

    return sub_saying(pattern, text, plain, said)


def _drop_attitude(text: str, said: list[str]) -> str:
    """A clause of worry, dislike or feared contact beside a closeness complaint ("it's too close to the
    cup, i do worry", "..., i am afraid he touch it", "... and i don't like it can it not do that"): dropped."""
    if not _COMPLAINED.search(text):
        return text
    cuts = [m for m in _ATTITUDE_CLAUSE_END.finditer(text)]
    bounds = [0, *[m.start() for m in cuts], len(text)]
    kept: list[str] = []
    dropped: list[str] = []
    for a, b in zip(bounds, bounds[1:], strict=False):
        clause = text[a:b]
        words = clause.strip(" ,;.!?")
        core = re.sub(r"^(?:and|but|so)\s+", "", words, flags=re.IGNORECASE)
        if (core and not _COMPLAINED.search(clause) and _worry_in(core) and _DIRECTION_WORD.search(core) is None
                and len(core.split()) <= 12):
            dropped.append(core)
            continue
        kept.append(clause)
    if not dropped or not "".join(kept).strip(" ,;.!?"):
        return text
    out = "".join(kept).strip(" ,;")
    said.append(f"the worry {', '.join(repr(d) for d in dropped)} dropped beside the complaint")
    return out
