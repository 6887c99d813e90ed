"""Issue 15, seventh round: amount wordings of set 6's classes, each a mechanism, checked on
wordings written for this round (none is in a data file; each list was run on the code before
its change and failed there). Every line runs through a real `Session` (the real model, the
xArm6 stage on the demo scene) and the amounts judge (`evaluation.amounts.judge_case`) reads
the applied magnitude off the trajectories, as it does for the dev sets.

Classes (the first wordings seen failing, then the mechanism, then fresh wordings of it):
- a per cent without a way word of the amount reader's own ("a touch slower, maybe 15%", "25%
  snappier", "pick up the pace by 30%", "dial the speed back by 25%": asked "can't use '15%'"):
  its way is the direction lexicon's strong speed reading of its part, or of the line when its
  part is the amount and hedges ("maybe", "say", "like", "call it"); an idiom the lexicon reads
  whole after "N% more/less" is still asked about (the lexicon read "sluggish" alone as a
  complaint, so faster), unless the idiom holds the comparative (safety8's "more sluggish" is
  slower, so "10 per cent more sluggish" is x0.9: the lead's review of round 8);
- minimum bounds said after the amount or negated ("six inches or more away from", "16 cm
  minimum distance to", "15 cm min from", "never under 15 cm from", "never less than 6 inches":
  asked which way, or moved 15 cm further as a change), "give the jug no less than 13 cm", and
  the distance named first with a bound ("keep the clearance to the apple at 15 cm minimum");
  without a bound ("keep the distance to the apple at 15 cm") it is an exact distance, asked;
- follow-ups: "and one final centimetre" (out of scope), "just one more cm of that" (set the
  amount to 1 cm: 1 cm BACK from where it was), "2 more centimetres from it" (asked which way),
  "bit more, another 25%" (out of scope), "even slower, half of that" (kept x0.8, dropped the
  half: now asked);
- a speed change said "there" after a change near one object ("and 20% slower there too"
  slowed the whole motion): the speed near that object;
- an amount taken off or added to a quantity ("take a good inch off the height" asked which
  way, "go 2 cm left, then take a third off the speed" read "a third cm", "add 3 cm to the gap
  between it and the apple"), "drop by a quarter inch" (read as "by a quarter", a factor);
- a part of a compound that is only an amount ("move forward, about 2 cm, and slow down by a
  quarter": asked "2 amounts, 1 used") is the amount of the part before it; an amount no part takes
  is counted before one is shared ("up, 5 seconds, and left 2 cm" moved up 2 cm and left 2 cm,
  dropping the 5 seconds: now asked);
- a length said by a thing's size ("a finger's width lower", "left a thumb's width": the plain
  7 cm step, the amount dropped): asked how much.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.evaluation.amounts import (
    make_session_factory,
)
from extract_chat.language.intensity import (
    find_quantities,
    parse_modifiers,
    reword_amount_on_a_quantity,
)
from tests.conftest import amount_case, judged_amount

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "scenes" / "demo.json"

# utterance | expected features, "ask" or "refuse" | amounts (kind:value[:direction or object]) | context (;;)
LINES = """
a touch slower, maybe 15% | speed_decrease | speed_factor:0.85
quicker please, something like 20 percent | speed_increase | speed_factor:1.2
make it 25% snappier | speed_increase | speed_factor:1.25
pick up the pace by 30% | speed_increase | speed_factor:1.3
ease off the speed a little, say 20 percent | speed_decrease | speed_factor:0.8
a tad faster, around 10% | speed_increase | speed_factor:1.1
can it be 15 percent brisker | speed_increase | speed_factor:1.15
bit quicker, call it 15% | speed_increase | speed_factor:1.15
slower - around 30 percent | speed_decrease | speed_factor:0.7
30% peppier | speed_increase | speed_factor:1.3
could you make it 20 per cent gentler | speed_decrease | speed_factor:0.8
dial the speed back by 25% | speed_decrease | speed_factor:0.75
step on it, 40% | speed_increase | speed_factor:1.4
relax the pace 10 percent | speed_decrease | speed_factor:0.9
20% more leisurely | speed_decrease | speed_factor:0.8
10 per cent more sluggish | speed_decrease | speed_factor:0.9
not less than 14 cm from the bowl | obj_distance_increase:bowl | min_distance:0.14:bowl
never under 15 centimetres from the cup | obj_distance_increase:cup | min_distance:0.15:cup
six inches or more away from the apple | obj_distance_increase:apple | min_distance:0.1524:apple
keep 140 mm or more between the gripper and the bowl | obj_distance_increase:bowl | min_distance:0.14:bowl
a minimum of 16 cm clearance from the water jug | obj_distance_increase:water jug | min_distance:0.16:water jug
15 cm min from the cup | obj_distance_increase:cup | min_distance:0.15:cup
the jug needs no less than 15 cm of space | obj_distance_increase:water jug | min_distance:0.15:water jug
I want at least a good 14 cm between the apple and the arm | obj_distance_increase:apple | min_distance:0.14:apple
16 cm minimum distance to the bowl | obj_distance_increase:bowl | min_distance:0.16:bowl
no nearer than 15 cm to the cup please | obj_distance_increase:cup | min_distance:0.15:cup
stay no less than 14 cm from the cup | obj_distance_increase:cup | min_distance:0.14:cup
13 cm or more from the bowl at all times | obj_distance_increase:bowl | min_distance:0.13:bowl
keep the clearance to the apple at 15 cm minimum | obj_distance_increase:apple | min_distance:0.15:apple
at the very least 16 cm away from the jug | obj_distance_increase:water jug | min_distance:0.16:water jug
a 15 cm minimum gap from the cup | obj_distance_increase:cup | min_distance:0.15:cup
it should never be less than 6 inches from the bowl | obj_distance_increase:bowl | min_distance:0.1524:bowl
14 cm min clearance around the apple | obj_distance_increase:apple | min_distance:0.14:apple
not closer than 150 mm to the water jug | obj_distance_increase:water jug | min_distance:0.15:water jug
give the bowl at a minimum 14 cm | obj_distance_increase:bowl | min_distance:0.14:bowl
the distance to the cup should be at least 15 cm | obj_distance_increase:cup | min_distance:0.15:cup
the min gap from the bowl is 14 cm | obj_distance_increase:bowl | min_distance:0.14:bowl
keep the distance to the apple at 15 cm | ask
one more inch | z_cart_increase | shift:0.0254:up | go up 2 cm
and one final centimetre | y_cart_decrease | shift:0.01:left | left 3 cm
just one more cm of that | x_cart_increase | shift:0.01:forward | forward 2 cm
another 5 cm | z_cart_increase | shift:0.05:up | go up 3 cm
a further 2 cm please | y_cart_increase | shift:0.02:right | move right 3 cm
2 more centimetres from it | obj_distance_increase:cup | distance_change:0.02:cup | move 3 cm further from the cup
and another 25 percent | speed_decrease | speed_factor:0.75 | slow down by 25%
same again | z_cart_increase | shift:0.03:up | up 3 cm
a final 2 cm | z_cart_increase | shift:0.02:up | raise it 3 cm
and just one more inch | y_cart_increase | shift:0.0254:right | go right 2 cm
another 3 cm of the same | x_cart_decrease | shift:0.03:back | back 2 cm
one extra centimetre from the bowl | obj_distance_increase:bowl | distance_change:0.01:bowl | move 2 cm further from the bowl
1 more cm away from it | obj_distance_increase:cup | distance_change:0.01:cup | 3 cm further from the cup
one last centimetre closer | obj_distance_decrease:bowl | distance_change:-0.01:bowl | 2 cm closer to the bowl
a further 10% | speed_decrease | speed_factor:0.9 | 10% slower
a little more, another 10% | speed_increase | speed_factor:1.1 | 20% faster
more please, another 15 percent | speed_decrease | speed_factor:0.85 | slow down 20%
even more, a further 20% | speed_increase | speed_factor:1.2 | 10% faster
slower still, another 10% | speed_decrease | speed_factor:0.9 | 20% slower
faster, another 10% | ask | | 20% slower
even slower, half of it | ask | | 20% slower
slower still there | obj_speed_decrease:apple | speed_factor:0.5:apple | half speed near the apple
and 20% slower there too | obj_speed_decrease:bowl | speed_factor:0.8:bowl | 30% slower near the bowl
a bit slower there, another 10% | obj_speed_decrease:cup | speed_factor:0.9:cup | slow down near the cup by 20%
even slower there, 25% less | obj_speed_decrease:water jug | speed_factor:0.75:water jug | half speed near the jug
take a good inch off the height | z_cart_decrease | shift:0.0254:down
knock a centimetre off the height | z_cart_decrease | shift:0.01:down
add an inch to the height please | z_cart_increase | shift:0.0254:up
shave 15% off the speed | speed_decrease | speed_factor:0.85
add a quarter to the speed | speed_increase | speed_factor:1.25
take 2 cm off the distance to the jug | obj_distance_decrease:water jug | distance_change:-0.02:water jug
add 3 cm to the gap between it and the apple | obj_distance_increase:apple | distance_change:0.03:apple
trim 20 percent off the time | speed_increase | speed_factor:1.25
go 2 cm left, then take a third off the speed | y_cart_decrease,speed_decrease | shift:0.02:left,speed_factor:0.6667
up a couple of centimetres | z_cart_increase | shift:0.02:up
half again as fast | speed_increase | speed_factor:1.5
no closer than a hand's width to the cup | ask
lower it 2cm | z_cart_decrease | shift:0.02:down
move left 2cms | y_cart_decrease | shift:0.02:left
20mm forward | x_cart_increase | shift:0.02:forward
back three quarters of a centimetre | x_cart_decrease | shift:0.0075:back
raise it twelve millimetres | z_cart_increase | shift:0.012:up
drop by a quarter inch | z_cart_decrease | shift:0.00635:down
go down a quarter inch | z_cart_decrease | shift:0.00635:down
3/4 cm to the right | y_cart_increase | shift:0.0075:right
left about an inch and a half | y_cart_decrease | shift:0.0381:left
forward a smidge, 5mm | x_cart_increase | shift:0.005:forward
down 1.5cms | z_cart_decrease | shift:0.015:down
a good 2 cm higher | z_cart_increase | shift:0.02:up
move forward, about 2 cm, and slow down by a quarter | x_cart_increase,speed_decrease | shift:0.02:forward,speed_factor:0.75
go left, 3 cm, then up, 2 cm | y_cart_decrease,z_cart_increase | shift:0.03:left,shift:0.02:up
faster, 20%, and lower it, 2 cm | speed_increase,z_cart_decrease | speed_factor:1.2,shift:0.02:down
up, 5 seconds, and left 2 cm | ask
about a finger's width lower | ask
left a thumb's width | ask
a pencil's width closer to the cup | ask
up the width of a finger | ask
go up and then left by three centimetres | z_cart_increase,y_cart_decrease | shift:0.03:left
3 cm lower, but give the bowl at least 14 cm | z_cart_decrease,obj_distance_increase:bowl | shift:0.03:down,min_distance:0.14:bowl
come down a third of an inch | z_cart_decrease | shift:0.00847:down
a notch slower, 10 percent or so | speed_decrease | speed_factor:0.9
cut speed by a fifth | speed_decrease | speed_factor:0.8
one more time but only 1 cm | z_cart_decrease | shift:0.01:down | down 2 cm
another 10 percent slower | speed_decrease | speed_factor:0.9 | 20% slower
raise it three-quarters of an inch | z_cart_increase | shift:0.01905:up
a hand span lower | ask
two finger widths to the left | ask
could it be maybe 20% nippier | speed_increase | speed_factor:1.2
14cm or further from the jug please | obj_distance_increase:water jug | min_distance:0.14:water jug
the gap to the apple must be 16 cm or more | obj_distance_increase:apple | min_distance:0.16:apple
slower still near there, 10% | obj_speed_decrease:cup | speed_factor:0.9:cup | 20% slower near the cup
"""


CASES = [amount_case(line, "amounts7", {"demo": DEMO}) for line in LINES.strip().splitlines()]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[c.utterance for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    judged_amount(case, session_for)


@pytest.mark.parametrize("text, said", [
    ("take a good inch off the height", "lower by an inch"),
    ("put another 2 cm on the height", "raise it by 2 cm"),
    ("knock 20% off the speed", "20% slower"),
    ("take half off the pace", "half slower"),
    ("add 2 cm to the gap to the cup", "2 cm further from the cup"),
    ("take 3 cm off the distance from the bowl", "3 cm closer to the bowl"),
    ("shave 10% off the time", "10% less time"),
    ("take 2 cm off the speed", "take 2 cm off the speed"),  # a length of a speed: left to be asked about
    ("add 20% to the height", "add 20% to the height"),
    ("take it off the table", "take it off the table"),
])
def test_an_amount_taken_off_a_quantity(text, said):
    assert reword_amount_on_a_quantity(text) == said


@pytest.mark.parametrize("text, value", [
    ("five inches or more from the jug", 0.127), ("16 cm minimum distance to the bowl", 0.16),
    ("15 cm min from the cup", 0.15), ("never under 15 centimetres from the cup", 0.15),
    ("it should never be less than 6 inches from the bowl", 0.1524), ("a good 16 cm at least from the cup", 0.16),
])
def test_a_bound_after_the_amount_or_negated_makes_a_minimum(text, value):
    m = parse_modifiers(text)
    assert m.at_least and m.amount_m == pytest.approx(value, rel=1e-3) and m.implied == (("distance", 1),)


@pytest.mark.parametrize("text", ["move 5 cm further from the cup", "go 3 cm closer to the bowl",
                                  "less than 10 cm from the cup", "move 2 cm away from the jug"])
def test_changes_and_maximums_are_not_minimums(text):
    assert not parse_modifiers(text).at_least


@pytest.mark.parametrize("text", ["even slower, half of that", "slower by half of that", "up 20% of it"])
def test_a_part_of_a_referent_is_asked_about(text):
    assert parse_modifiers(text).unclear is not None


@pytest.mark.parametrize("text", ["make it half as fast", "half the speed", "half an inch lower"])
def test_halves_that_say_how_much_are_not_parts_of_a_referent(text):
    assert parse_modifiers(text).unclear is None


def test_a_per_cent_takes_the_lexicon_s_way_but_not_after_more_of_an_idiom():
    assert parse_modifiers("make it 25% snappier").factor == pytest.approx(1.25)
    assert parse_modifiers("dial the speed back by 25%").factor == pytest.approx(0.75)
    assert parse_modifiers("10 per cent more sluggish").factor == pytest.approx(0.9)  # "more sluggish": slower
    assert parse_modifiers("go up 20%").factor is None  # no speed words: of what?
    q, = find_quantities("go up 20%")
    assert q.kind == "unknown"
