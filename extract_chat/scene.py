"""The data model: objects, the person's frame, the trajectory, the support surface.

Why it looks like this:
- Everything is a small frozen value; arrays are copied and made read-only on the way
  in, so a deformation can never mutate the trajectory it was given.
- Directions the user speaks of (*right*, *forward*, *up*) are not axes. A `Frame`
  stores, for one scene, which world vector each of them is; cartesian features ask the
  frame, never an axis index. LaTTe's frame is right = +x, forward = +y, up = +z; an
  xArm base frame (x forward, y left, z up) has right = -y.
- Object names are free text kept exactly as written; `name_key` is the one place that
  decides when two names are "the same" (case-insensitive, articles ignored).
- The table is the scene's support surface, not an object: an object named like it
  becomes the surface instead of getting distance features.
- Names may repeat (a real table has two cups). Every object has an `id`: its name when
  the name is unique (so feature ids, dev sets, recordings and /forget written before
  duplicates existed keep working), else the file's own `id`, else `cup#1`, `cup#2` in
  file order. `label` is how a person tells it apart ("the cup on the left"), computed
  once per scene by `instances.label_instances`.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from extract_chat.errors import SceneError
from extract_chat.instances import label_instances

DEFAULT_OBJECT_RADIUS_M = 0.03
"""Size assumed for an object whose size is not given [m]."""

SUPPORT_SURFACE_NAMES = frozenset({"table", "desk", "tabletop", "table top", "workbench", "counter"})
"""Object names treated as the support surface rather than as objects."""

_ARTICLES = re.compile(r"^(?:the|a|an|this|that|my)\s+", re.IGNORECASE)
_SPACES = re.compile(r"\s+")


@lru_cache(maxsize=16384)
def name_key(name: str) -> str:
    """The comparison key of an object name: lower case, no leading article, one space.
    Remembered: the matcher compares every object's key several times a line.

    >>> name_key("  The  Water Jug ")
    'water jug'
    """
    key = _SPACES.sub(" ", name.strip()).lower()
    while True:
        stripped = _ARTICLES.sub("", key)
        if stripped == key:
            return key
        key = stripped


def _finite_array(values, shape_tail: tuple[int, ...], what: str) -> np.ndarray:
    try:
        arr = np.array(values, dtype=float)
    except (TypeError, ValueError):
        raise SceneError(f"{what}: expected numbers, got {str(values)[:60]!r}") from None
    if arr.ndim != 1 + len(shape_tail) or tuple(arr.shape[1:]) != shape_tail:
        want = "N x " + " x ".join(map(str, shape_tail)) if shape_tail else "N"
        raise SceneError(f"{what}: expected shape {want}, got {tuple(arr.shape)}")
    bad = ~np.isfinite(arr)
    if bad.any():
        row = int(np.argwhere(bad)[0][0])
        raise SceneError(f"{what}: row {row} is not finite (NaN or inf); fix that value")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class Frame:
    """Which world direction is *right*, *forward* and *up* for the person correcting.

    Unit vectors in world coordinates; validated orthonormal and right-handed
    (right x forward = up).
    """

    right: tuple[float, float, float] = (1.0, 0.0, 0.0)
    forward: tuple[float, float, float] = (0.0, 1.0, 0.0)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        vecs = {}
        for key in ("right", "forward", "up"):
            v = np.asarray(getattr(self, key), dtype=float)
            if v.shape != (3,) or not np.all(np.isfinite(v)) or np.linalg.norm(v) < 1e-9:
                raise SceneError(f"frame.{key}: expected a non-zero 3-vector, got {getattr(self, key)!r}")
            v = v / np.linalg.norm(v)
            object.__setattr__(self, key, tuple(float(x) for x in v))
            vecs[key] = v
        r, f, u = vecs["right"], vecs["forward"], vecs["up"]
        if max(abs(r @ f), abs(r @ u), abs(f @ u)) > 1e-6:
            raise SceneError("frame: right, forward and up must be perpendicular")
        if np.linalg.norm(np.cross(r, f) - u) > 1e-6:
            raise SceneError(
                "frame: right x forward must equal up (a right-handed frame); "
                "check the sign of one direction"
            )

    def direction(self, name: str) -> np.ndarray:
        """World unit vector of a semantic direction: right/left/forward/back/up/down."""
        sign = 1.0
        base = {"left": "right", "back": "forward", "backward": "forward", "down": "up"}
        if name in base:
            name, sign = base[name], -1.0
        if name not in ("right", "forward", "up"):
            raise SceneError(f"unknown direction {name!r}; use right, left, forward, back, up or down")
        return sign * np.asarray(getattr(self, name))

    def to_dict(self) -> dict:
        return {"right": list(self.right), "forward": list(self.forward), "up": list(self.up)}


LATTE_FRAME = Frame()
"""LaTTe's world: right = +x, front = +y, up = +z."""


