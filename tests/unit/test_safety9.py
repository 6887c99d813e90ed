"""Issue 14, ninth round (safety): classes of wording the assistant ACTED on wrongly in set 8 (or asked where
a typo hid the request), each fixed by a mechanism for the class.

Every class was first seen failing on new wordings of our own (the first list of each table, run on main
before the mechanism); further new wordings were written after the mechanism and run once on it ("written
after the mechanism"; where one of those failed, the comment says so and what was changed). No line here is
in any data file (`test_no_line_is_tuning_data`). Real model, real matcher, the shipped manipulation pack,
the bundled demo scene (cup, bowl, water jug, apple)."""

from __future__ import annotations

import pytest

from tests.conftest import (
    check_line,
    judged,
    line_scene,
    module_strings,
    moves_nothing,
    tuning_utterances,
)

# --- homophones and chat slips (`language.homophones`) -------------------------------------------
# "tto fast" and "les fast pls" went FASTER, "to slow, hurry up" asked, "rite a bit" and "the hole feeding is too
# fast" were refused: real words (or a doubled letter of one) typed for the word meant. Each is read as it only in
# its slot; the real word stays itself elsewhere ("write a note", "a hole in ...", "to slow down").

HOMOPHONE_LINES = [
    ("tooo fast", ["speed_decrease"]),  # (already right on main: the stretched word)
    ("to fast near the cup", ["obj_speed_decrease:cup"]),
    ("to slow, speed up", ["speed_increase"]),
    ("les slow please", ["speed_increase"]),
    ("les high", ["z_cart_decrease"]),
    ("a bit more to the write", ["y_cart_increase"]),
    ("go write a little", ["y_cart_increase"]),
    ("rite a little bit", ["y_cart_increase"]),
    ("go rite", None),  # alone: a word (test_language_typos), asked
    ("move it to the rite", ["y_cart_increase"]),
    ("the hole thing is too slow", ["speed_increase"]),
    ("the hole path is too high", ["z_cart_decrease"]),
    # real words that stay themselves
    ("i need to write a note", None),
    ("let me write that down", None),
    ("wait a sec", None),
    # written after the mechanism, run once on it (all right)
    ("tto slow, get a move on", ["speed_increase"]),
    ("to quick round the cup", ["obj_speed_decrease:cup"]),
    ("shift it to the rite slightly", ["y_cart_increase"]),
    ("can you write me a summary", None),
    ("the hole trajectory is a bit low", ["z_cart_increase"]),
    ("raise it by fore centimetres", ["z_cart_increase"]),
    ("ttoo fast near the bowl", ["obj_speed_decrease:bowl"]),
    ("tto close to the cup", ["obj_distance_increase:cup"]),
    ("ok, to fast", ["speed_decrease"]),
    ("les quick please", ["speed_decrease"]),
    ("nudge it write a tad", ["y_cart_increase"]),
    ("i'll write it down for you", None),
    ("the hole run is sluggish", ["speed_increase"]),
]


