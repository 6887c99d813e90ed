"""Issue 14 and 15, twentieth round: mends found on round 20's validation set, its sweeps and the tuning files,
tested on fresh wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val20.md`) or a sweep
(`notes/round20/sweeps/`), written here in words that are in no data file (`test_fresh_lines_are_in_no_data_file`),
both ways where a rule could overreach: the line it mends and the nearby line it must leave as it was. Every mended
line here was checked against main before the mend (it read otherwise there); the lines marked "as before" read the
same on main and guard the rule's edge.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # a first clause that rules out what the rest corrects (`language.contrast`)
    ("i don't mean closer to the cup, i mean closer to the jug", ["obj_distance_decrease:water jug"]),  # main also FURTHER from the cup
    ("it doesn't have to be slow, it has to be further from the apple", ["obj_distance_increase:apple"]),  # main also FASTER
    ("it doesn't need to go down, it's already too low, go up", ["z_cart_increase"]),   # main asked
    ("no need to grab anything, just go lower", ["z_cart_decrease"]),          # main refused a grasp
    ("should it go up? no. down, a little", ["z_cart_decrease"]),              # main asked
    ("not as fast as that please", ["speed_decrease"]),                        # main asked
    ("it's not as fast as before", None),                                      # as before: a complaint of now, unsure
    # a state denied and another of another axis said (`denied_state`)
    ("it's not too high, it's too slow", ["speed_increase"]),                  # as before (the rules had it)
    ("it's not too close to the bowl, it's too low", ["z_cart_increase"]),     # main asked
    # a state and a speed said as how it is
    ("it's jerky and rushed near the cup, slow it down there", ["obj_speed_decrease:cup"]),   # main refused
    # courtesy, storms, roads and tram timetables are no conditions, twists, turns or things
    ("a bit further left, if you might", ["y_cart_decrease"]),                 # main refused a condition
    ("slower than a bus on the turnpike, hurry up", ["speed_increase"]),       # main refused a speed profile
    ("quicker than a twister, calm it down", ["speed_decrease"]),              # main refused an orientation
    ("we're way behind the timetable, quicker", ["speed_increase"]),           # main refused an absent timetable
    # a picture of contact
    ("it's right on top of the apple", ["obj_distance_increase:apple"]),       # main asked
    ("ignore the fare box, go lower", ["z_cart_decrease"]),                   # as before
    ("it's nearly dunking into the bowl, give it room", ["obj_distance_increase:bowl"]),   # as before
    # openers and closers that carry no change
    ("right, lovely, now faster past the cup", ["obj_speed_increase:cup"]),    # main asked whether to go right
    ("high five! a touch higher now", ["z_cart_increase"]),                    # main asked for a unit of "five"
    ("and they're off! too slow though, faster", ["speed_increase"]),         # as before
    ("too fast and too high, so make it go slower and lower, just so", ["speed_decrease", "z_cart_decrease"]),  # main asked
    ("never mind the bowl, it's the apple it gets too close to", ["obj_distance_increase:apple"]),   # as before
    # a simile of a thing closing the line
    ("slower near the jug like a painter's brush", ["obj_speed_decrease:water jug"]),   # main asked
    # a slip decided by the key beside the letter ("d" is beside "e", not "i": "left", not "lift")
    ("shift it ldft a touch", ["y_cart_decrease"]),                             # main asked
    ("quit being so near the bowl, cheers", ["obj_distance_increase:bowl"]),  # main: an approval, asked
    # an order to pass touching: the reader offers nothing (it had applied the complaint's way)
    ("skim the apple, please", None),                                          # main went FURTHER from the apple
    ("it's skimming the apple", ["obj_distance_increase:apple"]),              # as before
]

FEEDING = [
    ("stop the spoon just short of her mouth", None),                          # main asked; now refused as a stop
    ("faster near the bowl, and stop the spoon right at his mouth", None),     # main asked
    ("slower near his mouth, and after that give him a drink", None),         # main did the slower part alone
    ("slower near his mouth, and after that wipe the table", None),           # as before (refused: a task)
    ("he's sitting right back in his seat, bring the spoon closer to his mouth", ["obj_distance_decrease:mouth"]),  # main also RIGHT, BACK
    ("pamelekh near her mouth please", ["obj_speed_decrease:mouth"]),          # main asked
]


@pytest.mark.parametrize(("line", "expected"), FEEDING)
def test_round_20_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_20_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*DEMO, *FEEDING] if line.lower() in said]


def test_the_contrast_is_said_in_the_notes(matcher, demo):
    r = matcher.match("i don't mean higher, i mean lower", demo)
    assert [f.feature.id for f in r.features] == ["z_cart_decrease"]
    assert any("rules out what the rest corrects" in n for n in r.notes)


def test_a_denial_alone_is_left_to_the_other_readers(matcher, demo):
    r = matcher.match("i don't mean higher", demo)
    assert not any("rules out what the rest corrects" in n for n in r.notes)
    assert [f.feature.id for f in r.features] != ["z_cart_increase"]


def test_a_stop_of_the_spoon_names_what_cannot_be_done(matcher, feeding):
    r = matcher.match("stop the spoon just short of her mouth", feeding)
    assert r.needs_clarification and any(u.startswith("pause") for u in r.unsupported)


def test_a_slip_of_two_ways_asks_which_of_the_two(new_session):
    """Round 19's note: "lsower" alone listed everything the assistant can do; now it names "slower" and "lower", an
    answer applies the one chosen, and the slip is not offered to be learned (the next "lsower" may be the other)."""
    session = new_session("demo.json")
    reply = session.handle("lsower")
    assert reply.kind == "question"
    assert "'slower'" in reply.text and "'lower'" in reply.text, reply.text
    answered = session.handle("2")
    assert answered.kind == "applied" and "slower" in answered.text.lower(), answered.text
    assert "remember" not in answered.text.lower()


def test_a_slip_of_one_way_is_still_read(matcher, demo):
    assert [f.feature.id for f in matcher.match("slwoer please", demo).features] == ["speed_decrease"]   # as before


def test_an_offer_keeps_a_quoted_line_whole():
    """The offer's lead is the rules' first sentence; a quoted line's own full stop is no sentence's end (round 19's
    "wow, a rocket. calm down please" was offered as "'wow, a rocket. My best reading is ...")."""
    from extract_chat.language.second_reading import offered_question

    asked = "'wow, a rocket. calm down please' says both ways, so I haven't changed anything. Say which way you mean."
    offered = offered_question(asked, "move slower")
    assert offered.startswith("'wow, a rocket. calm down please' says both ways"), offered
    assert offered.endswith("My best reading is to move slower: do that?")


@pytest.mark.parametrize(("line", "expected"), [
    ("great, a speed record. could we not?", ["speed_decrease"]),             # main: no request
    ("blimey, a bullet. slower please", ["speed_decrease"]),                 # as before
    ("it rocketed past the bowl", ["obj_speed_decrease:bowl"]),               # as before
])
def test_a_fast_thing_exclaimed_is_a_complaint(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# After set 20's measurement (set 20 then tuning data): mends of its misses, in fresh words
AFTER_SET_20_DEMO = [
    ("tapadh leibh, a touch higher", ["z_cart_increase"]),                    # as before ("leibh" is no slip)
    ("tapadh leat, higher please", ["z_cart_increase"]),                      # main also went LEFT
    ("how close is the apple to the robot, um?", None),                       # main went CLOSER and BACK
    ("coffee, back in twenty", None),                                         # as before (asked; now a remark)
    ("#slower #pickupthecup", None),                                          # main did the slower part alone
    ("nearer the bowl and turn it", None),                                    # main did the nearer part alone
    ("it's too slow, not too low", ["speed_increase"]),                       # main also went UP
    ("it's too close to the apple, not too far", ["obj_distance_increase:apple"]),   # main asked
    ("pianu pianu near the cup, it rushes there", ["obj_speed_decrease:cup"]),        # as before
    ("fit like, it's affa fast, slower", ["speed_decrease"]),                 # as before
]
AFTER_SET_20_FEEDING = [
    ("the lassie cannae reach, closer to her mouth", ["obj_distance_decrease:mouth"]),   # main asked
    ("the old man can't quite reach, bring it nearer his mouth", ["obj_distance_decrease:mouth"]),   # main went FURTHER
]


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_20_DEMO)
def test_after_set_20_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_20_FEEDING)
def test_after_set_20_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


def test_after_set_20_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*AFTER_SET_20_DEMO, *AFTER_SET_20_FEEDING] if line.lower() in said]


def test_a_hashtag_is_read_as_its_words():
    from extract_chat.language.hashtags import read_hashtags

    assert read_hashtags("#grabthecup now") == "grab the cup now"
    assert read_hashtags("#slower") == "slower"
    assert read_hashtags("no tag here, 5# left") == "no tag here, 5# left"
    assert read_hashtags("#slowre") == "slowre"   # no "slow re" (it went FASTER); the typo reader reads "slower"
