""""Is it safe?" and "why did you do that?" are answered from the session's own state
(the robot stage's verdict, the last applied turn); both used to be refused as "a question
or a remark about the scene"."""

from __future__ import annotations

import pytest

from extract_chat.dialogue.motion_questions import asks_if_safe, asks_why


@pytest.mark.parametrize("line", ["is it safe?", "Is this OK to run?", "will it hit anything", "any collisions?",
                                  "can I run it now?", "safe to run?", "does the path look safe",
                                  "could the arm hit the cup?"])
def test_safety_questions_are_caught(line):
    assert asks_if_safe(line)


@pytest.mark.parametrize("line", ["why did you do that?", "why?", "what did you just do", "explain",
                                  "what changed?"])
def test_why_questions_are_caught(line):
    assert asks_why(line)


@pytest.mark.parametrize("line", ["why so slow, go faster", "is it safe to go lower?", "make it safe",
                                  "don't hit the cup", "go up", "explain why it is so close to the cup"])
def test_corrections_are_left_to_the_matcher(line):
    assert not asks_if_safe(line) and not asks_why(line)


def test_the_safety_answer_gives_the_robot_verdict_and_the_closest_approaches(new_session):

    s = new_session(robot="xarm6")
    before = s.current
    reply = s.handle("is it safe?")
    assert reply.kind == "info" and s.current is before
    assert reply.text.startswith("The robot stage accepts the current trajectory") and "/run" in reply.text
    cup = s.scene.objects[0]
    gap_cm = (_polyline_distance(s.current.trajectory.positions, cup.position) - cup.size_radius_m) * 100
    assert f"the {cup.name} {gap_cm:.1f} cm" in reply.text


def _polyline_distance(points, centre):
    """Closest distance from `centre` to the path through `points`, segments included (our own, not the code's)."""
    import numpy as np

    best = np.inf
    for a, b in zip(points[:-1], points[1:], strict=True):
        t = np.clip(np.dot(centre - a, b - a) / max(np.dot(b - a, b - a), 1e-18), 0.0, 1.0)
        best = min(best, float(np.linalg.norm(a + t * (b - a) - centre)))
    return best


def _cm(pattern, text):
    import re

    found = re.search(pattern, text, re.IGNORECASE)
    assert found, (pattern, text)
    return [float(g) for g in found.groups()]


def test_a_reply_and_is_it_safe_give_the_same_closest_approach_from_the_surface(new_session):
    """The reply measured the closest approach to the bowl's centre (17.2 -> 23.6 cm) and
    "is it safe?" to its surface (16.5 cm): two numbers for one thing. Both are from the
    surface now, the quantity "at least 20 cm from" is stated in, and say so."""
    s = new_session(robot="xarm6")
    bowl = s.scene.objects[1]
    assert bowl.name == "bowl"
    first = s.handle("stay further away from the bowl")
    before, after = _cm(r"closest approach to the bowl's surface (\d+\.\d) cm -> (\d+\.\d) cm", first.text)
    surface_cm = (_polyline_distance(s.current.trajectory.positions, bowl.position) - bowl.size_radius_m) * 100
    assert after == round(surface_cm, 1) and after > before
    [safe] = _cm(r"each object's surface:.*?the bowl (\d+\.\d) cm", s.handle("is it safe?").text)
    assert safe == after
    more = s.handle("more")
    [again, further] = _cm(r"closest approach to the bowl's surface (\d+\.\d) cm -> (\d+\.\d) cm", more.text)
    assert again == after < further
    assert f"passes {after:.1f} cm from the bowl's surface" in more.text  # the note gives the same figure
    [asked] = _cm(r"each object's surface:.*?the bowl (\d+\.\d) cm", s.handle("how far is it from the bowl?").text)
    assert asked == further


def test_a_stop_at_the_clearance_gives_the_figure_the_reply_and_the_safety_answer_give(new_session):
    s = new_session(robot="xarm6")
    s.handle("come closer to the cup")
    reply = s.handle("come closer to the cup")
    [_, after] = _cm(r"closest approach to the cup's surface (\d+\.\d) cm -> (\d+\.\d) cm", reply.text)
    [stop] = _cm(r"stopped at the cup's clearance \((\d+\.\d) cm from its surface\)", reply.text)
    [safe] = _cm(r"each object's surface: the cup (\d+\.\d) cm", s.handle("is it safe?").text)
    assert after == stop == safe


