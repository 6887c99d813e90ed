""""back to normal speed", "original speed please": the speed of the scene's own motion,
whatever changes of speed are in effect.

Why: after "slow it down" and "even slower", "ok go back to normal speed" was refused as out
of scope, and the only way back was to count the undos. The speed scale in effect is measured
against the initial trajectory (not summed from the turns' factors, which caps may have cut),
and one change by its inverse brings it back; the change is an ordinary step, so 'undo' takes
it back. When the speed differs along the path (a change near one object), one factor cannot
restore it: the reply says so and moves nothing."""

from __future__ import annotations

import re

import numpy as np

_LEAD = r"^(?:(?:ok|okay|so|now|and|please|actually|hmm+|no|right|just|can\s+(?:you|u)|could\s+(?:you|u))[\s,]+)*"
_SPEED = r"(?:speed|pace|tempo)"
_ORIGINAL = r"(?:normal|original|usual|default|old|regular|starting|initial|first)"
_BACK_TO_SPEED = re.compile(
    _LEAD + r"(?:"
    r"(?:(?:go|put\s+it|set\s+it|get\s+it|bring\s+it|take\s+it|change\s+it|make\s+it|switch|return|"
    r"(?:put|set|bring|take|change|get)\s+the\s+" + _SPEED + r")\s+)?back\s+to\s+(?:the\s+|its\s+|it'?s\s+)?"
    + _ORIGINAL + r"\s+" + _SPEED +
    r"|(?:(?:go|make\s+it|set\s+it)\s+)?(?:at\s+)?(?:the\s+)?" + _ORIGINAL + r"\s+" + _SPEED + r"(?:\s+again)?"
    r"|reset\s+the\s+" + _SPEED +
    r"|undo\s+(?:all\s+)?the\s+speed\s+changes"
    # "same speed as before", "the speed it had before" (refused as a speed profile)
    r"|(?:(?:go|make\s+it|set\s+it|put\s+it|back\s+to)\s+)?(?:at\s+)?(?:the\s+)?same\s+" + _SPEED
    + r"\s+as\s+(?:before|at\s+first|it\s+was|originally)"
    r"|(?:back\s+to\s+)?the\s+" + _SPEED + r"\s+it\s+(?:had|was\s+at|was)\s+(?:before|at\s+first|originally)"
    r")(?:\s+(?:please|pls|thanks|again))*[\s.!?]*$",
    re.IGNORECASE,
)
SAME_SPEED_TOLERANCE = 0.005
"""Speed scales within this of 1 (or of each other along the path) count as the same."""


def asks_for_original_speed(text: str) -> bool:
    """"back to normal speed", "original speed please", "reset the speed" (whole lines)."""
    return bool(_BACK_TO_SPEED.match(" ".join(text.split())))


def speed_scale(initial, current) -> tuple[float, float] | None:
    """The lowest and highest ratio of the current speed to the initial one along the path,
    or None when the two cannot be compared (no speed column, or waypoints added/removed)."""
    if current.positions.shape != initial.positions.shape:
        return None
    start = np.ones(len(initial.positions)) if initial.speed is None else np.asarray(initial.speed, float)
    now = np.ones(len(current.positions)) if current.speed is None else np.asarray(current.speed, float)
    if np.any(np.abs(start) < 1e-9):
        return None
    ratio = now / start
    return float(np.min(ratio)), float(np.max(ratio))
