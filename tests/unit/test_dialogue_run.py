"""`/run` in the dialogue engine (headless): the reply, the refusals, the recorded run.

The hashing encoder stands in for the model (no language is judged here); the robot,
the plans and the simulation are real.
"""

from __future__ import annotations

import json

import jsonschema
import pytest

from extract_chat.dialogue.factory import build_session
from extract_chat.language.encoder import CachedEncoder, HashingEncoder


@pytest.fixture
def session(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    return build_session(None, robot="xarm6", encoder=CachedEncoder(HashingEncoder(), persist=False))


def test_run_reports_in_one_line_and_keeps_the_report(session):
    reply = session.handle("/run")
    assert reply.kind == "info" and reply.turn["decision"] == "info"
    assert reply.text == reply.run.summary() and len(reply.text.splitlines()) <= 2
    assert session.runs == [reply.run] and reply.run.outcome == "completed"
    assert reply.to_json()["run"]["contacts"] == []
    assert session.cursor == 0  # a run changes no trajectory


def test_run_reuses_the_simulator_for_the_same_robot_and_scene(session):
    session.handle("/run")
    first = session.execution._backends["sim"][2]
    session.handle("/run sim")
    assert session.execution._backends["sim"][2] is first


@pytest.mark.parametrize(("line", "needle"), [
    ("/run banana", "unknown backend 'banana'"),
    ("/run xarm", "--robot-ip"),
    ("/run sim extra", "usage: /run"),
])
def test_bad_run_commands_are_errors_in_words(session, line, needle):
    reply = session.handle(line)
    assert reply.kind == "error" and needle in reply.text and reply.run is None


def test_no_robot_or_not_executable_is_refused_before_moving(session):
    session.handle("/robot none")
    assert "no robot" in session.handle("/run").text
    session.handle("/robot xarm6")
    from dataclasses import replace

    snap = session.current
    session.timeline.replace_current(replace(snap, plan=None, problem="waypoint 3: too low"))
    reply = session.handle("/run")
    assert reply.kind == "refused" and "not executable (waypoint 3: too low)" in reply.text
    assert session.runs == []


def test_a_recorded_run_follows_its_turn(session, tmp_path):
    from extract_chat.recording import schemas as sc
    from extract_chat.recording.bridge import attach_recorder
    from extract_chat.recording.reader import read_session

    path = tmp_path / "s.mcap"
    recorder = attach_recorder(session, path)
    session.handle("/help")
    ran = session.handle("/run")
    recorder.close()
    log = read_session(path)
    [run] = log.runs
    jsonschema.validate(run, sc.load_schema("run_report.json"))
    assert run["after_turn"] == ran.turn["index"] == 1 and run["summary"] == ran.text
    assert json.loads(json.dumps(run["lines"])) == ran.run.lines()


def test_headless_run_xarm_needs_a_typed_yes(session, monkeypatch):
    """The SDK is the recording double (tests/xarm_double.py); no network."""
    import io
    import socket

    import numpy as np
    from xarm_double import MOVING, FakeClock, FakeXArmAPI

    from extract_chat.commands.chat import typed_yes

    def refuse(self, address, *args):
        raise AssertionError(f"a test tried to connect to {address}")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    made = []

    def make_api(address):
        start = np.degrees(session.current.plan.joint_trajectory.positions[0])
        made.append(FakeXArmAPI(FakeClock(), start))
        return made[-1]

    monkeypatch.setattr("extract_chat.execution.xarm.make_api", make_api)
    session.execution.robot_ip = "192.0.2.30"
    out = io.StringIO()
    session.execution.confirm = typed_yes(io.StringIO("sure\n"), out, as_json=False)
    declined = session.handle("/run xarm")
    assert declined.kind == "refused" and "declined" in declined.text
    assert "192.0.2.30" in out.getvalue() and not MOVING & set(made[-1].names())
    session.execution.confirm = typed_yes(io.StringIO(""), out, as_json=False)  # end of input: no
    assert session.handle("/run xarm").kind == "refused"
    session.execution.confirm = typed_yes(io.StringIO("yes\n"), out, as_json=False)
    ran = session.handle("/run xarm")
    assert ran.kind == "info" and ran.run.backend == "xarm" and "set_servo_angle_j" in made[-1].names()
