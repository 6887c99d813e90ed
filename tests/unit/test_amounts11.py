"""Issue 15, round 11: four classes of wording, each fixed by a general rule and checked on lines
written for this round (notes/amounts11/: the first lists were run once before any change, the
second lists once after; none is in a data file). Every line runs through a real `Session` (the
real model, the xArm6 stage on the demo scene) and the amounts judge reads the applied magnitude
off the trajectories.

- amounts in other word orders and with fillers: a bound said after the object or after the
  amount ("from the apple keep 12 cm at least", "stay clear of the bowl by at least 14 cm", "the
  water jug: 15 cm at the very least"; `intensity._object_first_minimum`), fillers that are no
  object ("14 cm clear of the water jug minimum" looked for a "water jug minimum");
- percentages and parts taken off the speed ("a quarter off the speed" asked which way, "lose a
  third of the speed" went x0.33; `intensity` "part_off"), a complaint that gives the way ("too
  fast now, take 25% off" asked "I can't use '25% off'");
- follow-ups that scale the last change on top ("twice that again", "that again but double" were
  refused as no motion; `followups._SCALED_AGAIN`); a bare "half that" stays asked (its two
  readings move opposite ways);
- lengths said by a thing (a hand's width, a finger, a thumb, a ruler): not a unit of the issue, so
  asked "How much is 'a thumb'?", and the answer ("2 cm") completes the line
  (`dialogue.thing_measures`); before, the answer was refused and the amount lost, or the plain
  7 cm step was applied ("lower it by about a thumb").
"""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.evaluation.amounts import make_session_factory
from extract_chat.language.intensity import find_quantities
from tests.conftest import amount_case, judged_amount

ROOT = Path(__file__).resolve().parents[2]
SCENES = {"demo": ROOT / "scenes" / "demo.json"}
NAMES = ["cup", "bowl", "water jug", "apple"]

# utterance | expected features, "ask" or "refuse" | amounts (kind:value[:direction or object]) | context (;;)
LINES = """
i want 14 cm clear of the water jug minimum | obj_distance_increase:water jug | min_distance:0.14:water jug
stay clear of the bowl by at least 14 cm | obj_distance_increase:bowl | min_distance:0.14:bowl
from the jug stay 20 cm minimum | obj_distance_increase:water jug | min_distance:0.20:water jug
the water jug: 15 cm at the very least | obj_distance_increase:water jug | min_distance:0.15:water jug
keep clear of the cup by a minimum of 17 cm | obj_distance_increase:cup | min_distance:0.17:cup
a quarter off the speed | speed_decrease | speed_factor:0.75
lose a third of the speed | speed_decrease | speed_factor:0.6667
lose a quarter of the pace | speed_decrease | speed_factor:0.75
shave 10 percent off its speed | speed_decrease | speed_factor:0.9
20% off the pace near the cup | obj_speed_decrease:cup | speed_factor:0.8:cup
too fast now, take 25% off | speed_decrease | speed_factor:0.75 | make it twice as fast
twice that again | z_cart_increase | shift:0.04:up | raise it 2 cm
that again but double | z_cart_decrease | shift:0.04:down | down 2 cm
double that again | z_cart_increase | shift:0.04:up | lift it 2 cm
half that | ask | | lower it 6 cm
"""

CASES = [amount_case(line, "amounts11", SCENES) for line in LINES.strip().splitlines() if not line.startswith("#")]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[f"{c.utterance} [{'; '.join(c.context)}]" for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    judged_amount(case, session_for)


@pytest.mark.parametrize("first, answer, feature, metres", [
    ("move it up a hand's width", "4 cm", "z_cart_increase", 0.04),
    ("a finger's width to the left", "2 cm", "y_cart_decrease", 0.02),
    ("lower it by about a thumb", "2 cm", "z_cart_decrease", 0.02),
    ("up a couple of fingers", "3 cm", "z_cart_increase", 0.03),
    ("left by a knuckle", "1.5 cm", "y_cart_decrease", 0.015),
    ("back by a pencil's length", "about 4 cm", "x_cart_decrease", 0.04),
    ("stay a hand away from the water jug", "14 cm", "obj_distance_increase:water jug", 0.14),
    ("keep a few inches from the cup", "7", "obj_distance_increase:cup", 0.1778),
])
def test_a_length_said_by_a_thing_is_asked_and_the_answer_applies_it(first, answer, feature, metres, session_for):
    """"How much is 'a thumb'?" then "2 cm": the line with that amount, and the turn record says
    what was applied (before: the answer was refused as out of scope, or no question was asked
    and the plain step applied)."""
    session = session_for(SCENES["demo"])
    before = session.current
    asked = session.handle(first)
    assert asked.kind == "question", asked.text
    assert session.current is before
    reply = session.handle(answer)
    assert reply.kind == "applied", reply.text
    assert [f["id"] for f in reply.turn["features"]] == [feature]
    (record,) = reply.turn["amounts"]
    assert record["status"] == "applied", record
    assert record["asked"] == pytest.approx(metres, rel=0.01), record


@pytest.mark.parametrize("text", ["give me a hand", "the hand is too low", "lend a hand and go left",
                                  "move the hand up a bit", "hand it over"])
def test_a_hand_that_is_no_measure_says_no_amount(text):
    assert find_quantities(text, NAMES) == []


def test_a_push_the_start_pins_headlines_what_moved_past_it(session_for):
    """"more" on a distance change the fixed start pins: the headline said "18.0 cm -> 18.0 cm"."""
    session = session_for(SCENES["demo"])
    assert session.handle("move away from the cup by 3 cm").kind == "applied"
    reply = session.handle("more")
    assert reply.kind == "applied", reply.text
    head = reply.text.split("Note:")[0]
    assert "past the start" in head and "the start stays" in head, reply.text
