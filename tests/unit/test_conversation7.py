"""Follow-ups the way a new user types them in the first minute (the lead's fresh
conversation probe, 2026-12-16, 36 conversations written before any fix):

- a polite question around a follow-up ("can you do it again?") was refused;
- "other direction pls" / "the other way plz" were asked about or refused;
- "put it back how it was" was refused ("not something I can do");
- "ok then move closer to it" after a refused "grab the cup" was refused: "it" only
  looked at turns that changed something;
- "more from it" after "keep away from the bowl" was asked about;
- "2 more" after "go up 5 cm" asked for the unit without offering the one just used;
- "move it" alone went FASTER (the idiom "move it!") although most people who type it
  next say which way.

Real model, the shipped templates, measured on the trajectory."""

from __future__ import annotations

import numpy as np
import pytest

from extract_chat.dialogue.followups import normalise


def _end(s):
    return s.current.trajectory.positions[-1].copy()


def _closest(s, name):
    obj = s.scene.find_object(name)
    pts = s.current.trajectory.positions
    return float(np.min(np.linalg.norm(pts - np.asarray(obj.position), axis=1)))


@pytest.mark.parametrize("again", ["can you do it again", "could you do that again please", "can u do it again?"])
def test_a_polite_question_around_a_repeat_repeats(new_session, again):
    s = new_session()
    start = _end(s)
    assert s.handle("go up").kind == "applied"
    once = _end(s)[2] - start[2]
    r = s.handle(again)
    assert r.kind == "applied", r.text
    assert _end(s)[2] - start[2] == pytest.approx(2 * once, rel=0.05)


def test_the_wrapper_is_only_taken_off_a_question_at_the_start():
    assert normalise("can you do it again?") == "do it again"
    assert normalise("the can you see") == "the can you see"


@pytest.mark.parametrize("other", ["other direction pls", "the other way plz", "opposite way pls"])
def test_the_other_way_in_texting(new_session, other):
    s = new_session()
    start = _end(s)
    s.handle("go left")
    left = _end(s) - start
    r = s.handle(other)
    assert r.kind == "applied", r.text
    now = _end(s) - start
    assert np.dot(now, left) < -0.5 * np.dot(left, left)  # the other side of where it started, not more left


@pytest.mark.parametrize("back", ["put it back how it was", "back to how it was before", "like it was before",
                                  "make it the way it was"])
def test_back_to_how_it_was_undoes(new_session, back):
    s = new_session()
    before = s.current.trajectory.positions.copy()
    s.handle("go up")
    r = s.handle(back)
    assert r.kind == "applied" and r.text.startswith("Undone"), r.text
    np.testing.assert_allclose(s.current.trajectory.positions, before)


def test_go_back_alone_is_still_a_direction(new_session):
    s = new_session()
    start = _end(s)
    s.handle("go up")
    r = s.handle("go back")
    assert not r.text.startswith("Undone"), r.text
    assert r.kind == "applied" and abs(_end(s)[0] - start[0]) > 0.02


@pytest.mark.parametrize("first", ["grab the cup", "pick up the cup please"])
def test_it_after_a_refused_line_is_the_object_it_named(new_session, first):
    s = new_session()
    before = _closest(s, "cup")
    assert s.handle(first).kind == "refused"
    r = s.handle("ok then move closer to it")
    assert r.kind == "applied", r.text
    assert _closest(s, "cup") < before - 0.02
    assert "'it' = cup" in r.text


def test_it_after_a_refused_line_naming_two_objects_is_not_guessed(new_session):
    s = new_session()
    s.handle("grab the cup and the bowl")
    r = s.handle("move closer to it")
    assert r.kind != "applied", r.text


def test_more_from_it_repeats_the_distance_change(new_session):
    s = new_session()
    s.handle("keep away from the bowl")
    once = _closest(s, "bowl")
    r = s.handle("more from it")
    assert r.kind == "applied", r.text
    assert _closest(s, "bowl") > once + 0.01


