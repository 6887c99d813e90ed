""""hmm," / "actually," / "wait," / "sorry," change the mind only about the same thing.

Found in the chat: "go left" then "hmm, a tad faster maybe" replaced the move left with
the speed-up, so the move left the user had asked for was gone without a word. A strong
cue ("no", "instead", "I meant") still replaces whatever it follows."""

from __future__ import annotations

import pytest


@pytest.fixture
def session(new_session):
    return new_session()


def _y_end(session):
    return session.current.trajectory.positions[-2, 1]


@pytest.mark.parametrize("line", ["hmm, a tad faster maybe", "actually, faster", "hmm, faster"])
def test_a_weak_cue_about_another_thing_adds_it(session, line):
    session.handle("go left")
    left = _y_end(session)
    reply = session.handle(line)
    assert reply.kind == "applied" and "replaces" not in reply.text, reply.text
    assert _y_end(session) == pytest.approx(left), "the move left stays"
    assert len(session.history) == 3  # initial, left, faster


@pytest.mark.parametrize("line", ["hmm, right", "actually, go right", "no, faster", "faster instead",
                                  "sorry, I meant faster"])
def test_the_same_thing_or_a_strong_cue_replaces(session, line):
    session.handle("go left")
    reply = session.handle(line)
    assert reply.kind == "applied" and "replaces move left" in reply.text, reply.text
    assert len(session.history) == 2  # initial, the replacement


def test_scratch_that_undoes_and_never_mind_changes_nothing(session):
    """Both were refused as "That's not something I can do to the motion" (QA pass)."""
    session.handle("go up")
    up = session.current
    reply = session.handle("never mind")
    assert reply.kind == "info" and "left the motion as it is" in reply.text and session.current is up
    assert session.handle("forget it").kind == "info" and session.current is up
    assert session.handle("scratch that").text.startswith("Undone") and session.cursor == 0
