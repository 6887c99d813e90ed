"""The feeding task end to end: its phrases match, bites chain and undo, speed is timing."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.deformation.feeding import scoop_depth_m
from extract_chat.dialogue.factory import build_session
from extract_chat.features.generate import generate_features
from extract_chat.features.templates import load_pack
from extract_chat.formats.scene_files import load_scene
from extract_chat.language.matcher import Matcher
from tests.conftest import ids

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def feeding(real_encoder):
    scene = load_scene(ROOT / "scenes" / "feeding.json")
    return scene, Matcher(real_encoder, load_pack("feeding", overlay=False))


def test_every_feeding_phrase_matches_its_feature(feeding):
    scene, matcher = feeding
    features = generate_features(scene, matcher.pack)
    phrases = [(f.id, p) for f in features for p in f.phrases]
    results = matcher.match_many([p for _, p in phrases], scene)
    wrong = [(fid, p, r.features[0].feature.id if r.features else r.reason)
             for (fid, p), r in zip(phrases, results, strict=True) if not r.features or r.features[0].feature.id != fid]
    assert not wrong


@pytest.mark.parametrize("utterance, expected", [
    ("Feed me bigger bites", "bitesize_increase"), ("Feed faster", "speed_increase"),
    ("smaller spoonfuls please", "bitesize_decrease"), ("slow down a bit", "speed_decrease"),
])
def test_the_papers_feeding_examples(feeding, utterance, expected):
    scene, matcher = feeding
    result = matcher.match(utterance, scene)
    assert [f.feature.id for f in result.features] == [expected]


@pytest.fixture
def session(tmp_path, real_encoder, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return build_session(task="feeding", templates_dir=tmp_path / "templates", encoder=real_encoder)


def test_bites_chain_on_the_dmp_state_and_undo_restores_it(session):
    scene = session.scene
    depth0 = scoop_depth_m(scene, session.current.trajectory.positions)
    session.handle("I want a bigger bite")
    depth1 = scoop_depth_m(scene, session.current.trajectory.positions)
    session.handle("I want a bigger bite")
    depth2 = scoop_depth_m(scene, session.current.trajectory.positions)
    assert depth0 < depth1 < depth2
    assert session.current.state["bite_scale"] == pytest.approx(1.25 ** 2)
    session.handle("/undo")
    assert session.current.state["bite_scale"] == pytest.approx(1.25)
    assert session.current.plan is not None  # the xArm6 can execute the scoop


def test_feeding_speed_changes_the_duration_within_the_limits(session):
    robot = session.robot
    d0 = session.current.plan.duration_s
    assert session.handle("feed faster").kind == "applied"
    fast = session.current.plan
    assert fast.duration_s < d0
    jt = fast.joint_trajectory
    assert np.all(np.abs(jt.velocities) <= robot.config.max_velocity_rad_s + 1e-6)
    assert np.all((jt.positions >= robot.lower - 1e-9) & (jt.positions <= robot.upper + 1e-9))


def test_a_bite_at_its_limit_is_no_change_and_says_why(session):
    replies = [session.handle("I want a bigger bite") for _ in range(6)]
    assert replies[0].kind == "applied"
    assert replies[-1].kind == "refused" and "largest" in replies[-1].text
    assert session.cursor < 6  # the no-change turns added nothing to undo


@pytest.mark.parametrize("utterance, expected", [
    ("take more food", "bitesize_increase"), ("not so much food", "bitesize_decrease"),
    ("too much food on the spoon", "bitesize_decrease"), ("a deeper scoop please", "bitesize_increase"),
])
def test_bite_words_decide_the_side_of_the_bite_pair(feeding, utterance, expected):
    scene, matcher = feeding
    assert [f.feature.id for f in matcher.match(utterance, scene).features] == [expected]


# --- a carer's own words (feed5, written before the code it measures; in no data file) ---
#
# What each line should do: "bigger" / "smaller" (bite size), "faster" / "slower" (the whole
# motion), "a+b" (both, a compound), "refuse_place" (a place or distance change the feeding
# task cannot make: refused with the reason, naming what it can change and `--task
# manipulation`, never a bite or speed), "refuse" (another change it cannot make, reason
# "unsupported"), "ask" (nothing applied, nothing refused as unsupported), "no_move".
# Score: PYTHONPATH=$PWD .venv/bin/python -m pytest -q tests/unit/test_feeding_language.py -k carer

_FEATURE = {"bigger": "bitesize_increase", "smaller": "bitesize_decrease",
            "faster": "speed_increase", "slower": "speed_decrease"}

CARER_LINES = [
    ('give her a bit more on the spoon', 'bigger'),
    ("he's still hungry, load the spoon up more", 'bigger'),
    ('that was barely anything, more food please', 'bigger'),
    ('fuller spoonfuls', 'bigger'),
    ('scoop deeper into the bowl', 'bigger'),
    ('the bites are too small', 'bigger'),
    ('she can manage a bigger mouthful', 'bigger'),
    ('heap it a bit more', 'bigger'),
    ('not enough food on the spoon', 'bigger'),
    ('more per spoonful please', 'bigger'),
    ("he's choking on these, smaller bites", 'smaller'),
    ('the spoon is overloaded', 'smaller'),
    ('less on the spoon', 'smaller'),
    ('just a tiny bit each time', 'smaller'),
    ('those mouthfuls are huge', 'smaller'),
    ("don't fill the spoon so much", 'smaller'),
    ('scoop shallower', 'smaller'),
    ('too big a bite for her', 'smaller'),
    ('take less from the bowl', 'smaller'),
    ('half as much food please', 'smaller'),
    ("she's waiting ages between bites, hurry up", 'faster'),
    ('you can go a bit quicker', 'faster'),
    ("she'll be here all day at this rate", 'faster'),
    ('could you speed things along', 'faster'),
    ('a little faster please', 'faster'),
    ("he's fine, you don't need to be so slow", 'faster'),
    ('whoa, too quick', 'slower'),
    ('ease up on the speed a touch', 'slower'),
    ('take your time with her', 'slower'),
    ("steady on, that's too speedy", 'slower'),
    ('bring the speed right down', 'slower'),
    ('she gets startled when it rushes at her', 'slower'),
    ('stop further from his mouth', 'refuse_place'),
    ('come closer to her lips', 'refuse_place'),
    ('bring the spoon nearer to her mouth', 'refuse_place'),
    ("stay away from the bowl's rim", 'refuse_place'),
    ('raise the spoon higher', 'refuse_place'),
    ('drop it a little lower', 'refuse_place'),
    ('move more to the left', 'refuse_place'),
    ('shift it over to her right', 'refuse_place'),
    ('come forward a bit more', 'refuse_place'),
    ('pull back a little', 'refuse_place'),
    ('higher up so it reaches her mouth', 'refuse_place'),
    ('angle the spoon flatter', 'refuse'),
    ('wait until she opens her mouth', 'refuse'),
    ('pause before it goes in', 'refuse'),
    ('wipe her chin afterwards', 'no_move'),
    ('hmm, not like that', 'ask'),
    ('can you change that', 'ask'),
    ("that's wrong", 'ask'),
    ('smaller bites and slower', 'smaller+slower'),
    ('bigger bites but go slower', 'bigger+slower'),
    ('slower and further from her face', 'refuse_place'),
    ('less food, and hold it there for a second', 'refuse'),
]


@pytest.mark.parametrize("utterance, expected", CARER_LINES)
def test_carer_lines(feeding, utterance, expected):
    scene, matcher = feeding
    r = matcher.match(utterance, scene)
    got = sorted(ids(r))  # (the rules' reading where the learned reader's disagreement asked: round 22)
    if expected in ("refuse_place", "refuse"):
        assert not got and r.reason == "unsupported", (got, r.reason, r.question)
        if expected == "refuse_place":
            assert "--task manipulation" in r.question, r.question
            assert not any(f.feature.template.id.startswith("bitesize") for f in r.offer), r.offer
    elif expected == "ask":
        assert not got and r.needs_clarification and r.reason != "unsupported", (got, r.reason)
    elif expected == "no_move":
        assert not got and r.needs_clarification, (got, r.reason)
    else:
        assert got == sorted(_FEATURE[e] for e in expected.split("+")), (got, r.reason, r.question)


CARER_LINES_NEW = [
    ('hold the spoon a little nearer to his chin', 'refuse_place'),
    ('too close to her nose', 'refuse_place'),
    ('the spoon comes in too high', 'refuse_place'),
    ('shift it towards the left side', 'refuse_place'),
    ('go a bit lower before the mouth', 'refuse_place'),
    ('keep it away from me', 'refuse_place'),
    ('put a bit less on each spoonful', 'smaller'),
    ('more food per bite please', 'bigger'),
    ('slightly more in each mouthful', 'bigger'),
    ('scoop less out of the bowl', 'smaller'),
    ('these spoonfuls look massive', 'smaller'),
    ('the portions are a bit stingy', 'bigger'),
    ('the scoops seem really small', 'bigger'),
    ('her spoon is way too full', 'smaller'),
    ('double the portion', 'bigger'),
    ('half a spoonful is plenty', 'smaller'),
    ("that's hardly enough food", 'bigger'),
    ('twice as much on the spoon', 'bigger'),
    ('pile the spoon higher', 'bigger'),
    ("don't load the spoon so much", 'smaller'),
    ('fill her spoon up a bit more', 'bigger'),
    ('slightly smaller bites every time', 'smaller'),
    ('a bit more food each time', 'bigger'),
    ("he's been waiting forever for each bite", 'faster'),
    ("I'm left waiting too long between spoonfuls", 'faster'),
    ("the bites aren't too big", 'ask'),
    ('not so much on the spoon', 'smaller'),
    ("it's far too slow for her", 'faster'),
    ('too quick with the spoon', 'slower'),
]
"""New wordings of the same classes, written after the first fixes and not tuned on (each
class's first run is in the commit message): they show a fix holds beyond the lines it was
written for."""


@pytest.mark.parametrize("utterance, expected", CARER_LINES_NEW)
def test_carer_lines_new_wordings(feeding, utterance, expected):
    test_carer_lines(feeding, utterance, expected)


def test_match_refuses_a_distance_in_the_feeding_task_with_exit_3(capsys, real_encoder):
    from extract_chat.cli import main

    code = main(["match", "--json", "--scene", str(ROOT / "scenes" / "feeding.json"), "keep further from her mouth"])
    r = json.loads(capsys.readouterr().out)
    assert code == 3
    assert r["reason"] == "unsupported" and r["features"] == [] and r["offer"] == []
    assert r["unsupported"] == ["distance: 'further'"]
    assert "--task manipulation" in r["question"] and "scoop less food" in r["question"]


def test_correct_applies_nothing_of_a_speed_with_a_distance_in_the_feeding_task(capsys, tmp_path, real_encoder):
    from extract_chat.cli import main

    out_path = tmp_path / "out.json"
    code = main(["correct", str(ROOT / "scenes" / "feeding.json"), "slower and further from her face", "--json",
                 "--robot", "none", "-o", str(out_path)])
    result = json.loads(capsys.readouterr().out)
    assert code == 3
    assert result["stopped_at"] == 0 and not result["turns"][0]["applied"]
    assert result["turns"][0]["reason"] == "unsupported"
    assert not out_path.exists()


CARER_LINES_ROUND2 = [
    ('only a little on the spoon', 'smaller'),
    ('put less in her mouth at once', 'smaller'),
    ('she needs more time to chew', 'slower'),
    ('give her time to swallow', 'slower'),
    ('it is going way too fast for grandma', 'slower'),
    ('grandma wants bigger bites', 'bigger'),
    ('raise the bite size', 'bigger'),
    ('cut the portions down', 'smaller'),
    # written after the fixes for the lines above, not tuned on: 10/10 on their first run
    ('reduce the portions a little', 'smaller'),
    ('boost the portion size', 'bigger'),
    ('lower the amount of food', 'smaller'),
    ('just a bit on the spoon', 'smaller'),
    ('only a tiny amount per bite', 'smaller'),
    ('let him have more time to swallow', 'slower'),
    ('she needs a bit more time to finish', 'slower'),
    ('grandma likes smaller bites', 'smaller'),
    ('feed grandma a little quicker', 'faster'),
    ("he's been left waiting too long, go faster", 'faster'),
]
"""A second round of a carer's lines: the first eight asked, were refused as a grasp ("raise the
bite size") or went unsure ("grandma" read as a speed idiom) before the commit that added them;
the rest are new wordings of their classes (a height verb on the portion, a small quantity, time
to chew, the person fed called grandma)."""


@pytest.mark.parametrize("utterance, expected", CARER_LINES_ROUND2)
def test_carer_lines_round2(feeding, utterance, expected):
    test_carer_lines(feeding, utterance, expected)


@pytest.mark.parametrize("utterance", [
    "the spoon is too far away", "he can't reach it", "it's too close", "bring it nearer",
])
def test_a_distance_said_of_the_spoon_or_it_is_refused_in_the_feeding_task(feeding, utterance):
    test_carer_lines(feeding, utterance, "refuse_place")


@pytest.mark.parametrize("utterance, expected", [
    ("it's far too much food", "smaller"), ("far smaller bites please", "smaller"), ("far too slow", "faster"),
])
def test_far_as_a_degree_is_no_distance(feeding, utterance, expected):
    test_carer_lines(feeding, utterance, expected)


def test_a_yes_to_the_offer_applies_only_the_speed(session):
    first = session.handle("slower and further from her face")
    assert first.kind != "applied" and session.cursor == 0
    assert "--task manipulation" in first.text
    second = session.handle("yes")
    assert second.kind == "applied"
    assert [f.feature.id for f in session.current.change.matches] == ["speed_decrease"]
    assert session.current.state.get("bite_scale", 1.0) == pytest.approx(1.0)  # no bite for the distance


CARER_LINES_ROUND3 = [
    # seen wrong before the commit that added them: the first went the WRONG way (a bigger bite)
    ("that spoonful was way bigger than she can manage", "smaller"),
    ("the last one was smaller than she likes", "bigger"),
    ("the bites aren't big enough", "bigger"), ("the bites are not small enough", "smaller"),
    ("he can't chew that much", "smaller"), ("could the spoonfuls be less full", "smaller"),
    ("bites are a bit on the small side", "bigger"), ("it's a bit on the slow side", "faster"),
    ("no bigger than that", "refuse"),
    # a wish says what is wanted: the described bites are not flipped
    ("i wish the bites were bigger", "bigger"), ("it would be better if the spoonfuls were fuller", "bigger"),
    ("the bites should be bigger", "bigger"),
]
"""A third round: the bites described as they were, comparatives included, and wishes."""


@pytest.mark.parametrize("utterance, expected", CARER_LINES_ROUND3)
def test_carer_lines_round3(feeding, utterance, expected):
    test_carer_lines(feeding, utterance, expected)


CARER_LINES_ROUND4 = [
    ("those spoonfuls were much larger than he's used to", 'smaller'),
    ('the previous one looked a bit small', 'bigger'),
    ('her bites are not nearly big enough', 'bigger'),
    ('the portions are rather on the large side', 'smaller'),
    ('if only the bites were bigger', 'bigger'),
    ("she can't handle so much", 'smaller'),
    ("it's on the quick side for her", 'slower'),
    ("I'd prefer it if the mouthfuls were smaller", 'smaller'),
    ('this spoonful is heavier than she likes', 'smaller'),
    ('the bites felt a little tiny today', 'bigger'),
]
"""New wordings of round 3's classes, written after its fix: 8/10 on their first run ("much
larger" was no degree word, "if only" a condition); 10/10 after the commit that added them."""


@pytest.mark.parametrize("utterance, expected", CARER_LINES_ROUND4)
def test_carer_lines_round4(feeding, utterance, expected):
    test_carer_lines(feeding, utterance, expected)
