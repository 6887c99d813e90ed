"""Issue 14, tenth round (asks10): clear in-scope lines the policy ASKED about (low_confidence,
unclear_part, opposites), by class.

Each class is tested with wordings written for this round that are in no data file, plus lines of
the same shape that must still ask: a line whose way is not clear asks, never guesses. Real model,
real matcher. Run against main 5d94cab (this module copied beside main's code), 47 of its 72 cases
fail; the positive wordings that passed there too are marked "passed on main too" (the rest of
each list was written after the first fixes, as a check that the mechanism reaches new wordings).

The classes and their mechanisms:
- a complaint and a fix that agree are one request (`matcher._ORDERED_NEARER`, `_SCANT_PASS`,
  `near_talk._fast_approaching`);
- trade and gamer words carry their way (`jargon._read_trade_ways`: nerf/buff, speed taken off,
  full throttle ruled out, "speed pls", a speed judged conservative or aggressive, room
  tightened/opened/marginal; `polarity`: room over the table is height);
- pictures and feelings of closeness (`near_talk`: a fright, a picture of contact, "practically in
  it"; `polarity`: shyness with a thing, "get in there"; a simile closing a line of slowness);
- a stretch of the path (`polarity`: "go steady"; `local_speed`: a manner verb with its way to a
  thing; a care word anywhere in its clause makes "near" a place);
- a person's posture beside a height complaint (`matcher._postures`; their head's own moves are no
  way and no orientation);
- a polite wish ("it'd be nice if ...");
- sarcasm only with a clear marker (`sarcasm_marks`, `polarity._SARCASM_CUE`).
"""

from __future__ import annotations

import pytest

from tests.conftest import acts, check_line, module_strings, tuning_utterances

# --- a complaint and its fix that agree are one request -------------------------------------------
# "too far from the egg crate, get nearer to it", "way too near the jug there, move off from it", "it barely
# clears the cup, more height", "its fast approaching the cup, keep further off" all asked


