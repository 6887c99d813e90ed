"""`/run xarm` in the app: the confirmation dialog decides, the SDK is a test double.

No xArm is reachable here: `extract_chat.execution.xarm.make_api` is replaced by the
recording double in tests/xarm_double.py (the `XArmAPI` boundary), and a
socket guard fails any network connection.
"""

from __future__ import annotations

import socket
from pathlib import Path

import numpy as np
import pytest
from xarm_double import MOVING, FakeClock, FakeXArmAPI

from extract_chat.tui.screens.confirm_run import ConfirmRun

ADDRESS = "192.0.2.20"


@pytest.fixture
def arms(monkeypatch):
    def refuse(self, address, *args):
        raise AssertionError(f"a test tried to connect to {address}")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    made: list[FakeXArmAPI] = []

    def make_api(address):
        from extract_chat.formats.scene_files import load_scene
        from extract_chat.kinematics.plan import plan_trajectory
        from extract_chat.kinematics.robot import load_robot

        scene = load_scene(Path(__file__).resolve().parents[2] / "scenes" / "demo.json")
        start = plan_trajectory(load_robot("xarm6"), scene).joint_trajectory.positions[0]
        made.append(FakeXArmAPI(FakeClock(), np.degrees(start)))
        return made[-1]

    monkeypatch.setattr("extract_chat.execution.xarm.make_api", make_api)
    return made


async def _run_and_answer(h, key: str):
    before = len(h.turns())
    h.app.query_one("#prompt").value = "/run xarm"
    await h.pilot.press("enter")
    for _ in range(1000):
        if isinstance(h.app.screen, ConfirmRun):
            break
        await h.pilot.pause(0.01)
    dialog = h.app.screen
    assert isinstance(dialog, ConfirmRun)
    assert ADDRESS in dialog.question and "rad/s" in dialog.question
    await h.pilot.press(key)
    await h.settle()
    [done] = h.turns()[before:]
    return done.reply


async def test_no_in_the_dialog_moves_nothing(harness, arms):
    async with harness(robot="xarm6", robot_ip=ADDRESS) as h:
        reply = await _run_and_answer(h, "n")
        assert reply.kind == "refused" and "declined" in reply.text
        [api] = arms
        assert not MOVING & set(api.names())


async def test_yes_in_the_dialog_streams_to_the_arm(harness, arms):
    async with harness(robot="xarm6", robot_ip=ADDRESS) as h:
        reply = await _run_and_answer(h, "y")
        assert reply.kind == "info" and reply.run.backend == "xarm" and reply.run.outcome == "completed"
        [api] = arms
        assert api.names().count("set_servo_angle_j") == len(h.session.current.plan.joint_trajectory)


async def test_stop_typed_after_the_dialog_stops_the_arm(harness, arms):
    """After the confirmation dialog the arm streams; "stop" typed key by key (the focus
    is wherever the dialog left it) must stop it as Escape does."""
    from test_tui_run import hold_runs_at_a_third, wait_for

    async with harness(robot="xarm6", robot_ip=ADDRESS) as h:
        reached = hold_runs_at_a_third(h)
        before = len(h.turns())
        h.app.query_one("#prompt").value = "/run xarm"
        await h.pilot.press("enter")
        for _ in range(1000):
            if isinstance(h.app.screen, ConfirmRun):
                break
            await h.pilot.pause(0.01)
        await h.pilot.press("y")
        await wait_for(h, reached)
        await h.pilot.press(*"stop", "enter")
        await h.settle()
        [done] = h.turns()[before:]
        reply = done.reply
        assert reply.run.backend == "xarm" and reply.run.outcome == "stopped", reply.text
        [api] = arms
        assert api.names().count("set_servo_angle_j") < len(h.session.current.plan.joint_trajectory)
