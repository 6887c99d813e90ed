"""The words around a request change nothing (`language/discourse.py`).

Found by the invariance check (`evaluation/invariance.py`) rewording lines the policy got
right; every wording here is our own, not a dev set line, and each class has more wordings
than the one that showed it. Real model."""

from __future__ import annotations

import json

import pytest

from extract_chat.evaluation.invariance import main as invariance_main
from extract_chat.language.discourse import (
    join_word_compounds,
    read_subject,
    restore_clause_breaks,
    strip_discourse,
    unshout,
)
from tests.conftest import ids

MOVES = [
    # openers and thanks hid lines from their guards, or made clear lines ask
    ("hey, a little higher", ["z_cart_increase"]),
    ("um keep away from the bowl", ["obj_distance_increase:bowl"]),
    ("ok so, go left a bit", ["y_cart_decrease"]),
    ("alright so slower please", ["speed_decrease"]),
    ("go up, thanks", ["z_cart_increase"]),
    ("farther from the jug thank you", ["obj_distance_increase:water jug"]),
    ("slow down cheers", ["speed_decrease"]),
    # run-on lines: the complaint's frame flipped the order after it ("come in closer" went further)
    ("it creeps past the cup hurry up there", ["obj_speed_increase:cup"]),
    ("it comes in too close to the apple back off a bit", ["obj_distance_increase:apple"]),
    ("it stops miles short of the jug come in closer", ["obj_distance_decrease:water jug"]),
    ("the path drifts out to the left pull it right", ["y_cart_increase"]),
    ("it's raining lol anyway go higher", ["z_cart_increase"]),
    # "the arm's" is "it's"
    ("the arm's way too close to the cup", ["obj_distance_increase:cup"]),
    ("the robot is going at a snail's pace", ["speed_increase"]),
    ("the robot's sitting too low", ["z_cart_increase"]),
    # a direction compound stays one
    ("stay on the right-hand side", ["y_cart_increase"]),
    ("it's too slow-moving", ["speed_increase"]),
    # capitals
    ("KEEP AWAY FROM THE JUG", ["obj_distance_increase:water jug"]),
    ("SLOWR DOWN NEAR THE CUP", ["obj_speed_decrease:cup"]),
    # "you keep" after a modal is a request ("could you keep away from the cup" went CLOSER)
    ("could you keep away from the cup", ["obj_distance_increase:cup"]),
    ("would you keep it further from the bowl", ["obj_distance_increase:bowl"]),
    ("can you keep clear of the apple", ["obj_distance_increase:apple"]),
    ("you keep drifting left", ["y_cart_increase"]),
    ("you keep going too slow", ["speed_increase"]),
]


@pytest.mark.parametrize(("line", "want"), MOVES)
def test_the_request_is_read_as_said(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, r.notes


@pytest.mark.parametrize("line", [
    "she is left-handed",  # went left
    "very forward-thinking design",  # went forward
    "that's a high-speed camera",
    "a low-key day today",
    "the arm's path is fine",  # a possessive stays one
    "hey, the lift looks fine to me",  # an opener hid it from the praise guard: it went up
    "um the drop looks ok to me",
    "i'm feeling a tad down today",  # went down
])
def test_talk_moves_nothing(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


def test_the_reading_is_explained(matcher, kitchen):
    r = matcher.match("it creeps past the cup hurry up there", kitchen)
    assert any("run-on" in n for n in r.notes)
    r = matcher.match("hey, a little higher", kitchen)
    assert any("change nothing" in n for n in r.notes)


def test_what_stays_as_typed():
    # "right," may be a direction, "no," rejects the last change, "thanks," may precede "back to it"
    for line in ("right, a bit lower", "no, the other way", "thanks, back to it", "go up please"):
        assert strip_discourse(line) == (line, None)
    assert strip_discourse("hey") == ("hey", None)  # nothing would be left
    assert read_subject("the arm's path is fine") == ("the arm's path is fine", None)
    assert join_word_compounds("the quick-ship crate", ["quick-ship crate"])[1] is None
    assert join_word_compounds("top-left corner")[1] is None
    assert unshout("go 5 cm towards the TV") == ("go 5 cm towards the TV", None)
    # a punctuated line, a governed verb, or no subject before the order: no cut
    for line in ("it's slow, go faster", "you can get closer", "make it go faster", "go up and left"):
        assert restore_clause_breaks(line) == (line, None)


def test_invariance_reads_the_ground_truth(tmp_path, capsys):
    scene = {"objects": [{"name": "cup", "position": [0.4, 0.1, 0.1]}]}
    rows = [
        {"scene": scene, "utterance": "go up", "expect": ["z_cart_increase"], "group": "everyday", "split": "tune"},
        # a wrong label: the line is not right, so it is not reworded
        {"scene": scene, "utterance": "go down", "expect": ["z_cart_increase"], "group": "everyday", "split": "tune"},
    ]
    path = tmp_path / "lines.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows))
    assert invariance_main([str(path), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["lines"] == 2 and report["right"] == 1
    assert report["reworded"] > 5 and report["kept"] == report["reworded"]


def test_invariance_bad_file_is_one_line(tmp_path, capsys):
    assert invariance_main([str(tmp_path / "missing.jsonl")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and "\n" not in err


@pytest.mark.parametrize(("line", "want"), [
    # "can" the verb named the watering can: "... if you can" asked which object
    ("get further from the low stool if you can", ["obj_distance_increase:low stool"]),
    ("can you keep away from the low stool", ["obj_distance_increase:low stool"]),
    ("further from the spray can, if you can", ["obj_distance_increase:spray can"]),
    ("closer to the watering can", ["obj_distance_decrease:watering can"]),
])
def test_the_verb_can_is_no_can(matcher, line, want):
    from tests.conftest import line_scene

    scene = line_scene((("watering can", (0.4, 0.1, 0.1)), ("low stool", (0.3, -0.1, 0.1)),
                        ("spray can", (0.5, 0.0, 0.1))))
    assert ids(matcher.match(line, scene)) == want


@pytest.mark.parametrize(("line", "want"), [
    # "this time" is when, not what is lowered ("go a bit lower this time" asked; "... and lower this
    # time" did only the other part)
    ("go a bit lower this time", ["z_cart_decrease"]),
    ("back toward the robot and lower this time", ["x_cart_decrease", "z_cart_decrease"]),
    ("raise this round a bit", ["z_cart_increase"]),  # refused as a grasp
    ("drop this run lower", ["z_cart_decrease"]),  # refused as a release
])
def test_a_time_is_no_thing_lifted(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


def test_lifting_a_thing_is_still_refused(matcher, kitchen):
    assert matcher.match("lift the cup", kitchen).reason == "unsupported"


@pytest.mark.parametrize("line", ["down the hall there's coffee", "the lab is up the stairs", "he lives down the road"])
def test_a_place_along_a_way_is_no_direction(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


@pytest.mark.parametrize(("line", "want"), [
    # a thing that can wait is put off, not a pause ("the leftovers can wait, go higher" was refused)
    ("emails can wait, faster please", ["speed_increase"]),
    ("that can wait, keep away from the cup", ["obj_distance_increase:cup"]),
    ("lunch will have to wait, go a bit lower", ["z_cart_decrease"]),
])
def test_a_thing_that_can_wait_is_no_pause(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["go higher and wait there", "it should wait at the jug", "can you wait above the bowl"])
def test_a_wait_of_the_arm_is_still_refused(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features
