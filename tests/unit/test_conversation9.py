"""Follow-ups from the lead's conversation probe of 2026-12-17 02:00 (30 conversations written
before any fix, `notes/probes9/convs9.txt`; its first run in `convs9.first.txt`), each tested
with wordings beyond the probe's:

- "too much, go halfway back" took half back AND moved the path back ("back" read as depth);
- "not that close" after "closer to the bowl" was refused; "still too close" right after a
  change of distance to the bowl asked which object;
- "woah too much" asked slower / faster / back; "mroe", "agian", "undp" were refused;
- "thats close enough", "hi", "hmm" were refused as out of scope;
- "how fast is it now?" got the safety answer, which gives no speed; "how far is that now" and
  "what have you changed so far?" were refused or asked which object ("so far" as a distance);
- "can you undo both" was refused; "undo the left one" asked which way to move;
- "sorry i meant right" after "left 5 cm" moved right 7 cm (the default), not 5;
- "more" when the start pins the closest approach said "18.0 cm -> 18.0 cm" and nothing else.

Real model, the shipped templates, measured on the trajectory."""

from __future__ import annotations

import numpy as np
import pytest


def _positions(s):
    return s.current.trajectory.positions.copy()


def _closest(s, name):
    obj = s.scene.find_object(name)
    pts = s.current.trajectory.positions
    return float(np.min(np.linalg.norm(pts - np.asarray(obj.position), axis=1)))


def _mean_x(s):
    return float(np.mean(s.current.trajectory.positions[:, 0]))


@pytest.mark.parametrize("line", ["too much, go halfway back", "go back halfway", "whoa, too far, halfway back",
                                  "bring it halfway back", "overshot, half way back please"])
def test_halfway_back_takes_half_of_the_change_back_and_never_moves_back(new_session, line):
    s = new_session()
    assert s.handle("keep further from the bowl").kind == "applied"
    full = _closest(s, "bowl")
    start = s.initial.trajectory.positions
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert all(f["id"].startswith("obj_distance_increase") for f in r.turn["features"]), r.turn["features"]
    now = _closest(s, "bowl")
    initial = float(np.min(np.linalg.norm(start - np.asarray(s.scene.find_object("bowl").position), axis=1)))
    assert initial < now < full


@pytest.mark.parametrize("change, line, grows", [
    ("closer to the bowl", "not that close", True),
    ("closer to the bowl", "hmm not so close", True),
    ("go closer to the bowl", "ok maybe not that near", True),
])
def test_not_that_close_takes_some_of_the_approach_back(new_session, change, line, grows):
    s = new_session()
    assert s.handle(change).kind == "applied"
    near = _closest(s, "bowl")
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert "takes some back" in r.text
    assert (_closest(s, "bowl") > near) == grows


@pytest.mark.parametrize("change, line, axis, sign", [
    ("higher", "not that high", 2, +1), ("go up", "hmm not so high", 2, +1), ("lower", "not that low", 2, -1)])
def test_not_that_high_keeps_half_of_the_move(new_session, change, line, axis, sign):
    s = new_session()
    assert s.handle(change).kind == "applied"
    full = float(np.max(sign * (_positions(s) - s.initial.trajectory.positions)[:, axis]))
    r = s.handle(line)
    assert r.kind == "applied", r.text
    half = float(np.max(sign * (_positions(s) - s.initial.trajectory.positions)[:, axis]))
    assert 0.3 * full < half < 0.7 * full


def test_a_bare_close_without_too_is_not_given_the_last_object(new_session):
    """"still a bit close" reads as "closer" to the matcher once an object is put after it; only
    "too close" is put with the last change's object. Without it the line asks (never closer)."""
    s = new_session()
    assert s.handle("keep away from the bowl").kind == "applied"
    before = _closest(s, "bowl")
    s.handle("hmm still a bit close")
    assert _closest(s, "bowl") >= before - 1e-6


def test_not_that_fast_after_slowing_is_read_on_its_own(new_session):
    """The adjective must be the way the last change went: "not that fast" after "slower" is no
    take-back of the slowdown (that would speed it up)."""
    s = new_session()
    assert s.handle("slower").kind == "applied"
    r = s.handle("not that fast")
    assert "takes some back" not in r.text


