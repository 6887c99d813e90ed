"""A technician's words for what the features change, read as the plain words ("reduce feed",
"more standoff at the jug", "run the traverse hotter", "raise the clearance plane", "the toolpath"), and a direction word hedged with "-ish" ("leftish") as the word.

Why: people who set up machines name the speed and the room around a thing by the nouns of
their trade: the feed or feed rate, the traverse, the standoff. The direction lexicon
(`polarity`) and the template phrases know "speed" and "clearance", so such lines were asked
about or refused ("bump the feed rate" read as bumping a thing), and a height word with one of
them as its object was read as a height ("up the feed rate a bit" moved the path UP, "feed rate
down please" DOWN). A noun is renamed here, once, before anything reads the line, so every
reader that already knows "the speed" or "the clearance" (a height verb whose object is the
speed, a label note, "too high" said of the speed, the embedding) reads the trade word too.

Only nouns are renamed, never verbs: "feed" is the speed after a determiner or a verb of
amount ("the feed", "reduce feed", "bump the feed rate"), never before a person or a thing
("feed her slower", "feed the cat later" stay as typed). In a pack with bites (feeding) a bare
"feed" stays the feeding: only "feed rate" is renamed there. "Hotter" and "cooler" are the speed
only as how something is run ("run it hotter", "run the traverse cooler").
"""

from __future__ import annotations

import re
from collections.abc import Sequence

_HEIGHT_NOUN = re.compile(
    r"\b(?:traverse|travel|transit|safe|safety|clearance|retract|rapid|approach|working|work|cruise|cruising)[\s-]+"
    r"(?:height|plane|level|altitude|elevation)s?\b", re.IGNORECASE)
"""A height of the tool's travel ("the traverse height", "the clearance plane", "the safe height"): the
path's height, read before the speed words ("raise the traverse height a bit" went FASTER: "traverse" is
the speed alone)."""
_PATH_NOUN = re.compile(r"\btool[\s-]?paths?\b|\bcutter[\s-]+paths?\b|\btool[\s-]+track\b", re.IGNORECASE)
"""The toolpath: the path ("offset the whole toolpath up by a hair" asked: nothing asked for a change)."""
_SPEED_COMPOUND = re.compile(
    r"\b(?:feed|traverse|travel|cutting|cycle)[\s-]*(?:rate|speed)s?\b|\bfeedrates?\b", re.IGNORECASE)
"""A rate of feed or travel: always the speed ("the feed rate", "feedrate", "traverse speed")."""
_BARE_FEED = re.compile(
    r"\b(?P<pre>(?:the|its|your|that|this|our|whole|entire|overall|reduce|increase|bump|raise|boost|up|drop|lower|cut|slash|"
    r"halve|double|more|less|back|ease|trim|lift|dial|crank|turn)\s+)(?:feed|traverse)\b"
    # (nor a height or a path named by the traverse: "raise the traverse height" went FASTER, safety9)
    r"(?!\s+(?:her|him|them|me|it|us|you|the|an|his|their|my|your|this|that|these|those|to|with|into|in|height|heights|"
    r"level|plane|altitude|clearance|path|line|route|move|moves|z)\b|-|"
    r"\s+a\s+(?!(?:bit|touch|tad|little|lot|notch|smidge|fraction|hair)\b))",
    re.IGNORECASE)
""""feed" or "traverse" as a noun: after a determiner or a verb of amount ("reduce feed", "back the
feed off"); not a verb with its object ("feed her", "feed the cat")."""
_STANDOFF = re.compile(r"\bstand[\s-]?offs?\b(?:\s+distance)?|\boffset\s+distance\b", re.IGNORECASE)
"""The standoff: the room kept from a thing, the clearance."""
_RUN_HOT = re.compile(
    r"\b(?P<verb>run|running|runs|drive|driving|push|pushing)\s+(?P<what>it|things|that|this|everything|(?:the|that|this)\s+[a-z]+)"
    r"\s+(?P<heat>hotter|hot|cooler|colder|cool)\b", re.IGNORECASE)
"""Run hotter: faster; run cooler: slower (a machine's load said as its heat)."""


