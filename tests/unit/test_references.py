"""Duplicate objects and referring expressions (issue 20): the resolver's geometry on its
own, then the real model through the matcher, the dialogue and the CLI."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from extract_chat.formats.scene_files import load_scene, scene_from_dict
from extract_chat.language.references import (
    read_instance_answer,
    read_pronoun,
    read_reference,
    without_instance_words,
)

ROOT = Path(__file__).resolve().parents[2]
REFS = ROOT / "extract_chat" / "data" / "refs"
TWO_CUPS = REFS / "two_cups.json"


@pytest.fixture(scope="module")
def cups():
    return load_scene(TWO_CUPS)


def test_left_is_the_scene_frames_left_not_an_axis(cups):
    """The xArm frame's left is +y: cup#1 (y = +0.15) is "the left cup"; flip the frame
    (right = +y) and the same words pick the other cup."""
    ref = read_reference("stay away from the left cup", cups)
    assert (ref.chosen, ref.text) == ("cup#1", "stay away from the cup")
    assert ref.explanation == "'the left cup' = cup#1, 30 cm left of cup#2"
    doc = json.loads(TWO_CUPS.read_text())
    doc["frame"] = {"right": [0, 1, 0], "forward": [-1, 0, 0], "up": [0, 0, 1]}
    assert read_reference("stay away from the left cup", scene_from_dict(doc)).chosen == "cup#2"


@pytest.mark.parametrize("line, chosen", [
    ("give the rightmost cup more room", "cup#2"),
    ("keep clear of the cup next to the bowl", "cup#2"),
    ("move closer to the cup nearest the jug", "cup#1"),
    ("pass nearer to the cup on the left side", "cup#1"),
])
def test_superlatives_and_relations_pick_one_cup(cups, line, chosen):
    assert read_reference(line, cups).chosen == chosen


def test_words_that_fit_both_cups_pick_none(cups):
    ref = read_reference("stay away from the cup", cups)
    assert ref.chosen is None and ref.candidates == ("cup#1", "cup#2")


def test_attributes_from_the_file_and_a_colour_no_cup_has():
    colored = load_scene(REFS / "three_cups_colored.json")
    assert read_reference("get closer to the blue one", colored).chosen == "blue_cup"
    assert read_reference("stay away from the cup at the back", colored).candidates == ("red_cup", "green_cup")
    white = load_scene(REFS / "two_white_cups.json")
    assert read_reference("stay away from the big cup", white).chosen == "cup#1"
    red = read_reference("stay away from the red cup", white)
    assert red.chosen is None and red.explanation == "no cup fits 'the red cup'"


def test_an_answer_is_read_against_the_offered_cups_only(cups):
    offered = list(cups.objects[:2])
    assert read_instance_answer("2", offered, cups)[0] is offered[1]
    assert read_instance_answer("the left one", offered, cups)[0] is offered[0]
    assert read_instance_answer("right", offered, cups)[0] is offered[1]  # not "yes"
    assert read_instance_answer("the one next to the bowl", offered, cups)[0] is offered[1]
    assert read_instance_answer("go faster", offered, cups)[0] is None


def test_it_after_a_preposition_is_the_last_object_and_it_that_moves_is_the_arm(cups):
    assert read_pronoun("slow down near it", cups, "cup#1").text == "slow down near the cup"
    assert read_pronoun("lift it higher", cups, "cup#1") is None
    assert read_pronoun("slow down near it", cups, None) is None


def test_instance_words_never_reach_a_template_phrase(cups):
    cup = cups.objects[0]
    assert without_instance_words("stay away from the left cup", cup) == "stay away from the cup"
    assert without_instance_words("keep clear of the cup next to the bowl", cup) == "keep clear of the cup"
    from extract_chat.dialogue.learning import generalise
    from extract_chat.features.model import Feature
    from extract_chat.features.templates import load_pack

    template = next(t for t in load_pack("manipulation", overlay=False).templates if t.id == "obj_distance_increase")
    assert generalise("keep well away from the rightmost cup", Feature(template, cup)) == "keep well away from the {obj}"


# --- the real model ------------------------------------------------------------------


def test_the_matcher_acts_on_the_cup_the_words_pick_and_says_why(matcher, cups):
    result = matcher.match("stay away from the left cup", cups)
    assert not result.needs_clarification
    [f] = result.to_json()["features"]
    assert (f["id"], f["object"], f["object_id"]) == ("obj_distance_increase:cup#1", "cup", "cup#1")
    assert "'the left cup' = cup#1, 30 cm left of cup#2" in result.notes
    assert matcher.match("stay away from the bowl", cups).features[0].feature.id == "obj_distance_increase:bowl"


def test_the_cup_with_two_cups_asks_which_naming_each(matcher, cups):
    result = matcher.match("stay away from the cup", cups)
    assert result.needs_clarification and result.reason == "which_object"
    assert result.options == ("obj_distance_increase:cup#1", "obj_distance_increase:cup#2")
    assert "1) the cup on the left, 2) the cup on the right" in result.question


def test_a_chat_asks_which_cup_reads_the_answer_and_it_follows(real_encoder, tmp_path, monkeypatch):
    from extract_chat.dialogue.factory import build_session

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    session = build_session(TWO_CUPS, templates_dir=tmp_path / "templates", robot="none", encoder=real_encoder)
    asked = session.handle("stay away from the cup")
    assert asked.kind == "question" and "the cup on the right" in asked.text
    answered = session.handle("the right one")
    assert answered.kind == "applied", answered.text
    assert answered.turn["features"][0]["object_id"] == "cup#2"
    assert "the cup on the right" in answered.text and "'the right one' = cup#2" in answered.turn["notes"][0]
    near_it = session.handle("slow down near it")
    assert near_it.turn["features"][0]["id"] == "obj_speed_decrease:cup#2"
    assert session.handle("lift it higher").turn["features"][0]["id"] == "z_cart_increase"


def test_match_exits_3_on_the_cup_and_correct_keeps_it_across_lines(capsys, real_encoder, tmp_path):
    from extract_chat.cli import main

    assert main(["match", "--json", "--scene", str(TWO_CUPS), "stay away from the cup"]) == 3
    out = json.loads(capsys.readouterr().out.splitlines()[0])
    assert out["reason"] == "which_object" and len(out["options"]) == 2
    code = main(["correct", "--json", "--robot", "none", str(TWO_CUPS), "stay away from the right cup", "slow down near it"])
    turns = json.loads(capsys.readouterr().out)["turns"]
    assert code == 0 and [t["features"][0]["id"] for t in turns] == ["obj_distance_increase:cup#2",
                                                                     "obj_speed_decrease:cup#2"]


def test_two_cups_in_one_line_or_one_of_each_are_not_resolved_silently(cups):
    """A line about both cups is never bound to one of them; a scene with one cup is
    read as before (the resolver does nothing)."""
    both = read_reference("stay away from the left cup and closer to the right cup", cups)
    assert both.chosen is None and both.candidates == ("cup#1", "cup#2")
    demo = load_scene(ROOT / "scenes" / "demo.json")
    assert read_reference("stay away from the left one", demo).text == "stay away from the left one"


def test_only_the_place_words_leave_the_line(cups):
    """"on the left" is taken out for the embedding, "a wider berth" stays (it says which way)."""
    assert read_reference("give the cup on the left a wider berth", cups).text == "give the cup a wider berth"


def test_the_dev_set_judge_reads_the_expected_instance(tmp_path, capsys, real_encoder):
    """`extract-chat eval` on a scripts file plays them in a session and scores each line
    against its expectation: the same line passes with cup#1 and fails with cup#2."""
    from extract_chat.cli import main

    scene = str(TWO_CUPS)
    rows = [{"scene": scene, "lines": ["stay away from the cup", "the left one"],
             "expect": ["asked", "obj_distance_increase:cup#1"], "kind": "answer", "split": "tune"},
            {"scene": scene, "lines": ["stay away from the left cup"],
             "expect": ["obj_distance_increase:cup#2"], "kind": "spatial", "split": "tune"}]
    path = tmp_path / "refs.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert main(["eval", str(path), "--split", "tune", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["n"] == 3 and summary["kinds"]["answer"]["accuracy"] == 1.0
    assert summary["kinds"]["spatial"]["accuracy"] == 0.0 and summary["wrong_instance"] == 1