@dataclass(frozen=True)
class SceneObject:
    """A named object. Size is a radius [m] or box extents [m] (full lengths).

    `id` is given by the file or assigned by the `Scene` (see the module docstring);
    `color`, `size` (a word: "big", "small") and `description` are optional words a
    person may use to tell same-named objects apart; `label` is set by the `Scene`."""

    name: str
    position: np.ndarray
    radius_m: float | None = None
    extents_m: tuple[float, float, float] | None = None
    id: str | None = None
    color: str | None = None
    size: str | None = None
    description: str | None = None
    label: str | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not name_key(self.name):
            raise SceneError(f"object name must be non-empty text, got {self.name!r}")
        for attr in ("id", "color", "size", "description", "label"):
            value = getattr(self, attr)
            if value is not None and (not isinstance(value, str) or not value.strip()):
                raise SceneError(f"object {self.name!r}: {attr} must be non-empty text, got {value!r}")
        pos = _finite_array([self.position], (3,), f"object {self.name!r} position")[0]
        object.__setattr__(self, "position", pos)
        if self.radius_m is not None and not (math.isfinite(self.radius_m) and self.radius_m >= 0):
            raise SceneError(f"object {self.name!r}: radius must be a finite number >= 0")
        if self.extents_m is not None:
            ext = _finite_array([self.extents_m], (3,), f"object {self.name!r} extents")[0]
            if (ext < 0).any():
                raise SceneError(f"object {self.name!r}: extents must be >= 0")
            object.__setattr__(self, "extents_m", tuple(float(x) for x in ext))

    @property
    def key(self) -> str:
        return name_key(self.name)

    @property
    def ref(self) -> str:
        """The object's id (its name until the scene assigns one)."""
        return self.id or self.name

    @property
    def readable(self) -> str:
        """How replies and plots name it: "the cup on the left", or "the bowl"."""
        return self.label or f"the {self.name}"

    @property
    def size_radius_m(self) -> float:
        """Radius of a sphere that bounds the object [m]."""
        if self.radius_m is not None:
            return float(self.radius_m)
        if self.extents_m is not None:
            return float(np.linalg.norm(self.extents_m) / 2)
        return DEFAULT_OBJECT_RADIUS_M


@dataclass(frozen=True)
class Trajectory:
    """End-effector waypoints `positions` (N x 3) in the scene's world frame.

    `speed` (N,) is optional: LaTTe's normalised speed column (may be negative), or a
    native scene's speed scale. `orientations` (N x 4) are optional quaternions
    `[x, y, z, w]`.
    """

    positions: np.ndarray
    speed: np.ndarray | None = None
    orientations: np.ndarray | None = None

    def __post_init__(self) -> None:
        pos = _finite_array(self.positions, (3,), "trajectory positions")
        if len(pos) < 2:
            raise SceneError(f"trajectory: needs at least 2 waypoints, got {len(pos)}")
        object.__setattr__(self, "positions", pos)
        if self.speed is not None:
            sp = _finite_array(self.speed, (), "trajectory speed")
            if len(sp) != len(pos):
                raise SceneError(f"trajectory speed: {len(sp)} values for {len(pos)} waypoints")
            object.__setattr__(self, "speed", sp)
        if self.orientations is not None:
            q = _finite_array(self.orientations, (4,), "trajectory orientations")
            if len(q) != len(pos):
                raise SceneError(f"trajectory orientations: {len(q)} for {len(pos)} waypoints")
            norms = np.linalg.norm(q, axis=1)
            if (norms < 1e-9).any():
                raise SceneError(f"trajectory orientations: row {int(np.argmin(norms))} is a zero quaternion")
            q = q / norms[:, None]
            q.setflags(write=False)
            object.__setattr__(self, "orientations", q)

    def __len__(self) -> int:
        return len(self.positions)

    def with_positions(self, positions: np.ndarray) -> Trajectory:
        return replace(self, positions=positions)

    def with_speed(self, speed: np.ndarray | None) -> Trajectory:
        return replace(self, speed=speed)

    def as_rows(self) -> list[list[float]]:
        """Rows as written to files: x, y, z, then speed when the trajectory has one."""
        if self.speed is None:
            return self.positions.tolist()
        return np.column_stack([self.positions, self.speed]).tolist()