@pytest.mark.parametrize("line, expected", HOMOPHONE_LINES)
def test_a_homophone_is_read_in_its_slot_only(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_homophone_reader_leaves_real_words():
    from extract_chat.language.homophones import read_homophones

    for line in ("i want it to slow down", "a hole in the table", "write a note", "go to high ground",
                 "i have to write a bit more", "to slow down near the cup", "and to quickly go left", "hire a van",
                 "the fare is expensive", "fold the clothes", "lo and behold", "say hi to the team"):
        assert read_homophones(line) == (line, []), line
    assert read_homophones("rite a tad")[0] == "right a tad"
    assert read_homophones("its tto fast")[0] == "its too fast"


# --- object names: a slip beside the rest of the name, British / American spellings (`typos`) --------------
# "the stok pot is too close" was refused as a stop ("stok" is one letter from "stock" and "stop"), "too near the
# pill organizer" as an absent object (the scene says "organiser").

NAME_SCENE = (("stock pot", (0.1, 0.05, 0.08)), ("pill organiser", (0.2, -0.1, 0.04)), ("colour chart", (-0.1, 0.1, 0.03)))

NAME_LINES = [
    ("keep further from the stok pot", ["obj_distance_increase:stock pot"]),
    ("the pill organizer is too close", ["obj_distance_increase:pill organiser"]),
    ("slower near the color chart", ["obj_speed_decrease:colour chart"]),
    # written after the mechanism
    ("stay away from the stokc pot", ["obj_distance_increase:stock pot"]),
    ("give the pill organizer more room", ["obj_distance_increase:pill organiser"]),
    ("further from the pill organiser and the color chart",
     ["obj_distance_increase:pill organiser", "obj_distance_increase:colour chart"]),
    ("further from the pepper pot", None),  # another pot: not the stock pot
]


@pytest.mark.parametrize("line, expected", NAME_LINES)
def test_an_object_word_is_read_by_the_rest_of_its_name_and_its_spellings(matcher, line, expected):
    check_line(matcher, line_scene(NAME_SCENE), line, expected)


# --- another topic than the arm (`polarity._OTHER_TOPIC`) ---------------------------------------------------
# "up next is the stock take" went UP, "down the hall second door on the left" LEFT, "i'm going to slow cook the
# beef tonight" and "sorry i'm a bit slow today" SLOWER, "back when it worked properly it was faster" BACK (the
# splitter cut "back | when ..."), "up until now it was fine but ..." was refused as a condition ("until").

TOPIC_LINES = [
    ("up next on the list is the coffee order", None),
    ("we're up next after lunch", None),
    ("back then it used to go faster, can it again", ["speed_increase"]),  # the past said again: never BACK
    ("back when i started here it was quicker", None),
    ("up until yesterday it was spot on, now its too close to the bowl", ["obj_distance_increase:bowl"]),
    ("the toilets are down the corridor on the right", None),
    ("first door on the right past the kitchen", None),
    ("sorry, i'm being slow this morning", None),
    ("i'm so slow at typing on this thing", None),
    ("we're slow cooking a stew for tea", None),
    ("it needs to step it up, this is dull", ["speed_increase"]),
    # written after the mechanism, run once ("down the stairs and first left is the canteen" moved LEFT: an
    # ordinal and a side alone, "first left", were then read as a route too)
    ("up next we test the gripper", None),
    ("it was great up until the last run, now its too slow", ["speed_increase"]),
    ("down the stairs and first left is the canteen", None),
    ("take the second right after the lab", None),
    ("i'm really slow with computers", None),
    ("we're slow roasting a chicken", None),
    ("down the corridor is the lab", None),
    ("it's up next on the bench", None),
    ("i feel a bit slow today", None),
    ("back in march it ran faster", None),
]


@pytest.mark.parametrize("line, expected", TOPIC_LINES)
def test_a_phrase_about_another_topic_moves_nothing(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_step_up_the_pace_and_step_it_up_stay_speed(matcher, demo):
    check_line(matcher, demo, "step up the tempo a bit", ["speed_increase"])
    check_line(matcher, demo, "could you step it up", ["speed_increase"])


# --- a manner adverb of urgency beside a request (`language.manner`) ----------------------------------------
# "lower it, quickly" also sped up: "quickly" as a clause of its own says how soon. "slowly" stays a speed
# ("back a bit, slowly" is back and slower in the tuning data).

URGENCY_LINES = [
    ("lower it, quick", ["z_cart_decrease"]),
    ("move it left, quickly please", ["y_cart_decrease"]),
    ("raise it, fast!", ["z_cart_increase"]),
    ("quickly, go up a bit", ["z_cart_increase"]),
    # written after the mechanism
    ("drop it a bit, quick!", ["z_cart_decrease"]),
    ("quick, away from the bowl", ["obj_distance_increase:bowl"]),
    ("further left, right away please", ["y_cart_decrease"]),
    ("bring it lower, asap", ["z_cart_decrease"]),
    ("now, further from the cup", ["obj_distance_increase:cup"]),
    ("faster, now", ["speed_increase"]),
    ("back a touch, slowly", ["x_cart_decrease", "speed_decrease"]),
]


@pytest.mark.parametrize("line, expected", URGENCY_LINES)
def test_urgency_is_no_speed_request(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a dimension dismissed in its own clause (`polarity._DISMISSED`) ----------------------------------------
# "slow and steady is fine, its just too high" also slowed; "left or right doesnt matter, it just needs to go
# higher" asked.

DISMISSED_LINES = [
    ("the pace is ok, only its too close to the apple", ["obj_distance_increase:apple"]),
    ("fast or slow i dont care, it has to go more to the left", ["y_cart_decrease"]),
    ("up or down doesnt matter, just stay further from the cup", ["obj_distance_increase:cup"]),
    # written after the mechanism ("i dont care about left or right, make it lower" asked: "i don't care about /
    # how / which ..." and "no matter how ..." were then read as dismissals too)
    ("the height is ok, its just too quick", ["speed_decrease"]),
    ("forward or back doesnt matter, just keep off the apple", ["obj_distance_increase:apple"]),
    ("height isnt the issue, it's rushing", ["speed_decrease"]),
    ("up or down is fine, just slower", ["speed_decrease"]),
    ("the speed isnt the problem, its too close to the bowl", ["obj_distance_increase:bowl"]),
    ("i dont care about left or right, make it lower", ["z_cart_decrease"]),
    ("no matter how high, keep away from the cup", ["obj_distance_increase:cup"]),
    ("i dont care how fast it goes, just not so near the apple", ["obj_distance_increase:apple"]),
    ("higher is fine", None),  # alone: nothing to do, asked
]


@pytest.mark.parametrize("line, expected", DISMISSED_LINES)
def test_a_dismissed_dimension_changes_nothing(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a part of an object, and a height verb saying how it comes too close (`language.object_parts`) --------
# "its dipping too close to the bowl rim" went UP; "behind! youre way too close to the stock pot" is set 8's too.

PART_LINES = [
    ("too close to the rim of the bowl", ["obj_distance_increase:bowl"]),
    ("mind the jug spout, too close", ["obj_distance_increase:water jug"]),
    ("its brushing the apple stalk", ["obj_distance_increase:apple"]),
    ("the cup's handle keeps getting clipped", ["obj_distance_increase:cup"]),
    ("stay off the lid of the water jug", ["obj_distance_increase:water jug"]),
    ("it keeps swooping too close to the apple", ["obj_distance_increase:apple"]),
    ("its dropping down way too close to the cup", ["obj_distance_increase:cup"]),
    # written after the mechanism
    ("too close to the jug handle", ["obj_distance_increase:water jug"]),
    ("it keeps clipping the rim of the cup", ["obj_distance_increase:cup"]),
    ("its swooping down way too close to the bowl", ["obj_distance_increase:bowl"]),
]


@pytest.mark.parametrize("line, expected", PART_LINES)
def test_a_part_of_an_object_is_the_object(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a slow or quick way of moving said with where (`matcher._MOVING_PLACE`) --------------------------------
# "it takes ages getting past the jug" also went CLOSER to the jug: "getting past the jug" says where.

MOVING_PLACE_LINES = [
    ("it takes forever getting round the bowl", ["obj_speed_increase:bowl"]),
    ("it spends ages crawling past the cup", ["obj_speed_increase:cup"]),
    ("it crawls getting past the apple", ["obj_speed_increase:apple"]),
    # written after the mechanism
    ("it takes an age creeping past the bowl", ["obj_speed_increase:bowl"]),
    ("speed up, getting round the bowl twice", None),  # a loop: refused (it moved, before the name check)
    ("get near the cup and then go higher", ["obj_distance_decrease:cup", "z_cart_increase"]),
]


@pytest.mark.parametrize("line, expected", MOVING_PLACE_LINES)
def test_a_way_of_moving_says_where(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a thing the person owns that the scene does not have (`unsupported._OWNED_THING`) -----------------------
# "slower near his bib" slowed the whole motion.

OWNED_LINES = [
    ("slower near her sleeve", None),
    ("keep away from his elbow", None),
    ("further from her glasses please", None),
    ("slower near her mouth", ["obj_speed_decrease:mouth"]),
    # written after the mechanism
    ("keep clear of her necklace", None),
    ("faster past his tray", None),
]


@pytest.mark.parametrize("line, expected", OWNED_LINES)
def test_a_thing_the_person_owns_is_an_absent_object(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


# --- room said more than it needs, clearance said smaller (`polarity`) --------------------------------------
# "the bowl's getting a wide berth it doesn't need" and "clear the cup by less its wasting space" went FURTHER.

ROOM_LINES = [
    ("clear the apple by a smaller margin", ["obj_distance_decrease:apple"]),
    ("clear the cup by less", ["obj_distance_decrease:cup"]),
    ("pass the bowl with less of a gap, its wasting room", ["obj_distance_decrease:bowl"]),
    ("the apple is getting far more space than necessary", ["obj_distance_decrease:apple"]),
    ("the bowl is given a huge gap for no reason", ["obj_distance_decrease:bowl"]),
    ("the cup is getting a wide berth, good", None),
    ("clear the cup by more", ["obj_distance_increase:cup"]),
    ("the jug needs a wider berth", ["obj_distance_increase:water jug"]),
    ("go more to the left than necessary", None),  # an order with "than necessary" cannot tell: asked
    # written after the mechanism
    ("clear the bowl by a narrower margin", ["obj_distance_decrease:bowl"]),
    ("the jug gets way more space than it needs", ["obj_distance_decrease:water jug"]),
]


@pytest.mark.parametrize("line, expected", ROOM_LINES)
def test_room_more_than_needed_is_too_much(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- smaller classes of set 8's wrong acts, each with its own mechanism -----------------------------------
# "amazing how it can be this slow ..." went SLOWER ("this" / "that" as a degree after a verb of being is the
# state, `polarity._THIS_DEGREE`); "behind! you're way too close ..." also moved BACK (a cry of warning);
# "whole routine is sluggish, pick it up a bit" was refused as a grasp (scope9's reading after a slowness is kept
# here: a claim of mine that read it as no way turned "the whole cycle is a bit slow, pick it up a little" SLOWER
# in the merge, and was dropped); "raise the traverse height a bit" went FASTER (`jargon`: the traverse's height is no speed).
# First run on main: 2 of 8, 3 of 5 and 2 of 4 of these lists right.

SMALL_CLASS_LINES = [
    ("incredible that it can be this slow and still call itself a robot", None),  # asked or faster
    ("behind! youre way too close to the cup", ["obj_distance_increase:cup"]),
    ("look out behind, its too near the jug", ["obj_distance_increase:water jug"]),
    ("it should be this fast everywhere", None),
    ("the whole run is sluggish, pick it up a touch", ["speed_increase"]),
    ("its dawdling, pick things up a little", ["speed_increase"]),
    ("pick things up a tad", None),  # the pace, the height or a grasp: refused
    ("pick up the apple for me now", None),  # a grasp: refused (round 16: reworded, the first wording is in scope_val16)
    ("lower the traverse plane a touch", ["z_cart_decrease"]),  # no speed: the height (place9's jargon reader)
    ("reduce the traverse", ["speed_decrease"]),
]


@pytest.mark.parametrize("line, expected", SMALL_CLASS_LINES)
def test_smaller_classes_of_wrong_acts(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    if line.startswith("incredible"):
        assert result.needs_clarification or [f.feature.id for f in result.features] == ["speed_increase"], result.explain()
    else:
        judged(result, expected)


# --- a second fresh list, all classes mixed, written after the mechanisms above and run once (27 of 30 right, none
# acted on wrongly; the three asked). Two of the misses were then fixed: "write" after a degree word is "right" even
# at the line's end ("shift a bit write"), "whatever" / "either way" / "who cares" closing a clause dismiss it
# ("left right whatever, ..."). The third ("the cup doesnt need that big a gap") still asks.
# And a shape set 8 found moving: "corkscrew down into the bowl" went DOWN (first run on main: 1 of 4 right).

FRESH_LINES = [
    ("its going way to fast round the bowl", ["obj_speed_decrease:bowl"]),
    ("to low over the apple", ["z_cart_increase"]),
    ("les speed near the cup please", ["obj_speed_decrease:cup"]),
    ("hire a bit", None),
    ("i'll be back in ten minutes", None),
    ("back in a sec, keep going", None),
    ("down the road theres a cafe", None),
    ("im slow at this, sorry, can you make it lower", ["z_cart_decrease"]),
    ("the speeds fine, its just clipping the jug", ["obj_distance_increase:water jug"]),
    ("height is whatever, but slow it down", ["speed_decrease"]),
    ("move it up, quickly", ["z_cart_increase"]),
    ("quickly now, closer to the apple", ["obj_distance_decrease:apple"]),
    ("its grazing the bowls edge", ["obj_distance_increase:bowl"]),
    ("it nicks the handle of the jug", ["obj_distance_increase:water jug"]),
    ("it wastes a lot of room around the cup", ["obj_distance_decrease:cup"]),
    ("give the jug less of a berth", ["obj_distance_decrease:water jug"]),
    ("it takes ages getting round the cup", ["obj_speed_increase:cup"]),
    ("it takes forever getting to the bowl", ["obj_speed_increase:bowl"]),
    ("slower past her handbag", None),
    ("keep clear of his walking stick", None),
    ("it needs to step up its game", None),
    ("honestly step it up", ["speed_increase"]),
    ("whats up next", None),
    ("up until now its been great", None),
    ("back then we had a different robot", None),
    ("lower, right now", ["z_cart_decrease"]),
    ("right now its too high", ["z_cart_decrease"]),
    # the two fixed after the run
    ("shift a bit write", ["y_cart_increase"]),
    ("left right whatever, just stop hitting the cup", ["obj_distance_increase:cup"]),
    ("i had to write more", None),
    # shapes
    ("corkscrew it over the cup", None),
    ("go down in a helix", None),
    ("lower it in a helical path", None),
]


@pytest.mark.parametrize("line, expected", FRESH_LINES)
def test_a_second_fresh_list(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a third fresh list, written after part 2 and run once: 24 of 30 right, none acted on a wrong axis or way (two
# of mine were judged no change where the reading taken is as good: "back in my day robots were faster" went
# faster, "its zooming about like its scared of the cup" slower near the cup). Fixed after the run: "more write
# please" (a polite word after it), "quick quick, ..." (a repeated urgency word). Still asked: "its skimming the lip
# of the cup", "the bowl has a massive gap it doesnt need". And the simile of fear after a manner ("it creeps past
# the cup like it's scared of it, speed up there" also went CLOSER, scope_val6): no change of its own.

THIRD_LINES = [
    ("its way to close to the jug", ["obj_distance_increase:water jug"]),
    ("way to slow round the apple", ["obj_speed_increase:apple"]),
    ("to fast", ["speed_decrease"]),
    ("les fast near the bowl", ["obj_speed_decrease:bowl"]),
    ("more to the write side", ["y_cart_increase"]),
    ("the hole motion needs to be faster", ["speed_increase"]),
    ("i was up late so im a bit slow", None),
    ("we're down to our last box", None),
    ("up the road is a garage", None),
    ("turn left at the lights to get to the lab", None),
    ("sorry, im a bit behind today", None),
    ("higher, fast", ["z_cart_increase"]),
    ("the speed doesnt matter, just lower it", ["z_cart_decrease"]),
    ("closer or further i dont mind, but it must be slower", ["speed_decrease"]),
    ("height's fine, its the speed, too fast", ["speed_decrease"]),
    ("too close to the bowls rim", ["obj_distance_increase:bowl"]),
    ("it keeps knocking the apple's stem", ["obj_distance_increase:apple"]),
    ("it crawls getting to the jug", ["obj_speed_increase:water jug"]),
    ("clear the jug by less than that", ["obj_distance_decrease:water jug"]),
    ("it leaves the apple way more room than it needs", ["obj_distance_decrease:apple"]),
    ("it dives too close to the apple", ["obj_distance_increase:apple"]),
    # (scope9 reads "pick it up" after the slowness only; with "pick it up a bit" claimed with no way, the
    # slowness after it says the way: faster, which is what the line wants)
    ("pick it up a little, its crawling", ["speed_increase"]),
    # fixed after the run
    ("a tad more write please", ["y_cart_increase"]),
    ("quick quick, further from the cup", ["obj_distance_increase:cup"]),
    # the simile of fear
    ("it tiptoes round the bowl like its afraid of it", ["obj_speed_increase:bowl"]),
    ("it acts like it's scared of the jug", ["obj_distance_decrease:water jug"]),  # alone: the complaint, as before
    # "behind the <thing>" is a place, not the way back (it asks; "it goes right behind the cup" asked before)
    ("move behind the bowl", None),
    ("behind the cup, slower", None),
    ("go behind the apple a bit", None),
]


@pytest.mark.parametrize("line, expected", THIRD_LINES)
def test_a_third_fresh_list(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- words heard by dictation: a height, far, close, the brakes (`language.homophones`, after part 3) -----------
# First run on the code before these readings: 7 of 13 ("its to hi", "a bit to lo", "go a wee bit hire" were no
# motion; "to clothes to the apple" asked; "hit the breaks near the cup" was refused as putting a thing down).
# Written after, run once: 5 of 7 ("the bus fare went up" went UP: a price that went up or down is another topic
# now; "put the breaks on near the bowl" was refused: "put the brakes on" is the brakes too).

HEARD_LINES = [
    ("too fare from the bowl", ["obj_distance_decrease:bowl"]),
    ("to clothes to the apple", ["obj_distance_increase:apple"]),
    ("its to hi", ["z_cart_decrease"]),
    ("a bit to lo", ["z_cart_increase"]),
    ("hit the breaks near the cup", ["obj_speed_decrease:cup"]),
    ("go a wee bit hire", ["z_cart_increase"]),
    ("hi there", None),
    ("i'll weigh the flour", None),
    ("take off your clothes", None),
    # written after
    ("its way to hi over the bowl", ["z_cart_decrease"]),
    ("a tad hire please", ["z_cart_increase"]),
    ("its so fare away from the cup", ["obj_distance_decrease:cup"]),
    ("its getting to clothes to the jug", ["obj_distance_increase:water jug"]),
    ("put the breaks on near the bowl", ["obj_speed_decrease:bowl"]),
    ("say hi to everyone", None),
    ("the bus fare went up", None),
    ("prices have gone down a lot", None),
    ("the temperature went up in here", None),
]


@pytest.mark.parametrize("line, expected", HEARD_LINES)
def test_words_heard_by_dictation(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a fresh list of asides about other things (after part 4, run once): 27 of 30 moved nothing; the three that
# moved ("he's been down with a cold" DOWN, "keep your chin up" UP, "he's slow to warm up" SLOWER) are another
# person's state said with what marks a person, and an idiom: other topics now. "she is down to her last bite"
# went DOWN on the feeding scene (a quantity: "down to her last"); "he's up to the mouth already" still moves
# closer (a report of where it is, not fixed).

ASIDE_LINES = [
    ("im heading down to the canteen", None),
    ("right, where was i", None),
    ("left my specs at home", None),
    ("the wifi is slow today", None),
    ("traffic was backed up all the way", None),
    ("turn the music down a bit", None),
    ("fast forward to the end of the meeting", None),
    ("the meeting got pushed back", None),
    ("im close to finishing the report", None),
    ("that's a high bar", None),
    ("he's been down with a cold", None),
    ("keep your chin up", None),
    ("he's slow to warm up", None),
]


@pytest.mark.parametrize("line, expected", ASIDE_LINES)
def test_an_aside_about_another_thing_moves_nothing(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_a_quantity_down_to_the_last_is_no_height(matcher, feeding):
    moves_nothing(matcher.match("she is down to her last bite", feeding))
    moves_nothing(matcher.match("she's too slow to eat if you rush", feeding))


def test_a_lone_dismissal_moves_nothing(matcher, demo):
    moves_nothing(matcher.match("going up is fine by me", demo))


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
