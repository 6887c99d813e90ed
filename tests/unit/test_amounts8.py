"""Issue 15, eighth round: the amount classes set 7 showed failing, each fixed by a mechanism and
checked on wordings written for this round (none is in a data file; each list was run on the
code before its change and failed there). Every line runs through a real `Session` (the real
model, the xArm6 stage on the demo scene, or the LaTTe rule file) and the amounts judge
(`evaluation.amounts.judge_case`) reads the applied magnitude off the trajectories, as it does
for the dev sets.

Classes (the set 7 wordings first, then the mechanism, then fresh wordings of it):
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
    Amount,
    AmountCase,
    _bind_speed_objects,
    judge_case,
    make_session_factory,
)
from extract_chat.language.intensity import (
    find_quantities,
    parse_modifiers,
    reword_amount_on_a_quantity,
)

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
"""


def _case(line: str) -> AmountCase:
    utterance, expect, amounts, context, scene = ([p.strip() for p in line.split("|")] + ["", "", "", ""])[:5]
    parsed = []
    for a in filter(None, amounts.split(",")):
        kind, value, *who = a.split(":")
        who = who[0] if who else None
        parsed.append(Amount(kind, float(value), direction=who if kind == "shift" else None,
                             object=None if kind == "shift" else who))
    want = expect if expect in ("ask", "refuse") else tuple(expect.split(","))
    return AmountCase(SCENES[scene or "demo"], utterance, want, _bind_speed_objects(want, parsed), "amounts8", "tune",
                      context=tuple(c.strip() for c in context.split(";;") if c.strip()))


CASES = [_case(line) for line in LINES.strip().splitlines()]


@pytest.fixture(scope="module")
def session_for(matcher):
    return make_session_factory(matcher)


@pytest.mark.parametrize("case", CASES, ids=[f"{c.utterance} [{c.scene_path.stem}]" for c in CASES])
def test_an_amount_is_honoured_capped_or_asked(case, session_for):
    result = judge_case(case, session_for)
    fine = ("honoured", "capped", "refused") if isinstance(case.expect, tuple) else ("asked", "refused", "out_of_scope")
    assert result.outcome in fine, (result.outcome, result.detail, result.got, result.measured, result.reply)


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
