"""Deformation functions by name, and the request/result types they share.

Why a registry: a template file says which function deforms for it, so a new task pack
is data plus functions registered here (`@register("bite_size")`), no change elsewhere.
Every function is pure: it reads a `DeformRequest` and returns a `DeformResult`, never
mutating the trajectory or the state it was given.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Protocol

from extract_chat.errors import TemplateError
from extract_chat.scene import Scene, SceneObject, Trajectory

_EMPTY: Mapping[str, float] = MappingProxyType({})


class TemplateFields(Protocol):
    """What a deformation reads of a feature's template (`features.model.FeatureTemplate`)."""

    @property
    def id(self) -> str: ...
    @property
    def deformation(self) -> str: ...
    @property
    def params(self) -> Mapping[str, object]: ...


class FeatureFields(Protocol):
    """What a deformation reads of a feature (`features.model.Feature` has it): the template's
    id, function name and params, and the object. Deformations know no more of features, so
    `deformation` never imports `features` (which imports `deformation` to check names)."""

    @property
    def template(self) -> TemplateFields: ...
    @property
    def object(self) -> SceneObject | None: ...


@dataclass(frozen=True)
class DeformRequest:
    """What a deformation needs.

    `intensity` is the weight w (1.0 plain, 0.7 "a bit", 1.5 "a lot"); `amount` is an
    explicit magnitude in the scene's units ("5 cm lower" -> 0.05) that overrides w when
    given; `factor` a speed factor (new / old speed) and `min_distance` a target for the
    closest approach to the object's surface ("at least 20 cm from"), for the
    deformations that take them. `state` is the task's parameter state (e.g. feeding's
    DMP weight scale) that corrections chain on.
    """

    feature: FeatureFields
    scene: Scene
    trajectory: Trajectory
    intensity: float = 1.0
    amount: float | None = None
    state: Mapping[str, float] = field(default_factory=lambda: _EMPTY)
    factor: float | None = None
    min_distance: float | None = None


    @property
    def params(self) -> Mapping[str, object]:
        """The template's parameters (e.g. `direction`, `sign`, `radius`)."""
        return self.feature.template.params

    @property
    def obj(self) -> SceneObject | None:
        """The object a per-object feature concerns (None for the others)."""
        return self.feature.object

    @property
    def source(self) -> str:
        """The template id, for messages that say which template is wrong."""
        return self.feature.template.id


@dataclass(frozen=True)
class AmountReport:
    """What became of an explicit amount: asked for, reached, and why not when short.

    `kind` is shift | distance_change | min_distance | speed_factor | speed_change (the
    quantity `asked` and `reached` are in: scene units, or new/old speed for a factor);
    `capped` is True when `reached` falls short of `asked` and `why` says what stopped it.
    """

    kind: str
    asked: float
    reached: float
    unit: str
    capped: bool = False
    why: str = ""

    def to_json(self) -> dict:
        return {"kind": self.kind, "asked": self.asked, "reached": self.reached, "unit": self.unit,
                "capped": self.capped, "why": self.why}

@dataclass(frozen=True)
class DeformResult:
    """The new trajectory and state, and what changed, in words and numbers.

    `effect` is the short explanation ("up 6.8 cm", "closest approach to the cup
    12.1 -> 18.3 cm"); `measures` are the same facts as numbers, for logs and tests;
    `notes` are warnings worth telling the user (e.g. the radius had to grow).
    """

    trajectory: Trajectory
    effect: str
    state: Mapping[str, float] = field(default_factory=lambda: _EMPTY)
    measures: Mapping[str, float] = field(default_factory=lambda: _EMPTY)
    notes: tuple[str, ...] = ()
    amount: AmountReport | None = None
    """Set when the request carried an explicit amount, factor or minimum distance."""


DeformationFn = Callable[[DeformRequest], DeformResult]
_REGISTRY: dict[str, DeformationFn] = {}


def register(name: str) -> Callable[[DeformationFn], DeformationFn]:
    """Register a deformation function under the name templates use."""

    def decorate(fn: DeformationFn) -> DeformationFn:
        if name in _REGISTRY and _REGISTRY[name] is not fn:
            raise ValueError(f"deformation {name!r} registered twice")
        _REGISTRY[name] = fn
        return fn

    return decorate


BUILTIN_MODULES = ("cartesian", "distance", "speed", "feeding")


_BUILTIN_LOADED: list[bool] = []


def _load_builtin() -> None:
    """Import the built-in deformation modules; importing registers their functions (once:
    every deformation asks)."""
    if _BUILTIN_LOADED:
        return
    import importlib

    for module in BUILTIN_MODULES:
        importlib.import_module(f"extract_chat.deformation.{module}")
    _BUILTIN_LOADED.append(True)


def get(name: str) -> DeformationFn:
    _load_builtin()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise TemplateError(
            f"unknown deformation {name!r}; known: {', '.join(sorted(_REGISTRY))}"
        ) from None


def names() -> list[str]:
    _load_builtin()
    return sorted(_REGISTRY)


def apply(request: DeformRequest) -> DeformResult:
    """Deform with the function the request's feature template names."""
    return get(request.feature.template.deformation)(request)
