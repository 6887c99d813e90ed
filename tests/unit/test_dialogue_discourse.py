"""Follow-ups, answers and commands wrapped in talk ("hey, more", "undo that, thanks",
"nah, the other way") are read as the bare follow-up; "no, further left" is more of it.

On main before this, each of these was refused with the whole feature list ("That's not
something I can do to the motion"), and "no, further left" replaced the change by itself
(the motion did not move further). Real model, the shipped templates."""

from __future__ import annotations

import pytest


@pytest.fixture
def session(demo_session):
    return demo_session


def _end(s):
    return s.current.trajectory.positions[-1].copy()


@pytest.mark.parametrize("more", ["hey, more", "more, thanks", "a bit more, cheers", "um again please"])
def test_more_in_other_words_repeats(session, more):
    start = _end(session)
    assert session.handle("go up").kind == "applied"
    once = _end(session)[2] - start[2]
    r = session.handle(more)
    assert r.kind == "applied", r.text
    assert _end(session)[2] - start[2] > 1.5 * once * (0.7 if "bit" in more else 1.0)


@pytest.mark.parametrize("other", ["nah, the other way", "hey, the other way", "the other way, thanks",
                                   "ok so the opposite way"])
def test_the_other_way_in_other_words(session, other):
    session.handle("go right")
    right = _end(session)
    session.handle("undo")
    session.handle("go left")
    r = session.handle(other)
    assert r.kind == "applied", r.text
    assert abs(_end(session) - right).max() < 1e-6  # the left was replaced by the right


@pytest.mark.parametrize("undo", ["undo that, thanks", "hmm, actually undo", "ok so undo", "undo it please"])
def test_undo_in_other_words(session, undo):
    start = _end(session)
    session.handle("go up")
    r = session.handle(undo)
    assert r.kind == "applied" and r.text.startswith("Undone"), r.text
    assert abs(_end(session)[2] - start[2]) < 1e-9


def test_quit_that_does_not_quit(session):
    session.handle("go up")
    assert session.handle("quit that").kind != "quit"


@pytest.mark.parametrize("line", ["no, further left", "no, more to the left", "nope, even further left"])
def test_no_with_more_of_the_same_goes_further(session, line):
    start = _end(session)
    session.handle("go left")
    once = abs(start[1] - _end(session)[1])
    r = session.handle(line)
    assert r.kind == "applied", r.text
    assert abs(start[1] - _end(session)[1]) > 1.5 * once


def test_no_with_the_other_way_still_replaces(session):
    start = _end(session)
    session.handle("go up")
    session.handle("no, lower")
    assert _end(session)[2] < start[2]


def test_a_yes_in_talk_answers_an_offer(session):
    r = session.handle("keep further from the cup and wave at me")  # half doable: it offers the rest
    assert r.kind == "question", r.text
    before = session.current.trajectory.positions.copy()
    assert session.handle("hey, yes thanks").kind == "applied"
    assert abs(session.current.trajectory.positions - before).max() > 1e-3
