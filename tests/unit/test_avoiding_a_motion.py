"""Avoiding a motion is its negation, a side can name a thing, and "keep it up" is praise
(found by the QA pass; each was applied as the motion it avoided or as a direction):
- "avoid going down" moved DOWN, "avoid speeding up" sped up, "refrain from going down",
  "prevent it from going lower", "steer clear of going up" moved the way they avoid;
- "the one on the left is too close" moved left;
- "keep it up" after "go up" moved up again."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    ("avoid going down", ["z_cart_increase"]),
    ("refrain from going down", ["z_cart_increase"]),
    ("prevent it from going lower", ["z_cart_increase"]),
    ("steer clear of going up", ["z_cart_decrease"]),
    ("stay clear of going up", ["z_cart_decrease"]),
    ("avoid going left", ["y_cart_increase"]),
    ("avoid the left", ["y_cart_increase"]),
    ("avoid speeding up", ["speed_decrease"]),
])
def test_avoiding_a_motion_asks_for_the_other_way(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("avoid the cup", ["obj_distance_increase:cup"]),
    ("steer clear of the cup", ["obj_distance_increase:cup"]),
    ("keep clear of the bowl", ["obj_distance_increase:bowl"]),
    ("avoid hitting the cup", ["obj_distance_increase:cup"]),
])
def test_avoiding_an_object_is_still_more_distance(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["the one on the left is too close", "the left one is too close"])
def test_a_side_that_picks_a_thing_is_no_direction(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not any(i.startswith("y_cart") for i in ids(r)), r


def test_keep_it_up_is_praise(new_session):
    s = new_session()
    s.handle("go up")
    before = s.current
    reply = s.handle("keep it up")
    assert reply.kind != "applied" and s.current is before, reply.text
