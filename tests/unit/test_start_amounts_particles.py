"""Round 12, found on set 12 and its validation set after they became tuning data (both written blind, by two
different helpers, and both had these):

- "start the path 3 cm higher" / "start the path 3 cm to the right" MOVED the whole path (the start point is fixed:
  where the robot is); the start-or-end-with-the-motion-as-object rule (`unsupported._MOTION_OBJECT`) knew "a bit"
  but no amount, and no "it" ("start it 2 cm lower");
- Singlish sentence particles: "keep at least 16 cm off the cup lah" was refused as an absent "cup lah"
  (`language.particles`).

The lines below are fresh (in no data file); the first lines of each list fail on main 092fb11."""

from __future__ import annotations

import pytest

from tests.conftest import acts, moves_nothing, tuning_utterances

START_OR_END = [
    "start the motion 2 cm lower",
    "begin the path 5 mm further left",
    "start it 4 cm to the left",
    "end the run 3 cm higher",
    "finish it 2 cm closer to the bowl",
]
STILL_THEMSELVES = [("start it again", None), ("let's start it over", None), ("move the path 3 cm higher", ["z_cart_increase"])]
PARTICLES = [
    ("go 2 cm lower lah", ["z_cart_decrease"]),
    ("faster leh, it's too slow", ["speed_increase"]),
    ("keep further from the jug lor", ["obj_distance_increase:water jug"]),
    ("slower near the apple sia", ["obj_speed_decrease:apple"]),
]


@pytest.mark.parametrize("line", START_OR_END)
def test_a_start_or_end_moved_by_an_amount_is_refused_naming_it(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert result.reason == "unsupported" and any(u.startswith(("start point", "end point")) for u in result.unsupported)


@pytest.mark.parametrize(("line", "expected"), STILL_THEMSELVES)
def test_other_starts_are_left_as_they_were(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    if expected is None:
        moves_nothing(result)
        assert not any(u.startswith("start point") for u in result.unsupported)
    else:
        acts(result, expected)


@pytest.mark.parametrize(("line", "expected"), PARTICLES)
def test_a_sentence_particle_is_left_out_and_said(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    acts(result, expected)
    assert any(n.startswith("left out the sentence particle") for n in result.notes), result.notes


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    lines = [*START_OR_END, *(a for a, _ in STILL_THEMSELVES), *(a for a, _ in PARTICLES)]
    assert not [line for line in lines if line in said]
