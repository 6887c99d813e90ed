"""Issue 14 and 15, seventeenth round: mends found on round 17's validation set and the tuning files, tested on fresh
wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val17.md`) or a tuning file, written here in
words that are in no data file (`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the
line it mends and the nearby line it must leave as it was. Every mended line here was checked against main before the
mend (it read otherwise there); the lines marked "as before" read the same on main and guard the rule's edge.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # a slip mended by a bare "no" or "actually" between commas: the last said wins
    ("go higher, er, actually lower", ["z_cart_decrease"]),               # main asked "opposites"
    ("faster, no, slower please", ["speed_decrease"]),
    ("up, no dwon, I mean down", ["z_cart_decrease"]),                     # two repairs, the first mended first
    ("right, no, left, and further from the apple", ["y_cart_decrease", "obj_distance_increase:apple"]),
    ("left, no, more left", ["y_cart_decrease"]),                          # as before: no way mended
    ("pause, then faster", None),                                          # as before: a pause is refused
    # the thing put first: "it's the apple that it hugs" is "it hugs the apple"
    ("the cup's fine, it's the apple that it hugs", ["obj_distance_increase:apple"]),
    ("it's the bowl it bumps", ["obj_distance_increase:bowl"]),
    # down to a walker's pace is the speed's "down"
    ("take it down to a snail's pace", ["speed_decrease"]),                # main asked
    ("bring it down to the table", ["z_cart_decrease"]),                   # as before: a height
    # waiting as the simile of slowness is no pause
    ("it's like waiting for a kettle to boil, quicker please", ["speed_increase"]),   # main refused a wait
    # where the speaker is on the phone names no thing of the scene
    ("sorry on hold with the insurer, but can you make it slower", ["speed_decrease"]),   # main: an absent insurer
    # behind schedule, however one fell behind it, is no way back
    ("we've slipped back behind schedule, faster", ["speed_increase"]),    # main asked: "back" read as a depth
    # where the speaker works is no way down
    ("up the mast is my job, keep further from the cup", ["obj_distance_increase:cup"]),
    # "fast becoming" is "quickly becoming"
    ("you're fast becoming a pain, lower please", ["z_cart_decrease"]),   # main also went SLOWER
    ("it's fast becoming my favourite", None),                             # main went SLOWER
    # another thing's day, with a time before its head noun
    ("the day shift went slow today", None),                               # main went SLOWER
    # a word of another language before the place of the English change beside it
    ("tuku-tuku near the bowl, too fast there", ["obj_speed_decrease:bowl"]),   # main also went CLOSER
    ("tuku-tuku near the bowl", None),                                     # alone, the unknown word is the request
    ("pelan-pelan near the bowl", ["obj_speed_decrease:bowl"]),           # a word `speed_words` knows
    # the speed said in another language (`speed_words`)
    ("despacio, and a bit to the left", ["speed_decrease", "y_cart_decrease"]),   # main moved left only
    ("langsam near the cup please", ["obj_speed_decrease:cup"]),           # main asked
    ("dahan-dahan please, and lower", ["speed_decrease", "z_cart_decrease"]),
    ("a little more schnell", ["speed_increase"]),
    ("lower and then jaldi karo", ["z_cart_decrease", "speed_increase"]),
    ("the pole near the cup is in the way", None),                         # as before: one "pole" is English
    ("thoda high and thoda fast", ["z_cart_increase", "speed_increase"]),  # "a bit" before a bare adjective: the change
    # an unknown word joined by "and" is half the request: ask, naming it
    ("go a bit xoxa and slower", None),                                    # main went SLOWER, the rest dropped
    ("closer to the cup then kuvu", None),
    ("faster, seri?", ["speed_increase"]),                                 # as before: a tag after a comma
    ("mora mora past the apple please", ["obj_speed_decrease:apple"]),
    ("tezroq, it plods", ["speed_increase"]),
    # the arm named without its article is the arm
    ("robot's too slow", ["speed_increase"]),                              # main went SLOWER
    ("arm's slow today", ["speed_increase"]),
    # a thing named without its article, said of in passing
    ("bus's running slow this evening", None),                             # main went SLOWER
    ("everything's too slow", ["speed_increase"]),                         # as before
    # "no running" is slower; "no rush" puts no speed on the arm
    ("no running, and a bit more to the right", ["speed_decrease", "y_cart_increase"]),   # main moved right only
    ("no running into the bowl", ["obj_distance_increase:bowl"]),
    ("no rush, but a bit more to the right", ["y_cart_increase"]),         # as before
    # "back of" ending a clause is "back off"; before a thing it is a place
    ("way too near the bowl, back of", ["obj_distance_increase:bowl"]),   # main also went BACK
    ("the back of the cup is too close", ["obj_distance_increase:cup"]),  # as before
    # what is left over is no way left
    ("the crumbs are left over, just go nearer the apple", ["obj_distance_decrease:apple"]),
    # "doing it right" is doing it correctly
    ("not sure i'm doing this right, but slower please", ["speed_decrease"]),
    ("get it right this time, more to the right", ["y_cart_increase"]),
    # regional words and address
    ("it's miles too close to the wooder jug", ["obj_distance_increase:water jug"]),
    ("further from the cup me duck", ["obj_distance_increase:cup"]),       # main also went DOWN
    ("go left and duck", ["y_cart_decrease", "z_cart_decrease"]),         # as before: "and duck" is an order
]


# --- from set 17's failures, read after its measurement (fresh wordings; each read otherwise on main) -------------

AFTER_SET_17 = [
    ("could you sort of slow it down a touch", ["speed_decrease"]),       # main went FASTER: a hedge before an order
    ("it's kind of slow", ["speed_increase"]),                             # as before: a hedged complaint
    # an aside in brackets (`brackets`)
    ("further from the apple (the apple, not the cup)", ["obj_distance_increase:apple"]),   # main asked
    ("a bit lower (and tilt the gripper, if you can)", None),              # as before: a part of its own, refused
    ("so fast. wow. (not)", ["speed_increase"]),                           # as before: the "(not)" is kept
    # "right" before nearness is "very"
    ("mind the bowl, it's right close", ["obj_distance_increase:bowl"]),  # main asked
    # a number in a name, a phone's charge
    ("like a tractor on the A30, faster", ["speed_increase"]),            # main asked "A30 what?"
    ("5% battery, nearer the cup", ["obj_distance_decrease:cup"]),
    ("never mind the cup, further from the apple", ["obj_distance_increase:apple"]),
    ("fend off from the bowl", ["obj_distance_increase:bowl"]),
    ("a little lower, if it please you", ["z_cart_decrease"]),             # main refused a condition
    ("it's not too low, mate, it's too high", ["z_cart_decrease"]),       # main asked "opposites"
    ("sannu sannu near the apple", ["obj_speed_decrease:apple"]),
    ("da sauri please", ["speed_increase"]),                               # before the chat reader's "da" = "the"
    ("mek it go slowah", ["speed_decrease"]),
    ("giddy up, it's crawling", ["speed_increase"]),                       # a rider's word (safety11 named its "up")
]


def test_a_word_of_a_name_is_no_verb_of_change(matcher):
    """"tuning" in "the tuning peg" is the thing's name, not "tune it near ..." (its "nearer" was dropped)."""
    from extract_chat.evaluation.devset import _inline_scene

    scene = _inline_scene({"objects": [{"name": "tuning fork", "position": [0.4, -0.05, 0.07]},
                                       {"name": "metronome", "position": [0.2, 0.2, 0.05]}]}, "test")
    check_line(matcher, scene, "nearer the tuning fork, slower past the metronome",
               ["obj_distance_decrease:tuning fork", "obj_speed_decrease:metronome"])   # main asked
    check_line(matcher, scene, "tune it near the metronome", None)


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_17)
def test_round_17_mends_after_set_17(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_17_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_a_limit_after_no_is_no_repair(matcher, demo):
    """"no faster than a walk" says a limit, not "faster" in place of "slow down"."""
    result = matcher.match("slow down a bit, no faster than a walk", demo)
    assert not any("mends the line" in n for n in result.notes), result.notes


def test_a_mended_right_is_a_way_not_an_ok(matcher, demo):
    result = matcher.match("left, no, right, and closer to the apple", demo)
    assert [f.feature.id for f in result.features] == ["y_cart_increase", "obj_distance_decrease:apple"], result.notes
    assert any("mends the line" in n for n in result.notes), result.notes


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line in [*(d[0] for d in DEMO + AFTER_SET_17), *(a[0] for a in AMOUNTS)] if line.lower() in said]


