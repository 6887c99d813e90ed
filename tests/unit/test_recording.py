"""Session recordings: round trips, schema conformance, and files cut or killed mid-session."""

from __future__ import annotations

import io
import json
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.writer import Writer

from extract_chat.errors import UserInputError
from extract_chat.recording import SessionRecorder, read_session
from extract_chat.recording import foxglove as fg
from extract_chat.recording import schemas as sc
from extract_chat.scene import Placement, Scene, SceneObject, Trajectory

REPO = Path(__file__).resolve().parents[2]


class FakeClock:
    """Nanoseconds that advance by `step_ns` per call; `step_ns=0` is a stuck clock."""

    def __init__(self, start_ns: int = 1_700_000_000_000_000_000, step_ns: int = 1_000_000):
        self.now_ns = start_ns
        self.step_ns = step_ns

    def __call__(self) -> int:
        self.now_ns += self.step_ns
        return self.now_ns


def make_trajectory(n: int = 40, lift_m: float = 0.0) -> Trajectory:
    s = np.linspace(0.0, 1.0, n)
    positions = np.column_stack([0.6 * s, 0.1 * np.sin(np.pi * s), 0.2 + lift_m + 0.05 * s])
    return Trajectory(positions, speed=np.full(n, 0.5))


def make_scene() -> Scene:
    return Scene(
        objects=(
            SceneObject("Egyptian cat", [0.3, 0.1, 0.05], radius_m=0.04),
            SceneObject("box", [0.5, -0.1, 0.1], extents_m=(0.1, 0.2, 0.2)),
            SceneObject("table", [0.0, 0.0, 0.0]),
        ),
        trajectory=make_trajectory(),
        placement=Placement((0.2, -0.1, 0.05), (0.0, 0.0, 0.38268343, 0.92387953)),
        name="cat scene",
    )


def make_turn(index: int, trajectory: Trajectory, **overrides) -> dict:
    turn = {
        "index": index,
        "utterance": f"stay further away from the Egyptian cat ({index})",
        "kind": "correction",
        "decision": "applied",
        "reason": None,
        "reply": "Moved away from the Egyptian cat.",
        "features": [
            {
                "id": "away:Egyptian cat",
                "template": "away",
                "object": "Egyptian cat",
                "intensity": 1.0,
                "confidence": 0.83,
                "phrase": "stay away from {obj}",
            }
        ],
        "candidates": [
            {"id": "away:Egyptian cat", "score": 0.83, "phrase": "stay away from {obj}"},
            {"id": "closer:Egyptian cat", "score": 0.71, "phrase": None},
        ],
        "confidence": 0.83,
        "phrase": "stay away from {obj}",
        "question": None,
        "answer_to": None,
        "intensity": 1.0,
        "template_version": "v3",
        "effect": "moved 4 cm away",
        "executable": True,
        "duration_s": 2.5,
        "trajectory": sc.trajectory_to_dict(trajectory),
    }
    turn.update(overrides)
    return turn


def joint_trajectory(n: int = 30) -> dict:
    times_s = np.linspace(0.0, 2.5, n)
    positions = np.column_stack([np.sin(times_s + k) for k in range(6)])
    return {
        "joint_names": [f"joint{k + 1}" for k in range(6)],
        "times_s": times_s.tolist(),
        "positions": positions,
        "velocities": np.cos(positions),
    }


def link_poses(n: int = 10) -> list:
    return [
        (
            t,
            {
                "link1": ([0.0, 0.0, 0.1], [0.0, 0.0, 0.0, 1.0]),
                "link2": ([0.1, 0.0, 0.3 + t / 10], [0.0, 0.70710678, 0.0, 0.70710678]),
            },
        )
        for t in np.linspace(0.0, 2.5, n)
    ]


def make_run() -> dict:
    """A run report as `recording.runs.run_record` writes it, with one contact."""
    contact = {"link": "link3", "other": "'cat'", "start_s": 0.2, "end_s": 0.3, "max_depth_m": 0.002,
               "deepest_s": 0.25}
    return {"run": 1, "after_turn": 0, "backend": "sim", "target": "the simulation", "outcome": "touched",
            "exit_code": 5, "summary": "ran 1.0 s in simulation: 1 contact", "lines": ["outcome: touched"],
            "stop_reason": None, "planned_duration_s": 1.0, "ran_s": 1.0, "wall_s": 0.01,
            "max_tracking_error_m": 0.002, "max_orientation_error_rad": 0.001, "contacts": [contact],
            "bug": "the robot stage called this executable", "final_q": [0.0] * 6,
            "joint_names": [f"joint{i}" for i in range(1, 7)]}


