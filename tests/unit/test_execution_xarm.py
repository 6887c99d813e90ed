"""The real-xArm backend against a test double at the SDK class boundary.

No xArm is reachable from our machines, so `FakeXArmAPI` stands in for
`xarm.wrapper.XArmAPI`: same method names and parameters (a test checks them against the
installed SDK), recording every call with its arguments and the (fake) clock time, in
order, as the real SDK would receive them. Everything else is real: the plans
(Pinocchio, Ruckig), the checks, the report. A socket guard makes any network
connection attempt fail the test.
"""

from __future__ import annotations

import inspect
import json
import math
import socket
from pathlib import Path

import numpy as np
import pytest
from xarm_double import MOVING, FakeClock, FakeXArmAPI

from extract_chat.execution.backend import (
    COMPLETED,
    INTERRUPTED,
    REFUSED,
    STOPPED,
    StopSignal,
    run_to_report,
)
from extract_chat.execution.xarm import (
    DEVIATION_TOLERANCE_RAD,
    XArmBackend,
    rad_to_sdk_deg,
    sdk_deg_to_rad,
    sdk_mm_to_m,
)
from extract_chat.formats.scene_files import load_scene
from extract_chat.kinematics.plan import plan_trajectory
from extract_chat.kinematics.robot import load_robot

ROOT = Path(__file__).resolve().parents[2]
ADDRESS = "192.0.2.10"  # TEST-NET-1: never routed, and never contacted (see no_network)


@pytest.fixture(autouse=True)
def no_network(monkeypatch):
    def refuse(self, address, *args):
        raise AssertionError(f"a test tried to connect to {address}")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.setattr(socket.socket, "connect_ex", refuse)


@pytest.fixture(scope="module")
def demo():
    scene = load_scene(ROOT / "scenes" / "demo.json")
    robot = load_robot("xarm6")
    return scene, robot, plan_trajectory(robot, scene)


def backend_with(demo, *, offset_deg=0.0, **fake):
    scene, robot, plan = demo
    clock = FakeClock()
    start = np.degrees(plan.joint_trajectory.positions[0]) + np.r_[0.0, offset_deg, 0, 0, 0, 0]
    api = FakeXArmAPI(clock, start, **fake)
    made = []

    def factory(address):
        made.append(address)
        return api

    return XArmBackend(robot, scene, ADDRESS, api_factory=factory, clock=clock, sleep=clock.sleep), api, made


def yes(_request):
    return True


def test_units_at_the_boundary_are_degrees_and_millimetres():
    assert rad_to_sdk_deg([math.pi / 2, -math.pi, 0.0]) == pytest.approx([90.0, -180.0, 0.0])
    np.testing.assert_allclose(sdk_deg_to_rad([90.0, -180.0]), [math.pi / 2, -math.pi])
    np.testing.assert_allclose(sdk_mm_to_m([1000.0, 207.0]), [1.0, 0.207])
    q = np.array([0.1, -0.5, 1.2, 0.0, 2.0, -3.0])
    np.testing.assert_allclose(sdk_deg_to_rad(rad_to_sdk_deg(q)), q)


def test_the_double_has_the_real_sdks_method_signatures():
    from xarm.wrapper import XArmAPI

    for name in ("get_servo_angle", "motion_enable", "set_mode", "set_state", "set_servo_angle",
                 "set_servo_angle_j", "disconnect"):
        real = list(inspect.signature(getattr(XArmAPI, name)).parameters)
        fake = list(inspect.signature(getattr(FakeXArmAPI, name)).parameters)
        assert fake == real, name


def test_at_the_start_the_call_sequence_is_read_setup_stream_stop(demo):
    scene, robot, plan = demo
    backend, api, made = backend_with(demo)
    report = run_to_report(backend.execute(plan, confirm=yes))
    assert made == [ADDRESS] and report.outcome == COMPLETED and report.exit_code == 0
    n = len(plan.joint_trajectory)
    names = api.names()
    head = ["get_servo_angle", "motion_enable", "set_mode", "set_state", "set_mode", "set_state"]
    assert names[:6] == head
    assert [c[1] for c in api.calls[2:6]] == [(0,), (0,), (1,), (0,)]  # position mode, then servo mode
    assert names[6:6 + 2 * n] == ["get_servo_angle", "set_servo_angle_j"] * n
    assert names[6 + 2 * n:] == ["get_servo_angle", "set_state", "get_servo_angle", "disconnect"]
    assert api.calls[6 + 2 * n + 1][1] == (4,)  # the final stop
    servo = [c for c in api.calls if c[0] == "set_servo_angle_j"]
    np.testing.assert_allclose([c[1][0] for c in servo], np.degrees(plan.joint_trajectory.positions))
    assert all(c[2]["is_radian"] is False for c in servo)
    np.testing.assert_allclose(np.diff([c[3] for c in servo]), np.diff(plan.joint_trajectory.times_s), atol=1e-9)
    assert report.max_tracking_error_m < 1e-6 and report.ran_s == pytest.approx(plan.duration_s)


