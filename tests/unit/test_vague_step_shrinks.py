"""A step said without an amount that the robot cannot do whole is done smaller, with a
note: "go lower" on the demo scene (one of a new user's first lines) was refused because
the wrist came 1 mm inside the bowl's clearance (found by the QA pass). A length the
person said is theirs: it is still capped or offered as before, never silently shrunk."""

from __future__ import annotations


def test_go_lower_is_done_as_far_as_the_robot_can(new_session):
    s = new_session(robot="xarm6")
    reply = s.handle("go lower")
    assert reply.kind == "applied", reply.text
    assert "smaller one" in reply.text and "the most the robot can do there" in reply.text
    assert s.current.plan is not None  # what is applied went through the robot stage
    drop_m = s.history[0].trajectory.positions[-2, 2] - s.current.trajectory.positions[-2, 2]
    assert 0.02 < drop_m < 0.07


def test_a_stated_length_is_not_shrunk_silently(new_session):
    s = new_session(robot="xarm6")
    reply = s.handle("go 7 cm lower")
    assert "smaller one" not in reply.text and "capped by the robot" in reply.text