def record_session(target, turns: int = 3, *, clock=None, motion: bool = True) -> list[Trajectory]:
    """Record a context, `turns` applied turns and one template edit; return the trajectories."""
    scene = make_scene()
    trajectories = [scene.trajectory]
    with SessionRecorder(
        target,
        clock=clock or FakeClock(),
        metadata={"task": "default", "robot": "xarm6", "template_version": "v3"},
    ) as rec:
        rec.record_context(
            scene=scene,
            scene_json={"name": "cat scene", "objects": []},
            templates={"default.toml": "[away]\nphrases = ['stay away from {obj}']\n"},
            robot_urdf="<robot name='xarm6'/>",
            robot_name="xarm6",
        )
        for i in range(turns):
            after = make_trajectory(lift_m=0.01 * (i + 1))
            rec.record_turn(
                make_turn(i, after),
                before=trajectories[-1],
                after=after,
                joint_trajectory=joint_trajectory() if motion else None,
                link_poses=link_poses() if motion else None,
            )
            trajectories.append(after)
        if motion:
            rec.record_run(make_run(), planned=joint_trajectory(), measured=joint_trajectory())
        rec.record_template_edit(
            {
                "action": "add",
                "feature": "away",
                "phrase": "keep clear of {obj}",
                "file": "default.toml",
                "template_version": "v4",
            }
        )
    return trajectories


def test_round_trip_through_bytesio_gives_the_same_turns_and_trajectories():
    buf = io.BytesIO()
    trajectories = record_session(buf, turns=3)
    assert not buf.closed, "the recorder must leave a caller's stream open"
    buf.seek(0)
    log = read_session(buf)
    assert not log.truncated
    assert [t["index"] for t in log.turns] == [0, 1, 2]
    assert log.turns[1] == json.loads(json.dumps(make_turn(1, trajectories[2])))
    for turn, expected in zip(log.turns, trajectories[1:], strict=True):
        np.testing.assert_allclose(
            sc.trajectory_from_dict(turn["trajectory"]).positions, expected.positions
        )
    assert log.template_edits == [
        {
            "action": "add",
            "feature": "away",
            "phrase": "keep clear of {obj}",
            "file": "default.toml",
            "template_version": "v4",
        }
    ]
    assert log.session["robot"] == "xarm6" and log.session["format_version"] == sc.FORMAT_VERSION
    assert log.scene_json == {"name": "cat scene", "objects": []}
    assert log.templates == {"default.toml": "[away]\nphrases = ['stay away from {obj}']\n"}
    assert log.robot_urdf == "<robot name='xarm6'/>"


def test_round_trip_through_a_file_reaches_the_same_final_trajectory(tmp_path):
    path = tmp_path / "session.mcap"
    trajectories = record_session(str(path), turns=4)
    log = read_session(path)
    assert not log.truncated and log.path == str(path)
    assert len(log.turns) == 4
    final = log.final_trajectory()
    np.testing.assert_allclose(final.positions, trajectories[-1].positions)
    np.testing.assert_allclose(final.speed, trajectories[-1].speed)


def _all_messages(data: bytes):
    reader = make_reader(io.BytesIO(data))
    return list(reader.iter_messages(log_time_order=False))


def test_every_message_validates_against_the_schema_its_channel_claims():
    buf = io.BytesIO()
    record_session(buf, turns=2)
    # a turn that changed nothing exercises the deletion of the "previous" line
    seen_topics = set()
    validators = {}
    for schema, channel, message in _all_messages(buf.getvalue()):
        spec = sc.CHANNEL_BY_TOPIC[channel.topic]
        assert schema.name == spec.schema_name and schema.encoding == "jsonschema"
        assert channel.message_encoding == "json"
        assert schema.data == sc.schema_bytes(spec.schema_file)
        if schema.id not in validators:
            validators[schema.id] = jsonschema.Draft202012Validator(json.loads(schema.data))
        validators[schema.id].validate(json.loads(message.data))
        seen_topics.add(channel.topic)
    assert seen_topics == {c.topic for c in sc.CHANNELS}


