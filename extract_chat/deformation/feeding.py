"""The feeding task's bite size: scale the scoop's DMP weights (ExTraCT, "Assistive Feeding").

The paper changes the bite size "by scaling up the weight of the DMP". How we apply it:

- **Only the scoop is a DMP.** From the demonstration (the scene's initial trajectory)
  we cut the *scoop segment*: from the last waypoint at least `scoop_clearance_m` above
  the food surface before the spoon enters the food, to the first such waypoint after
  it leaves. A DMP (`dmp.py`) learns that segment; everything before and after it --
  above all the approach to the person's mouth -- stays exactly the demonstration's.
  A bite-size change must never change how the spoon comes to a face.
- **The state is the weight scale.** `state["bite_scale"]` (absent: 1.0) multiplies the
  forcing-term weights. Each correction multiplies it by `exp(sign * BITE_LOG_STEP * w)`
  (x1.25 for a plain "bigger bite", x0.8 for "smaller"; "bigger" then "smaller" returns
  exactly), so corrections chain, and the positions are always rolled out from the
  demonstration, never from a previous result (no drift). The DMP's forcing term holds
  the scoop's departure from the straight chord between the segment's ends, so a larger
  scale dips deeper *and* spends longer below the surface (the spoon crosses the
  surface earlier and leaves it later).
- **Limits come from the bowl** (`scene.task_params`, heights along `scene.frame.up`):
  the spoon never goes below `bowl_bottom_z + bottom_margin_m`, never leaves the rim
  radius (bowl radius - `wall_margin_m`) while in the food, and always reaches at least
  `min_scoop_depth_m` below `food_surface_z` (a scoop that takes nothing is no bite).
  The scale is clamped to that interval and the result says so in its notes.
- **Orientations and speed.** The demonstration's spoon orientations are kept per
  waypoint (the tilt follows the scoop's phase, and the robot stage tracks it); the
  current trajectory's speed column is kept (feeding speed is the generic `speed`
  deformation, which only touches that column).

Because the DMP is linear in its weights, a rollout at scale s equals
`rollout(0) + s * (rollout(1) - rollout(0))`; the limits are found on that affine family
(cheap), the returned trajectory is a real rollout at the chosen scale.

task_params read here (all heights along *up*, lengths in metres):
  bowl (name of the bowl object), bowl_bottom_z, food_surface_z (required);
  bottom_margin_m = 0.005, min_scoop_depth_m = 0.005, wall_margin_m = 0.01,
  scoop_clearance_m = 0.01, spoon_width_m = 0.03 (optional).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from extract_chat.deformation.dmp import DiscreteDMP
from extract_chat.deformation.registry import DeformRequest, DeformResult, register
from extract_chat.errors import SceneError, TemplateError, UserInputError
from extract_chat.scene import Scene, Trajectory

STATE_KEY = "bite_scale"
BITE_LOG_STEP = math.log(1.25)
"""ln of the weight-scale factor of a plain (w = 1) bite-size correction."""
SCALE_CEILING = 4.0
"""No scale beyond this, whatever the bowl allows (a DMP far from its demonstration)."""
_GRID_STEP = 0.01
_BISECT_STEPS = 40

DEFAULTS_M = {
    "bottom_margin_m": 0.005,
    "min_scoop_depth_m": 0.005,
    "wall_margin_m": 0.01,
    "scoop_clearance_m": 0.01,
    "spoon_width_m": 0.03,
}

NOTE_LARGEST = "at the largest bite this bowl allows"
NOTE_SMALLEST = "at the smallest bite that still takes food"


@dataclass(frozen=True)
class Bowl:
    """The bowl as the bite-size limits see it (heights along the scene's up) [m]."""

    name: str
    centre: np.ndarray
    rim_radius_m: float
    bottom_z_m: float
    food_surface_z_m: float
    bottom_margin_m: float
    min_scoop_depth_m: float
    wall_margin_m: float
    scoop_clearance_m: float
    spoon_width_m: float


def _number(params: Mapping[str, object], key: str, default: float | None = None) -> float:
    value = params.get(key, default)
    if value is None:
        raise SceneError(f"feeding scene: task_params needs {key!r} (a height along up, in metres)")
    try:
        number = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise SceneError(f"feeding scene: task_params.{key} must be a number, got {value!r}") from None
    if not math.isfinite(number):
        raise SceneError(f"feeding scene: task_params.{key} must be finite, got {value!r}")
    return number


def bowl_of(scene: Scene) -> Bowl:
    """Read and check the bowl facts a feeding scene declares."""
    params = scene.task_params
    name = params.get("bowl")
    if not isinstance(name, str) or not name.strip():
        raise SceneError("feeding scene: task_params.bowl must name the bowl object, e.g. \"bowl\"")
    obj = scene.find_object(name)
    if obj is None:
        known = ", ".join(o.name for o in scene.objects) or "none"
        raise SceneError(f"feeding scene: no object called {name!r} for the bowl; objects: {known}")
    bottom = _number(params, "bowl_bottom_z")
    surface = _number(params, "food_surface_z")
    extra = {key: _number(params, key, default) for key, default in DEFAULTS_M.items()}
    for key, value in extra.items():
        if value < 0:
            raise SceneError(f"feeding scene: task_params.{key} must be >= 0, got {value}")
    if surface - bottom <= extra["bottom_margin_m"] + extra["min_scoop_depth_m"]:
        raise SceneError(
            f"feeding scene: food_surface_z ({surface}) must be above bowl_bottom_z ({bottom}) by more "
            f"than bottom_margin_m + min_scoop_depth_m ({extra['bottom_margin_m'] + extra['min_scoop_depth_m']})"
        )
    return Bowl(
        name=obj.name,
        centre=obj.position,
        rim_radius_m=obj.size_radius_m,
        bottom_z_m=bottom,
        food_surface_z_m=surface,
        **extra,
    )


def _geometry(scene: Scene, positions: np.ndarray, bowl: Bowl) -> tuple[np.ndarray, np.ndarray]:
    """Heights along up (N,) and horizontal distances from the bowl's axis (N,) [m]."""
    up = np.asarray(scene.frame.up)
    pos = np.asarray(positions, dtype=float)
    rel = pos - bowl.centre[None, :]
    height = pos @ up
    horizontal = rel - (rel @ up)[:, None] * up[None, :]
    return height, np.linalg.norm(horizontal, axis=1)


def scoop_depth_m(scene: Scene, positions: np.ndarray) -> float:
    """How far below the food surface the spoon goes while over the bowl [m].

    Signed: negative means the spoon stays that far above the food. Waypoints outside
    the bowl's rim radius do not count.
    """
    bowl = bowl_of(scene)
    height, radial = _geometry(scene, positions, bowl)
    over = radial <= bowl.rim_radius_m
    if not over.any():
        raise SceneError(f"the trajectory never passes over the {bowl.name} (radius {bowl.rim_radius_m} m)")
    return float(bowl.food_surface_z_m - height[over].min())


def _below_surface(scene: Scene, positions: np.ndarray, bowl: Bowl) -> tuple[np.ndarray, np.ndarray]:
    """Per path segment: horizontal length [m] and depth below the surface at both ends
    (clipped at 0, 0 outside the rim) [m]."""
    height, radial = _geometry(scene, positions, bowl)
    depth = np.where(radial <= bowl.rim_radius_m, bowl.food_surface_z_m - height, -np.inf)
    up = np.asarray(scene.frame.up)
    step = np.diff(np.asarray(positions, dtype=float), axis=0)
    step_h = np.linalg.norm(step - (step @ up)[:, None] * up[None, :], axis=1)
    return step_h, depth


def scoop_volume_proxy(scene: Scene, positions: np.ndarray) -> float:
    """Food swept by the spoon, a proxy for the bite [m^3].

    The area between the food surface and the path, in the vertical sheet the path
    sweeps (horizontal length x depth below the surface, trapezoids; only over the
    bowl), times the spoon's width (`spoon_width_m`). It ranks scoops by how much food
    they plough through; it is not a prediction of what stays on the spoon.
    """
    bowl = bowl_of(scene)
    step_h, depth = _below_surface(scene, positions, bowl)
    d = np.clip(depth, 0.0, None)
    area_m2 = float(np.sum(step_h * 0.5 * (d[:-1] + d[1:])))
    return area_m2 * bowl.spoon_width_m


def scoop_length_m(scene: Scene, positions: np.ndarray) -> float:
    """Horizontal length of the path below the food surface over the bowl [m]
    (a segment that crosses the surface counts its part below, linearly interpolated)."""
    bowl = bowl_of(scene)
    step_h, depth = _below_surface(scene, positions, bowl)
    d0, d1 = depth[:-1], depth[1:]
    frac = np.where((d0 >= 0) & (d1 >= 0), 1.0, 0.0)
    cross = np.isfinite(d0) & np.isfinite(d1) & ((d0 >= 0) != (d1 >= 0))
    frac[cross] = np.maximum(d0[cross], d1[cross]) / (np.abs(d0[cross]) + np.abs(d1[cross]))
    return float(np.sum(step_h * frac))


@dataclass(frozen=True)
class ScoopModel:
    """The demonstration's scoop segment `[start_index, end_index]` and its DMP.

    `base` and `unit` are the segment rollouts at weight scale 0 and the per-unit-scale
    change, so positions at scale s are `base + s * unit` (the DMP is linear in its
    weights).
    """

    start_index: int
    end_index: int
    dmp: DiscreteDMP
    base: np.ndarray
    unit: np.ndarray

    @property
    def n_samples(self) -> int:
        return self.end_index - self.start_index + 1


def scoop_segment(scene: Scene, demo: np.ndarray, bowl: Bowl) -> tuple[int, int]:
    """Indices of the first and last waypoint of the scoop in the demonstration."""
    height, radial = _geometry(scene, demo, bowl)
    in_food = np.flatnonzero((height < bowl.food_surface_z_m) & (radial <= bowl.rim_radius_m))
    if len(in_food) == 0:
        raise SceneError(
            f"the feeding demonstration never goes below the food surface "
            f"(food_surface_z = {bowl.food_surface_z_m}) inside the {bowl.name}; there is no scoop to scale"
        )
    clear = height >= bowl.food_surface_z_m + bowl.scoop_clearance_m
    before = np.flatnonzero(clear[: in_food[0]])
    after = np.flatnonzero(clear[in_food[-1] + 1 :])
    start = int(before[-1]) if len(before) else 0
    end = int(in_food[-1] + 1 + after[0]) if len(after) else len(demo) - 1
    if end - start < 4:
        raise SceneError(
            f"the feeding demonstration's scoop has only {end - start + 1} waypoints "
            f"({start}..{end}); a DMP needs at least 5"
        )
    return start, end


@lru_cache(maxsize=16)
def _fit_scoop(demo_bytes: bytes, n: int, start: int, end: int) -> tuple[DiscreteDMP, np.ndarray, np.ndarray]:
    demo = np.frombuffer(demo_bytes, dtype=float).reshape(n, 3)
    segment = demo[start : end + 1]
    dmp = DiscreteDMP.fit(segment)
    base = dmp.rollout(len(segment), 0.0)
    unit = dmp.rollout(len(segment), 1.0) - base
    unit.setflags(write=False)
    return dmp, base, unit


def scoop_model(scene: Scene) -> ScoopModel:
    """The DMP of the scene's demonstration scoop (learned once per demonstration)."""
    bowl = bowl_of(scene)
    demo = np.ascontiguousarray(scene.trajectory.positions, dtype=float)
    start, end = scoop_segment(scene, demo, bowl)
    dmp, base, unit = _fit_scoop(demo.tobytes(), len(demo), start, end)
    return ScoopModel(start, end, dmp, base, unit)


def _positions_at(scene: Scene, model: ScoopModel, scale: float) -> np.ndarray:
    """Whole-trajectory positions with the scoop at `scale`, from the affine family."""
    out = np.array(scene.trajectory.positions, dtype=float)
    out[model.start_index : model.end_index + 1] = model.base + scale * model.unit
    return out


def _too_big(scene: Scene, bowl: Bowl, positions: np.ndarray) -> bool:
    height, radial = _geometry(scene, positions, bowl)
    over = radial <= bowl.rim_radius_m
    if (height[over] < bowl.bottom_z_m + bowl.bottom_margin_m).any():
        return True
    in_food = height < bowl.food_surface_z_m
    return bool((radial[in_food] > bowl.rim_radius_m - bowl.wall_margin_m).any())


def _bisect(pred, lo: float, hi: float) -> float:
    """Boundary of a predicate false at lo and true at hi (returns the false side)."""
    for _ in range(_BISECT_STEPS):
        mid = 0.5 * (lo + hi)
        if pred(mid):
            hi = mid
        else:
            lo = mid
    return lo if not pred(lo) else hi


def bite_scale_limits(scene: Scene) -> tuple[float, float]:
    """The smallest and largest weight scale the bowl allows (see the module docstring)."""
    bowl = bowl_of(scene)
    model = scoop_model(scene)

    def too_big(s: float) -> bool:
        return _too_big(scene, bowl, _positions_at(scene, model, s))

    def deep_enough(s: float) -> bool:
        return scoop_depth_m(scene, _positions_at(scene, model, s)) >= bowl.min_scoop_depth_m

    grid = np.arange(0.0, SCALE_CEILING + 0.5 * _GRID_STEP, _GRID_STEP)
    big = [too_big(float(s)) for s in grid]
    if big[0]:
        raise SceneError(
            f"even without a scoop the spoon path leaves the {bowl.name}'s limits; check bowl_bottom_z, "
            "the bowl's radius and the demonstration"
        )
    first_big = next((i for i, b in enumerate(big) if b), None)
    hi = SCALE_CEILING if first_big is None else _bisect(too_big, float(grid[first_big - 1]), float(grid[first_big]))
    first_deep = next((i for i, s in enumerate(grid) if deep_enough(float(s))), None)
    if first_deep is None or grid[first_deep] > hi:
        raise SceneError(
            f"no scoop fits this {bowl.name}: none reaches min_scoop_depth_m = {bowl.min_scoop_depth_m} m below "
            "the food surface without passing its bottom margin or rim"
        )
    if first_deep == 0:
        lo = 0.0
    else:
        lo = _bisect(deep_enough, float(grid[first_deep - 1]), float(grid[first_deep]))
        lo = lo if deep_enough(lo) else float(grid[first_deep])
    return lo, hi


def _scale_for_depth(scene: Scene, model: ScoopModel, target_m: float, lo: float, hi: float) -> float:
    """The scale in [lo, hi] whose scoop reaches `target_m` below the surface (clamped)."""

    def deeper(s: float) -> bool:
        return scoop_depth_m(scene, _positions_at(scene, model, s)) >= target_m

    if deeper(lo):
        return lo
    if not deeper(hi):
        return hi
    a, b = lo, hi
    for _ in range(_BISECT_STEPS):
        mid = 0.5 * (a + b)
        a, b = (a, mid) if deeper(mid) else (mid, b)
    return b


def bite_positions(scene: Scene, bite_scale: float) -> np.ndarray:
    """The demonstration with its scoop rolled out at `bite_scale` (N x 3) [m]."""
    model = scoop_model(scene)
    out = np.array(scene.trajectory.positions, dtype=float)
    out[model.start_index : model.end_index + 1] = model.dmp.rollout(model.n_samples, bite_scale)
    out.setflags(write=False)
    return out


def _format_depth(value_m: float, units: str) -> str:
    return f"{value_m * 100:.1f}" if units == "m" else f"{value_m:.3f}"


@register("bite_size")
def bite_size(request: DeformRequest) -> DeformResult:
    """Bigger (params.sign = +1) or smaller (-1) bite: rescale the scoop DMP's weights."""
    scene = request.scene
    try:
        sign = float(request.params.get("sign", 1))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        sign = 0.0
    if sign not in (1.0, -1.0):
        raise TemplateError(
            f"feature {request.source!r}: bite_size needs params.sign = 1 (bigger) or -1 (smaller)"
        )
    w = float(request.intensity)
    if not (math.isfinite(w) and w > 0):
        raise UserInputError(f"bite size: intensity must be a positive number, got {request.intensity}")
    old = float(request.state.get(STATE_KEY, 1.0))
    if not (math.isfinite(old) and old >= 0):
        raise UserInputError(f"bite size: state {STATE_KEY} must be a number >= 0, got {old}")

    bowl = bowl_of(scene)
    model = scoop_model(scene)
    lo, hi = bite_scale_limits(scene)
    before = _positions_at(scene, model, old)
    depth_before = scoop_depth_m(scene, before)
    if request.amount is not None:
        target_depth = depth_before + sign * abs(float(request.amount))
        wanted = _scale_for_depth(scene, model, target_depth, 0.0, SCALE_CEILING)
    else:
        wanted = old * math.exp(sign * BITE_LOG_STEP * w)
    new = min(max(wanted, lo), hi)
    notes: tuple[str, ...] = ()
    if sign > 0 and wanted >= hi:
        notes = (NOTE_LARGEST,)
    elif sign < 0 and wanted <= lo:
        notes = (NOTE_SMALLEST,)

    demo = scene.trajectory
    positions = bite_positions(scene, new)
    current = request.trajectory
    speed = current.speed if current.speed is not None and len(current.speed) == len(positions) else demo.speed
    trajectory = Trajectory(positions=positions, speed=speed, orientations=demo.orientations)

    depth_after = scoop_depth_m(scene, positions)
    swept_before = scoop_volume_proxy(scene, before)
    swept_after = scoop_volume_proxy(scene, positions)
    word = "bigger bite" if sign > 0 else "smaller bite"
    unit = "cm" if scene.units == "m" else scene.units
    if math.isclose(new, old, rel_tol=1e-9, abs_tol=1e-12):
        limit = f"the largest bite this {bowl.name} allows" if sign > 0 else "the smallest bite that still takes food"
        effect = f"{word}: already {limit} (scoop depth {_format_depth(depth_after, scene.units)} {unit})"
    else:
        effect = f"{word}: scoop depth {_format_depth(depth_before, scene.units)} -> {_format_depth(depth_after, scene.units)} {unit}"
        if swept_before > 0:
            effect += f", food swept x{swept_after / swept_before:.2f}"
    state = dict(request.state)
    state[STATE_KEY] = new
    return DeformResult(
        trajectory=trajectory,
        effect=effect,
        state=state,
        measures={
            "scoop_depth_m": depth_after,
            "previous_scoop_depth_m": depth_before,
            "scoop_volume_proxy": swept_after,
            "scoop_length_m": scoop_length_m(scene, positions),
            STATE_KEY: new,
            "bite_scale_min": lo,
            "bite_scale_max": hi,
        },
        notes=notes,
    )
