"""A request asked as a negative question: "couldn't it be lower?", "can it not hurry up" want lower, and hurry; and a
complaint asked as one ("is it just me or is this painfully slow?").

Why: the negation reader took the "n't" and the "not" of such questions as negating the way after them, so
"couldn't it be lower" went HIGHER and "could it not go faster" SLOWER, the worst failure there is (round 15:
found on the tuning sets' "why is it taking so long, can it not hurry up", "could it not hurry?"). A negative
question about the arm is a suggestion: the speaker asks why it does not do that.

Only these forms are read so: a modal with "n't" before the arm's subject ("couldn't it", "can't you",
"wouldn't the arm"), and "can it not" / "could it not" with "it" or the arm as the subject. "Could YOU not ..."
stays as typed: said to a person it is the polite "please stop" ("could you not swing it left"). A degree word
anywhere after it in its clause ("couldn't it go so fast", "can it not brush past the cup so closely") keeps the
negation: that asks for less of it.

Round 23 (set 23, after its measurement: someone who asks only rhetorical questions, nine lines refused as questions
or asked): a complaint asked as a question of what the arm is meant to do ("is it supposed to be scraping the cup like
that?", "does it really have to take all day?", "who taught it to fly so low over the table?"), of a prize for it ("is
there some prize for rushing past the apple?") or of the cost of asking ("is it too much to ask for faster and a little
higher?"). Said plainly: "it's scraping the cup like that", "it takes all day", "faster and a little higher, please".
Only with a word that says it is too much (`_PICTURE_CUE`: "like that", "all day", a verb of contact or of haste; or,
after "does it have to" and "who taught it to", a degree, "so low") for the first three; a plain question ("is it
supposed to go left here?", "is it supposed to be that low?") stays a question.
"""

from __future__ import annotations

import re

_DEGREE = r"(?![^,.;:!?]*\b(?:so|that|this|as|too|such|keep|stay)\b)"
_CONTRACTED = re.compile(
    r"\b(?P<modal>can'?t|cannot|couldn'?t|wouldn'?t|won'?t)\s+(?=(?:it|you|we|the\s+(?:arm|robot|spoon|path))\s+" + _DEGREE + r")",
    re.IGNORECASE)
_UNCONTRACTED = {"can't": "can", "cant": "can", "cannot": "can", "couldn't": "could", "couldnt": "could",
                 "wouldn't": "would", "wouldnt": "would", "won't": "will", "wont": "will"}
_NOT_AFTER = re.compile(
    r"\b(?P<modal>can|could)\s+(?P<subject>it|the\s+(?:arm|robot|spoon|path))\s+not\s+" + _DEGREE, re.IGNORECASE)


_JUST_ME = re.compile(
    r"^\s*(?:(?:honestly|seriously|ok|okay|so|um|hmm)\s*,?\s+)?(?:is\s+it\s+(?:just\s+)?me|am\s+i\s+(?:crazy|mad|wrong|imagining\s+it))"
    r"\s*,?\s+or\s+(?P<verb>is|are|was|does|do)\s+(?P<subject>this|that|it|the\s+[a-z]+(?:\s+[a-z]+)?)\s+(?P<rest>[^?]+?)\s*\?*\s*$",
    re.IGNORECASE)
"""Round 15 (set 14, tuning): "is it just me or is this painfully slow?" is a complaint, no question (it was refused as
one): read as "this is painfully slow"."""


def read_rhetorical_request(text: str) -> tuple[str, str | None]:
    """(the line with the question's negation taken out, or its complaint said plainly, a note), or (text, None)."""
    m = _JUST_ME.match(text)
    if m is not None:
        verb = m.group("verb").lower()
        if verb in ("is", "are", "was"):
            out = f"{m.group('subject')} {verb} {m.group('rest')}"
        else:
            out = f"{m.group('subject')} {m.group('rest')}"
        return out, f"read {text!r} as {out!r}: a complaint asked as a question"
    out = _CONTRACTED.sub(lambda m: _UNCONTRACTED[m.group("modal").lower()] + " ", text)
    out = _NOT_AFTER.sub(lambda m: f"{m.group('modal')} {m.group('subject')} ", out)
    if out == text:
        return text, None
    return out, f"read {text!r} as {out!r}: a negative question asks for the change, it does not deny it"


_ARM = r"(?:it|this|that|the\s+(?:arm|robot|spoon|thing|tool|path|motion))"
_MEANT_TO = re.compile(
    rf"^\s*(?:(?:so|and|honestly|seriously|um|er)\s*,?\s+)?(?:is|was)\s+{_ARM}\s+(?:really\s+)?(?:suppos[a-z]*|meant)\s+to\s+"
    r"(?P<be>be\s+)?(?P<rest>[^?]+?)\s*\?+\s*$", re.IGNORECASE)
