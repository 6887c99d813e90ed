"""Issue 14, eighth round (pace8): clear everyday SPEED lines that the policy asked about or refused.

Each class is tested with wordings written for this round that are in no data file (each was seen
failing before its fix), plus lines of the same shape that must keep asking. Real model, real
matcher; the idioms come from the shipped `language/speed_idioms.txt`."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from extract_chat.language.speed_talk import (
    SpeedIdiomError,
    parse_speed_idioms,
    speed_aside,
    speed_idioms,
)
from tests.conftest import acts, module_strings, moves_nothing, tuning_utterances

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


# --- a second list, written after the first fixes and run once before any more (23:57 UTC):
# 38 of 42 right at its first run; the four it missed are here too ----------------------------------


@pytest.mark.parametrize("line, expected", [
    ("i could read the whole newspaper in the time it takes", "speed_increase"),
    ("the total time is far too long", "speed_increase"),
    ("each run needs to take less time", "speed_increase"),
    ("can the cycle time be shorter", "speed_increase"),              # missed at first: a question's order
    ("i've aged ten years watching this", "speed_increase"),         # missed at first: 'ten years' was an amount
    ("we're all sat here waiting for it to finish", "speed_increase"),  # missed at first: a pause
    ("my experiment is waiting, hurry it along", "speed_increase"),
    ("its like watching grass grow", "speed_increase"),
    ("my grandma walks faster than that", "speed_increase"),
    ("the thing's lagging so bad", "speed_increase"),
    ("honestly this is like dial-up internet", "speed_increase"),
    ("the pace of it frightens my son", "speed_decrease"),
    ("how quickly it moves gives me the creeps", "speed_decrease"),
    ("the speed is making my mum anxious", "speed_decrease"),
    ("he's terrified of the speed", "speed_decrease"),
    ("my daughter is scared of it, slower please", "speed_decrease"),
    ("i'd feel safer if it took its time", "speed_decrease"),
    ("let it take its time", "speed_decrease"),
    ("less hurry please", "speed_decrease"),
    ("it could be a little peppier", "speed_increase"),
    ("enough of the dithering, speed up", "speed_increase"),
    ("it needs to zip along a bit", "speed_increase"),
])
def test_a_second_fresh_list_of_everyday_speed_lines(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), [expected])


def test_a_time_taken_to_reach_a_thing_is_no_distance(matcher, kitchen):
    """Missed at first: "to reach the bowl" moved the path closer to the bowl as well."""
    r = matcher.match("it took a whole month to reach the bowl", kitchen)
    assert not r.needs_clarification and all("speed_increase" in f.feature.id for f in r.features), r.explain()


@pytest.mark.parametrize("line", [
    "it scares me",
    "my mum is nervous of it",
    "the cycle time is fine",
    "i'm waiting for my tea",
    "wait there for a moment",
])
def test_the_second_list_still_asks_where_no_way_is_said(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


# --- a learner's grammar: the article, the copula, the adverb, "more good", "is better if" -----------


@pytest.mark.parametrize("typed, read", [
    ("robot is very slowly, quicker please", "the robot is very slow, quicker please"),
    ("robot going very slow, want more speed", "the robot is going very slow, want more speed"),
    ("i think is more good if it go more fast", "i think is better if it goes faster"),
    ("the robot move too much fastly", "the robot moves too fast"),
    ("move the arm slowly", "move the arm slowly"),        # an order's adverb stays
    ("the robot is slowly getting there", "the robot is slowly getting there"),
])
def test_a_learners_grammar_is_read_as_meant(typed, read):
    from extract_chat.language.texting import read_texting

    assert read_texting(typed)[0] == read


@pytest.mark.parametrize("line, expected", [
    ("robot is very slowly, please more fast", "speed_increase"),
    ("robot going very slow, want more speed", "speed_increase"),
    ("i think is more good if it go more fast", "speed_increase"),
    ("it is more better if it go slowly", "speed_decrease"),
    ("robot is too much quick", "speed_decrease"),
    ("robot is very quickly, please more slow", "speed_decrease"),
    ("arm going too fast, i want slower", "speed_decrease"),
    ("i think is better if it move faster", "speed_increase"),
    ("robot is too much slowly", "speed_increase"),
])
def test_a_learners_speed_line_acts(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), [expected])


def test_the_progressive_is_no_participle_clause():
    from extract_chat.language.compound import split_clauses

    assert split_clauses("it's going very slow, more speed please")[0] == "it's going very slow"


# --- sarcasm: certain only with a marker ------------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("oh brilliant, flying past the bowl at full speed, nothing could possibly go wrong", "obj_speed_decrease:bowl"),
    ("sure, zoom right by the apple, what's the worst that could happen", "obj_speed_decrease:apple"),
    ("great, racing past the jug at full tilt, what could possibly go wrong", "obj_speed_decrease:water jug"),
    ("oh brilliant so fast, i could have made dinner in the time this takes", "speed_increase"),
    ("great, really fast, i've grown a beard waiting", "speed_increase"),
])
def test_sarcasm_with_a_marker_is_read_by_what_it_wants(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "great, zooming past the cup",          # no marker: praise or sarcasm, the words cannot tell
    "oh lovely, full speed by the bowl",
])
def test_praise_of_the_speed_without_a_marker_still_asks(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


# --- a part of the path said by a thing is the speed near it -----------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("slow the last stretch near the apple", "obj_speed_decrease:apple"),
    ("the bit by the bowl could go faster", "obj_speed_increase:bowl"),
    ("take the approach to the cup more gently", "obj_speed_decrease:cup"),
    ("the stretch by the cup could be quicker", "obj_speed_increase:cup"),
    ("take the last part by the jug slower", "obj_speed_decrease:water jug"),
])
def test_a_part_of_the_path_by_a_thing_is_the_speed_there(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", ["speed up the last bit", "slow the final stretch before the end"])
def test_a_part_of_the_path_by_no_thing_is_still_a_speed_over_time(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_a_path_part_in_the_feeding_scene(real_encoder, manipulation_pack):
    """The language dev set's convention: the manipulation pack on the feeding scene (mouth, bowl)."""
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import Matcher

    scene = load_scene(Path(__file__).resolve().parents[2] / "scenes" / "feeding.json")
    m = Matcher(real_encoder, manipulation_pack)
    acts(m.match("he flinches, slow the last bit near his mouth", scene), ["obj_speed_decrease:mouth"])
    acts(m.match("she gets fed up waiting between bites", scene), ["speed_increase"])
    acts(m.match("grandad's nervous of it, can it go less quick", scene), ["speed_decrease"])


