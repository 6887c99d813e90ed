"""Same-named objects: where each one is in the person's frame, and how to tell it apart.

Why here and not in `language`: the scene labels its objects once ("the cup on the
left") for replies, plots and the MCAP scene entities, and the reference resolver reads
the same geometry ("the left cup" is the one furthest along the frame's -right), so both
ask this module and can never disagree about which cup is "the left one".

Directions are the scene frame's (right / forward / up), never world axes: an xArm
scene's "left" is +y. Two objects tie on a direction when they are within
`SPATIAL_MARGIN` of each other along it; a tie is never broken silently.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the scene imports this module; this one needs only the types
    from extract_chat.scene import Frame, SceneObject

SPATIAL_MARGIN = 0.02
"""Closer than this along a direction [scene units: 2 cm in metres, 1% of LaTTe's span]
and two objects are equally far that way."""

DIRECTIONS = ("left", "right", "front", "back", "up", "down")
_FRAME_NAME = {"left": "left", "right": "right", "front": "forward", "back": "back", "up": "up", "down": "down"}
_PAIR_WORDS = {"left": "on the left", "right": "on the right", "front": "at the front", "back": "at the back",
               "up": "higher up", "down": "lower down"}
_MOST_WORDS = {"left": "leftmost {n}", "right": "rightmost {n}", "front": "frontmost {n}",
               "back": "{n} furthest back", "up": "highest {n}", "down": "lowest {n}"}
_SIZE_CLASS = {"big": "big", "large": "big", "tall": "big", "huge": "big", "bigger": "big", "larger": "big",
               "small": "small", "little": "small", "tiny": "small", "short": "small", "smaller": "small",
               "medium": "medium", "middle-sized": "medium"}


_ARTICLE = re.compile(r"^(?:the|a|an)\s+", re.IGNORECASE)


def bare_name(name: str) -> str:
    """The name without a leading article, so a label never reads "the the cup"."""
    return _ARTICLE.sub("", name.strip())


SIZE_WORDS = frozenset(_SIZE_CLASS)


def size_class(word: str | None) -> str | None:
    """"large" and "big" are one size class (None for an unknown word)."""
    return None if word is None else _SIZE_CLASS.get(word.strip().lower())


def along(objects: Sequence[SceneObject], frame: Frame, direction: str) -> np.ndarray:
    """How far each object is towards `direction` (one of `DIRECTIONS`) [scene units]."""
    d = frame.direction(_FRAME_NAME[direction])
    return np.array([float(o.position @ d) for o in objects])


def most(objects: Sequence[SceneObject], frame: Frame, direction: str,
         margin: float = SPATIAL_MARGIN) -> list[SceneObject]:
    """The object(s) furthest towards `direction`; several when they tie within `margin`."""
    if not objects:
        return []
    values = along(objects, frame, direction)
    top = values.max()
    return [o for o, v in zip(objects, values, strict=True) if top - v < margin]


def lead(objects: Sequence[SceneObject], frame: Frame, direction: str, obj: SceneObject) -> float:
    """By how much `obj` is further towards `direction` than every other object (<0: it is not)."""
    values = along(objects, frame, direction)
    mine = values[[o is obj for o in objects].index(True)]
    others = [v for o, v in zip(objects, values, strict=True) if o is not obj]
    return float(mine - max(others)) if others else float("inf")


def middle(objects: Sequence[SceneObject], frame: Frame, margin: float = SPATIAL_MARGIN) -> SceneObject | None:
    """The one object between the others left to right (odd count >= 3, no ties), else None."""
    if len(objects) < 3 or len(objects) % 2 == 0:
        return None
    values = along(objects, frame, "right")
    order = np.argsort(values)
    if np.min(np.diff(values[order])) < margin:
        return None
    return objects[int(order[len(objects) // 2])]


def telling_description(obj: SceneObject, group: Sequence[SceneObject], frame: Frame) -> str:
    """The words that pick `obj` out of its same-named `group`: a colour, size or
    description no other member shares, else where it is, else its id."""
    n = bare_name(obj.name)
    others = [o for o in group if o is not obj]
    if obj.color and all((o.color or "").lower() != obj.color.lower() for o in others):
        return f"the {obj.color} {n}"
    if obj.size and all(size_class(o.size) != size_class(obj.size) for o in others):
        return f"the {obj.size} {n}"
    if obj.description and all((o.description or "") != obj.description for o in others):
        return obj.description
    best: tuple[float, str] | None = None
    for direction in DIRECTIONS:
        gap = lead(group, frame, direction, obj)
        if gap >= SPATIAL_MARGIN and (best is None or gap > best[0]):
            best = (gap, direction)
    if best is not None:
        if len(group) == 2:
            return f"the {n} {_PAIR_WORDS[best[1]]}"
        return "the " + _MOST_WORDS[best[1]].format(n=n)
    if middle(group, frame) is obj:
        return f"the middle {n}"
    values = along(group, frame, "right")
    mine = values[[o is obj for o in group].index(True)]
    if all(abs(mine - v) >= SPATIAL_MARGIN for o, v in zip(group, values, strict=True) if o is not obj):
        rank = int(sum(v < mine for v in values))
        return f"the {_ORDINALS[rank]} {n} from the left"
    return f"{obj.ref}"


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
             *(f"{i}th" for i in range(11, 200)))


def label_instances(objects: Sequence[SceneObject], frame: Frame) -> list[SceneObject]:
    """Each object with its `label`: "the bowl" when the name is unique, else its most
    telling description among its same-named objects."""
    groups: dict[str, list[SceneObject]] = {}
    for o in objects:
        groups.setdefault(o.key, []).append(o)
    out = []
    for o in objects:
        group = groups[o.key]
        label = f"the {bare_name(o.name)}" if len(group) == 1 else telling_description(o, group, frame)
        out.append(replace(o, label=label))
    return out