def test_unchanged_turn_deletes_the_previous_line_and_validates():
    buf = io.BytesIO()
    scene = make_scene()
    with SessionRecorder(buf, clock=FakeClock()) as rec:
        rec.record_context(
            scene=scene, scene_json={}, templates={}, robot_urdf=None, robot_name=None
        )
        turn = make_turn(
            0, scene.trajectory, decision="refused", reply="I can't do that.", executable=None
        )
        del turn["trajectory"]  # filled in from the current trajectory
        rec.record_turn(turn, before=None, after=None)
    updates = [
        json.loads(m.data)
        for _, c, m in _all_messages(buf.getvalue())
        if c.topic == sc.TRAJECTORY_LINES_TOPIC
    ]
    validator = jsonschema.Draft202012Validator(sc.schema_for_topic(sc.TRAJECTORY_LINES_TOPIC))
    for update in updates:
        validator.validate(update)
    assert updates[-1]["deletions"][0]["id"] == fg.PREVIOUS_ENTITY and updates[-1]["entities"] == []
    buf.seek(0)
    [recorded] = read_session(buf).turns
    np.testing.assert_allclose(recorded["trajectory"]["positions"], scene.trajectory.positions)
    jsonschema.validate(recorded, sc.load_schema("turn.json"))


def test_the_schemas_reject_what_they_should():
    """Guards the validation test: an entity without `arrows`, a bad decision fail."""
    entity = fg.entity("x", 0, frame_id="world")
    del entity["arrows"]
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(fg.scene_update([entity]), sc.load_schema("foxglove/SceneUpdate.json"))
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(
            make_turn(0, make_trajectory(), decision="maybe"), sc.load_schema("turn.json")
        )


def test_turn_required_keys_mirror_the_schema():
    assert set(sc.TURN_REQUIRED_KEYS) == set(sc.load_schema("turn.json")["required"])
    assert set(sc.TEMPLATE_EDIT_REQUIRED_KEYS) == set(
        sc.load_schema("template_edit.json")["required"]
    )


def test_a_turn_missing_keys_is_refused_before_anything_is_written():
    buf = io.BytesIO()
    with SessionRecorder(buf, clock=FakeClock()) as rec:
        rec.record_context(
            scene=make_scene(), scene_json={}, templates={}, robot_urdf=None, robot_name=None
        )
        size_before = len(buf.getvalue())
        turn = make_turn(0, make_trajectory())
        del turn["decision"]
        with pytest.raises(ValueError, match="decision"):
            rec.record_turn(turn, before=None, after=None)
        assert len(buf.getvalue()) == size_before


def test_before_and_after_lines_have_distinct_ids_and_colours():
    buf = io.BytesIO()
    record_session(buf, turns=1, motion=False)
    updates = [
        json.loads(m.data)
        for _, c, m in _all_messages(buf.getvalue())
        if c.topic == sc.TRAJECTORY_LINES_TOPIC
    ]
    entities = {e["id"]: e for u in updates for e in u["entities"]}
    assert set(entities) == {fg.INITIAL_ENTITY, fg.PREVIOUS_ENTITY, fg.CURRENT_ENTITY}
    colours = {tuple(e["lines"][0]["color"].values()) for e in entities.values()}
    assert colours == {fg.INITIAL_COLOR, fg.PREVIOUS_COLOR, fg.CURRENT_COLOR}


def test_log_times_strictly_increase_even_with_a_stuck_clock():
    buf = io.BytesIO()
    record_session(buf, turns=3, clock=FakeClock(step_ns=0))
    reader = make_reader(io.BytesIO(buf.getvalue()))
    turn_times = [
        m.log_time
        for _, c, m in reader.iter_messages(log_time_order=False)
        if c.topic == sc.TURNS_TOPIC
    ]
    assert turn_times == sorted(set(turn_times))
    # each turn comes after the previous turn's 2.5 s motion
    assert all(b - a >= 2_500_000_000 for a, b in zip(turn_times, turn_times[1:], strict=False))


def test_world_to_base_transform_is_the_inverse_of_the_placement():
    buf = io.BytesIO()
    record_session(buf, turns=1)
    scene = make_scene()
    tf = next(
        json.loads(m.data) for _, c, m in _all_messages(buf.getvalue()) if c.topic == sc.TF_TOPIC
    )
    [base] = [t for t in tf["transforms"] if t["child_frame_id"] == sc.ROBOT_BASE_FRAME]
    assert base["parent_frame_id"] == sc.WORLD_FRAME
    p = np.array(list(base["translation"].values()))
    q = np.array(list(base["rotation"].values()))
    # a point given in world, taken to base by the placement, and back by the tf, is unchanged
    point_world = np.array([0.3, -0.2, 0.7])
    pl_p, pl_q = np.array(scene.placement.position), np.array(scene.placement.quaternion)
    point_base = fg.rotate(pl_q, point_world) + pl_p
    np.testing.assert_allclose(fg.rotate(q, point_base) + p, point_world, atol=1e-9)


