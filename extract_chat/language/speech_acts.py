"""What kind of line it is before what it asks: an opener, a question, a description.

Why: the direction words (`polarity`) and the embedding read any sentence as a request.
Three kinds of line are not requests, and reading them as one moves the arm unasked:

- an opener: "right" at the start of a line is often "OK" ("right, now a bit lower",
  "ok right, faster please"); read as a direction it adds a move to the right. It counts
  as an opener when a discourse word follows it ("now", "so", "then", "next", "let's")
  or a word of assent precedes it ("ok", "alright", "yes"). A bare "right, go higher"
  could be either (two corrections, or "OK, go higher"): the matcher asks.
- a closing tag question (", right?", ", ok?") asks for agreement: it is dropped.
- a question about the scene or the motion: "is it too close to the bowl?", "how fast is
  it going?", "did it hit the cup?" ask for an answer, not a change; they start with a
  question word or an inverted verb and its subject, and are one clause ("are you
  kidding me, it's way too close to the jug" is a complaint after a rhetorical question;
  "is too much fast" has no subject: it is a statement). Questions that are requests ("can it go higher?",
  "is it possible to go faster?", "how about further from the cup?") and complaints
  ("how come it's so slow") are not caught: they start differently.
- a description of a scene object: "the cup is on the right", "the bowl is to the left
  of the cup" say where (or how) things are: the object, a copula, then a place or a
  state ("on", "to", "near", "fine", "red"). A complaint said the same way ("the cup is too
  close") carries "too", "so", "enough" or a negation and stays a correction.

All three work on the text as the matcher reads it (lower case, scene object names
masked to "object" for the description, so any name of the scene counts).
"""

from __future__ import annotations

import re

from extract_chat.language.dialect_words import well_as_very

