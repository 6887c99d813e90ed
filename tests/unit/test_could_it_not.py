"""Round 12: "could it not stay nearer to the jug" went FURTHER from the jug (a wrong-way move, found in the lead's
fresh list of 15 lines for the learned reader, which the reader cannot mend: it only answers questions).

With the arm as the subject, "could it not <go/stay/get/...> <comparative>" is a plea for the comparative, as
"couldn't it go higher" already was (`polarity._WHY_NOT`); asks11 had it only with a small amount ("could it not go
a bit quicker"). "so ..." stays negated ("could it not be so quick" = slower), and "could you not ..." stays the
British "please don't" (left as it was)."""

from __future__ import annotations

import pytest

from tests.conftest import acts, tuning_utterances

LINES = [
    ("could it not stay nearer to the jug", ["obj_distance_decrease:water jug"]),
    ("could it not get closer to the cup", ["obj_distance_decrease:cup"]),
    ("could the arm not go lower", ["z_cart_decrease"]),
    ("can it not keep further from the bowl", ["obj_distance_increase:bowl"]),
    # unchanged: "so" keeps the negation, "you" is "please don't"
    ("could it not be so quick near the apple", ["obj_speed_decrease:apple"]),
    ("could you not go higher", ["z_cart_decrease"]),
]


@pytest.mark.parametrize(("line", "expected"), LINES)
def test_could_it_not_with_a_comparative_is_a_plea(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in LINES if line in said]
