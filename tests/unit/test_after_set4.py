"""Classes the fourth blind report set showed wrong after its single run (so that set is
tuning data now); each test uses wordings of my own, not the set's lines."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    # "to" typed for "too" before a degree word (the complaint was lost: it moved CLOSER)
    ("its to close to the bowl", ["obj_distance_increase:bowl"]),
    ("it's way to fast", ["speed_decrease"]),
    ("this is to slow", ["speed_increase"]),
    ("is there any way to slow it down?", ["speed_decrease"]),  # a way to do it, not "way too slow"
    # a whole-motion subject of a complaint ("feels rushed" went faster)
    ("the whole run feels rushed", ["speed_decrease"]),
    ("the entire movement is too slow", ["speed_increase"]),
    # the speed said to be too high: speed, not height (it moved lower)
    ("the pace is a bit too high", ["speed_decrease"]),
    ("speed is way too low", ["speed_increase"]),
    # a preface before a colon: the words after it say what to change
    ("right, so: further from the apple", ["obj_distance_increase:apple"]),
    ("back to work: a little higher", ["z_cart_increase"]),
    ("quickly now: move left", ["y_cart_decrease"]),
])
def test_what_set_four_showed(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["back to it, thanks", "ok back to work", "you have every right to be cross lol",
                                  "the lower shelf is a mess, ignore me"])
def test_asides_and_idioms_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, (line, ids(r))


@pytest.mark.parametrize(("line", "want"), [("go to the cup", ["obj_distance_decrease:cup"]),
                                            ("lol go higher", ["z_cart_increase"]),
                                            ("move back", ["x_cart_decrease"])])
def test_what_must_stay(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want
