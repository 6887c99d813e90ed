"""Where the last change acts, said after it: "near the cup only" narrows a change of the
whole motion to near one object; "everywhere" / "the whole way" widens a change near an
object to the whole motion. Either is the same change in its other form, instead of it.

Why: after "slower", "near the cup only" was read as a fresh line and moved the path CLOSER to
the cup (a wrong feature), and "make it higher near the bowl" then "i mean only near the bowl"
replaced the move up by "get closer to the bowl". After "slower near the cup", "actually
everywhere" was refused. A speed change has both forms (slower, slower near an object); a move
along an axis or a distance change has only one, so the reply says so and nothing moves.
"only"/"just" (or "i mean") must be said: "near the cup" alone after "slower" stays an ordinary
line.

The readers match one pattern compiled at import and then look the captured words up among
the scene's names (no pattern per name per line)."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from extract_chat.dialogue.plain_line import plain_line
from extract_chat.features.model import Feature
from extract_chat.language.questions import describe

_NEAR = (r"(?:near|around|round|by|close\s+to|next\s+to|beside|at|when\s+(?:it'?s\s+|it\s+is\s+)?(?:near|passing|"
         r"going\s+past|close\s+to|by)|while\s+(?:passing|near)|as\s+it\s+passes|passing)")
_LEAD = r"^(?:(?:ok|okay|no|sorry|actually|oh|hmm+|well|but|and)\s+)*"
_OBJ = r"(?:the\s+|that\s+|my\s+)?(?P<{g}>[a-z][a-z' -]*?)"
_TAIL = r"(?:\s+(?:please|pls|then|thanks))*$"
_ONLY_NEAR = re.compile(
    _LEAD + rf"(?:(?:i\s+mean(?:t)?|i\s+said)\s+(?:only\s+|just\s+)?{_NEAR}\s+{_OBJ.format(g='a')}(?:\s+only)?"
    rf"|(?:only|just)\s+(?:do\s+it\s+|do\s+that\s+)?{_NEAR}\s+{_OBJ.format(g='b')}(?:\s+only)?"
    rf"|{_NEAR}\s+{_OBJ.format(g='c')}\s+only)" + _TAIL)
_EVERYWHERE = re.compile(
    _LEAD + r"(?:i\s+mean(?:t)?\s+|i\s+said\s+)?(?:do\s+(?:it|that)\s+|make\s+it\s+|(?:do\s+it\s+)?(?:along|over)\s+)?"
    r"(?:everywhere(?:\s+else)?|all\s+the\s+way(?:\s+(?:along|through|round))?|all\s+along(?:\s+the\s+(?:path|way))?"
    r"|the\s+whole\s+(?:way|path|motion|time|thing|trip)(?:\s+(?:along|through))?|overall|throughout)"
    r"(?:\s+(?:too|as\s+well|instead|please|pls|then|thanks|not\s+just\s+there))*$")

_PUNCTUATION = ",.!?;:"
"""Dropped before these readers read a line (`plain_line`)."""
_LOCAL = {"speed_increase": "obj_speed_increase", "speed_decrease": "obj_speed_decrease"}
_WHOLE = {local: whole for whole, local in _LOCAL.items()}


def only_near(text: str, names: Sequence[str]) -> str | None:
    """The object a line limits the last change to ("near the cup only" -> "cup"), or None."""
    hit = _ONLY_NEAR.match(plain_line(text, _PUNCTUATION))
    if hit is None:
        return None
    said = next(g for g in hit.groups() if g is not None)
    return next((n for n in names if n.lower() == said), None)


def means_everywhere(text: str) -> bool:
    """"actually everywhere", "the whole way", "all the way along": the last change along the whole motion."""
    return bool(_EVERYWHERE.match(plain_line(text, _PUNCTUATION)))


@dataclass(frozen=True)
class Plan:
    """The last change in its other form (`matches`), or why it has none (`message`, `reason`)."""

    matches: tuple = ()
    message: str = ""
    reason: str = ""


def narrowed(last_matches: Sequence, name: str, features: Sequence[Feature]) -> Plan | None:
    """The last change limited to near `name`; None when a part of it is near an object
    already (then the line is an ordinary one: "the cup only" swaps objects elsewhere)."""
    local = []
    for m in last_matches:
        if m.feature.object is not None:
            return None
        wanted = _LOCAL.get(m.feature.template.id)
        found = [f for f in features if f.template.id == wanted and f.object is not None and f.object.name == name]
        if not found:
            where = "this task changes it" if wanted else "that change applies"
            return Plan(message=f"I can't limit '{describe(m.feature)}' to near the {name}: {where} along the whole "
                                "path. 'undo' takes it back.", reason="only near: no local form")
        local.append(replace(m, feature=found[0]))
    return Plan(tuple(local))


def local_options(matches: Sequence, features: Sequence[Feature], names: Sequence[str]) -> tuple[Feature, ...]:
    """"slower near it" with no object named yet: the local form of its one whole-path change,
    per scene object (the options of "near which object?"); () when the line is not one such
    change (then it is read as any other)."""
    if len(matches) != 1 or matches[0].feature.object is not None:
        return ()
    wanted = _LOCAL.get(matches[0].feature.template.id)
    found = (next((f for f in features if f.template.id == wanted and f.object is not None and f.object.name == name),
                  None) for name in names)
    return tuple(f for f in found if f is not None) if wanted else ()


def widened(last_matches: Sequence, features: Sequence[Feature]) -> Plan:
    """The last change made along the whole motion, or why it cannot be."""
    by_id = {f.id: f for f in features}
    whole = []
    for m in last_matches:
        if m.feature.object is None:
            return Plan(message=f"'{describe(m.feature)}' already applies along the whole path.",
                        reason="everywhere: already the whole path")
        wanted = by_id.get(_WHOLE.get(m.feature.template.id, ""))
        if wanted is None:
            return Plan(message=f"'{describe(m.feature)}' is about the {m.feature.object.name} itself; it has no "
                                "form along the whole path. 'undo' takes it back.",
                        reason="everywhere: no whole-path form")
        whole.append(replace(m, feature=wanted, phrase=wanted.phrases[0]))
    return Plan(tuple(whole))


_PLACE = re.compile(r"\b(?:near|around|round|by|over|above|past|beside|next\s+to|close\s+to|at)\s+(?:the\s+|that\s+|my\s+)?"
                    r"(?P<obj>[a-z][a-z' -]*)")


def whole_path_note(text: str, matches: Sequence, names: Sequence[str]) -> str | None:
    """The note for a move along an axis said with a place ("higher near the apple"): the
    move applies along the whole path, since no feature moves the path near one object only.
    It was applied with no word about the place, as if that part of the line had been done."""
    axis_moves = [m for m in matches if m.feature.template.deformation == "cartesian" and m.feature.object is None]
    if not axis_moves or any(m.feature.object is not None for m in matches):
        return None
    line = plain_line(text, _PUNCTUATION)
    for hit in _PLACE.finditer(line):
        said = hit.group("obj")
        name = next((n for n in sorted(names, key=len, reverse=True)
                     if said == n.lower() or said.startswith(n.lower() + " ")), None)
        if name is not None:
            ways = " and ".join(f"'{describe(m.feature)}'" for m in axis_moves)
            return (f"{ways} moves the whole path, not only near the {name} (no change here moves the path near one "
                    "object only); 'undo' takes it back")
    return None
