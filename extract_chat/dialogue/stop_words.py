"""Lines that mean "stop the arm now", typed while a motion runs.

During `/run` the app is busy and used to answer every typed line with "Still working on
the last turn", so a person who typed "stop" (as most people would, instead of finding the
Escape key) saw the arm keep moving. A line that says stop, typed while a motion runs,
stops it like the Stop key. Generous on purpose: stopping a run that should have gone on
costs a re-run; not stopping costs a collision."""

from __future__ import annotations

import re

_STOP = re.compile(
    r"^\W*(?:(?:no|hey|wait|please|ok|okay|oh|oi)\W+)*"
    r"(?:stop|halt|freeze|abort|cancel|enough|whoa|woah|emergency(?:\s+stop)?|e-?stop|kill(?:\s+it)?|"
    r"stop\s+(?:it|that|now|the\s+(?:arm|robot|run|motion)|moving|right\s+now)|don'?t\s+move|wait)"
    r"(?:\W+(?:now|please|stop|it|right\s+now|immediately))*\W*$",
    re.IGNORECASE,
)


def means_stop(line: str) -> bool:
    """True for "stop", "STOP!", "halt", "no no stop", "stop the arm", "abort", "wait"."""
    return bool(_STOP.match(" ".join(line.split())))
