"""Questions about the scene's objects: "what objects are there?", "where is the cup?",
"which cup?" (with one cup in the scene).

Why: they were refused as "not something I can do to the motion", and "wait which cup" after
"closer to the cup" as a pause; a person checking what the assistant knows must get an
answer, and nothing moves. Positions are said in the person's own directions (the scene's
`frame`), from the start of the path (where the robot is now), with the path's closest approach
to each object."""

from __future__ import annotations

import re
from collections.abc import Sequence

import numpy as np

from extract_chat.deformation.distance import format_gap, surface_gap
from extract_chat.deformation.profiles import format_length
from extract_chat.dialogue.plain_line import plain_line

_LEAD = r"^(?:(?:so|ok|okay|and|but|hey|um|hm+|wait|sorry|erm?)[\s,]+)*"
_OBJECTS = re.compile(
    _LEAD + r"(?:what|which)\s+(?:objects?|things?)\s+(?:are\s+(?:there|here|in\s+the\s+scene)|do\s+you\s+(?:know|see)"
    r"(?:\s+about)?|can\s+you\s+see|(?:is|are)\s+in\s+the\s+scene)"
    r"|what(?:'s|\s+is)\s+(?:in|on)\s+the\s+(?:scene|table)|(?:list|name)\s+the\s+objects"
    r"[\s?!.]*$", re.IGNORECASE)
_WHERE = re.compile(_LEAD + r"where(?:'s|\s+is|\s+are)\s+(?:the\s+)?(?P<name>[a-z][a-z' -]*?)(?:\s+now)?[\s?!.]*$",
                    re.IGNORECASE)
_WHICH = re.compile(_LEAD + r"which\s+(?P<name>[a-z][a-z' -]*?)(?:\s+(?:do\s+you\s+mean|did\s+you\s+mean|is\s+that|"
                    r"one))?[\s?!.]*$", re.IGNORECASE)


def asks_for_objects(text: str) -> bool:
    return bool(_OBJECTS.match(plain_line(text)))


def _named(hit: re.Match | None, names: Sequence[str]) -> str | None:
    if hit is None:
        return None
    said = hit.group("name").strip()
    return next((n for n in names if n.lower() == said or n.lower().split()[-1] == said), None)


def asks_where(text: str, names: Sequence[str]) -> str | None:
    """The scene object a "where is the X?" asks about, or None."""
    return _named(_WHERE.match(plain_line(text)), names)


def asks_which(text: str, names: Sequence[str]) -> str | None:
    """The scene object a "which X?" asks about, or None."""
    return _named(_WHICH.match(plain_line(text)), names)


def _place(scene, obj, start) -> str:
    """Where `obj` is in the person's directions, from the point `start`."""
    parts = []
    for pos, neg in (("forward", "back"), ("right", "left"), ("up", "down")):
        value = float(np.dot(obj.position - start, scene.frame.direction(pos)))
        parts.append(f"{format_length(value, scene.units)} {pos if value >= 0 else neg}")
    return ", ".join(parts)


def where_answer(scene, trajectory, names: Sequence[str]) -> str:
    """Each named object's place and the path's closest approach to its surface."""
    said = []
    for obj in scene.objects:
        if obj.name in names:
            gap = format_gap(surface_gap(trajectory.positions, obj), scene.units)
            said.append(f"{obj.readable}: {_place(scene, obj, trajectory.positions[0])} of where the path starts; "
                        f"the path's closest approach to its surface {gap}")
    return "; ".join(said).capitalize() + "."


def objects_answer(scene, trajectory) -> str:
    names = [o.readable.removeprefix("the ") for o in scene.objects]
    listed = ", ".join(f"the {n}" for n in names[:-1]) + (f" and the {names[-1]}" if len(names) > 1 else names[0])
    return f"This scene has {listed}. " + where_answer(scene, trajectory, [o.name for o in scene.objects])


def which_answer(scene, trajectory, name: str) -> str | None:
    """"which cup?" with one cup: that there is only one (and where); None when there are several
    (the scene's own labels then tell them apart, and the matcher asks)."""
    same = [o for o in scene.objects if o.name == name]
    if len(same) != 1:
        return None
    return f"There is only one {name} here. " + where_answer(scene, trajectory, [name])