_ASSENT = r"(?:ok(?:ay)?|alright|all\s+right|yes|yeah|yep|so|well|good|great|fine)"
_OPENER = re.compile(
    rf"^\s*(?:(?P<assent>{_ASSENT}|right)\s*[,.!]?\s+)?right\s*(?:[,.!;:]+\s*|\s+(?=then\b|so\b|ok(?:ay)?\b|let'?s\b|lets\b|let\s+me\b|got\s+it\b|i\s+see\b|"
    r"fair\s+enough\b|i\s+guess\b|cool\b|sure\b|yeah\b|yep\b))"
    # typed without its comma, "right" is "OK" only before one of these ("right ok let me think", "right i see")
    r"(?P<next>(?:now|so|then|next|ok(?:ay)?|and\s+now|let'?s|lets|let\s+me|good|great|got\s+it|i\s+see|"
    r"fair\s+enough|i\s+guess|cool|sure|yeah|yep|"
    # round 20 (val20): an approval after it ("right, grand, now slower at the bowl" asked whether to go right)
    r"grand|lovely|brilliant|nice|perfect|champion|smashing|splendid|excellent|thanks|cheers|ta|"
    # asks10: a person said to be ready ("right, she's ready, a little slower near the mouth"): "right" is "OK"
    r"(?:she|he|they|we|i|you)(?:'s|'re|'m|\s+is|\s+are|\s+am)\s+(?:all\s+)?(?:ready|set|seated|settled|waiting|comfortable|"
    r"hungry|awake|here|back)(?!\s+(?:to\s+the|on\s+the|of\s+the)\b))\b)?",
    re.IGNORECASE,
)
_QUESTION = re.compile(
    r"^\s*(?:(?:so|and|but|ok(?:ay)?|hmm+|wait|um+|uh+|hey|quick\s+question)[,\s]+)?"
    r"(?:(?:is|are|was|were|isn'?t|aren'?t|has|does|did|doesn'?t|didn'?t)\s+"
    r"(?:it|this|that|the|there|we|you|i|my|your|our|its|he|she|they)\b|"
    # "do it faster", "do something about the cup", "have it go lower" are requests
    r"(?:do|don'?t)\s+(?:you|we|i|they)\b|"
    # ("by how much did you raise it" raised the path: the question opened on "by")
    r"(?:by\s+)?(?:how|what(?!\s+an?\b)|what'?s|where|where'?s|which|who|whose)\b)(?P<rest>[^,;.!?]*)"
    # round 15: an aside after the question ("how fast can it go, in theory?" went FASTER)
    r"(?:\s*,\s*(?:in\s+theory|out\s+of\s+(?:interest|curiosity)|just\s+(?:curious|wondering|asking)|i\s+wonder|by\s+the\s+way|"
    # (round 20, set 20 after its measurement: a filler, "how far is the water jug from the robot, um?" went FURTHER)
    r"btw|roughly|approximately|exactly|though|then|mate|again|at\s+most|at\s+best|max|um+|uh+|erm+|hmm+|eh))?(?:[?.!\s]*)$",
    re.IGNORECASE,
)
_REQUEST_QUESTION = re.compile(
    r"^\s*(?:(?:so|and|but|ok(?:ay)?|hmm+|wait|um+|uh+|hey|quick\s+question)[,\s]+)?"
    r"(?:(?:is|are)\s+(?:it|there)\s+(?:\w+\s+)?(?:possible|a\s+(?:way|chance)|any\s+(?:way|chance))|how\s+about|what\s+about|"
    r"what\s+if|how\s+come|what'?s\s+(?:taking|with|the\s+(?:hold\s*up|rush|hurry))|do\s+you\s+(?:mind|think)|"
    r"does\s+it\s+(?:have|need)\s+to|do\s+you\s+(?:have|need)\s+to|have\s+you\s+got\s+to|"
    # a question that complains of slowness: "is it even moving?", "did it fall asleep?", "are we there yet?"
    r"(?:is|was)\s+it\s+(?:even|actually|still|really)\s+moving|(?:did|has)\s+it\s+(?:fall(?:en)?|gone|dozed\s+off)\s*(?:asleep)?|"
    r"are\s+we\s+there\s+yet|"
    # "how fast it goes makes me jumpy", "how quick it moves is scary": the how-clause is the subject of a
    # remark about the speed, no question (`speed_talk` reads what it wants)
    r"how\s+(?:fast|quick(?:ly)?|slow(?:ly)?|speedily)\s+(?:it|the\s+(?:arm|robot|thing))\s+[a-z]+\s+(?:\w+\s+)?"
    r"(?:makes|made|gives|gave|scares|frightens|terrifies|worries|puts|bothers|gets|freaks|is|was|'s)\b|"
    # a reason asked for what the motion does: "is there a reason it's hugging the jug?" (a reason for a
    # thing, "is there a reason for the speed?", stays a question)
    r"(?:is\s+there\s+)?(?:a|any)\s+(?:good\s+|particular\s+|special\s+)?reason\s+(?:why\s+|that\s+)?"
    r"(?:it|the\s+(?:arm|robot|motion|path|spoon))(?:'s|\s+(?:is|keeps|has\s+to|needs\s+to|always|\w+s))\b|"
    # a negative question that judges the motion: "isn't it a bit too low?", "isn't that a bit close to the cup"
    r"(?:isn'?t|aren'?t|wasn'?t|ain'?t)\s+(?:it|that|this|the\s+(?:arm|path|motion|robot))\s+(?:(?:a\s+)?(?:bit|little|tad|touch)\s+|"
    r"(?:way|far|rather|quite|kind\s+of|sort\s+of|kinda|pretty|just|even)\s+)*(?:(?:too|so|a\s+bit|a\s+little|rather|quite|"
    r"bit|little|tad)\s+)?(?:close|near|far|high|low|fast|slow|quick|left|right|forward|back|tight)\w*\b|"
    # a question of need is a complaint: "is it really necessary to go this fast?", "do we really need to be so close?"
    r"(?:(?:is|was)\s+(?:it|this|that)\s+(?:really\s+|absolutely\s+|strictly\s+)?(?:necessary|needed|essential|required)\s+to|"
    r"(?:do|does|did)\s+(?:we|you|it)\s+(?:really\s+|actually\s+)?(?:need|have)\s+to)\b(?=[^?]*\b(?:so|this|that|such|too)\s+\w+))",
    re.IGNORECASE,
)
_DESCRIPTION = re.compile(
    # (round 16, val16: "the cup's alright, it's the apple it's too close to" asked: "'s" was only read after a space)
    r"^\s*(?:(?:but|and|so|ok(?:ay)?|hmm+|look|well|see)[,\s]+)?(?:the|this|that|my|your|our)\s+object"
    r"(?:\s+(?:is|are|was|were|sits|sit|stands|stand|looks|seems|lies|rests)|\s*'s)\s+(?:\w+ly\s+)?"
    r"(?:on|in|at|to|near|next|beside|behind|by|under|over|above|below|left|right|here|there|fine|ok|okay|full|empty|"
    r"alright|all\s+right|safe|good|great|perfect|"
    r"where|nice|lovely|pretty|beautiful|red|green|blue|yellow|white|black|shiny|new|old|mine|yours|"
    # a comparison of scene objects: "the apple is higher than the cup"
    r"(?:a\s+bit\s+|a\s+little\s+|much\s+|slightly\s+)?(?:higher|lower|taller|shorter|closer|nearer|further|farther|bigger|"
    r"smaller)\s+than)\b",
    re.IGNORECASE,
)
_COMPLAINT_WORDS = re.compile(r"\b(?:too|so|enough|not|way|n't|never|always|still)\b|n't\b", re.IGNORECASE)
_PLACED_TOO = re.compile(
    r"^\s*(?:(?:but|and|so|ok(?:ay)?|hmm+|look|well|see|honestly)[,\s]+)?(?:the|this|that|my|your|our)\s+"
    r"(?:object|(?!(?:arm|robot|gripper|tool|path|hand|spoon|fork|motion|movement|trajectory|route|end|tip)\b)[a-z]+)\s+"
    r"(?:is|are|was|were|sits|sit|stands|stand|looks|seems|'s|lies|rests)\s+(?:(?:a\s+bit|a\s+little|way|far|much|really|"
    r"just|kind\s+of|slightly)\s+)?(?:too|so|very|dangerously|awfully|pretty)\s+(?:close|near|far)\s+(?:to|from)\s+"
    r"(?:the|its|that|this|my|your)\s+(?:(?:table|desk|bench|counter|shelf)(?:'s)?\s+)?(?:edge|side|end|wall|corner|rim|"
    r"front|back|middle|centre|center|object|window|sink|fridge|door|stove|oven|drawer|others?)"
    r"(?:\s+of\s+(?:the|its|that|this)\s+[a-z]+)?\s*[.!]*\s*$",
    re.IGNORECASE,
)
"""safety8: a scene object said too close to, or too far from, another thing that is no part of the motion ("the
cup is too close to the edge", "the bowl is dangerously near the rim of the table"): where the things are, no
request of the arm (it moved FURTHER from the cup). "The cup is too close" alone, or "... to the arm", complains."""


