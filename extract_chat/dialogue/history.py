"""The session's past: a list of snapshots and a cursor, so undo/redo/reset are cursor moves.

A snapshot is never changed once taken (only its robot plan is redone when the robot
is switched), so undoing can never corrupt a trajectory, and a new change after an undo
drops the undone ones the way an editor's redo stack does.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from extract_chat.scene import Trajectory

NO_CHANGE_M = 5e-4
"""A correction that moves no waypoint by more than this [m] (nor speed or state) is no change."""


@dataclass(frozen=True)
class Snapshot:
    trajectory: Trajectory
    state: Mapping[str, float]
    plan: object | None
    """The robot stage's `RobotPlan` for this trajectory (None without a robot)."""
    label: str
    problem: str | None = None
    """Why the robot cannot execute this trajectory (initial trajectories only)."""
    change: object | None = None
    """The `followups.Change` that made this snapshot (which turn, which features), so a
    follow-up ("more", "too much") reads the change in effect; None for the initial one."""


class Timeline:
    """Snapshots with a cursor on the current one; index 0 is the scene's initial trajectory."""

    def __init__(self, initial: Snapshot):
        self.snapshots: list[Snapshot] = [initial]
        self.cursor = 0

    @property
    def current(self) -> Snapshot:
        return self.snapshots[self.cursor]

    @property
    def previous(self) -> Snapshot | None:
        return self.snapshots[self.cursor - 1] if self.cursor > 0 else None

    @property
    def initial(self) -> Snapshot:
        return self.snapshots[0]

    def push(self, snapshot: Snapshot) -> None:
        """A new current snapshot; anything undone before it can no longer be redone."""
        self.snapshots = self.snapshots[: self.cursor + 1]
        self.snapshots.append(snapshot)
        self.cursor += 1

    def undo(self) -> Snapshot | None:
        """Step back; the snapshot undone, or None at the initial trajectory."""
        if self.cursor == 0:
            return None
        self.cursor -= 1
        return self.snapshots[self.cursor + 1]

    def redo(self) -> Snapshot | None:
        """Step forward again; the snapshot redone, or None when nothing was undone."""
        if self.cursor == len(self.snapshots) - 1:
            return None
        self.cursor += 1
        return self.current

    def reset(self) -> bool:
        """The initial trajectory as a new step (so undo goes back); False when already there."""
        if self.cursor == 0:
            return False
        self.snapshots = self.snapshots[: self.cursor + 1] + [self.initial]
        self.cursor = len(self.snapshots) - 1
        return True

    @property
    def base(self) -> Snapshot | None:
        """What the current change was applied to (None at the initial trajectory)."""
        return self.previous

    def replace_last(self, snapshot: Snapshot) -> None:
        """The current change redone differently ("too much", "the other way", "no, left"):
        one step, so a single undo returns to before the original change."""
        if self.cursor == 0:
            raise ValueError("no change to replace at the initial trajectory")
        self.snapshots = self.snapshots[: self.cursor] + [snapshot]

    def replace_current(self, snapshot: Snapshot) -> None:
        """The current step re-planned (e.g. for another robot); its trajectory stays."""
        self.snapshots[self.cursor] = snapshot

    def replan(self, plan_or_problem) -> None:
        """Every step re-planned with `plan_or_problem(trajectory) -> (plan, problem)`, for
        another robot: an undo or redo must not land on a plan made for the robot before
        (`/run` then refused it, and `/export x.csv` wrote the old robot's joints). A step
        the new robot cannot execute keeps its trajectory and says why (`problem`)."""
        done: dict[int, Snapshot] = {}  # a reset step is the initial snapshot again: plan it once
        for i, snap in enumerate(self.snapshots):
            if id(snap) not in done:
                plan, problem = plan_or_problem(snap.trajectory)
                done[id(snap)] = Snapshot(snap.trajectory, snap.state, plan, snap.label, problem, snap.change)
            self.snapshots[i] = done[id(snap)]


def step_words(snapshot: Snapshot) -> str:
    """What undoing or redoing this step means to the person: its change, or for a
    `/reset` step (the initial trajectory pushed again) "the reset to the initial
    trajectory" (its label alone read "Undone: initial.")."""
    return snapshot.label if snapshot.change is not None else "the reset to the initial trajectory"


def changed(before: Snapshot, trajectory: Trajectory, state: Mapping[str, float]) -> bool:
    """Does this trajectory and task state differ from the snapshot enough to be a step?"""
    a, b = before.trajectory, trajectory
    if np.max(np.abs(a.positions - b.positions)) > NO_CHANGE_M:
        return True
    if (a.speed is None) != (b.speed is None) or (a.speed is not None and not np.allclose(a.speed, b.speed)):
        return True
    return dict(before.state) != dict(state)
