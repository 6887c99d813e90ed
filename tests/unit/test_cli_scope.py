"""`match` and `correct` on lines the features cannot express (issue 14): exit 3, nothing
applied, the result says what is unsupported and what could be done instead."""

from __future__ import annotations

import json
from pathlib import Path

from extract_chat.cli import main

ROOT = Path(__file__).resolve().parents[2]
DEMO = str(ROOT / "scenes" / "demo.json")


def _run(capsys, *args):
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_match_refuses_an_unsupported_request_with_exit_3(capsys, real_encoder):
    code, out, _ = _run(capsys, "match", "--json", "pause at the cup")
    assert code == 3
    r = json.loads(out)
    assert r["reason"] == "unsupported" and r["features"] == [] and r["needs_clarification"]
    assert r["unsupported"] and r["unsupported"][0].startswith("pause")
    assert r["offer"] == []


def test_match_offers_the_doable_part_of_a_half_doable_line(capsys, real_encoder):
    code, out, _ = _run(capsys, "match", "--json", "keep away from the bowl while tilting the tool")
    assert code == 3
    r = json.loads(out)
    assert r["features"] == [] and [f["id"] for f in r["offer"]] == ["obj_distance_increase:bowl"]
    assert "but I can keep further away from the bowl: do that?" in r["question"]


def test_correct_applies_nothing_of_a_half_doable_line(capsys, tmp_path, real_encoder):
    out_path = tmp_path / "out.json"
    code, out, err = _run(capsys, "correct", DEMO, "go lower but pause at the bowl", "--json", "--robot", "none",
                          "-o", str(out_path))
    assert code == 3
    result = json.loads(out)
    assert result["stopped_at"] == 0 and not result["turns"][0]["applied"]
    assert result["turns"][0]["reason"] == "unsupported"
    assert not out_path.exists()


def test_an_object_not_in_the_scene_lists_the_known_ones(capsys, real_encoder):
    code, out, _ = _run(capsys, "match", "stay away from the vase")
    assert code == 3
    assert "no vase in this scene" in out and "the cup, the bowl, the water jug and the apple" in out
