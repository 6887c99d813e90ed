"""Issue 14, eleventh round (asks11): clear in-scope lines the policy ASKED about (low_confidence, opposites) or
moved the wrong way, by class of wording, not by line.

Every line here was written for this round and is in no data file (`test_fresh_lines_are_in_no_data_file`). Per
class, the first list was written and run once BEFORE the fix (its first-run figure is the honest one), the second
written after the fix and run once. Lines of the same shape that must still ask are kept beside them: a line whose
way is not clear asks, never guesses.

The classes and their mechanisms:
- a warning of consequence ("any closer to the bowl and it's gonna knock it over", "if it gets any nearer the cup
  it'll crack it", "one more inch to the left and it falls off the table"): `language.warning_talk` reads it as the
  negated order ("don't go any closer to the bowl"); a small amount with a consequence that names neither harm nor
  the goal asks (`warning_talk.unsure_warning`);
- a complaint and its remedy that agree: "still slow" opening a clause is the state (`polarity._DEGREE_JUDGEMENT`), a
  negated modal question is a plea ("couldn't it go higher", "could it not go a bit quicker": `polarity._WHY_NOT`), a
  person's taste granted before "but" is no request (`language.concessions`), a place part keeps its own way when the
  request's "too" would flip it (`matcher._place_flipped_by_request`), learners' bare verb with a plain degree ("it
  travel far from apple") is what it does (`polarity._COMPLAINT`), a degree that is a judgement by itself
  ("dangerously close") is the state;
- pictures of manner and closeness: the arm named a slow or a fast one ("what a dawdler", "a right speed demon"), a
  picture of closeness done to a thing ("tailgating", "giving the apple a cuddle", "smothering"), the rest of a simile
  is the simile's ("like a snail out for a sunday stroll"), the arm with a word of feeling is the arm ("that wee arm")
  (`polarity._PICTURES`, `_SIMILE_HEAD`, `_MOTION_SUBJECT`, `matcher._OTHER_SUBJECT`);
- Scots words ("dinnae", "ower close", "awfy", "tae", "gie", "aff", "doon", "haud"): `language.dialect_words`, before the
  typo reader (which took "awfy" for "away").
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import check_line, module_strings, tuning_utterances

# --- a warning of consequence ----------------------------------------------------------------------
# before the fix 4 of 15 acted right, 6 asked and 5 moved the FEARED way ("get any closer to the apple and
# you'll bruise it" went closer, "go any higher and it hits the shelf" higher); after, 9 of 10 fresh ones, and the
# tenth moved closer (it asks now, below)


@pytest.mark.parametrize("line, expected", [
    ("any closer to the bowl and it's gonna knock it over", ["obj_distance_increase:bowl"]),
    ("one more inch towards the jug and it'll tip it", ["obj_distance_increase:water jug"]),
    ("if it goes any faster its going to throw the apple", ["speed_decrease"]),
    ("any quicker and the apple flies off", ["speed_decrease"]),
    ("get any closer to the apple and you'll bruise it", ["obj_distance_increase:apple"]),
    ("any further from the bowl and it wont reach it", ["obj_distance_decrease:bowl"]),
    ("closer to the jug than that and it's going to knock it flying", ["obj_distance_increase:water jug"]),
    ("if it gets any nearer the cup it'll crack it", ["obj_distance_increase:cup"]),
    ("go any higher and it hits the shelf", ["z_cart_decrease"]),
    ("a touch closer to the bowl and it'll be in the soup", ["obj_distance_increase:bowl"]),
    ("one more bit to the left and it falls off the table", ["y_cart_increase"]),
    # written after the fix
    ("any nearer to the water jug and it'll knock it off the table", ["obj_distance_increase:water jug"]),
    ("if it gets any lower it's going to drag along the table", ["z_cart_increase"]),
    ("any faster and the cup goes flying", ["speed_decrease"]),
    ("much further from the apple and it can't pick it up", ["obj_distance_decrease:apple"]),
    ("another inch to the right and it'll hit the wall", ["y_cart_decrease"]),
    ("go any slower and i'll fall asleep", ["speed_increase"]),
    ("a fraction closer to the cup and it'll crack it", ["obj_distance_increase:cup"]),
    ("if the arm goes any higher it will hit the lamp", ["z_cart_decrease"]),
    ("lower than that and it'll scrape the table", ["z_cart_increase"]),
    # a small amount with its goal is an order; with a consequence that is neither, it asks
    ("a bit lower and it'll be spot on", ["z_cart_decrease"]),
    ("a touch faster and it'll be perfect", ["speed_increase"]),
    ("one more cm towards the bowl and we'll have soup everywhere", None),
    # a comparison of speed is no warning
    ("my grandad walks faster than that and he's 90", ["speed_increase"]),
])
def test_a_warning_asks_for_the_other_way(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a complaint and its remedy agree ----------------------------------------------------------------
# before the fix 9 of 15 acted right and 6 asked; after, 9 of 10 (the tenth asked)


@pytest.mark.parametrize("line, expected", [
    ("he likes a gentle pace but this is sluggish even for him, speed it up", ["speed_increase"]),
    ("i know she prefers it fast but this is rushed even for her, calm it down", ["speed_decrease"]),
    ("higher. still low. higher", ["z_cart_increase"]),
    ("its crawling, could it not go a bit quicker", ["speed_increase"]),
    ("it pass very far of the cup, please near to the cup", ["obj_distance_decrease:cup"]),
    ("it travel far from the apple", ["obj_distance_decrease:apple"]),
    ("it is too far from the cup, please go near", ["obj_distance_decrease:cup"]),
    # written after the fix
    ("still sluggish, step it up please", ["speed_increase"]),
    ("lower. still high. lower", ["z_cart_decrease"]),
    ("my dad normally likes it gentle but this is far too slow even for him, quicker", ["speed_increase"]),
    ("couldn't you go a little faster, it's crawling", ["speed_increase"]),
    ("it come too near the water jug, please more far from it", ["obj_distance_increase:water jug"]),
    ("and still too close to the apple, back away", ["obj_distance_increase:apple"]),
    ("the kids enjoy it fast but this is rushed even for them, slow it down", ["speed_decrease"]),
    ("it move so slow, please fast", ["speed_increase"]),
    ("still far from the cup, get closer", ["obj_distance_decrease:cup"]),
    # a judging degree alone is the state ("dangerously close to the cup" went CLOSER)
    ("dangerously close to the cup", ["obj_distance_increase:cup"]),
    ("nope, still close to the bowl", ["obj_distance_increase:bowl"]),
    # the remedy against the complaint still asks; a bare "could you not ..." is the British "please don't"
    ("too slow, slower", None),
    ("too close to the bowl, closer", None),
    ("still fast, faster", None),
    ("still slow, slower", None),
    ("could you not rush it", ["speed_decrease"]),
    ("i like it slower but only near the cup", ["obj_speed_decrease:cup"]),  # a change asked for, no taste granted
])
def test_a_complaint_and_its_remedy_agree(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- pictures of manner and closeness ------------------------------------------------------------------
# before the fix 12 of 15 acted right, 2 asked and 1 went the wrong way ("what a dawdler" went SLOWER); after,
# 9 of 10 (the tenth asked)


@pytest.mark.parametrize("line, expected", [
    ("it's moving like a snail out for a sunday stroll", ["speed_increase"]),
    ("it's tailgating the water jug", ["obj_distance_increase:water jug"]),
    ("what a dawdler", ["speed_increase"]),
    ("stop smothering the cup, let it breathe", ["obj_distance_increase:cup"]),
    # written after the fix
    ("it's being such a slowpoke", ["speed_increase"]),
    ("what a plodder this arm is", ["speed_increase"]),
    ("it's tailgating the apple again", ["obj_distance_increase:apple"]),
    ("quit smothering the bowl", ["obj_distance_increase:bowl"]),
    ("it keeps giving the cup a big hug", ["obj_distance_increase:cup"]),
    ("it crawls like a tortoise on a lazy afternoon", ["speed_increase"]),
    ("it's nuzzling the water jug", ["obj_distance_increase:water jug"]),
    ("it's a right speed demon today", ["speed_decrease"]),
    ("that silly arm is crawling", ["speed_increase"]),
])
def test_pictures_say_their_way(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- Scots words ---------------------------------------------------------------------------------------
# before the fix 7 of 15 acted right, 4 asked and 4 went the wrong way ("dinnae hug the apple" CLOSER, "dinnae go
# sae fast" FASTER, "it's ower close tae the apple" UP); after, 10 of 10


@pytest.mark.parametrize("line, expected", [
    ("dinnae go sae fast", ["speed_decrease"]),
    ("keep aff the bowl", ["obj_distance_increase:bowl"]),
    ("it's ower close tae the apple", ["obj_distance_increase:apple"]),
    ("gie the jug mair room", ["obj_distance_increase:water jug"]),
    ("dinnae hug the apple", ["obj_distance_increase:apple"]),
    ("awfy close tae the jug there", ["obj_distance_increase:water jug"]),
    ("haud aff the cup a wee bit", ["obj_distance_increase:cup"]),
    ("ye're gaun ower fast", ["speed_decrease"]),
    # written after the fix
    ("dinnae rush past the bowl", ["obj_speed_decrease:bowl"]),
    ("it's ower slow, gie it mair speed", ["speed_increase"]),
    ("keep it aff the water jug", ["obj_distance_increase:water jug"]),
    ("it's gaun ower high", ["z_cart_decrease"]),
    ("ye're awfy near the apple", ["obj_distance_increase:apple"]),
    ("dinnae crowd the cup sae much", ["obj_distance_increase:cup"]),
    ("it cannae be that slow, speed it up", ["speed_increase"]),
    ("bring it doon a wee bit, it's ower high", ["z_cart_decrease"]),
    ("haud aff the bowl", ["obj_distance_increase:bowl"]),
    ("it's no gaun fast enough", ["speed_increase"]),
])
def test_scots_words_are_read(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a person and a height judged ---------------------------------------------------------------------------
# the particle of a verb of arriving ("coming up too low for him") is no way (`polarity`: claimed with none); no list
# was run before this fix (it came from a tuning line); written after it, 9 of 10 acted right and one asked


@pytest.mark.parametrize("line, expected", [
    ("my mum says the spoon comes up way too low for her", ["z_cart_increase"]),
    ("dad reckons it's coming in too high for him", ["z_cart_decrease"]),
    ("the spoon swings in a bit too low for my son", ["z_cart_increase"]),
    ("she says it goes in too high", ["z_cart_decrease"]),
    ("nan thinks the arm is moving in too low", ["z_cart_increase"]),
    ("the nurse says it comes up too high for the patient", ["z_cart_decrease"]),
    ("my wife finds the spoon coming up too low", ["z_cart_increase"]),
    ("grandma says it's coming up a bit too low", ["z_cart_increase"]),
])
def test_a_judged_height_beside_a_particle(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


# --- the lines of the class still asked: never acted the wrong way ----------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("slow. still slow. quicker please", "speed_increase"),  # a bare "slow." may be the order
    ("the poor robot is dragging along like a sleepy pensioner", "speed_increase"),
    ("why must it be such a slowcoach, could it not hurry", "speed_increase"),
])
def test_still_asked_lines_never_act_the_wrong_way(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    assert result.needs_clarification or [f.feature.id for f in result.features] == [expected], result.explain()


def test_a_height_and_a_person_bending_never_goes_down(matcher, feeding):
    result = matcher.match("it is coming up so low she has to bend down", feeding)
    assert result.needs_clarification or [f.feature.id for f in result.features] == ["z_cart_increase"], result.explain()


def test_the_readers_leave_other_lines_alone():
    from extract_chat.language.concessions import read_concession
    from extract_chat.language.dialect_words import read_dialect_words
    from extract_chat.language.warning_talk import read_warning

    assert read_warning("a bit lower and it'll be perfect") == ("a bit lower and it'll be perfect", None)
    assert read_warning("much too close to the cup and it scares me")[1] is None
    assert read_warning("any closer to the cup and it's gonna smash it")[0] == "don't go any closer to the cup"
    assert read_concession("i want it higher but keep it off the cup", ["cup"])[1] is None
    assert read_concession("she likes it close to the cup but this is too close", ["cup"])[1] is None
    assert read_dialect_words("move it over the bowl")[1] is None
    assert read_dialect_words("go ower the bowl")[0] == "go over the bowl"


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    mine = {s for s in module_strings(Path(__file__)) if " " in s and len(s) < 120 and not s.startswith(("issue", "a "))}
    assert not mine & said, sorted(mine & said)
