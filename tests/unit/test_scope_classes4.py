"""Issue 14, fourth round: the lines the assistant acted on wrongly (flips, praise that moved,
speed said as the object of a height word, speed profiles, end points inside compounds,
half-done compounds with "it"/"there"), and the last check over every acted result. The
lines here are in no data file. Real model, real matcher."""

from __future__ import annotations

from dataclasses import replace

import pytest

from extract_chat.language.matcher import _asks_for_change, _pronoun_in_line
from extract_chat.language.polarity import read_polarity
from extract_chat.language.unsupported import find_unsupported
from tests.conftest import KITCHEN, ids

NAMES = [n for n, _ in KITCHEN]


@pytest.mark.parametrize("line", [
    # "right" = correct before a noun of judgement: no direction, and no frame flips it to "left"
    "that's the right answer, cheers", "you picked the right option", "you're on the right road now",
])
def test_right_as_correct_names_no_direction(line):
    assert "lateral" not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line, expected", [
    ("go to the right side", "y_cart_increase"), ("a bit to the right of the apple", "y_cart_increase"),
    ("over to the right, maybe", "y_cart_increase"), ("stay on the left edge", "y_cart_decrease"),
])
def test_right_and_left_as_sides_stay_directions(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    # praise or thanks with a speed or direction word, and nothing that asks for a change
    "quick work, thanks", "lovely job, nice and fast", "well done, that was fast", "top work, cheers",
])
def test_praise_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("thanks, a bit quicker now", "speed_increase"), ("great, now go higher", "z_cart_increase"),
    ("nice, but could it be slower", "speed_decrease"),
])
def test_praise_beside_a_request_acts(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    # the speed (or the room kept) as the object of a height word is that axis, not height
    ("raise the pace", "speed_increase"), ("cut the tempo a little", "speed_decrease"),
    ("bring the pace down near the bowl", "obj_speed_decrease:bowl"), ("lower the gap to the cup", "obj_distance_decrease:cup"),
    ("the pace could drop a touch", "speed_decrease"),
])
def test_speed_as_the_object_of_a_height_word(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "slow down round every bend", "quicker in the second half", "take the bends faster", "ease up at the beginning",
])
def test_speed_over_the_turns_or_the_run_is_a_speed_profile(matcher, kitchen, line):
    assert "speed profile" in [u.category for u in find_unsupported(line)]
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()


def test_speed_near_an_object_is_no_profile(matcher, kitchen):
    r = matcher.match("slow down round the bowl", kitchen)
    assert ids(r) == ["obj_speed_decrease:bowl"], r.explain()


