"""Issue 14, tenth round (scope): clear in-scope lines REFUSED as unsupported or out of scope, or misread as
an amount (set 9's refusals), each class fixed by a mechanism, without letting a real unsupported request move.

The mechanisms:
- a verb of a pause or a task said of what the arm does now ("it keeps stopping short of the cup") is no
  request (`unsupported._described_act`); nor an act pictured as the manner ("move it like you carry a tray
  of honey", "slower than pouring syrup": `unsupported._PICTURE`), nor a hedge on the speaker's words ("if
  i'm honest"), nor a hazard word before a thing's name ("hot cup, don't go near it");
- a number is an amount only in an amount slot: after a way, a verb of moving or "by", before a way or
  "more", or alone as its clause (`intensity.in_amount_slot`): "he's only three" counts no amount;
- a slip mended in the line, the last said wins (`language/repairs.py`);
- the robot's body or base, and reaching out, are the depth (`robot_frame`);
- the speaker's errand in the arm's time, a thing quicker than the arm, "the whole thing drags": slowness
  (`speed_idioms.txt`); "speed it back up" with no slowdown before it is faster, not a speed over time;
- what a scene object holds ("the fruit in the bowl"), a place described ("the proper position"), what
  happens to a thing ("and the soup spills") are no absent objects.

Every class was first seen failing on new wordings of our own (the first lines of each table, run on main
27d5440 before the mechanism); each class also holds requests of the same words that must stay refused or
asked. No line here is in any data file (`test_no_line_is_tuning_data`). Real model, real matcher, the
shipped manipulation pack."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import judged, line_scene, module_strings, moves_nothing, tuning_utterances

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def feeding():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(ROOT / "scenes" / "feeding.json")


@pytest.fixture(scope="module")
def cafe():
    return line_scene((("steam wand", (0.0, 0.1, 0.12)), ("milk pitcher", (0.15, -0.05, 0.07)),
                       ("portafilter", (-0.1, 0.0, 0.06))))


def refused(result, category: str):
    """Nothing applied, and the refusal names `category` with its reason."""
    assert result.needs_clarification and not result.features, result.explain()
    assert result.reason == "unsupported", result.explain()
    assert any(u.startswith(f"{category}:") for u in result.unsupported), result.explain()


def not_refused(result, expected):
    """`expected` features applied, or (None) asked without a refusal: never refused as unsupported."""
    if expected is None:
        moves_nothing(result)
        assert result.reason not in ("unsupported", "out_of_scope"), result.explain()
    else:
        judged(result, expected)


# --- what the arm does now, said with a verb of a pause or a task ---------------------------------------

DESCRIBED = [
    ("it keeps stopping short of the cup", ["obj_distance_decrease:cup"]),
    ("it keeps wiping past the cup, too close", ["obj_distance_increase:cup"]),
    ("it's stopping way short of the jug", ["obj_distance_decrease:water jug"]),
    ("it keeps pausing over the bowl, far too slow there", ["obj_speed_increase:bowl"]),
]
DESCRIBED_STILL_ASKED = [
    ("stop once at the cup", "pause"), ("it should stop by the bowl", "pause"), ("make it pause near the jug", "pause"),
    ("i want it to wait by the apple", "pause"), ("it stops for ages at the cup, it should not stop", "pause"),
    ("scoop out the bowl", "task"), ("wipe the table next to the cup", "task"),
    ("it doesn't pause at the bowl and it should", "pause"),
]


@pytest.mark.parametrize("line, expected", DESCRIBED)
def test_what_it_does_now_is_no_request(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["it stops at the bowl and then goes left", "it halts next to the jug and waits"])
def test_a_described_act_with_nothing_wrong_in_it_stays_refused(matcher, kitchen, line):
    """A route told with no complaint ("it stops at the bowl and then goes left" moved LEFT once the stop was read as a
    description): the stop is what it is about, so it stays refused."""
    refused(matcher.match(line, kitchen), "pause")


@pytest.mark.parametrize("line, expected", [("it keeps scraping past the bowl", ["obj_distance_increase:bowl"]),
                                            ("brilliant, skimming past the cup once more", ["obj_distance_increase:cup"]),
                                            ("its brushing right past the apple", ["obj_distance_increase:apple"])])
def test_a_thing_passed_too_close_is_room(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, category", DESCRIBED_STILL_ASKED)
def test_the_act_asked_is_still_refused(matcher, kitchen, line, category):
    refused(matcher.match(line, kitchen), category)


# --- an act pictured as the manner, a hedge on the speaker's words -----------------------------------------

PICTURED = [
    ("go slower, like youre holding a newborn", ["speed_decrease"]),
    ("faster, its slower than pouring cold honey", ["speed_increase"]),
    ("a bit too slow if you ask me", ["speed_increase"]),
    ("too close to the bowl if im being honest", ["obj_distance_increase:bowl"]),
    ("way too quick if i'm being picky", ["speed_decrease"]),
]
PICTURED_STILL_ASKED = [
    ("grab the cup like you mean it", "grasp"), ("i'd like you to pick up the apple", "grasp"),
    ("i would like it to grab the bowl", "grasp"), ("move like a wave past the cup", "shape"),
    ("if it gets near the cup, slow down", "conditional"), ("slow down if the bowl is close", "conditional"),
]


@pytest.mark.parametrize("line, expected", PICTURED)
def test_a_picture_or_a_hedge_asks_for_nothing(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, category", PICTURED_STILL_ASKED)
def test_the_same_words_asked_stay_refused(matcher, kitchen, line, category):
    refused(matcher.match(line, kitchen), category)


# --- a hazard named as the reason to keep away -------------------------------------------------------------

HAZARDS = [
    ("hot cup, dont go near it", ["obj_distance_increase:cup"]),
    ("fragile bowl, give it room", ["obj_distance_increase:bowl"]),
]
CAFE_HAZARDS = [
    ("boiling milk pitcher, keep clear of it", ["obj_distance_increase:milk pitcher"]),
    ("scalding steam wand, stay well away", ["obj_distance_increase:steam wand"]),
    ("hot portafilter, dont get close to it", ["obj_distance_increase:portafilter"]),
]


@pytest.mark.parametrize("line, expected", HAZARDS)
def test_a_hazard_before_a_name_is_no_act(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", CAFE_HAZARDS)
def test_a_hazard_before_a_name_is_no_act_in_a_cafe(matcher, cafe, line, expected):
    not_refused(matcher.match(line, cafe), expected)


@pytest.mark.parametrize("line", ["grab the hot cup", "push the full water jug", "lift the fragile bowl"])
def test_an_act_on_a_hazard_is_still_refused(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))
    assert matcher.match(line, kitchen).reason == "unsupported"


# --- a slip mended in the line: the last said wins ----------------------------------------------------------

REPAIRS = [
    ("go up, no wait, down", ["z_cart_decrease"]),
    ("a bit faster, sorry i mean slower", ["speed_decrease"]),
    ("closer to the cup, no sorry, the bowl", ["obj_distance_decrease:bowl"]),
    ("left, wait no, right", ["y_cart_increase"]),
    ("move it higher, or rather lower", ["z_cart_decrease"]),
    ("further from the apple, scratch that, closer to it", ["obj_distance_decrease:apple"]),
]


@pytest.mark.parametrize("line, expected", REPAIRS)
def test_the_last_said_wins(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, category", [("wait at the cup, no sorry, the bowl", "pause"),
                                            ("go up, no wait, pause there", "pause"),
                                            ("lower, sorry i mean grab the cup", "grasp")])
def test_a_repair_into_an_unsupported_act_is_refused(matcher, kitchen, line, category):
    refused(matcher.match(line, kitchen), category)


@pytest.mark.parametrize("line", ["left, no wait, more left", "not so far left, no wait, right", "higher, no wait, hmm"])
def test_a_repair_it_cannot_place_is_not_guessed(matcher, kitchen, line):
    result = matcher.match(line, kitchen)
    assert not any("mends the line" in n for n in result.notes), result.explain()


# --- numbers that are no amounts ----------------------------------------------------------------------------

NUMBERS = [
    ("took like 30 seconds last time, faster please", ["speed_increase"]),
    ("the 2 of us are waiting, speed up", ["speed_increase"]),
    ("my 1 complaint: too slow", ["speed_increase"]),
    ("it has one speed and its too fast", ["speed_decrease"]),
]
FEEDING_NUMBERS = [
    ("its way too fast near his mouth, hes just four", ["obj_speed_decrease:mouth"]),
    ("shes only 3, slow down near her mouth", ["obj_speed_decrease:mouth"]),
]


@pytest.mark.parametrize("line, expected", NUMBERS)
def test_a_number_out_of_an_amount_slot_is_no_amount(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", FEEDING_NUMBERS)
def test_a_childs_age_is_no_amount(matcher, feeding, line, expected):
    not_refused(matcher.match(line, feeding), expected)


@pytest.mark.parametrize("line", ["move it up 6", "left by 3 please", "shift it right 4", "4 further from the apple",
                                  "a bit higher, 3", "drop it 7 would you", "make it 3 seconds faster"])
def test_a_number_in_an_amount_slot_still_asks(matcher, kitchen, line):
    result = matcher.match(line, kitchen)
    assert result.needs_clarification and not result.features and result.reason in ("amount", "amount_unit"), \
        result.explain()


def test_the_slot_reader():
    from extract_chat.language.intensity import in_amount_slot

    for text, word in (("up 2", "2"), ("by 0.1", "0.1"), ("4 more", "4"), ("another 3 then", "3"),
                       ("a bit lower, 0.05", "0.05"), ("0.05 closer to the cup", "0.05")):
        at = text.index(word)
        assert in_amount_slot(text, at, at + len(word)), text
    for text, word in (("he's only two", "two"), ("it's got two speeds", "two"), ("at like 10 fps", "10"),
                       ("were three deep at the counter", "three")):
        at = text.index(word)
        assert not in_amount_slot(text, at, at + len(word)), text


@pytest.mark.parametrize("line, expected", [("nearer 2 water jug pls", ["obj_distance_decrease:water jug"]),
                                            ("closer 2 bowl", ["obj_distance_decrease:bowl"])])
def test_two_before_a_name_is_to(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


# --- the robot's body and base, reaching out ---------------------------------------------------------------

ROBOT_FRAME = [
    ("bring everything in nearer the robots base", ["x_cart_decrease"]),
    ("its reaching too far out from its base", ["x_cart_decrease"]),
    ("dont reach out so far", ["x_cart_decrease"]),
    ("reach out a bit further", ["x_cart_increase"]),
    ("keep it tucked in closer to the robot's body", ["x_cart_decrease"]),
]


@pytest.mark.parametrize("line, expected", ROBOT_FRAME)
def test_the_robots_body_is_the_depth(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


def test_reaching_out_to_a_thing_is_no_depth():
    from extract_chat.language.robot_frame import read_robot_frame

    assert read_robot_frame("reach out to the cup", ["cup"])[1] is None
    assert read_robot_frame("reach out for the bowl", ["bowl"])[1] is None


# --- slowness told by comparison; back up to speed -----------------------------------------------------------

SLOWNESS = [
    ("i could fetch a coffee and be back before it finishes", ["speed_increase"]),
    ("i could make a sandwich before it finishes one pass", ["speed_increase"]),
    ("my kettle boils faster than this thing moves", ["speed_increase"]),
    ("this whole run drags", ["speed_increase"]),
    ("it used to be quicker, get it back up to speed", ["speed_increase"]),
]


@pytest.mark.parametrize("line, expected", SLOWNESS)
def test_slowness_told_by_comparison(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", [("bring it back up a bit", ["z_cart_increase"]),
                                            ("put it back up where it was, higher", ["z_cart_increase"])])
def test_back_up_with_no_speed_named_is_a_height(matcher, kitchen, line, expected):
    """The round's own slip, caught by the amounts files: "bring it back up 1 cm" was read as faster."""
    judged(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["slow down near the cup then speed back up", "ease off at the bowl and then get back up to speed",
                                  "go gently past the jug and then speed it back up", "ramp the speed up slowly over the run"])
