"""A question about the speed: "how fast is it", "what speed is it going at", "whats its speed".

Why: before any change, "how fast is it" got the safety answer, which gives no speed (with no
robot loaded it gives no duration either), and "what speed is it at" was refused as a remark
about the scene. A person asking how fast must hear the speed: the scale against the scene's own
motion (x1.00 before any change), then what the question's other answer says (the changes so far,
or the safety answer, with the duration when a robot times the motion). Nothing moves."""

from __future__ import annotations

import re

from extract_chat.dialogue import motion_questions
from extract_chat.dialogue.speed_reset import speed_scale

_SUBJECT = r"(?:it|this|that|the\s+(?:arm|robot|motion|path|tool|spoon|trajectory|movement))"
_SPEED_ASK = re.compile(
    r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait|sorry|quick\s+question)[\s,]+)*(?:"
    rf"how\s+(?:fast|quick(?:ly)?|slow(?:ly)?)\s+(?:is|does|do|will)\s+{_SUBJECT}"
    r"(?:\s+(?:going|moving|go|move|run|running|travel(?:l?ing)?|travel))?"
    r"|how\s+(?:fast|quick(?:ly)?)\s+are\s+we\s+going"
    rf"|what(?:'s|s|\s+is)\s+(?:its|the)\s+(?:speed|pace|velocity|tempo)(?:\s+of\s+{_SUBJECT})?"
    rf"|what\s+(?:speed|pace)\s+(?:is|does)\s+{_SUBJECT}"
    r"(?:\s+(?:going|moving|running|travel(?:l?ing)?|go|move|run|travel))?(?:\s+at)?"
    r")(?:\s+(?:now|currently|right\s+now|at\s+the\s+moment|then|exactly))*[\s?!.]*$",
    re.IGNORECASE,
)


def asks_about_speed(text: str) -> bool:
    """Whole lines only ("how fast can it go?" and "how fast it goes scares me" are not asked here)."""
    return bool(_SPEED_ASK.match(" ".join(text.lower().replace("\u2019", "'").split())))


def _scale_words(session) -> str:
    scale = speed_scale(session.initial.trajectory, session.current.trajectory)
    if scale is None:
        return "I can't compare the speed with the scene's own motion (the waypoints changed)."
    low, high = scale
    if abs(low - 1.0) < 0.005 and abs(high - 1.0) < 0.005:
        said = "at the scene's own speed (x1.00)"
        return f"It moves {said}" + (": nothing has changed the speed." if session.cursor else
                                     ": nothing has been changed yet.")
    if abs(high - low) < 0.005:
        return f"It moves at x{low:.2f} of the scene's own speed."
    return (f"It moves at between x{low:.2f} and x{high:.2f} of the scene's own speed along the path (slowest or "
            "fastest where a change near an object is).")


def speed_answer(session) -> str:
    """The speed scale, then the changes so far (or the safety answer before any), which give
    the duration when a robot is loaded; without one, the reply says why there is no duration."""
    timed = session.current.plan is not None
    duration = "" if timed else " No robot is loaded to time it, so I can't say how many seconds it takes."
    rest = motion_questions.progress_answer(session) if session.cursor else motion_questions.safety_answer(session)
    return f"{_scale_words(session)}{duration} {rest}"
