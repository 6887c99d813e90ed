"""Words that sound like a direction, degree or amount word, read as it only where the slot says so (issue 14).

Why: people dictate to the assistant, and voice typing writes what it hears: "write" for right, "to"
for too, "hole" for whole, "fore" for four. Chat typing does the same by hand ("les fast", "tto
fast"). These are real words, so the typo reader (`typos`) never touches them, and each one broke a
reader the worst way: "tto fast" and "les fast pls" went FASTER (the "too" and the "less" were lost,
leaving "fast"), "to slow, hurry up" asked, "rite a bit" and "the hole feeding is too fast" were
refused.

How: a small table, one compiled pattern per homophone, each matching only in a slot where the
homophone cannot be the word it is: "to" before a degree word at the start of a clause (not "to slow
down", an infinitive); "write" / "rite" after "to the" or before a small amount at a move's start,
never before a thing written ("write a note", "write that down"); "hole" between an article and a
word for the whole motion ("the hole thing"), never "a hole in the table"; "fore" and "to" before a
unit or "times". A word is otherwise left as typed, so real near misses stay themselves. Each
reading is reported like a typo (`typos.Correction`).
"""

from __future__ import annotations

import re

_DEGREE = r"(?:fast|quick|quickly|slow|slowly|high|low|close|near|far|speedy|rushed|jerky|rough|sluggish|much|tight)"
_NO_VERB_AFTER = r"(?!\s+(?:down|up|it|things|them|the|this|that|her|him|its|our|your|to\s+a|you|me|us|in\s+on)\b)"


def _after(words: str) -> str:
    """A lookbehind for any of the space-separated `words` (each fixed-width, as `re` needs)."""
    return "|".join(rf"(?<=\b{w}\s)" for w in words.split())


_CLAUSE_START = rf"(?:^|(?<=[,;:.!?]\s)|(?<=[,;:.!?])|{_after('and but so oh ugh argh hmm hm wow man dude bro jeez geez god gosh yikes omg lol sorry honestly seriously literally ok okay yeah yep nope well')})"
"""Where a clause starts: the line's start, punctuation, a joining word or an interjection typed without its comma
("ugh to slow", "honestly to high": words11, they went the wrong way)."""
_SMALL = r"(?:a\s+(?:bit|little|tad|touch|smidge|smidgen|fraction|hair)|abit|slightly|some)"
_MOVE_BEFORE = (rf"(?:^|(?<=[,;:.!?]\s)|{_after('go move shift nudge scoot slide bit more further slightly and then it little tad over way too')})")
_WHOLE_NOUN = (r"(?:thing|path|way|route|motion|movement|move|run|routine|feeding|trajectory|process|cycle|sequence|"
               r"journey|trip|job|task|approach|lot|time|sweep|pass|arc|operation|manoeuvre|maneuver)")
_UNIT = r"(?:cm|mm|m|cms|mms|centimet\w*|millimet\w*|mil|mils|inch(?:es)?|in|times|x)"