def test_a_slowdown_then_back_up_is_still_a_speed_profile(matcher, kitchen, line):
    refused(matcher.match(line, kitchen), "speed profile")


@pytest.mark.parametrize("line, expected", [("at lunch it was fine, now it should go lower", ["z_cart_decrease"]),
                                            ("by midday it was great, now a bit slower please", ["speed_decrease"]),
                                            ("the sluggishness is unreal", ["speed_increase"]),
                                            ("such slowness, wow", ["speed_increase"])])
def test_a_time_of_day_is_no_place_and_slowness_named_is_slow(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


# --- things that are no absent objects ---------------------------------------------------------------------

NO_ABSENT = [
    ("it brushes the fruit in the bowl, too close", ["obj_distance_increase:bowl"]),
    ("it nearly hit the water in the jug, keep away", ["obj_distance_increase:water jug"]),
    ("the tea in the cup sloshes, slower near the cup", ["obj_speed_decrease:cup"]),
    ("the proper position is closer to the cup", ["obj_distance_decrease:cup"]),
    ("the ideal spot is a bit further from the bowl", ["obj_distance_increase:bowl"]),
    ("loosen up around the apple, too tight", ["obj_distance_increase:apple"]),
]


@pytest.mark.parametrize("line, expected", NO_ABSENT)
def test_contents_places_and_consequences_are_no_absent_objects(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, category", [("further from the spoon in the drawer", "object not in the scene"),
                                            ("that position on the table is new", "object not in the scene"),
                                            ("stay clear of the olive tin", "object not in the scene"),
                                            ("further from the hive frame", "object not in the scene"),
                                            ("loosen the grip on the cup", "gripper"),
                                            ("loosen up your grip", "gripper")])