_SPEED_OBJECT = r"(?:(?:the|its|it's|your|that|this)\s+)?(?:speed|pace|velocity|tempo)"
_GAMER_VERB = re.compile(
    rf"\b(?P<verb>nerf(?:s|ed|ing)?|buff(?:s|ed|ing)?)(?=\s+{_SPEED_OBJECT}\b|\s+(?:it|that|this)\b(?=.*\b(?:speed|pace|fast|"
    rf"quick|slow|op|overpowered)\b)|(?=.*\b(?:speed|pace)\b))",
    re.IGNORECASE)
"""asks10: a gamer's nerf (make weaker: less) and buff (make stronger: more) of the speed ("nerf the speed a bit its op",
"buff its speed"): "reduce" and "boost". Only with the speed named in the line ("buff the table" is a polish)."""
_SPEED_OFF = re.compile(
    r"\b(?P<verb>take|takes|taking|took|knock|knocks|knocking|knocked|shave|shaves|shaving|shaved|trim|trims|trimming|"
    r"trimmed|cut|cuts|cutting|chop|chops|chopping|chopped)\s+(?:(?:some|a\s+(?:bit|little|touch|tad|lot)(?:\s+of)?|"
    r"a\s+little\s+bit\s+of|loads\s+of|lots\s+of|a\s+few\s+notches\s+of)\s+)?(?:the\s+)?(?P<noun>speed|pace)"
    r"\s+off\b(?:\s+(?:it|that|this))?", re.IGNORECASE)
"""asks10: speed taken off is less speed ("take some speed off", "knock a bit of pace off it")."""
_SPEED_ON = re.compile(
    r"\b(?:put|puts|putting|add|adds|adding|stick|throw|pile)\s+(?:(?:some|a\s+(?:bit|little|touch|tad|lot)(?:\s+of)?|"
    r"a\s+little\s+bit\s+of|loads\s+of|lots\s+of|more)\s+)?(?:the\s+)?(?P<noun>speed|pace)\s+on\b"
    r"(?:\s+(?:it|that|this))?", re.IGNORECASE)
"""asks10: speed put on is more ("put some pace on it")."""
_FULL_OUT = (r"(?:go\s+|going\s+|run\s+|be\s+|at\s+)?(?:full[\s-]+(?:throttle|tilt|pelt|blast|speed|bore|whack)|flat[\s-]+out|"
             r"all[\s-]+out|pedal\s+to\s+the\s+metal|max(?:imum)?\s+speed|top\s+speed|warp\s+speed|ludicrous\s+speed)")
_NO_FULL_OUT = re.compile(
    rf"\b(?:(?:there'?s\s+)?no\s+need\s+(?:to\s+|for\s+)|(?:you\s+)?(?:don'?t|do\s+not|doesn'?t|does\s+not)\s+"
    rf"(?:need\s+to\s+|have\s+to\s+)?|not\s+|never\s+|no\s+more\s+|stop\s+(?:going\s+)?){_FULL_OUT}\b", re.IGNORECASE)
"""asks10: full throttle ruled out is slower ("no need to go full throttle", "don't go flat out"): the plain idiom."""
_BARE_SPEED = re.compile(r"^\s*(?:(?:some|a\s+bit\s+of|a\s+little|more)\s+)?speed\s*(?:please|pls|plz|now|thanks)?\s*[!.]*\s*$",
                         re.IGNORECASE)
"""asks10: the speed asked for by its noun alone ("speed pls", "some speed please"): faster (a request for speed is
for more of it; "speed" with a way, "speed down", is read elsewhere)."""
_SPEED_JUDGED = re.compile(
    r"\b(?P<noun>speed|pace|velocity|tempo)\s*(?:is|'s|seems|feels|looks|was|are)\s+(?P<deg>(?:(?:way|far|much|a\s+bit|"
    r"a\s+little|slightly|really|just|still|very|so|kind\s+of|kinda|pretty|quite|rather|overly|super)\s+)*)(?:too\s+)?"
    r"(?P<adj>conservative|cautious|timid|tame|gentle|lazy|sleepy|pedestrian|leisurely|careful|sedate|glacial|"
    r"aggressive|punchy|spicy|wild|frantic|frenetic|manic|hot|op|overpowered|insane|mental|bonkers)\b", re.IGNORECASE)