@pytest.mark.parametrize("first, line", [
    ("it's too close to the bowl", "still too close"),
    ("keep away from the bowl", "hmm still too close"),
    ("further from the bowl please", "still way too close"),
])
def test_still_too_close_uses_the_object_of_the_last_change(new_session, first, line):
    s = new_session()
    assert s.handle(first).kind == "applied"
    before = _closest(s, "bowl")
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _closest(s, "bowl") > before + 0.005


@pytest.mark.parametrize("line", ["woah too much", "whoa that's too far", "oops too much", "yikes, too much"])
def test_an_interjection_before_too_much_is_still_a_take_back(new_session, line):
    s = new_session()
    assert s.handle("move away from the cup a lot").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "takes some back" in r.text, r.text


@pytest.mark.parametrize("first, slip, word", [
    ("go up", "mroe", "repeats"), ("go up", "agian", "repeats"), ("slower", "moer", "repeats"),
    ("go left", "undp", "Undone")])
def test_a_slip_in_a_one_word_follow_up_is_read(new_session, first, slip, word):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(slip)
    assert r.kind == "applied" and word in r.text, r.text


@pytest.mark.parametrize("line", ["thats close enough", "far enough thanks", "ok good enough", "that's enough now",
                                  "high enough"])
def test_enough_is_an_acknowledgement(new_session, line):
    s = new_session()
    assert s.handle("closer to the apple").kind == "applied"
    before = _positions(s)
    r = s.handle(line)
    assert r.kind == "info", r.text
    assert np.array_equal(_positions(s), before)


@pytest.mark.parametrize("line", ["not close enough", "not high enough"])
def test_not_enough_is_never_an_acknowledgement(new_session, line):
    s = new_session()
    assert s.handle("closer to the apple" if "close" in line else "higher").kind == "applied"
    assert s.handle(line).kind == "applied"


@pytest.mark.parametrize("line, word", [("hi", "Hello"), ("hello robot", "Hello"), ("good morning", "Hello"),
                                        ("hey there", "Hello"), ("hmm", "Take your time"), ("um", "Take your time"),
                                        ("let me think", "Take your time"), ("one sec", "Take your time")])
def test_greetings_and_thinking_aloud_get_a_friendly_reply(new_session, line, word):
    s = new_session()
    r = s.handle(line)
    assert r.kind == "info" and word in r.text, r.text


@pytest.mark.parametrize("changes, question, expect", [
    (["faster"], "how fast is it now?", "speed x1.50"),
    (["slower", "slower"], "how much slower is it now", "speed x0.44"),
    (["forward 2 cm", "forward 2 cm"], "how far is that now", "forward by up to 4.0 cm"),
    (["up 3 cm"], "so how high is it now", "up by up to 3.0 cm"),
    (["up", "further from the cup"], "what have you changed so far?", "2 changes in effect"),
    (["left 4 cm"], "where are we now?", "left by up to 4.0 cm"),
])
def test_a_question_about_the_changes_so_far_gets_the_totals(new_session, changes, question, expect):
    s = new_session()
    for line in changes:
        assert s.handle(line).kind == "applied", line
    before = _positions(s)
    r = s.handle(question)
    assert r.kind == "info", r.text
    assert expect in r.text, r.text
    assert np.array_equal(_positions(s), before)


def test_a_question_about_progress_before_any_change_says_none_was_made(new_session):
    r = new_session().handle("what have you changed so far")
    assert r.kind == "info" and "Nothing has been changed yet" in r.text


@pytest.mark.parametrize("line, count", [("can you undo both", 2), ("undo the last two", 2), ("undo twice", 2),
                                         ("undo the last 3 changes", 3), ("take back both of them", 2)])
def test_undo_by_count(new_session, line, count):
    s = new_session()
    for change in ("down", "left", "faster"):
        assert s.handle(change).kind == "applied"
    assert s.cursor == 3
    r = s.handle(line)
    assert r.kind == "applied" and r.text.startswith("Undone:"), r.text
    assert s.cursor == 3 - count