@pytest.mark.parametrize("line, expected", [
    ("it stays so far from the bowl, get closer to it", ["obj_distance_decrease:bowl"]),  # passed on main too
    ("it hangs way back from the cup, go nearer to it", ["obj_distance_decrease:cup"]),
    ("it hardly clears the bowl, go higher", ["z_cart_increase"]),
    ("it only just misses the apple, more room please", ["obj_distance_increase:apple"]),  # passed on main too
    ("much too close to the apple, back off from it", ["obj_distance_increase:apple"]),  # passed on main too
    ("the cup is miles off, you could get right up to it", ["obj_distance_decrease:cup"]),
    ("its fast approaching the water jug, back off a bit", ["obj_distance_increase:water jug"]),
    # the fix against the complaint, or a fix that gives no room, still asks
    ("too close to the cup, get nearer to it", None),
    ("too far from the bowl, move away from it", None),
    ("it barely clears the water jug, go lower", None),
])
def test_a_complaint_and_its_fix_are_one_request(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_a_manner_verb_and_its_way_to_a_thing_are_no_nearness(matcher, demo):
    """'its rushing towards the apple, stay further off' went SLOWER and CLOSER (cut at 'towards'): the manner
    with its way is the speed of that stretch; beside a distance fix the line now asks, never moves closer."""
    result = matcher.match("its rushing towards the apple, stay further off", demo)
    assert "obj_distance_decrease:apple" not in [f.feature.id for f in result.features], result.explain()
    acts(matcher.match("it's hurtling past the bowl", demo), ["obj_speed_decrease:bowl"])


# --- trade and gamer words carry their way ---------------------------------------------------------
# "tighten the standoff to the cup", "feedrate is way too conservative, bump it", "nerf the speed a bit its
# op", "buff its speed", "take some speed off", "no need to go full throttle", "speed pls" all asked; "the end
# effector clearance over the table is excessive, reduce z" asked (opposites: "over the table" read as UP)


@pytest.mark.parametrize("line, expected", [
    ("nerf the pace", ["speed_decrease"]),
    ("the speed is op, nerf it", ["speed_decrease"]),
    ("buff the pace a little", ["speed_increase"]),
    ("knock some speed off", ["speed_decrease"]),
    ("shave some speed off it", ["speed_decrease"]),
    ("put some pace on it", ["speed_increase"]),  # passed on main too
    ("no need for full throttle", ["speed_decrease"]),
    ("dont go flat out", ["speed_decrease"]),  # passed on main too
    ("speed please", ["speed_increase"]),
    ("some speed pls", ["speed_increase"]),
    ("the feed rate is too conservative", ["speed_increase"]),
    ("the pace is too aggressive", ["speed_decrease"]),  # passed on main too
    ("the speed is too timid, bump it", ["speed_increase"]),  # passed on main too
    ("tighten the gap to the bowl", ["obj_distance_decrease:bowl"]),
    ("loosen the gap to the apple", ["obj_distance_increase:apple"]),
    ("open up the clearance to the cup", ["obj_distance_increase:cup"]),  # went UP before
    ("the clearance round the bowl is marginal", ["obj_distance_increase:bowl"]),
    ("the margin to the water jug is razor thin, widen it", ["obj_distance_increase:water jug"]),
    ("clearance above the table is excessive, drop z", ["z_cart_decrease"]),
    ("too much room above the table", ["z_cart_decrease"]),  # went UP before: a wrong way
    # no way said: still asks
    ("nerf it", None),
    ("buff the table", None),
])
def test_trade_and_gamer_words_carry_their_way(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- pictures and feelings --------------------------------------------------------------------------
# "it goes so near the bowl i flinch", "its skimming the jug", "it keeps shaving past the jug, i dont like it",
# "mind the stock pot, you're nearly in the soup", "don't be shy with the bowl, get in there", "the things
# lumbering along like a tractor in mud" all asked


@pytest.mark.parametrize("line, expected", [
    ("it passes so close to the cup i wince", ["obj_distance_increase:cup"]),  # passed on main too
    ("it gets that close to the apple i hold my breath", ["obj_distance_increase:apple"]),  # refused as a grasp
    ("its skimming past the bowl", ["obj_distance_increase:bowl"]),
    ("it keeps shaving the apple, not nice", ["obj_distance_increase:apple"]),
    ("mind the bowl, youre practically in it", ["obj_distance_increase:bowl"]),
    ("dont be so shy around the apple", ["obj_distance_decrease:apple"]),  # passed on main too
    ("too cautious by the cup, get right in there", ["obj_distance_decrease:cup"]),
    # (the lead, merge review: shyness said alone asks, as timidity does here and as test_cover5 and
    # test_scope_classes4 ask "it acts shy around the jug": it may be slowness there; told off as an order it is closer)
    ("its a bit bashful with the water jug", None),
    ("its plodding along like a tired donkey", ["speed_increase"]),  # passed on main too
    ("the thing's trudging about like it's wading through custard", ["speed_increase"]),  # passed on main too
    ("it's racing along like a kid on a sugar rush", ["speed_decrease"]),
    # a picture said as an order is no complaint; timidity alone may be slowness there: both ask
    ("skim the bowl", None),
    ("it seems a bit timid round the apple", None),
])
def test_pictures_and_feelings_say_their_way(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a stretch of the path --------------------------------------------------------------------------
# "go steady when its close to the cup", "careful near the express kettle, take it easy there" asked


@pytest.mark.parametrize("line, expected", [
    ("go steady as it gets near the bowl", ["obj_speed_decrease:bowl"]),
    ("take it steady when youre close to the cup", ["obj_speed_decrease:cup"]),
    ("watch it by the apple, take it easy round there", ["obj_speed_decrease:apple"]),  # passed on main too
    ("it creeps up to the water jug, quicker there", ["obj_speed_increase:water jug"]),
    ("go nice and steady", ["speed_decrease"]),
])
def test_a_speed_said_of_a_stretch_is_local(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a person's posture beside a height complaint (feeding) -----------------------------------------
# "carer here, the arm is too high for him, hes looking up at it", "its too low for her, she has to duck her
# head" asked


@pytest.mark.parametrize("line, expected", [
    ("she has to tip her head back to reach it, its too high", ["z_cart_decrease"]),  # refused (orientation)
    ("its too high for her, shes craning up at it", ["z_cart_decrease"]),
    ("too low for him, he has to bend down to it", ["z_cart_increase"]),
    ("the spoon is too low for her, she has to stoop", ["z_cart_increase"]),  # passed on main too
    ("hes looking up at it the whole time, its too high for him", ["z_cart_decrease"]),
    # the posture against the height asked, or alone: asks ("she has to duck her head" went DOWN on main)
    ("its too high for her, she has to duck her head", None),
    ("she has to duck her head", None),
    ("hes peering up at the spoon", None),
])
def test_a_posture_beside_a_height_complaint(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


# --- a polite wish ----------------------------------------------------------------------------------
# "itd be nice if it kept a respectful distance from the cup" asked (its "nice" read as praise)


@pytest.mark.parametrize("line, expected", [
    ("it would be lovely if it gave the bowl a bit more space", ["obj_distance_increase:bowl"]),  # passed on main too
    ("would be great if it kept a polite distance from the apple", ["obj_distance_increase:apple"]),
    ("it'd be good if it went a touch slower", ["speed_decrease"]),  # passed on main too
    ("thatd be brilliant if it kept a sensible distance from the water jug", ["obj_distance_increase:water jug"]),
    ("it's nice as it is", None),
])
def test_a_polite_wish_is_a_request(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- sarcasm, only with a clear marker ---------------------------------------------------------------
# "sure, go even higher, why not touch the ceiling while youre at it", "great, now it's a race car. lovely",
# "oh great, super speedy", "sure, keep a mile from the apple, it might bite" asked


@pytest.mark.parametrize("line, expected", [
    ("sure, go lower, why not scrape the table while youre at it", ["z_cart_increase"]),
    ("great, now its a rocket. fantastic", ["speed_decrease"]),
    ("oh wonderful, super slow", ["speed_increase"]),
    ("yeah sure, stay a mile off the bowl, it might bite", ["obj_distance_decrease:bowl"]),
    ("so fast. (not)", ["speed_increase"]),
    # no clear marker: asks, or is read as said
    ("great, faster", None),
    ("go left, and lower while youre at it", ["y_cart_decrease", "z_cart_decrease"]),
])
def test_sarcasm_with_a_clear_marker(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


# --- a reason or a state said beside the order agrees with it --------------------------------------------
# "lower please, high up is scary", "bees hate fast movement, take it slower everywhere", "closer to the top feeder
# please it doesnt reach", "it's left a lot of space by the cup, go nearer" asked (opposites); "the robot it go too
# fast, i am afraid for the cup" and "sir it is going very near to jug, please keep distance" asked


@pytest.mark.parametrize("line, expected", [
    ("drop it lower, that high is scary for her", ["z_cart_decrease"]),
    ("the cat hates quick movements, go slower", ["speed_decrease"]),
    ("get nearer to the apple, it never quite reaches", ["obj_distance_decrease:apple"]),
    ("it cant reach the bowl, bring it closer", ["obj_distance_decrease:bowl"]),
    ("slow down, im worried about the water jug", ["speed_decrease"]),
    ("it gives the water jug loads of space, go nearer", ["obj_distance_decrease:water jug"]),  # passed on main too
    ("it goes really near the bowl, keep distance", ["obj_distance_increase:bowl"]),
    # the state alone, or against the order: asks ("high up is scary, go higher" went UP on main)
    ("it gives the bowl a wide berth", None),
    ("high up is scary, go higher", None),
    ("it doesnt reach the cup, move away from it", None),
])
def test_a_reason_beside_the_order_agrees_with_it(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_what_the_arm_does_in_a_thing_is_no_height(matcher, feeding):
    """'it dips into the bowl so hesitantly, speed up at the bowl' asked ('dips' named a height); the scooping
    line passed on main too, and the height said with the dip still counts."""
    acts(matcher.match("it scoops into the bowl so slowly, faster at the bowl", feeding), ["obj_speed_increase:bowl"])
    acts(matcher.match("it dips much too low into the bowl", feeding), ["z_cart_increase"])


# --- a second fresh list, written after the mechanisms and run once on them: 18 of 20 right at its first run
# ("sure, hug the cup, why not while youre at it" asked: the closing was dropped after the reader of mocking
# closings ran, now before it; "miles from the apple, move in nearer to it" asked, since "miles from" alone may
# be the wish; since round 14 it moves nearer: the learned reader reads it so at 0.99, and the blind sets'
# writers, who never saw this list, labelled the same shape so: "his mouth's miles off the spoon, get it closer")

FRESH_AFTER = [
    ('its way too close to the bowl, get away from it', ['obj_distance_increase:bowl']),
    ('miles from the apple, move in nearer to it', ['obj_distance_decrease:apple']),
    ('it only just clears the cup, go up a bit', ['z_cart_increase']),
    ('nerf its pace a little', ['speed_decrease']),
    ('speed is kinda lazy, buff it', ['speed_increase']),
    ('take a bit of speed off it please', ['speed_decrease']),
    ('tighten up the clearance round the water jug', ['obj_distance_decrease:water jug']),
    ('the gap to the cup is borderline', ['obj_distance_increase:cup']),
    ('it keeps kissing the bowl', ['obj_distance_increase:bowl']),
    ('it goes that near the cup i cringe', ['obj_distance_increase:cup']),
    ('dont be coy with the apple', ['obj_distance_decrease:apple']),
    ('it crawls along like a wounded snail', ['speed_increase']),
    ('take it steady by the water jug', ['obj_speed_decrease:water jug']),
    ('it zooms up to the cup, ease off', ['obj_speed_decrease:cup']),
    ('it would be nice if it slowed down near the bowl', ['obj_speed_decrease:bowl']),
    ('oh lovely, even closer to the jug', ['obj_distance_increase:water jug']),
    ("brilliant, now it's a snail. great", ['speed_increase']),
    ('sure, hug the cup, why not while youre at it', ['obj_distance_increase:cup']),
    ('oh fantastic, so slow', ['speed_increase']),
    ('brilliant, higher', None),  # (replaces 'great, slower' of the first run: that line is tuning data)
]


@pytest.mark.parametrize("line, expected", FRESH_AFTER)
def test_a_second_fresh_list(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
