"""Issue 15, sixth round: everyday amount wordings, each class a mechanism, checked on
wordings written for this round (none is in a data file). Every line runs through a real
`Session` (the real model, the xArm6 stage on the demo and feeding scenes, LaTTe files as
they are), and the amounts judge (`evaluation.amounts.judge_case`) reads the applied
magnitude off the trajectories and compares it with the amount written here, as it does
for the dev sets: honoured within 20%, capped or refused with the reason and the value
reached, or asked about / refused where the line says "ask" / "refuse".

Classes (first wordings seen failing, then the mechanism, then fresh wordings of it):
- numbers said loosely: "10-ish cm", "4ish cm", "5 cm-ish" (asked "10 what?"); "an inch or
  two", "a centimetre or two" (asked "I read 2 amounts"): a range, its middle; "2.5 in
  please", "1.5 in thanks" (asked "2.5 what?"): "in" is inches unless a phrase follows;
  "a hundred times"; "a couple of tenths" on LaTTe;
- whose speed: "double its speed", "halve your pace", "the arm's speed" (asked which way, or
  refused): one owner group before every speed noun;
- minimums in participles and nouns: "while keeping 16 cm from the cup", "staying 15 cm
  from the jug" (refused as unclear), "give the jug a 14 cm berth" (moved 14 cm further:
  a change, not a minimum), "a berth of 17 cm", "a 13 cm buffer";
- parts taken back: "take back half of it" moved the arm BACK, "undo half of that" was out
  of scope: the change made (1 - part) as big, instead of it;
- a speed scaled again: "halve it again", "halve the speed again" (out of scope): the
  factor on top when the way agrees with the change in effect;
- per cent on top of a speed: "another 10% on top of that", "slower still, 10% more",
  "a bit faster still, 20% more" (asked, or read "on top" as up);
- a way word of speed beats "more": "slow it by half once more" (asked);
- factors the robot can barely start: "go 40 times faster" ran x1.26 "capped": refused with
  the most it reaches (below a fifth of the change, on its log scale, as for lengths);
- two bounds and no request: "not too quick and not too slow" went slower: asked.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import pytest

from extract_chat.evaluation.amounts import Amount, AmountCase, judge_case, make_session_factory
from extract_chat.language.intensity import find_quantities

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"demo.json": ROOT / "scenes" / "demo.json", "feeding.json": ROOT / "scenes" / "feeding.json",
          "latte_rule.json": ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"}


class Case(NamedTuple):
    scene: str
    utterance: str
    expect: tuple[str, ...] | str
    amounts: tuple[tuple[str, float, str | None], ...]
    context: tuple[str, ...] = ()


CASES = [
    Case('demo.json', 'go up a couple of centimetres', ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('demo.json', 'drop it half an inch', ('z_cart_decrease',), (('shift', 0.0127, 'down'),)),
    Case('demo.json', 'make it a third slower please', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', 'slow it down by a third', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', 'one and a half times slower', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', 'go 10-ish cm to the left', ('y_cart_decrease',), (('shift', 0.1, 'left'),)),
    Case('demo.json', 'move it 4ish cm forward', ('x_cart_increase',), (('shift', 0.04, 'forward'),)),
    Case('demo.json', 'shift right 5cm', ('y_cart_increase',), (('shift', 0.05, 'right'),)),
    Case('demo.json', '5 cms lower', ('z_cart_decrease',), (('shift', 0.05, 'down'),)),
    Case('demo.json', 'raise it 1.5 in', ('z_cart_increase',), (('shift', 0.0381, 'up'),)),
    Case('demo.json', 'back 2.5 in please', ('x_cart_decrease',), (('shift', 0.0635, 'back'),)),
    Case('demo.json', 'go left an inch or two', ('y_cart_decrease',), (('shift', 0.0381, 'left'),)),
    Case('demo.json', 'up 3 or 4 cm', ('z_cart_increase',), (('shift', 0.035, 'up'),)),
    Case('demo.json', 'a centimetre or two to the right', ('y_cart_increase',), (('shift', 0.015, 'right'),)),
    Case('demo.json', 'somewhere between 2 and 4 cm lower', ('z_cart_decrease',), (('shift', 0.03, 'down'),)),
    Case('demo.json', 'forward by three to five centimetres', ('x_cart_increase',), (('shift', 0.04, 'forward'),)),
    Case('demo.json', 'move up 2 cm and a third slower', ('z_cart_increase', 'speed_decrease'), (('shift', 0.02, 'up'), ('speed_factor', 0.6667, None))),
    Case('demo.json', 'half an inch to the left, then 3 cm higher', ('y_cart_decrease', 'z_cart_increase'), (('shift', 0.0127, 'left'), ('shift', 0.03, 'up'))),
    Case('demo.json', 'lower by 2 cm while keeping 16 cm from the cup', ('z_cart_decrease', 'obj_distance_increase:cup'), (('shift', 0.02, 'down'), ('min_distance', 0.16, 'cup'))),
    Case('demo.json', 'go back a couple of cm and slow down by half', ('x_cart_decrease', 'speed_decrease'), (('shift', 0.02, 'back'), ('speed_factor', 0.5, None))),
    Case('demo.json', 'another 2 cm', ('z_cart_increase',), (('shift', 0.02, 'up'),), ('go up 3 cm',)),
    Case('demo.json', 'same again but 3 cm', ('y_cart_decrease',), (('shift', 0.03, 'left'),), ('move left 2 cm',)),
    Case('demo.json', 'do that again, 1 cm this time', ('x_cart_increase',), (('shift', 0.01, 'forward'),), ('forward 4 cm',)),
    Case('demo.json', 'undo half of that', ('z_cart_increase',), (('shift', -0.02, 'up'),), ('go up 4 cm',)),
    Case('demo.json', 'take back half of it', ('y_cart_decrease',), (('shift', -0.03, 'left'),), ('go left 6 cm',)),
    Case('demo.json', 'halve it again', ('speed_decrease',), (('speed_factor', 0.5, None),), ('run at half speed',)),
    Case('demo.json', 'slow it by half once more', ('speed_decrease',), (('speed_factor', 0.5, None),), ('slow down by half',)),
    Case('demo.json', 'and another 20% on top', ('speed_decrease',), (('speed_factor', 0.8, None),), ('make it half as fast',)),
    Case('demo.json', 'double its pace', ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('demo.json', "double the robot's speed", ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('demo.json', 'halve its speed', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'triple its speed', ('speed_increase',), (('speed_factor', 3.0, None),)),
    Case('demo.json', 'give the jug a 16 cm berth', ('obj_distance_increase:water jug',), (('min_distance', 0.16, 'water jug'),)),
    Case('demo.json', 'give the jug a 14 cm berth', ('obj_distance_increase:water jug',), (('min_distance', 0.14, 'water jug'),)),
    Case('demo.json', 'no closer than 16 cm to the cup', ('obj_distance_increase:cup',), (('min_distance', 0.16, 'cup'),)),
    Case('demo.json', "don't get nearer than 13 cm to the bowl", ('obj_distance_increase:bowl',), (('min_distance', 0.13, 'bowl'),)),
    Case('demo.json', 'stay 15 cm clear of the water jug', ('obj_distance_increase:water jug',), (('min_distance', 0.15, 'water jug'),)),
    Case('demo.json', 'keep a 13 cm gap to the bowl', ('obj_distance_increase:bowl',), (('min_distance', 0.13, 'bowl'),)),
    Case('demo.json', "at least a hand's width from the cup", 'ask', ()),
    Case('demo.json', "keep a finger's width more from the bowl", 'ask', ()),
    Case('demo.json', 'go 40 times faster', 'refuse', ()),
    Case('demo.json', 'make it a hundred times quicker', 'refuse', ()),
    Case('demo.json', 'not too quick and not too slow', 'ask', ()),
    Case('demo.json', 'neither too fast nor too slow', 'ask', ()),
    Case('latte_rule.json', 'up a couple of tenths', ('z_cart_increase',), (('shift', 0.2, 'up'),)),
    Case('latte_rule.json', 'nudge it left 0.05 or so', ('y_cart_decrease',), (('shift', 0.05, 'left'),)),
    Case('latte_rule.json', 'one and a half times faster', ('speed_increase',), (('speed_factor', 1.5, None),)),
    Case('latte_rule.json', 'forward 0.1 and down 0.05', ('x_cart_increase', 'z_cart_decrease'), (('shift', 0.1, 'forward'), ('shift', 0.05, 'down'))),
    Case('feeding.json', 'lift it a couple of centimetres', ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('feeding.json', 'a third slower near her mouth', ('obj_speed_decrease:mouth',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', "could you double the arm's speed", ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('demo.json', 'halve your pace', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'half its speed please', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'run at a quarter of its current speed', ('speed_decrease',), (('speed_factor', 0.25, None),)),
    Case('demo.json', 'raise it 3-ish cm', ('z_cart_increase',), (('shift', 0.03, 'up'),)),
    Case('demo.json', 'left 2 inches-ish', ('y_cart_decrease',), (('shift', 0.0508, 'left'),)),
    Case('demo.json', 'lower it an inch or two', ('z_cart_decrease',), (('shift', 0.0381, 'down'),)),
    Case('demo.json', 'two cm or three to the left', ('y_cart_decrease',), (('shift', 0.025, 'left'),)),
    Case('demo.json', 'right 1.5 in thanks', ('y_cart_increase',), (('shift', 0.0381, 'right'),)),
    Case('demo.json', 'lift 2 in now', ('z_cart_increase',), (('shift', 0.0508, 'up'),)),
    Case('demo.json', 'go forward 2 cm, staying 15 cm from the jug', ('x_cart_increase', 'obj_distance_increase:water jug'), (('shift', 0.02, 'forward'), ('min_distance', 0.15, 'water jug'))),
    Case('demo.json', 'shift right 2 cm whilst keeping 13 cm from the bowl', ('y_cart_increase', 'obj_distance_increase:bowl'), (('shift', 0.02, 'right'), ('min_distance', 0.13, 'bowl'))),
    Case('demo.json', 'give the cup a berth of 17 cm', ('obj_distance_increase:cup',), (('min_distance', 0.17, 'cup'),)),
    Case('demo.json', 'give the bowl a 13 cm buffer', ('obj_distance_increase:bowl',), (('min_distance', 0.13, 'bowl'),)),
    Case('demo.json', 'undo a third of that', ('z_cart_decrease',), (('shift', -0.01, 'down'),), ('go down 3 cm',)),
    Case('demo.json', 'take a quarter of it back', ('y_cart_decrease',), (('shift', -0.01, 'left'),), ('left 4 cm',)),
    Case('demo.json', 'roll back half of that', ('x_cart_increase',), (('shift', -0.02, 'forward'),), ('forward 4 cm',)),
    Case('demo.json', 'halve the speed again', ('speed_decrease',), (('speed_factor', 0.5, None),), ('go at half speed',)),
    Case('demo.json', 'ok halve that again', ('speed_decrease',), (('speed_factor', 0.5, None),), ('slow down by half',)),
    Case('demo.json', 'another 10% on top of that', ('speed_decrease',), (('speed_factor', 0.9, None),), ('20% slower',)),
    Case('demo.json', 'slower still, 10% more', ('speed_decrease',), (('speed_factor', 0.9, None),), ('half speed',)),
    Case('demo.json', 'slow down by half once more', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'make it 20 times faster', 'refuse', ()),
    Case('demo.json', 'run 8x faster', 'refuse', ()),
    Case('demo.json', 'not too fast and not too slow please', 'ask', ()),
    Case('demo.json', 'keep it not too quick, not too slow', 'ask', ()),
    Case('feeding.json', "double the spoon's speed", ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('latte_rule.json', 'halve its speed', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('latte_rule.json', 'up 0.1-ish', ('z_cart_increase',), (('shift', 0.1, 'up'),)),
]


def _amount_case(c: Case) -> AmountCase:
    amounts = tuple(Amount(kind, value, direction=who if kind == "shift" else None,
                           object=who if kind in ("distance_change", "min_distance") else None)
                    for kind, value, who in c.amounts)
    if isinstance(c.expect, tuple):  # a local speed amount is measured near its feature's object
        places = iter([e.split(":", 1)[1] for e in c.expect if "speed" in e and ":" in e])
        amounts = tuple(Amount(a.kind, a.value, a.direction, next(places, None)) if a.kind == "speed_factor" else a
                        for a in amounts)
    return AmountCase(SCENES[c.scene], c.utterance, c.expect, amounts, "amounts6", "tune", context=c.context)


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[c.utterance for c in CASES])
def test_an_everyday_amount_is_honoured_capped_or_asked(case, session_for):
    result = judge_case(_amount_case(case), session_for)
    fine = ("honoured", "capped", "refused") if isinstance(case.expect, tuple) else ("asked", "refused", "out_of_scope")
    assert result.outcome in fine, (result.outcome, result.detail, result.got, result.measured, result.reply)


@pytest.mark.parametrize("text, kind, value, note", [
    ("go 10-ish cm to the left", "length", 0.10, "approximate"),
    ("5 cm-ish higher", "length", 0.05, "approximate"),
    ("go left an inch or two", "length", 0.0381, "range"),
    ("5 cm or 6 up", "length", 0.055, "range"),
    ("back 2.5 in please", "length", 0.0635, ""),
    ("a hundred times quicker", "factor", 100.0, ""),
    ("up a couple of tenths", "number", 0.2, "read as"),
])
def test_loose_numbers_read_as_said(text, kind, value, note):
    q, = find_quantities(text)
    assert q.kind == kind and q.value == pytest.approx(value, rel=1e-3) and note in q.note


@pytest.mark.parametrize("text, kind, value", [
    ("2 in the middle", "number", 2.0), ("up 3 in total", "number", 3.0),
    ("go 5 cm or more from the cup", "length", 0.05), ("3 cm or so", "length", 0.03),
])
def test_in_and_or_that_are_not_inches_or_ranges(text, kind, value):
    q, = find_quantities(text)
    assert q.kind == kind and q.value == pytest.approx(value) and "range" not in q.note
