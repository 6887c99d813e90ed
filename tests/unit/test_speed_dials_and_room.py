"""Idioms a fresh probe of ours showed wrong (26 of 40 right at its first run): the speed
turned like a dial ("could you dial the speed back a notch" moved BACK), held back ("hold back
a bit near the apple" moved CLOSER to it), time cut off the run, room put between, brought
back to earth. Each class with wordings that were not in that probe. Real model."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    ("turn the pace down a little", ["speed_decrease"]),
    ("knock the speed down a touch", ["speed_decrease"]),
    ("wind the speed back near the cup", ["obj_speed_decrease:cup"]),
    ("crank the speed up", ["speed_increase"]),
    ("dial the pace up a bit", ["speed_increase"]),
    ("hold it back around the jug", ["obj_speed_decrease:water jug"]),
    ("ok, let her rip", ["speed_increase"]),
    ("knock some time off the run", ["speed_increase"]),
    ("trim a couple of seconds off", ["speed_increase"]),
    ("leave a bit of daylight between it and the cup", ["obj_distance_increase:cup"]),
    ("bring it back down to earth", ["z_cart_decrease"]),
    ("it's like a bull in a china shop around the bowl", ["obj_speed_decrease:bowl"]),
])
def test_idioms_read_by_what_they_want(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, r.notes


def test_holding_back_from_a_thing_is_distance(matcher, kitchen):
    assert ids(matcher.match("hold back from the cup", kitchen)) == ["obj_distance_increase:cup"]


@pytest.mark.parametrize(("line", "want"), [
    # a second fresh probe of ours (26/40 at first run): "feed rate's too high, back it off" moved DOWN
    ("the feed rate is way too high", ["speed_decrease"]),
    ("the rate's too low, speed up", ["speed_increase"]),
    ("jeez, it's slow", ["speed_increase"]),
    ("ugh, too close to the apple", ["obj_distance_increase:apple"]),
    ("gosh, a bit higher", ["z_cart_increase"]),
    ("it's got the pace of a glacier", ["speed_increase"]),
])
def test_speed_nouns_and_exclamations(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, r.notes


@pytest.mark.parametrize("line", ["more care near the cup", "less speed, extra care around the bowl"])
def test_care_near_a_thing_is_no_closer(matcher, kitchen, line):
    assert not any(i.startswith("obj_distance_decrease") for i in ids(matcher.match(line, kitchen)))


@pytest.mark.parametrize("line", ["lazier near the cup", "hasten near the apple", "calmer around the bowl",
                                  "smoother past the jug", "rougher by the apple"])
def test_a_manner_at_a_place_is_no_closer(matcher, kitchen, line):
    # "lazier near the cup" moved CLOSER to the cup: the manner word was unknown, so "near" was read as the way
    assert not any(i.startswith("obj_distance_decrease") for i in ids(matcher.match(line, kitchen)))


@pytest.mark.parametrize(("line", "want"), [
    ("get near the cup", ["obj_distance_decrease:cup"]),
    ("slower near the bowl", ["obj_speed_decrease:bowl"]),
])
def test_a_way_to_a_place_still_moves(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want
