"""Feature templates and the features a scene generates from them.

A *template* is data from a TOML pack: an id (the paper's name), whether it is
scene-specific (its phrases hold `{obj}`), its phrases, the name of its deformation
function and that function's parameters. A *feature* is a template bound to this scene:
one per object for scene-specific templates, one for each scene-independent template.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from types import MappingProxyType

from extract_chat.scene import SceneObject


@dataclass(frozen=True)
class FeatureTemplate:
    """One template of a task pack, as loaded and validated from its TOML file."""

    id: str
    phrases: tuple[str, ...]
    deformation: str
    scene_specific: bool = False
    params: Mapping[str, object] = field(default_factory=lambda: MappingProxyType({}))
    opposite: str | None = None
    """Id of the template that means the opposite (for the direction check)."""
    description: str = ""
    source_file: str = ""


@dataclass(frozen=True)
class Feature:
    """A template bound to the scene (to one object when scene-specific)."""

    template: FeatureTemplate
    object: SceneObject | None = None

    @property
    def id(self) -> str:
        """`template` for scene-independent, `template:object id` otherwise (the id is the
        name as written unless the name repeats in the scene: `cup#1`)."""
        if self.object is None:
            return self.template.id
        return f"{self.template.id}:{self.object.ref}"

    @property
    def phrases(self) -> tuple[str, ...]:
        """The template's phrases with `{obj}` filled by the object's name as written (two
        cups get the same phrases: which cup is the resolver's decision, not the embedding's)."""
        if self.object is None:
            return self.template.phrases
        return tuple(fill_object(p, self.object.name) for p in self.template.phrases)

    @property
    def opposite_id(self) -> str | None:
        if self.template.opposite is None:
            return None
        if self.object is None:
            return self.template.opposite
        return f"{self.template.opposite}:{self.object.ref}"


@lru_cache(maxsize=65536)
def fill_object(phrase: str, name: str) -> str:
    """Fill `{obj}` with an object's name; "the {obj}" and "{obj}" read alike for a name
    that already starts with an article, so no "the the cup"."""
    lowered = name.strip()
    for article in ("the ", "a ", "an "):
        if lowered.lower().startswith(article):
            for prefix in ("the {obj}", "The {obj}", "a {obj}", "an {obj}"):
                phrase = phrase.replace(prefix, "{obj}")
            break
    return phrase.replace("{obj}", lowered)
