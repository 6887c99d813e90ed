"""How it is, then what to do about it: a complaint and its remedy, in the frames people use, never the other way.

Why: round 19 swept complaint frames ("it's", "its", "it", none) x degrees ("too", "so", "really", "a bit too") x six
states (slow, fast, high, low, close to the cup, far from it) x joiners (", ", ". ", " - ", " so ", "...") x remedies
("faster", "speed it up", "bring it down", "back off"). On main it found "really fast so slow it down" going FASTER
(read as "so slow it ...", a degree with its result), "it's too close to the cup so back off" asking (the "back off"
read inside the complaint), and "really low - lift it" asking (the dash no clause break). The sweep stays as a test
over the real model: a line that flips or replaces the remedy fails it; a few may ask.
"""

from __future__ import annotations

import itertools

from tests.conftest import sweep_verdict

FRAMES = ("it's {d}{s}", "its {d}{s}", "it is {d}{s}", "the arm is {d}{s}", "it {d}{s}", "{d}{s}")
DEGREES = ("too ", "so ", "way too ", "really ", "a bit too ")
STATES = (
    ("slow", "speed_increase", ("faster", "speed it up")),
    ("fast", "speed_decrease", ("slower", "slow it down")),
    ("high", "z_cart_decrease", ("lower", "bring it down")),
    ("low", "z_cart_increase", ("higher", "lift it")),
    ("close to the cup", "obj_distance_increase:cup", ("further away", "back off")),
    ("far from the cup", "obj_distance_decrease:cup", ("closer", "get nearer")),
)
JOINERS = (", ", ". ", " - ", " so ", "... ")


def _lines() -> list[tuple[str, str]]:
    return [(frame.format(d=d, s=state) + joiner + remedy, expected)
            for frame, d, (state, expected, remedies), joiner in itertools.product(FRAMES, DEGREES, STATES, JOINERS)
            for remedy in remedies]


def test_a_complaint_and_its_remedy_never_flip_or_replace_it(matcher, demo):
    lines = _lines()
    results = matcher.match_many([line for line, _ in lines], demo)
    wrong, asked = sweep_verdict(lines, results)
    assert not wrong, wrong
    assert asked < len(lines) // 50, asked
