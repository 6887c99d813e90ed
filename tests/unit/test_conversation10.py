"""Conversation mends of 2026-12-17 (session 10), from the review of round 9's conversation
code and the lead's probes:

- "undo the further one" / "undo the nearer one" found no change (a distance change's label
  says "closest approach", not the way), and "only the speed part" named no part: undo by name
  and "only the X part" now test the word against the change's own descriptions
  (`dialogue/way_words.py`, one map for both);
- "in mm" re-read the numbers printed in the last label; it now measures the last change
  (before vs after) in the unit asked;
- a line that answers no open question skipped the conversation's readers: "what have you
  changed so far?" while "which object?" was open asked "which object?" again;
- "how far have we come so far", "recap please", "what's different now?" were read as
  corrections.

Real model, shipped templates, measured on the trajectory."""

from __future__ import annotations

import numpy as np
import pytest


def _closest(s, name, snapshot=None):
    from extract_chat.deformation.distance import surface_gap

    traj = (snapshot or s.current).trajectory
    return surface_gap(traj.positions, s.scene.find_object(name))


@pytest.mark.parametrize("named", ["further", "farther", "away"])
def test_undo_a_distance_change_named_by_its_way(new_session, named):
    s = new_session()
    assert s.handle("further from the cup").kind == "applied"
    r = s.handle(f"undo the {named} one")
    assert r.kind == "applied" and "Undone" in r.text, r.text
    assert s.cursor == 0


def test_undo_the_nearer_one_under_a_newer_change_explains_and_moves_nothing(new_session):
    s = new_session()
    assert s.handle("closer to the bowl").kind == "applied"
    assert s.handle("go up 2 cm").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle("undo the nearer one")
    assert r.kind == "info" and "undo the last 2" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)


@pytest.mark.parametrize("line", ["only the speed part", "just the speed bit"])
def test_only_the_speed_part_of_a_compound(new_session, line):
    s = new_session()
    assert s.handle("up and faster").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "keeps only" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == ["speed_increase"]
    assert s.cursor == 1


def test_up_is_not_found_in_cup(new_session):
    """Whole words: "undo the up one" must not pick a change whose words only contain 'cup'."""
    s = new_session()
    assert s.handle("go up 2 cm").kind == "applied"
    assert s.handle("further from the cup").kind == "applied"
    r = s.handle("undo the up one")
    assert r.kind == "info" and "undo the last 2" in r.text, r.text


def test_the_unit_answer_is_measured_on_the_trajectory(new_session):
    s = new_session()
    assert s.handle("further from the cup").kind == "applied"
    before, after = _closest(s, "cup", s.history[0]), _closest(s, "cup")
    r = s.handle("in mm")
    assert r.kind == "info", r.text
    assert f"closest approach to the cup {before * 1000:.0f} mm -> {after * 1000:.0f} mm" in r.text, r.text
    assert "bowl" not in r.text  # only the object the change names


def test_the_unit_answer_of_a_cartesian_move(new_session):
    s = new_session()
    assert s.handle("up 3 cm").kind == "applied"
    r = s.handle("in inches please")
    assert r.kind == "info" and "up 1.2 in" in r.text, r.text


@pytest.mark.parametrize("question", ["what have you changed so far?", "how fast is it now?", "undo both"])
def test_an_open_question_does_not_swallow_a_question_about_the_motion(new_session, question):
    s = new_session()
    assert s.handle("faster").kind == "applied"
    assert s.handle("down 2 cm").kind == "applied"
    assert s.handle("closer").kind == "question"  # which object?
    before = s.current.trajectory.positions.copy()
    r = s.handle(question)
    assert "Relative to which object" not in r.text, r.text
    if question == "undo both":
        assert r.kind == "applied" and s.cursor == 0, r.text
    else:
        assert r.kind == "info" and "Compared with the scene's own motion" in r.text, r.text
        assert np.array_equal(s.current.trajectory.positions, before)


@pytest.mark.parametrize("question", ["how far have we come so far", "recap please", "can you summarise the changes",
                                      "what's different now?", "what did we change"])
def test_more_ways_to_ask_for_the_changes_so_far(new_session, question):
    s = new_session()
    assert s.handle("left 3 cm").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(question)
    assert r.kind == "info" and "Compared with the scene's own motion" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)


# --- the lead's probe of 30 fresh conversations (notes/probes10/convs10.txt; first run kept in
# convs10.first.txt, on main 71060a4) ---------------------------------------------------------

def _speed_scale(s):
    from extract_chat.dialogue.speed_reset import speed_scale

    return speed_scale(s.initial.trajectory, s.current.trajectory)


