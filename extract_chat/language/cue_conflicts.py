"""The cue-conflict guard: ask instead of acting when a line holds a cue that conflicts with
the reading chosen and that no reader has explained.

Why: most lines acted on wrongly read one surface word of one kind (a direction word, a speed
word) while the line also carried a cue of another kind: "the speed needs to come down" went
DOWN (a speed noun beside a height word), "from up here it looks too close to the apple" went
UP (the "up" is a place the speaker stands), "back in five, don't do anything" went BACK (a
time), "drop whatever you're holding" went DOWN (a release, which no feature does), "dont go
til he opens up" went DOWN (a wait), "slower than a wet weekend" went SLOWER (a simile that says
it IS slow). Ten rounds fixed such lines one by one; this guard asks one question of every
result that acts, at one place (the matcher's last check): does the line hold a cue that
contradicts the chosen change and that the change does not account for? The note names the cue.

How, per kind of cue (each a class of wording, never one line):
- a NON-MOTION PHRASE holds the direction word that decided (a place: "from up here", "down
  under", "down the hall"; a time: "back in five", "be right back", "back in my day"; a phrasal
  verb whose particle is no direction: "giddy up", "build up", "opens up"; an act no feature
  does: "drop whatever", "put it back", "bring it back to the bowl"): with the phrase blanked,
  no word on that axis points the chosen way any more;
- an AXIS NOUN of another axis governs the direction word ("the speed ... come down", "the
  pace is way up there"): a height or depth change chosen while the part names the speed and
  nothing acted changes the speed;
- a DISTANCE PHRASE beside a speed reading ("don't hold back from her mouth"): a speed change
  chosen while the part says "back/away from the <object>" and nothing acted changes a distance;
- a WAIT or a CONDITION of time ("til he opens up", "after feeding, ..."): no feature waits;
- a SIMILE ("slower than a wet weekend", "higher than a kite"): it describes the motion as it
  is, so which way it asks for is not said;
- a line that asks for NO change ("don't do anything", "leave it alone") yet acted;
- a COUNT the result falls short of ("sort both" with one change done): half a request;
- "to <adjective>" with no verb ("to high"): likely "too high", a complaint the other way.
- WORDS OF ANOTHER LANGUAGE before a place ("pavoli near the bowl please", "thodu dhire near her mouth"):
  the foreign words are the request, whose meaning is unknown, and "near the bowl" is only where; read
  as "closer to the bowl" it moved closer where the speaker asked to go slowly (round 16's validation set).
  (`foreign_words_before_place`: the matcher asks with its own lead, which names the words.)

The guard only turns acts into questions, so it can never add a wrong-way move; it is kept
because it removes wrong acts at a small cost in right ones (the lane notes give the counts)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from extract_chat.language.polarity import (
    DISTANCE,
    ORDERED_BACK,
    SPEED,
    mask_objects,
    named_objects,
    read_polarity,
)
from extract_chat.language.vocabulary import PICTURED_AFTER_THAN, SPEED_NOUN


@dataclass(frozen=True)
class Acted:
    """One change a result would apply, as the guard needs it: the axis and side the change
    moves along (None for a change with no side) and the part of the line it was read from."""

    axis: str | None
    side: int
    part: str
    feature_id: str


def _rx(pattern: str) -> re.Pattern:
    return re.compile(pattern, re.IGNORECASE)


_SUBJECT = r"(?:he|she|they|it|i|you|we|the|her|his|its|it's|their|everything|everyone)"

NON_MOTION_PHRASES: tuple[tuple[str, re.Pattern], ...] = (
    # a place the speaker is at or talks about
    ("a place", _rx(r"\b(?:from|over|out|in|around|round)\s+(?:up|down|back)\s+(?:here|there|this\s+end|that\s+end)\b")),
    ("a place", _rx(rf"^(?:up|down|back)\s+(?:here|there)\b(?=\s+(?:on|in|at|by|{_SUBJECT})\b)")),
    ("a place", _rx(r"\b(?:down|up)\s+(?:in|at)\s+(?:the|my|our|their|his|her)\s+(?!(?:object|air|clouds|sky|rafters|ceiling|"
                    r"stratosphere|heavens|dirt|weeds|gutter)\b)[a-z]+")),  # "up in the clouds" is a height
    ("a place", _rx(r"\b(?:down\s+under|up\s+north|down\s+south|back\s+home|up\s+country|down\s+town|up\s+town)\b")),
    ("a place", _rx(r"\b(?:down|up)\s+(?:the|that|this)\s+(?:hall|hallway|corridor|road|street|lane|stairs|pub|shop|"
                    r"ward|garden|way)\b")),
    ("a place", _rx(r"\b(?:heading|going|popping|nipping|running|off)\s+(?:down|up|back)\s+(?:to|for)\b")),
    # round 16 (val16): the speaker's mood ("b'y, I'm feelin' some low today" went DOWN)
    ("the speaker's mood", _rx(r"\bi'?m\s+(?:(?:feel(?:ing|in'?)|getting|a|bit|some|proper|really|so|pretty|quite|well|"
                               r"little)\s+){1,3}(?:low|down|blue)\b(?!\s+(?:on|to|for|with|by|near|from)\b)")),
    # a time
    ("a time", _rx(r"\b(?:be|i'?ll\s+be|i\s+will\s+be|i'?m|we'?ll\s+be|be\s+right)\s+(?:right\s+)?back\b")),
    ("a time", _rx(r"\bback\s+(?:in|after|at)\s+(?:a|an|one|two|three|five|ten|fifteen|twenty|half|\d+|lunch|"
                   r"my|our|the\s+day|the\s+old)\b")),
    ("a time", _rx(r"\b" + ORDERED_BACK + r"back\s+(?:soon|later|shortly|then|when|in\s+the\s+day)\b")),
    ("a time", _rx(r"\bup\s+(?:late|early|all\s+night)\b")),
    # a phrasal verb whose particle is no direction of the path
    ("a phrasal verb", _rx(r"\b(?:giddy|gee|build(?:s|ing)?|built|open(?:s|ing|ed)?|give|gave|giving|shut|shuts|"
                           r"set(?:s|ting)?|look(?:s|ing)?|sit(?:s|ting)?|sat|lie|lies|lying|lay|settle[sd]?|break(?:s|ing)?|"
                           r"cheer|warm(?:s|ing)?|sum|mix|mess|screw|wake|woke|fed)\s+(?:it\s+|things\s+|that\s+)?"
                           r"(?:up|down|back)\b")),
    # an act no feature does
    ("an act no feature does", _rx(r"\bdrop\s+(?:whatever|everything|what|it\s+(?:in|into|onto|on)|that\s+(?:in|into|onto))\b")),
    ("an act no feature does", _rx(r"\b(?:put|place|set|hand|give|throw|toss|bring|take)\s+(?:it|that|this|them|the\s+"
                                   r"[a-z]+(?:\s+[a-z]+)?)\s+back\b(?!\s+(?:a\s+bit|a\s+little|a\s+touch|further|more|"
                                   r"from|away|off|slightly|in|out|up|down|closer|nearer|towards?|here|a\s+notch|"
                                   # round 19's sweep: an amount says the move ("take it back 20 mm" asked)
                                   r"by|an?\s+(?:inch|cm|centimet(?:re|er)|millimet(?:re|er)|mm)|half|one|two|"
                                   r"three|four|five|six|seven|eight|nine|ten|fifteen|twenty)\b)(?!\s+\d)")),
    ("an act no feature does", _rx(r"\bback\s+(?:to|into|onto|in)\s+(?:the\s+|its\s+|her\s+|his\s+)?object\b")),
    ("an act no feature does", _rx(r"\b(?:pick|scoop)\s+(?:it|that|this|them|the\s+object|object)\s+up\b")),
)
"""Phrases in which a direction word says no direction of the path: (what the phrase is, its
pattern, over the line with the scene's objects masked as "object")."""

SPEED_PHRASAL = _rx(r"\b(?:turn(?:s|ed|ing)?|crank(?:s|ed|ing)?|ramp(?:s|ed|ing)?|dial(?:s|led|ling)?|tone|wind|calm|"
                    r"speed(?:s|ing)?|hurry|hurries|slow(?:s|ed|ing)?)\s+(?:it\s+|things\s+|that\s+)?"
                    r"(?:up|down|back)\b")
"""A verb of speed with a particle ("speed it up", "dial it back", "calm down"): read as a height
or a depth, its particle is the wrong cue; read as a speed, the phrase is explained."""

_SPEED_NOUN = _rx(rf"\b{SPEED_NOUN}\b")
_DISTANCE_PHRASE = _rx(r"\b(?:back|away|off)\s+from\s+(?:the\s+|her\s+|his\s+|its\s+)?object\b")
_WAIT = _rx(r"\b(?:til|till|until|untill|unless|once|as\s+soon\s+as)\s+(?:he|she|they|i|you|we)\b|^after\s+[a-z]+ing\b|"
            r"\bwait\s+(?:for|til|till|until)\b")
_SIMILE = _rx(r"\b(?:[a-z]+er|more\s+[a-z]+|less\s+[a-z]+)\s+than\s+(?:" + PICTURED_AFTER_THAN + r"|treacle|molasses|"
              # round 18 (val18): "the" and a thing no run, setting or object ("slower than the incline on a Sunday"
              # went SLOWER): a picture of the motion as it is, as with "a"
              r"honey|glue|lightning|grass\s+growing|paint\s+drying)\b")
_NO_CHANGE = _rx(r"\b(?:don'?t|do\s+not|dont)\s+(?:do|touch|change|move)\s+anything\b|\bdo\s+nothing\b|"
                 r"\bleave\s+(?:it|everything)\s+(?:alone|be|as\s+(?:it\s+)?is)\b")
_COUNT = _rx(r"\b(?:sort|fix|do|change|mend)\s+(?:both|the\s+two|all\s+three|them\s+all|all\s+of\s+(?:it|them))\b|"
             r"\bboth\s+(?:please|things|problems|issues)\b")
_TO_FOR_TOO = _rx(r"(?:^|\b(?:it|its|it's|is|way|far|much|bit|just|abit)\s+)to\s+(?:high|low|fast|slow|quick|close|near|"
                  r"far|hi|lo)(?=\s*(?:$|[,.!?;]|(?:and|but|now|today|again|there|here|mate|please|pls)\b))")
_CLAUSE = re.compile(r"\s*(?:[,;.!?]|\bbut\b|\band\b|\bthen\b)\s*")
_SPEED_JUDGED = _rx(r"\b(?:speed|pace|tempo|velocity)(?:\s+(?:is|was)|\s*'s)\s+(?:fine|ok|okay|good|great|right|perfect)\b")


_SPEAKER_PLACE = _rx(r"(?:^|\b(?:from|over|out|in|around|round)\s+)(?:up|down|back)\s+(?:here|there)"
                     r"(?:\s+(?:on|in|at|by)\s+(?:the|my|this|that)\s+[a-z]+)?(?:\s*,)?(?=\s+(?:on|in|at|by|it|the|i|we|you|they|"
                     r"its|it's|everything)\b)|\b(?:down\s+under|up\s+north|down\s+south)\b")
"""Where the speaker is, said with a direction word: "from up here it looks too close", "up here on
the ladder i can see it ...", "down under we like it fast". Only at a clause's start or after
"from" / "over" / "in", and never with an object in it."""


def without_speaker_places(low: str, names: Sequence[str]) -> tuple[str, str | None]:
    """The (normalised) line without the phrases that say where the speaker is (`_SPEAKER_PLACE`),
    and a note (None when there is none). A reader, not the guard: with the place taken off, the
    rest of the line is read as it is meant ("it looks too close to the apple": further)."""
    spans = [m.span() for m in _SPEAKER_PLACE.finditer(low) if not named_objects(m.group(0), names)]
    if not spans:
        return low, None
    words = [low[a:b].strip(" ,") for a, b in spans]
    for a, b in reversed(spans):
        low = (low[:a].rstrip() + " " + low[b:].lstrip(" ,")).strip()
    return low, f"{', '.join(repr(w) for w in words)} says where the speaker is: no height or depth"


def _blanked(text: str, span: tuple[int, int]) -> str:
    return f"{text[:span[0]]} so {text[span[1]:]}"


def _decided_by(phrase: re.Match, masked: str, acted: Acted, names: Sequence[str]) -> bool:
    """Whether the direction words of `acted`'s axis that point its way all sit in `phrase`:
    with the phrase blanked, none pointing that way is left."""
    ev = read_polarity(masked, names).get(acted.axis)
    if ev is None or ev.sign != acted.side:
        return False
    left = read_polarity(_blanked(masked, phrase.span()), names).get(acted.axis)
    return left is None or left.sign != acted.side


def conflicting_cue(text: str, acted: Sequence[Acted], names: Sequence[str]) -> str | None:
    """The cue of the line that conflicts with the changes `acted` and that none of them
    explains, said for the notes; None when there is none (the result may act). A line set in
    another place or time that asks for nothing ("back in my day robots were quicker") is a hint
    by the data's convention, so it is no conflict here."""
    line = mask_objects(text, names)
    axes = {a.axis for a in acted}
    if _NO_CHANGE.search(line):
        return f"the line asks for no change ({_NO_CHANGE.search(line).group(0)!r})"
    if (wait := _WAIT.search(line)) is not None:
        return f"the line ties the change to a wait or a time ({wait.group(0)!r}), which no change does"
    if (count := _COUNT.search(line)) is not None and len(acted) < 2:
        return f"the line asks for more than one change ({count.group(0)!r}) and only one was read"
    for a in acted:
        part = mask_objects(a.part, names) if a.part else line
        if a.axis is None:
            continue
        for what, pattern in NON_MOTION_PHRASES if a.axis != SPEED else ():
            # a speed read from such a phrase is an idiom's ("pick it up", "settle down", "fed up waiting")
            phrase = pattern.search(part)
            if phrase is not None and _decided_by(phrase, part, a, names):
                return (f"{a.feature_id} comes from {phrase.group(0)!r}, {what}, not a direction of the path, "
                        "and no other word says that way")
        if a.axis != SPEED and (verb := SPEED_PHRASAL.search(part)) is not None and _decided_by(verb, part, a, names):
            return f"{a.feature_id} comes from {verb.group(0)!r}, a verb of speed, not a direction of the path"
        if a.axis != SPEED and SPEED not in axes and (noun := _speed_noun_beside(part, a, names)) is not None:
            return f"{a.feature_id} moves the path {a.axis}, but the words name the speed ({noun!r}) beside it"
        if a.axis == SPEED and DISTANCE not in axes and (far := _DISTANCE_PHRASE.search(part)) is not None:
            return f"{a.feature_id} changes the speed, but the words say a distance ({_unmasked(far.group(0), a.part or text, names)!r})"
        if (simile := _SIMILE.search(part)) is not None and _follows_surface(simile.group(0), a, names):
            return (f"{simile.group(0)!r} is a simile: it says how the motion is, and {a.feature_id} follows its "
                    "surface word")
        if (too := _TO_FOR_TOO.search(part)) is not None:
            return f"{too.group(0).strip()!r} has no verb: likely 'too', a complaint, not {a.feature_id}"
    return None


_WORDS_BEFORE_PLACE = _rx(r"^\s*(?:please\s+|pls\s+|just\s+)?(?P<words>[a-z]+(?:-[a-z]+)*(?:\s+[a-z]+(?:-[a-z]+)*){0,2}?)(?:\s+please|\s+pls)?\s+"
                         r"(?:near|by|around|round|past|next\s+to|at|beside)\s+(?:the\s+|her\s+|his\s+|their\s+|my\s+)?object\b")


def foreign_words_before_place(part: str) -> str | None:
    """The words opening a part before a place ("pavoli" in "pavoli near the object please") when each is a word of
    another language (`typos.foreign_word`); None otherwise ("slow near the object", "slo near the object": a slip)."""
    m = _WORDS_BEFORE_PLACE.match(part.lower())
    if m is None:
        return None
    from extract_chat.language.typos import foreign_word

    words = m.group("words").split()
    return m.group("words") if all(foreign_word(w) for w in words) else None


def _speed_noun_beside(part: str, acted: Acted, names: Sequence[str]) -> str | None:
    """A speed noun in a clause whose own words point `acted`'s way ("the speed needs to come
    down"), unless the clause judges the speed fine ("raise it up, the speed is fine")."""
    for clause in _CLAUSE.split(part):
        noun = _SPEED_NOUN.search(clause)
        if noun is None or _SPEED_JUDGED.search(clause):
            continue
        ev = read_polarity(clause, names).get(acted.axis)
        if ev is not None and ev.sign == acted.side:
            return noun.group(0)
    return None


def _follows_surface(simile: str, acted: Acted, names: Sequence[str]) -> bool:
    """Whether the change goes the way the simile's comparative says on its surface ("slower
    than a wet weekend" read as slower): the simile says the motion IS so, so that way is a guess."""
    ev = read_polarity(simile, names).get(acted.axis)
    return ev is not None and ev.sign == acted.side


def _unmasked(words: str, said: str, names: Sequence[str]) -> str:
    """The words with the object the line names put back for the mask (for the notes)."""
    named = named_objects(said, names)
    return words.replace("object", named[0]) if len(named) == 1 else words