def test_rotation_quaternion_of_a_quarter_turn_about_up():
    q = fg.rotation_quaternion((0, 1, 0), (-1, 0, 0), (0, 0, 1))
    np.testing.assert_allclose(q, [0, 0, np.sqrt(0.5), np.sqrt(0.5)], atol=1e-12)
    np.testing.assert_allclose(fg.rotate(q, (1, 0, 0)), (0, 1, 0), atol=1e-12)


def _turn_end_offsets(turns: int) -> tuple[bytes, list[int]]:
    """A finished session's bytes and the file size after each turn was flushed."""
    buf = io.BytesIO()
    scene = make_scene()
    offsets = []
    rec = SessionRecorder(buf, clock=FakeClock())
    rec.record_context(scene=scene, scene_json={}, templates={}, robot_urdf=None, robot_name=None)
    offsets.append(buf.tell())
    for i in range(turns):
        after = make_trajectory(lift_m=0.01 * i)
        rec.record_turn(
            make_turn(i, after),
            before=scene.trajectory,
            after=after,
            joint_trajectory=joint_trajectory(),
            link_poses=link_poses(),
        )
        offsets.append(buf.tell())
    rec.close()
    return buf.getvalue(), offsets


@pytest.mark.parametrize("turns_kept", [0, 1, 2, 3])
@pytest.mark.parametrize("into_next_turn", [0, 1, 9, 200, "half"])
def test_a_file_cut_anywhere_reads_back_the_turns_before_the_cut(turns_kept, into_next_turn):
    data, offsets = _turn_end_offsets(turns=4)
    start, end = offsets[turns_kept], offsets[turns_kept + 1]
    cut = start + ((end - start) // 2 if into_next_turn == "half" else into_next_turn)
    assert cut < end
    log = read_session(io.BytesIO(data[:cut]))
    assert log.truncated
    assert [t["index"] for t in log.turns] == list(range(turns_kept))


@pytest.mark.parametrize("bytes_lost", [1, 8, 30, 500])
def test_a_file_cut_in_its_summary_keeps_every_turn(bytes_lost):
    data, offsets = _turn_end_offsets(turns=3)
    assert len(data) - bytes_lost > offsets[-1]
    log = read_session(io.BytesIO(data[:-bytes_lost]))
    assert log.truncated
    assert len(log.turns) == 3


def test_a_writer_killed_by_sigkill_keeps_every_flushed_turn(tmp_path):
    path = tmp_path / "killed.mcap"
    turns = 5
    script = textwrap.dedent(f"""
        import os, signal, sys
        sys.path.insert(0, {str(REPO / "tests" / "unit")!r})
        from test_recording import FakeClock, make_scene, make_trajectory, make_turn, joint_trajectory
        from extract_chat.recording import SessionRecorder
        scene = make_scene()
        rec = SessionRecorder({str(path)!r}, clock=FakeClock(), metadata={{"task": "default"}})
        rec.record_context(scene=scene, scene_json={{}}, templates={{}}, robot_urdf=None, robot_name=None)
        for i in range({turns}):
            after = make_trajectory(lift_m=0.01 * i)
            rec.record_turn(make_turn(i, after), before=scene.trajectory, after=after,
                            joint_trajectory=joint_trajectory())
        os.kill(os.getpid(), signal.SIGKILL)
    """)
    proc = subprocess.run(
        [sys.executable, "-c", script], cwd=REPO, capture_output=True, timeout=120
    )
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()
    log = read_session(path)
    assert log.truncated
    assert [t["index"] for t in log.turns] == list(range(turns))
    assert log.session["task"] == "default"


def test_a_file_that_is_not_mcap_is_a_user_error(tmp_path):
    path = tmp_path / "notes.mcap"
    path.write_text("these are not the bytes you are looking for\n")
    with pytest.raises(UserInputError, match="not an extract-chat session"):
        read_session(path)


def test_an_empty_file_is_a_user_error(tmp_path):
    path = tmp_path / "empty.mcap"
    path.write_bytes(b"")
    with pytest.raises(UserInputError, match="not an extract-chat session"):
        read_session(path)


def test_a_missing_file_is_a_user_error(tmp_path):
    with pytest.raises(UserInputError, match="no such session file"):
        read_session(tmp_path / "nope.mcap")


@pytest.mark.parametrize("finished", [True, False])
def test_an_mcap_that_is_not_a_session_is_a_user_error(tmp_path, finished):
    path = tmp_path / "other.mcap"
    with open(path, "wb") as f:
        writer = Writer(f)
        writer.start()
        schema_id = writer.register_schema(
            "foxglove.Log", "jsonschema", sc.schema_bytes("foxglove/Log.json")
        )
        channel_id = writer.register_channel("/rosout", "json", schema_id)
        writer.add_message(
            channel_id,
            log_time=1,
            publish_time=1,
            data=json.dumps(fg.log_message("hi", 1, name="node")).encode(),
        )
        writer.flush()
        if finished:
            writer.finish()
    with pytest.raises(UserInputError, match=r"no extract_chat\.Turn channel"):
        read_session(path)


def test_a_turns_topic_with_a_foreign_schema_is_not_a_session():
    buf = io.BytesIO()
    writer = Writer(buf)
    writer.start()
    schema_id = writer.register_schema("other.Turn", "jsonschema", b"{}")
    channel_id = writer.register_channel(sc.TURNS_TOPIC, "json", schema_id)
    writer.add_message(channel_id, log_time=1, publish_time=1, data=b"{}")
    writer.finish()
    buf.seek(0)
    with pytest.raises(UserInputError, match="not an extract-chat session"):
        read_session(buf)


def test_a_session_killed_before_its_first_turn_is_still_recognised():
    buf = io.BytesIO()
    rec = SessionRecorder(buf, clock=FakeClock(), metadata={"task": "feeding"})
    rec.record_context(
        scene=make_scene(), scene_json={"a": 1}, templates={}, robot_urdf=None, robot_name=None
    )
    log = read_session(io.BytesIO(buf.getvalue()))  # never closed
    assert log.truncated and log.turns == [] and log.scene_json == {"a": 1}
    assert log.session["task"] == "feeding"


def test_size_per_turn_with_a_40_waypoint_trajectory_stays_small():
    """Regression guard on the file size a turn costs (joints and links sampled)."""
    sizes = {}
    for turns in (10, 20):
        buf = io.BytesIO()
        record_session(buf, turns=turns)
        sizes[turns] = len(buf.getvalue())
    per_turn_bytes = (sizes[20] - sizes[10]) / 10
    assert per_turn_bytes < 24_000, per_turn_bytes


FIXTURE = REPO / "tests" / "data" / "session_short.mcap"
"""Two turns and a template edit, no motion; regenerate with `PYTHONPATH=. .venv/bin/python tests/unit/test_recording.py`."""


def write_fixture(path: Path = FIXTURE) -> None:
    with open(path, "wb") as f:
        record_session(f, turns=2, clock=FakeClock(start_ns=1_000_000_000), motion=False)


def test_the_committed_short_session_still_reads():
    """Recordings written by earlier versions of this code must stay readable."""
    log = read_session(FIXTURE)
    assert not log.truncated
    assert [t["index"] for t in log.turns] == [0, 1]
    assert log.session["format_version"] == "1"
    for turn in log.turns:
        jsonschema.validate(turn, sc.load_schema("turn.json"))
    np.testing.assert_allclose(
        log.final_trajectory().positions, make_trajectory(lift_m=0.02).positions
    )


if __name__ == "__main__":
    write_fixture()
    print(f"wrote {FIXTURE} ({FIXTURE.stat().st_size} bytes)")


def test_a_run_is_read_back_and_replay_lists_it_after_its_turn():
    from extract_chat.recording.replay import format_run, interleave_runs

    buf = io.BytesIO()
    record_session(buf, turns=2)
    buf.seek(0)
    log = read_session(buf)
    assert log.runs == [make_run()]
    order = [(kind, item.get("index", item.get("run"))) for kind, item in interleave_runs(log.turns, log.runs)]
    assert order == [("turn", 0), ("run", 1), ("turn", 1)]
    assert "link3 touched 'cat' at t = 0.20 s, 2.0 mm deep" in format_run(log.runs[0])
    contacts = [json.loads(m.data) for _s, c, m in _all_messages(buf.getvalue()) if c.topic == sc.RUN_CONTACTS_TOPIC]
    assert contacts == [{"run": 1, **make_run()["contacts"][0]}]


def test_a_run_missing_a_field_is_refused_before_anything_is_written():
    buf = io.BytesIO()
    with SessionRecorder(buf, clock=FakeClock()) as rec:
        before = buf.tell()
        bad = make_run()
        del bad["contacts"]
        with pytest.raises(ValueError, match="contacts"):
            rec.record_run(bad, planned=joint_trajectory(), measured=joint_trajectory())
        assert buf.tell() == before
