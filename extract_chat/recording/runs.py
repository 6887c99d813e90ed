"""Record runs of a motion (`extract_chat.execution` reports) into a session recording.

A run is its own set of topics (`/run/joints/planned`, `/run/joints/measured`,
`/run/contacts`, `/runs`), so Foxglove plots planned against measured joints for each
run, and `replay` lists each run after the turn it followed. The chat records a run
into its session; `extract-chat run --record FILE` writes a file holding the scene
context and the run alone.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path

from extract_chat.recording.recorder import SessionRecorder


def run_record(report, *, run: int, after_turn: int | None, utterances: Sequence[str] = ()) -> dict:
    """The `/runs` message for `report` (an `execution.RunReport`)."""
    return {
        **report.to_json(),
        "run": int(run),
        "after_turn": after_turn,
        "summary": report.summary(),
        "lines": report.lines(),
        "utterances": list(utterances),
    }


def planned_joints(plan) -> dict:
    jt = plan.joint_trajectory
    return {"joint_names": list(jt.joint_names), "times_s": jt.times_s.tolist(),
            "positions": jt.positions.tolist(), "velocities": jt.velocities.tolist()}


def record_run(recorder: SessionRecorder, report, plan, *, run: int, after_turn: int | None,
               utterances: Sequence[str] = ()) -> None:
    """Write one run: planned and measured joints, contacts, then the report."""
    recorder.record_run(run_record(report, run=run, after_turn=after_turn, utterances=utterances),
                        planned=planned_joints(plan), measured=report.measured_json())


def record_cli_run(path: str | Path, scene, robot, plan, report, *, turns: Sequence[dict] = (),
                   clock: Callable[[], int] = time.time_ns) -> None:
    """A recording of one `extract-chat run`: the scene context, then the run."""
    from extract_chat.formats.scene_files import native_dict

    if scene.placement is None:
        scene = replace(scene, placement=robot.placement_for(scene))
    try:
        urdf = Path(robot.config.urdf_path).read_text(encoding="utf-8")
    except OSError:
        urdf = None
    with SessionRecorder(path, clock=clock, metadata={"robot": robot.name, "scene": scene.name,
                                                      "task": scene.task, "command": "run"}) as recorder:
        recorder.record_context(scene=scene, scene_json=native_dict(scene), templates={},
                                robot_urdf=urdf, robot_name=robot.name)
        record_run(recorder, report, plan, run=1, after_turn=None,
                   utterances=[t["utterance"] for t in turns if t.get("applied")])
