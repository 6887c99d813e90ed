"""`chat --headless`: "stop" typed while `/run` moves the arm stops it, as in the app.

The loop read the next line only after the run's reply, so a typed "stop" waited until
the motion was over (Ctrl+C did stop it). The input is a real pipe, as a terminal or a
script gives it; the robot, the plans and the simulation are real, the hashing encoder
stands in for the model. No timed assertion: every run waits at a third of its motion
until it is asked to stop (the worker blocks there), so the typed line arrives while the
arm moves however loaded the machine is.
"""

from __future__ import annotations

import io
import os
import threading

import pytest

from extract_chat.commands.chat import TYPED_STOP, TypedLines, converse, typed_yes
from extract_chat.dialogue.factory import build_session
from extract_chat.language.encoder import CachedEncoder, HashingEncoder

HOLD_S = 30.0
"""At most this long a held run waits for the stop (only reached when the stop never comes)."""


@pytest.fixture
def session(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    return build_session(None, robot="xarm6", encoder=CachedEncoder(HashingEncoder(), persist=False))


def hold_at_a_third(session) -> threading.Event:
    """Every run waits at a third of the motion until it is asked to stop; the event is set there."""
    reached = threading.Event()

    def held(progress) -> None:
        if progress.fraction > 0.33 and not reached.is_set():
            signal = session.execution._active
            reached.set()
            stopped = threading.Event()
            for _ in range(int(HOLD_S / 0.01)):
                if signal.is_set() or stopped.wait(0.01):
                    break

    session.execution.progress_observers.append(held)
    return reached


class Chat:
    """The headless conversation over a real pipe, its loop on a thread of its own."""

    def __init__(self, session) -> None:
        read_fd, write_fd = os.pipe()
        self.typing = os.fdopen(write_fd, "w", buffering=1)
        self.out = io.StringIO()
        lines = TypedLines(os.fdopen(read_fd), session.execution)
        session.execution.confirm = typed_yes(lines, self.out, as_json=False)
        self.loop = threading.Thread(target=converse, args=(session, lines, self.out), kwargs={"as_json": False})
        self.loop.start()

    def type(self, line: str) -> None:
        self.typing.write(line + "\n")

    def wait_for_output(self, text: str) -> None:
        """Until `text` has been printed (at most `HOLD_S`)."""
        shown = threading.Event()
        for _ in range(int(HOLD_S / 0.01)):
            if text in self.out.getvalue():
                return
            shown.wait(0.01)
        raise AssertionError(f"{text!r} was never printed: {self.out.getvalue()!r}")

    def close(self) -> list[str]:
        self.typing.close()  # the end of input ends the loop
        self.loop.join(2 * HOLD_S)
        assert not self.loop.is_alive()
        return self.out.getvalue().splitlines()


@pytest.mark.parametrize("typed", ["stop", "STOP!", "no no stop", "halt"])
def test_a_typed_stop_stops_the_run_and_other_lines_wait_their_turn(session, typed):
    reached = hold_at_a_third(session)
    chat = Chat(session)
    chat.type("/run")
    assert reached.wait(HOLD_S)
    chat.type("/help")  # typed while the arm moves: answered after the run, not lost
    chat.type(typed)
    replies = chat.close()
    [run] = session.runs
    assert run.outcome == "stopped" and run.stop_reason == TYPED_STOP
    assert run.ran_s < run.planned_duration_s / 2
    assert replies[0].startswith("! stopped after") and TYPED_STOP in replies[0]  # "!": an error reply
    assert replies[1].startswith("Type a correction")  # /help's reply, after the run's
    assert [t["utterance"] for t in session.turns] == ["/run", "/help"]  # the stop was no turn of its own


def test_a_stop_typed_outside_a_run_is_a_line_like_any_other(session):
    chat = Chat(session)
    chat.type("stop")
    replies = chat.close()
    assert len(replies) == 1 and [t["utterance"] for t in session.turns] == ["stop"]


def test_stop_as_the_answer_to_the_arm_question_is_a_no(session, monkeypatch):
    """Before a real arm moves the next line answers the question: "stop" there declines,
    and nothing moves (the SDK is the recording double, tests/xarm_double.py; no network)."""
    import socket

    import numpy as np
    from xarm_double import MOVING, FakeClock, FakeXArmAPI

    def refuse(self, address, *args):
        raise AssertionError(f"a test tried to connect to {address}")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    made = []

    def make_api(address):
        made.append(FakeXArmAPI(FakeClock(), np.degrees(session.current.plan.joint_trajectory.positions[0])))
        return made[-1]

    monkeypatch.setattr("extract_chat.execution.xarm.make_api", make_api)
    session.execution.robot_ip = "192.0.2.31"
    chat = Chat(session)
    chat.type("/run xarm")
    chat.wait_for_output("192.0.2.31")  # the question is open
    chat.type("stop")
    replies = chat.close()
    assert any("192.0.2.31" in line for line in replies)
    [run] = session.runs
    assert run.outcome == "refused" and "declined" in replies[-1]
    assert not MOVING & set(made[-1].names())
