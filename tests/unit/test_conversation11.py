"""Conversation mends of 2026-12-17 (session 11), from the lead's probe of 42 fresh
conversations (notes/probes11/convs11.txt and convs11_feed.txt; first run kept in the
*.first.txt files, on main f79a130). Each case below went wrong there:

- "too fast, go half way back" after "twice as fast" moved the arm BACK 10.5 cm and slowed it
  (the take-back only knew "too much / too far" before "half way back");
- "stop thats close enough" asked "relative to which object?", and "perfect leave it there"
  was refused as putting an object down: both keep the motion as it is;
- "now the bowl" after "closer to the cup" was refused as a pick-and-place; "not the bowl, the
  cup" after "further from the bowl" asked which change for the bowl;
- "actually everywhere" after "slower near the cup" and "even more there" after "slow down
  around the apple" were refused; "somewhere in between" refused;
- "by how much", "how far left is it now", "is it going to hit the cup", "is that the max"
  were refused as remarks about the scene;
- "closer still" at the cup's clearance headlined "5.5 cm -> 5.5 cm" although the path near
  the cup came closer by up to 5 cm.

Real model, shipped templates, effects measured on the trajectory."""

from __future__ import annotations

import numpy as np
import pytest


def _speed_scale(s):
    from extract_chat.dialogue.speed_reset import speed_scale

    return speed_scale(s.initial.trajectory, s.current.trajectory)


def _ids(reply):
    return [f["id"] for f in reply.turn.get("features") or []]


def test_half_way_back_after_a_speed_complaint_takes_back_half_and_never_moves_back(new_session):
    s = new_session()
    assert s.handle("twice as fast").kind == "applied"
    start = s.current.trajectory.positions.copy()
    r = s.handle("too fast, go half way back")
    assert r.kind == "applied", r.text
    assert "x_cart_decrease" not in _ids(r), r.text
    np.testing.assert_allclose(s.current.trajectory.positions, start, atol=1e-9)  # the path itself unchanged
    low, high = _speed_scale(s)
    assert 1.2 < low <= high < 1.8, (low, high)  # between the original speed and twice it
    assert s.cursor == 1  # instead of the change, not on top of it


@pytest.mark.parametrize("line", ["somewhere in between", "meet in the middle", "halfway between the two"])
def test_in_between_takes_back_half_of_the_last_change(new_session, line):
    s = new_session()
    assert s.handle("up 4 cm").kind == "applied"
    z0 = s.initial.trajectory.positions[:, 2].max()
    r = s.handle(line)
    assert r.kind == "applied", r.text
    rise = s.current.trajectory.positions[:, 2].max() - z0
    assert 0.015 < rise < 0.025, rise
    assert s.cursor == 1


@pytest.mark.parametrize("line", ["stop thats close enough", "ok stop, that's far enough", "perfect leave it there",
                                  "leave it like that", "great, keep it like that", "leave it as it is thanks"])
def test_keep_it_as_it_is_moves_nothing(new_session, line):
    s = new_session()
    assert s.handle("closer to the cup").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(line)
    assert r.kind == "info", r.text
    assert "can't" not in r.text and "?" not in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)
    assert s.cursor == 1


@pytest.mark.parametrize("line", ["now the bowl", "the bowl now", "now for the bowl"])
def test_now_the_other_object_does_the_same_for_it(new_session, line):
    s = new_session()
    assert s.handle("closer to the cup").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _ids(r) == ["obj_distance_decrease:bowl"], r.text


@pytest.mark.parametrize("line", ["not the bowl, the cup", "no not the bowl the cup", "not the bowl but the cup"])
def test_not_this_object_but_that_one_replaces_the_change(new_session, line):
    s = new_session()
    assert s.handle("further from the bowl").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _ids(r) == ["obj_distance_increase:cup"], r.text
    assert s.cursor == 1  # instead of the bowl change


@pytest.mark.parametrize("line", ["actually everywhere", "everywhere", "no, the whole way", "all the way along"])
def test_a_local_speed_change_made_global(new_session, line):
    s = new_session()
    assert s.handle("slower near the cup").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _ids(r) == ["speed_decrease"], r.text
    low, high = _speed_scale(s)
    assert high < 0.9 and high - low < 0.02, (low, high)
    assert s.cursor == 1


def test_everywhere_after_a_global_change_changes_nothing(new_session):
    s = new_session()
    assert s.handle("go up").kind == "applied"
    before = s.current.trajectory.positions.copy()
    s.handle("everywhere")
    assert np.array_equal(s.current.trajectory.positions, before)
    assert s.cursor == 1


def test_even_more_there_repeats_a_local_change(new_session):
    s = new_session()
    assert s.handle("slow down around the apple").kind == "applied"
    r = s.handle("even more there")
    assert r.kind == "applied", r.text
    assert _ids(r) == ["obj_speed_decrease:apple"], r.text
    assert s.cursor == 2


