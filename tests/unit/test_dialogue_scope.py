"""The chat's side of issue 14, with the real model: an unsupported line moves nothing;
a half-doable one offers the rest, and only a yes applies it."""

from __future__ import annotations

import pytest


@pytest.fixture
def session(demo_session):
    return demo_session


def test_an_unsupported_line_is_refused_and_nothing_is_pending(session):
    before = session.current.trajectory.positions.copy()
    reply = session.handle("grab the cup")
    assert reply.kind == "refused" and "can't grasp" in reply.text
    assert reply.turn["reason"] == "unsupported"
    assert (session.current.trajectory.positions == before).all()
    assert session.handle("yes").kind != "applied"  # a yes to a refusal applies nothing
    assert (session.current.trajectory.positions == before).all()


def test_a_yes_applies_the_offered_rest_and_only_that(session):
    z0 = session.current.trajectory.positions[-1, 2]
    reply = session.handle("go lower but pause at the bowl")
    assert reply.kind == "question" and "but I can move down: do that?" in reply.text
    assert session.cursor == 0
    done = session.handle("yes")
    assert done.kind == "applied" and session.cursor == 1
    assert session.current.trajectory.positions[-1, 2] < z0
    assert [f["id"] for f in done.turn["features"]] == ["z_cart_decrease"]


def test_a_no_leaves_the_motion_and_another_line_is_read_fresh(session):
    session.handle("go lower but pause at the bowl")
    assert session.handle("no").kind == "info" and session.cursor == 0
    session.handle("go lower but pause at the bowl")
    reply = session.handle("go higher")
    assert reply.kind == "applied" and [f["id"] for f in reply.turn["features"]] == ["z_cart_increase"]


def test_a_question_about_the_scene_moves_nothing_in_the_chat(session):
    """Issue 14, second round: "is it too close to the bowl?" was applied as further-from-the-bowl."""
    before = session.current.trajectory.positions.copy()
    reply = session.handle("is it too close to the bowl?")
    assert reply.kind == "refused" and "question" in reply.text
    assert (session.current.trajectory.positions == before).all() and session.cursor == 0


def test_a_thing_the_scene_lacks_is_asked_about_and_only_a_chosen_option_applies(session):
    """"teacup" is no scene object: the chat lists the objects and numbered options; a
    number chooses one (consent), a no keeps the motion."""
    reply = session.handle("hurry past teacup")
    assert reply.kind == "question" and "names no object of this scene" in reply.text and "1)" in reply.text
    assert session.cursor == 0
    assert session.handle("no").kind != "applied" and session.cursor == 0
