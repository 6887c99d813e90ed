"""A move with its amount, in the ways people say both: that move, by exactly that much.

Why: round 19 swept ten ways ("up", "to the left", "back") x thirteen amounts ("2cm", "20 mm", "two centimetres", "an
inch", "half a centimetre", "0.03 m") x verbs ("move it", "take it", "bring it", "nudge it"), the amount before or after
the way. On main "take it back 20 mm" and "bring it back by half a centimetre" asked: "take it back" was read as an act
no feature does (putting a thing back), though the amount says the move. The sweep stays as a test over the real model:
any line that does not move that way by that amount fails it (issue 15: no amount silently dropped or changed).
"""

from __future__ import annotations

import itertools

import pytest

WAYS = (("up", "z_cart_increase"), ("down", "z_cart_decrease"), ("left", "y_cart_decrease"), ("right", "y_cart_increase"),
        ("forward", "x_cart_increase"), ("back", "x_cart_decrease"), ("higher", "z_cart_increase"),
        ("lower", "z_cart_decrease"), ("to the left", "y_cart_decrease"), ("to the right", "y_cart_increase"))
AMOUNTS = (("2 cm", 0.02), ("2cm", 0.02), ("20 mm", 0.02), ("20mm", 0.02), ("two centimetres", 0.02), ("an inch", 0.0254),
           ("1 inch", 0.0254), ("3.5 cm", 0.035), ("0.03 m", 0.03), ("15 millimetres", 0.015),
           ("half a centimetre", 0.005), ("a centimetre", 0.01), ("5 centimeters", 0.05))
VERBS = ("", "move it ", "take it ", "bring it ", "nudge it ")


def _lines() -> list[tuple[str, str, float]]:
    out = []
    for (way, feature), (said, value), verb in itertools.product(WAYS, AMOUNTS, VERBS):
        out += [(f"{verb}{way} {said}", feature, value), (f"{verb}{said} {way}", feature, value)]
        if verb:
            out.append((f"{verb}{way} by {said}", feature, value))
    return out


def test_a_move_with_its_amount_moves_that_way_by_that_much(matcher, demo):
    lines = _lines()
    results = matcher.match_many([line for line, _, _ in lines], demo)
    wrong = [(line, [(f.feature.id, f.amount) for f in r.features])
             for (line, feature, value), r in zip(lines, results, strict=True)
             if r.needs_clarification or [(f.feature.id, f.amount) for f in r.features]
             != [(feature, pytest.approx(value, abs=1e-6))]]
    assert not wrong, wrong[:20]