"""asks10: the speed judged by a word of temper ("feedrate is way too conservative", "the pace is too aggressive"): too
slow or too fast, said plainly."""
_SLOW_TEMPER = frozenset("conservative cautious timid tame gentle lazy sleepy pedestrian leisurely careful sedate glacial".split())
_ROOM_NOUNS = r"(?:clearance|gap|margin|berth|room|space|buffer|distance)"
_ROOM_VERB = re.compile(
    rf"\b(?P<verb>tighten(?:s|ed|ing)?|narrow(?:s|ed|ing)?|shrink(?:s|ing)?|loosen(?:s|ed|ing)?|widen(?:s|ed|ing)?|"
    rf"open(?:s|ed|ing)?)\s+(?:up\s+)?(?:(?:the|its|that|this|your)\s+)?(?P<noun>{_ROOM_NOUNS}|spacing|separation)\b",
    re.IGNORECASE)
"""asks10: the room worked like a fitting: tightened or narrowed is less of it, loosened, widened or opened up more
("tighten the standoff to the cup", "open up the clearance to the cup": "up" read as a height)."""
_ROOM_SAID = {"spacing": "gap", "separation": "gap"}
"""round 13: "widen your spacing from the water jug" (its validation set) asked: the room by another name."""
_OPEN_IT_UP = re.compile(r"\b(?P<verb>open|opens|opening|loosen|loosens|widen|widens)\s+(?P<what>it|that|this|things)\s+up\b",
                         re.IGNORECASE)
"""asks10: "open it up" about room named in the line: widen it (its "up" is no height)."""
_ROOM_SCANT = re.compile(
    rf"\b(?P<head>{_ROOM_NOUNS}(?:\s+(?:to|from|around|round|near|by|with|at|past)\s+(?:the\s+|that\s+|this\s+)?[a-z]+"
    rf"(?:\s+[a-z]+)?)?(?:\s+(?:is|seems|looks|feels|was|gets)|\s*'s)\s+(?:(?:way|far|much|a\s+bit|a\s+little|slightly|just|still|"
    rf"really|kind\s+of|pretty|very|quite|so)\s+)*)(?P<adj>marginal|borderline|thin|slim|skinny|scant|meagre|meager|minimal|"
    rf"razor[\s-]+thin|paper[\s-]+thin|tight)\b", re.IGNORECASE)
"""asks10: the room said marginal or thin ("clearance to the jug is marginal"): too small, said plainly."""
_ISH = re.compile(r"\b(left|right|up|down|high|low|higher|lower|fast|faster|slow|slower|quick|quicker|close|closer|near|"
                  r"nearer|far|further|farther|forward|back|backward)-?ish\b", re.IGNORECASE)
"""A hedged direction word ("leftish", "a bit higher-ish", "slow-ish"): the word, hedged; the hedge
changes no way (issue 14: hedges flip nothing)."""
_KEPT = re.compile("\u0001(\\d+)\u0001")
_CUES = ("ish", "feed", "travers", "travel", "cutting", "cycle", "stand", "offset", " hot", " cool", " cold", "path",
         "plane", "height", "level", "track", "nerf", "buff", "speed", "pace", "tight", "narrow", "shrink", "loosen",
         "widen", "open", "velocity", "tempo", "full", "flat", "all out", "all-out", "pedal", "max", "warp", "ludicrous",
         "marginal", "borderline", "thin", "slim", "skinny", "scant", "meag", "minimal")