@pytest.mark.parametrize("more, total", [("5 more", 0.06), ("another 4", 0.05)])
def test_a_bare_number_is_asked_with_the_unit_of_the_change_in_effect_offered(new_session, more, total):
    """Issue 15: a bare number on a metric scene is asked about; the question offers the unit the
    person just used, and a yes applies it. (Round 10: of the size of the change in effect, "2 more"
    after 5 cm, it takes that unit and says so: `followups.CARRY_RATIO`; these are 5 and 4 times it.)"""
    s = new_session()
    start = _end(s)
    assert s.handle("go up 1 cm").kind == "applied"
    q = s.handle(more)
    assert q.kind == "question" and "'yes' means cm" in q.text, q.text
    assert _end(s)[2] - start[2] == pytest.approx(0.01, abs=0.004)
    r = s.handle("yes")
    assert r.kind == "applied", r.text
    assert _end(s)[2] - start[2] == pytest.approx(total, abs=0.004)


def test_the_offered_unit_can_be_overridden(new_session):
    s = new_session()
    start = _end(s)
    s.handle("go up 5 cm")
    s.handle("20 more")
    r = s.handle("mm")
    assert r.kind == "applied", r.text
    assert _end(s)[2] - start[2] == pytest.approx(0.07, abs=0.004)


def test_a_bare_number_after_a_change_without_a_unit_is_asked(new_session):
    s = new_session()
    before = s.current.trajectory.positions.copy()
    s.handle("go up")
    after_up = s.current.trajectory.positions.copy()
    r = s.handle("2 more")
    assert r.kind == "question" and "unit" in r.text and "'yes' means" not in r.text, r.text
    np.testing.assert_allclose(s.current.trajectory.positions, after_up)
    assert not np.allclose(after_up, before)


@pytest.mark.parametrize("line", ["move it", "move it."])
def test_move_it_alone_asks_which_way(new_session, line):
    s = new_session()
    r = s.handle(line)
    assert r.kind == "question", r.text
    assert s.current is s.initial


def test_come_on_move_it_is_still_faster(new_session):
    s = new_session()
    r = s.handle("come on, move it")
    assert r.kind == "applied" and "faster" in r.text, r.text


# --- answers to its own questions (the lead's second probe, 25 conversations: 7 failed) -------------

@pytest.mark.parametrize("no", ["nah", "naw", "no thank you"])
def test_no_in_other_words_declines_an_offer(new_session, no):
    s = new_session()
    assert s.handle("go up and pause there").kind == "question"
    r = s.handle(no)
    assert r.kind == "info" and "left the motion as it is" in r.text, r.text
    assert s.current is s.initial


@pytest.mark.parametrize("none", ["none of those", "neither of them"])
def test_none_of_those_asks_for_other_words(new_session, none):
    s = new_session()
    assert s.handle("shift it").kind == "question"
    r = s.handle(none)
    assert r.kind == "question" and "other words" in r.text, r.text


@pytest.mark.parametrize("thanks", ["thx", "ty", "thnx"])
def test_thanks_in_texting_is_an_acknowledgement(new_session, thanks):
    s = new_session()
    s.handle("go up")
    r = s.handle(thanks)
    assert r.kind == "info" and r.text.startswith("Good"), r.text


def test_praise_before_a_follow_up_is_read_past(new_session):
    s = new_session()
    start = _end(s)
    s.handle("go up")
    once = _end(s)[2] - start[2]
    r = s.handle("good, a bit more")
    assert r.kind == "applied", r.text
    assert _end(s)[2] - start[2] > 1.4 * once


@pytest.mark.parametrize("line", ["perfect, now left", "great, then down a touch"])
def test_praise_then_a_bare_way_word_is_a_request(new_session, line):
    s = new_session()
    s.handle("go up")
    r = s.handle(line)
    assert r.kind == "applied", r.text


def test_the_modifier_one_names_the_object_asked_about(new_session):
    s = new_session()
    assert s.handle("move closer to the thing").kind == "question"
    r = s.handle("the water one")
    assert r.kind == "applied" and "water jug" in r.text, r.text
