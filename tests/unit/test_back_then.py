""""back then" is a time only when no order follows it (scope11's review of round 11): "move it
further back then speed it up" and "pull it back toward the base then quicken it" did only the
speed-up, half the line in silence. Real model."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("line,expect", [
    ("move it further back then speed it up", ["x_cart_decrease", "speed_increase"]),
    ("pull it back toward the base then quicken it", ["x_cart_decrease", "speed_increase"]),
    ("move it back then up", ["x_cart_decrease", "z_cart_increase"]),
])
def test_back_then_an_order_is_two_parts(demo, matcher, line, expect):
    result = matcher.match(line, demo)
    assert [f.feature.id for f in result.features] == expect, result.notes


@pytest.mark.parametrize("line", ["back then it was quicker", "i liked it better back then",
                                  "back then robots were slower"])
def test_back_then_a_statement_moves_nothing_back(demo, matcher, line):
    result = matcher.match(line, demo)
    assert "x_cart_decrease" not in [f.feature.id for f in result.features], result.notes
