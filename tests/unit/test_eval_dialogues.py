"""`extract-chat eval` on a dialogue dev set: the judge reads every turn's expectation."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from extract_chat.cli import main
from extract_chat.errors import UserInputError
from extract_chat.evaluation.dialogues import judge_turn, load_dialogues
from extract_chat.evaluation.loading import is_dialogue_file

ROOT = Path(__file__).resolve().parents[2]
SMALL = ROOT / "tests" / "data" / "dialogues_small.jsonl"
SHIPPED = ROOT / "extract_chat" / "data" / "dialogues.jsonl"


def _record(decision="applied", ids=(), **extra):
    feats = [{"id": i, "intensity": 1.0, "amount": None} for i in ids]
    return {"decision": decision, "features": feats, "kind": "correction", "reply": "", **extra}


def test_judge_counts_an_unexpected_feature_as_a_wrong_motion():
    verdict = judge_turn({"say": "go up", "expect": "applied", "features": ["z_cart_increase"]},
                         _record(ids=["z_cart_decrease"]))
    assert not verdict["right"] and verdict["wrong_motion"]


def test_judge_counts_moving_instead_of_asking_as_a_wrong_motion():
    verdict = judge_turn({"say": "adjust it", "expect": "clarified"}, _record(ids=["y_cart_increase"]))
    assert verdict["wrong_motion"] and not verdict["right"]


def test_judge_asked_instead_of_acting_is_wrong_but_moves_nothing():
    verdict = judge_turn({"say": "go up", "expect": "applied", "features": ["z_cart_increase"]},
                         _record("clarified"))
    assert verdict["asked_instead"] and not verdict["wrong_motion"] and not verdict["right"]


def test_judge_checks_intensity_cursor_and_resolution():
    expected = {"say": "a bit more", "expect": "applied", "features": ["z_cart_increase"], "intensity": 0.7,
                "cursor": 2, "kind": "followup", "resolved_from": 0}
    good = _record(ids=["z_cart_increase"], cursor=2, kind="followup", resolved_from=0)
    good["features"][0]["intensity"] = 0.7
    assert judge_turn(expected, good)["right"]
    assert not judge_turn(expected, dict(good, cursor=1))["right"]
    assert not judge_turn(expected, dict(good, resolved_from=None))["right"]


def test_shipped_set_is_valid_and_split_before_use():
    scripts = load_dialogues(SHIPPED)
    assert len(scripts) >= 80
    assert {s.split for s in scripts} == {"tune", "report"}
    assert is_dialogue_file(SHIPPED) and not is_dialogue_file(ROOT / "extract_chat" / "data" / "devset.jsonl")


def test_bad_dialogue_file_is_one_line_error(tmp_path):
    bad = tmp_path / "d.jsonl"
    bad.write_text(json.dumps({"id": "x", "split": "tune", "scene": "scenes/demo.json",
                               "turns": [{"say": "go up", "expect": "moved"}]}) + "\n")
    with pytest.raises(UserInputError, match="d.jsonl:1 turn 0: expect"):
        load_dialogues(bad)
    assert main(["eval", str(bad)]) == 2


def test_eval_scores_a_dialogue_file_with_the_real_model(capsys):
    assert main(["eval", str(SMALL), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["scripts"] == 3 and out["scripts_right"] == 1
    assert out["wrong_motions"] == 2  # the planted wrong expectation, and moving where it should ask
    assert out["followups"] == 1 and out["followups_right"] == 1
    assert main(["eval", str(SMALL), "--json", "--split", "tune"]) == 0
    assert json.loads(capsys.readouterr().out)["scripts"] == 1