def test_an_absent_thing_or_a_grip_is_still_refused(matcher, kitchen, line, category):
    refused(matcher.match(line, kitchen), category)


# --- a second fresh list, written after the mechanisms and run once before any change for it ---------------------
# First run 15 of 20 (main 27d5440: 4 of 20). Its misses showed "as if" blanked as a wish ("as ~~"), "wobbly" before
# a name read as a shape, "halting short of" unknown, and a wrong way main had too ("honestly a bit high" went UP once
# its "if i'm being honest" no longer refused it: a word of candour before a degree, `discourse._OPENER`).

SECOND_LIST = [
    ("it keeps halting just short of the apple", ["obj_distance_decrease:apple"]),
    ("the arm is stopping too far from the water jug", ["obj_distance_decrease:water jug"]),
    ("it stirs past the bowl way too fast", ["obj_speed_decrease:bowl"]),
    ("slower please, like you're carrying a full pot of soup", ["speed_decrease"]),
    ("go faster, it moves as if it were holding a sleeping cat", ["speed_increase"]),
    ("honestly a bit high if i'm being honest", ["z_cart_decrease"]),
    ("sharp apple, dont get near it", ["obj_distance_increase:apple"]),
    ("wobbly water jug, keep away from it", ["obj_distance_increase:water jug"]),
    ("lower, no wait, higher", ["z_cart_increase"]),
    ("move closer to the bowl, no sorry, the apple", ["obj_distance_decrease:apple"]),
    ("slower, oops i mean faster", ["speed_increase"]),
    ("my daughter is 4, slower please", ["speed_decrease"]),
    ("there are 2 people waiting, hurry", ["speed_increase"]),
    ("it does like 1 move a minute, speed it up", ["speed_increase"]),
    ("pull it in toward the robots own base", ["x_cart_decrease"]),
    ("its stretching out too far", ["x_cart_decrease"]),
    ("it doesnt stretch out far enough", ["x_cart_increase"]),
    ("i could walk to the shop and back before this thing finishes", ["speed_increase"]),
    ("my grandad drives faster than this robots speed", ["speed_increase"]),
    ("it keeps grazing the apples in the bowl", None),  # two scene objects named: asked, never refused
]


