"""`extract-chat run`: corrections as `correct` applies them, then a MuJoCo run; exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import jsonschema
import pytest

from extract_chat.cli import main

ROOT = Path(__file__).resolve().parents[2]
DEMO = str(ROOT / "scenes" / "demo.json")
FEEDING = str(ROOT / "scenes" / "feeding.json")


def _run(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.mark.parametrize("scene", [DEMO, FEEDING])
def test_run_without_utterances_runs_the_scene_as_it_is(capsys, scene):
    code, out, err = _run(capsys, "run", scene, "--json")
    assert code == 0, err
    result = json.loads(out)
    assert result["turns"] == [] and result["run"]["outcome"] == "completed"
    assert result["run"]["contacts"] == [] and result["run"]["bug"] is None
    assert 0 < result["run"]["max_tracking_error_m"] <= 0.005
    assert result["run"]["ran_s"] == pytest.approx(result["duration_s"])


def test_run_text_report_has_the_summary_and_the_full_report(capsys):
    code, out, _ = _run(capsys, "run", DEMO)
    assert code == 0
    lines = out.splitlines()
    assert lines[0].startswith("ran ") and "in simulation: no contact, largest tracking error" in lines[0]
    assert any("not counted: the base link against the table" in line for line in lines)
    assert any(line.strip().startswith("final tool pose (world)") for line in lines)


def test_run_applies_corrections_like_correct(capsys, real_encoder):
    code, out, _ = _run(capsys, "run", DEMO, "go a bit lower", "--json")
    assert code == 0
    ran = json.loads(out)
    code, out, _ = _run(capsys, "correct", DEMO, "go a bit lower", "--json")
    corrected = json.loads(out)
    assert code == 0 and ran["turns"] == corrected["turns"]
    assert ran["duration_s"] == pytest.approx(corrected["duration_s"])
    assert ran["run"]["outcome"] == "completed" and ran["run"]["contacts"] == []


def test_a_path_pushed_into_the_table_is_refused_before_moving(capsys, real_encoder):
    code, out, _ = _run(capsys, "run", DEMO, "move 30 cm lower", "--json")
    assert code == 4
    result = json.loads(out)
    assert result["run"] is None and "below the table" in result["turns"][0]["rejected"]


def test_a_clarification_stops_before_running_with_exit_3(capsys, real_encoder):
    code, out, _ = _run(capsys, "run", DEMO, "go up", "shift it over a little")
    assert code == 3
    assert "nothing ran: a clarification is needed" in out


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--robot-ip", "10.0.0.1"], "--robot-ip is for --backend xarm"),
        (["--robot", "none"], "no robot to run"),
        (["--backend", "xarm"], "--robot-ip ADDRESS"),
        (["--record", "/nonexistent-folder/x.mcap"], "existing folder"),
        (["--rate", "0"], "--rate"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, args, needle):
    code, out, err = _run(capsys, "run", DEMO, *args)
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_a_recorded_run_replays_and_matches_its_schemas(capsys, tmp_path):
    from mcap.reader import make_reader

    from extract_chat.recording import schemas as sc
    from extract_chat.recording.reader import read_session

    path = tmp_path / "run.mcap"
    code, _, _ = _run(capsys, "run", DEMO, "--record", str(path))
    assert code == 0
    log = read_session(path)
    [run] = log.runs
    jsonschema.validate(run, sc.load_schema("run_report.json"))
    assert run["run"] == 1 and run["outcome"] == "completed" and run["backend"] == "sim"
    counts: dict[str, int] = {}
    with open(path, "rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic in (sc.RUN_PLANNED_TOPIC, sc.RUN_MEASURED_TOPIC):
                jsonschema.validate(json.loads(message.data), sc.schema_for_topic(channel.topic))
    assert counts[sc.RUN_PLANNED_TOPIC] > 10 and counts[sc.RUN_MEASURED_TOPIC] > 10
    code, out, _ = _run(capsys, "replay", "--headless", str(path))
    assert code == 0 and out.startswith("run 1 (sim, completed): ran ")


def test_a_recorded_run_replays_with_the_corrections_it_ran(capsys, tmp_path):
    """`run SCENE "go up" "more" --record F` keeps the corrections only in the run record;
    replay printed the run alone, so the file did not say what had been run."""
    path = tmp_path / "run.mcap"
    code, _, err = _run(capsys, "run", DEMO, "go up", "more", "--record", str(path))
    assert code == 0, err
    code, out, _ = _run(capsys, "replay", "--headless", str(path))
    assert code == 0
    assert out.splitlines()[1] == "    after: 'go up', 'more'", out


def test_a_touch_in_simulation_is_exit_5_said_loudly_and_recorded(capsys, tmp_path, monkeypatch):
    """The robot stage plans for the scene file; the simulator is given a hidden teapot on the path."""
    import extract_chat.execution.backend as backend_module
    from extract_chat.execution.sim import SimBackend
    from extract_chat.scene import SceneObject

    def with_teapot(name, robot, scene, **_):
        from extract_chat.kinematics.plan import plan_trajectory

        middle = plan_trajectory(robot, scene).tool_positions_world[20]
        teapot = SceneObject("teapot", middle + [0, 0, 0.06], radius_m=0.05)
        return SimBackend(robot, replace(scene, objects=(*scene.objects, teapot)))

    monkeypatch.setattr(backend_module, "open_backend", with_teapot)
    monkeypatch.setenv("EXTRACT_CHAT_SESSIONS", str(tmp_path))
    code, out, err = _run(capsys, "run", DEMO, "--json")
    assert code == 5
    result = json.loads(out)
    assert result["run"]["outcome"] == "touched" and "teapot" in result["run"]["bug"]
    assert "BUG:" in err and "teapot" in err
    [entry] = [json.loads(line) for line in (tmp_path / "sim_contacts.jsonl").read_text().splitlines()]
    assert entry["contacts"] and entry["robot"] == "xarm6"


def test_ctrl_c_during_the_run_stops_the_motion_then_exits_130(capsys):
    from extract_chat.commands.run import execute
    from extract_chat.execution.backend import INTERRUPTED
    from extract_chat.execution.sim import SimBackend
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.kinematics.plan import plan_trajectory
    from extract_chat.kinematics.robot import load_robot

    scene = load_scene(DEMO)
    robot = load_robot("xarm6")
    plan = plan_trajectory(robot, scene)
    pressed = []

    def ctrl_c_at_a_third(progress):
        if progress is not None and progress.fraction > 0.33 and not pressed:
            pressed.append(progress.time_s)
            raise KeyboardInterrupt

    report = execute(SimBackend(robot, scene), plan, confirm=lambda _r: False, on_progress=ctrl_c_at_a_third)
    assert report.outcome == INTERRUPTED and report.exit_code == 130
    assert report.ran_s < plan.duration_s / 2 and report.ran_s >= pressed[0]


def test_run_help_imports_no_heavy_module():
    code = ("import sys; from extract_chat.cli import main\n"
            "try:\n    main(['run', '--help'])\nexcept SystemExit:\n    pass\n"
            "heavy = [m for m in ('mujoco', 'pinocchio', 'torch', 'textual', 'xarm') if m in sys.modules]\n"
            "print('HEAVY:' + ','.join(heavy))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert "usage: extract-chat run" in out.stdout
    assert out.stdout.strip().splitlines()[-1] == "HEAVY:"


@pytest.mark.parametrize("headless", [True, False])
def test_chat_robot_ip_without_a_robot_is_one_line_and_exit_2(capsys, headless):
    args = ["chat", "--scene", DEMO, "--no-record", "--robot", "none", "--robot-ip", "10.0.0.1"]
    code, _, err = _run(capsys, *(args + ["--headless"] if headless else args))
    assert code == 2 and "--robot-ip is for /run xarm" in err and len(err.strip().splitlines()) == 1
