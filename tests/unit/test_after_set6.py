"""Classes the sixth blind set showed wrong after its single run (so it is tuning data now);
each test uses wordings of our own, not the set's lines. Real model."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    # "rather" the degree word ended the clause: "it's going rather quickly" went FASTER
    ("it's moving rather quickly for my liking", ["speed_decrease"]),
    ("the path sits rather low", ["z_cart_increase"]),
    ("it seems rather slow", ["speed_increase"]),
    ("more to the right rather than up", ["y_cart_increase"]),  # "rather than" still contrasts
    # the speed backed off ("back the feed rate off a touch" moved BACK)
    ("back the pace off a bit", ["speed_decrease"]),
    ("back off on the throttle near the cup", ["obj_speed_decrease:cup"]),
    ("ease the feed rate back", ["speed_decrease"]),
    ("hit the brakes near the apple", ["obj_speed_decrease:apple"]),
])
def test_what_set_six_showed(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, r.notes


@pytest.mark.parametrize("line", ["closer to the bowl, then stop dead", "come to a full stop at the jug",
                                  "hit the brakes for good near the apple", "stop dead at the cup"])
def test_a_stop_said_as_an_idiom_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.notes
