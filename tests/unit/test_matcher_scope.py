"""Scope decided before matching, all-or-nothing compounds and everyday wording (issue
14), with the real model. Lines here are tuning examples, not report-set lines."""

from __future__ import annotations

import pytest

from extract_chat.language.matcher import Matcher
from extract_chat.language.unsupported import absent_objects, find_unsupported
from tests.conftest import KITCHEN, ids, line_scene

NAMES = [n for n, _ in KITCHEN]


@pytest.mark.parametrize("line, category", [
    ("pick up the cup", "grasp"), ("let go of the apple", "release"), ("close the gripper", "gripper"),
    ("tilt the gripper down", "orientation"), ("start at the bowl", "start point"), ("end at the cup", "end point"),
    ("stop at the apple", "pause"), ("wait at the bowl", "pause"), ("circle around the apple", "shape"),
    ("smooth it out", "shape"), ("reverse it", "shape"), ("keep the speed constant", "speed profile"),
    ("slow down before the corners", "speed profile"), ("whenever it's near the cup, go up", "conditional"),
    ("once you get there, go back to the start", "after goal"),
])
def test_unsupported_requests_are_named(line, category):
    assert category in {u.category for u in find_unsupported(line)}


@pytest.mark.parametrize("line", [
    "stop going up", "stop moving so slowly", "pick up the pace", "go slower when passing the cup",
    "move smoothly and slowly", "keep going higher", "raise the gripper", "somewhat further right, if you can",
    "it grazes the cup every time",
])
def test_supported_wording_is_not_mistaken_for_unsupported(line):
    assert not find_unsupported(line)


def test_absent_objects_are_found_and_scene_objects_are_not():
    assert absent_objects("stay away from the spoon", NAMES) == ["spoon"]
    assert absent_objects("closer to the mug please", NAMES) == ["mug"]
    assert absent_objects("further from the water jug", NAMES) == []
    assert absent_objects("closer to the table, then to the right", NAMES) == []


@pytest.mark.parametrize("line", [
    "pick up the cup", "stop at the apple", "tilt the tool to the left", "circle around the bowl",
    "drop the apple into the bowl", "whenever it's near the cup, go up",
])
def test_an_unsupported_request_moves_nothing_and_says_so(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features and not r.offer
    assert r.reason == "unsupported" and r.unsupported
    assert "can't" in r.question and "I can change how the arm moves" in r.question
    assert r.to_json()["unsupported"] == list(r.unsupported)


def test_an_object_not_in_the_scene_is_never_mapped_to_another(matcher, kitchen):
    """'mug' scores high on the cup's features; it must not move relative to the cup."""
    r = matcher.match("closer to the mug please", kitchen)
    assert not r.features and r.reason == "unsupported"
    assert "no mug in this scene" in r.question
    assert "the cup, the bowl, the water jug and the apple" in r.question


@pytest.mark.parametrize("line, offered", [
    ("go left but pause at the bowl", ["y_cart_decrease"]),
    ("faster while rotating the wrist", ["speed_increase"]),
    ("stay away from the cup going in circles", ["obj_distance_increase:cup"]),
    ("go down and avoid the vase", ["z_cart_decrease"]),
])
def test_a_half_doable_line_applies_nothing_and_offers_the_rest(matcher, kitchen, line, offered):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features
    assert [f.feature.id for f in r.offer] == offered
    assert "but I can" in r.question and r.question.endswith("do that?")


def test_a_compound_with_an_unclear_part_applies_nothing(matcher, kitchen):
    r = matcher.match("go higher and then left-ish right", kitchen)
    assert not r.features or len(r.features) == 2  # never half of it
    r = matcher.match("move up, then go the bowl", kitchen)
    assert not r.features or len(r.features) == 2


@pytest.mark.parametrize("line, expected", [
    ("go up while keeping away from the bowl", ["z_cart_increase", "obj_distance_increase:bowl"]),
    ("move right, staying clear of the apple", ["y_cart_increase", "obj_distance_increase:apple"]),
    ("slow down but go a bit higher", ["speed_decrease", "z_cart_increase"]),
])
def test_while_keeping_and_but_clauses_are_parts(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


@pytest.mark.parametrize("line, expected", [
    ("this is taking forever", "speed_increase"), ("it's so slow I could scream", "speed_increase"),
    ("what's the rush?", "speed_decrease"), ("steady on, it's too quick", "speed_decrease"),
    ("it bumped into the bowl", "obj_distance_increase:bowl"), ("it drags along the table", "z_cart_increase"),
    ("it swings too far left", "y_cart_increase"), ("it's not high enough", "z_cart_increase"),
    ("maybe, kind of, closer to the cup", "obj_distance_decrease:cup"),
    ("I'm not sure, maybe a bit slower", "speed_decrease"),
    ("brilliant, could it be any faster", "speed_decrease"),
])
def test_everyday_wording_is_read_by_what_it_wants_changed(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], (r.notes, r.question)


@pytest.mark.parametrize("line", ["the bowl", "look at the cup", "the apple is shiny"])
def test_a_line_that_only_mentions_an_object_is_not_a_distance_correction(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features


def test_typos_are_corrected_and_explained(matcher, kitchen):
    r = matcher.match("stay aawy from the bolw", kitchen)
    assert ids(r) == ["obj_distance_increase:bowl"]
    assert r.utterance == "stay aawy from the bolw"
    assert any(n.startswith("typo:") for n in r.notes)


def test_the_embedding_policy_is_still_available(real_encoder, manipulation_pack, kitchen):
    """No scope step and no typo reading under --policy embedding (the before column)."""
    paper = Matcher(real_encoder, manipulation_pack, use_words=False)
    r = paper.match("stay aawy from the bolw", kitchen)
    assert r.reason != "unsupported" and not any(n.startswith("typo:") for n in r.notes)


def test_words_inside_an_object_name_are_the_name(matcher):
    """"upright piano" is not an orientation request, "ground beetle" not the table
    (found as LaTTe regressions while tuning)."""
    scene = line_scene((("upright piano", (0.0, 0.1, 0.05)), ("ground beetle", (0.1, -0.1, 0.02)),
                        ("pay-phone", (0.2, 0.0, 0.1))))
    assert ids(matcher.match("drive much further away from the upright piano", scene)) == [
        "obj_distance_increase:upright piano"]
    assert ids(matcher.match("stay further away from the ground beetle", scene)) == [
        "obj_distance_increase:ground beetle"]
    assert ids(matcher.match("drive further away from the pay-phone", scene)) == ["obj_distance_increase:pay-phone"]
    assert ids(matcher.match("walk faster while passing next to the pay-phone", scene)) == [
        "obj_speed_increase:pay-phone"]


def test_hyphenated_scene_objects_are_not_absent():
    """A name read whole by the object slot ("hen-of-the-woods", a LaTTe name) is the scene's own
    object: before this, the 10k benchmark had such lines refused as 'not in this scene'."""
    names = ["hen-of-the-woods", "mountain bike"]
    assert absent_objects("drive further away from the hen-of-the-woods", names) == []
    assert absent_objects("keep a smaller distance from the hen-of-the-woods", names) == []
    assert absent_objects("stay away from the jack-in-the-box", names) == ["jack-in-the-box"]
