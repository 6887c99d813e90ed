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
- two bounds and no request: "not too quick and not too slow" went slower: asked;
- second round (new wordings, after the first round's mechanisms): how far off, not the
  change: "that's about 50% too slow" went SLOWER x0.5, "it's running twice as fast as it
  should" FASTER x2 (the factor is read the other way, with a note); durations in per cent
  ("take 50% longer", "30% less time": asked which way); any count of parts ("four fifths as
  fast", "an eighth of an inch": read as an inch); "0.15 units" (scene units, a bare number);
  one unit for the line ("3 cm up and 3 more to the right" asked "3 what?"); "the same" for
  the amount said before ("up 2 cm and the same to the left", refused as unclear); small
  words ("a smidgen", "the tiniest bit", "a whisker");
- fourth wordings: units misspelt ("up 5 centimters", "3 milimeters", "2 inchs": asked "5
  what?"; the typo corrector knows the unit words now), "forward ½ inch" and "back 1 ½ cm"
  (NFKC turned "½" into "1⁄2", read as two amounts; "1½" would have been eleven halves),
  "z +2 cm", "y -3cm" (out of scope: the sign is the number's), "another couple of
  centimetres" (out of scope), "3/4 of an inch" (two amounts);
- arithmetic on the change in effect: "reduce that by 1 cm", "add 1 cm to that", "take 1 cm off
  it" (out of scope) read as "1 cm less" / "1 cm more"; "reduce it by half" after a move as
  "make it half" (after a speed change it still asks);
- negations and verbs of approach before a minimum: "never gets closer than 14 cm" (read as a
  maximum, asked), "the gripper shouldn't come within 15 cm of the jug" (asked which way);
- set 5's two leftovers as classes: "left another 2 cm" ("left" read as the adjective of
  "another": asked which way) and "2 cm more from it" (asked which way).
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import pytest

from extract_chat.evaluation.amounts import (
    Amount,
    AmountCase,
    _bind_speed_objects,
    judge_case,
    make_session_factory,
)
from extract_chat.language.intensity import (
    find_quantities,
    parse_modifiers,
    reword_carried_units,
    reword_same_amount,
)

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"demo.json": ROOT / "scenes" / "demo.json", "feeding.json": ROOT / "scenes" / "feeding.json",
          "latte_rule.json": ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json",
          "latte_tub.json": ROOT / "extract_chat" / "data" / "amounts" / "latte_tub.json"}


class Case(NamedTuple):
    scene: str
    utterance: str
    expect: tuple[str, ...] | str
    amounts: tuple[tuple[str, float, str | None], ...]
    context: tuple[str, ...] = ()
    answer: str | None = None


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
    Case('demo.json', 'another 2 cm', ('z_cart_increase',), (('shift', 0.02, 'up'),), context=('go up 3 cm',)),
    Case('demo.json', 'same again but 3 cm', ('y_cart_decrease',), (('shift', 0.03, 'left'),), context=('move left 2 cm',)),
    Case('demo.json', 'do that again, 1 cm this time', ('x_cart_increase',), (('shift', 0.01, 'forward'),), context=('forward 4 cm',)),
    Case('demo.json', 'undo half of that', ('z_cart_increase',), (('shift', -0.02, 'up'),), context=('go up 4 cm',)),
    Case('demo.json', 'take back half of it', ('y_cart_decrease',), (('shift', -0.03, 'left'),), context=('go left 6 cm',)),
    Case('demo.json', 'halve it again', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('run at half speed',)),
    Case('demo.json', 'slow it by half once more', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('slow down by half',)),
    Case('demo.json', 'and another 20% on top', ('speed_decrease',), (('speed_factor', 0.8, None),), context=('make it half as fast',)),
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
    Case('demo.json', 'undo a third of that', ('z_cart_decrease',), (('shift', -0.01, 'down'),), context=('go down 3 cm',)),
    Case('demo.json', 'take a quarter of it back', ('y_cart_decrease',), (('shift', -0.01, 'left'),), context=('left 4 cm',)),
    Case('demo.json', 'roll back half of that', ('x_cart_increase',), (('shift', -0.02, 'forward'),), context=('forward 4 cm',)),
    Case('demo.json', 'halve the speed again', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('go at half speed',)),
    Case('demo.json', 'ok halve that again', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('slow down by half',)),
    Case('demo.json', 'another 10% on top of that', ('speed_decrease',), (('speed_factor', 0.9, None),), context=('20% slower',)),
    Case('demo.json', 'slower still, 10% more', ('speed_decrease',), (('speed_factor', 0.9, None),), context=('half speed',)),
    Case('demo.json', 'slow down by half once more', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'make it 20 times faster', 'refuse', ()),
    Case('demo.json', 'run 8x faster', 'refuse', ()),
    Case('demo.json', 'not too fast and not too slow please', 'ask', ()),
    Case('demo.json', 'keep it not too quick, not too slow', 'ask', ()),
    Case('feeding.json', "double the spoon's speed", ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('latte_rule.json', 'halve its speed', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('latte_rule.json', 'up 0.1-ish', ('z_cart_increase',), (('shift', 0.1, 'up'),)),
    Case('demo.json', 'same again, 2 cm', ('y_cart_increase',), (('shift', 0.02, 'right'),), context=('right 3 cm',)),
    Case('demo.json', 'repeat that with 1 cm', ('z_cart_decrease',), (('shift', 0.01, 'down'),), context=('down 2 cm',)),
    Case('demo.json', '2 cm more of the same', ('y_cart_decrease',), (('shift', 0.02, 'left'),), context=('left 1 cm',)),
    Case('demo.json', 'now half a centimetre more', ('z_cart_increase',), (('shift', 0.005, 'up'),), context=('up 1 cm',)),
    Case('demo.json', 'another inch', ('x_cart_increase',), (('shift', 0.0254, 'forward'),), context=('forward 2 cm',)),
    Case('demo.json', 'one more centimetre please', ('obj_distance_decrease:apple',), (('distance_change', -0.01, 'apple'),), context=('closer to the apple by 2 cm',)),
    Case('demo.json', 'twice that', ('z_cart_increase',), (('shift', 0.02, 'up'),), context=('up 2 cm',)),
    Case('demo.json', 'a quarter more', ('y_cart_decrease',), (('shift', 0.01, 'left'),), context=('left 4 cm',)),
    Case('demo.json', 'make that 5 mm', ('z_cart_increase',), (('shift', -0.015, 'up'),), context=('up 2 cm',)),
    Case('demo.json', 'a bit less than that', ('z_cart_increase',), (('shift', -0.02, 'up'),), context=('go up 4 cm',)),
    Case('demo.json', '1 cm less', ('x_cart_decrease',), (('shift', -0.01, 'back'),), context=('back 3 cm',)),
    Case('demo.json', 'just 1 cm then', ('y_cart_increase',), (('shift', -0.02, 'right'),), context=('right 3 cm',)),
    Case('demo.json', 'up 1 cm, left 2 cm and forward 3 cm', ('z_cart_increase', 'y_cart_decrease', 'x_cart_increase'), (('shift', 0.01, 'up'), ('shift', 0.02, 'left'), ('shift', 0.03, 'forward'))),
    Case('demo.json', 'drop 2 cm then go 20% faster', ('z_cart_decrease', 'speed_increase'), (('shift', 0.02, 'down'), ('speed_factor', 1.2, None))),
    Case('demo.json', 'half an inch right and two centimetres up', ('y_cart_increase', 'z_cart_increase'), (('shift', 0.0127, 'right'), ('shift', 0.02, 'up'))),
    Case('demo.json', '3 cm further from the cup and half speed', ('obj_distance_increase:cup', 'speed_decrease'), (('distance_change', 0.03, 'cup'), ('speed_factor', 0.5, None))),
    Case('demo.json', 'slow down by a third near the bowl and move up 2 cm', ('obj_speed_decrease:bowl', 'z_cart_increase'), (('speed_factor', 0.6667, None), ('shift', 0.02, 'up'))),
    Case('latte_rule.json', 'move left 0.1 and forward 0.05', ('y_cart_decrease', 'x_cart_increase'), (('shift', 0.1, 'left'), ('shift', 0.05, 'forward'))),
    Case('demo.json', 'lower 1 cm plus keep 16 cm away from the cup', ('z_cart_decrease', 'obj_distance_increase:cup'), (('shift', 0.01, 'down'), ('min_distance', 0.16, 'cup'))),
    Case('demo.json', 'no closer than 17 cm to the cup', ('obj_distance_increase:cup',), (('min_distance', 0.17, 'cup'),)),
    Case('demo.json', 'stay at least 18 cm off the cup', ('obj_distance_increase:cup',), (('min_distance', 0.18, 'cup'),)),
    Case('demo.json', 'never within 14 cm of the jug', ('obj_distance_increase:water jug',), (('min_distance', 0.14, 'water jug'),)),
    Case('demo.json', 'maintain a 16 cm distance from the cup', ('obj_distance_increase:cup',), (('min_distance', 0.16, 'cup'),)),
    Case('demo.json', 'stay a safe 15 cm from the jug', ('obj_distance_increase:water jug',), (('min_distance', 0.15, 'water jug'),)),
    Case('demo.json', "don't come closer than 15 centimetres to the water jug", ('obj_distance_increase:water jug',), (('min_distance', 0.15, 'water jug'),)),
    Case('demo.json', "keep a hand's width from the bowl", 'ask', ()),
    Case('demo.json', 'keep a few centimetres from the bowl', 'ask', ()),
    Case('feeding.json', 'slow down by 40% near her mouth', ('obj_speed_decrease:mouth',), (('speed_factor', 0.6, 'mouth'),)),
    Case('latte_rule.json', 'go at 70% speed', ('speed_decrease',), (('speed_factor', 0.7, None),)),
    Case('demo.json', 'quarter speed please', ('speed_decrease',), (('speed_factor', 0.25, None),)),
    Case('demo.json', 'three quarters of the speed', ('speed_decrease',), (('speed_factor', 0.75, None),)),
    Case('demo.json', '1 and a half times as fast', ('speed_increase',), (('speed_factor', 1.5, None),)),
    Case('demo.json', 'run it 25 percent quicker', ('speed_increase',), (('speed_factor', 1.25, None),)),
    Case('demo.json', 'take 50% longer', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', 'make it take half as long', ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('demo.json', 'finish in half the time', ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('demo.json', 'make the motion last twice as long', ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', 'take 30% less time', ('speed_increase',), (('speed_factor', 1.4286, None),)),
    Case('demo.json', 'up three and a half cm', ('z_cart_increase',), (('shift', 0.035, 'up'),)),
    Case('demo.json', 'down 1 1/2 inches', ('z_cart_decrease',), (('shift', 0.0381, 'down'),)),
    Case('demo.json', 'forward one point five centimetres', ('x_cart_increase',), (('shift', 0.015, 'forward'),)),
    Case('demo.json', 'two and a half inches back', ('x_cart_decrease',), (('shift', 0.0635, 'back'),)),
    Case('demo.json', 'a quarter inch up', ('z_cart_increase',), (('shift', 0.0063, 'up'),)),
    Case('demo.json', 'an eighth of an inch lower', ('z_cart_decrease',), (('shift', 0.0032, 'down'),)),
    Case('demo.json', 'move left a millimetre or two', ('y_cart_decrease',), (('shift', 0.0015, 'left'),)),
    Case('demo.json', 'up by 2 to 3 centimetres', ('z_cart_increase',), (('shift', 0.025, 'up'),)),
    Case('demo.json', 'a few millimetres lower', 'ask', ()),
    Case('latte_rule.json', 'raise it by point one', ('z_cart_increase',), (('shift', 0.1, 'up'),)),
    Case('latte_rule.json', 'down a tenth', ('z_cart_decrease',), (('shift', 0.1, 'down'),)),
    Case('latte_rule.json', 'back by 0.1 and twice as fast', ('x_cart_decrease', 'speed_increase'), (('shift', 0.1, 'back'), ('speed_factor', 2.0, None))),
    Case('latte_rule.json', 'shift it right by two tenths', ('y_cart_increase',), (('shift', 0.2, 'right'),)),
    Case('latte_rule.json', 'raise the path 0.15 units', ('z_cart_increase',), (('shift', 0.15, 'up'),)),
    Case('latte_rule.json', 'lower by .05', ('z_cart_decrease',), (('shift', 0.05, 'down'),)),
    Case('latte_rule.json', 'up 0.1 then left 0.2', ('z_cart_increase', 'y_cart_decrease'), (('shift', 0.1, 'up'), ('shift', 0.2, 'left'))),
    Case('latte_rule.json', 'go 0.1 further from the rule', ('obj_distance_increase:rule',), (('distance_change', 0.1, 'rule'),)),
    Case('latte_rule.json', 'get 0.05 closer to the butternut squash', ('obj_distance_decrease:butternut squash',), (('distance_change', -0.05, 'butternut squash'),)),
    Case('latte_rule.json', 'keep at least 0.2 from the rule', ('obj_distance_increase:rule',), (('min_distance', 0.2, 'rule'),)),
    Case('latte_rule.json', 'speed up by 0.1', ('speed_increase',), (('speed_change', 0.1, None),)),
    Case('latte_tub.json', 'a bit faster, by 0.05', ('speed_increase',), (('speed_change', 0.05, None),)),
    Case('latte_tub.json', 'go down 0.05 near the tub', ('z_cart_decrease',), (('shift', 0.05, 'down'),)),
    Case('demo.json', 'up 3', 'ask', (('shift', 0.03, 'up'),), answer='cm'),
    Case('demo.json', 'lower it 15', 'ask', (('shift', 0.015, 'down'),), answer='mm'),
    Case('demo.json', 'move left 2 cm and twice as slow near the cup', ('y_cart_decrease', 'obj_speed_decrease:cup'), (('shift', 0.02, 'left'), ('speed_factor', 0.5, None))),
    Case('demo.json', 'go higher, by 3 cm', ('z_cart_increase',), (('shift', 0.03, 'up'),)),
    Case('demo.json', 'left please, about 2 cm', ('y_cart_decrease',), (('shift', 0.02, 'left'),)),
    Case('demo.json', 'closer to the apple: 3 cm', ('obj_distance_decrease:apple',), (('distance_change', -0.03, 'apple'),)),
    Case('demo.json', 'move right - 4 cm', ('y_cart_increase',), (('shift', 0.04, 'right'),)),
    Case('demo.json', 'up 2 cm and the same to the left', ('z_cart_increase', 'y_cart_decrease'), (('shift', 0.02, 'up'), ('shift', 0.02, 'left'))),
    Case('demo.json', '3 cm up and 3 more to the right', ('z_cart_increase', 'y_cart_increase'), (('shift', 0.03, 'up'), ('shift', 0.03, 'right'))),
    Case('demo.json', 'it needs to be 2 cm higher', ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('demo.json', 'could you bring it down by about an inch', ('z_cart_decrease',), (('shift', 0.0254, 'down'),)),
    Case('demo.json', "I'd like it 4 cm further from the bowl", ('obj_distance_increase:bowl',), (('distance_change', 0.04, 'bowl'),)),
    Case('demo.json', 'the path should be 3 cm more to the right', ('y_cart_increase',), (('shift', 0.03, 'right'),)),
    Case('demo.json', "it's 2 cm too low", ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('demo.json', "you're about 3 cm too close to the cup", ('obj_distance_increase:cup',), (('distance_change', 0.03, 'cup'),)),
    Case('demo.json', "it's running twice as fast as it should", ('speed_decrease',), (('speed_factor', 0.5, None),)),
    Case('demo.json', "that's about 50% too slow", ('speed_increase',), (('speed_factor', 1.5, None),)),
    Case('demo.json', '4 cm too far left', ('y_cart_increase',), (('shift', 0.04, 'right'),)),
    Case('feeding.json', 'the spoon comes in 2 cm too high', ('z_cart_decrease',), (('shift', 0.02, 'down'),)),
    Case('feeding.json', 'bring it an inch lower near his mouth', ('z_cart_decrease',), (('shift', 0.0254, 'down'),)),
    Case('demo.json', 'slow to 60%', ('speed_decrease',), (('speed_factor', 0.6, None),)),
    Case('demo.json', 'speed it up to 120%', ('speed_increase',), (('speed_factor', 1.2, None),)),
    Case('demo.json', 'cut speed by a fifth', ('speed_decrease',), (('speed_factor', 0.8, None),)),
    Case('demo.json', 'go four fifths as fast', ('speed_decrease',), (('speed_factor', 0.8, None),)),
    Case('demo.json', 'run at two thirds speed', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    Case('demo.json', 'make it 1.5 times as slow', ('speed_decrease',), (('speed_factor', 0.6667, None),)),
    # third wordings: written after both rounds, all right on their first run (none was tuned on)
    Case('demo.json', "it's moving about 30% too quickly", ('speed_decrease',), (('speed_factor', 0.7, None),)),
    Case('demo.json', 'this is twice as slow as it needs to be', ('speed_increase',), (('speed_factor', 2.0, None),)),
    Case('feeding.json', 'the spoon is 40% too slow near her mouth', ('obj_speed_increase:mouth',), (('speed_factor', 1.4, 'mouth'),)),
    Case('demo.json', 'it takes 20% longer than it should', ('speed_increase',), (('speed_factor', 1.25, None),)),
    Case('demo.json', 'make it take 25 percent less time', ('speed_increase',), (('speed_factor', 1.333, None),)),
    Case('demo.json', 'run at seven tenths of the speed', ('speed_decrease',), (('speed_factor', 0.7, None),)),
    Case('demo.json', 'three fifths as quick', ('speed_decrease',), (('speed_factor', 0.6, None),)),
    Case('demo.json', 'raise it three sixteenths of an inch', ('z_cart_increase',), (('shift', 0.0048, 'up'),)),
    Case('latte_tub.json', 'move it 0.05 units to the left', ('y_cart_decrease',), (('shift', 0.05, 'left'),)),
    Case('demo.json', '2 cm right and then 1 more up', ('y_cart_increase', 'z_cart_increase'), (('shift', 0.02, 'right'), ('shift', 0.01, 'up'))),
    Case('demo.json', 'go left 5 mm and forward 3', ('y_cart_decrease', 'x_cart_increase'), (('shift', 0.005, 'left'), ('shift', 0.003, 'forward'))),
    Case('demo.json', 'back 3 cm and as much to the right', ('x_cart_decrease', 'y_cart_increase'), (('shift', 0.03, 'back'), ('shift', 0.03, 'right'))),
    Case('demo.json', 'forward an inch, then the same amount down', ('x_cart_increase', 'z_cart_decrease'), (('shift', 0.0254, 'forward'), ('shift', 0.0254, 'down'))),
    Case('demo.json', 'nudge it a smidgen to the right', ('y_cart_increase',), ()),
    Case('demo.json', 'halve the speed once more', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('half speed please',)),
    Case('demo.json', 'undo a quarter of it', ('x_cart_increase',), (('shift', -0.01, 'forward'),), context=('forward 4 cm',)),
    Case('demo.json', 'take back 50% of that', ('z_cart_decrease',), (('shift', -0.02, 'down'),), context=('down 4 cm',)),
    Case('demo.json', 'ok now another 15% on top', ('speed_increase',), (('speed_factor', 1.15, None),), context=('10% faster',)),
    Case('demo.json', 'a bit quicker again, 10% more', ('speed_increase',), (('speed_factor', 1.1, None),), context=('go 10% faster',)),
    Case('demo.json', 'make it thirty times quicker', 'refuse', ()),
    Case('demo.json', 'give the cup a clearance of 17 cm', ('obj_distance_increase:cup',), (('min_distance', 0.17, 'cup'),)),
    Case('demo.json', 'move left 2 cm but stay 13 cm away from the bowl', ('y_cart_decrease', 'obj_distance_increase:bowl'), (('shift', 0.02, 'left'), ('min_distance', 0.13, 'bowl'))),
    Case('demo.json', 'lower it 1 cm, keeping at least 17 cm from the cup', ('z_cart_decrease', 'obj_distance_increase:cup'), (('shift', 0.01, 'down'), ('min_distance', 0.17, 'cup'))),
    Case('demo.json', 'go up 15-ish mm', ('z_cart_increase',), (('shift', 0.015, 'up'),)),
    Case('demo.json', 'left by a couple of inches or so', ('y_cart_decrease',), (('shift', 0.0508, 'left'),)),
    Case('demo.json', 'a millimetre or three lower', ('z_cart_decrease',), (('shift', 0.002, 'down'),)),
    Case('demo.json', 'up 2.5 in', ('z_cart_increase',), (('shift', 0.0635, 'up'),)),
    Case('demo.json', 'not too fast but not too slow', 'ask', ()),
    # set 5's two leftovers as classes, in words of our own: a direction word before "another" / "half"
    # (read as an adjective: asked which way), a length then "more from" / "more towards" (asked)
    Case('demo.json', 'right another inch', ('y_cart_increase',), (('shift', 0.0254, 'right'),), context=('right 2 cm',)),
    Case('demo.json', 'back another 3 cm', ('x_cart_decrease',), (('shift', 0.03, 'back'),), context=('up 2 cm', 'back 1 cm')),
    Case('demo.json', 'right half a centimetre', ('y_cart_increase',), (('shift', 0.005, 'right'),)),
    Case('demo.json', '1 cm more towards it', ('obj_distance_decrease:bowl',), (('distance_change', -0.01, 'bowl'),), context=('closer to the bowl by 2 cm',)),
    Case('demo.json', 'keep 3 cm more from the jug', ('obj_distance_increase:water jug',), (('distance_change', 0.03, 'water jug'),)),
    Case('demo.json', '2 cm more from the apple', ('obj_distance_increase:apple',), (('distance_change', 0.02, 'apple'),)),
    Case('demo.json', '1 cm more away from it', ('obj_distance_increase:water jug',), (('distance_change', 0.01, 'water jug'),), context=('2 cm further from the jug',)),
    # fourth wordings: units misspelt ("centimters"), "½" (NFKC made it "1⁄2"), "z +2 cm", "another couple of"
    Case('demo.json', 'do the same for the bowl, 3 cm', ('obj_distance_increase:bowl',), (('distance_change', 0.03, 'bowl'),), context=('2 cm further from the cup',)),
    Case('demo.json', 'again but 1 cm', ('z_cart_increase',), (('shift', 0.01, 'up'),), context=('up 3 cm',)),
    Case('demo.json', 'another couple of centimetres', ('y_cart_increase',), (('shift', 0.02, 'right'),), context=('right 1 cm',)),
    Case('demo.json', 'a further 5 mm', ('x_cart_decrease',), (('shift', 0.005, 'back'),), context=('back 2 cm',)),
    Case('demo.json', '2 more cm please', ('z_cart_decrease',), (('shift', 0.02, 'down'),), context=('down 1 cm',)),
    Case('demo.json', 'even slower, by half', ('speed_decrease',), (('speed_factor', 0.5, None),), context=('slow down by 20%',)),
    Case('latte_tub.json', 'speed up 0.05 near the tub', ('obj_speed_increase:tub',), (('speed_change', 0.05, 'tub'),)),
    Case('demo.json', 'by 3 cm, go lower', ('z_cart_decrease',), (('shift', 0.03, 'down'),)),
    Case('demo.json', 'higher (3 cm)', ('z_cart_increase',), (('shift', 0.03, 'up'),)),
    Case('demo.json', 'lower [2cm]', ('z_cart_decrease',), (('shift', 0.02, 'down'),)),
    Case('demo.json', '3 cm: left', ('y_cart_decrease',), (('shift', 0.03, 'left'),)),
    Case('demo.json', 'up 5 centimters', ('z_cart_increase',), (('shift', 0.05, 'up'),)),
    Case('demo.json', 'down 3 milimeters', ('z_cart_decrease',), (('shift', 0.003, 'down'),)),
    Case('demo.json', 'left 2 inchs', ('y_cart_decrease',), (('shift', 0.0508, 'left'),)),
    Case('demo.json', 'right 4 centimetres', ('y_cart_increase',), (('shift', 0.04, 'right'),)),
    Case('demo.json', 'up 0.5cm', ('z_cart_increase',), (('shift', 0.005, 'up'),)),
    Case('demo.json', 'forward ½ inch', ('x_cart_increase',), (('shift', 0.0127, 'forward'),)),
    Case('demo.json', 'down 1/2 inch', ('z_cart_decrease',), (('shift', 0.0127, 'down'),)),
    Case('demo.json', 'back 1 ½ cm', ('x_cart_decrease',), (('shift', 0.015, 'back'),)),
    Case('demo.json', 'left 5,0 cm', ('y_cart_decrease',), (('shift', 0.05, 'left'),)),
    Case('feeding.json', 'bring the spoon 3 cm closer to her mouth', ('obj_distance_decrease:mouth',), (('distance_change', -0.03, 'mouth'),)),
    Case('feeding.json', 'keep the spoon at least 10 cm from the bowl', ('obj_distance_increase:bowl',), (('min_distance', 0.1, 'bowl'),)),
    Case('demo.json', '+2 cm up', ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('demo.json', 'z +2 cm', ('z_cart_increase',), (('shift', 0.02, 'up'),)),
    Case('demo.json', 'y -3cm', ('y_cart_decrease',), (('shift', 0.03, 'left'),)),
    Case('demo.json', 'up by a centimetre and a half', ('z_cart_increase',), (('shift', 0.015, 'up'),)),
    Case('demo.json', 'one centimetre and a half lower', ('z_cart_decrease',), (('shift', 0.015, 'down'),)),
    # "mil" was asked here (a US mil is a thousandth of an inch); set 8's author wrote "scooch it right by
    # twenty mil" for 20 mm, the everyday reading, so round 9 reads it as millimetres and says so
    Case('demo.json', 'up ten mil', ('z_cart_increase',), (('shift', 0.01, 'up'),)),
    Case('demo.json', 'down 2 mils', ('z_cart_decrease',), (('shift', 0.002, 'down'),)),
    # fifth wordings: amounts it cannot honour (all asked or refused on their first run), and arithmetic on
    # the change in effect ("reduce that by 1 cm", "add 1 cm to that": out of scope; the last six of the
    # arithmetic lines were written after the mechanism and right on their first run)
    Case('demo.json', 'go 10 cm/s', 'refuse', ()),
    Case('demo.json', 'move at 5 cm per second', 'refuse', ()),
    Case('demo.json', 'take 3 seconds less', 'refuse', ()),
    Case('demo.json', 'tilt the gripper 30 degrees', 'refuse', ()),
    Case('demo.json', 'lower it by 2 kg', 'refuse', ()),
    Case('demo.json', 'stay within 5 cm of the cup', 'refuse', ()),
    Case('demo.json', 'exactly 10 cm above the table', 'refuse', ()),
    Case('demo.json', 'go to a height of 20 cm', 'refuse', ()),
    Case('demo.json', 'move 3 cm closer to the wall', 'refuse', ()),
    Case('demo.json', '1000 mm up', 'refuse', ()),
    Case('demo.json', 'speed up to 0.5 m/s', 'refuse', ()),
    Case('demo.json', 'make the whole thing take 10 seconds', 'refuse', ()),
    Case('demo.json', 'move 2 feet to the left', 'refuse', ()),
    Case('demo.json', 'go up 3 cm in 2 seconds', 'refuse', ()),
    Case('demo.json', 'wait 2 s then go up 2 cm', 'refuse', ()),
    Case('demo.json', 'rotate 90° and up 1 cm', 'refuse', ()),
    Case('demo.json', 'up 2 cm and then pause for a second', 'refuse', ()),
    Case('demo.json', "keep about a hand's breadth from the jug", 'refuse', ()),
    Case('demo.json', 'move it a few inches right', 'refuse', ()),
    Case('demo.json', 'squeeze 5 N harder', 'refuse', ()),
    Case('demo.json', 'double it', ('z_cart_increase',), (('shift', 0.02, 'up'),), context=('go up 2 cm',)),
    Case('demo.json', 'and again', ('y_cart_decrease',), (('shift', 0.02, 'left'),), context=('left 2 cm',)),
    Case('demo.json', 'same again', ('obj_distance_increase:cup',), (('distance_change', 0.02, 'cup'),), context=('2 cm further from the cup',)),
    Case('demo.json', 'once more but half as much', ('z_cart_decrease',), (('shift', 0.02, 'down'),), context=('down 4 cm',)),
    # round 9: a length after "too much" is how far back from where the path is now (sets 7 and 8 read it so), on
    # top, the opposite way; the path is the one "forward by the rest instead" gave
    Case('demo.json', 'that was too much, take off 1 cm', ('x_cart_decrease',), (('shift', 0.01, 'back'),), context=('forward 3 cm',)),
    Case('demo.json', 'reduce that by 1 cm', ('z_cart_increase',), (('shift', -0.01, 'up'),), context=('up 3 cm',)),
    Case('demo.json', 'add 1 cm to that', ('z_cart_increase',), (('shift', 0.01, 'up'),), context=('up 3 cm',)),
    Case('demo.json', 'make it 5 cm in total', ('y_cart_increase',), (('shift', 0.02, 'right'),), context=('right 3 cm',)),
    Case('demo.json', 'now make it a total of 4 cm', ('z_cart_decrease',), (('shift', 0.02, 'down'),), context=('down 2 cm',)),
    Case('demo.json', 'slow it down another 10 percent', ('speed_decrease',), (('speed_factor', 0.9, None),), context=('20% slower',)),
    Case('demo.json', 'even faster, another 10%', ('speed_increase',), (('speed_factor', 1.1, None),), context=('10% faster',)),
    Case('demo.json', 'shave 5 mm off that', ('x_cart_increase',), (('shift', -0.005, 'forward'),), context=('forward 2 cm',)),
    Case('demo.json', 'subtract 1 cm', ('z_cart_decrease',), (('shift', -0.01, 'down'),), context=('down 3 cm',)),
    Case('demo.json', 'extend it by 1 cm', ('y_cart_increase',), (('shift', 0.01, 'right'),), context=('right 2 cm',)),
    Case('demo.json', 'tack on another centimetre', ('z_cart_increase',), (('shift', 0.01, 'up'),), context=('up 1 cm',)),
    Case('demo.json', 'shrink that by a third', ('y_cart_decrease',), (('shift', -0.01, 'left'),), context=('left 3 cm',)),
    Case('demo.json', 'lengthen the move by 2 cm', ('x_cart_decrease',), (('shift', 0.02, 'back'),), context=('back 1 cm',)),
    Case('demo.json', 'take 1 cm off it', ('z_cart_increase',), (('shift', -0.01, 'up'),), context=('up 3 cm',)),
    Case('demo.json', 'reduce it by half', ('z_cart_increase',), (('shift', -0.02, 'up'),), context=('up 4 cm',)),
    # sixth wordings (written last; 25 of 28 right on their first run, as on main; the two minimums then fixed:
    # "never gets closer than", "shouldn't come within")
    Case('demo.json', 'can you lower the whole path by roughly 2 centimetres', ('z_cart_decrease',), (('shift', 0.02, 'down'),)),
    Case('demo.json', 'shift everything 15 millimetres towards the right', ('y_cart_increase',), (('shift', 0.015, 'right'),)),
    Case('demo.json', 'please take it up one inch', ('z_cart_increase',), (('shift', 0.0254, 'up'),)),
    Case('demo.json', 'bring it back toward me 3 cm', ('x_cart_decrease',), (('shift', 0.03, 'back'),)),
    Case('demo.json', 'move away from the apple by 4 cm', ('obj_distance_increase:apple',), (('distance_change', 0.04, 'apple'),)),
    Case('demo.json', 'get 2 centimetres nearer the bowl', ('obj_distance_decrease:bowl',), (('distance_change', -0.02, 'bowl'),)),
    Case('demo.json', 'at least 17 cm clearance from the cup please', ('obj_distance_increase:cup',), (('min_distance', 0.17, 'cup'),)),
    Case('demo.json', 'make sure it never gets closer than 14 cm to the jug', ('obj_distance_increase:water jug',), (('min_distance', 0.14, 'water jug'),)),
    Case('demo.json', 'always stay 16 cm or more from the cup', ('obj_distance_increase:cup',), (('min_distance', 0.16, 'cup'),)),
    Case('demo.json', 'minimum 13 cm from the bowl', ('obj_distance_increase:bowl',), (('min_distance', 0.13, 'bowl'),)),
    Case('demo.json', "the gripper shouldn't come within 15 cm of the jug", ('obj_distance_increase:water jug',), (('min_distance', 0.15, 'water jug'),)),
    Case('demo.json', 'go 3 times slower near the apple', ('obj_speed_decrease:apple',), (('speed_factor', 0.3333, None),)),
    Case('demo.json', 'slow it to a crawl, say a quarter of the speed', ('speed_decrease',), (('speed_factor', 0.25, None),)),
    Case('demo.json', 'speed up by 25%', ('speed_increase',), (('speed_factor', 1.25, None),)),
    Case('demo.json', 'reduce speed 40 percent', ('speed_decrease',), (('speed_factor', 0.6, None),)),
    Case('demo.json', 'go at 80 per cent of the speed', ('speed_decrease',), (('speed_factor', 0.8, None),)),
    Case('feeding.json', "half speed when it's near his mouth", ('obj_speed_decrease:mouth',), (('speed_factor', 0.5, None),)),
    Case('feeding.json', 'approach the mouth 30% slower', ('obj_speed_decrease:mouth',), (('speed_factor', 0.7, None),)),
    Case('latte_rule.json', 'increase speed by 0.1', ('speed_increase',), (('speed_change', 0.1, None),)),
    Case('latte_rule.json', 'reduce the speed by 0.05', ('speed_decrease',), (('speed_change', -0.05, None),)),
    Case('latte_rule.json', 'up by 0.1 and 0.05 to the right', ('z_cart_increase', 'y_cart_increase'), (('shift', 0.1, 'up'), ('shift', 0.05, 'right'))),
    Case('latte_rule.json', 'move 0.1 further away from the squash', ('obj_distance_increase:butternut squash',), (('distance_change', 0.1, 'butternut squash'),)),
    Case('demo.json', 'left 2 cm, up 1 cm, then 20% slower', ('y_cart_decrease', 'z_cart_increase', 'speed_decrease'), (('shift', 0.02, 'left'), ('shift', 0.01, 'up'), ('speed_factor', 0.8, None))),
    Case('demo.json', 'go 2 cm lower but 1.2 times faster', ('z_cart_decrease', 'speed_increase'), (('shift', 0.02, 'down'), ('speed_factor', 1.2, None))),
    Case('demo.json', 'forward 2 cm and keep at least 16 cm away from the cup', ('x_cart_increase', 'obj_distance_increase:cup'), (('shift', 0.02, 'forward'), ('min_distance', 0.16, 'cup'))),
    Case('demo.json', 'raise by 4', 'ask', (('shift', 0.04, 'up'),), answer='centimetres'),
    Case('demo.json', 'go left 10', 'ask', (('shift', 0.01, 'left'),), answer='millimetres'),
]


def _amount_case(c: Case) -> AmountCase:
    amounts = [Amount(kind, value, direction=who if kind == "shift" else None,
                      object=None if kind == "shift" else who) for kind, value, who in c.amounts]
    # a local speed amount is measured near its feature's object, as the dev sets' loader does
    return AmountCase(SCENES[c.scene], c.utterance, c.expect, _bind_speed_objects(c.expect, amounts), "amounts6",
                      "tune", context=c.context, answer=c.answer)


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[c.utterance for c in CASES])
def test_an_everyday_amount_is_honoured_capped_or_asked(case, session_for):
    result = judge_case(_amount_case(case), session_for)
    fine = ("honoured", "capped", "refused") if isinstance(case.expect, tuple) else ("asked", "refused", "out_of_scope")
    if case.answer is not None:  # asked first (a unit), then applied after the answer
        fine = ("honoured", "capped")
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


@pytest.mark.parametrize("text, factor", [
    ("that's about 50% too slow", 1.5), ("20% too fast", 0.8), ("it's running twice as fast as it should", 0.5),
    ("it goes 30% faster than it should be", 0.7), ("half as fast as I wanted", 2.0),
    ("make it twice as fast", 2.0), ("twice as fast as before", 2.0),  # requests, not how far off
])
def test_how_far_off_is_the_other_way(text, factor):
    m = parse_modifiers(text)
    assert m.factor == pytest.approx(factor) and m.implied == (("speed", 1 if factor > 1 else -1),)


@pytest.mark.parametrize("text, factor", [
    ("take 50% longer", 1 / 1.5), ("take 30% less time", 1 / 0.7), ("finish 20% sooner", 1.25),
    ("make it last 25% longer", 0.8), ("go four fifths as fast", 0.8), ("three tenths slower", 0.7),
])
def test_durations_in_per_cent_and_counted_parts(text, factor):
    assert parse_modifiers(text).factor == pytest.approx(factor)


def test_a_longer_move_is_not_a_duration():
    assert parse_modifiers("go 20% longer to the left").factor is None


@pytest.mark.parametrize("text, said", [
    ("3 cm up and 3 more to the right", "3 cm up and 3 cm more to the right"),
    ("keep 15 cm from the cup and go up 2", "keep 15 cm from the cup and go up 2 cm"),  # "from" holds no "m"
    ("up 2", "up 2"), ("up 2 cm and 3 inches left", "up 2 cm and 3 inches left"),  # no unit, two units: as said
])
def test_one_unit_for_the_line(text, said):
    assert reword_carried_units(text) == said


@pytest.mark.parametrize("text, said", [
    ("up 2 cm and the same to the left", "up 2 cm and 2 cm to the left"),
    ("move left 3 cm, then as much forward", "move left 3 cm, then 3 cm forward"),
    ("go up and the same to the left", "go up and the same to the left"),  # nothing said to repeat
    ("up 2 cm, 1 cm left and the same forward", "up 2 cm, 1 cm left and the same forward"),  # which one?
])
def test_the_same_takes_the_one_amount_said_before(text, said):
    assert reword_same_amount(text) == said


@pytest.mark.parametrize("text", ["a smidgen lower", "the tiniest bit up", "a teeny bit forward", "a whisker closer",
                                  "a fraction lower"])
def test_small_words(text):
    assert parse_modifiers(text).intensity < 1


def test_the_bit_is_not_a_small_word():
    assert parse_modifiers("the bit near the cup is too low").intensity == 1


@pytest.mark.parametrize("text, said", [
    ("z +2 cm", "up 2 cm"), ("y -3cm", "left 3cm"), ("+2 cm in z", "2 cm up"), ("-3 cm along the y axis", "3 cm left"),
    ("the x- and y-axes", "the x- and y-axes"), ("size -2", "size -2"), ("z-score of 3", "z-score of 3"),
])
def test_signed_amounts_on_an_axis(text, said):
    from extract_chat.language.notation import read_axis_notation

    assert read_axis_notation(text)[0] == said


@pytest.mark.parametrize("text, metres", [("forward ½ inch", 0.0127), ("back 1 ½ cm", 0.015), ("1½ cm up", 0.015),
                                          ("up ¾ of an inch", 0.01905)])
def test_vulgar_fractions_survive_cleaning(text, metres):
    from extract_chat.language.matcher import clean_utterance

    q, = find_quantities(clean_utterance(text))
    assert q.kind == "length" and q.value == pytest.approx(metres, rel=1e-3)


@pytest.mark.parametrize("typed, meant", [("up 5 centimters", "up 5 centimeters"), ("down 3 milimeters", "down 3 millimeters"),
                                          ("left 2 inchs", "left 2 inches")])
def test_misspelt_units(typed, meant):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed)[0] == meant

