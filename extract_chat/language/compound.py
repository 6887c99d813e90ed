"""Split a correction into the corrections it chains ("go up, then left").

The paper assumes one feature per correction and lists compound sentences as future
work; 10 of its 15 mapping failures were compounds ("Move away from bottle and then
closer to cup"). Splitting is cheap to propose and easy to get wrong, so this module
only proposes: it cuts at sequence words ("and then", "then", "after that", ";",
", and", "and", "&", "+", ...), at "but", "while"/"whilst", a comma, and before a participle
clause ("go left keeping clear of the bowl", "faster, pausing at the cup"; not after
"keep"/"stop"/"start"/"avoid", where the participle is the verb's object: "keep going
higher"), and returns the parts. The matcher embeds the whole line and every part in
the same model call, and keeps the split only when each part alone matches
confidently, carries its own direction word, and the parts mean different features;
otherwise the whole line is one correction ("stay between the cup and the bowl",
"nice and slow"). Parts are also where the matcher looks for what it cannot do: a
line is applied whole or not at all.
"""

from __future__ import annotations

import re

from extract_chat.language.patterns import guarded

MAX_PARTS = 4

PARTICIPLES = (
    "keeping", "going", "staying", "avoiding", "pausing", "stopping", "waiting", "rotating", "spinning",
    "turning", "tilting", "pointing", "doing", "moving", "slowing", "speeding", "opening", "closing",
    "decelerating", "accelerating", "holding", "making", "using", "smoothing", "coming", "getting",
    "heading", "looping", "circling", "waving", "releasing", "grabbing", "dropping",
)
_AFTER_VERB = "".join(rf"(?<!\b{v})" for v in ("keep", "keeps", "stop", "stops", "start", "starts", "avoid",
                                                 "quit", "try", "trying", "begin", "avoids", "no", "not", "when",
                                                 "as", "by", "without", "after", "before",
                                                 # after an article the participle is an adjective of a
                                                 # noun ("the moving van", "a rotating table"), no clause
                                                 "the", "a", "an", "this", "that", "my", "your",
                                                 # after a form of "be" it is the verb of the clause, no
                                                 # clause of its own ("the apple's going to go flying")
                                                 "is", "are", "was", "were", "be", "been", "am", "'s", "'re",
                                                 # typed in a chat: "its going very slow", "im going"
                                                 "its", "'m", "im"))
_PAIRED = r"(?:low|dry|mighty|wide|far|running|about|coming|large|loose|cent(?:re|er))\b"
"""The second word of a fixed pair ("high and low", "up and running", "by and large", "left, right and centre";
"slowly but surely" for "but"): no cut inside it (`polarity` reads the pair as no direction)."""
_SEQUENCE = re.compile(
    r"\s*(?:;|\s*&\s*|\s+\+\s+|,?\s+and\s+then\s+|,?\s+then\s+|,?\s+after\s+that,?\s+|,?\s+afterwards,?\s+|"
    r",?\s+and\s+also\s+|,?\s+and\s+(?!" + _PAIRED + r")|,?\s+also\s+|,?\s+plus\s+|,?\s+but\s+(?!sure(?:ly)?\b)|,?\s+whil(?:e|st)\s+(?!(?:passing|going\s+(?:past|by)|near|close|next)\b)|"
    r",\s+(?!right\s+and\s+cent(?:re|er)\b)|" + _AFTER_VERB + r"\s+(?=(?:" + "|".join(PARTICIPLES) + r")\b))\s*",
    re.IGNORECASE,
)
_SEQUENCE = guarded(_SEQUENCE)  # most lines hold none of its joiners (`patterns.guarded`)
_LEADING = re.compile(r"^(?:first(?:ly)?|then|and|also|please)[,\s]+", re.IGNORECASE)


_LEAD_IN = re.compile(
    r"(?:\b(?:a|an|the|more|less|much|bit|little|tiny|tad|touch|smidge|slightly|way|even|very|so|too|to|go|move|get|"
    r"and|also|then|lot|further|farther|over|towards?|"
    # a negation goes with the words it negates: "go left without speeding up" was cut after "without"
    # and sped up
    r"without|not|no|never|nor|don'?t|do\s+not|avoid|avoiding|stop|quit)\s+)+$"
)
"""Words that lead in to the direction word after them ("more left", "to the left", "without")."""


def split_between_directions(text: str, names, axes_known=None) -> list[str] | None:
    """A compound said without a joiner ("higher left", "go up more to the right"): cut
    just before each new axis's words (and the words that lead in to them), when each axis
    is said in one run. None when there is no such cut (one axis, or axes interleaved).
    `axes_known`: the axes the task's templates move along (others are not read)."""
    from extract_chat.language.polarity import _normalise, read_polarity

    norm = _normalise(text)
    evidence = read_polarity(norm, names)
    axes = {a for a, e in evidence.items() if e.sign and any(not h.weak for h in e.hits)}
    if axes_known is not None:
        axes &= set(axes_known)  # "a tiny bit" is bite size only where the task has bites
    if len(axes) < 2:
        return None
    hits = sorted((h for e in evidence.values() if e.axis in axes for h in e.hits if not h.weak and h.start >= 0),
                  key=lambda h: h.start)
    runs: list[list] = []
    for h in hits:
        if runs and runs[-1][0].axis == h.axis:
            runs[-1].append(h)
        else:
            runs.append([h])
    if len(runs) != len(axes) or len(runs) > MAX_PARTS:
        return None  # an axis said twice apart ("up, left, up"): no clean cut
    cuts = []
    for run in runs[1:]:
        at = run[0].start
        lead = _LEAD_IN.search(norm[:at])
        cuts.append(lead.start() if lead else at)
    bounds = [0, *cuts, len(norm)]
    parts = [norm[a:b].strip(" ,.;") for a, b in zip(bounds, bounds[1:], strict=False)]
    return parts if all(parts) else None


_CLOSING_BOTH = re.compile(
    r"(?:[,.;!]\s*|\s+(?:and|so|now|then)\s+)(?:please\s+)?(?:(?:fix|sort\s+out|do|change|correct|adjust|mend)\s+)?(?:both|them\s+both|"
    r"both\s+of\s+them|the\s+two|all\s+of\s+(?:that|them|those)|it\s+all)(?:\s+(?:please|pls|plz|now|then|thanks))*"
    r"[\s.!]*$", re.IGNORECASE)


def without_closing_both(text: str) -> str:
    """Round 15: the line without a last clause that asks for the changes before it ("too fast. too high. fix both",
    "too low and too slow, fix both please"): that clause is no change of its own; read as a part it was unclear,
    and all or nothing asked."""
    m = _CLOSING_BOTH.search(text)
    return text[:m.start()] if m is not None and m.start() > 0 else text


def split_clauses(text: str) -> list[str]:
    """The parts of a possibly compound correction; [text] when there is nothing to cut."""
    parts = [_LEADING.sub("", p.strip(" ,.;")).strip() for p in _SEQUENCE.split(text)]
    parts = [p for p in parts if p]
    if len(parts) < 2 or len(parts) > MAX_PARTS:
        return [text]
    return parts