AMOUNTS = [
    ("2.5 cm to the right, no, to the left", "y_cart_decrease", 0.025, None),   # main asked "opposites"
    ("20 percent slower, ay up", "speed_decrease", None, 0.8),                  # main also went UP
    ("move it 4 cm left, ey up me duck", "y_cart_decrease", 0.04, None),
    # the speed said again without a place, beside the one said with its place and its factor: one change, there
    ("half the speed past the cup, slow down", "obj_speed_decrease:cup", None, 0.5),   # main slowed everywhere too
]


@pytest.mark.parametrize(("line", "feature", "amount", "factor"), AMOUNTS)
def test_round_17_amounts_are_kept(matcher, demo, line, feature, amount, factor):
    result = matcher.match(line, demo)
    assert [f.feature.id for f in result.features] == [feature], result.notes
    (fm,) = result.features
    assert fm.amount == pytest.approx(amount) if amount is not None else fm.factor == pytest.approx(factor), fm


def test_a_word_of_another_language_is_named_with_its_language(matcher, demo):
    result = matcher.match("langsam near the cup please", demo)
    assert any("'langsam' (German: slowly)" in n for n in result.notes), result.notes


def test_an_unknown_part_is_named_in_the_question(matcher, demo):
    result = matcher.match("go a bit xoxa and slower", demo)
    assert not result.features and "'xoxa'" in result.question, result.question


@pytest.mark.parametrize(("line", "expected"), [
    ("hold it at this pace, no quicker", None),                            # main went SLOWER: a limit, refused
    ("the height is fine, no lower", None),
    ("keep away from the bowl, no nearer", ["obj_distance_increase:bowl"]),   # as before: a change, then its limit
])
def test_a_limit_on_the_motion_as_it_is_is_refused(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_no_change_is_offered_for_a_limit(matcher, demo):
    """"no faster than this" is refused; the learned reader read it FASTER, the way the limit forbids, and offered it."""
    result = matcher.match("never quicker than this please", demo)
    assert result.reason == "unsupported" and not result.features and not result.offer, result.notes
