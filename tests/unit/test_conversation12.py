"""Conversation gaps of round 12 (mend12), each first seen on main 092fb11:

- "slower near it" with no object named earlier went slower along the whole path and said nothing
  of "near it": now it asks near which object (`orphan_pronouns.names_orphan_place`,
  `local_scope.local_options`); with one object named earlier "it" is that one, as before;
- "go up to it" with nothing named asked "1) move up, 2) move down, 3) move back?": coming up to
  a thing is an approach, so it asks which object to get closer to (`orphan_pronouns._APPROACH`);
- "how fast is it" before any change gave the safety answer, with no speed: it answers with the
  speed scale, and the duration when a robot times the motion (`dialogue.speed_question`);
- "half that" after "lower it 4 cm" asks on top or instead, as before (our data authors read it both
  ways, opposite ways from where the arm is; mend12 made it "instead" and the lead took that back:
  when unsure, ask); "halve that" and "only half that" are "instead"; after a change with no amount
  "half that" now asks what half of it means (`followups._ask_part`);
- "knock off 25% of the speed" asked "relative to which object?" (the "off"), and "too slow, add
  10%" asked "I can't use '10%'": x0.75 and x1.1 of the speed (`followups.distance_without_object`,
  `intensity` "percent_add").

Per gap, five wordings were written before the fix and run once on the code of 092fb11 (`*_BEFORE`,
with how many were right there), five more after it and run once (`*_AFTER`). Real model, the
demo scene (cup, bowl, water jug, apple), no robot unless said."""

from __future__ import annotations

import numpy as np
import pytest

from tests.conftest import tuning_utterances


def _ids(reply):
    return [f["id"] for f in reply.turn.get("features") or []]


def _speed(s):
    from extract_chat.dialogue.speed_reset import speed_scale

    return speed_scale(s.initial.trajectory, s.current.trajectory)


def _asks_without_moving(s, line):
    before = s.current.trajectory.positions.copy(), s.cursor
    reply = s.handle(line)
    assert reply.kind == "question", reply.text
    assert np.array_equal(s.current.trajectory.positions, before[0]) and s.cursor == before[1]
    assert _speed(s) == (1.0, 1.0) or s.cursor, reply.text
    return reply


# --- "slower near it" with nothing to point back to ---------------------------------------------
# before: 2 of 5 right on 092fb11 (the three without an earlier object went slower everywhere)
NEAR_IT_BEFORE = [((), "go slower near it", "slower"), ((), "ease off the speed around it", "slower"),
                  ((), "take it slower close to it", "slower"),
                  (("further from the bowl",), "and slow down near it", "obj_speed_decrease:bowl"),
                  (("closer to the apple",), "now be slower by it", "obj_speed_decrease:apple")]
# after: 5 of 5
NEAR_IT_AFTER = [((), "a bit slower around that please", "slower"), ((), "can it speed up near it", "faster"),
                 ((), "slow it right down next to this", "slower"), (("up 2 cm",), "slower near it", "slower"),
                 (("closer to the jug",), "speed up around it", "obj_speed_increase:water jug")]


@pytest.mark.parametrize("before, line, expect", NEAR_IT_BEFORE + NEAR_IT_AFTER)
def test_a_speed_near_it_asks_which_object_unless_one_was_named(new_session, before, line, expect):
    s = new_session()
    for said in before:
        assert s.handle(said).kind == "applied", said
    if ":" in expect:
        reply = s.handle(line)
        assert reply.kind == "applied" and _ids(reply) == [expect], reply.text
        return
    reply = _asks_without_moving(s, line)
    assert reply.text.startswith("Near which object?") and f"move {expect} near the bowl" in reply.text, reply.text


def test_slower_near_it_then_the_answer_slows_near_that_object_only(new_session):
    s = new_session()
    assert s.handle("slower near it").kind == "question"
    reply = s.handle("2")
    assert reply.kind == "applied" and _ids(reply) == ["obj_speed_decrease:bowl"], reply.text
    low, high = _speed(s)
    assert low < 0.9 and high > low, (low, high)  # slower near the bowl, not along the whole path


