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
  (`local_speed.read_approach_place`); a line without a speed word keeps it.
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
"""

CASES = [amount_case(line, "amounts9", SCENES) for line in LINES.strip().splitlines()]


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
    ("go up 2 cm coming up to the bowl", "go up 2 cm coming up to the bowl"),  # no speed word
])
def test_an_approach_beside_a_speed_is_its_place(text, said):
    assert read_approach_place(text, ["cup", "bowl", "water jug", "apple"])[0] == said


@pytest.mark.parametrize("line, want", [
    ("slow down coming in towards the cup", ["obj_speed_decrease:cup"]),
    ("half speed heading for the cup", ["obj_speed_decrease:cup"]),
    ("go slower heading to the apple", ["obj_speed_decrease:apple"]),
])
def test_an_approach_beside_a_speed_matches_the_speed_there(line, want, matcher):
    from extract_chat.formats.scene_files import load_scene

    assert [f.feature.id for f in matcher.match(line, load_scene(SCENES["demo"])).features] == want


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 10 and len(said) > 1000
    assert not sorted(ours & said)