@pytest.mark.parametrize("first,line,word", [
    ("lower", "by how much", "Down"),
    ("more to the left", "how far left is it now", "left"),
    ("further away from the apple", "is that the max", "apple"),
    ("further from the cup", "is that as far as it goes", "cup"),
])
def test_questions_about_the_change_are_answered(new_session, first, line, word):
    s = new_session()
    assert s.handle(first).kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(line)
    assert r.kind == "info", r.text
    assert word.lower() in r.text.lower(), r.text
    assert np.array_equal(s.current.trajectory.positions, before)


@pytest.mark.parametrize("line", ["is it going to hit the cup", "is it gonna hit the bowl?", "are we going to knock the jug"])
def test_will_it_hit_questions_are_answered_with_the_approaches(new_session, line):
    s = new_session()
    r = s.handle(line)
    assert r.kind == "info" and "Closest approach" in r.text, r.text


def test_a_held_closest_approach_says_what_moved(new_session):
    """"closer still" at the cup's clearance headlined "5.5 cm -> 5.5 cm", as if nothing had
    moved; the path around the closest point did come closer (measured here), so the headline
    says the closest approach stays and by how much the path near it moved."""
    s = new_session()
    for line in ("closer to the cup", "closer"):
        assert s.handle(line).kind == "applied"
    cup = s.scene.find_object("cup")
    before = np.linalg.norm(s.current.trajectory.positions - cup.position, axis=1)
    r = s.handle("closer still")
    after = np.linalg.norm(s.current.trajectory.positions - cup.position, axis=1)
    assert r.kind == "applied", r.text
    assert "stays 5.5 cm" in r.text and "comes closer by up to" in r.text, r.text
    said = float(r.text.split("comes closer by up to ")[1].split(" cm")[0]) / 100
    assert abs(said - float(np.max(before - after))) < 0.001


# --- the second probe list (notes/probes11/convs11b.txt, first run on fc46544) -------------

@pytest.mark.parametrize("line", ["is it faster now", "is it slower now?", "is it any faster"])
def test_is_it_faster_now_is_answered(new_session, line):
    s = new_session()
    assert s.handle("make it faster").kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and "speed x1.50" in r.text, r.text


def test_only_the_cup_one_after_two_local_changes_never_doubles_it(new_session):
    """It applied "slower near the cup" a second time (slower than asked)."""
    s = new_session()
    assert s.handle("slower near the bowl").kind == "applied"
    assert s.handle("and slower near the cup").kind == "applied"
    before = s.current.trajectory.copy() if hasattr(s.current.trajectory, "copy") else s.current.trajectory
    r = s.handle("now only the cup one")
    assert r.kind == "info", r.text
    assert "undo" in r.text, r.text
    assert s.cursor == 2
    assert np.array_equal(s.current.trajectory.positions, before.positions)


@pytest.mark.parametrize("line", ["no, undo one", "undo one", "undo 1", "undo just one"])
def test_undo_one(new_session, line):
    s = new_session()
    assert s.handle("left").kind == "applied"
    assert s.handle("left").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "Undone" in r.text, r.text
    assert s.cursor == 1


@pytest.mark.parametrize("line", ["maybe a bit more", "perhaps a little more", "probably a bit more"])
def test_a_hedged_more_repeats(new_session, line):
    s = new_session()
    assert s.handle("speed up").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "repeats" in r.text, r.text
    assert _ids(r) == ["speed_increase"]


@pytest.mark.parametrize("line", ["by 10 cm", "10 cm", "by 10 cm please"])
def test_by_a_length_after_a_change_with_none_sets_its_amount(new_session, line):
    s = new_session()
    assert s.handle("keep away from the cup").kind == "applied"
    r = s.handle(line)
    if line == "10 cm":  # a length alone could be more or instead: asked, as before
        assert r.kind == "question", r.text
        return
    assert r.kind == "applied", r.text
    assert _ids(r) == ["obj_distance_increase:cup"], r.text
    assert s.cursor == 1  # instead of the change without an amount


@pytest.mark.parametrize("line", ["ok now its fine", "its fine now", "thats fine now thanks", "ok its good now"])
def test_its_fine_now_is_an_acknowledgement(new_session, line):
    s = new_session()
    assert s.handle("down").kind == "applied"
    assert s.handle("too far").kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and "Good" in r.text, r.text


@pytest.mark.parametrize("line", ["thats not what i meant", "that's not what I wanted", "no that's wrong",
                                  "not what i asked for"])
def test_not_what_i_meant_takes_the_change_back_and_asks_again(new_session, line):
    s = new_session()
    assert s.handle("up").kind == "applied"
    r = s.handle(line)
    assert s.cursor == 0, r.text
    assert "redo" in r.text.lower() and "?" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, s.initial.trajectory.positions)


def test_one_less_after_a_distance_amount_carries_its_unit(new_session):
    s = new_session()
    assert s.handle("move away from the cup").kind == "applied"
    assert s.handle("2 more cm").kind == "applied"
    r = s.handle("1 less")
    assert r.kind in ("applied", "question"), r.text
    if r.kind == "question":  # asking the unit is honest; asking down / closer / left is not
        assert "unit" in r.text.lower() or "cm" in r.text, r.text
    else:
        assert _ids(r) == ["obj_distance_increase:cup"], r.text


