"""Follow-ups from the lead's conversation probe of 2026-12-16 23:20 (30 conversations written
before any fix, `notes/probes8/convs8.txt`), each tested with wordings beyond the probe's:

- questions about the change just made were acted on: "by how much did you raise it" raised
  the path 10.5 cm more and "why did you move it up" moved it DOWN (a complaint's reading);
- "ok now back down a little" after going up also moved the path back ("back" read as depth);
  "back up a bit" right after a move down is a return up or a reverse: asked;
- "hmm not enough" / "not far enough" were refused or asked which object;
- "actually the bowl" (no comma) was refused as an action on an object;
- "the same again but bigger" was refused;
- "what?" and "ok stop" with nothing running were refused as remarks or as a pause.

Real model, the shipped templates, measured on the trajectory."""

from __future__ import annotations

import numpy as np
import pytest


def _end(s):
    return s.current.trajectory.positions[-1].copy()


def _shift(s, start):
    return _end(s) - start


def _closest(s, name):
    obj = s.scene.find_object(name)
    pts = s.current.trajectory.positions
    return float(np.min(np.linalg.norm(pts - np.asarray(obj.position), axis=1)))


def _mean_distance(s, name):
    obj = s.scene.find_object(name)
    return float(np.mean(np.linalg.norm(s.current.trajectory.positions - np.asarray(obj.position), axis=1)))


@pytest.mark.parametrize("question", [
    "by how much did you raise it", "why did you move it up", "how much did it go up", "did you raise it?",
    "how far did it go up", "why did it go so high", "ok so why'd you raise it"])
def test_a_question_about_the_change_made_moves_nothing(new_session, question):
    s = new_session()
    assert s.handle("higher").kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(question)
    assert r.kind == "info", r.text
    assert "higher" in r.text and "undo" in r.text
    assert np.array_equal(s.current.trajectory.positions, before)


@pytest.mark.parametrize("complaint, axis, sign", [
    ("why didn't you go higher", 2, +1), ("why is it so high", 2, -1)])
def test_a_complaint_phrased_as_why_still_corrects(new_session, complaint, axis, sign):
    s = new_session()
    start = _end(s)
    r = s.handle(complaint)
    assert r.kind == "applied", r.text
    assert sign * _shift(s, start)[axis] > 0.01


@pytest.mark.parametrize("line", ["ok now back down a little", "back down", "come back down a bit",
                                  "then bring it back down please"])
def test_back_down_is_down_only(new_session, line):
    s = new_session()
    assert s.handle("go up").kind == "applied"
    start = _end(s)
    r = s.handle(line)
    assert r.kind == "applied", r.text
    d = _shift(s, start)
    assert d[2] < -0.02 and abs(d[0]) < 1e-6, (r.text, d)


@pytest.mark.parametrize("line, answer, axis, sign", [
    ("back up a bit", "1", 2, +1), ("back up", "up", 2, +1), ("ok back up", "2", 0, -1)])
def test_back_up_after_a_move_down_is_asked(new_session, line, answer, axis, sign):
    s = new_session()
    assert s.handle("go down").kind == "applied"
    start = _end(s)
    r = s.handle(line)
    assert r.kind == "question" and "move up" in r.text and "move back" in r.text, r.text
    assert np.allclose(_end(s), start)
    r = s.handle(answer)
    assert r.kind == "applied", r.text
    assert sign * _shift(s, start)[axis] > 0.02


def test_back_up_alone_is_still_a_move_back(new_session):
    s = new_session()
    start = _end(s)
    assert s.handle("back up").kind == "applied"
    assert _shift(s, start)[0] < -0.02


@pytest.mark.parametrize("more", ["hmm not enough", "still not enough", "not far enough", "nope, not enough yet",
                                  "thats not enough"])
def test_not_enough_is_more_of_the_same(new_session, more):
    s = new_session()
    assert s.handle("further from the bowl").kind == "applied"
    once = _mean_distance(s, "bowl")
    r = s.handle(more)
    assert r.kind == "applied" and "further away from the bowl" in r.text, r.text
    assert _mean_distance(s, "bowl") > once + 0.005