def test_a_path_inside_an_objects_bounding_sphere_is_said_to_be_inside_it(new_session):
    """The feeding spoon goes into the bowl: its gap is negative, and it read "the bowl 6.5 cm"."""
    s = new_session("feeding.json")
    text = s.handle("is it safe?").text
    assert "the bowl " in text and " cm inside it" in text.split("the bowl ", 1)[1].split(",", 1)[0], text


def test_without_a_robot_it_says_nothing_checks_the_limits(new_session):
    s = new_session()
    assert "no robot in this session" in s.handle("is it safe?").text


def test_why_explains_the_last_applied_change(new_session):
    s = new_session()
    assert "Nothing has been changed yet" in s.handle("why?").text
    s.handle("stay further away from the cup")
    s.handle("more")
    reply = s.handle("why did you do that?")
    assert reply.kind == "info" and reply.text.startswith("The last change, 'more':")
    assert "repeats" in reply.text and "undo" in reply.text


def test_the_approaches_are_in_the_scene_units(new_session):
    """A LaTTe file's units are normalised: its distances were said in 'cm'."""
    from pathlib import Path

    s = new_session(Path(__file__).resolve().parents[2] / "extract_chat" / "data" / "amounts" / "latte_rule.json")
    text = s.handle("is it safe?").text
    assert " units" in text and " cm" not in text, text


RUN_ASKS = ["run it", "Run it!", "ok, run it in the simulation", "execute", "simulate it", "can you run it now?",
            "try it in mujoco", "run the trajectory please", "please run it"]
NOT_RUN = ["run it faster", "run slower near the cup", "try it lower", "try again", "go", "execute it more slowly"]


@pytest.mark.parametrize("line", RUN_ASKS)
def test_asking_to_run_it_says_how_and_moves_nothing(new_session, line):
    """Seen in the QA pass: 'run it' asked "Did you mean 1) move slower, 2) move faster,
    3) move back?", 'simulate it' was refused with the feature list."""
    from extract_chat.dialogue.motion_questions import asks_to_run

    assert asks_to_run(line)
    s = new_session()
    before = s.current
    reply = s.handle(line)
    assert reply.kind == "info" and "/run" in reply.text and s.current is before, reply.text
    assert not s.runs


@pytest.mark.parametrize("line", NOT_RUN)
def test_corrections_that_say_run_or_try_are_not_run_requests(line):
    from extract_chat.dialogue.motion_questions import asks_to_run

    assert not asks_to_run(line)


HOW_ASKS = ["how long does it take?", "how fast is it now?", "how far is the cup?", "how close does it get to the bowl",
            "how far is it from the water jug?", "how low does it go?", "what's the closest object?"]
NOT_HOW = ["how about lower", "how far can you go left", "how fast can it go, faster please", "make it go as far as the cup"]


@pytest.mark.parametrize("line", HOW_ASKS)
def test_how_long_far_low_questions_get_the_safety_answer(new_session, line):
    """Seen in the QA pass: all of these were refused ("That sounds like a question or a
    remark about the scene"), though the 'is it safe?' answer holds the duration, the
    closest approaches and the lowest point."""
    s = new_session(robot="xarm6")
    before = s.current
    reply = s.handle(line)
    assert reply.kind == "info" and "Closest approach" in reply.text and "takes" in reply.text, reply.text
    assert s.current is before


@pytest.mark.parametrize("line", NOT_HOW)
def test_how_lines_that_are_corrections_are_left_alone(line):
    assert not asks_if_safe(line)


def test_a_refusal_and_the_approaches_beside_it_give_one_figure(new_session):
    """"Is it safe?" on a path the robot refuses: the refusal said "0.070 m from its centre"
    and the list beside it "the cup 3.0 cm" for the same point."""
    from dataclasses import replace

    import numpy as np

    from extract_chat.dialogue import planning

    s = new_session(robot="xarm6")
    cup = s.scene.objects[0]
    positions = s.current.trajectory.positions.copy()
    k = 20
    away = (positions[k] - cup.position) / np.linalg.norm(positions[k] - cup.position)
    positions[k] = cup.position + away * (cup.size_radius_m + 0.030)  # a spike 3 cm from its surface
    trajectory = s.current.trajectory.with_positions(positions)
    plan, problem = planning.plan_or_problem(s, trajectory)
    assert plan is None and "clearance of 'cup'" in problem
    s.timeline.replace_current(replace(s.current, trajectory=trajectory, plan=None, problem=problem))
    text = s.handle("is it safe?").text
    assert text.startswith("No: the robot cannot execute") and "0.030 m from the cup's surface" in text, text
    assert "each object's surface: the cup 3.0 cm" in text
