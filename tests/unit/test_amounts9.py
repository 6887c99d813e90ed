"""Issue 15, ninth round: the amount classes set 8 showed failing, each fixed by a mechanism and
checked on wordings written for this round (none is in a data file; each list was run on the code
before its change and failed there). Every line runs through a real `Session` (the real model, the
xArm6 stage on the demo or feeding scene, or the LaTTe rule file) and the amounts judge
(`evaluation.amounts.judge_case`) reads the applied magnitude off the trajectories.

Classes (set 8's wording first, then the mechanism):
- a motion towards a thing said beside a speed ("half speed coming up to her mouth" slowed
  everywhere AND moved the path into the mouth: a wrong feature): in a line that says a speed, an
  approach to a scene object ("coming up to", "as it comes in towards", "heading for", "on the way
  up to", "getting close to") is where the speed applies, said as "near" it
  (`local_speed.read_approach_place`); a line without a speed word keeps it;
- follow-ups that lost the last change's object, unit or way:
  - room said of the change in effect ("2 more cm of room then" was refused, "2 cm more room please"
    asked which object): after a change away from one object, room is that change
    (`followups._room_or_those`);
  - a count "of those" ("another 2 of those" was refused): the unit of the change in effect, asked
    when it had none; "one more of those" stays a repeat;
  - per cent again with "again" after it ("ok now 10% more again" was refused); "slower by 10%" as a
    session's first line was asked "10% of what?" (it says both);
  - a hedge opening a clause before the amount ("bit more, say 2 cm" was asked: "say" read as a word
    of its own): approximate, as "about 2 cm" (`intensity.reword_clause_hedges`, `_CLAUSE_HEDGE`);
  - an overshoot with a length ("bit too far, 1 cm the other way" asked which object, "too far, knock
    a centimetre off that" was refused as touching): the opposite of the change by that length, on top
    of where the path is now (`followups._back_from_here`; the path is the one "the rest instead" gave);
- units and amounts: "mil" after a number is a millimetre ("scooch it right by twenty mil" asked "20
  what?"; "thanks a mil" is no length); one amount said again exactly ("nudge it up a couple of
  centimetres, call it 2" asked "I read 2 amounts"; "a few mm, say 5" asked "not a number"): the exact
  one, in the first one's unit (`intensity._restated`); "up 2 cm, 3 cm left" stays two;
- two distance changes by an amount in one line ("further from the cup by 2 cm and 4 cm closer to the
  apple" ended 1.2 cm CLOSER to the cup, and the reply said 14.7 -> 16.7 cm: the second push acts
  where the first one's closest point is): solved together, each measured on the whole line's path;
  a part the other one still holds back is capped and says so (`pipeline._joint_distances`);
- "ok now twice that" after half speed was asked, and the question says both readings (round 10: a
  factor of the speed it has now, as sets 8 and 9 read it, `followups._speed_scaled`; it said
  "could mean more than one factor");
- "back" after an overshoot ("too much, move back 1 cm" after a move down took half of it back AND
  moved back 1 cm): asked, back the way it came or backwards, unless the change was a move forward.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.evaluation.amounts import make_session_factory
from extract_chat.language.local_speed import read_approach_place
from tests.conftest import amount_case, judged_amount, module_strings, tuning_utterances

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"demo": ROOT / "scenes" / "demo.json",
          "feeding": ROOT / "scenes" / "feeding.json",
          "latte": ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"}

# utterance | expected features, "ask" or "refuse" | amounts (kind:value[:direction or object]) | context (;;) | scene
LINES = """
half speed as it comes up to the bowl | obj_speed_decrease:bowl | speed_factor:0.5:bowl
30% slower coming in towards the bowl | obj_speed_decrease:bowl | speed_factor:0.7:bowl
a third slower on the way up to the jug | obj_speed_decrease:water jug | speed_factor:0.667:water jug
half speed coming in to the mouth | obj_speed_decrease:mouth | speed_factor:0.5:mouth | | feeding
another 3 cm of space | obj_distance_increase:bowl | distance_change:0.03:bowl | further from the bowl by 2 cm
1 cm more clearance please | obj_distance_increase:water jug | distance_change:0.01:water jug | keep 2 cm further from the jug
a bit more room, 1 cm | obj_distance_increase:bowl | distance_change:0.01:bowl | keep 2 cm further from the bowl
more room please | obj_distance_increase:cup | distance_change:0.01:cup | 2 cm further from the cup
3 more of those | z_cart_increase | shift:0.03:up | up 2 cm
another 5 of those | z_cart_decrease | shift:0.005:down | lower it 10 mm
2 more of them | y_cart_decrease | shift:0.02:left | 3 cm to the left
another 2 of those | ask | | up 0.1 | latte
ok now 20% more again | speed_decrease | speed_factor:0.8 | slower by 10%
slower by 15% | speed_decrease | speed_factor:0.85
a little more, maybe 1 cm | z_cart_increase | shift:0.01:up | raise it 2 cm
more, like 3 cm | y_cart_increase | shift:0.03:right | go right 2 cm
bit further, call it 2 cm | z_cart_decrease | shift:0.02:down | down 3 cm
too much, go 1 cm the opposite way | z_cart_decrease | shift:0.01:down | up 3 cm
a touch too far, 2 cm in the other direction | y_cart_decrease | shift:0.02:left | move right 5 cm
went too far, 5 mm the other way | z_cart_increase | shift:0.005:up | lower it 3 cm
overshot, 1 cm the opposite direction | y_cart_increase | shift:0.01:right | 4 cm to the left
too much, take 1 cm off | z_cart_decrease | shift:0.01:down | raise it 4 cm
overdid it, shave 5 mm off that | y_cart_increase | shift:0.005:right | move left 3 cm
too far, trim a centimetre off it | z_cart_increase | shift:0.01:up | lower it 5 cm
bit too much, knock 1 cm off | y_cart_decrease | shift:0.01:left | go right 4 cm
raise it 15 mil | z_cart_increase | shift:0.015:up
lower by thirty mils | z_cart_decrease | shift:0.03:down
bring it 25 mil to the right | y_cart_increase | shift:0.025:right
lower it a few mm, say 5 | z_cart_decrease | shift:0.005:down
shift left a couple of inches, let's say 2 | y_cart_decrease | shift:0.0508:left
up a couple of cm, call it 2 | z_cart_increase | shift:0.02:up
move it right a few centimetres, like 3 | y_cart_increase | shift:0.03:right
2 cm closer to the cup and 2 cm closer to the apple | obj_distance_decrease:cup,obj_distance_decrease:apple | distance_change:-0.02:cup,distance_change:-0.02:apple
3 cm further from the apple and 3 cm further from the cup | obj_distance_increase:apple,obj_distance_increase:cup | distance_change:0.03:apple,distance_change:0.03:cup
2 cm further from the bowl and 3 cm closer to the cup | obj_distance_increase:bowl,obj_distance_decrease:cup | distance_change:0.02:bowl,distance_change:-0.03:cup
so now twice that | speed_increase | speed_factor:2.0 | slow it to half speed
# a second list, written after the fixes and run once: 22/25 on its first run (the misses: "and 1 cm less room",
# "whoa too far, 2 cm back the other way" went slower and back: 'and' and 'whoa' are fillers of a follow-up now;
# one line's context was itself refused)
go 40% slower as you come in to the cup | obj_speed_decrease:cup | speed_factor:0.6:cup
half the pace when heading towards the apple | obj_speed_decrease:apple | speed_factor:0.5:apple
twice as quick moving up to the bowl | obj_speed_increase:bowl | speed_factor:2.0:bowl
slow it to a quarter speed on its approach to her mouth | obj_speed_decrease:mouth | speed_factor:0.25:mouth | | feeding
ok another 2 cm of clearance | obj_distance_increase:apple | distance_change:0.02:apple | 3 cm further from the apple
bit more space please, say 1 cm | obj_distance_increase:cup | distance_change:0.01:cup | keep 2 cm further from the cup
4 more of those please | y_cart_increase | shift:0.04:right | 2 cm to the right
two more of those | x_cart_increase | shift:0.02:forward | forward 5 cm
and 1 cm less room | obj_distance_increase:bowl | distance_change:-0.01:bowl | 3 cm further from the bowl
then 5% more again | speed_increase | speed_factor:1.05 | 10% faster
and another 10 percent again | speed_decrease | speed_factor:0.9 | 20% slower
bit more, maybe half a centimetre | z_cart_increase | shift:0.005:up | up 2 cm
go further, like 4 cm | y_cart_decrease | shift:0.04:left | 2 cm left
lower still, say 1 cm | z_cart_decrease | shift:0.01:down | lower it 2 cm
whoa too far, 2 cm back the other way | z_cart_decrease | shift:0.02:down | raise it 6 cm
too much, 1 cm in the opposite direction please | y_cart_increase | shift:0.01:right | go left 5 cm
overshot it, knock off half a centimetre | z_cart_increase | shift:0.005:up | down 3 cm
too far, take 2 cm off that | obj_distance_decrease:cup | distance_change:-0.02:cup | 5 cm further from the cup
up twelve mil | z_cart_increase | shift:0.012:up
raise it by about 30 mil | z_cart_increase | shift:0.03:up
go left a few cm, say 4 | y_cart_decrease | shift:0.04:left
drop it a couple of inches, call it 2 | z_cart_decrease | shift:0.0508:down
forward a bit, maybe 3 cm | x_cart_increase | shift:0.03:forward
1 cm further from the jug and 2 cm closer to the bowl | obj_distance_increase:water jug,obj_distance_decrease:bowl | distance_change:0.01:water jug,distance_change:-0.02:bowl
2 cm nearer the apple and 2 cm nearer the bowl | obj_distance_decrease:apple,obj_distance_decrease:bowl | distance_change:-0.02:apple,distance_change:-0.02:bowl
# a third list across the groups, run once: 19/21 ("run it at 3/4 speed" asked which way: a fraction in digits
# is a fraction of the speed now; "shift it 2 cm towards me and 1 cm up" asked, left: the person's frame)
bump it up by an inch and a half | z_cart_increase | shift:0.0381:up
hmm drop it 15mm | z_cart_decrease | shift:0.015:down
slide it over to the right 3 cms | y_cart_increase | shift:0.03:right
can you take it 0.5 cm lower | z_cart_decrease | shift:0.005:down
run it at 3/4 speed | speed_decrease | speed_factor:0.75
make it a third quicker | speed_increase | speed_factor:1.333
slow it right down to a tenth of the speed | speed_decrease | speed_factor:0.1
50 percent faster near the jug | obj_speed_increase:water jug | speed_factor:1.5:water jug
never come within 12 cm of the bowl | obj_distance_increase:bowl | min_distance:0.12:bowl
stay a good 20 cm clear of the cup | obj_distance_increase:cup | min_distance:0.2:cup
up 0.15 | z_cart_increase | shift:0.15:up | | latte
left 2 then | ask
raise it 2 cm and slow it by a quarter | z_cart_increase,speed_decrease | shift:0.02:up,speed_factor:0.75
move 3 cm left and keep at least 15 cm from the bowl | y_cart_decrease,obj_distance_increase:bowl | shift:0.03:left,min_distance:0.15:bowl
a smidge more, 5 mm | z_cart_increase | shift:0.005:up | up 2 cm
same again but 1 cm | y_cart_decrease | shift:0.01:left | left 3 cm
1 cm less than that | z_cart_increase | shift:-0.01:up | raise it 4 cm
another 15% | speed_decrease | speed_factor:0.85 | slow down 10%
2 cm further still | obj_distance_increase:apple | distance_change:0.02:apple | 3 cm further from the apple
move it 2 light years left | ask
go at 1/2 speed near the cup | obj_speed_decrease:cup | speed_factor:0.5:cup
# "back" after an overshoot: back the way it came, or backwards? only a move forward settles it (it did both)
too much, move back 1 cm | ask | | down 3 cm
overdid it, go back 2 cm | ask | | shift it left 4 cm
too far, bring it back 5 mm | x_cart_decrease | shift:0.005:back | move forward 3 cm
# a fourth list, follow-ups only, run once: 11/12 ("another couple of those" was refused: a couple is a count too)
nah too far, 1 cm back the other way | y_cart_decrease | shift:0.01:left | shift right 4 cm
another 3 cm of room from it | obj_distance_increase:bowl | distance_change:0.03:bowl | move 2 cm away from the bowl
a little extra clearance, 5 mm | obj_distance_increase:cup | distance_change:0.005:cup | 3 cm further from the cup
ok 2 more of those then | z_cart_decrease | shift:0.02:down | drop it 3 cm
and 10% more again please | speed_increase | speed_factor:1.1 | speed it up 10%
slightly more, like 1 cm | x_cart_increase | shift:0.01:forward | forward 2 cm
hmm too much, knock off 1 cm | y_cart_increase | shift:0.01:right | go 3 cm left
that went too far, shave 2 mm off | z_cart_decrease | shift:0.002:down | up 1 cm
way too far, go 2 cm the opposite way | z_cart_decrease | shift:0.02:down | raise it 5 cm
more room, about 2 cm | obj_distance_increase:water jug | distance_change:0.02:water jug | keep 1 cm further from the jug
another couple of those | y_cart_increase | shift:0.02:right | 3 cm to the right
20% more again | speed_decrease | speed_factor:0.8 | half speed
a couple more of those | z_cart_increase | shift:0.02:up | up 1 cm
"""

CASES = [amount_case(line, "amounts9", SCENES) for line in LINES.strip().splitlines() if not line.startswith("#")]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[f"{c.utterance} [{c.scene_path.stem}]" for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    judged_amount(case, session_for)


@pytest.mark.parametrize("text, said", [
    ("slower as it comes up to the bowl", "slower near the bowl"),
    ("go slower heading for the apple", "go slower near the apple"),
    ("20% faster getting close to the cup", "20% faster near the cup"),
    ("coming up to the jug go slower", "near the jug go slower"),
    ("keep coming up to the bowl", "keep coming up to the bowl"),  # no speed: a distance, as said
    ("go up 2 cm coming up to the bowl", "go up 2 cm near the bowl"),  # round 10: a move's place too
])
def test_an_approach_beside_a_speed_is_its_place(text, said):
    assert read_approach_place(text, ["cup", "bowl", "water jug", "apple"])[0] == said


@pytest.mark.parametrize("line, want", [
    ("slow down coming in towards the cup", ["obj_speed_decrease:cup"]),
    ("half speed heading for the cup", ["obj_speed_decrease:cup"]),
    ("go slower heading to the apple", ["obj_speed_decrease:apple"]),
    # a third list, run once after the change (main: 2 of these 5 right, one of them further from the bowl)
    ("it's coming up to the bowl too fast", ["obj_speed_decrease:bowl"]),
    ("way too slow heading for the cup", ["obj_speed_increase:cup"]),
    ("don't rush coming in to the apple", ["obj_speed_decrease:apple"]),
    ("go faster on the way to the jug", ["obj_speed_increase:water jug"]),
    ("keep coming closer to the bowl", ["obj_distance_decrease:bowl"]),  # no speed: a distance
])
def test_an_approach_beside_a_speed_matches_the_speed_there(line, want, matcher):
    from extract_chat.formats.scene_files import load_scene

    assert [f.feature.id for f in matcher.match(line, load_scene(SCENES["demo"])).features] == want


@pytest.mark.parametrize("text, words, metres", [
    ("thanks a mil", (), None),  # no number before it: no length
    ("the mill is loud", (), None),
    ("up 2 cm, 3 cm left", ("2 cm", "3 cm"), 0.02),  # two amounts, no restating word: two
    ("I would like 2 cm more", ("2 cm",), 0.02),  # "like" inside a clause is no hedge
    ("left 3 cm, make it 4 cm", ("3 cm, make it 4 cm",), 0.04),
    ("up 2 cm, maybe 3 cm left too", ("2 cm", "3 cm"), 0.02),  # "maybe" restates only a vague amount
    ("up a couple of cm, say 3 cm left", ("a couple of cm", "3 cm"), 0.02),  # a change of its own after it
])
def test_mil_and_restated_amounts_only_where_they_are(text, words, metres):
    from extract_chat.language.intensity import parse_modifiers

    m = parse_modifiers(text)
    assert m.words[: len(words)] == words and m.count == len(words)
    assert m.amount_m == (pytest.approx(metres) if metres is not None else None)


def test_two_distance_changes_pulling_apart_are_capped_the_right_way_with_the_reason(matcher):
    """The cup and the apple lie on the same side of the demo path: 2 cm further from the one and
    4 cm closer to the other cannot both be met. Each part still goes its own way, the records are
    the whole line's, and the reply's note says which part holds which back."""
    from extract_chat.deformation.distance import closest_distance
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.pipeline import apply_matches

    scene = load_scene(SCENES["demo"])
    result = matcher.match("3 cm away from the cup, and 4 cm nearer the apple", scene)
    applied = apply_matches(scene, scene.trajectory, result.features)
    cup, apple = (m.feature.object.position for m in result.features)
    start, end = scene.trajectory.positions, applied.trajectory.positions
    moved = [closest_distance(end, c) - closest_distance(start, c) for c in (cup, apple)]
    assert moved[0] > 0 > moved[1]  # each its own way (in order, the cup ended closer)
    reports = [s.result.amount for s in applied.steps]
    assert [r.reached for r in reports] == pytest.approx(moved)
    assert any(r.capped and "pulls the path back" in r.why for r in reports)


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 10 and len(said) > 1000
    assert not sorted(ours & said)