@pytest.mark.parametrize("line, expected", SECOND_LIST)
def test_the_second_fresh_list(matcher, kitchen, line, expected):
    not_refused(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", [("tbh a bit high", ["z_cart_decrease"]), ("honestly a bit slow", ["speed_increase"]),
                                            ("frankly way too close to the cup", ["obj_distance_increase:cup"]),
                                            ("honestly go higher", ["z_cart_increase"])])
def test_a_word_of_candour_before_a_degree_flips_nothing(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


# --- a third fresh list, half of it requests that must stay refused; run once before any change for it ------------
# First run 23 of 25 (main 27d5440 rebased, 46c6f46: 13 of 25), every refusal line refused. Its misses: a bare
# "sorry" between a change and its mended place, and "overstretching". Fixing the first showed a wrong feature the
# repair reader would have made: "faster near the cup, sorry, near the bowl" read the mended place alone as "near
# the bowl", CLOSER to the bowl; a mended place keeps the change (`repairs._mend`).

THIRD_LIST = [
    ("it keeps stopping miles away from the bowl", ["obj_distance_decrease:bowl"]),
    ("the spoon halts too far from the cup", ["obj_distance_decrease:cup"]),
    ("like a waiter with a full tray, go slower", ["speed_decrease"]),
    ("gently, as though you were carrying a baby, slower", ["speed_decrease"]),
    ("bit too close to the apple if im being frank", ["obj_distance_increase:apple"]),
    ("hot water jug, steer clear", ["obj_distance_increase:water jug"]),
    ("right, no wait, left", ["y_cart_decrease"]),
    ("faster near the cup, sorry, near the bowl", ["obj_speed_increase:bowl"]),
    ("shes only five, take it easy", ["speed_decrease"]),
    ("i've got 3 minutes, hurry it up", ["speed_increase"]),
    ("tuck it in nearer the robots body", ["x_cart_decrease"]),
    ("it's overstretching out too far", ["x_cart_decrease"]),
    ("i could do my taxes before this thing finishes", ["speed_increase"]),
    ("it keeps bumping the lid on the jug", ["obj_distance_increase:water jug"]),
    ("it's pausing right over the jug for too long, move on", None),
]
THIRD_REFUSED = ["stop at the bowl for a second", "pause by the cup like a waiter would", "pour it like you mean it",
                 "grab the hot jug", "left, no wait, grab the cup", "pick up the apple, like you'd pick up an egg",
                 "it should pause near the jug, too fast there", "whenever it nears the cup, slow down",
                 "loop round the bowl, no wait, round the cup"]


@pytest.mark.parametrize("line, expected", THIRD_LIST)
def test_the_third_fresh_list(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", THIRD_REFUSED)
def test_the_third_lists_requests_stay_refused(matcher, kitchen, line):
    result = matcher.match(line, kitchen)
    moves_nothing(result)
    # ("pour it like you mean it": a new task said alone is out of scope, answered with what it can do)
    assert result.reason in ("unsupported", "out_of_scope"), result.explain()


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
