"""Connect a dialogue `Session` to a `SessionRecorder`: every reply becomes a turn.

The engine knows nothing of MCAP; it tells observers about each reply. This observer
writes the context once, then per turn the record, the trajectories before and after,
the joint trajectory and the robot's link poses over time (for Foxglove's 3D panel), and
after a `/run` turn the run (planned and measured joints, contacts, report).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from extract_chat.formats.scene_files import native_dict
from extract_chat.recording.recorder import SessionRecorder

LINK_POSE_SAMPLES = 20


def default_session_path(sessions_dir: Path) -> Path:
    stamp = time.strftime("%Y-%m-%dT%H-%M-%S")
    path = sessions_dir / f"{stamp}.mcap"
    n = 1
    while path.exists():
        n += 1
        path = sessions_dir / f"{stamp}-{n}.mcap"
    return path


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


def attach_recorder(session, path, *, clock: Callable[[], int] = time.time_ns) -> SessionRecorder:
    """Start recording `session` to `path` (file or stream); returns the recorder."""
    robot = session.robot
    recorder = SessionRecorder(
        path,
        clock=clock,
        metadata={
            "task": session.task,
            "robot": None if robot is None else robot.name,
            "template_version": session.matcher.pack.version,
            "scene": session.scene.name,
        },
    )
    urdf = None
    if robot is not None:
        try:
            urdf = Path(robot.config.urdf_path).read_text(encoding="utf-8")
        except (AttributeError, OSError):
            urdf = None
    scene = session.scene
    if robot is not None and scene.placement is None:
        # the robot config places the scene; record it so the arm stands where it plans
        scene = replace(scene, placement=robot.placement_for(scene))
    recorder.record_context(
        scene=scene,
        scene_json=native_dict(scene),
        templates=session.matcher.pack.sources(),
        robot_urdf=urdf,
        robot_name=None if robot is None else robot.name,
    )
    state = {"last": session.current.trajectory}

    def on_reply(reply) -> None:
        turn = dict(reply.turn)
        edit = turn.pop("template_edit", None)
        turn.pop("cursor", None)
        current = session.current
        changed = turn["decision"] in ("applied", "undo", "redo", "reset")
        before = state["last"]
        recorder.record_turn(
            turn,
            before=before if changed else None,
            after=current.trajectory,
            joint_trajectory=_joint_dict(current.plan) if changed else None,
            link_poses=_link_poses(session.robot, current.plan) if changed else None,
        )
        state["last"] = current.trajectory
        if edit is not None:
            recorder.record_template_edit(edit)
        if getattr(reply, "run", None) is not None and current.plan is not None:
            from extract_chat.recording.runs import record_run

            record_run(recorder, reply.run, current.plan, run=len(session.runs), after_turn=turn["index"])

    session.observers.append(on_reply)
    return recorder
