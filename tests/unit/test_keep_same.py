"""A part that keeps a dimension the other part does not change ("faster but keep the same
path") is no second request; one that the change would break still asks. Real model."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("line, feature", [
    ("faster but keep the same path", "speed_increase"), ("higher, keeping the speed as it is", "z_cart_increase"),
    ("slower please, same path", "speed_decrease"), ("go left but dont change the speed", "y_cart_decrease"),
    ("slow down but keep the height", "speed_decrease")])
def test_a_kept_dimension_the_change_leaves_alone(matcher, kitchen, line, feature):
    r = matcher.match(line, kitchen)
    assert [f.feature.id for f in r.features] == [feature], (r.reason, r.notes)
    assert any("keeps the" in n for n in r.notes)


@pytest.mark.parametrize("line", ["higher but keep the same path", "go left but keep the same position"])
def test_a_kept_dimension_the_change_would_break_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, (r.reason, r.notes)
