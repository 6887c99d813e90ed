"""Issue 14 and 15, twenty-first round: mends found on round 21's validation set (`notes/val21.md`), tested on fresh
wordings.

Each mend is a reading the rules got wrong on the validation set, written here in words that are in no data file
(`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the line it mends and the nearby
line it must leave as it was. Every mended line was checked on main before the mend (9baf4c7: the comment says how
it read there); the lines marked "as before" read the same there and guard the rule's edge.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # a telegram's STOP is its full stop (`language.telegram`)
    ("TOO HIGH STOP BRING IT DOWN STOP", ["z_cart_decrease"]),                 # main refused a pause
    ("too close to jug stop back off stop", ["obj_distance_increase:water jug"]),   # main refused a pause
    ("AT LEAST 10 CM FROM CUP STOP", ["obj_distance_increase:cup"]),           # main refused a pause
    ("GO LEFT AND STOP", None),                                                # as before: a stop, refused
    ("stop, stop!", None),                                                     # as before
    # a level of something abstract is no height (`language.abstract_levels`)
    ("the odds of it clipping the apple are high, keep further from it", ["obj_distance_increase:apple"]),  # main also UP
    ("the speed is way too high", ["speed_decrease"]),                         # as before: the speed's own "high"
    ("it sits too high over the bowl", ["z_cart_decrease"]),                   # as before
    # words before a place, beside a speed change there, are where
    ("warning light near the bowl, it goes too fast there", ["obj_speed_decrease:bowl"]),   # main also CLOSER
    ("go near the bowl, slower there", ["obj_speed_decrease:bowl"]),           # as before
    # a picture of the speed, then its order (`state_then_remedy.read_speed_picture_then_order`)
    ("it's no quicker than a slug, speed it up", ["speed_increase"]),          # main refused a limit
    ("go no faster than a walking pace", None),                                # as before: a limit, refused
    ("slower than a snail, slow down", None),                                  # as before: a picture at odds, asks
    ("not bad if you're a tortoise, quicker please", ["speed_increase"]),      # main refused a condition
    ("this'll end in disaster, slow it down", ["speed_decrease"]),             # main refused an end point
    ("end 3 cm further left", None),                                           # main moved the whole path left
    # judgements and cautions beside the order are why
    ("almost right, just a touch lower", ["z_cart_decrease"]),                 # main also RIGHT
    ("go a little more to the right", ["y_cart_increase"]),                    # as before
    ("careful with the bowl, go higher", None),                                # as before: the caution names another
    ("it runs at double a sensible speed, cut it", ["speed_decrease"]),        # main asked
    ("it's too close to the bowl, reduce it", ["obj_distance_increase:bowl"]),  # as before
    # round 21's sweeps: a picture at odds with its order asks; a risk said of a thing is why
    ("honestly, slow as a snail, ease off", None),                             # main went FASTER, against the order
    ("quick as a hare, get it moving", None),                                  # main went faster, the picture unread
    ("slower than a bank queue, get it moving", ["speed_increase"]),            # as before
    ("the risk to the apple is small, but still, give it more room", ["obj_distance_increase:apple"]),  # as before
    ("the tram is quicker than this arm, hurry up", ["speed_increase"]),       # as before: another thing compared
    # round 20's note: a log's gerund of the way asked; a leisurely walk with a way; quick moves ruled out at a place
    ("15:10 too near the bowl, moving away", ["obj_distance_increase:bowl"]),  # main asked
    ("too far from the cup, moving away", None),                               # as before: at odds, asks
    ("mosey it a touch to the left, partner", ["y_cart_decrease"]),            # main also SLOWER
    ("no jerky moves near the bowl", ["obj_speed_decrease:bowl"]),             # main refused a shape
    # a letter from across the keyboard makes no direction word of a short word
    ("go leat a bit", None),                                                   # main went LEFT
    ("a bit lefy please", ["y_cart_decrease"]),                                # as before: "y" is beside "t"
    ("bit more roght", ["y_cart_increase"]),                                   # as before: a vowel for a vowel
]

FEEDING = [
    ("he's leaning back in the chair, the spoon should come lower", ["z_cart_decrease"]),   # main also BACK
    ("hinay hinay near his mouth please", ["obj_speed_decrease:mouth"]),       # main asked
    ("khublei, a bit closer to her mouth", ["obj_distance_decrease:mouth"]),   # as before
]


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_21_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), FEEDING)
def test_round_21_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*DEMO, *FEEDING] if line.lower() in said]


@pytest.mark.parametrize(("line", "read"), [
    ("TOO SLOW STOP FASTER STOP", "TOO SLOW. FASTER."),
    ("please stop", None),
    ("stop stop stop", None),
    ("GO LEFT, STOP", None),
])
def test_a_telegram_is_read_by_its_stops(line, read):
    from extract_chat.language.telegram import read_telegram

    out, note = read_telegram(line)
    assert (out if note else None) == read


def test_an_abstract_level_names_no_height():
    from extract_chat.language.abstract_levels import read_abstract_levels

    assert read_abstract_levels("a high risk of contact")[0] == "a great risk of contact"
    assert read_abstract_levels("the chance of it hitting the cup is high")[0] == "the chance of it hitting the cup is great"
    assert read_abstract_levels("the speed is too high") == ("the speed is too high", None)
    assert read_abstract_levels("it's too high near the cup") == ("it's too high near the cup", None)


def test_a_picture_at_odds_with_its_order_says_why_it_asks(matcher, demo):
    r = matcher.match("honestly, slow as a wet week, take it easy", demo)   # main went FASTER
    assert r.needs_clarification and not r.features and r.reason == "opposites"
    assert "faster or slower" in r.question, r.question


def test_the_picture_is_said_in_the_notes(matcher, demo):
    r = matcher.match("slow as a wet week, get a move on", demo)
    assert [f.feature.id for f in r.features] == ["speed_increase"]
    assert any("a picture of the speed as it is" in n for n in r.notes)


# After set 21's measurement (set 21 then tuning data): mends of its misses, in fresh words
AFTER_SET_21_DEMO = [
    ("it is requested that the path be raised a little", ["z_cart_increase"]),            # main went DOWN
    ("it is kindly requested that more clearance be kept from the bowl", ["obj_distance_increase:bowl"]),  # main CLOSER
    ("it is suggested that the speed be reduced near the cup", ["obj_speed_decrease:cup"]),  # main went FASTER there
    ("we recommend that the arm be moved closer to the apple", ["obj_distance_decrease:apple"]),  # as before
    ("it is requested that the bowl be picked up", None),                                  # main went DOWN; a grasp
    ("how about it comes a touch closer to the bowl", ["obj_distance_decrease:bowl"]),      # main went FURTHER
    ("what if it went a bit higher", ["z_cart_increase"]),                                 # as before
    ("don't hurry it up, ease off", None),                                                # main also went UP; asks
    ("please don't speed it up near the cup", ["obj_speed_decrease:cup"]),                 # main also went UP
    ("higher, but don't speed it up", ["z_cart_increase"]),                                # main also SLOWER; a limit
    ("faster... on second thoughts, slower", ["speed_decrease"]),                          # main asked
    ("left, no, right... I dunno", None),                                                  # as before: no last word
    ("slower past the bowl and empty it", None),                                           # as before: a task
    ("go right (it's tight on the left)", ["y_cart_increase"]),                            # as before: an aside
]
AFTER_SET_21_FEEDING = [
    ("planc planc near her mouth please", ["obj_speed_decrease:mouth"]),                   # main asked
]


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_21_DEMO)
def test_after_set_21_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_21_FEEDING)
def test_after_set_21_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


def test_after_set_21_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*AFTER_SET_21_DEMO, *AFTER_SET_21_FEEDING] if line.lower() in said]


def test_an_office_request_is_read_as_its_order():
    from extract_chat.language.mandative import read_mandative

    assert read_mandative("it is requested that the trajectory be lowered")[0] == "lower the trajectory"
    assert read_mandative("how about it goes nearer the cup")[0] == "go nearer the cup"
    assert read_mandative("the path was lowered yesterday") == ("the path was lowered yesterday", None)