def test_undo_more_than_there_is_says_so(new_session):
    s = new_session()
    assert s.handle("up").kind == "applied"
    r = s.handle("undo the last two")
    assert s.cursor == 0 and "only 1" in r.text


@pytest.mark.parametrize("line", ["undo the left one", "undo that left move", "scrap the left change"])
def test_undo_a_named_change_that_is_the_last(new_session, line):
    s = new_session()
    assert s.handle("go up 2 cm").kind == "applied"
    assert s.handle("and left 2 cm").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "left 2.0 cm" in r.text, r.text
    assert s.cursor == 1


def test_undo_a_named_change_under_a_newer_one_explains_and_moves_nothing(new_session):
    s = new_session()
    assert s.handle("go up 2 cm").kind == "applied"
    assert s.handle("and left 2 cm").kind == "applied"
    r = s.handle("undo the up one")
    assert r.kind == "info" and "undo the last 2" in r.text, r.text
    assert s.cursor == 2


@pytest.mark.parametrize("first, again, axis, sign", [
    ("left 5 cm", "sorry i meant right", 1, None), ("up 3 cm", "no, down", 2, -1),
    ("forward 4 cm", "oops i meant back", 0, None)])
def test_the_other_way_said_as_a_correction_keeps_the_amount(new_session, first, again, axis, sign):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(again)
    assert r.kind == "applied", r.text
    assert "by the same amount" in r.text
    amount = float(first.split()[1]) / 100
    moved = float(np.max(np.abs(_positions(s) - s.initial.trajectory.positions)))
    assert abs(moved - amount) < 0.2 * amount


def test_an_amount_said_in_the_correction_wins(new_session):
    s = new_session()
    assert s.handle("left 5 cm").kind == "applied"
    r = s.handle("no, right 2 cm")
    assert "by the same amount" not in r.text
    assert abs(float(np.max(np.abs(_positions(s) - s.initial.trajectory.positions))) - 0.02) < 0.004


@pytest.mark.parametrize("first, again", [("further from the cup by 3 cm", "no i meant closer"),
                                          ("3 cm closer to the bowl", "sorry, further")])
def test_the_other_way_of_a_distance_keeps_the_object(new_session, first, again):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(again)
    assert r.kind == "applied", r.text
    name = "cup" if "cup" in first else "bowl"
    assert all(f["id"].endswith(name) for f in r.turn["features"]), r.turn["features"]


def test_a_push_the_start_pins_says_what_moved_past_the_start(new_session):
    s = new_session()
    assert s.handle("keep further from the cup").kind == "applied"
    r = s.handle("more")
    assert r.kind == "applied"
    assert "past the start, the closest approach goes" in r.text, r.text


# --- the second probe (chat-typed, `notes/probes9/convs9b.txt`, first run on 1708846) ----------


@pytest.mark.parametrize("first, line, way, sign", [
    ("slow down", "actually faster", None, +1), ("left", "hmm no actually right", "right", +1),
    ("higher", "oops lower", "up", -1), ("faster", "sorry slower", None, -1), ("go right", "no left", "right", -1),
    ("down a bit", "no up", "up", +1)])
def test_no_and_the_other_way_without_a_comma_replaces_the_change(new_session, first, line, way, sign):
    """"no faster" after a slowdown went SLOWER and "hmm no actually right" after "left" went LEFT
    again ("no right" read as "not right"): the worst kind of failure."""
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "replaces" in r.text, r.text
    if way is None:
        speed = s.current.trajectory.speed
        assert speed is not None and sign * (float(np.mean(speed)) - 1.0) > 0.1
    else:
        along = (_positions(s) - s.initial.trajectory.positions) @ s.scene.frame.direction(way)
        k = int(np.argmax(np.abs(along)))
        assert sign * along[k] > 0.01


@pytest.mark.parametrize("line", ["no closer than 5 cm to the cup", "wait up"])
def test_a_no_before_a_limit_or_an_idiom_is_no_replacement(new_session, line):
    s = new_session()
    assert s.handle("further from the cup").kind == "applied"
    r = s.handle(line)
    assert "replaces" not in r.text, r.text
    assert r.kind != "applied" or "closer" not in r.text