@pytest.mark.parametrize("line", ["actually no go down instead", "oh no wait go down instead", "hmm no, down instead"])
def test_discourse_words_before_a_replacement_are_no_negation(new_session, line):
    """"actually no go down instead" kept "no go down" (= don't go down = up, the change in
    effect) and asked."""
    s = new_session()
    assert s.handle("go up").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "replaces" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == ["z_cart_decrease"]
    assert s.cursor == 1


@pytest.mark.parametrize("line", ["ok thats plenty", "thanks that fixed it", "that did the trick", "sorted, cheers"])
def test_more_acknowledgements(new_session, line):
    s = new_session()
    assert s.handle("a touch higher").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(line)
    assert r.kind == "info" and r.text.startswith("Good."), r.text
    assert np.array_equal(s.current.trajectory.positions, before)


@pytest.mark.parametrize("line", ["ok go back to normal speed", "original speed please", "reset the speed",
                                  "put it back to the original speed"])
def test_back_to_the_original_speed_is_one_measured_change(new_session, line):
    s = new_session()
    assert s.handle("slow it down").kind == "applied"
    assert s.handle("even slower").kind == "applied"
    low, high = _speed_scale(s)
    assert high < 0.9  # slowed down
    r = s.handle(line)
    assert r.kind == "applied" and "sets the speed back" in r.text, r.text
    low, high = _speed_scale(s)
    assert abs(low - 1.0) < 0.01 and abs(high - 1.0) < 0.01
    assert s.handle("undo").kind == "applied"
    assert _speed_scale(s)[1] < 0.9


def test_back_to_normal_speed_with_nothing_changed_moves_nothing(new_session):
    s = new_session()
    assert s.handle("up 2 cm").kind == "applied"
    r = s.handle("back to normal speed")
    assert r.kind == "info" and "already moves at the scene's own speed" in r.text, r.text
    assert s.cursor == 1


def test_back_to_normal_speed_after_a_local_change_says_why_not(new_session):
    s = new_session()
    assert s.handle("slow near the jug").kind == "applied"
    r = s.handle("back to normal speed")
    assert r.kind == "info" and "differs along the path" in r.text, r.text
    assert s.cursor == 1


@pytest.mark.parametrize("question", ["is that back to normal", "is it the original speed now", "which way is it now"])
def test_is_it_back_to_normal_is_a_question(new_session, question):
    s = new_session()
    assert s.handle("half speed").kind == "applied"
    r = s.handle(question)
    assert r.kind == "info" and "Compared with the scene's own motion" in r.text, r.text
    assert s.cursor == 1


# --- probes 10b (feeding) and 10c (demo): notes/probes10/convs10b.txt, convs10c.txt ---------------

@pytest.mark.parametrize("line, feature", [("scoop less", "bitesize_decrease"), ("scoop a bit more", "bitesize_increase"),
                                           ("it should scoop a little less", "bitesize_decrease")])
def test_scoop_more_or_less_is_the_bite_size(new_session, line, feature):
    """"scoop less" asked scoop less / scoop more / slower on the feeding scene."""
    s = new_session("feeding.json")
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == [feature]


def test_an_answer_to_opposite_parts_is_never_offered_for_learning(new_session):
    """"go left then right" asked which; "ok just left" applied it AND offered to learn
    "go left then right" as "move left"."""
    s = new_session()
    assert s.handle("go left then right").kind == "question"
    r = s.handle("ok just left")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["y_cart_decrease"], r.text
    assert "remember" not in r.text


@pytest.mark.parametrize("first, line, keeps", [("it's too fast and too high", "only the height", "z_cart_decrease"),
                                                ("up and left", "just the sideways part", "y_cart_decrease"),
                                                ("faster and closer to the cup", "only the distance part",
                                                 "obj_distance_decrease:cup")])
def test_only_a_dimension_of_a_compound(new_session, first, line, keeps):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "keeps only" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == [keeps]
    assert s.cursor == 1


@pytest.mark.parametrize("first, answer, feature", [
    ("further from the glass", "the cup then", "obj_distance_increase:cup"),
    ("slow down near the kettle", "ok the water jug", "obj_speed_decrease:water jug"),
    ("closer to the plate", "i meant the bowl", "obj_distance_decrease:bowl")])
def test_an_object_named_after_an_absent_one_was_refused(new_session, first, answer, feature):
    s = new_session()
    r = s.handle(first)
    assert r.kind == "refused" and "There is no" in r.text, r.text
    r = s.handle(answer)
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == [feature]
    assert r.turn["utterance"] == answer  # the log keeps what was typed


def test_an_object_alone_with_no_refusal_before_still_asks(new_session):
    s = new_session()
    assert s.handle("go up").kind == "applied"
    r = s.handle("the cup")
    assert r.kind == "question", r.text
    assert s.cursor == 1


# --- probe 10d: the assistant's own questions answered in a word (notes/probes10/convs10d.txt) ---

