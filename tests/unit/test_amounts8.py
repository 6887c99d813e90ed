"""Issue 15, eighth round: the amount classes set 7 showed failing, each fixed by a mechanism and
checked on wordings written for this round (none is in a data file; each list was run on the
code before its change and failed there). Every line runs through a real `Session` (the real
model, the xArm6 stage on the demo scene, or the LaTTe rule file) and the amounts judge
(`evaluation.amounts.judge_case`) reads the applied magnitude off the trajectories, as it does
for the dev sets.

Classes (the set 7 wordings first, then the mechanism, then fresh wordings of it; the wrong
features first):
- "back" of returning before another direction word ("too much, bring it back up 1 cm" after
  "down 3 cm" moved down at half the weight and BACK 1 cm): now read by the lead's polarity rule
  ("bring it back up" is up). amounts8's own reader of it (`language.returns`, commit 9440ed6)
  was left out at the merge: on the lead's validation set it turned one follow-up from refused
  into a wrong feature;
- a minimum said by how it is kept ("six inches clear of the jug at all times": a 15 cm push;
  "give the apple 22 cm minimum": asked which way): a distance kept all the time ("at all times",
  "always", "the whole time", "throughout") or "D clear of X" without a verb of moving is a
  minimum; "give" / "allow" / "leave" X D with a bound after the amount, and "X needs D minimum"
  ("the cup should get at least 20 cm of room") are minimums; "move 5 cm clear of the bowl" and
  "move 5 cm away ... the whole way" stay changes;
- a part of the speed said alone at the end of a compound's part ("right 25 mm and slower near the
  bowl, about half": the default x0.67 applied, the half dropped; "left 3 cm and slower overall,
  about a third" read "a third cm"): a bare "half" / "a third" / "a quarter" ending its part is a
  factor by the speed words of its own part or of the part before it (slower by it, or faster),
  and asked about when neither is about speed ("up 2 cm, half"); not a part of something ("in the
  second half", "the top half", "an inch and a half"); a factor alone after a speed part ("slower
  past the jug, say half speed": slowed there and everywhere) is that part's amount;
- follow-ups that lose the last turn's object or amount ("another couple of cm away" after "3 cm
  further from the cup" asked which object; "yep same again, that amount" was out of scope): a
  distance word without an object after a change of distance to one object is about that object
  (`followups.with_last_object`); a yes before a repeat ("yep", "yup", "sure") is a filler of it;
- an amount taken off the speed ("take 0.05 off the speed" on LaTTe, "knock about 20% off its
  speed", "go slower by about a tenth", "a touch slower, 10% off": asked which way, or "doesn't
  say how much"): a hedge before a part of the speed ("about", "roughly", "something like") is
  read past, and said in the note; a bare number taken off or added to the speed is a change
  in scene units (LaTTe's speed change; on a metric scene the unit is asked); "N% off" in a
  line about speed is slower (asked when the line's speed words say faster); verbs of taking
  some off ("trim", "shave", "lessen", "dial down") say slower, "bump", "crank up" faster.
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
SCENES = {"demo": ROOT / "scenes" / "demo.json",
          "latte": ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"}

# utterance | expected features, "ask" or "refuse" | amounts (kind:value[:direction or object]) | context (;;) | scene
LINES = """
shave roughly 15% off the pace | speed_decrease | speed_factor:0.85
cut its speed by around a quarter | speed_decrease | speed_factor:0.75
slow it down by roughly a fifth | speed_decrease | speed_factor:0.8
a little slower, 15% off | speed_decrease | speed_factor:0.85
knock something like 25% off the speed | speed_decrease | speed_factor:0.75
trim the pace by approximately 10% | speed_decrease | speed_factor:0.9
lessen its speed by a quarter | speed_decrease | speed_factor:0.75
faster, 10% off | ask
take 0.1 off its speed | speed_decrease | speed_change:-0.1 | | latte
knock 0.05 off the pace | speed_decrease | speed_change:-0.05 | | latte
add 0.1 to the speed | speed_increase | speed_change:0.1 | | latte
shave about 0.05 off the speed | speed_decrease | speed_change:-0.05 | | latte
put 0.05 on the speed | speed_increase | speed_change:0.05 | | latte
take 0.1 off its speed | ask
too far, raise it back up by a centimetre | z_cart_increase | shift:0.01:up | lower it 4 cm
overdid it, move it back up 2 cm | z_cart_increase | shift:0.02:up | go down 5 cm
too far, bring it back right 1 cm | y_cart_increase | shift:0.01:right | move left 3 cm
overshot, bring it back right by 1.5 cm | y_cart_increase | shift:0.015:right | go left 4 cm
move it back up 2 cm | z_cart_increase | shift:0.02:up
lower it back down 3 cm | z_cart_decrease | shift:0.03:down
too much, back up 1 cm | z_cart_increase | shift:0.01:up | down by 3 cm
stay 20 cm clear of the cup the whole time | obj_distance_increase:cup | min_distance:0.20:cup
always 18 cm clear of the apple | obj_distance_increase:apple | min_distance:0.18:apple
the bowl needs 18 cm minimum | obj_distance_increase:bowl | min_distance:0.18:bowl
allow the jug 20 cm minimum | obj_distance_increase:water jug | min_distance:0.20:water jug
leave the bowl 16 cm minimum | obj_distance_increase:bowl | min_distance:0.16:bowl
give the cup 20 cm, minimum | obj_distance_increase:cup | min_distance:0.20:cup
20 cm clear of the bowl | obj_distance_increase:bowl | min_distance:0.20:bowl
move 5 cm clear of the bowl | obj_distance_increase:bowl | distance_change:0.05:bowl
move 5 cm away from the bowl the whole way | obj_distance_increase:bowl | distance_change:0.05:bowl
up 2 cm and slower near the cup, roughly half | z_cart_increase,obj_speed_decrease:cup | shift:0.02:up,speed_factor:0.5:cup
forward 2 cm then slower near the cup, maybe half | x_cart_increase,obj_speed_decrease:cup | shift:0.02:forward,speed_factor:0.5:cup
left 3 cm and slower overall, about a third | y_cart_decrease,speed_decrease | shift:0.03:left,speed_factor:0.6667
raise it 1 cm, slower past the jug, say half speed | z_cart_increase,obj_speed_decrease:water jug | shift:0.01:up,speed_factor:0.5:water jug
down 2 cm and slower near the bowl about half | z_cart_decrease,obj_speed_decrease:bowl | shift:0.02:down,speed_factor:0.5:bowl
up 2 cm, half | ask
a further 2 cm away | obj_distance_increase:bowl | distance_change:0.02:bowl | move 2 cm away from the bowl
2 cm more away | obj_distance_increase:bowl | distance_change:0.02:bowl | keep 3 cm further from the bowl
another cm closer | obj_distance_decrease:apple | distance_change:-0.01:apple | 2 cm closer to the apple
yes do that again, same distance | z_cart_increase | shift:0.02:up | go up 2 cm
yup, again, that amount | y_cart_decrease | shift:0.03:left | go left 3 cm
"""


CASES = [amount_case(line, "amounts8", SCENES) for line in LINES.strip().splitlines()]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[f"{c.utterance} [{c.scene_path.stem}]" for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    judged_amount(case, session_for)


@pytest.mark.parametrize("text, said", [
    ("knock about 20% off its speed", "about 20% slower"),
    ("take 0.05 off the speed", "slower by 0.05"),
    ("add 0.1 to the pace", "faster by 0.1"),
    ("take 0.02 off the height", "lower by 0.02"),
    ("take 2 off the time", "take 2 off the time"),  # 2 what: left to be asked about
])
def test_a_hedged_or_bare_amount_taken_off_a_quantity(text, said):
    assert reword_amount_on_a_quantity(text) == said


def test_a_hedged_part_of_the_speed_is_read_and_said_approximate():
    m = parse_modifiers("go slower by about a tenth")
    assert m.factor == pytest.approx(0.9)
    assert any("approximate" in n for n in m.notes)
    assert parse_modifiers("about half the speed").factor == pytest.approx(0.5)


def test_per_cent_off_is_slower_only_in_a_line_about_speed():
    assert parse_modifiers("a touch slower, 10% off").factor == pytest.approx(0.9)
    assert parse_modifiers("faster, 10% off").factor is None  # the words say faster: asked
    assert [q.kind for q in find_quantities("left 2 cm, 10% off")] == ["length", "unknown"]
    assert [q.kind for q in find_quantities("10% off")] == ["unknown"]  # of what? asked


@pytest.mark.parametrize("context, line", [
    ("go up 4 cm", "too much, add 1 cm"),  # both ways at once
    ("go up 2 cm", "another 2 cm closer"),  # no object in the change in effect: which one?
])
def test_an_unclear_take_back_moves_nothing(context, line, session_for):
    session = session_for(SCENES["demo"])
    session.handle(context)
    before = session.current
    reply = session.handle(line)
    assert session.current is before, reply.text


@pytest.mark.parametrize("text, said", [
    ("give the apple 22 cm minimum", "keep at least 22 cm from the apple"),
    ("the bowl needs 18 cm minimum", "keep at least 18 cm from the bowl"),
    ("the cup should get at least 20 cm of room", "keep at least 20 cm from the cup"),
    ("the arm needs 5 cm of room", "the arm needs 5 cm of room"),  # the arm itself: no object
    ("leave the cup 2 cm higher", "leave the cup 2 cm higher"),  # no bound, no room: not a minimum
])
def test_a_minimum_said_of_the_object(text, said):
    from extract_chat.language.intensity import reword_clearance
    assert reword_clearance(text) == said


@pytest.mark.parametrize("text, least", [
    ("six inches clear of the jug at all times", True), ("always 18 cm clear of the apple", True),
    ("20 cm clear of the bowl", True), ("move 5 cm clear of the bowl", False),
    ("move 5 cm away from the bowl the whole way", False), ("5 cm further from the cup at all times", False),
])
def test_a_distance_kept_all_the_time_is_a_minimum(text, least):
    assert parse_modifiers(text).at_least is least


@pytest.mark.parametrize("text, kinds", [
    ("slower near the bowl, about half", [("factor", 0.5)]),
    ("faster, about half", [("factor", 1.5)]),
    ("up 2 cm, half", [("length", 0.02), ("unknown", None)]),
    ("slow down in the second half", []),
    ("only do the top half", []),
    ("up an inch and a half", [("length", 0.0381)]),
])
def test_a_part_of_the_speed_said_alone(text, kinds):
    got = find_quantities(text)
    assert [q.kind for q in got] == [k for k, _ in kinds]
    for q, (_, value) in zip(got, kinds, strict=True):
        if value is not None:
            assert q.value == pytest.approx(value, rel=1e-3)
