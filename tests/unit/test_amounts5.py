"""Round 5 of issue 15: the judge reads a local speed factor where it acts, and the
replies say what the executed path does.

Real model, real scenes, the xArm6 robot stage (Pinocchio + Ruckig). Wordings of our own,
not the amounts data files' lines."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from extract_chat.evaluation import amounts as judge

ROOT = Path(__file__).resolve().parents[2]


def _case_file(tmp_path, *rows) -> Path:
    path = tmp_path / "amounts.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    return path


# --- the judge: a local speed amount without an object is read near the expected object ---

def test_a_speed_amount_without_an_object_takes_the_one_of_its_expected_local_feature(tmp_path):
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / "demo.json"), "utterance": "x", "group": "g", "split": "tune",
        "expect": ["z_cart_increase", "obj_speed_decrease:water jug"],
        "amounts": [{"kind": "shift", "value": 0.05, "direction": "up"}, {"kind": "speed_factor", "value": 0.5}]})
    shift, speed = judge.load_amounts_devset(path)[0].amounts
    assert shift.object is None and speed.object == "water jug"


def test_a_whole_motion_speed_amount_stays_whole_and_a_named_object_is_kept(tmp_path):
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / "demo.json"), "utterance": "x", "group": "g", "split": "tune",
        "expect": ["speed_decrease", "obj_speed_increase:cup"],
        "amounts": [{"kind": "speed_factor", "value": 0.5}, {"kind": "speed_factor", "value": 2.0, "object": "bowl"}]})
    whole, named = judge.load_amounts_devset(path)[0].amounts
    assert whole.object is None and named.object == "bowl"


@pytest.fixture(scope="module")
def session_for(matcher):
    return judge.make_session_factory(matcher)


@pytest.mark.parametrize("scene, line, place", [
    ("feeding.json", "go half as quick close to her mouth", "mouth"),
    ("demo.json", "take it at half pace by the bowl", "bowl"),
    ("demo.json", "slow to half speed next to the water jug", "water jug"),
])
def test_a_local_half_speed_is_judged_on_the_segments_near_the_object(tmp_path, session_for, scene, line, place):
    """The old judge read these (amount without an object) as the whole motion's duration
    ratio (x0.83 for "half speed near her mouth", whose reply said x0.50, and the segments
    next to the mouth do run at x0.51): silent. Read near the object they are honoured."""
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / scene), "utterance": line, "group": "factor", "split": "tune",
        "expect": [f"obj_speed_decrease:{place}"], "amounts": [{"kind": "speed_factor", "value": 0.5}]})
    result = judge.judge_case(judge.load_amounts_devset(path)[0], session_for)
    assert result.outcome == "honoured", (result.detail, result.reply)
    assert result.measured[0] == pytest.approx(0.5, rel=0.05)