# --- the third probe list (notes/probes11/convs11c.txt, first run on ac01ba0) --------------

def test_same_speed_as_before_sets_the_original_speed(new_session):
    s = new_session()
    assert s.handle("slower").kind == "applied"
    r = s.handle("same speed as before")
    assert r.kind == "applied", r.text
    low, high = _speed_scale(s)
    assert abs(low - 1) < 0.02 and abs(high - 1) < 0.02, (low, high)


@pytest.mark.parametrize("line", ["how many changes so far", "how many changes have you made"])
def test_how_many_changes_is_answered(new_session, line):
    s = new_session()
    for first in ("down", "up", "down"):
        assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and "3 changes in effect" in r.text, r.text


def test_a_bit_less_close_after_moving_away_goes_on(new_session):
    s = new_session()
    assert s.handle("closer to the apple").kind == "applied"
    assert s.handle("thats too close").kind == "applied"
    r = s.handle("a bit less close")
    assert r.kind == "applied" and _ids(r) == ["obj_distance_increase:apple"], r.text


def test_is_it_back_to_where_it_was_is_answered(new_session):
    s = new_session()
    assert s.handle("left 2 cm").kind == "applied"
    assert s.handle("right 2 cm").kind == "applied"
    r = s.handle("is it back to where it was")
    assert r.kind == "info" and "Compared with the scene's own motion" in r.text, r.text


@pytest.mark.parametrize("line", ["a tad", "just a bit", "only a little", "slightly"])
def test_a_bare_intensity_after_a_change_makes_it_that_small(new_session, line):
    """"speed it up" then "a tad": the change said in two messages, a small one (it was
    refused); never more than the change it qualifies."""
    s = new_session()
    assert s.handle("speed it up").kind == "applied"
    full = _speed_scale(s)[0]
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _ids(r) == ["speed_increase"]
    low, high = _speed_scale(s)
    assert 1.0 < low <= high < full, (low, full)
    assert s.cursor == 1


@pytest.mark.parametrize("line,name", [("higher near the apple", "apple"), ("go 5 cm higher near the cup", "cup"),
                                       ("lift it over the bowl", "bowl")])
def test_a_move_said_with_a_place_says_it_moves_the_whole_path(new_session, line, name):
    """"higher near the apple" moved the whole path up with no word about the place: half of the
    line done in silence. The move stays (the data read it so), and the reply says what it did."""
    s = new_session()
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert f"moves the whole path, not only near the {name}" in r.text, r.text
    assert any("whole path" in n for n in r.turn["notes"])


@pytest.mark.parametrize("line", ["up", "up and slower near the bowl", "further from the cup"])
def test_no_whole_path_note_without_a_place_for_the_move(new_session, line):
    s = new_session()
    r = s.handle(line)
    assert r.kind == "applied" and "whole path" not in r.text, r.text


@pytest.mark.parametrize("line,then,expect", [("closer to it", "the bowl", "obj_distance_decrease:bowl"),
                                              ("further from it", "2", "obj_distance_increase:bowl")])
def test_an_object_pronoun_with_nothing_named_asks_which_object(new_session, line, then, expect):
    """It was refused as not a motion correction ("closer" alone asked which object)."""
    s = new_session()
    r = s.handle(line)
    assert r.kind == "question" and "which object" in r.text.lower(), r.text
    assert r.turn["utterance"] == line
    r = s.handle(then)
    assert r.kind == "applied" and _ids(r) == [expect], r.text


# --- the fourth probe list (notes/probes11/convs11d.txt, first run on 5d4356e) -------------

def test_no_faster_there_after_a_local_slow_down_never_slows_again(new_session):
    """It applied "slower near the water jug" a second time."""
    s = new_session()
    assert s.handle("slower near the jug").kind == "applied"
    before = s.current.trajectory
    r = s.handle("no faster there")
    assert r.kind == "question", r.text
    assert s.cursor == 1
    assert s.current.trajectory is before


@pytest.mark.parametrize("line", ["whats changed", "what's changed?", "what has changed"])
def test_whats_changed_is_answered(new_session, line):
    s = new_session()
    assert s.handle("up").kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and "up 7.0 cm" in r.text.lower(), r.text


@pytest.mark.parametrize("line", ["what objects are there", "which objects do you know", "what's in the scene?",
                                  "where is the cup", "where's the water jug?"])
def test_questions_about_the_scene_objects_are_answered(new_session, line):
    s = new_session()
    r = s.handle(line)
    assert r.kind == "info", r.text
    for name in (["cup", "bowl", "water jug", "apple"] if "where" not in line else [line.split("the ")[-1].strip("?")]):
        assert name in r.text, r.text
    assert s.cursor == 0


@pytest.mark.parametrize("line", ["wait which cup", "which cup?", "which bowl do you mean"])
def test_which_object_when_there_is_one_says_so(new_session, line):
    s = new_session()
    assert s.handle("closer to the cup").kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and "only one" in r.text, r.text
    assert s.cursor == 1