@pytest.mark.parametrize("first, line", [("slow down", "no faster"), ("faster", "nah slower"), ("higher", "no lower"),
                                         ("closer to the cup", "no closer")])
def test_no_and_a_comparative_without_a_comma_asks(new_session, first, line):
    """"no faster" after a slowdown went SLOWER; it may be "no, faster" or "no faster than now"."""
    s = new_session()
    assert s.handle(first).kind == "applied"
    before = _positions(s)
    r = s.handle(line)
    assert r.kind == "question" and "could mean" in r.text, r.text
    assert np.array_equal(_positions(s), before)


@pytest.mark.parametrize("first, line", [("higher", "actually higher"), ("left", "no left"), ("left", "actually, left")])
def test_no_and_the_same_change_again_asks(new_session, first, line):
    s = new_session()
    assert s.handle(first).kind == "applied"
    before = _positions(s)
    r = s.handle(line)
    assert r.kind == "question" and "names the change in effect" in r.text, r.text
    assert np.array_equal(_positions(s), before)


@pytest.mark.parametrize("first, line, keeps", [
    ("away from the cup and lower", "only the lower part", "z_cart_decrease"),
    ("lower and slower", "just the slower one", "speed_decrease"),
    ("closer to the bowl and faster", "only the bowl part", "obj_distance_decrease"),
    ("up and to the left", "no just the up bit", "z_cart_increase")])
def test_only_one_part_of_a_compound_replaces_the_compound(new_session, first, line, keeps):
    s = new_session()
    assert s.handle(first).kind == "applied"
    assert s.cursor == 1
    r = s.handle(line)
    assert r.kind == "applied" and "keeps only" in r.text, r.text
    assert [f["id"].split(":")[0] for f in r.turn["features"]] == [keeps]
    assert s.cursor == 1  # instead of the compound, not on top of it


@pytest.mark.parametrize("first, line", [("go up a lil", "lil more"), ("left", "abit more")])
def test_texting_intensity_words_in_a_follow_up(new_session, first, line):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied" and "repeats" in r.text, r.text


@pytest.mark.parametrize("first, line, grows", [("keep clear of the apple", "more room", True),
                                                ("keep away from the bowl", "a bit more space please", True),
                                                ("closer to the cup", "a bit less space", False)])
def test_room_words_take_the_last_changes_object(new_session, first, line, grows):
    s = new_session()
    assert s.handle(first).kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    name = next(n for n in ("apple", "bowl", "cup") if n in first)
    assert all(f["id"].endswith(name) for f in r.turn["features"])
    assert all(("increase" in f["id"]) == grows for f in r.turn["features"])


def test_why_names_the_chosen_features_phrase(new_session):
    s = new_session()
    assert s.handle("higher").kind == "applied"
    r = s.handle("what did u do")
    assert r.kind == "info" and "'Low'" not in r.text and "z_cart_increase" in r.text, r.text


@pytest.mark.parametrize("question", ["which way did it go", "where did it move?", "what direction did you move it",
                                      "in which direction did the arm go"])
def test_which_way_did_it_go_is_answered_never_acted_on(new_session, question):
    s = new_session()
    assert s.handle("closer to the cup").kind == "applied"
    before = _positions(s)
    r = s.handle(question)
    assert r.kind == "info" and "The last change" in r.text, r.text
    assert np.array_equal(_positions(s), before)


@pytest.mark.parametrize("line, expect", [("in cm please", "down 5.1 cm"), ("what's that in mm?", "down 51 mm"),
                                          ("in inches", "down 2.0 in"), ("can you say that in centimetres", "5.1 cm")])
def test_the_last_change_said_in_another_unit(new_session, line, expect):
    s = new_session()
    assert s.handle("down 2 inches").kind == "applied"
    before = _positions(s)
    r = s.handle(line)
    assert r.kind == "info" and expect in r.text, r.text
    assert np.array_equal(_positions(s), before)
