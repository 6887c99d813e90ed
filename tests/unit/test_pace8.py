"""Issue 14, eighth round (pace8): clear everyday SPEED lines that the policy asked about or refused.

Each class is tested with wordings written for this round that are in no data file (each was seen
failing before its fix), plus lines of the same shape that must keep asking. Real model, real
matcher; the idioms come from the shipped `language/speed_idioms.txt`."""

from __future__ import annotations

import ast
import json
import re
from pathlib import Path

import pytest

from extract_chat.language.speed_talk import (
    SpeedIdiomError,
    parse_speed_idioms,
    speed_aside,
    speed_idioms,
)
from tests.conftest import acts, moves_nothing

# --- the lexicon file ------------------------------------------------------------------------------


def test_the_shipped_lexicon_reads_and_joins_one_pattern_per_way():
    ways = [side for _, side in speed_idioms()]
    assert ways == [-1, +1, 0]  # slower claims first, then faster, then the words of no way


def test_word_classes_expand_and_spaces_are_any_run_of_spaces():
    (regex, side), = parse_speed_idioms("@who = he|she\n@feel = sad|glum\nslower (@who) is (@feel)\n")

    assert side == -1
    assert re.fullmatch(regex, "she   is glum") and not re.fullmatch(regex, "it is glum")


@pytest.mark.parametrize("text, says", [
    ("quicker the pace", "start with faster, slower or none"),
    ("faster @nowhere now", "unknown word class @nowhere"),
    ("@ = a|b", "a word class reads"),
    ("slower (unclosed", "line 1"),
])
def test_a_bad_lexicon_line_says_which_line_and_what_to_fix(text, says):
    with pytest.raises(SpeedIdiomError, match=r"speed_idioms\.txt line \d+"):
        parse_speed_idioms(text)
    with pytest.raises(SpeedIdiomError, match=says.replace("@", r"\@")):
        parse_speed_idioms(text)


# --- the time it takes: a complaint wants faster ------------------------------------------------
# "i could make a cup of tea in the time this takes" was out of scope, "the cycle time is too long"
# asked, "it should take less time to finish" went SLOWER; "the cycle time needs to come down" (new)
# moved the path DOWN


@pytest.mark.parametrize("line", [
    "i could run a marathon in the time this takes",
    "the whole run takes way too long",
    "each pass takes too much time",
    "it needs to take less time",
    "it should finish sooner",
    "the cycle time needs to come down",
    "the cycle time is way too long",
    "we'll be here all week",
])
def test_a_complaint_about_the_time_it_takes_is_faster(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_increase"])


# --- a person or a thing kept waiting is no pause --------------------------------------------------


@pytest.mark.parametrize("line", [
    "i've grown a beard waiting for it",
    "my samples are waiting, it could get a move on",
    "i'm still waiting for it to get there",
])
def test_waiting_said_of_someone_is_a_complaint_not_a_pause(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_increase"])


# --- similes of slowness -------------------------------------------------------------------------


@pytest.mark.parametrize("line", [
    "it's like watching a kettle boil",
    "my grandad moves quicker than this",
    "it looks like its buffering",
    "it's moving in slow motion",
    "bro it's laggy af",
    "it moves like continental drift",
])
def test_a_simile_of_slowness_is_faster(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_increase"])


# --- fear of the speed wants slower; a fear of the arm alone says no way ------------------------


@pytest.mark.parametrize("line", [
    "the speed of it scares me",
    "how fast it goes makes me jumpy",
    "the pace puts me on edge",
    "the speed it moves at worries me",
    "the speed frightens me",
    "i'm scared of it, can it go less fast",
    "i'd be happier if it took things slowly",
])
def test_fear_of_the_speed_is_slower(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_decrease"])


@pytest.mark.parametrize("line", [
    "i'm afraid of it",
    "it makes me nervous",
    "the time it takes is fine",
    "could it wait for me at the jug",
    "great, full speed past the cup",
])
def test_a_feeling_or_a_remark_without_a_way_still_asks(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_a_fear_of_the_arm_is_an_aside_not_a_reference():
    assert speed_aside("she's scared of it")
    assert not speed_aside("keep further from it")


# --- registers: the idiom's words are no object, no pause, no height -------------------------------


@pytest.mark.parametrize("line, expected", [
    ("ease up on the throttle", "speed_decrease"),          # no throttle in the scene
    ("forget the caution, just speed up", "speed_increase"),
    ("skip the careful approach and get a move on", "speed_increase"),  # no careful approach either
    ("it needs to hustle along, we're late", "speed_increase"),
    ("put a bit of pace on it", "speed_increase"),
    ("a touch more sprightly please", "speed_increase"),
    ("it could stand to be a little zippier", "speed_increase"),
    ("it can afford to be snappier", "speed_increase"),
])
def test_a_speed_idiom_of_any_register_is_read(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "a smidge too zippy for me",   # the plain adjective is how it is: "too" wants slower
])
def test_a_plain_adjective_is_still_read_as_the_state(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_decrease"])


# --- a measure of something else is no place ------------------------------------------------------


@pytest.mark.parametrize("line", [
    "i could drink a cup of coffee in the time this takes",
    "i could eat a bowl of soup in the time it takes",
])
def test_a_cup_of_something_is_no_place_for_the_speed(matcher, kitchen, line):
    acts(matcher.match(line, kitchen), ["speed_increase"])


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    data = Path(__file__).resolve().parents[2] / "extract_chat" / "data"
    said = set()
    for path in data.glob("*.jsonl"):
        for row in path.read_text(encoding="utf-8").splitlines():
            if row.strip():
                record = json.loads(row)
                said.update(t["say"].lower() for t in record.get("turns", ()))
                if "utterance" in record:
                    said.add(record["utterance"].lower())
    tree = ast.parse(Path(__file__).read_text(encoding="utf-8"))
    ours = {n.value.lower() for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