def test_the_mcap_scene_tells_the_two_cups_apart(cups):
    """Two cups are two scene entities, each with its description; a unique name is shown as before."""
    from extract_chat.recording import foxglove as fg

    entities = [fg.object_entity(o, 0, frame_id="world", up=(0, 0, 1)) for o in cups.objects]
    assert [e["id"] for e in entities] == ["object/cup#1", "object/cup#2", "object/bowl", "object/water jug"]
    assert [e["texts"][0]["text"] for e in entities] == ["the cup on the left", "the cup on the right", "bowl",
                                                         "water jug"]


def test_an_answer_that_still_fits_both_asks_again_among_them(real_encoder, tmp_path, monkeypatch):
    """"the white one" with two white cups is not a choice: it asks again; "the small one" then picks."""
    from extract_chat.dialogue.factory import build_session

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    session = build_session(REFS / "two_white_cups.json", templates_dir=tmp_path / "templates", robot="none",
                            encoder=real_encoder)
    assert session.handle("stay away from the cup").kind == "question"
    again = session.handle("the white one")
    assert again.kind == "question" and "I still can't tell which" in again.text and session.current is session.initial
    none = session.handle("the red one")
    assert none.kind == "question" and "none of them fits 'the red one'" in none.text
    picked = session.handle("the small one")
    assert picked.kind == "applied" and picked.turn["features"][0]["id"] == "obj_distance_increase:cup#2"
