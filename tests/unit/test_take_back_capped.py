"""A take-back of a speed change the robot had capped must take something back: "much
faster" reached x1.26 of x1.84, and "less" (x1.36 asked) was capped at x1.26 again, so
nothing changed while the reply said "'less' takes some back" (found by the QA pass)."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("first", ["much faster", "twice as fast"])
def test_a_take_back_that_changes_nothing_is_refused(new_session, first):
    s = new_session(robot="xarm6")
    assert s.handle(first).kind == "applied"
    before = s.current
    reply = s.handle("less" if first == "much faster" else "too much")
    assert reply.kind == "refused" and "Taking some back would leave it as fast as now" in reply.text, reply.text
    assert s.current is before and "undo" in reply.text


def test_a_take_back_within_the_limits_still_applies(new_session):
    s = new_session(robot="xarm6")
    s.handle("a bit faster")
    fast_s = s.current.plan.duration_s
    reply = s.handle("less")
    assert reply.kind == "applied" and s.current.plan.duration_s > fast_s
