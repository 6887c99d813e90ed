"""Classes the fifth blind set showed wrong after its single run (so it is tuning data now);
each test uses wordings of our own, not the set's lines."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    ("she can't quite reach it, bring it nearer the cup", ["obj_distance_decrease:cup"]),  # it went FURTHER
    ("slowr down a bit", ["speed_decrease"]),  # the typo made "slower down": it also moved down
    ("straight-up way too slow", ["speed_increase"]),  # frankly, not a height
    ("go straight up", ["z_cart_increase"]),
])
def test_what_set_five_showed(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["feeling kind of low today", "the lift looks fine to me", "drop looks ok to me"])
def test_states_and_praise_move_nothing(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


@pytest.mark.parametrize(("line", "want"), [
    # a minimum kept "off" a thing ("keep at least 6 inches off the jug" moved 15 cm CLOSER: "at" read as a place)
    ("keep at least 10 cm off the bowl", ["obj_distance_increase:bowl"]),
    ("stay a minimum of 4 inches off the cup", ["obj_distance_increase:cup"]),
    ("a third slower near the cup", ["obj_speed_decrease:cup"]),  # no "third slower" thing is near the cup
])
def test_minimums_off_a_thing_and_fractions(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, r.notes
    if "least" in line or "minimum" in line:
        assert r.features[0].min_distance is not None