def test_away_from_the_start_an_approach_comes_first_and_is_confirmed(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, offset_deg=5.0)
    asked = []
    report = run_to_report(backend.execute(plan, confirm=lambda r: asked.append(r) or True))
    [request] = asked
    assert request.target == f"the xArm at {ADDRESS}" and ADDRESS in request.text()
    assert request.approach_s > 0 and request.duration_s == pytest.approx(request.approach_s + plan.duration_s)
    planned_speed = float(np.abs(plan.joint_trajectory.velocities).max())
    assert request.max_joint_speed_rad_s >= planned_speed
    assert "rad/s" in request.text() and f"{request.duration_s:.1f} s" in request.text()
    names = api.names()
    approach = names.index("set_servo_angle")
    assert names[:approach] == ["get_servo_angle", "motion_enable", "set_mode", "set_state"]
    assert names[approach + 1: approach + 4] == ["get_servo_angle", "set_mode", "set_state"]
    call = api.calls[approach]
    assert call[2]["angle"] == pytest.approx(np.degrees(plan.joint_trajectory.positions[0]).tolist())
    assert call[2]["is_radian"] is False and call[2]["wait"] is False and call[2]["speed"] > 0
    assert report.outcome == COMPLETED


def test_too_far_from_the_start_is_refused_before_asking_and_nothing_moves(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, offset_deg=40.0)
    asked = []
    report = run_to_report(backend.execute(plan, confirm=lambda r: asked.append(r) or True))
    assert report.outcome == REFUSED and report.exit_code == 4 and asked == []
    assert "40 deg" in report.stop_reason and not MOVING & set(api.names())
    np.testing.assert_allclose(np.degrees(report.final_q)[1], np.degrees(plan.joint_trajectory.positions[0][1]) + 40)


def test_a_declined_confirmation_sends_nothing_that_moves(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, offset_deg=5.0)
    report = run_to_report(backend.execute(plan, confirm=lambda r: False))
    assert report.outcome == REFUSED and report.exit_code == 4
    assert api.names() == ["get_servo_angle", "disconnect"]
    assert "declined" in report.summary()


def test_an_error_code_mid_stream_stops_within_one_sample_period(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, error_after=50)
    report = run_to_report(backend.execute(plan, confirm=yes))
    assert report.outcome == STOPPED and report.exit_code == 5 and "error code 31" in report.stop_reason
    names = api.names()
    assert names.count("set_servo_angle_j") == 50
    last_servo = max(i for i, n in enumerate(names) if n == "set_servo_angle_j")
    assert names[last_servo + 1] == "set_state" and api.calls[last_servo + 1][1] == (4,)
    period = float(np.diff(plan.joint_trajectory.times_s[:2])[0])
    assert api.calls[last_servo + 1][3] - api.calls[last_servo][3] <= period + 1e-9
    assert "last measured joints" in " ".join(report.lines())


def test_a_warning_code_stops_too(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo)
    api.warn_code = 11
    report = run_to_report(backend.execute(plan, confirm=yes))
    assert report.outcome == REFUSED and "warning code 11" in report.stop_reason
    assert not MOVING & set(api.names())


def test_leaving_the_plan_beyond_the_tolerance_stops_the_stream(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, stuck_after=40)
    report = run_to_report(backend.execute(plan, confirm=yes))
    assert report.outcome == STOPPED and "left the plan" in report.stop_reason
    assert api.names()[-3:] == ["set_state", "get_servo_angle", "disconnect"]
    servo = [c for c in api.calls if c[0] == "set_servo_angle_j"]
    gap = np.abs(np.radians(servo[-1][1][0]) - np.radians(servo[39][1][0])).max()
    assert gap <= DEVIATION_TOLERANCE_RAD + float(np.abs(plan.joint_trajectory.velocities).max()) * 0.02


