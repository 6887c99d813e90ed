"""What a sample's text asks for, by the generator's labels or its phrase grammar.

Why it is built this way:
- This is the *feature-matching* side of the benchmark only: which of our feature ids
  a sample's text names, so that the match accuracy can compare them with what the
  matcher chose. It never decides whether an output is right; that is the judge's job
  (`judge.py`), which reads the ground truth instead.
- Generated samples carry the ids (`expected_features`); files without them (LaTTe's
  derived sample format, or generator files from elsewhere) are read with the
  generator's phrase grammar (`intent_from_text`). A text outside that grammar has no
  known intent: it is counted, and its match is not scored.
- `is_template_text` marks the samples whose text is one of our own template phrases
  (filled with the sample's object names): those test the copy, not the understanding,
  and the "novel text" group leaves them out.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from extract_chat.features.generate import generate_features
from extract_chat.features.templates import TemplatePack
from extract_chat.scene import Scene, name_key

CHANGE_TYPES = ("dist", "cartesian", "speed")


@dataclass(frozen=True)
class Intent:
    """The feature ids a sample's text names. `source` says where they came from:
    "labels" (the file's) or "grammar" (read from the text)."""

    change_type: str
    features: tuple[str, ...]
    source: str = "labels"


_CART_WORDS = {
    "left": "y_cart_decrease", "right": "y_cart_increase", "front": "x_cart_increase",
    "back": "x_cart_decrease", "top": "z_cart_increase", "upper part": "z_cart_increase",
    "bottom part": "z_cart_decrease", "bottom": "z_cart_decrease",
}
_CART_RE = re.compile(r"^(?:(?:stay on the|go to the)\s+)?(left|right|front|back|top|upper part|bottom part|bottom)$")
_DOWN_RE = re.compile(r"^(?:go|stay) down$")
_DIST_RE = re.compile(r"\b(closer to|further away from|smaller distance from|bigger distance from) the (?P<obj>.+)$")
_SPEED_RE = re.compile(r"\b(faster|slower|increase the speed|reduce the speed)\b")
_PLACE_RE = re.compile(
    r"\b(?:when passing close to|while passing next to|when passing near|nearby|"
    r"in the surrounding of|in the proximity of) the (?P<obj>.+)$"
)


def intent_from_text(text: str, scene: Scene) -> tuple[str, tuple[str, ...]] | None:
    """(change type, expected feature ids) of a text under the generator's grammar, or
    None when the text is outside it (or names no object of the scene)."""
    t = " ".join(text.lower().split())
    m = _SPEED_RE.search(t)
    if m:
        change = "increase" if m.group(1) in ("faster", "increase the speed") else "decrease"
        place = _PLACE_RE.search(t)
        if place is None:
            return "speed", (f"speed_{change}",)
        obj = scene.find_object(place.group("obj"))
        return None if obj is None else ("speed", (f"obj_speed_{change}:{obj.name}",))
    m = _DIST_RE.search(t)
    if m:
        obj = scene.find_object(m.group("obj"))
        change = "increase" if m.group(1) in ("further away from", "bigger distance from") else "decrease"
        return None if obj is None else ("dist", (f"obj_distance_{change}:{obj.name}",))
    m = _CART_RE.match(t)
    if m:
        return "cartesian", (_CART_WORDS[m.group(1)],)
    if _DOWN_RE.match(t):
        return "cartesian", ("z_cart_decrease",)
    return None


def split_id(feature_id: str) -> tuple[str, str | None]:
    """(template id, object name key or None) of a feature id like `t:obj`."""
    template, _, obj = feature_id.partition(":")
    return template, (name_key(obj) if obj else None)


def same_features(expected: Sequence[str], got: Sequence[str]) -> bool:
    """Whether two lists of feature ids name the same templates and objects in order."""
    return [split_id(e) for e in expected] == [split_id(g) for g in got]


def intent_of(scene: Scene) -> Intent | None:
    """The sample's intent from its labels, else from its text; None if unknown."""
    source = scene.source or {}
    labels = source.get("expected_features")
    change_type = source.get("change_type")
    if labels and change_type in CHANGE_TYPES:
        return Intent(str(change_type), tuple(str(f) for f in labels), "labels")
    parsed = intent_from_text(scene.instruction or "", scene)
    if parsed is None:
        return None
    return Intent(parsed[0], parsed[1], "grammar")


def scene_phrases(scene: Scene, pack: TemplatePack) -> list[str]:
    """Every phrase of the scene's features, `{obj}` filled with its object names."""
    return [p for f in generate_features(scene, pack) for p in f.phrases]


def is_template_text(scene: Scene, pack: TemplatePack, phrases: Sequence[str] | None = None) -> bool:
    """Whether the sample's text (lower-cased) is one of our template phrases filled with
    its own object names: such a sample tests the copy, not the understanding."""
    text = " ".join((scene.instruction or "").lower().split())
    phrases = scene_phrases(scene, pack) if phrases is None else phrases
    return any(text == p.lower() for p in phrases)
