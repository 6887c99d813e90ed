"""The speaker's own words about themselves around a request: no thing of the scene (scope11).

Why: the scope check reads any noun in an object slot as a thing the scene lacks, and any
verb of a category as that act (`unsupported`). People talk about themselves and whom they
address in the same line as the request, and those lines were refused:
- an address before the clause: "my friend it is very slow, please make it quick" read
  "friend" as an absent object said to be slow;
- the speaker's own body or belongings as the means of a sentence: "i cant follow it with
  my eyes", "with my glasses off i can barely see it" read "eyes" and "glasses" as absent
  objects;
- the speaker's (or the person's) body doing something: "it's so fast my head spins" read
  "spins" as a change of the tool's orientation;
- where the speaker is, on the phone: "on hold with the insurer, but can you make it slower"
  read "insurer" as an absent object (round 17).
None of them is a place of the change or an act asked of the arm. A thing of the speaker in
a place slot still counts ("keep away from my laptop", "further from her chin"), and so does
anything said with the scene's article ("the vase it is too close" is an absent vase).

`blank_speaker_asides` blanks those words (same length, so positions stay) in the text the
scope check reads.
"""

from __future__ import annotations

import re

_BODY = (r"(?:head|heads|stomach|tummy|belly|mind|brain|heart|eyes?|ears?|knees?|hands?|legs?|feet|foot|neck|back|"
         r"nerves|skin|teeth|hair|blood|pulse|fingers?|arms?|shoulders?|world)")
"""The person's own body (and "my world"), as the subject of a reaction."""

_ADDRESS = re.compile(
    r"(?:^|(?<=[,;.!?]\s)|(?<=[,;.!?]))\s*(?:(?:oh|hey|hi|hello|look|listen|ok|okay|so)[,\s]+)?my\s+[a-z]+"
    r"(?=\s*,?\s+(?:it|it's|its|this|that|you|u|ur|you're|youre|the\s+(?:arm|robot|thing|motion|movement|spoon))\b)")
"""An address or topic before the clause's own subject: "my friend it is very slow", "my dear, it's too high"."""

_WITH_MINE = re.compile(r"\bwith\s+(?:my|our)\s+[a-z][a-z'-]*(?:\s+(?:off|on|shut|closed|open|crossed))?")
"""The speaker's means or state, said with "with": "follow it with my eyes", "with my glasses off"."""

_BODY_REACTS = re.compile(
    r"\b(?:my|our|his|her|their|your)\s+" + _BODY + r"\s+(?:(?:is|are|was|were|keeps|kept|starts|started|just|literally|"
    r"actually|already)\s+)?(?!(?:towards|afterwards|sideways|always|backwards|forwards|downwards|upwards|unless|across|"
    r"plus|less|thus|this|does|has|was|is)\b)[a-z]{2,}(?:ing|s|ed)\b")
"""The body reacting: "my head spins", "her stomach turns", "my heart stops", "my eyes are watering"."""
_ON_THE_PHONE = re.compile(
    r"\b(?:on\s+hold|on\s+the\s+(?:phone|line|blower)|on\s+a\s+call|stuck\s+on\s+a\s+call)\s+(?:with|to)\s+"
    r"(?:the|my|our|a|an|some)\s+[a-z][a-z'-]*")
"""Where the speaker is, on the phone: "sorry, on hold with the bank, but can you make it quicker" (round 17, val17:
"bank" was refused as a thing the scene lacks)."""
_PLACE_WORD = re.compile(r"\b(?:from|to|near|nearer|by|past|around|round|at|towards?|into|onto|against|beside|under|over|"
                         r"above|below|of|off|with|behind|in|on|clear\s+of|next\s+to|close\s+to|away\s+from)\s*$")
"""A place slot before the body: then it is the place of a change ("further from her head"), no reaction."""


def _blank(text: str, pattern: re.Pattern) -> str:
    return pattern.sub(lambda m: "~" * len(m.group(0)), text)


def blank_speaker_asides(text: str) -> str:
    """`text` (any case; found in its lower case, so positions stay) with the address, the speaker's means and the body's
    reactions blanked ("~", same length)."""
    low = text.lower()
    if len(low) != len(text) or ("my " not in low and "our " not in low and " on " not in low
                                 and not re.search(r"\b(?:his|her|their|your)\s", low)):
        return text
    blanked = _blank_lower(low)
    return "".join("~" if b == "~" and c != "~" else c for c, b in zip(text, blanked, strict=True))


def _blank_lower(text: str) -> str:
    text = _blank(text, _ADDRESS)
    text = _blank(text, _WITH_MINE)
    text = _blank(text, _ON_THE_PHONE)
    return _BODY_REACTS.sub(lambda m: m.group(0) if _PLACE_WORD.search(text, 0, m.start()) else "~" * len(m.group(0)),
                            text)
