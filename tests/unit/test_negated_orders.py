"""A negated order holding an idiom is not done as said (the invariance check's negations).

"don't hurry it along" went FASTER and "never give the bowl a wide berth" further from the
bowl: a direction word after "don't" is flipped, but an idiom keeps its way inside, so the
negation was lost. Such a line now asks. Our own wordings, real model."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "not_this"), [
    ("don't hurry it along", "speed_increase"),
    ("please don't hurry it up so much", "speed_increase"),
    ("never give the jug a wide berth", "obj_distance_increase:water jug"),
    ("do not give it some welly", "speed_increase"),
    ("no need to give the cup such a wide berth", "obj_distance_increase:cup"),
    ("don't take it easy near the apple", "obj_speed_decrease:apple"),
])
def test_a_negated_idiom_is_not_done_as_said(matcher, kitchen, line, not_this):
    r = matcher.match(line, kitchen)
    assert not_this not in ids(r), r.notes


@pytest.mark.parametrize(("line", "want"), [
    ("don't be so slow", ["speed_increase"]),  # a complaint said as an order
    ("don't go so fast", ["speed_decrease"]),
    ("don't hit the bowl", ["obj_distance_increase:bowl"]),  # contact is unwanted, said or negated
    ("don't get too close to the cup", ["obj_distance_increase:cup"]),
    ("don't go faster", ["speed_decrease"]),
])
def test_negations_that_say_which_way_still_act(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("please speed: lower", ["speed_decrease"]),  # the label was read only at the line's start: it went down
    ("height: up a bit now", ["z_cart_increase"]),
    ("speed: higher, ok?", ["speed_increase"]),
])
def test_a_label_note_wrapped_in_a_request(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want