_TAG = re.compile(r",\s*(?:right|ok(?:ay)?|yeah|yes|no|eh|huh|innit|correct)\s*\?+\s*$", re.IGNORECASE)


def strip_tag(text: str) -> tuple[str, str | None]:
    """(text without a closing tag question, a note): "it's too slow, right?" asks for
    agreement; its "right" is no direction."""
    m = _TAG.search(text)
    if m is None or not text[:m.start()].strip():
        return text, None
    return text[:m.start()].rstrip(), f"read the closing {text[m.start():].strip(' ,')!r} as a tag question"


_TAGGED_STATE = re.compile(
    r"(?:^|(?<=[,;.!?]\s))(?P<like>like,?\s+)?(?P<state>(?:(?:proper|well|dead|really|so|very|bare|mad|right|pretty|"
    r"rather|a\s+bit|too|way\s+too)\s+){0,3}(?:slow|fast|quick|sluggish|speedy|high|low|close|near|far|rushed|pokey)\b)"
    r",?\s+(?:innit|isn'?t\s+it|ain'?t\s+it|eh)\b\s*\??", re.IGNORECASE)
"""round 18 (val18): a bare state with a tag question ("dead slow innit", "like proper dead slow innit"): the tag
says it is a statement of how the motion is, so it is read as "it's dead slow" (alone, "dead slow" is the order, and
the line went SLOWER)."""


def read_tagged_state(text: str) -> tuple[str, str | None]:
    """(text with a tagged bare state said as "it's <state>", a note); unchanged and None when it has none."""
    said: list[str] = []

    def state(m: re.Match[str]) -> str:
        said.append(m.group(0).strip())
        # (a "like" before it is the filler: "like, proper dead slow innit"; "proper well slow" is "proper very slow")
        return well_as_very("it's " + m.group("state"))

    out = _TAGGED_STATE.sub(state, text)
    if not said:
        return text, None
    return out, f"read {', '.join(repr(w) for w in said)} as a statement of how the motion is (a tag question)"