@pytest.mark.parametrize("line, category", [
    ("lower, and finish the movement over the bowl", "end point"), ("start the run beside the jug", "start point"),
    ("faster please, but stop the path near the apple", "end point"),
])
def test_end_or_start_with_the_motion_as_object_is_refused_whole(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith(category) for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    ("keep away from the bowl and go slower past it", ["obj_distance_increase:bowl", "obj_speed_decrease:bowl"]),
    ("stay clear of the jug and hurry up there", ["obj_distance_increase:water jug", "obj_speed_increase:water jug"]),
])
def test_it_and_there_point_back_to_the_object_of_the_line(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_the_lines_own_object_wins_over_the_last_turns(matcher, kitchen):
    r = matcher.match("keep away from the bowl and go slower past it", kitchen, last_object="cup")
    assert ids(r) == ["obj_distance_increase:bowl", "obj_speed_decrease:bowl"], r.explain()


def test_no_pronoun_is_resolved_when_the_line_names_two_objects():
    assert _pronoun_in_line("slower near the cup and the bowl, and further from it", NAMES) is None
    assert _pronoun_in_line("lift it up near the cup", NAMES) is None  # "it" is the arm


@pytest.mark.parametrize("line", [
    # "the same" / "likewise" repeat another part's change somewhere: their "near" is no direction
    "lower, and the same near the bowl", "faster, and likewise near the cup",
    # "it" after two objects: which one is not said, and dropping the part would be half the line
    "go higher near the cup, then left of the bowl, and further from it",
    "slower near the cup and the bowl, and keep further from it",
])
def test_a_part_that_refers_to_what_it_cannot_tell_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features and r.reason == "unclear_part", r.explain()


# --- the last check over every acted result --------------------------------------------------

def test_the_last_check_asks_when_the_words_point_the_other_way(matcher, kitchen):
    r = matcher.match("go higher", kitchen)
    assert ids(r) == ["z_cart_increase"]
    down = next(c for c in r.candidates if c.feature.id == "z_cart_decrease")
    wrong = replace(r, features=(replace(r.features[0], feature=down.feature, confidence=down.score),))
    checked = matcher._check_acted("go higher", wrong, kitchen)
    assert checked.needs_clarification and not checked.features
    assert any("point the other way" in n for n in checked.notes)
    assert matcher._check_acted("go higher", r, kitchen) is r


@pytest.mark.parametrize("line", ["nippy weather", "zippy little thing"])
def test_a_side_from_words_alone_under_the_floor_needs_a_request(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()
    assert any(n.startswith("last check") for n in r.notes), r.notes


@pytest.mark.parametrize("line, asks", [
    ("we haven't got all day", True), ("make it snappier", True), ("it's not a race", True),
    ("could you nudge it", True), ("a bit quicker", True), ("nippy weather", False), ("zippy little thing", False),
])
def test_what_counts_as_asking_for_a_change(line, asks):
    assert _asks_for_change(line, NAMES, True) is asks


@pytest.mark.parametrize("line, expected", [
    # a praise opener before a request is praise, not sarcasm ("great, now go higher" went lower)
    ("lovely, now go a bit left", ["y_cart_decrease"]), ("superb, please slow down", ["speed_decrease"]),
    ("lovely, could it go right a bit", ["y_cart_increase"]), ("great, maybe a touch lower", ["z_cart_decrease"]),
    # with a second cue it stays sarcasm: the complaint wants the other way
    ("oh brilliant, even faster", ["speed_decrease"]), ("perfect, it's lower again", ["z_cart_increase"]),
    # a bare opener cannot tell: ask
    ("terrific, higher", []), ("splendid, to the left", []),
])
def test_a_praise_opener_flips_only_with_a_second_sarcasm_cue(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()
    if not expected:
        assert r.needs_clarification


@pytest.mark.parametrize("line, axis", [
    # praise whose words are speed or height words names no axis
    ("quick thinking there", "speed"), ("fast learner", "speed"), ("top job", "vertical"), ("high marks", "vertical"),
    # and "right" = correct in fixed phrases without an article
    ("right call", "lateral"), ("right choice", "lateral"),
])
def test_praise_idioms_claim_their_direction_words(line, axis):
    assert axis not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line, axis", [
    # a direction word as the adjective of a thing, after an article or opening a clause
    ("low tide today", "vertical"), ("back garden is muddy", "depth"), ("the front doorbell rang", "depth"),
    ("slow cooker recipe", "speed"), ("a left field idea", "lateral"), ("high heels hurt", "vertical"),
    # idioms with a direction word that ask for no motion
    ("we're ahead of the game", "depth"), ("keep up the work", "vertical"), ("it's looking up", "vertical"),
    ("bottom line, it works", "vertical"),
    # the particle of a phrasal verb, and a height word whose object is someone's thing
    ("let's wrap up", "vertical"), ("write that down", "vertical"), ("lower your voice", "vertical"),
])
def test_direction_words_in_other_senses_name_no_axis(line, axis):
    assert axis not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line, expected", [
    ("low pass over the bowl", "z_cart_decrease"), ("high swoop near the jug", "z_cart_increase"),
    ("go at full speed", "speed_increase"), ("back a little, please", "x_cart_decrease"),
])
def test_the_same_words_about_the_motion_stay_directions(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["move the bowl to the right", "move the apple a bit lower"])
def test_moving_a_scene_object_is_acting_on_it(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith("act on objects") for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line", ["the fridge is too low", "my desk should be higher", "the window seems a bit far left"])
def test_a_thing_not_in_the_scene_said_to_be_high_or_low_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()
    assert any("not in the scene" in u for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    ("the arm is too low", ["z_cart_increase"]), ("the path should be further left", ["y_cart_decrease"]),
    ("the bowl is taller than the cup", []), ("the cup sits closer than the bowl", []),
])
def test_the_arm_said_to_be_low_is_a_request_and_scene_comparisons_are_not(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line", ["smack the bowl", "go right, then clip the apple", "nudge the cup over"])
def test_contact_asked_on_purpose_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith("touch") for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    ("never hit the apple", "obj_distance_increase:apple"), ("you'll knock the bowl", "obj_distance_increase:bowl"),
])
def test_contact_feared_or_forbidden_stays_further(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "quicker except around the apple", "lower everywhere but near the cup", "ease off, but not by the jug",
    "faster, except near the cup",  # "faster" alone is what the line excludes near the cup: not offered
])
def test_everywhere_except_near_an_object_is_refused_whole(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features and not r.offer, r.explain()
    assert any(u.startswith("except") for u in r.unsupported), r.unsupported


def test_the_other_side_of_an_object_is_a_route(matcher, kitchen):
    r = matcher.match("swing round the other side of the apple", kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("as low as the apple", []), ("as quick as it was before", []),
    ("as slow as you can", ["speed_decrease"]), ("twice as slow", ["speed_decrease"]),
])
def test_an_equative_names_a_target_not_a_way(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_apart_from_that_is_no_exception(matcher, kitchen):
    r = matcher.match("higher, and apart from that, slower near the cup", kitchen)
    assert "except" not in " ".join(r.unsupported), r.explain()


@pytest.mark.parametrize("line, expected", [
    # "not to mention" adds a change; it is no contrast and negates nothing
    ("lower, not to mention quicker", ["z_cart_decrease", "speed_increase"]),
    ("closer to the apple, not only that but slower", ["obj_distance_decrease:apple", "speed_decrease"]),
    ("left, not higher", ["y_cart_decrease"]),  # a real contrast stays one
])
def test_not_to_mention_adds_a_part(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line", ["watch out for the toaster, go lower", "faster, and mind the candle"])
def test_an_absent_object_after_mind_or_watch_is_refused_whole(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()
    assert any("not in the scene" in u for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    ("it overshot forwards", "x_cart_decrease"), ("you're overshooting to the left", "y_cart_increase"),
])
def test_overshooting_wants_the_other_way(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    # a negated harm is a suggestion: its "n't" negates nothing
    ("it wouldn't hurt to move right", ["y_cart_increase"]), ("no harm in slowing it down", ["speed_decrease"]),
    ("I don't mind if it goes higher", ["z_cart_increase"]),
    # an emphatic why-complaint is a complaint
    ("why in the world is it this far left", ["y_cart_increase"]),
    # a warning wants the other way, and its consequence is no second part
    ("any higher and it'll look silly", ["z_cart_decrease"]), ("even a bit quicker and it'd spill", ["speed_decrease"]),
    ("any lower and it'll graze the floor", ["z_cart_increase"]),
])
def test_suggestions_complaints_and_warnings_go_the_way_they_want(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, category", [
    ("lower and hold it there for two seconds", "pause"), ("faster, then stay put for a moment", "pause"),
    ("ease off near the cup, then speed back up", "speed profile"), ("slow down and resume normal speed", "speed profile"),
    ("higher, and sweep up the crumbs", "task"), ("go right and draw a circle", "shape"), ("left, then stack the plates", "task"),
])
def test_the_part_it_cannot_do_is_named_and_nothing_moves(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith(category) for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    ("hold on, go a bit higher", ["z_cart_increase"]), ("go left, and stay there", ["y_cart_decrease"]),
])
def test_hold_on_and_stay_there_are_no_pauses(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, axis", [
    # a direction verb used as a noun that is said to be something
    ("the dip is deep", "vertical"), ("a crash was heard", "distance"), ("rises are steep here", "vertical"),
    # phrasal particles, idioms, and "forward" as sending
    ("pack that up", "vertical"), ("they have the upper hand", "vertical"), ("forward me the report", "depth"),
    ("a storm is coming up soon", "vertical"),
])
def test_more_direction_words_in_other_senses(line, axis):
    assert axis not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line", ["a bend is coming up on the right", "the weather is lower than forecast"])