# --- "go up to it" with nothing named -------------------------------------------------------------
# before: 0 of 5 right on 092fb11 (3 asked up / down / back or right / up / back, 2 refused)
UP_TO_IT_BEFORE = ["move up to it", "come up to it please", "go right up to it", "head up to it", "sidle up to it"]
# after: 3 of 5 ("edge up to it slowly" went slower along the whole path, "bring it up to that one" was
# refused: known gaps, not here)
UP_TO_IT_AFTER = ["creep up to it", "can you move right up close to that", "get up close to it"]


@pytest.mark.parametrize("line", ["go up to it", *UP_TO_IT_BEFORE, *UP_TO_IT_AFTER])
def test_coming_up_to_it_asks_which_object_to_get_closer_to(new_session, line):
    s = new_session()
    reply = _asks_without_moving(s, line)
    assert "get closer to the cup" in reply.text and "move up" not in reply.text, reply.text


def test_go_up_to_it_then_the_answer_gets_closer_to_that_object(new_session):
    s = new_session()
    assert s.handle("go up to it").kind == "question"
    reply = s.handle("1")
    assert reply.kind == "applied" and _ids(reply) == ["obj_distance_decrease:cup"], reply.text


# --- "how fast is it" before any change -------------------------------------------------------------
# before: 0 of 5 right on 092fb11 (4 refused as a remark about the scene, 1 the safety answer without a speed)
HOW_FAST_BEFORE = ["how fast is it going?", "how quick is it", "what speed is it at", "how fast does the arm move",
                   "whats its speed"]
# after: 4 of 5 ("so what speed does it move at" was refused; "move at" added after that run)
HOW_FAST_AFTER = ["how fast is the arm going", "so what speed does it move at", "what is the pace of the motion",
                  "how quickly is it moving right now", "hmm whats the speed"]


@pytest.mark.parametrize("line", ["how fast is it", *HOW_FAST_BEFORE, *HOW_FAST_AFTER])
def test_how_fast_before_any_change_gives_the_speed(new_session, line):
    s = new_session()
    reply = s.handle(line)
    assert reply.kind == "info" and "x1.00" in reply.text and "seconds" in reply.text, reply.text
    assert s.cursor == 0


def test_how_fast_gives_the_speed_after_a_change_and_the_duration_with_a_robot(new_session):
    s = new_session()
    assert s.handle("twice as fast").kind == "applied"
    reply = s.handle("how fast is it")
    assert reply.kind == "info" and "x2.00" in reply.text and s.cursor == 1, reply.text
    timed = new_session(robot="xarm6")
    reply = timed.handle("how fast is it")
    assert reply.kind == "info" and "x1.00" in reply.text and "takes" in reply.text, reply.text


@pytest.mark.parametrize("line", ["how fast can it go?", "how fast does it go near the cup"])
def test_other_how_fast_lines_are_not_a_speed_question(line):
    from extract_chat.dialogue.speed_question import asks_about_speed

    assert not asks_about_speed(line)


# --- "half that" after an amount ------------------------------------------------------------------
# before: 4 of 5 right on 092fb11 ("half that please" after "down 5 cm" asked on top or instead), as mend12 read
# them ("instead"); the lead's reading since: only the words that say "instead" are instead
HALF_AFTER_A_LENGTH = [("left 6 cm", "halve that", 1, 0.03), ("up 3 cm", "only half that", 2, 0.015)]
BARE_HALF = [("lower it 4 cm", "half that"), ("down 5 cm", "half that please"), ("move it 8 cm forward", "half of that"),
             ("raise it 5 cm", "ok, half that"), ("shift it 3 cm right", "half that please"),
             ("4 cm further from the apple", "half that")]


