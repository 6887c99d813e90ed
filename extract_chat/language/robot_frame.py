"""Places said relative to the robot itself ("in towards the robot", "further from the base", "too close
to the robot"), read as the depth words they mean.

Why: the robot's base stands behind the path (the features' "back" is towards it, "forward" away from
it), and people say the depth by the robot: "reel it in toward the robot", "it stays too close to the
robot", "pull it in towards the base". The direction lexicon (`polarity`) reads those words, but the
embedding does not: such a part of a compound scored under the part floor ("reel it in toward the
robot and drop it a touch" asked, all or nothing), and a line alone was rescued only by the words.
Said as "further back" and "forward", both readers read them.

Only the robot or its base counts (never "the arm" alone: "her arm" is a person's), and only in a scene
with no object of that name.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.patterns import sub_saying

_ROBOT = (r"(?:the\s+|its\s+own\s+|its\s+)?(?:robot(?:'s|s'|s)?(?:\s+(?:own\s+)?(?:base|itself|arm|body|chassis|torso|column|"
          r"pedestal|mount|stand|trunk|shoulder))?|(?:robot(?:'s|s)?\s+)?base|arm'?s\s+base|(?<=\bits\s)(?:own\s+)?body)\b"
          r"(?!\s*(?:plate|layer|coat|camp))")
"""The robot, its base or its body ("the robots body", "its own base": scope10), as typed in a chat too."""
_REACH_OUT = re.compile(
    r"\b(?P<verb>(?:(?:over)?(?:reach|stretch|extend))(?:es|s|ed|ing)?)\b(?P<obj>\s+(?:it|itself|the\s+arm|the\s+path))?"
    r"(?P<mid>(?:\s+(?:so|too|way|that|this|quite|very|a\s+bit|a\s+little|a\s+lot|far|much|further|farther|enough|right|"
    r"really|pretty))*)\s+out\b(?:\s+from\s+" + _ROBOT + r")?(?!\s+(?:to|towards?|for|and|at)\b)", re.IGNORECASE)
"""scope10: an arm reaching or stretching out goes away from its base: forward ("dont stretch so far out", "it
doesnt reach out far enough from the base", "its reaching too far out from its base"). Not reaching out to a
thing ("reach out to the cup", "reach out for the bowl": a distance to it, read there)."""
_RULES = (
    # "too close to the robot", "way too near the base": the complaint, kept a complaint
    (re.compile(rf"\b(?P<deg>(?:(?:way|far|much|a\s+bit|a\s+little)\s+)?too|so)\s+(?:close|near)\s+(?:in\s+)?(?:to\s+)?{_ROBOT}",
                re.IGNORECASE), lambda m: f"{m.group('deg')} far back"),
    # "closer to the robot", "in nearer the base", "back in towards the robot", "towards the robot"
    (re.compile(rf"\b(?:(?:back\s+)?in\s+)?(?:closer|nearer)\s+(?:in\s+)?(?:(?:to|towards?)\s+)?{_ROBOT}", re.IGNORECASE),
     lambda m: "further back"),
    # ("further back", not "back": "reel it back" is read as a verb's particle, no way, and the line's
    # other part was done alone)
    (re.compile(rf"\b(?:(?:back\s+)?in\s+|back\s+)?(?:towards?|to)\s+{_ROBOT}", re.IGNORECASE), lambda m: "further back"),
    (re.compile(rf"\b(?:close|near)\s+(?:to\s+)?{_ROBOT}", re.IGNORECASE), lambda m: "far back"),
    # "further from the robot", "away from the base", "out from the robot"
    (re.compile(rf"\b(?:further|farther)\s+(?:away\s+|out\s+)?from\s+{_ROBOT}", re.IGNORECASE), lambda m: "further forward"),
    (re.compile(rf"\b(?:away|out)\s+from\s+{_ROBOT}", re.IGNORECASE), lambda m: "forward"),
    # round 14 (its report set, after the measurement): "it goes more forward, far from the robot base" went BACK ("far
    # from" read as a denial of "forward"); a wish to be far from the robot is forward
    (re.compile(rf"(?<!\btoo\s)(?<!\bso\s)\bfar\s+from\s+{_ROBOT}", re.IGNORECASE), lambda m: "forward"),
)


_ARM_PLACE = re.compile(
    r"\b(?P<prep>(?:away|out)\s+from|(?:further|farther)\s+(?:away\s+|out\s+)?from|(?:back\s+)?in\s+(?:closer\s+|nearer\s+)?"
    r"(?:to|towards?)|(?:closer|nearer|close|near)\s+(?:in\s+)?(?:to\s+|towards?\s+)?|(?:back\s+)?towards?|(?:too|so)\s+close\s+to)"
    r"\s+the\s+arm\b(?!\s*'s|\s+(?:rest|of|chair))", re.IGNORECASE)
"""The arm as a place ("away from the arm", "in closer to the arm"): the robot, in a scene with no person."""
_PERSON = re.compile(r"\b(?:mouth|face|lips?|chin|head|hand|arm|shoulder|person|patient|user|child|him|her|body)\b", re.IGNORECASE)


def read_robot_frame(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with places by the robot said as back / forward, a note) or (text, None).

    "the arm" counts as the robot only as a place ("further out, away from the arm") and only in a scene
    with no person's body among its objects (feeding's mouth: "away from the arm" may be the person's)."""
    low = text.lower()
    said: list[str] = []
    out = text
    if "out" in low and not any("robot" in n.lower() or "base" in n.lower() for n in names):
        def forward(m: re.Match) -> str:
            said.append(f"{m.group(0)!r} as reaching forward, away from the base")
            return f"{m.group('verb')}{m.group('obj') or ''}{m.group('mid')} forward"
        out = _REACH_OUT.sub(forward, out)
        low = out.lower()
    if "arm" in low and "robot" not in low and not any(_PERSON.search(n) for n in names):
        def robot(m: re.Match) -> str:
            said.append(f"'the arm' ({m.group(0)!r}) as the robot")
            return f"{m.group('prep')} the robot"
        out = _ARM_PLACE.sub(robot, out)
        low = out.lower()
    if "robot" not in low and "base" not in low and "body" not in low:
        if said:
            return out, "read a place by the robot (its base is behind the path): " + ", ".join(said)
        return text, None  # the cheap test first
    if any("robot" in n.lower() or "base" in n.lower() for n in names):
        return text, None  # a scene object of that name: the words are about it
    for pattern, plain in _RULES:
        out = sub_saying(pattern, out, plain, said)
    if not said:
        return text, None
    return out, "read a place by the robot (its base is behind the path): " + ", ".join(said)