def test_a_statement_about_something_else_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("the path is too low, go up", ["z_cart_increase"]), ("the cup is in the way, go higher", ["z_cart_increase"]),
    ("forward a little", ["x_cart_increase"]),
])
def test_statements_beside_a_request_still_act(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line", ["lower near the jug and keep at it", "faster past the cup, then get to it"])
def test_the_it_of_an_idiom_is_no_landmark(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not any(f.feature.id.startswith("obj_distance_decrease") for f in r.features), r.explain()
    assert not any("named earlier in the line" in n for n in r.notes), r.notes


@pytest.mark.parametrize("line", [
    "quicker, and come to rest by the jug", "lower, then settle beside the apple", "left and finish up near the bowl",
    "higher, and wind up over the cup",
])
def test_where_the_motion_comes_to_rest_is_an_end_point(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith("end point") for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line", [
    "turn up the radio", "lower the price", "raise the bar a little", "drop her a message", "we're up for a test",
    "listen up", "back them up",
])
def test_height_words_about_other_things_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert "vertical" not in read_polarity(line, NAMES), read_polarity(line, NAMES)
    assert not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("lower the path a bit", "z_cart_decrease"), ("raise the whole thing", "z_cart_increase"),
    ("the higher the better", "z_cart_increase"),
])
def test_height_words_about_the_motion_stay(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["it's right in the way", "it passes right behind the apple", "it hangs right out over the bowl"])
def test_right_as_directly_before_a_place_is_no_direction(line):
    assert "lateral" not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line, expected", [("go right in a moment", "y_cart_increase"), ("right, a bit", "y_cart_increase")])
