"""Direction words, compound splitting, intensity and amounts: the lexical half of the
matcher, tested without the model."""

from __future__ import annotations

import pytest

from extract_chat.language.compound import split_clauses
from extract_chat.language.intensity import parse_modifiers, strip_modifiers
from extract_chat.language.polarity import (
    DISTANCE,
    LATERAL,
    SPEED,
    VERTICAL,
    read_polarity,
    template_side,
)
from extract_chat.language.scope import capabilities_question, is_out_of_scope

OBJECTS = ("cup", "bowl", "water jug")


@pytest.mark.parametrize("text, axis, sign", [
    ("go higher", VERTICAL, +1),
    ("don't go any higher", VERTICAL, -1),
    ("stop rising so much", VERTICAL, -1),
    ("this is way too high up", VERTICAL, -1),
    ("too close to the cup", DISTANCE, +1),
    ("not that near the cup", DISTANCE, +1),
    ("too distant from the bowl", DISTANCE, -1),
    ("stay less close to the cup", DISTANCE, +1),
    ("keep less distance from the cup", DISTANCE, -1),
    ("Keep a bigger distance away from bowl", DISTANCE, +1),
    ("back off from the water jug", DISTANCE, +1),
    ("Too slow", SPEED, +1),
    ("not so fast", SPEED, -1),
    ("stop drifting left", LATERAL, +1),
    ("too near the table", VERTICAL, +1),
    ("Stay away from table", VERTICAL, +1),
    ("Move closer to table", VERTICAL, -1),
])
def test_direction_words_point_to_the_right_side(text, axis, sign):
    assert read_polarity(text, OBJECTS)[axis].sign == sign


def test_speed_up_is_speed_not_vertical():
    assert set(read_polarity("speed up", OBJECTS)) == {SPEED}


def test_distance_words_need_a_named_object():
    """'close' without an object says nothing about object distance."""
    assert DISTANCE not in read_polarity("get close", OBJECTS)
    assert DISTANCE in read_polarity("get close to the jug", OBJECTS)


def test_weak_words_yield_to_strong_ones():
    """'to' alone means closer; beside a negated 'close' it is ignored."""
    assert read_polarity("Move to the cup", OBJECTS)[DISTANCE].sign == -1
    assert read_polarity("too close to the cup", OBJECTS)[DISTANCE].sign == +1


def test_disagreeing_words_are_contradictory():
    assert read_polarity("move up down", OBJECTS)[VERTICAL].sign == 0


def test_negation_does_not_cross_a_clause():
    assert read_polarity("not left, right", OBJECTS)[LATERAL].sign == +1


def test_no_direction_words_in_chit_chat():
    assert read_polarity("hello there, what's the weather", OBJECTS) == {}


def test_template_sides_come_from_deformations():
    assert template_side("cartesian", {"direction": "down"}) == (VERTICAL, -1)
    assert template_side("object_distance", {"sign": 1}) == (DISTANCE, +1)
    assert template_side("speed", {"sign": -1}) == (SPEED, -1)
    assert template_side("bite_size", {"sign": 1}) == ("bite", +1)
    assert template_side("bite_size", {}) is None


@pytest.mark.parametrize("text, parts", [
    ("Move away from bottle and then closer to cup", ["Move away from bottle", "closer to cup"]),
    ("go up, then left", ["go up", "left"]),
    ("first go up, then to the right", ["go up", "to the right"]),
    ("go down; then move left", ["go down", "move left"]),
    ("go up", ["go up"]),
])
def test_split_clauses(text, parts):
    assert split_clauses(text) == parts


@pytest.mark.parametrize("text, intensity", [
    ("a bit higher", 0.7), ("a little left", 0.7), ("slightly closer", 0.7), ("very slightly forward", 0.7),
    ("a tiny bit back", 0.7), ("much lower", 1.5), ("a lot closer", 1.5), ("way further", 1.5),
    ("very high", 1.5), ("go up", 1.0), ("stop rising so much", 1.0), ("too far from the cup", 1.0),
])
def test_intensity_words(text, intensity):
    assert parse_modifiers(text).intensity == intensity


@pytest.mark.parametrize("text, metres", [
    ("5 cm lower", 0.05), ("two centimetres to the left", 0.02), ("10 cm further from the cup", 0.10),
    ("half a centimetre higher", 0.005), ("an inch lower", 0.0254), ("lower by 15 mm", 0.015),
    ("move left by 2.5 cm", 0.025), ("go up", None),
])
def test_explicit_amounts_in_metres(text, metres):
    got = parse_modifiers(text).amount_m
    assert got == (None if metres is None else pytest.approx(metres))


def test_far_stays_in_the_text_when_it_is_the_correction():
    assert strip_modifiers("too far from the cup") == "too far from the cup"
    assert strip_modifiers("a lot closer to the cup") == "closer to the cup"


def test_out_of_scope_needs_no_direction_words_and_low_similarity_or_chit_chat():
    assert is_out_of_scope("qwerty", 0.2, False)
    assert is_out_of_scope("bring me a coffee", 0.55, False)
    assert not is_out_of_scope("go up", 0.2, True)
    assert not is_out_of_scope("mind the cup", 0.7, False)


def test_capabilities_question_names_the_scene_objects():
    from extract_chat.features.templates import load_pack

    q = capabilities_question(load_pack("manipulation", overlay=False), ["cup", "bowl"])
    assert q.startswith("I can change how the arm moves") and "the cup, the bowl" in q
    assert "Try 'stay further away from the cup'" in q
    feeding = capabilities_question(load_pack("feeding", overlay=False), ["bowl", "mouth"])
    assert "scoop more food" in feeding and "feed me bigger bites" in feeding


def test_a_name_inside_another_objects_name_is_not_a_second_object():
    from extract_chat.language.polarity import named_objects

    assert named_objects("stay further from the tobacco shop", ["shoe shop", "tobacco shop"]) == ["tobacco shop"]
    assert named_objects("go faster next to the shield", ["go-kart", "shield"]) == ["shield"]
    assert named_objects("pass between the cup and the jug", ["cup", "water jug"]) == ["cup", "water jug"]


@pytest.mark.parametrize("text", [
    "drive slower when passing close to the moving van",
    "stay away from the rotating table",
    "go up near a spinning top",
])
def test_a_participle_after_an_article_is_part_of_a_noun_not_a_clause(text):
    """'the moving van' names an object; splitting there made the line ask (LaTTe 10k regressions)."""
    assert split_clauses(text) == [text]


def test_a_participle_clause_still_splits():
    assert split_clauses("go left keeping clear of the bowl") == ["go left", "keeping clear of the bowl"]
