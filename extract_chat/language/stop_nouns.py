""""Stop" as part of a name for a thing or a phrase ("a pit stop", "bus stop", "non-stop", "full stop"): no pause (scope11).

Why: the scope check reads every "stop" as a pause asked along the way (`unsupported`, "pause"), and
people put the word in nouns of their own world beside the request: "slower overall please, its a flower
shop not a pit stop", "keep clear of the jack, its not a truck stop", "further from the tyre, full stop"
were refused as a pause. In these fixed compounds the word names a place, a sign or the end of a
sentence, and "non-stop" says the motion has no pause: none asks the arm to stop.

Only the compounds are read so; a stop said as an act stays one ("make a stop at the cup", "a quick
stop by the bowl", "stop at the jug", "stop for a second"). `blank_stop_nouns` blanks them (same
length, so the starts of other cues stay) in the text the scope check reads.
"""

from __future__ import annotations

import re

_STOP_NOUN = re.compile(
    r"\b(?:(?:pit|bus|truck|tram|train|rest|whistle|request|door|full)[\s-]?stops?|non[\s-]?stop|"
    r"stop[\s-]?(?:signs?|lights?|watch(?:es)?|gap|cock)|one[\s-]stop[\s-]shop)\b", re.I)


_MADE = re.compile(
    r"\b(?:make|makes|making|made|do|does|doing|did|have|has|having|had|take|takes|taking|took|come\s+to|comes\s+to|"
    r"coming\s+to|came\s+to|pull\s+in(?:to)?|pulls\s+in(?:to)?|into|at|for)\s+(?:a\s+|an\s+|the\s+)?"
    r"(?:quick\s+|short\s+|brief\s+|little\s+|proper\s+|dead\s+)?$", re.I)
"""A stop made, come to or pulled in for ("make a pit stop at the bowl", "come to a full stop by the cup"):
then the compound is the act, and stays a pause."""


def blank_stop_nouns(text: str) -> str:
    """`text` with every "stop" compound noun blanked ("~", same length), unless it is a stop made."""
    if "stop" not in text.lower():
        return text
    return _STOP_NOUN.sub(lambda m: m.group(0) if _MADE.search(text, 0, m.start()) else "~" * len(m.group(0)), text)