HOMOPHONES: tuple[tuple[re.Pattern, str], ...] = (
    # "its to hi", "a bit lo", "go a bit hire": a height after a degree word, with nothing after it that a verb or a
    # greeting would take ("hi there", "hire a van" stay)
    (re.compile(rf"(?:{_after('too to so bit tad very really quite way more little slightly touch')})hi"
                rf"(?=\s*(?:$|[,.!?;]|(?:over|above|near|by|around|at|now|please|pls|up)\b))", re.IGNORECASE), "high"),
    (re.compile(rf"(?:{_after('too to so bit tad very really quite way more little slightly touch')})lo"
                rf"(?=\s*(?:$|[,.!?;]|(?:over|above|near|by|around|at|now|please|pls|down)\b))", re.IGNORECASE), "low"),
    (re.compile(rf"(?:{_after('bit tad little slightly touch much way lot')})hire"
                rf"(?=\s*(?:$|[,.!?;]|(?:please|pls|now|up|over|above|near|by|around|at|than)\b))", re.IGNORECASE), "higher"),
    # words10: "move it foreword a bit": the book's foreword only after an article or an owner
    (re.compile(r"(?<!\bthe\s)(?<!\ba\s)(?<!\bits\s)(?<!\bthis\s)(?<!\bthat\s)(?<!\bher\s)(?<!\bhis\s)(?<!\bmy\s)"
                r"(?<!\byour\s)\bforewords?\b", re.IGNORECASE), "forward"),
    # words10: "way two fast four me": "four" / "fore" heard for "for" before a person
    (re.compile(r"\b(?:four|fore)(?=\s+(?:me|us|him|her|them|you)\b)", re.IGNORECASE), "for"),
    # "too fare from the bowl", "to clothes to the apple": far and close heard after a degree word
    (re.compile(rf"(?:{_after('too to so how that bit way')})fare(?=\s*(?:$|[,.!?;]|(?:from|away|off|out|back|left|right)\b))",
                re.IGNORECASE), "far"),
    (re.compile(rf"(?:{_after('too to so very quite bit way getting got get come comes coming go goes going')})clothes"
                rf"(?=\s*(?:$|[,.!?;]|(?:to|by|near|with)\b))", re.IGNORECASE), "close"),
    # "hit the breaks", "slam on the breaks": the brakes
    (re.compile(r"(?P<pre>\b(?:hit|hits|hitting|slam|slams|slamming|put|puts|putting|apply|applies|applying|tap|tapping|"
                r"touch)\s+(?:on\s+)?the\s+)breaks\b", re.IGNORECASE), "brakes"),
    # "tto fast", "tooo fast": a doubled letter of "too" before a degree word
    (re.compile(rf"\btt+o+(?=\s+{_DEGREE}\b)", re.IGNORECASE), "too"),
    # "to fast near the cup", "ok, to slow": "to" opening a clause before a degree word (not "to slow down")
    # (never before an adverb: "and to quickly go left" is an infinitive)
    (re.compile(rf"{_CLAUSE_START}to(?=\s+(?!quickly|slowly){_DEGREE}\b{_NO_VERB_AFTER})", re.IGNORECASE), "too"),
    # safety10: "a tad more too the left", "over too the right": "too" before a determiner after a word of moving or of
    # degree is the preposition (a "too" of complaint needs an adjective after it; the side went the other way)
    (re.compile(rf"(?:{_after('more bit tad over go move shift way further slightly little nudge it closer nearer back up down')})"
                r"too(?=\s+(?:the|your|my|its)\s+[a-z])", re.IGNORECASE), "to"),
    # words10: "its two close to the bowl", "way two fast": "two" heard for "too" before a degree word (no amount is a
    # bare number before an adjective; "the two close ones", "two slow passes" stay numbers)
    (re.compile(rf"(?<!\bthe\s)(?<!\bthese\s)(?<!\bthose\s)(?<!\bboth\s)(?<!\ball\s)\btwo(?=\s+(?:{_DEGREE}|many)\b"
                r"(?!\s+(?!(?:is|was|as|this|has|does|always|pls|plus|thanks|us)\b)[a-z]+s\b)(?!\s+ones?\b))",
                re.IGNORECASE), "too"),
    # words10: "a tad more too the left", "move it too the cup": "too" before an article is always "to"
    (re.compile(r"\btoo(?=\s+(?:the|my|your|his|her|their)\s)", re.IGNORECASE), "to"),
    # words10: "a bit more pu", "go pu a little": "pu" typed for "up" after a move or a degree word, before the
    # line's end or an amount ("pu" alone is a word: it stays)
    (re.compile(rf"(?:{_after('more bit tad little touch slightly go move it nudge lift')})pu"
                r"(?=\s*(?:$|[,.!?;]|(?:please|pls|plz|now|a\s+(?:bit|little|tad|touch)|slightly|more|again)\b))",
                re.IGNORECASE), "up"),
    # "les fast pls", "les high": "less" before a degree word or a room / speed noun
    (re.compile(rf"\bles(?=\s+(?:{_DEGREE}|speed|room|space|clearance|gap|haste|rushing)\b)", re.IGNORECASE), "less"),
    # "to the write", "more to the rite": a side slot
    (re.compile(r"(?P<pre>\b(?:to|on|towards?|over\s+to)\s+(?:the|your|my|its)\s+)(?:write|rite)\b", re.IGNORECASE), "right"),
    # "rite a bit", "go write a little": a move's start and a small amount after it (alone, "go rite" stays: a word)
    (re.compile(rf"{_MOVE_BEFORE}(?:write|rite)(?=\s+{_SMALL}\b)", re.IGNORECASE), "right"),
    # "shift a bit write", "a tad more rite": after a degree word no verb "write" fits, even at the end
    (re.compile(rf"(?:{_after('bit tad touch more little slightly smidge')})(?:write|rite)"
                rf"(?=\s*(?:$|[,.!?;]|(?:please|pls|plz|now|then|again|side)\b))", re.IGNORECASE),
     "right"),
    # "the hole thing", "the hole feeding": the whole motion
    (re.compile(rf"(?:{_after('the this that its my our')})hole(?=\s+{_WHOLE_NOUN}\b)", re.IGNORECASE), "whole"),
    # "fore cm lower", "to times faster": an amount before a unit
    (re.compile(rf"\bfore(?=\s*{_UNIT}\b)", re.IGNORECASE), "four"),
    (re.compile(rf"(?<=\bby\s)to(?=\s*{_UNIT}\b)|^to(?=\s+(?:cm|mm|centimet\w*|millimet\w*|inch(?:es)?|times)\b)",
                re.IGNORECASE), "two"),
)
"""(pattern, the word meant), applied in order (a height, far or close heard first, so "to clothes" then reads as
"too close"): compiled once, at import. A group `pre` is context kept as typed."""

_GATE = re.compile(r"\b(?:tt+o+|to|too\s+(?:the|my|your|his|her|their)|two|pu|foreword|forewords|four|les|write|rite|hole|fore|hi|lo|hire|fare|clothes|breaks)\b", re.IGNORECASE)


def read_homophones(text: str) -> tuple[str, list[tuple[str, str]]]:
    """The text with each homophone in its slot replaced, and (typed, meant) per replacement."""
    if not _GATE.search(text):
        return text, []
    fixes: list[tuple[str, str]] = []
    for pattern, meant in HOMOPHONES:
        def one(m: re.Match, meant: str = meant) -> str:
            pre = m.groupdict().get("pre") or ""
            typed = m.group(0)[len(pre):]
            fixes.append((typed, meant))
            return pre + (meant.capitalize() if typed[:1].isupper() else meant)
        text = pattern.sub(one, text)
    return text, fixes