# --- a person's judgement, the speed dialled down, lingering said of the arm --------------------------
# "turn the speed back down please" and "bring the pace right back down" (new) moved the path DOWN as well


@pytest.mark.parametrize("line, expected", [
    ("grandma finds it rather quick", ["speed_decrease"]),
    ("my son found it a bit too brisk", ["speed_decrease"]),
    ("she finds it painfully slow", ["speed_increase"]),
    ("turn the speed back down please", ["speed_decrease"]),
    ("bring the pace right back down", ["speed_decrease"]),
    ("it kind of loiters near the cup, speed up there", ["obj_speed_increase:cup"]),
    ("it really lingers at the bowl", ["obj_speed_increase:bowl"]),
])
def test_judgements_dials_and_lingering(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", [
    "linger by the cup for a moment",      # an order to linger is a pause
    "she finds it fine",
])
def test_an_order_to_linger_or_a_fine_judgement_moves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


# --- an idiom said negated or of the past says no way -------------------------------------------------


@pytest.mark.parametrize("line", [
    "the speed does not make me nervous",
    "the speed doesn't scare me",
    "i'm not scared of the speed",
    "the pace makes me happy",
    "it doesn't take too long",
    "the cycle time is not too long",
    "it never takes forever",
    "i'm not bored waiting",
    "the cycle time used to be too long",
    "the run took a week last time, now it's fine",
])
def test_an_idiom_negated_or_in_the_past_asks(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    ("take your time near the cup", ["obj_speed_decrease:cup"]),
    ("it takes its time near the cup", ["obj_speed_increase:cup"]),
    ("there's no rush, take it slower", ["speed_decrease"]),
    ("my mum would feel better if it took its time", ["speed_decrease"]),
    ("don't take your time", ["speed_increase"]),
])
def test_time_taken_wished_or_described(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


def test_a_part_read_by_an_idiom_the_whole_line_does_not_hold_still_asks(real_encoder, manipulation_pack):
    """"it lingers" alone is slowness; "it lingers too far from her cheek" is a place: the part
    "it lingers" must not act on the idiom's strength (it sped up as well)."""
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import Matcher

    scene = load_scene(Path(__file__).resolve().parents[2] / "scenes" / "feeding.json")
    r = Matcher(real_encoder, manipulation_pack).match("it lingers way too far from his mouth", scene)
    assert not any("speed" in f.feature.id for f in r.features), r.explain()


# --- a description with its subject left out; one speed change said twice around its place -------------
# "dawdles at the cup, get a move on", "whizzes by the apple, ease off", "zooms past the bowl" and "crawls
# along" (new) all went the WRONG way: read as orders


@pytest.mark.parametrize("line, expected", [
    ("dawdles at the cup, get a move on", ["obj_speed_increase:cup"]),
    ("whizzes by the apple, ease off", ["obj_speed_decrease:apple"]),
    ("zooms past the bowl", ["obj_speed_decrease:bowl"]),
    ("crawls along", ["speed_increase"]),
    ("speeds up near the cup please", ["obj_speed_increase:cup"]),   # an order in the third person stays one
    ("it's so slow passing the cup, hurry up, quicker", ["obj_speed_increase:cup"]),
    ("too fast going past the bowl, slow down, gently", ["obj_speed_decrease:bowl"]),
    ("it crawls heading past the jug, speed up, faster please", ["obj_speed_increase:water jug"]),
])
def test_a_subjectless_description_and_a_speed_said_twice_round_its_place(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
