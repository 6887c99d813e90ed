"""How a change should look is not another change: a simile ("a touch higher, like lifting a gather") or a
manner word beside a move ("gently drift to the left").

Why: round 13's validation set had "a touch higher, like lifting a gather" refused as a grasp ("lifting") and
"go lower, like skimming the bottom of the wall" refused for an absent wall: the simile's verb and its things were
read as requests. A trailing "like <verb>-ing ..." clause, after a part that already names a way, is left out (and
said). Where the simile IS the request ("it's like watching paint dry": a speed idiom) no way stands before it, and
the line is left as it is.

The same for a word of manner (softly, gently, carefully, tenderly, delicately, smoothly) beside a move along a
place axis: set 13 (after its measurement, as tuning data) had "let it float a little higher, softly", "gently
drift to the left" and "carefully, the spoon should come a touch closer to his mouth" each applied as the move AND
slower, a change no one asked for. Alone ("gently") or with a speed word ("gently, slower") it stays the rules'.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

_WAY = re.compile(
    r"\b(?:higher|lower|up|down|left|right|closer|nearer|further|farther|away|faster|slower|quicker|forwards?|"
    r"backwards?|raise|lift|drop|speed\s+up|slow\s+down|slow|slowly|quick|quickly|"
    # round 16 (val16): a complaint's way ("it's too low, like a sole dragging on cobbles, lift it")
    r"too\s+(?:low|high|fast|close|near|far)|room|space|berth|clearance)\b", re.IGNORECASE)
_TRAILING_SIMILE = re.compile(
    r"^(?P<main>.*?\S)\s*,?\s+(?P<simile>(?:just\s+)?like\s+(?:you'?re\s+|you\s+are\s+|it'?s\s+|its\s+|it\s+is\s+|"
    # (round 15: a thing doing it, "like the shoulders dropping")
    r"someone\s+|somebody\s+|(?:the|a|an|my|your|his|her|its|their)\s+[a-z]+\s+(?:[a-z]+\s+)?)?[a-z]+ing\b[^,.;!?]*)[.!]*\s*$",
    re.IGNORECASE,
)


_SIMILE_BETWEEN_COMMAS = re.compile(
    r"^(?P<main>.*?\S)\s*,\s+(?P<simile>(?:just\s+)?like\s+(?:you'?re\s+|you\s+are\s+|it'?s\s+|its\s+|it\s+is\s+|"
    r"someone\s+|somebody\s+|(?:the|a|an|my|your|his|her|its|their)\s+[a-z]+\s+(?:[a-z]+\s+)?)?[a-z]+ing\b[^,.;!?]*)\s*,\s*(?P<rest>\S.*)$",
    re.IGNORECASE,
)
"""val15: the simile between two parts ("slow it down, like pouring a stout, no rush": "pouring" was refused as a
task); what comes after it is kept. It is dropped after a way, or before one."""

_LIKE_A_THING = (r"like\s+(?:i'?m\s+|i\s+am\s+|we'?re\s+|you'?re\s+|(?:a|an)\s+(?!(?:bit|little|touch|tad|lot|few|couple)\b)"
                 r"[a-z-]+\b)[^,.;!?]*")
"""A simile of a thing or the speaker ("like a rope off the drum", "like a reel on fast-forward", "like I'm going up the
spire rung by rung"): round 19 (set 19, after its measurement), its things were absent objects and its "up" or "fast"
ways of their own."""
_THING_SIMILE_BETWEEN_COMMAS = re.compile(
    r"^(?P<main>.*?\S)\s*,\s+(?P<simile>" + _LIKE_A_THING + r")\s*,\s*(?P<rest>\S.*)$", re.IGNORECASE)
_SIMILE_AFTER_MOTION = re.compile(
    r"^(?P<main>.*?(?:\b(?:runs?|running|moves?|moving|goes|going|creeps?|creeping|crawls?|crawling|drags?|dragging|"
    r"comes?|coming|swings?|swinging)(?:\s+along)?"
    # (round 23, val23: a verb of nearness with its thing, "it's hugging the cup like a Bundoran surfer hugs a board,
    # further from the cup" asked: the simile's "board" and "hugs" stood beside the order)
    r"|\b(?:hug(?:s|ging)?|skim(?:s|ming)?|scrap(?:es|ing)|brush(?:es|ing)|crowd(?:s|ing)?|graz(?:es|ing)|"
    r"too\s+(?:close|near)(?:\s+to)?)\s+"
    r"(?:the|that|this|her|his)\s+[a-z]+(?:\s+[a-z]+)?))\s*,?\s+(?P<simile>" + _LIKE_A_THING + r")\s*,\s*(?P<rest>\S.*)$",
    re.IGNORECASE)
_SIMILE_AFTER_SPEED = re.compile(
    r"^(?P<main>.*?\b(?:runs?|running|moves?|moving|goes|going|creeps?|creeping|crawls?|crawling|comes?|coming)\s+"
    r"(?:(?:so|too|really|way|real|very)\s+)?(?:slow|fast|quick|slowly|quickly))\s+(?P<simile>like\s+[^,.;!?]{1,40}?)"
    r"\s*,\s*(?P<rest>\S.*)$", re.IGNORECASE)
"""Round 23 (val23): a picture of the speed said, with no article ("this thing moving slow like Bay Street traffic,
faster please" asked: cut there, "moving slow" read as an order against "faster")."""
_LEADING_SIMILE = re.compile(
    r"^\s*(?P<simile>(?:just\s+)?like\s+(?:you'?re\s+|you\s+are\s+|someone\s+|somebody\s+)?[a-z]+ing\b[^,.;!?]*)\s*,\s*"
    r"(?P<rest>\S.*)$", re.IGNORECASE)
"""Round 19: the simile opening the line, before the way ("like going up a hill, faster": its "up" also went UP)."""


_TRAILING_THING_SIMILE = re.compile(
    r"^(?P<main>.*?\S)\s*,?\s+(?P<simile>(?:just\s+)?like\s+(?:a|an)\s+(?!(?:bit|little|touch|tad|lot|few|couple|inch|foot|"
    r"feet|yard|mile|metre|meter|centimet(?:re|er)|cm|mm|hair|fraction|second|minute)\b)[a-z'-]+(?:\s+[a-z'-]+){0,3})[.!]*\s*$",
    re.IGNORECASE)
"""Round 20 (val20): a simile of a thing closing the line ("slow it down there like a signwriter's brush": its
"brush" was read as contact, a distance, and the line asked). Not an amount said as a thing ("like an inch")."""


_TRAILING_AS_IF = re.compile(
    r"^(?P<main>.*?\S)\s*,\s*(?P<simile>(?:just\s+)?(?:as\s+if|as\s+though|the\s+way\s+(?:you'?d|you\s+would|one\s+would|"
    r"you\s+(?!want|need|asked|said|had|meant)[a-z]+|an?\s+[a-z]+\s+(?:would|does|[a-z]+s)\b))[^,.;!?]*)[.!]*\s*$",
    re.IGNORECASE)
"""Round 23 (val23): a picture of the manner after a comma, "as if ..." or "the way you'd ..." ("more to the left, as if
lining up a squash fold" asked; "higher, the way you'd raise the soil line when repotting" was refused for its "when"):
how the change should look, not a part, nor a condition. Not "the way you want": that is the order's own goal."""


def drop_trailing_simile(text: str) -> tuple[str, str | None]:
    """(the line without a trailing simile, or one between commas after a way, a note), or (text, None)."""
    for trailing in (_TRAILING_SIMILE, _TRAILING_THING_SIMILE, _TRAILING_AS_IF):
        m = trailing.match(text)
        if m is not None and _WAY.search(m.group("main")):
            return m.group("main").rstrip(" ,"), f"left out {m.group('simile')!r}: a simile of how the change should look"
    m = _SIMILE_BETWEEN_COMMAS.match(text) or _THING_SIMILE_BETWEEN_COMMAS.match(text)
    # (round 19, val19: or before one, "steady, like walking up on ewes, slower": its "up" stood against the speed)
    if m is not None and (_WAY.search(m.group("main")) or _WAY.search(m.group("rest"))):
        return (f"{m.group('main').rstrip(' ,')}, {m.group('rest')}",
                f"left out {m.group('simile')!r}: a simile of how the change should look")
    m = _SIMILE_AFTER_MOTION.match(text) or _SIMILE_AFTER_SPEED.match(text)
    if m is not None and _WAY.search(m.group("rest")):
        return (f"{m.group('main').rstrip(' ,')}, {m.group('rest')}",
                f"left out {m.group('simile')!r}: a simile of how the motion is")
    m = _LEADING_SIMILE.match(text)
    if m is not None and _WAY.search(m.group("rest")):
        return m.group("rest"), f"left out {m.group('simile')!r}: a simile of how the change should look"
    return text, None


_TRAILING_MAXIM = re.compile(
    r"^(?P<main>.*?\S)\s*[,;.!-]+\s*(?P<maxim>(?:you|one)\s+(?:don'?t|do\s+not|does\s+not|doesn'?t|never)\s+"
    r"(?!(?:want|need|have|get|go|come|move|stay|keep|let|make|give|touch|hit)\b)[a-z]+\s+(?:a|an|the\s+(?P<thing>[a-z]+))\b"
    r"[^,.;!?]*)[.!]*\s*$",
    re.IGNORECASE,
)
"""Round 16 (val16): a trade's saying after the change ("slower mate, you don't rush a big limb down", "one does not
rush a pour"): the reason for the change, said of any such thing ("a"), not a second change ("down" went LOWER).
Not a verb of moving or of wanting ("you don't want a crash", "you never go a bit left": an order or its goal)."""


def drop_trailing_maxim(text: str, names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line without a trailing saying, a note), or (text, None): only after a part that names a way. A saying
    of "the" thing is one only when the thing is no object of the scene ("you don't crowd the client"): "..., you
    don't crowd the cup" is about the cup."""
    m = _TRAILING_MAXIM.match(text)
    if m is None or not _WAY.search(m.group("main")):
        return text, None
    if m.group("thing") and any(m.group("thing") in n.lower().split() for n in names):
        return text, None
    return m.group("main").rstrip(" ,"), f"left out {m.group('maxim')!r}: a saying, the reason for the change"


_MANNER = re.compile(r"(?:^|(?<=[\s,]))(?:softly|gently|carefully|tenderly|delicately|smoothly)(?:\s+does\s+it)?(?=$|[\s,.!])[,.!]?\s*",
                     re.IGNORECASE)
_PLACE_MOVE = re.compile(
    r"\b(?:higher|lower|up|down|left|right|closer|nearer|further|farther|away|forwards?|backwards?|raise|lift|drop|"
    r"sink|rise|drift|float|settle|at\s+least|clearance|room|berth|\d+(?:\.\d+)?\s*(?:cm|mm|centimet(?:er|re)s?))\b",
    re.IGNORECASE)
_SPEED_WORD = re.compile(r"\b(?:slow|slower|slowly|fast|faster|quick|quicker|quickly|speed|pace|rush|rushing|hurry|"
                         r"gentler|softer|calmer|ease|easy|steady)\b", re.IGNORECASE)


_MANNER_VERB = re.compile(
    r"\b(?:mosey|amble|saunter|stroll|toddle|waltz|sashay)\s+(?P<what>it|her|him|the\s+[a-z]+)\s+(?=(?:(?:a\s+)?(?:bit|little|"
    r"touch|tad|smidge|wee)\s+)?(?:(?:further|farther|more)\s+)?(?:to\s+the\s+)?(?:forwards?|backwards?|back|left|right|up|down|higher|lower|"
    r"closer|nearer|further|farther|over|across|towards?|away)\b)", re.IGNORECASE)
"""Round 20's note: a verb of a leisurely walk with what it moves and a way ("mosey it a little further forward" also
went SLOWER): how the move should look, the way is the change."""


def drop_manner(text: str) -> tuple[str, str | None]:
    """(the line without its word of manner, a note), or (text, None): only beside a move along a place axis and
    with no speed word in the line. A verb of a leisurely walk with a way (`_MANNER_VERB`) is read as "move"."""
    walked = _MANNER_VERB.search(text)
    if walked is not None and not _SPEED_WORD.search(text):
        out = _MANNER_VERB.sub(lambda m: f"move {m.group('what')} ", text)
        return out, f"read {walked.group(0).split()[0]!r} as 'move': how the move should look, not a change of speed"
    found = [m.group(0).strip(" ,.!") for m in _MANNER.finditer(text)]
    if not found or _SPEED_WORD.search(text):
        return text, None
    rest = " ".join(_MANNER.sub(" ", text).split()).strip(" ,")
    if not rest or not _PLACE_MOVE.search(rest):
        return text, None
    return rest, f"left out {', '.join(repr(f) for f in found)}: how the move should look, not a change of speed"