def strip_opener(text: str) -> tuple[str, str | None, bool]:
    """(text without an opening "right" that means "OK", a note, ambiguous).

    `ambiguous`: the line starts with a bare "right," before more words, which may be
    a direction or "OK" (the matcher asks when the rest has direction words too)."""
    m = _OPENER.match(text)
    if m is not None and m.group("next") and m.end() >= len(text.rstrip(" .!?")):
        # the whole line is an assent typed without its comma: "right ok", "right i see"
        return text[m.start("next"):].strip(), f"read the opening {text[:m.start('next')].strip()!r} as 'OK'", False
    if m is None or m.end() >= len(text.rstrip(" .!?")):
        return text, None, False
    if m.group("assent") or m.group("next"):
        cut = m.start("next") if m.group("next") else m.end()
        opening = text[:cut].strip(" ,.!;:")
        return text[cut:].strip(), f"read the opening {opening!r} as 'OK', not as a direction", False
    return text, None, True


def is_question(text: str) -> bool:
    """A question about the scene or the motion, not a request (see the module docstring)."""
    return bool(_QUESTION.match(text)) and not _REQUEST_QUESTION.match(text)


_STATEMENT = re.compile(
    r"^\s*(?:(?:but|and|so|ok(?:ay)?|hmm+|look|well|see)[,\s]+)?(?:(?:the|this|that|my|your|our)\s+)?(?:object|it|they)\s+"
    r"(?:is|are|was|were|sits|sit|stands|stand|looks|seems|'s|lies|rests)\b",
    re.IGNORECASE,
)
"""A clause that says what a thing is like (a description, or a complaint said the same way)."""
_CLAUSE = re.compile(r"\s*(?:[,;.!?]+|\b(?:so|and|but|then)\b)\s*", re.IGNORECASE)


def is_description(masked: str) -> bool:
    """A statement about where a scene object is (`masked`: names replaced by "object").
    Several descriptions are one ("the bowl is fine, the cup is closer"); a description
    followed by a clause that is none ("the bowl is empty now, you can get closer to it")
    gives the reason for a request, which the matcher reads."""
    clauses = [c for c in _CLAUSE.split(masked) if c and c.strip()]
    if len(clauses) > 1 and not all(_STATEMENT.match(c) for c in clauses):
        return False
    return bool(_PLACED_TOO.match(masked)) or (bool(_DESCRIPTION.match(masked)) and not _COMPLAINT_WORDS.search(masked))


_REPORTED = re.compile(
    r"^\s*(?:(?:so|and|but|well|honestly|apparently|fyi|btw)[,\s]+)?"
    r"(?P<who>(?:the|my|our|his|her|their|one\s+of\s+(?:the|my|our))\s+[a-z]+(?:\s+[a-z]+)?|everyone|everybody|people|"
    r"someone|somebody|they|he|she|mum|mom|dad|nan|gran|grandma|grandad)\s+"
    r"(?:says|said|reckons|reckoned|thinks|thought|feels|felt|told\s+(?:me|us)|tells\s+(?:me|us)|mentioned|complained|"
    r"complains|keeps\s+saying|kept\s+saying|noticed|reckon|think|say|reports|reported|insists|swears)\s+(?:that\s+)?"
    r"(?=(?:it|it's|its|the\s+(?:arm|robot|motion|movement|path|spoon|thing|whole\s+thing)|this|that)\b)",
    re.IGNORECASE,
)
"""pace9: speech reported from someone else ("the pharmacist says it moves too quickly overall", "my boss reckons it's
far too slow"): what they say about the arm is the complaint; the reporter is no object ("pharmacist" was read as
the scene's pill organiser, and it asked)."""


def strip_reported(text: str) -> tuple[str, str | None]:
    """(the reported words alone, a note) or (text, None)."""
    m = _REPORTED.match(text)
    if m is None or not text[m.end():].strip():
        return text, None
    return text[m.end():], f"read {text[:m.end()].strip()!r} as speech reported: the words after it are the complaint"
