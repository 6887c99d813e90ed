"""The matcher's decision policy with the real model: direction words, compounds,
intensity, amounts, out of scope, and that every shipped phrase still matches itself."""

from __future__ import annotations

import pytest

from extract_chat.features.generate import generate_features
from extract_chat.language.matcher import Matcher
from tests.conftest import ids, line_scene

PAPER = (("bowl", (0.0, 0.1, 0.05)), ("spoon", (0.1, -0.1, 0.02)), ("plate", (0.2, 0.2, 0.02)))


@pytest.mark.parametrize("utterance, expected", [
    ("Go down", ["z_cart_decrease"]),
    ("Keep a bigger distance away from bowl", ["obj_distance_increase:bowl"]),
    ("Stay closer to spoon", ["obj_distance_decrease:spoon"]),
])
def test_paper_real_arm_corrections_are_applied(matcher, utterance, expected):
    """The paper's real-arm study examples act, on a scene with a bowl and a spoon."""
    r = matcher.match(utterance, line_scene(PAPER))
    assert not r.needs_clarification
    assert ids(r) == expected


@pytest.mark.parametrize("utterance, expected", [
    ("stop rising so much", "z_cart_decrease"),
    ("not that near the cup", "obj_distance_increase:cup"),
    ("this is way too high up", "z_cart_decrease"),
    ("too distant from the bowl", "obj_distance_decrease:bowl"),
    ("don't go any higher", "z_cart_decrease"),
    ("that's too close to the apple", "obj_distance_increase:apple"),
    ("not so fast", "speed_decrease"),
    ("it's too far to the left", "y_cart_increase"),
])
def test_negations_and_complaints_land_on_the_right_side(matcher, kitchen, utterance, expected):
    r = matcher.match(utterance, kitchen)
    assert ids(r) == [expected]
    assert r.notes, "a decision taken on words explains itself"


def test_embedding_choice_overruled_by_words_is_explained(matcher, kitchen):
    """'don't go any higher' scores highest on up; the note says why it goes down."""
    r = matcher.match("don't go any higher", kitchen)
    assert r.candidates[0].feature.id == "z_cart_increase"
    assert ids(r) == ["z_cart_decrease"]
    assert "other way" in r.notes[0]


def test_contradictory_direction_words_ask(matcher, kitchen):
    r = matcher.match("move up down", kitchen)
    assert r.needs_clarification and r.reason == "opposites"
    assert r.features == ()


def test_embedding_only_policy_still_asks_on_near_tie(real_encoder, manipulation_pack, kitchen):
    """use_words=False keeps the paper's policy: the bowl tie asks (0.992 vs 0.973)."""
    paper = Matcher(real_encoder, manipulation_pack, use_words=False)
    r = paper.match("Keep a bigger distance away from bowl", kitchen)
    assert r.needs_clarification and r.reason == "opposites"


@pytest.mark.parametrize("utterance, expected", [
    ("Move away from bottle and then closer to cup", ["obj_distance_increase:bottle", "obj_distance_decrease:cup"]),
    ("go up, then left", ["z_cart_increase", "y_cart_decrease"]),
    ("slow down and stay away from the cup", ["speed_decrease", "obj_distance_increase:cup"]),
])
def test_compound_corrections_give_features_in_order(matcher, utterance, expected):
    scene = line_scene((("bottle", (0.0, 0.1, 0.1)), ("cup", (0.2, -0.1, 0.05))))
    r = matcher.match(utterance, scene)
    assert not r.needs_clarification
    assert ids(r) == expected


def test_compound_parts_keep_their_own_intensity_and_amount(matcher, kitchen):
    r = matcher.match("go a bit lower and then 3 cm to the left", kitchen)
    assert ids(r) == ["z_cart_decrease", "y_cart_decrease"]
    assert r.features[0].intensity == 0.7 and r.features[0].amount is None
    assert r.features[1].amount == pytest.approx(0.03)


@pytest.mark.parametrize("utterance", ["keep it nice and low", "slow and steady please"])
def test_and_inside_one_correction_is_not_split(matcher, kitchen, utterance):
    assert len(matcher.match(utterance, kitchen).features) == 1


def test_two_objects_in_one_correction_asks(matcher, kitchen):
    r = matcher.match("stay between the cup and the bowl", kitchen)
    assert r.needs_clarification and r.reason == "several_objects"


def test_compounds_cost_one_model_call_per_batch(matcher, kitchen):
    matcher.index(kitchen)
    before = matcher.encoder.model_calls
    results = matcher.match_many(["go up, then left", "Move away from cup and then closer to bowl", "go down"], kitchen)
    assert matcher.encoder.model_calls == before + 1
    assert [len(r.features) for r in results] == [2, 2, 1]


@pytest.mark.parametrize("utterance, intensity", [
    ("go a bit higher", 0.7), ("move slightly left", 0.7), ("a little faster", 0.7),
    ("much lower", 1.5), ("a lot closer to the cup", 1.5), ("way further from the bowl", 1.5),
    ("very high up", 1.5), ("go up", 1.0),
])
def test_intensity_is_reported_per_feature(matcher, kitchen, utterance, intensity):
    r = matcher.match(utterance, kitchen)
    assert len(r.features) == 1 and r.features[0].intensity == intensity


@pytest.mark.parametrize("utterance, expected, amount_m", [
    ("5 cm lower", "z_cart_decrease", 0.05),
    ("two centimetres to the left", "y_cart_decrease", 0.02),
    ("10 cm further from the cup", "obj_distance_increase:cup", 0.10),
    ("move 5 cm to the left", "y_cart_decrease", 0.05),
])
def test_explicit_amounts_set_metres(matcher, kitchen, utterance, expected, amount_m):
    r = matcher.match(utterance, kitchen)
    assert ids(r) == [expected]
    assert r.features[0].amount == pytest.approx(amount_m)


@pytest.mark.parametrize("utterance", ["hello there", "bring me a coffee", "qwerty", "what's the weather"])
def test_out_of_scope_never_moves(matcher, kitchen, utterance):
    r = matcher.match(utterance, kitchen)
    assert r.out_of_scope and r.needs_clarification and r.reason == "out_of_scope"
    assert r.features == ()
    assert "I can change how the arm moves" in r.question
    assert r.to_json()["out_of_scope"] is True


def test_low_similarity_with_direction_words_is_not_refused(matcher, kitchen):
    """'veer right' scores under the threshold; its words name the axis and side."""
    r = matcher.match("veer right", kitchen)
    assert r.candidates[0].score <= matcher.threshold
    assert ids(r) == ["y_cart_increase"] and not r.out_of_scope


def test_to_json_keeps_its_keys(matcher, kitchen):
    keys = set(matcher.match("go up", kitchen).to_json())
    assert {"utterance", "features", "confidence", "phrase", "candidates", "needs_clarification",
            "question", "reason", "out_of_scope"} <= keys


def test_every_template_phrase_matches_its_own_feature(matcher, manipulation_pack):
    """After the policy change every shipped phrase still acts on its own feature."""
    scene = line_scene((("vase", (0.0, 0.1, 0.05)), ("laptop", (0.2, -0.1, 0.02)), ("Mug", (0.1, 0.2, 0.05))))
    pairs = [(p, f.id) for f in generate_features(scene, manipulation_pack) for p in f.phrases]
    results = matcher.match_many([p for p, _ in pairs], scene)
    wrong = [(p, want, ids(r), r.reason) for (p, want), r in zip(pairs, results, strict=True)
             if r.needs_clarification or ids(r) != [want]]
    assert wrong == []