def test_right_before_other_words_stays_a_direction(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["keep it that close to the bowl", "stay this low", "neither quicker nor slower"])
def test_keeping_the_amount_or_neither_way_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


def test_not_this_close_stays_a_complaint(matcher, kitchen):
    r = matcher.match("not this close to the apple", kitchen)
    assert ids(r) == ["obj_distance_increase:apple"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("ease off before you get to the bowl", ["obj_speed_decrease:bowl"]), ("move onwards a bit", ["x_cart_increase"]),
])
def test_reaching_a_thing_says_where(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, category", [
    ("go faster after the apple", "speed profile"), ("slower once you pass the cup", "speed profile"),
    ("quicker from the jug onwards", "speed profile"), ("slower on the way back", "after goal"),
])
def test_the_speed_after_a_thing_is_a_profile(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith(category) for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, category", [
    ("let them drop in the bowl", "release"), ("a brief rest by the apple", "pause"),
    ("should someone walk in, slow down", "conditional"), ("faster, as long as the cup is clear", "conditional"),
    ("head back once done", "after goal"), ("go higher and afterwards left", "after goal"),
    ("go back to where it started", "after goal"), ("lower the whole path but keep the goal fixed", "end point"),
    ("go left, but leave the start where it is", "start point"),
])
def test_more_wordings_of_what_it_cannot_do(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    assert r.reason == "unsupported" and not r.features, r.explain()
    assert any(u.startswith(category) for u in r.unsupported), r.unsupported


@pytest.mark.parametrize("line, expected", [
    # "no need to go X" rules X out; it asks for no opposite
    ("no need to go lower, just faster", ["speed_increase"]), ("it needn't be higher", []),
    ("there's no need to be so far from the apple", ["obj_distance_decrease:apple"]),  # a complaint stays one
    # a limit on the amount keeps the way; a negated stop keeps going
    ("not too much lower", ["z_cart_decrease"]), ("no more than a little faster", ["speed_increase"]),
    ("don't stop moving left", ["y_cart_decrease"]),
])
def test_ruling_out_limiting_and_not_stopping_keep_their_way(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("why not go a little lower?", ["z_cart_decrease"]), ("why don't we go faster", ["speed_increase"]),
    ("why isn't it further from the bowl?", ["obj_distance_increase:bowl"]),
    ("shouldn't it be higher?", ["z_cart_increase"]),
    ("why is it so far left?", ["y_cart_increase"]),  # a why-complaint stays one
])
def test_suggestions_asked_as_questions(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line", ["quicker, but careful by the jug", "go right, but watch out near the cup"])
def test_care_near_an_object_beside_another_change_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


def test_care_near_an_object_beside_a_slowdown_is_its_place(matcher, kitchen):
    r = matcher.match("careful near the jug, slower", kitchen)
    assert ids(r) == ["obj_speed_decrease:water jug"], r.explain()


@pytest.mark.parametrize("line, axis", [
    ("modify it around the apple", "distance"), ("change the path near the cup", "distance"),
    ("that isn't the right speed", "lateral"), ("not quite right yet", "lateral"), ("spot on, exactly right", "lateral"),
])
def test_no_way_said_and_right_as_correct(line, axis):
    assert axis not in read_polarity(line, NAMES), read_polarity(line, NAMES)


@pytest.mark.parametrize("line, expected", [
    ("go near the apple", ["obj_distance_decrease:apple"]), ("just right of the bowl", ["y_cart_increase"]),
])
def test_near_and_right_of_stay_directions(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it's near the jug now", []), ("it seems a little shy near the cup", []),
    ("the jug looks crowded", ["obj_distance_increase:water jug"]), ("it's way too near the bowl", ["obj_distance_increase:bowl"]),
])
def test_a_place_in_a_description_is_no_wish_and_crowding_is(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("the aim is to go lower", ["z_cart_decrease"]), ("the hope is that it goes right", ["y_cart_increase"]),
    ("the weather is lower than forecast", []),  # a statement about something else still moves nothing
])
def test_the_x_is_to_do_is_a_request(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()