def read_jargon(text: str, *, bites: bool = False, names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line with trade nouns renamed to the plain ones, a note) or (text, None).

    `names`: the scene's object names, whose words are never renamed (safety10: "less dawdling over the feed trough"
    read "feed" as "speed" and sped the whole motion up)."""
    low = text.lower()
    if not any(w in low for w in _CUES):
        return text, None  # the cheap test first: most lines have none of these
    kept: list[str] = []
    for name in names:
        if any(w in name.lower() for w in _CUES) and name.lower() in text.lower():
            def keep(m: re.Match) -> str:
                kept.append(m.group(0))
                return f"\u0001{len(kept) - 1}\u0001"
            text = re.sub(re.escape(name), keep, text, flags=re.IGNORECASE)
    if kept:
        out, note = read_jargon(text, bites=bites)
        return _KEPT.sub(lambda m: kept[int(m.group(1))], out), note
    said: list[str] = []

    def renamed(plain: str):
        def sub(m: re.Match) -> str:
            pre = m.groupdict().get("pre") or ""
            word = m.group(0)[len(pre):]
            said.append(f"{word.strip()!r} as {plain!r}")
            return f"{pre}{plain}"
        return sub

    out = _HEIGHT_NOUN.sub(renamed("height"), text)
    out = _PATH_NOUN.sub(renamed("path"), out)
    out = _SPEED_COMPOUND.sub(renamed("speed"), out)
    if not bites:
        out = _BARE_FEED.sub(renamed("speed"), out)
    out = _STANDOFF.sub(renamed("clearance"), out)

    def run_hot(m: re.Match) -> str:
        plain = "faster" if m.group("heat").lower().startswith("hot") else "slower"
        said.append(f"{m.group('heat')!r} as {plain!r}")
        return f"{m.group('verb')} {m.group('what')} {plain}"

    out = _RUN_HOT.sub(run_hot, out)

    def unhedged(m: re.Match) -> str:
        said.append(f"{m.group(0)!r} as {m.group(1)!r}")
        return m.group(1)

    out = _ISH.sub(unhedged, out)
    out = _read_trade_ways(out, said)
    if not said:
        return text, None
    return out, "read the words " + ", ".join(said)


def _read_trade_ways(text: str, said: list[str]) -> str:
    """asks10: the small lexicon of trade and gamer words that carry their way: each said in the plain words the
    direction lexicon knows (`_GAMER_VERB`, `_SPEED_OFF`, `_SPEED_ON`, `_NO_FULL_OUT`, `_BARE_SPEED`,
    `_SPEED_JUDGED`, `_ROOM_VERB`, `_OPEN_IT_UP`, `_ROOM_SCANT`)."""
    low = text.lower()

    def swap(pattern: re.Pattern, plain) -> None:
        nonlocal text
        def sub(m: re.Match) -> str:
            new = plain(m)
            said.append(f"{m.group(0).strip()!r} as {new.strip()!r}")
            return new
        text = pattern.sub(sub, text)

    if "nerf" in low or "buff" in low:
        swap(_GAMER_VERB, lambda m: "reduce" if m.group("verb").lower().startswith("nerf") else "boost")
    if "off" in low:
        swap(_SPEED_OFF, lambda m: f"reduce the {m.group('noun').lower()}")
    if " on" in low:
        swap(_SPEED_ON, lambda m: f"increase the {m.group('noun').lower()}")
    if any(w in low for w in ("full", "flat", "all out", "all-out", "pedal", "max", "top speed", "warp", "ludicrous")):
        swap(_NO_FULL_OUT, lambda m: "no need to rush")
    if "speed" in low:
        swap(_BARE_SPEED, lambda m: "faster please")
    swap(_SPEED_JUDGED, lambda m: f"{m.group('noun')} is {m.group('deg')}too "
                                  f"{'slow' if m.group('adj').lower() in _SLOW_TEMPER else 'fast'}")
    if any(w in low for w in ("tight", "narrow", "shrink", "loosen", "widen", "open")):
        swap(_ROOM_VERB, lambda m: f"{'reduce' if m.group('verb').lower()[:3] in ('tig', 'nar', 'shr') else 'increase'} "
                                   f"the {_ROOM_SAID.get(m.group('noun').lower(), m.group('noun').lower())}")
        if re.search(rf"\b{_ROOM_NOUNS}\b", text, re.IGNORECASE):
            swap(_OPEN_IT_UP, lambda m: f"widen {m.group('what')}")
    swap(_ROOM_SCANT, lambda m: f"{m.group('head')}too small")
    return text