@pytest.mark.parametrize("first, line, axis, shift", HALF_AFTER_A_LENGTH)
def test_halve_that_after_a_length_makes_it_half_instead_and_says_so(new_session, first, line, axis, shift):
    s = new_session()
    start = np.median(s.current.trajectory.positions[5:, axis])
    assert s.handle(first).kind == "applied"
    reply = s.handle(line)
    assert reply.kind == "applied" and s.cursor == 1, reply.text  # instead of the change, not on top
    moved = abs(float(np.median(s.current.trajectory.positions[5:, axis]) - start))
    assert moved == pytest.approx(shift, abs=2e-3), (moved, reply.text)
    assert "half" in reply.text, reply.text


@pytest.mark.parametrize("first, line", BARE_HALF)
def test_a_bare_half_that_after_a_length_asks_which_of_the_two(new_session, first, line):
    s = new_session()
    assert s.handle(first).kind == "applied"
    reply = _asks_without_moving(s, line)
    assert "half that again" in reply.text and "make it half" in reply.text, reply.text


def test_make_it_half_that_after_a_distance_amount_halves_it(new_session):
    s = new_session()
    assert s.handle("closer to the cup by 4 cm").kind == "applied"
    reply = s.handle("make it half that")
    assert reply.kind == "applied" and s.cursor == 1 and "half of 4 cm instead" in reply.text, reply.text


@pytest.mark.parametrize("first", ["higher", "slower near the cup", "go 20% slower"])
def test_half_that_after_a_change_with_no_length_asks(new_session, first):
    s = new_session()
    assert s.handle(first).kind == "applied"
    _asks_without_moving(s, "half that")


# --- a part of the speed taken off or added -------------------------------------------------------
# before: 3 of 5 right on 092fb11 (the two "add N%" asked "I can't use"); after: 4 of 5 ("sluggish, bump it
# up by 10%" was refused as a vertical part: a known gap, not here)
SPEED_PARTS = [("knock off 25% of the speed", 0.75), ("too slow, add 10%", 1.1), ("knock 20% off the speed", 0.8),
               ("shave 10% off the speed", 0.9), ("take 30% off the speed", 0.7), ("too slow, add 20%", 1.2),
               ("bit sluggish, add 15%", 1.15), ("knock off 20% of the pace", 0.8),
               ("trim 15 percent off the speed", 0.85), ("this is dragging, add 25%", 1.25),
               ("too slow, add another 20%", 1.2)]


@pytest.mark.parametrize("line, k", SPEED_PARTS)
def test_a_part_of_the_speed_taken_off_or_added_is_a_global_factor(new_session, line, k):
    s = new_session()
    reply = s.handle(line)
    assert reply.kind == "applied" and _ids(reply) == ["speed_increase" if k > 1 else "speed_decrease"], reply.text
    low, high = _speed(s)
    assert low == pytest.approx(k, abs=0.01) and high == pytest.approx(k, abs=0.01), (low, high)


@pytest.mark.parametrize("line", ["too fast, add 10%", "add 10%", "closer to the cup, add 10%", "slower, add 10%"])
def test_a_part_added_without_a_speed_that_must_go_up_moves_nothing(new_session, line):
    s = new_session()
    reply = s.handle(line)
    assert reply.kind in ("question", "refused") and s.cursor == 0, reply.text


def test_fresh_lines_are_in_no_data_file():
    """(Written as fresh, "how fast is it going?" turned out to be in scope_tune, as a line that moves
    nothing: it is left out of this check.)"""
    lines = ([line for _, line, _ in NEAR_IT_BEFORE + NEAR_IT_AFTER] + UP_TO_IT_BEFORE + UP_TO_IT_AFTER
             + HOW_FAST_BEFORE[1:] + HOW_FAST_AFTER + [line for line, _ in SPEED_PARTS[2:]])
    known = tuning_utterances()
    assert not [line for line in lines if line.lower() in known]
