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
from dataclasses import dataclass

import numpy as np

from extract_chat.language.matcher import FeatureMatch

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


@dataclass(frozen=True)
class Reset:
    """The one change that sets the speed back (`match`, with how it reads), or why there is
    none (`message`, `reason`): the engine only says it."""

    match: FeatureMatch | None = None
    explanation: str = ""
    message: str = ""
    reason: str = ""


def reset_plan(text: str, units: str, initial, current, features) -> Reset:
    """"back to normal speed" on this motion: one change by the inverse of the speed scale in
    effect, or why it cannot be done in one."""
    if units != "m":
        return Reset(message="A LaTTe file's speed is a column of its own, not a scale of the scene's motion; "
                             "'undo' takes back the speed changes one by one, '/reset' all changes.",
                     reason="original speed: not a native scene")
    scale = speed_scale(initial, current)
    if scale is None:
        return Reset(message="I can't compare this motion's speed with the original one; '/reset' goes back to the "
                             "scene's own motion.", reason="original speed: not comparable")
    low, high = scale
    if high - low > SAME_SPEED_TOLERANCE * max(1.0, high):
        return Reset(message=f"The speed differs along the path now (x{low:.2f} to x{high:.2f} of the original, a "
                             "change near an object), so one change cannot set it back; 'undo' takes back the last "
                             "change, '/reset' all of them.", reason="original speed: not uniform")
    if abs(low - 1.0) <= SAME_SPEED_TOLERANCE:
        return Reset(message="It already moves at the scene's own speed.", reason="original speed: unchanged")
    by_id = {f.id: f for f in features}
    feature = by_id.get("speed_decrease" if low > 1.0 else "speed_increase")
    if feature is None:
        return Reset(message="This task has no speed change to set it back with; '/reset' goes back to the scene's "
                             "own motion.", reason="original speed: no speed feature")
    match = FeatureMatch(feature, 1.0, "back to the original speed", factor=1.0 / low, text=text,
                         amount_words="back to the original speed")
    return Reset(match, f"{text!r} sets the speed back to the scene's own: x{1.0 / low:.2f} (it was x{low:.2f} of "
                        "the original)")