def test_the_stop_key_stops_the_arm_at_once(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo)
    stop = StopSignal()

    def press_stop(progress):
        if progress.fraction > 0.5:
            stop.request("the Stop key")

    report = run_to_report(backend.execute(plan, stop=stop, confirm=yes), press_stop)
    assert report.outcome == STOPPED and report.stop_reason == "the Stop key"
    assert 0.5 * plan.duration_s < report.ran_s < 0.6 * plan.duration_s
    names = api.names()
    assert names[names.index("set_state", 6) - 1] == "get_servo_angle"  # no send after the request


def test_ctrl_c_stops_the_arm_then_exits_130(demo):
    from extract_chat.commands.run import execute

    scene, robot, plan = demo
    backend, api, _ = backend_with(demo)
    pressed = []

    def ctrl_c(progress):
        if progress is not None and progress.fraction > 0.3 and not pressed:
            pressed.append(True)
            raise KeyboardInterrupt

    report = execute(backend, plan, confirm=yes, on_progress=ctrl_c)
    assert report.outcome == INTERRUPTED and report.exit_code == 130
    assert api.names()[-3:] == ["set_state", "get_servo_angle", "disconnect"]
    assert report.summary().startswith("stopped after")


def test_only_xarms_are_driven(demo):
    from extract_chat.errors import UserInputError

    scene, _, _ = demo
    with pytest.raises(UserInputError, match="xarm6 or xarm7"):
        XArmBackend(load_robot("ur5"), scene, ADDRESS)


# --- the command line ----------------------------------------------------------------


@pytest.fixture
def fake_sdk(monkeypatch, demo):
    """`run --backend xarm` with the double in place of the SDK (a real clock: ~3 s)."""
    scene, robot, plan = demo
    made = []

    def make_api(address):
        made.append(address)
        return FakeXArmAPI(FakeClock(), np.degrees(plan.joint_trajectory.positions[0]))

    monkeypatch.setattr("extract_chat.execution.xarm.make_api", make_api)
    return made


def test_no_terminal_and_no_yes_is_exit_4_and_nothing_is_sent(capsys, fake_sdk):
    from extract_chat.cli import main

    code = main(["run", str(ROOT / "scenes" / "demo.json"), "--backend", "xarm", "--robot-ip", ADDRESS, "--json"])
    out = json.loads(capsys.readouterr().out)
    assert code == 4 and out["run"] is None and "--yes" in out["refused"]
    assert fake_sdk == []  # the SDK object was never even built


def test_yes_runs_on_the_double_and_the_run_is_recorded(capsys, fake_sdk, tmp_path):
    from extract_chat.cli import main
    from extract_chat.recording.reader import read_session

    path = tmp_path / "arm.mcap"
    code = main(["run", str(ROOT / "scenes" / "demo.json"), "--backend", "xarm", "--robot-ip", ADDRESS,
                 "--yes", "--json", "--record", str(path)])
    out = json.loads(capsys.readouterr().out)
    assert code == 0 and fake_sdk == [ADDRESS]
    assert out["run"]["backend"] == "xarm" and out["run"]["target"] == f"the xArm at {ADDRESS}"
    [run] = read_session(path).runs
    assert run["backend"] == "xarm" and run["outcome"] == "completed" and run["stop_reason"] is None


def test_a_stop_during_the_approach_never_sets_up_servo_mode(demo):
    scene, robot, plan = demo
    backend, api, _ = backend_with(demo, offset_deg=5.0)
    stop = StopSignal()
    original = api.set_servo_angle

    def approach_then_stop(*args, **kwargs):
        code = original(*args, **kwargs)
        stop.request("the Stop key")
        return code

    api.set_servo_angle = approach_then_stop
    report = run_to_report(backend.execute(plan, stop=stop, confirm=yes))
    assert report.outcome == STOPPED and report.stop_reason == "the Stop key"
    names = api.names()
    assert "set_servo_angle_j" not in names and (1,) not in [c[1] for c in api.calls if c[0] == "set_mode"]
    assert names[-3:] == ["set_state", "get_servo_angle", "disconnect"] and api.calls[-3][1] == (4,)


def test_the_sdk_never_writes_to_our_stdout():
    """Importing the SDK printed 'SDK_VERSION: 1.18.4' to stdout and its logger flooded
    stdout with '[SDK][ERROR] xArm is not connected': `chat --headless --json` and
    `run --json` carry JSON Lines there. A fresh process: the import has not happened yet."""
    import subprocess
    import sys

    code = ("from extract_chat.execution.xarm import sdk_class\n"
            "sdk_class()\n"
            "from xarm.core.utils.log import logger\n"
            "logger.error('xArm is not connected')\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "", proc.stdout
    assert "xArm is not connected" not in proc.stderr  # quiet: our report says why, in one line
