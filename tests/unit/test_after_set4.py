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


@pytest.mark.parametrize(("line", "factor"), [("cut the speed in half", 0.5), ("reduce the pace by half", 0.5),
                                              ("slow the whole thing down by half", 0.5)])
def test_halving_the_speed_keeps_its_factor(matcher, kitchen, line, factor):
    r = matcher.match(line, kitchen)
    assert [(f.feature.id, f.factor) for f in r.features] == [("speed_decrease", factor)]


@pytest.mark.parametrize("line", ["slow the arm down a bit", "slow the robot down"])
def test_slowing_a_thing_down_is_no_move_down(matcher, kitchen, line):
    assert ids(matcher.match(line, kitchen)) == ["speed_decrease"]


def test_starting_higher_by_an_amount_moves_the_start_point(matcher, kitchen):
    r = matcher.match("start 3 cm lower", kitchen)
    assert r.needs_clarification and r.reason == "unsupported" and not r.features


@pytest.mark.parametrize(("line", "cm"), [("make it 3 cm more", 3.0), ("2 cm more than that", 2.0)])
def test_a_follow_up_in_a_frame(new_session, line, cm):
    s = new_session()
    s.handle("go 4 cm higher")
    z = s.current.trajectory.positions[-2, 2]
    reply = s.handle(line)
    assert reply.kind == "applied", reply.text
    assert (s.current.trajectory.positions[-2, 2] - z) * 100 == pytest.approx(cm, abs=0.05)


@pytest.mark.parametrize("line", ["don't go full throttle", "no need to floor it", "never put your foot down"])
def test_a_negated_flat_out_idiom_asks_instead_of_speeding_up(matcher, kitchen, line):
    """"no need to go full throttle" went faster (the idiom's meaning is not flipped by a
    negation before it): the worst kind of failure, so it asks."""
    r = matcher.match(line, kitchen)
    assert "speed_increase" not in ids(r), ids(r)


@pytest.mark.parametrize(("line", "want"), [("go full throttle", ["speed_increase"]),
                                            ("we haven't got all day", ["speed_increase"])])
def test_idioms_that_must_stay(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want
