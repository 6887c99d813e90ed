"""Replay and rematch of sessions recorded in-process with the real model."""

from __future__ import annotations

import importlib.util
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat import cli
from extract_chat.recording import read_session
from extract_chat.recording.replay import matched_turns, rematch_log
from tests.conftest import record_demo_session

ROOT = Path(__file__).resolve().parents[2]
LINES = [
    "stay further away from the cup",
    "mind the cup",
    "1",
    "no",
    "go lower",
    "what is the weather like",
    "/undo",
]


class FakeClock:
    def __init__(self) -> None:
        self.now_ns = 1_700_000_000_000_000_000

    def __call__(self) -> int:
        self.now_ns += 1_000_000
        return self.now_ns


@pytest.fixture(scope="module")
def recorded(tmp_path_factory, real_encoder):
    """A session recorded to a file, and the live session it came from."""
    return record_demo_session(tmp_path_factory.mktemp("replay"), real_encoder, LINES, clock=FakeClock())


@pytest.fixture(autouse=True)
def _no_user_templates(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))


def test_replayed_turns_and_final_trajectory_equal_the_live_session(recorded):
    session, path, _ = recorded
    log = read_session(path)
    live = [
        {k: v for k, v in t.items() if k not in ("cursor", "template_edit")} for t in session.turns
    ]
    assert json.loads(json.dumps(log.turns)) == json.loads(json.dumps(live))
    np.testing.assert_array_equal(
        log.final_trajectory().positions, session.current.trajectory.positions
    )


def test_headless_json_prints_one_object_per_turn(recorded, capsys):
    _, path, _ = recorded
    assert cli.main(["replay", str(path), "--headless", "--json"]) == 0
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["utterance"] for r in rows] == LINES
    assert rows[1]["decision"] == "clarified" and rows[1]["candidates"]
    assert rows[0]["features"][0]["id"] == "obj_distance_increase:cup"


def test_without_a_viewer_replay_falls_back_to_text_with_a_note(recorded, capsys, monkeypatch):
    _, path, _ = recorded
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util,
        "find_spec",
        lambda name, *a: None if name == "extract_chat.tui.replay" else real(name, *a),
    )
    assert cli.main(["replay", str(path)]) == 0
    captured = capsys.readouterr()
    assert "no replay viewer" in captured.err
    assert "#1 correction: mind the cup" in captured.out


@pytest.mark.parametrize("fraction", [0.45, 0.7, 0.9, 0.999])
def test_a_cut_file_replays_its_complete_turns_with_a_note(recorded, tmp_path, capsys, fraction):
    _, path, _ = recorded
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(len(data) * fraction)])
    assert cli.main(["replay", str(cut), "--headless", "--json"]) == 0
    captured = capsys.readouterr()
    assert "was cut off" in captured.err
    rows = [json.loads(line) for line in captured.out.splitlines()]
    assert [r["utterance"] for r in rows] == LINES[: len(rows)]


def test_a_file_that_is_not_mcap_is_one_line_and_exit_2(tmp_path, capsys):
    bogus = tmp_path / "notes.mcap"
    bogus.write_text("these are my notes, not a recording\n")
    assert cli.main(["replay", str(bogus), "--headless"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "not an extract-chat session" in err


def test_picked_numbers_are_not_rematched_but_the_words_are(recorded):
    _, path, _ = recorded
    turns, skipped = matched_turns(read_session(path))
    assert [t["utterance"] for t in turns] == [
        "stay further away from the cup",
        "mind the cup",
        "go lower",
        "what is the weather like",
    ]
    assert skipped == 0


def test_rematch_with_the_same_templates_changes_nothing_and_exits_0(recorded, capsys):
    _, path, templates = recorded
    assert cli.main(["replay", str(path), "--rematch", "--templates", str(templates)]) == 0
    assert "all 4 recorded corrections decide as recorded" in capsys.readouterr().out


def test_rematch_after_a_template_edit_reports_the_flip_and_exits_1(
    recorded, tmp_path, capsys, real_encoder
):
    from extract_chat.features.templates import add_phrase, load_pack

    _, path, templates = recorded
    edited = tmp_path / "templates"
    shutil.copytree(templates, edited)
    add_phrase(load_pack("manipulation", edited), "obj_distance_increase", "mind the {obj}")
    assert cli.main(["replay", str(path), "--rematch", "--templates", str(edited)]) == 1
    out = capsys.readouterr().out
    assert "#1 'mind the cup': clarified (low_confidence" in out  # no direction words: asks (issue 14)
    assert "-> applied obj_distance_increase:cup" in out
    assert "1 of 4 recorded corrections decide differently" in out


def test_rematch_json_lines_say_old_and_new(recorded, tmp_path, real_encoder):
    from extract_chat.features.templates import add_phrase, load_pack
    from extract_chat.language.matcher import Matcher

    _, path, templates = recorded
    edited = tmp_path / "templates"
    shutil.copytree(templates, edited)
    pack = load_pack("manipulation", edited)
    add_phrase(pack, "obj_distance_increase", "mind the {obj}")
    report = rematch_log(
        read_session(path), Matcher(real_encoder, load_pack("manipulation", edited))
    )
    [changed] = report.changed
    row = changed.to_json()
    assert row["old"]["decision"] == "clarified" and row["new"]["features"] == [
        "obj_distance_increase:cup"
    ]


def test_rematch_asks_where_the_chat_asked_which_object(tmp_path, real_encoder, capsys):
    """'move closer' names no object: the chat asked which one, so a rematch with the same
    templates must ask too, not act on the embedding's pick (it picked 'move down')."""
    _, path, templates = record_demo_session(tmp_path, real_encoder, ["move closer", "1", "adjust it", "cancel"])
    log = read_session(path)
    assert [t["decision"] for t in log.turns if t["utterance"] in ("move closer", "adjust it")] == [
        "clarified", "clarified"]
    code = cli.main(["replay", str(path), "--rematch", "--templates", str(templates)])
    out = capsys.readouterr().out
    assert code == 0, out


def test_rematch_with_the_same_templates_keeps_the_refusals_it_made(tmp_path, real_encoder, capsys):
    """Seen in the QA pass: a session with 'stay closer to the cpu' (no cpu here: refused)
    rematched with unchanged templates reported it as changed, 'clarified (unsupported) ->
    out of scope', and exited 1: a refusal of an unsupported line was read back as a question."""
    # (the cpu became the teapot: "cpu" is one slip from the cup, which is now offered with "did you mean";
    # test_cover6 rematches that offer)
    lines = ["stay closer to the teapot", "pick up the apple", "go up"]
    _, path, templates = record_demo_session(tmp_path, real_encoder, lines)
    log = read_session(path)
    assert [t["decision"] for t in log.turns] == ["refused", "refused", "applied"]
    code = cli.main(["replay", str(path), "--rematch", "--templates", str(templates)])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "all 3 recorded corrections decide as recorded" in out, out
