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


_ISH = re.compile(r"\b(left|right|up|down|high|low|higher|lower|fast|faster|slow|slower|quick|quicker|close|closer|near|"
                  r"nearer|far|further|farther|forward|back|backward)-?ish\b", re.IGNORECASE)
"""A hedged direction word ("leftish", "a bit higher-ish", "slow-ish"): the word, hedged; the hedge
changes no way (issue 14: hedges flip nothing)."""
_KEPT = re.compile("\u0001(\\d+)\u0001")
_CUES = ("ish", "feed", "travers", "travel", "cutting", "cycle", "stand", "offset", " hot", " cool", " cold", "path",
         "plane", "height", "level", "track")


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
    if not said:
        return text, None
    return out, "read the words " + ", ".join(said)