_HAS_TO = re.compile(
    rf"^\s*(?:(?:so|and|honestly|seriously|um|er)\s*,?\s+)?(?:(?:why\s+(?:does|do)|must|should)\s+{_ARM}\s+"
    r"(?:really\s+|always\s+)?(?:(?:have|need)\s+to\s+)?"
    rf"|(?:does|do)\s+{_ARM}\s+(?:really\s+|always\s+)?(?:have|need)\s+to\s+)(?P<rest>[^?]+?)\s*\?+\s*$", re.IGNORECASE)
"""Not "does it go too far left?": without "have to" (or "why", "must"), a yes-or-no question about the motion."""
_TAUGHT_TO = re.compile(rf"^\s*who\s+(?:taught|told|asked)\s+{_ARM}\s+to\s+(?P<rest>[^?]+?)\s*\?+\s*$", re.IGNORECASE)
_PRIZE_FOR = re.compile(
    r"^\s*(?:is\s+there|do\s+(?:we|you|i)\s+get|does\s+it\s+get)\s+(?:some|a|an|any)\s+(?:kind\s+of\s+)?"
    r"(?:prize|medal|award|reward|bonus|trophy|cup)\s+for\s+(?P<rest>[a-z]+ing\b[^?]*?)\s*\?+\s*$", re.IGNORECASE)
_TOO_MUCH_TO_ASK = re.compile(
    r"^\s*(?:is|would)\s+it\s+(?:be\s+)?too\s+much\s+to\s+ask\s+(?:for\s+(?:it\s+to\s+)?)?(?P<rest>[^?]+?)\s*\?+\s*$",
    re.IGNORECASE)
_X_TOO_MUCH_TO_ASK = re.compile(
    r"^\s*(?:is|would)\s+(?!it\b)(?P<rest>[^?]+?)\s+(?:be\s+)?too\s+much\s+to\s+ask(?:\s+for)?\s*\?+\s*$", re.IGNORECASE)
"""The request itself before "too much to ask" ("is 1.5 cm higher too much to ask?": after "is", the amount read as a
state, "it is 1.5 cm ...", and the change went by the plain step, the amount dropped without a word; set 23's amounts)."""
_PICTURE_CUE = re.compile(
    r"\blike\s+(?:that|this|a|an)\b|\ball\s+day\b|\bforever\b|\bages\b|\b(?:scrap|jab|bash|crash|clip|bump|hit|"
    r"brush|graz|crawl|creep|rush|rac|dawdl|poke|prod|smash|whack)[a-z]*\b", re.IGNORECASE)
"""What the arm is asked about doing that says it is too much by itself: a picture ("like that", "all day") or a verb of
contact or of haste. A bare degree is not enough for "is it supposed to be that low?": the tuning data keeps that a
question (it may be one), while "does it have to be that low?" was read as the complaint before this round."""
_DEGREE_CUE = re.compile(r"\b(?:so|that|this|too)\s+(?:\w+ly\s+)?(?:slow|fast|quick|high|low|far|slowly|quickly|hard)\b",
                         re.IGNORECASE)
_CLOSENESS = re.compile(r"\b(?:close|closer|near|nearer|closely)\b", re.IGNORECASE)
"""Closeness asked about ("does it have to go so near the apple?") is read by `near_talk` from the question itself."""


def _third_person(rest: str) -> str:
    """`rest` with its first word, a verb, said of "it" ("take all day" -> "takes all day", "fly" -> "flies")."""
    verb, _, tail = rest.partition(" ")
    low = verb.lower()
    if low in ("have", "be"):
        said = {"have": "has", "be": "is"}[low]
    elif re.search(r"(?:s|sh|ch|x|z|o)$", low):
        said = verb + "es"
    elif re.search(r"[^aeiou]y$", low):
        said = verb[:-1] + "ies"
    else:
        said = verb + "s"
    return f"{said} {tail}".strip()


def read_complaint_question(text: str) -> tuple[str, str | None]:
    """(the line's rhetorical complaint said plainly, a note), or (text, None): see the module docstring (round 23)."""
    out = None
    if (m := _TOO_MUCH_TO_ASK.match(text) or _X_TOO_MUCH_TO_ASK.match(text)) is not None:
        out = f"{m.group('rest')}, please"
    elif (m := _PRIZE_FOR.match(text)) is not None:
        out = f"it's {m.group('rest')}"
    else:
        for pattern, cues in ((_MEANT_TO, (_PICTURE_CUE,)), (_HAS_TO, (_PICTURE_CUE, _DEGREE_CUE)),
                              (_TAUGHT_TO, (_PICTURE_CUE, _DEGREE_CUE))):
            m = pattern.match(text)
            if m is not None and any(c.search(m.group("rest")) for c in cues) and not _CLOSENESS.search(m.group("rest")):
                rest = m.group("rest")
                out = f"it's {rest}" if m.groupdict().get("be") or re.match(r"[a-z]+ing\b", rest, re.IGNORECASE) \
                    else f"it {_third_person(rest)}"
                break
    if out is None:
        return text, None
    return out, f"read {text!r} as {out!r}: a complaint asked as a question"
