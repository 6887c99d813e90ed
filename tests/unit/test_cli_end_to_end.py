"""The commands scripts call, run in-process with the real model (one model load)."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pytest

from extract_chat.cli import main

ROOT = Path(__file__).resolve().parents[2]
DEMO = str(ROOT / "scenes" / "demo.json")


def _sample(tmp_path, text="go to the left"):
    t = np.linspace(-0.3, 0.3, 40)
    traj = np.column_stack([t, 0.2 * np.sin(3 * t), 0.1 * t, np.full(40, 0.1)]).round(5).tolist()
    doc = {"trajectory": traj, "objects": [{"name": "Water Jug", "x": 0.05, "y": 0.1, "z": 0.0}],
           "instruction": text, "constraints": ""}
    path = tmp_path / "sample.json"
    path.write_text(json.dumps(doc))
    return path


def _run(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_match_json_lines_have_the_documented_fields(capsys, real_encoder):
    code, out, _ = _run(capsys, "match", "--json", "stay further away from the cup", "go a bit lower")
    assert code == 0
    first, second = (json.loads(line) for line in out.splitlines())
    assert set(first) >= {"utterance", "features", "confidence", "phrase", "candidates",
                          "needs_clarification", "question", "out_of_scope"}
    assert first["features"][0]["id"] == "obj_distance_increase:cup"
    assert first["features"][0]["object"] == "cup"
    assert second["features"][0] == {**second["features"][0], "id": "z_cart_decrease", "object": None, "intensity": 0.7}
    assert len(first["candidates"]) >= 5 and len({c["id"] for c in first["candidates"]}) == len(first["candidates"])


def test_match_reads_stdin(capsys, monkeypatch, real_encoder):
    monkeypatch.setattr("sys.stdin", io.StringIO("go up\n\nmove left\n"))
    code, out, _ = _run(capsys, "match", "--json", "-")
    assert code == 0 and [json.loads(x)["features"][0]["id"] for x in out.splitlines()] == ["z_cart_increase", "y_cart_decrease"]


def test_correct_latte_sample_uses_its_instruction_and_writes_its_format(capsys, tmp_path, real_encoder):
    path = _sample(tmp_path)
    out_path = tmp_path / "out.json"
    code, out, _ = _run(capsys, "correct", str(path), "--json", "-o", str(out_path))
    assert code == 0
    result = json.loads(out)
    assert result["turns"][0]["features"][0]["id"] == "y_cart_decrease"
    written = json.loads(out_path.read_text())
    assert set(written) == {"trajectory", "objects", "instruction", "constraints"}
    before = json.loads(path.read_text())["trajectory"]
    assert written["trajectory"][-1][0] == pytest.approx(before[-1][0] - 0.07)  # left is -x in LaTTe
    assert len(written["trajectory"][0]) == 4 and "joint_trajectory" not in result  # LaTTe: no robot


def test_correct_chains_and_stops_at_a_question_with_exit_3(capsys, tmp_path, real_encoder):
    out_path = tmp_path / "out.json"
    code, out, err = _run(capsys, "correct", DEMO, "go up", "shift it over a little", "--json", "--robot", "none",
                          "-o", str(out_path))
    assert code == 3
    result = json.loads(out)
    assert result["stopped_at"] == 1 and result["turns"][0]["applied"] and not result["turns"][1]["applied"]
    assert result["turns"][1]["question"]
    assert not out_path.exists() and "not writing" in err


def test_correct_with_the_xarm6_adds_the_joint_trajectory(capsys, tmp_path, real_encoder):
    csv_path = tmp_path / "joints.csv"
    code, out, _ = _run(capsys, "correct", DEMO, "go a bit lower", "--json", "--rate", "50", "--joint-csv", str(csv_path))
    assert code == 0
    result = json.loads(out)
    jt = result["joint_trajectory"]
    assert jt["joint_names"] == [f"joint{i}" for i in range(1, 7)]
    assert set(jt["points"][0]) == {"positions", "velocities", "accelerations", "time_from_start"}
    assert result["duration_s"] == pytest.approx(jt["points"][-1]["time_from_start"])
    assert jt["points"][1]["time_from_start"] == pytest.approx(0.02)
    assert csv_path.read_text().splitlines()[0] == "time," + ",".join(jt["joint_names"])


def test_correct_refused_by_the_robot_is_exit_4_and_keeps_the_trajectory(capsys, tmp_path, real_encoder):
    out_path = tmp_path / "out.json"
    code, out, _ = _run(capsys, "correct", DEMO, "move 30 cm lower", "--json", "-o", str(out_path))
    assert code == 4
    result = json.loads(out)
    assert "waypoint" in result["turns"][0]["rejected"]
    initial = json.loads(Path(DEMO).read_text())["trajectory"]["positions"]
    assert np.allclose(result["trajectory"], initial) and not out_path.exists()


def test_chat_headless_json_end_to_end(capsys, monkeypatch, tmp_path, real_encoder):
    import shutil

    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    # "mind the cup" asks (opposites), "1" answers and offers to learn, "no" declines
    lines = "stay further away from the cup\nmind the cup\n1\nno\n/undo\nbring me a coffee\n/quit\n"
    monkeypatch.setattr("sys.stdin", io.StringIO(lines))
    session = tmp_path / "s.mcap"
    code, out, _ = _run(capsys, "chat", "--headless", "--json", "--robot", "none", "--session", str(session),
                        "--templates", str(tmp_path / "templates"))
    assert code == 0
    replies = [json.loads(line) for line in out.splitlines()]
    assert [r["kind"] for r in replies] == ["info", "applied", "question", "applied", "info", "applied", "refused", "info"]
    assert replies[1]["features"][0]["id"] == "obj_distance_increase:cup"
    from extract_chat.recording.reader import read_session

    log = read_session(session)
    assert not log.truncated and len(log.turns) == 7


def test_unknown_opposite_id_in_templates_is_exit_2(capsys, tmp_path):
    import shutil

    shutil.copytree(ROOT / "templates", tmp_path / "t")
    path = tmp_path / "t" / "manipulation.toml"
    path.write_text(path.read_text().replace('opposite = "z_cart_increase"', 'opposite = "z_cart_up"'))
    code, _, err = _run(capsys, "match", "--templates", str(tmp_path / "t"), "go up")
    assert code == 2 and "z_cart_up" in err and "manipulation.toml" in err


@pytest.mark.parametrize("command", ["correct", "run"])
def test_utterances_may_follow_an_option(command):
    """`correct SCENE --robot ur5 "go up"`: the utterance after an option is still an utterance."""
    from extract_chat.cli import build_parser

    args = build_parser().parse_args([command, "scenes/demo.json", "--robot", "ur5", "go up", "--json", "then left"])
    assert args.scene == "scenes/demo.json"
    assert args.utterances == ["go up", "then left"] and args.robot == "ur5" and args.json


def test_an_unknown_option_is_still_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["correct", "scenes/demo.json", "--bogus", "go up"])
    assert exit_info.value.code == 2
    assert "extract-chat correct: error: unknown option --bogus" in capsys.readouterr().err


@pytest.mark.parametrize("command", ["correct", "run"])
def test_a_missing_scene_names_only_the_scene_as_required(capsys, command):
    """The utterances are optional (the scene's own instruction, or none for `run`)."""
    with pytest.raises(SystemExit) as exit_info:
        main([command])
    err = capsys.readouterr().err
    assert exit_info.value.code == 2 and "required: SCENE_FILE (see --help)" in err and "UTTERANCE" not in err


def test_correct_says_when_the_robot_capped_the_speed(capsys, real_encoder):
    """'faster x2.00' alone would claim a speed the xArm6's limits do not reach (x1.26)."""
    code = main(["correct", "scenes/demo.json", "twice as fast"])
    out = capsys.readouterr().out
    assert code == 0
    assert "\n  ! speed scale capped to 1.26 (the robot's hard limits)" in out


@pytest.mark.parametrize("flag", ["-o", "--joint-csv", "--joint-json"])
def test_an_output_in_a_missing_folder_is_refused_before_any_work(capsys, tmp_path, flag):
    target = tmp_path / "nowhere" / "out.file"
    assert main(["correct", "scenes/demo.json", "go up", flag, str(target)]) == 2
    out = capsys.readouterr()
    assert out.out == ""  # refused before matching or planning
    assert out.err.strip() == f"extract-chat: error: {flag} {target}: give a file name in an existing folder"


def test_a_joint_file_that_cannot_be_written_is_one_line(capsys, tmp_path, real_encoder):
    """Its "folder" is a file: it passes the early check and fails when written."""
    a_file = tmp_path / "plain.txt"
    a_file.write_text("", encoding="utf-8")
    assert main(["correct", "scenes/demo.json", "go up", "--joint-csv", str(a_file / "j.csv")]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"extract-chat: error: cannot write {a_file / 'j.csv'} (") and len(err.splitlines()) == 1


def _repo_sessions() -> set[str]:
    return {str(p.relative_to(ROOT)) for p in (ROOT / "sessions").rglob("*")}


def test_chat_headless_from_another_folder_records_there_or_in_the_data_folder(capsys, monkeypatch, tmp_path,
                                                                               real_encoder):
    """It recorded into the checkout's sessions/, wherever it was run from; an existing
    recording in the folder's own sessions/ is kept as it was."""
    monkeypatch.delenv("EXTRACT_CHAT_SESSIONS", raising=False)
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    before = _repo_sessions()

    monkeypatch.setattr("sys.stdin", io.StringIO("go up\n/quit\n"))
    code, out, _ = _run(capsys, "chat", "--headless", "--json", "--robot", "none", "--scene", DEMO)
    assert code == 0
    [recorded] = (tmp_path / "data" / "extract-chat" / "sessions").glob("*.mcap")
    assert json.loads(out.splitlines()[0])["session"] == str(recorded)
    assert list(work.iterdir()) == []  # no sessions/ made in a plain folder

    (work / "sessions").mkdir()
    mine = work / "sessions" / "mine.mcap"
    mine.write_bytes(b"the user's own file")
    monkeypatch.setattr("sys.stdin", io.StringIO("go up\n/quit\n"))
    code, out, _ = _run(capsys, "chat", "--headless", "--robot", "none", "--scene", DEMO)
    assert code == 0
    [new] = set((work / "sessions").glob("*.mcap")) - {mine}
    assert f"Recording to {new}." in out.splitlines()[0]
    assert mine.read_bytes() == b"the user's own file"
    assert _repo_sessions() == before
