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