@pytest.mark.parametrize("answer, obj", [("the one on the left", "cup"), ("the one at the back", "apple"),
                                         ("the left one", "cup")])
def test_which_object_answered_by_its_place(new_session, answer, obj):
    """"closer" "the one on the left" asked move left / right / forward, and "ok" then
    applied "move left" and offered to learn "the one on the left" as it."""
    s = new_session()
    assert s.handle("closer").kind == "question"
    r = s.handle(answer)
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == [f"obj_distance_decrease:{obj}"]
    assert "remember" not in r.text


@pytest.mark.parametrize("first, line, expect", [("slower", "near the cup only", "obj_speed_decrease:cup"),
                                                 ("faster", "just when passing the water jug", "obj_speed_increase:water jug"),
                                                 ("slow down", "i meant only around the bowl", "obj_speed_decrease:bowl")])
def test_only_near_an_object_makes_a_speed_change_local(new_session, first, line, expect):
    """"near the cup only" after "slower" moved the path CLOSER to the cup."""
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "limits" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == [expect]
    assert s.cursor == 1  # instead of the change of the whole motion


def test_only_near_an_object_after_a_move_up_says_it_cannot(new_session):
    s = new_session()
    assert s.handle("go up 3 cm").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle("i mean only near the bowl")
    assert r.kind == "info" and "can't limit" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)


def test_yes_to_which_unit_without_a_suggestion_asks_again(new_session):
    s = new_session()
    assert s.handle("up 3").kind == "question"
    r = s.handle("yes")
    assert r.kind == "question" and "Which unit" in r.text, r.text
    r = s.handle("cm")
    assert r.kind == "applied" and "3.0 cm" in r.text, r.text


@pytest.mark.parametrize("question", ["is that enough", "is it far enough now?", "is that better"])
def test_is_that_enough_is_answered_with_what_changed(new_session, question):
    """"is that enough" after "at least 20 cm from the bowl" was taken for an acknowledgement."""
    s = new_session()
    assert s.handle("at least 20 cm from the bowl").kind == "applied"
    r = s.handle(question)
    assert r.kind == "info" and "Compared with the scene's own motion" in r.text, r.text


# --- probe 10f (notes/probes10/convs10f.txt) ---------------------------------------------------

@pytest.mark.parametrize("line", ["as close as you can", "as close as possible"])
def test_as_close_as_you_can_keeps_the_last_object(new_session, line):
    s = new_session()
    assert s.handle("closer to the jug").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == ["obj_distance_decrease:water jug"]


@pytest.mark.parametrize("line", ["back up by 1 inch", "back up 2 cm"])
def test_back_up_with_an_amount_after_going_down_asks(new_session, line):
    """"back up by 1 inch" after "down by 1 inch" moved BACK 2.5 cm (plain "back up" asked)."""
    s = new_session()
    assert s.handle("down by 1 inch").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(line)
    assert r.kind == "question" and "move up or" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)
    r = s.handle("1")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["z_cart_increase"], r.text
    assert r.turn["features"][0]["amount"] is not None  # the amount said is kept


@pytest.mark.parametrize("line", ["hmm not sure", "um i dont know", "let me see"])
def test_hesitation_is_no_request_and_keeps_an_open_question(new_session, line):
    s = new_session()
    assert s.handle("higher").kind == "applied"
    r = s.handle(line)
    assert r.kind == "info" and r.text.startswith("Take your time"), r.text
    assert s.handle("closer").kind == "question"
    r = s.handle(line)
    assert r.kind == "question" and "Relative to which object" in r.text, r.text
    r = s.handle("2")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["obj_distance_decrease:bowl"], r.text


@pytest.mark.parametrize("first, line", [("slower", "i said slower"), ("up", "no, i said up"),
                                         ("left", "i told you left")])
def test_insisting_on_the_change_in_effect_is_more_of_it(new_session, first, line):
    s = new_session()
    first_reply = s.handle(first)
    assert first_reply.kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "insists" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == [f["id"] for f in first_reply.turn["features"]]
    assert s.cursor == 2


# --- probe 10h: out-of-scope first, then what can be done (notes/probes10/convs10h.txt) -----------

@pytest.mark.parametrize("first, line, obj", [("avoid the jug", "more from the jug", "water jug"),
                                              ("avoid the bowl, and also avoid the jug", "more from the jug", "water jug"),
                                              ("keep away from the bowl and the cup", "a bit more from the bowl", "bowl")])
def test_more_from_a_named_object_repeats_that_part(new_session, first, line, obj):
    """"more from the jug" after keeping away from the jug (alone or in a compound) asked
    closer / further / faster near the jug."""
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "repeats the" in r.text, r.text
    assert [f["id"] for f in r.turn["features"]] == [f"obj_distance_increase:{obj}"]