@dataclass(frozen=True)
class Placement:
    """Where the scene's world frame sits in the robot's base frame [m, quaternion xyzw]."""

    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    quaternion: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Scene:
    """Objects, the trajectory to correct, and the facts that give words a meaning.

    `table_z` is the height of the support surface along *up* (None: unknown, e.g. LaTTe
    samples). `robot` is the robot the scene declares (None: the command's default).
    `source` keeps what a reader needs to write the scene back in its own format.
    """

    objects: tuple[SceneObject, ...]
    trajectory: Trajectory
    frame: Frame = field(default_factory=Frame)
    table_z: float | None = None
    robot: str | None = None
    placement: Placement | None = None
    units: str = "m"
    name: str = "scene"
    instruction: str | None = None
    task: str | None = None
    """The task pack the scene is for (e.g. "feeding"); None: the default pack."""
    task_params: Mapping[str, object] = field(default_factory=dict)
    """Task-specific facts (e.g. feeding: which object is the bowl, its bottom height)."""
    source_format: str = "native"
    source: dict | None = None

    def __post_init__(self) -> None:
        objects, table_z = split_support_surface(self.objects, self.frame, self.table_z)
        objects = label_instances(assign_ids(objects), self.frame)
        object.__setattr__(self, "objects", tuple(objects))
        object.__setattr__(self, "table_z", table_z)

    def find_object(self, name: str) -> SceneObject | None:
        """The object with this id, else the one object with this name (None when the name
        is unknown or repeated: which cup is the resolver's decision, never the first)."""
        exact = next((o for o in self.objects if o.ref == name), None)
        if exact is not None:
            return exact
        key = name_key(name)
        named = [o for o in self.objects if o.key == key]
        return named[0] if len(named) == 1 else None

    def same_named(self, obj: SceneObject) -> list[SceneObject]:
        """The objects called like `obj` (itself included), in file order."""
        return [o for o in self.objects if o.key == obj.key]

    def with_trajectory(self, trajectory: Trajectory) -> Scene:
        return replace(self, trajectory=trajectory)


def assign_ids(objects: Sequence[SceneObject]) -> list[SceneObject]:
    """Ids per the module docstring; a repeated or clashing id is an error naming it."""
    counts: dict[str, int] = {}
    for o in objects:
        counts[o.key] = counts.get(o.key, 0) + 1
    numbers: dict[str, int] = {}
    out: list[SceneObject] = []
    for o in objects:
        if counts[o.key] == 1:
            ident = o.name
        else:
            numbers[o.key] = numbers.get(o.key, 0) + 1
            ident = o.id.strip() if o.id else f"{o.name.strip()}#{numbers[o.key]}"
        out.append(replace(o, id=ident))
    seen: dict[str, str] = {}
    names = {o.key for o in objects}
    for o in out:
        if o.id in seen:
            raise SceneError(f"two objects have the id {o.id!r}; give each {o.name!r} its own 'id'")
        if counts[o.key] > 1 and name_key(o.id) in names:
            raise SceneError(f"the id {o.id!r} of a {o.name!r} is also an object's name; pick another id")
        seen[o.id] = o.name
    return out


def split_support_surface(
    objects: Iterable[SceneObject], frame: Frame, table_z: float | None
) -> tuple[list[SceneObject], float | None]:
    """Separate objects named like the table; their height becomes `table_z` if unset."""
    kept: list[SceneObject] = []
    up = np.asarray(frame.up)
    for obj in objects:
        if obj.key in SUPPORT_SURFACE_NAMES:
            if table_z is None:
                table_z = float(obj.position @ up)
            continue
        kept.append(obj)
    return kept, table_z


def object_names(objects: Sequence[SceneObject]) -> list[str]:
    return [o.name for o in objects]
