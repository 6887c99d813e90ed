"""Connect a dialogue `Session` to a `SessionRecorder`: every reply becomes a turn.

The engine knows nothing of MCAP; it tells observers about each reply. This observer
writes the context once, then per turn the record, the trajectories before and after,
the joint trajectory and the robot's link poses over time (for Foxglove's 3D panel), and
after a `/run` turn the run (planned and measured joints, contacts, report).
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Protocol

import numpy as np

from extract_chat.formats.scene_files import native_dict
from extract_chat.recording.recorder import SessionRecorder
from extract_chat.resources import default_session_path

__all__ = ["attach_recorder", "default_session_path"]

LINK_POSE_SAMPLES = 20


def _joint_dict(plan) -> dict | None:
    if plan is None:
        return None
    jt = plan.joint_trajectory
    return {
        "joint_names": list(jt.joint_names),
        "times_s": jt.times_s.tolist(),
        "positions": jt.positions.tolist(),
        "velocities": jt.velocities.tolist(),
        "accelerations": jt.accelerations.tolist(),
    }


def _link_poses(robot, plan) -> list | None:
    if robot is None or plan is None:
        return None
    jt = plan.joint_trajectory
    idx = np.unique(np.linspace(0, len(jt.times_s) - 1, LINK_POSE_SAMPLES).astype(int))
    out = []
    for i in idx:
        poses = robot.link_poses(jt.positions[i])
        out.append((float(jt.times_s[i]), {k: (list(map(float, p)), list(map(float, q))) for k, (p, q) in poses.items()}))
    return out


def session_context(session) -> dict:
    """The `record_context` arguments for `session` (see `context_for`)."""
    return context_for(session.scene, session.robot, session.matcher.pack.sources())


def context_for(scene, robot, templates: dict[str, str] | None = None) -> dict:
    """The `record_context` arguments: the scene (placed by the robot config when it has
    no placement of its own, so the arm stands where it plans), its JSON, the templates
    and the URDF."""
    urdf = None
    if robot is not None:
        try:
            urdf = Path(robot.config.urdf_path).read_text(encoding="utf-8")
        except (AttributeError, OSError):
            urdf = None
    if robot is not None and scene.placement is None:
        scene = replace(scene, placement=robot.placement_for(scene))
    return {
        "scene": scene,
        "scene_json": native_dict(scene),
        "templates": dict(templates or {}),
        "robot_urdf": urdf,
        "robot_name": None if robot is None else robot.name,
    }


def link_poses_at(robot, positions) -> dict | None:
    """{link: (position, quaternion xyzw)} in the base frame at joint `positions`."""
    if robot is None:
        return None
    return {
        k: (list(map(float, p)), list(map(float, q)))
        for k, (p, q) in robot.link_poses(np.asarray(positions, dtype=float)).items()
    }


def attach_recorder(session, path, *, clock: Callable[[], int] = time.time_ns) -> SessionRecorder:
    """Start recording `session` to `path` (file or stream); returns the recorder."""
    recorder = open_recorder(session, path, clock=clock)
    attach_sinks(session, [recorder])
    return recorder


def open_recorder(session, path, *, clock: Callable[[], int] = time.time_ns) -> SessionRecorder:
    """A recorder for `session` (its metadata written), not yet attached."""
    robot = session.robot
    return SessionRecorder(
        path,
        clock=clock,
        metadata={
            "task": session.task,
            "robot": None if robot is None else robot.name,
            "template_version": session.matcher.pack.version,
            "scene": session.scene.name,
        },
    )


def attach_sinks(session, sinks: Sequence) -> None:
    """Tell every sink (`SessionRecorder`, `LiveServer`: see `RunSink` for the calls)
    about `session`: the context now, then each reply and each run sample.

    One observer computes a turn's motion once and hands it to each sink in order (put
    the live server first: it publishes without waiting for the log's fsync).
    Runs (`/run` in the chat): each progress sample of the motion
    (`session.execution.progress_observers`) goes, with the links' poses for `/tf`, to
    every sink that has `record_run_sample` (the live server, which shows it at the
    plan's pace); the finished run goes to every sink's `record_run` (the log writes the
    planned and measured series, the live server the summary and the report).
    """
    sinks = list(sinks)
    context = session_context(session)
    for sink in sinks:
        sink.record_context(**context)
    state = {"last": session.current.trajectory}

    def on_reply(reply) -> None:
        turn = dict(reply.turn)
        edit = turn.pop("template_edit", None)
        turn.pop("cursor", None)
        current = session.current
        changed = turn["decision"] in ("applied", "undo", "redo", "reset")
        before = state["last"]
        joints = _joint_dict(current.plan) if changed else None
        links = _link_poses(session.robot, current.plan) if changed else None
        for sink in sinks:
            sink.record_turn(
                turn,
                before=before if changed else None,
                after=current.trajectory,
                joint_trajectory=joints,
                link_poses=links,
            )
        state["last"] = current.trajectory
        if edit is not None:
            for sink in sinks:
                sink.record_template_edit(edit)
        if getattr(reply, "run", None) is not None and current.plan is not None:
            from extract_chat.recording.runs import record_run

            for sink in sinks:
                record_run(sink, reply.run, current.plan, run=len(session.runs), after_turn=turn["index"])

    live_sinks = [s for s in sinks if hasattr(s, "record_run_sample")]

    def on_run_sample(joint_names, positions, velocities=None, time_s=None) -> None:
        links = link_poses_at(session.robot, positions)
        for sink in live_sinks:
            sink.record_run_sample(joint_names, positions, velocities=velocities, links=links,
                                   time_s=time_s)

    session.observers.append(on_reply)
    execution = getattr(session, "execution", None)
    if live_sinks and execution is not None and hasattr(execution, "progress_observers"):

        def on_progress(progress) -> None:  # in the thread that runs the motion
            plan = session.current.plan
            if plan is not None:
                on_run_sample(list(plan.joint_trajectory.joint_names), progress.measured_q,
                              time_s=progress.time_s)

        execution.progress_observers.append(on_progress)


class RunSink(Protocol):
    """What `attach_sinks` and `runs.record_run` call; `SessionRecorder` and `LiveServer`
    both are one. `LiveServer` also has `record_run_sample(joint_names, positions, *,
    velocities=None, links=None, time_s=None)` for the arm's states while a run goes."""

    def record_context(self, *, scene, scene_json, templates, robot_urdf, robot_name) -> None: ...

    def record_turn(self, turn, *, before, after, joint_trajectory=None, link_poses=None) -> None: ...

    def record_template_edit(self, edit) -> None: ...

    def record_run(self, run, *, planned, measured) -> None: ...

    def close(self) -> None: ...