def test_not_fast_enough_after_slower_goes_faster(new_session):
    s = new_session()
    assert s.handle("slower").kind == "applied"
    slow = float(s.current.trajectory.speed.mean())
    r = s.handle("still not fast enough")
    assert r.kind == "applied", r.text
    assert float(s.current.trajectory.speed.mean()) > slow


@pytest.mark.parametrize("swap", ["actually the bowl", "no the bowl", "wait the bowl", "wrong one, the bowl"])
def test_another_object_typed_without_a_comma_replaces_the_object(new_session, swap):
    s = new_session()
    bowl = _closest(s, "bowl")
    assert s.handle("closer to the apple").kind == "applied"
    r = s.handle(swap)
    assert r.kind == "applied" and "replaces" in r.text, r.text
    assert _closest(s, "bowl") < bowl - 0.01
    assert s.cursor == 1  # one change in effect: the apple's was replaced


@pytest.mark.parametrize("line, bigger", [("the same again but bigger", True), ("same again but more", True),
                                          ("again but smaller", False), ("the same but less", False)])
def test_the_same_again_but_bigger_or_smaller(new_session, line, bigger):
    s = new_session()
    start = _end(s)
    assert s.handle("go right").kind == "applied"
    step = abs(_shift(s, start)[1])
    mid = _end(s)
    r = s.handle(line)
    assert r.kind == "applied", r.text
    again = abs(_shift(s, mid)[1])
    assert (again > step * 1.2) if bigger else (0.2 * step < again < step * 0.9), (again, step)


@pytest.mark.parametrize("huh", ["what?", "huh?", "sorry?", "come again?"])
def test_what_says_the_last_reply_again(new_session, huh):
    s = new_session()
    said = s.handle("lower").text
    before = s.current.trajectory.positions.copy()
    r = s.handle(huh)
    assert r.kind == "info" and said in r.text
    assert np.array_equal(s.current.trajectory.positions, before)


_STOPS = ["stop", "ok stop", "STOP!", "wait"]
_ACKS = ["ya", "k thx", "kk", "yup", "ok stop there", "stop there thanks"]  # probe 8b, typed as in a chat


@pytest.mark.parametrize("first, line, said", [("go up", s, "Nothing is running") for s in _STOPS]
                         + [("closer to the cup", a, "Good") for a in _ACKS])
def test_stops_and_acknowledgements_change_nothing(new_session, first, line, said):
    s = new_session()
    assert s.handle(first).kind == "applied"
    before = s.current.trajectory.positions.copy()
    r = s.handle(line)
    assert r.kind == "info" and said in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)


# the same probe's chat-typed conversations (notes/probes8/convs8b.txt)

@pytest.mark.parametrize("line", ["no like way up", "no i said way up"])
def test_no_like_way_up_is_more_up_never_down(new_session, line):
    """'no like way up' after 'move up' moved the path DOWN 10.5 cm: 'no' read as negating 'way up'."""
    s = new_session()
    start = _end(s)
    assert s.handle("move up").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _shift(s, start)[2] > 0.08


@pytest.mark.parametrize("line", ["u went the wrong way", "ur going the wrong way lol"])
def test_wrong_way_typed_as_in_a_chat(new_session, line):
    s = new_session()
    start = _end(s)
    assert s.handle("right").kind == "applied"
    r = s.handle(line)
    assert r.kind == "applied", r.text
    assert _shift(s, start)[1] > 0.02  # left is +y on the demo scene: right was replaced by left


@pytest.mark.parametrize("question", ["by how much did you raise it", "why did you move it up"])
def test_a_question_about_a_change_before_any_change_moves_nothing(new_session, matcher, question):
    """Found at the final review: as the first line of a session, "by how much did you raise it"
    still raised the path (the answer needed a change made), and `match` read it as a request."""
    s = new_session()
    before = s.current.trajectory.positions.copy()
    r = s.handle(question)
    assert r.kind == "info" and "Nothing has been changed" in r.text, r.text
    assert np.array_equal(s.current.trajectory.positions, before)
    assert not matcher.match("by how much did you raise it", s.scene).features
