"""One correction, end to end, without any UI: features -> deformation -> robot stage.

`apply_matches` chains the chosen features on the current trajectory (a compound
correction applies its parts in order); `make_executable` asks the robot stage for a
timed joint trajectory and raises `InfeasibleTrajectory` (naming the waypoint) when the
robot cannot do it, in which case callers keep the previous trajectory.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from extract_chat.deformation import registry
from extract_chat.deformation.registry import DeformRequest, DeformResult
from extract_chat.language.matcher import FeatureMatch
from extract_chat.scene import Scene, Trajectory


@dataclass(frozen=True)
class Step:
    match: FeatureMatch
    result: DeformResult


@dataclass(frozen=True)
class Applied:
    trajectory: Trajectory
    state: Mapping[str, float]
    steps: tuple[Step, ...]

    @property
    def effect(self) -> str:
        return "; ".join(s.result.effect for s in self.steps)

    @property
    def notes(self) -> tuple[str, ...]:
        return tuple(n for s in self.steps for n in s.result.notes)


def apply_matches(
    scene: Scene,
    trajectory: Trajectory,
    matches: Sequence[FeatureMatch],
    state: Mapping[str, float] | None = None,
) -> Applied:
    """Apply each feature to the result of the one before (pure: inputs untouched)."""
    state = MappingProxyType(dict(state or {}))
    steps = []
    for m in matches:
        result = registry.apply(
            DeformRequest(m.feature, scene, trajectory, intensity=m.intensity, amount=m.amount, state=state,
                          factor=m.factor, min_distance=m.min_distance)
        )
        trajectory, state = result.trajectory, MappingProxyType(dict(result.state))
        steps.append(Step(m, result))
    return Applied(trajectory, state, tuple(steps))
