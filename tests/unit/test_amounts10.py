"""Issue 15, tenth round: the amount classes set 9 showed failing (its validation set dropped 4
amounts silently), each fixed by a mechanism and checked on wordings written for this round (none
is in a data file; each list was run on the code before its change and failed there: the first
list 15 of 41 right, the second, written after the fixes, 20 of 24 on its first run, the third 14
of 17). Every line runs through a real `Session` (the real model, the xArm6 stage on the demo
scene, or a LaTTe file) and the amounts judge (`evaluation.amounts.judge_case`) reads the applied
magnitude off the trajectories.

Classes (set 9's wording first, then the mechanism):
- room said as MORE of it ("give the apple an extra 3 cm of space" was read as "at least 3 cm",
  which the path already kept: nothing moved): "an extra / another / additional / a further N of
  room", "add N of space": a change of distance, further by N (`intensity._EXTRA_ROOM_RE`);
- a unit with no number ("lift it to centimetres", dictation's "two"; the usual 7 cm step was
  applied): "to" / "too" before it is two, said so; any other is asked how many, and the answer
  ("3", "3 cm") completes the line (`intensity._LONE_UNIT_RE`, `questions.UnitQuestion.count_for`;
  "move up a few cm" + "3 cm" was refused before, too); "inch" the verb stays a verb;
- a bound and a noun of room after the amount with no object after them ("apple: 22 cm minimum
  gap" asked which way; "15 cm clearance from the water jug minimum" looked for a "water jug
  minimum"): a minimum (`intensity._BOUND_NOUN_AFTER`, `_TRAILING_AT_LEAST_RE`); an object said
  first as a topic ("for the jug, 20 cm minimum distance"; "for the jug" alone was refused) is read
  as "the jug: ..." (`intensity.reword_topic`);
- a distance change beside a move in one line ("up 0.1 and further from the construction crane by
  0.05" reached 0.02 of the 0.05: the move changes the closest approach too): solved on the whole
  line's path, as two distance changes are; when the move already does more, or the distance
  change holds the move back near the object, the record is capped and the reply says why
  (`pipeline._joint_distances`, `_moves_kept`);
- a factor of the speed now after a change of speed ("hmm now its too fast, halve it" after "twice
  as fast" went slower x0.67, "ok now twice that" after half speed was asked): x k of the speed it
  has now, the way k goes; a way word that disagrees asks; "double it" alone after half speed (the
  change twice over, or twice the speed?) stays asked (`followups._speed_scaled`);
- follow-ups: a lead that says the change fell short ("still tight, give it 2 extra cm" was refused
  as out of scope: `followups._SHORT_LEAD`), the way of the change ("one more inch same way",
  "1 more centimetre that way" were refused or asked), a bare count after a change in a unit
  ("another 2" after "move up 2 cm" asked "2 what?": the unit of the change it repeats, said so);
- a move beside an approach ("go up 2 cm coming up to the bowl" moved up AND closer): the approach
  is where the move is said, "near the bowl" (`local_speed.read_approach_place`);
- a verb of height said of the speed it goes to ("drop to half speed", "lower it to half speed"
  were refused as also vertical): the speed's verb (`intensity.reword_verb_to_a_speed`).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.evaluation.amounts import make_session_factory
from extract_chat.language.intensity import (
    parse_modifiers,
    reword_clearance,
    reword_heard_numbers,
    reword_topic,
)
from tests.conftest import amount_case, judged_amount, module_strings, tuning_utterances

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"demo": ROOT / "scenes" / "demo.json",
          "rule": ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json",
          "tub": ROOT / "extract_chat" / "data" / "amounts" / "latte_tub.json"}
NAMES = ["cup", "bowl", "water jug", "apple"]

# utterance | expected features, "ask" or "refuse" | amounts (kind:value[:direction or object]) | context (;;) | scene
LINES = """
give the cup an extra 4 cm of room | obj_distance_increase:cup | distance_change:0.04:cup
an additional 5 cm of clearance from the bowl please | obj_distance_increase:bowl | distance_change:0.05:bowl
add 3 cm of space around the water jug | obj_distance_increase:water jug | distance_change:0.03:water jug
leave another 2 cm of room around the apple | obj_distance_increase:apple | distance_change:0.02:apple
give the apple a further 3cm of breathing room | obj_distance_increase:apple | distance_change:0.03:apple
move it left too centimetres | y_cart_decrease | shift:0.02:left
drop it to cm | z_cart_decrease | shift:0.02:down
go up to inches please | z_cart_increase | shift:0.0508:up
shift right centimetres | ask
raise it for centimeters | ask
bowl - 15 cm minimum clearance | obj_distance_increase:bowl | min_distance:0.15:bowl
minimum gap to the cup: 10 cm | obj_distance_increase:cup | min_distance:0.10:cup
cup 12cm min clearance | obj_distance_increase:cup | min_distance:0.12:cup
for the jug, 20 cm minimum distance | obj_distance_increase:water jug | min_distance:0.20:water jug
keep 15 cm clearance from the bowl minimum | obj_distance_increase:bowl | min_distance:0.15:bowl
left by 0.1 then further from the rule by 0.05 | y_cart_decrease,obj_distance_increase:rule | shift:0.1:left,distance_change:0.05:rule | | rule
down 0.1 and keep further from the tub by 0.05 | z_cart_decrease,obj_distance_increase:tub | shift:0.1:down,distance_change:0.05:tub | | tub
go up by 0.1 and stay 0.05 further from the butternut squash | z_cart_increase,obj_distance_increase:butternut squash | shift:0.1:up,distance_change:0.05:butternut squash | | rule
too quick now, halve it | speed_decrease | speed_factor:0.5 | twice as fast
hmm now double that | speed_increase | speed_factor:2.0 | half speed
that's too slow now, double it | speed_increase | speed_factor:2.0 | slow down to a third of the speed
right, now twice that | speed_increase | speed_factor:2.0 | go at half speed
way too fast, cut it in half | speed_decrease | speed_factor:0.5 | make it 50% faster
still too close, 2 more cm | obj_distance_increase:bowl | distance_change:0.02:bowl | further from the bowl by 3 cm
one more inch that way | y_cart_decrease | shift:0.0254:left | 2 inches to the left
another 2 | z_cart_increase | shift:0.02:up | move up 2 cm
3 more please | y_cart_increase | shift:0.03:right | go right by 2 cm
not enough, give it 3 extra cm | obj_distance_increase:apple | distance_change:0.03:apple | 2 cm further from the apple
2 cm more in the same direction | x_cart_increase | shift:0.02:forward | move forward 3 cm
go up 3 cm as it approaches the bowl | z_cart_increase | shift:0.03:up
move 2 cm lower on the way to the cup | z_cart_decrease | shift:0.02:down
raise it 2 cm when coming up to the apple | z_cart_increase | shift:0.02:up
# the second list, written after the fixes and run once: 20/24 (the misses: "an extra inch" with no
# digit, an object as a topic before a comma, "lower it 3 cm and 2 cm further from the apple" moved
# down 0.1 cm of the 3 cm while it said "Down 3.0 cm": now capped with the reason)
could you leave the jug an extra inch of room | obj_distance_increase:water jug | distance_change:0.0254:water jug
i'd like an additional 2 cm of space from the cup | obj_distance_increase:cup | distance_change:0.02:cup
add 4 cm of clearance to the bowl | obj_distance_increase:bowl | distance_change:0.04:bowl
give the bowl 15 cm of room | obj_distance_increase:bowl | min_distance:0.15:bowl
push it down too centimeters | z_cart_decrease | shift:0.02:down
slide it forward to millimetres | x_cart_increase | shift:0.002:forward
water jug - 18 cm min gap | obj_distance_increase:water jug | min_distance:0.18:water jug
the apple, 25 cm minimum clearance please | obj_distance_increase:apple | min_distance:0.25:apple
stay 16 cm clear from the cup minimum | obj_distance_increase:cup | min_distance:0.16:cup
right by 0.1 and further from the tub by 0.05 | y_cart_increase,obj_distance_increase:tub | shift:0.1:right,distance_change:0.05:tub | | tub
closer to the rule by 0.05 and up 0.1 | obj_distance_decrease:rule,z_cart_increase | distance_change:-0.05:rule,shift:0.1:up | | rule
lower it 3 cm and 2 cm further from the apple | z_cart_decrease,obj_distance_increase:apple | shift:0.03:down,distance_change:0.02:apple
argh too speedy, halve that | speed_decrease | speed_factor:0.5 | go 50% faster
now double the speed | speed_increase | speed_factor:2.0 | slow down to half speed
slower still, halve it | speed_decrease | speed_factor:0.5 | go 20% slower
even slower, double it | ask | | half speed
double it | ask | | half speed
hmm not quite enough, another 2 cm | obj_distance_increase:apple | distance_change:0.02:apple | 3 cm further from the apple
still cramped, 2 extra cm please | obj_distance_increase:bowl | distance_change:0.02:bowl | keep 2 cm further from the bowl
two more centimetres the same way | y_cart_increase | shift:0.02:right | shift right 3 cm
ok 4 more | z_cart_decrease | shift:0.004:down | lower it 5 mm
and another 1 | x_cart_decrease | shift:0.0254:back | back 2 inches
# a third list across the classes, written after both, run once: 14/17 (the misses: "throw in an extra 2 cm"
# was refused as throwing; "as for the bowl, keep 12 cm clear minimum" moved 12 cm as a change; "ugh now
# it's crawling, double it" after half speed went x1.5: a complaint the word list lacked, now the speed lexicon)
throw in an extra 2 cm of clearance around the cup | obj_distance_increase:cup | distance_change:0.02:cup
the apple needs another 3 cm of room | obj_distance_increase:apple | distance_change:0.03:apple
bring it over to the left too inches | y_cart_decrease | shift:0.0508:left
take it down millimetres | ask
jug 14 cm minimum separation | obj_distance_increase:water jug | min_distance:0.14:water jug
as for the bowl, keep 12 cm clear minimum | obj_distance_increase:bowl | min_distance:0.12:bowl
forward 0.1 and 0.05 further from the basenji | x_cart_increase,obj_distance_increase:basenji | shift:0.1:forward,distance_change:0.05:basenji | | tub
shift right 2 cm and get 2 cm nearer the bowl | y_cart_increase,obj_distance_decrease:bowl | shift:0.02:right,distance_change:-0.02:bowl
ugh now it's crawling, double it | speed_increase | speed_factor:2.0 | slow down to half speed
still too fast, halve it again | speed_decrease | speed_factor:0.5 | a bit slower
still not far enough, 2 more centimetres | obj_distance_increase:water jug | distance_change:0.02:water jug | keep 3 cm further from the jug
3 mm more that way please | z_cart_decrease | shift:0.003:down | go down 5 mm
ok and 3 more | x_cart_decrease | shift:0.03:back | move it back 2 cm
lift it 2 cm heading for the jug | z_cart_increase | shift:0.02:up
go 3 cm left as it gets close to the apple | y_cart_decrease | shift:0.03:left
dial it down to 70% speed | speed_decrease | speed_factor:0.7
knock it back to half speed please | speed_decrease | speed_factor:0.5
# the chat's follow-ups with amounts (the brief's list; some of these words are in data files too), each
# said after a change of its own
5 cm more | z_cart_increase | shift:0.05:up | raise it 2 cm
double it | y_cart_decrease | shift:0.02:left | 2 cm to the left
same again but 3 cm | x_cart_increase | shift:0.03:forward | forward 2 cm
no, the other way, 1 cm | z_cart_decrease | shift:-0.03:up | up 2 cm
a whisker quicker, say 5 percent | speed_increase | speed_factor:1.05
take about an inch off the height | z_cart_decrease | shift:0.0254:down
add a couple of centimetres to the height | z_cart_increase | shift:0.02:up
dial the speed back a touch, maybe 15% | speed_decrease | speed_factor:0.85
# a verb of height said of the speed it goes to ("drop to half speed" was refused: it also named
# vertical; found by this round's chat test): the speed's verb (`intensity.reword_verb_to_a_speed`)
lower it to half speed | speed_decrease | speed_factor:0.5
bring it down to 60% speed | speed_decrease | speed_factor:0.6
drop it down to a third of the speed | speed_decrease | speed_factor:0.333
take it to half speed | speed_decrease | speed_factor:0.5
bring it up to the cup | obj_distance_decrease:cup |
give the bowl a thumb's width of extra room | ask
keep a ruler's length from the jug | ask
"""

CASES = [amount_case(line, "amounts10", SCENES) for line in LINES.strip().splitlines() if not line.startswith("#")]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[f"{c.utterance} [{c.scene_path.stem}; {'; '.join(c.context)}]"
                                             for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    judged_amount(case, session_for)


@pytest.mark.parametrize("first, answer, metres", [
    ("shift right centimetres", "3", 0.03),
    ("move it back centimetres please", "4 centimetres", 0.04),
    ("move up a few cm", "3 cm", 0.03),
    ("go left a few inches", "about 2 inches", 0.0508),
])
def test_how_many_is_answered_by_the_amount(first, answer, metres, session_for):
    """"How many centimetres?" then "3": the line with that amount (the answer was refused as a
    line of its own, so the amount asked about was lost); the turn record says what was applied."""
    session = session_for(SCENES["demo"])
    asked = session.handle(first)
    assert asked.kind == "question" and "how many" in asked.text.lower()
    reply = session.handle(answer)
    assert reply.kind == "applied", reply.text
    (record,) = reply.turn["amounts"]
    assert record["status"] == "applied" and record["asked"] == pytest.approx(metres)


def test_an_answer_that_is_a_new_change_is_read_as_one(session_for):
    session = session_for(SCENES["demo"])
    session.handle("shift right centimetres")
    reply = session.handle("3 cm to the left")  # a line of its own, not the count
    assert reply.kind == "applied" and [f["id"] for f in reply.turn["features"]] == ["y_cart_decrease"]


def test_a_carried_unit_and_a_factor_of_the_speed_now_are_said_in_the_reply(session_for):
    session = session_for(SCENES["demo"])
    session.handle("move up 2 cm")
    reply = session.handle("another 2")
    assert "in cm, the unit of turn 1" in reply.text
    session = session_for(SCENES["demo"])
    session.handle("half speed")
    reply = session.handle("right, now twice that")
    assert "factor of the speed it has now" in reply.text and reply.turn["amounts"][0]["status"] == "applied"


def test_a_move_held_back_by_a_distance_change_is_capped_with_the_reason(session_for):
    session = session_for(SCENES["demo"])
    reply = session.handle("lower it 3 cm and 2 cm further from the apple")
    shift = next(r for r in reply.turn["amounts"] if r["kind"] == "shift")
    assert shift["capped"] and shift["why"] in reply.text and shift["reached"] < 0.03 * 0.8


@pytest.mark.parametrize("text, words, metres, unclear", [
    ("raise it to centimetres", ("to centimetres",), 0.02, False),
    ("move it left too cm", ("too cm",), 0.02, False),
    ("shift right centimetres", ("centimetres",), None, True),
    ("inch it over to the right a little", (), None, False),  # the verb
    ("it inches along too slowly", (), None, False),
    ("try to inch closer to the cup", (), None, False),
    ("in cm please", (), None, False),
    ("show it in inches", (), None, False),
    ("convert to cm", (), None, False),
    ("a couple of inches higher", ("a couple of inches",), 0.0508, False),
])
def test_a_unit_without_a_number(text, words, metres, unclear):
    m = parse_modifiers(text)
    assert m.words[: len(words)] == words
    assert m.amount_m == (pytest.approx(metres) if metres is not None else None)
    assert (m.unclear is not None) == unclear


@pytest.mark.parametrize("text, said", [
    ("go up to inches please", "go up 2 inches please"),
    ("come closer to the cup", "come closer to the cup"),
    ("go up to the bowl", "go up to the bowl"),
])
def test_two_heard_as_to(text, said):
    assert reword_heard_numbers(text) == said


@pytest.mark.parametrize("text, said", [
    ("give the cup an extra 4 cm of room", "move 4 cm further from the cup"),
    ("leave another 2 cm of room around the apple", "move 2 cm further from the apple"),
    ("give the jug 10 cm of room", "keep at least 10 cm from the jug"),  # no word of more: a minimum
    ("some extra cm of room", "some extra cm of room"),  # how many: asked
])
def test_more_room_is_a_change(text, said):
    assert reword_clearance(text) == said


@pytest.mark.parametrize("text, said", [
    ("for the jug, 20 cm minimum distance", "the jug: 20 cm minimum distance"),
    ("apple, 25 cm min clearance", "apple: 25 cm min clearance"),
    ("for the record, go up 2 cm", "for the record, go up 2 cm"),  # no scene object
    ("the cup, move closer", "the cup, move closer"),  # no amount
])
def test_an_object_said_as_the_topic(text, said):
    assert reword_topic(text, NAMES) == said


@pytest.mark.parametrize("text, said", [
    ("lift it 2 cm heading for the jug", "lift it 2 cm near the jug"),
    ("shift left coming in to the bowl", "shift left near the bowl"),
    ("raise it, getting closer to the jug", "raise it, getting closer to the jug"),  # a change of its own
    ("go down, then keep heading for the cup", "go down, then keep heading for the cup"),  # two parts
    ("keep heading for the cup", "keep heading for the cup"),  # no move: a distance
])
def test_an_approach_beside_a_move_is_its_place(text, said):
    from extract_chat.language.local_speed import read_approach_place

    assert read_approach_place(text, NAMES)[0] == said


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 10 and len(said) > 1000
    assert not sorted(ours & said)
