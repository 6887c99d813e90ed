"""Issue 14, third round: the classes behind the wrong-way, moved and near-miss lines of the
second blind set (extract_chat/data/scope_report2.jsonl, tuning data now), each shown with
lines that are in no data file. Real model, real matcher."""

from __future__ import annotations

import pytest

from extract_chat.language.polarity import read_polarity
from tests.conftest import KITCHEN, ids

NAMES = [n for n, _ in KITCHEN]


def _signs(text):
    return {a: e.sign for a, e in read_polarity(text, NAMES).items()}


@pytest.mark.parametrize("line, expected", [
    # a negative question asks for what follows ("can't it go any faster?" was slowed)
    ("couldn't you go a little higher?", "z_cart_increase"), ("won't it move any quicker?", "speed_increase"),
    # a rhetorical question about what it does wants the opposite ("does it have to go so close" moved closer)
    ("does it need to sit so low?", "z_cart_increase"), ("do you have to stay so far from the apple?", "obj_distance_decrease:apple"),
    # "sluggish" describes the problem ("a tad sluggish overall" was slowed)
    ("kind of sluggish today", "speed_increase"), ("the motion feels a little sluggish", "speed_increase"),
    # "in a hurry" said of the motion or negated wants slower ("less in a hurry" was sped up)
    ("you're in such a hurry", "speed_decrease"), ("we're not in a hurry here", "speed_decrease"),
    ("i'm in a hurry", "speed_increase"),
    # contact with the table wants higher, described or not ("practically scraping the table" went down)
    ("it keeps grazing the floor", "z_cart_increase"), ("stop rubbing against the table", "z_cart_increase"),
    # a rejection after a description reads it the other way ("wide berth, no need for that" moved further)
    ("you're giving the bowl a wide berth, that's overkill", "obj_distance_decrease:bowl"),
    ("it's hugging the apple, no need for that", "obj_distance_increase:apple"),
])
def test_complaints_and_rhetorical_questions_go_the_way_they_want(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_request_then_its_rejection_asks():
    """"go higher, no need for that" says two things: unsure, so the axis is contradictory."""
    assert _signs("go higher, no need for that") == {"vertical": 0}


@pytest.mark.parametrize("line, expected", [
    # a part said to be fine is no change ("the upper part looks fine, just slow it down" also went up)
    ("the lower section looks fine, just go faster", ["speed_increase"]),
    # a label before a colon is no speed ("quick hack: go a bit to the right" also sped up)
    ("quick fix: go lower", ["z_cart_decrease"]),
    # "right" = correct, hyphenated words: no direction ("that sounds right to me", "the left-overs")
    ("yes that looks right", []), ("the up-to-date version is here", []), ("the back-up arm is off", []),
])
def test_near_miss_words_are_no_directions(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, unknown", [
    # "begin" + a place moves the start point ("begin next to the bowl" moved closer)
    ("begin beside the apple", None), ("begin a bit higher", None),
    # the second object of a pair is read too ("away from the cup and the mug" moved away from the cup)
    ("keep away from the bowl and the kettle", "kettle"), ("slower near the apple or the banana", "banana"),
])
def test_start_points_and_absent_second_objects_move_nothing(matcher, kitchen, line, unknown):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()
    if unknown:
        assert any(unknown in n and "not an object" in n for n in r.notes), r.notes


@pytest.mark.parametrize("line, expected", [
    # too much care is slowness ("no need to be so cautious" was refused)
    ("stop being so timid", "speed_increase"),
    # "hasty" is "fast" in a complaint ("bit too hasty for my liking" was refused)
    ("way too hurried", "speed_decrease"),
    # kissing a thing is touching it; fear of it is keeping too far from it
    ("it's basically kissing the bowl", "obj_distance_increase:bowl"), ("it acts afraid of the cup", "obj_distance_decrease:cup"),
    ("give the jug its personal space", "obj_distance_increase:water jug"),
    # "flying" before a height word is the verb of the height ("it's flying too high" also slowed)
    ("it's flying way too low", "z_cart_increase"),
])
def test_everyday_idioms_of_speed_contact_and_fear(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    # "smooth" said of the motion as it is praises it, it asks for no smoothing
    ("the good news is it's smooth, now go higher", "z_cart_increase"), ("that was a smooth run. go lower", "z_cart_decrease"),
    # "a touch" is an amount, not a contact ("maybe a touch further from the jug?" asked)
    ("a touch further from the bowl", "obj_distance_increase:bowl"),
    # a modal or place word after "the table" is no part of a thing's name; "the gas" is a pedal
    ("a bit further off the table would be great", "z_cart_increase"), ("ease off the gas near the cup", "obj_speed_decrease:cup"),
])
def test_praise_amount_words_and_idiom_nouns_do_not_block_a_request(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["make it smooth and go higher", "smooth the path out"])
def test_asking_for_smoothness_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


@pytest.mark.parametrize("line, expected", [
    ("there's a wire by the apple, keep further from the apple", "obj_distance_increase:apple"),
    ("the sun glares off the jug, stay away from the jug", "obj_distance_increase:water jug"),
])
def test_a_part_that_describes_the_scene_is_a_reason_beside_the_request(matcher, kitchen, line, expected):
    """"there's a power cable by the bowl, stay further from the bowl" asked (an unclear part).
    ("there's a wire NEAR the apple, ..." still asks: "near" is a direction word, so that part
    reads as a request the other way: unsure, and safe.)"""
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("if it's not too much bother, go a bit higher", "z_cart_increase"),
    ("could you, if that's ok, move a little to the right", "y_cart_increase"),
])
def test_a_polite_if_is_no_condition(matcher, kitchen, line, expected):
    """"could you please, if its not too much trouble, shift it a little to the left" was refused as a condition."""
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
