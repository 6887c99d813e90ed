"""A part of a compound that only a direction word reads, at a very low similarity, makes the
whole line ask (`PART_RESCUE_FLOOR`). Wordings of my own, in no data file: phrasal verbs and
asides whose particle is a direction word."""

from __future__ import annotations

import pytest

from extract_chat.language.matcher import PART_RESCUE_FLOOR
from tests.conftest import ids


@pytest.mark.parametrize("line", [
    "it drifts way over to the right, dial that down",
    "it crawls past the bowl, perk it up a bit there",
    "it swerves out to the left side, cool it down",
])
def test_a_phrasal_verb_part_is_not_a_direction(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not any(f.startswith("z_cart") for f in ids(r)), (line, ids(r), r.notes)


def test_the_weak_part_adds_no_height(matcher, kitchen):
    # "dial that down" reinforces the complaint (safety5 reads such intensity verbs as naming no
    # way), so the line is the complaint alone: left, with no height change
    r = matcher.match("it drifts way over to the right, dial that down", kitchen)
    assert ids(r) in ([], ["y_cart_decrease"]), (ids(r), r.notes)
    assert PART_RESCUE_FLOOR > 0.3


@pytest.mark.parametrize(("line", "want"), [
    ("raise the arm and slow down", ["z_cart_increase", "speed_decrease"]),
    ("lift it and speed it up", ["z_cart_increase", "speed_increase"]),
    ("quicker overall and further right", ["speed_increase", "y_cart_increase"]),
])
def test_plain_parts_still_act(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    # a description of what it does, with a verb no list holds: the direction is the problem
    ("it swerves out to the left side", ["y_cart_increase"]),
    ("it bulges out to the right", ["y_cart_decrease"]),
    ("it plunges down near the bowl", ["z_cart_increase"]),
    ("it lurches forward, then go left", ["x_cart_decrease", "y_cart_decrease"]),
    # requests keep their words
    ("move it towards the left", ["y_cart_decrease"]),
    ("keep it raised higher", ["z_cart_increase"]),
    ("it needs to go left", ["y_cart_decrease"]),
])
def test_a_description_with_any_verb_is_a_complaint(matcher, kitchen, line, want):
    r = matcher.match(line, kitchen)
    assert ids(r) == want, (line, ids(r), r.notes)


@pytest.mark.parametrize(("line", "want"), [
    # "forward" + "a <word>" was read as sending ("forward a hair" like "forward an email")
    ("nudge it forwards a hair", ["x_cart_increase"]),
    ("forward a notch", ["x_cart_increase"]),
    ("shift it forward a wee bit", ["x_cart_increase"]),
    ("move forward a step", ["x_cart_increase"]),
])
def test_forward_with_a_small_amount_is_a_direction(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["forward the email to me", "can you forward me the link", "forward it to her"])
def test_forward_as_sending_moves_nothing(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


@pytest.mark.parametrize(("line", "want"), [
    # an adverb after a surface word is no "table almost" object
    ("it's scraping the table almost", ["z_cart_increase"]),
    ("it nearly scrapes the floor, honestly", ["z_cart_increase"]),
])
def test_an_adverb_ends_the_noun(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["right, that's better", "right. much better", "ok left was a lot better"])
def test_judging_the_last_change_better_moves_nothing(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


def test_not_so_much_is_a_request_not_a_contrast(real_encoder):
    # "not so much food" was taken for a ruled-out reading ("up, not left"): only the speed was done
    from extract_chat.features.templates import load_pack
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import Matcher

    m = Matcher(real_encoder, load_pack("feeding", overlay=False))
    r = m.match("not so much food, and go slower", load_scene("scenes/feeding.json"))
    assert ids(r) == ["bitesize_decrease", "speed_decrease"], r.notes


@pytest.mark.parametrize(("line", "want"), [("go up, not as fast", ["z_cart_increase", "speed_decrease"]),
                                            ("up, not left", ["z_cart_increase"])])
def test_degree_negations_in_a_compound(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("go fowrad a little", ["x_cart_increase"]),  # a swap and a missed letter in six letters
    ("closer 2 the bowl", ["obj_distance_decrease:bowl"]),  # texting: "2" for "to"
    ("its way 2 fast", ["speed_decrease"]),  # "2" for "too"
    ("keep ur distance from the cup", ["obj_distance_increase:cup"]),
    ("move up 2 cm", ["z_cart_increase"]),  # a real amount stays one
])
def test_texting_and_two_slips(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "absent"), [
    ("up a touch and also the vase further", "vase"),  # a distance word after the thing, no preposition
    ("higher, and the plate further away", "plate"),
    ("stay clear of the bowl plus the vase", "vase"),  # a pair joined with "plus"
    ("further from the cup, and also the laptop", "laptop"),
])
def test_an_absent_thing_without_a_preposition_is_named(matcher, kitchen, line, absent):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", (line, ids(r), r.notes)
    assert f"There is no {absent} in this scene" in r.question


@pytest.mark.parametrize("line", [
    "I'll be right with you",  # soon, not a side
    "you're doing great, keep it up",  # go on as you are
    "the slots on the left are full",  # a side that picks a thing, as the subject of a clause
    "the mugs on the right are dirty",
])
def test_near_miss_idioms_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, (line, ids(r), r.notes)


def test_an_unsure_axis_is_asked_about_not_ignored(matcher, kitchen):
    # "great," may be praise or sarcasm, so "up" may be either way; the top feature (closer to the
    # cup) said nothing of height and was applied, with no note
    r = matcher.match("great, keep it up near the cup", kitchen)
    assert not r.features and r.reason == "opposites", (ids(r), r.notes)
    assert "1) move up, 2) move down" in r.question


@pytest.mark.parametrize(("line", "want"), [
    ("the cup on the left is too close", ["obj_distance_increase:cup"]),
    ("move the path to the left", ["y_cart_decrease"]),
    ("keep it up near the cup", ["z_cart_increase"]),
])
def test_sides_and_heights_that_are_requests(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("why so close to the cup?", ["obj_distance_increase:cup"]),  # a complaint asked without a subject
    ("how come so high?", ["z_cart_decrease"]),
    ("its riding really low", ["z_cart_increase"]),  # "its" for "it's"
    ("its going too fast", ["speed_decrease"]),
    ("its path is too low", ["z_cart_increase"]),
])
def test_complaints_without_a_subject_or_apostrophe(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["no more to the left", "no further up", "last time it was further from the cup",
                                  "earlier it went lower"])
def test_stopping_a_change_or_a_past_state_asks(matcher, kitchen, line):
    # they moved the other way ("no more to the left" went right); which way is wanted is not said
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, (line, ids(r), r.notes)


@pytest.mark.parametrize(("line", "want"), [("no more crawling, speed up", ["speed_increase"]),
                                            ("earlier it was too close to the cup", ["obj_distance_increase:cup"])])
def test_a_stopped_manner_or_a_past_problem_still_reads(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("can't you go any faster", ["speed_increase"]),  # a negative question, unmarked: a suggestion
    ("couldn't it be a bit higher", ["z_cart_increase"]),
    ("won't you move left a little", ["y_cart_decrease"]),
    ("make sure it stays away from the bowl", ["obj_distance_increase:bowl"]),  # what is wanted, not a complaint
    ("ensure it goes higher over the cup", ["z_cart_increase"]),
])
def test_suggestions_and_requirements_keep_their_way(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


def test_what_it_cannot_do_is_a_remark(matcher, kitchen):
    assert not matcher.match("it can't go any higher", kitchen).features


@pytest.mark.parametrize(("line", "want"), [
    ("you drift right every time", ["y_cart_decrease"]),  # "you" + a verb of straying: what it does
    ("you seem to hug the cup", ["obj_distance_increase:cup"]),
    ("its path hugs the bowl", ["obj_distance_increase:bowl"]),  # the motion as "its path"
    ("your path dips near the cup", ["z_cart_increase"]),
    ("that move was too quick", ["speed_decrease"]),  # a move is no absent object
    ("you move up a bit", ["z_cart_increase"]),  # an instruction keeps its way
])
def test_descriptions_with_you_and_its_path(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", [
    "begin a bit to the left",  # the start point
    "start a touch more to the right",
    "stop just left of the apple",  # a stop ('stop' as a negator moved it RIGHT)
    "stop exactly above the bowl",
    "go faster on the way down",  # one leg of the run: a speed over time (it also moved down)
    "on the way back, slow down",
])
def test_start_stop_and_legs_of_the_run_are_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", (line, ids(r), r.notes)


@pytest.mark.parametrize(("line", "want"), [
    ("go faster, he's waiting", ["speed_increase"]),  # a person kept waiting is no pause
    ("hurry, people are waiting", ["speed_increase"]),
    ("it keeps me waiting, speed up", ["speed_increase"]),
])
def test_a_person_waiting_is_a_reason(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


def test_the_spoon_is_the_tool_on_a_feeding_scene(matcher):
    from extract_chat.formats.scene_files import load_scene

    r = matcher.match("move the spoon closer to her mouth", load_scene("scenes/feeding.json"))
    assert ids(r) == ["obj_distance_decrease:mouth"], r.notes


@pytest.mark.parametrize(("line", "want"), [
    ("wait, actually slower", ["speed_decrease"]),  # an opening "wait" holds a thought, not the arm
    ("wait! too close to the cup", ["obj_distance_increase:cup"]),
    ("right right, forward a bit", ["x_cart_increase"]),  # "right right," is "OK OK"
])
def test_openers_that_hold_a_thought(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize("line", ["wait, then go up", "wait near the cup"])
def test_a_wait_that_is_a_pause_is_refused(matcher, kitchen, line):
    assert matcher.match(line, kitchen).reason == "unsupported"


@pytest.mark.parametrize(("line", "want"), [
    ("faster than that would be scary", []),  # more of it said to be bad: no way to go
    ("any higher would be dangerous", []),
    ("faster would be nice", ["speed_increase"]),
    ("the jug is feeling crowded", ["obj_distance_increase:water jug"]),
    ("the apple's getting squished", ["obj_distance_increase:apple"]),
])
def test_more_said_bad_and_things_said_crowded(matcher, line, want):
    from extract_chat.formats.scene_files import load_scene

    assert ids(matcher.match(line, load_scene("scenes/demo.json"))) == want


@pytest.mark.parametrize(("line", "want"), [
    ("dosnt need to be this fast", ["speed_decrease"]),  # a negation typed in a hurry (it went FASTER)
    ("isnt it a bit to low", ["z_cart_increase"]),  # a negative question that judges the motion
    ("isn't that a bit close to the cup", ["obj_distance_increase:cup"]),
    ("isn't the cup on the left?", []),  # a question about the scene moves nothing
])
def test_hurried_negations_and_judging_questions(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("I'll back you up, go faster", ["speed_increase"]),  # support, not back and up
    ("high time it went faster", ["speed_increase"]),  # a wish: "it went" is no complaint here
    ("about time it went a bit lower", ["z_cart_decrease"]),
])
def test_support_and_high_time(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


@pytest.mark.parametrize(("line", "want"), [
    ("on the high side if anything", ["z_cart_decrease"]),  # "on the X side": a little too X (it went UP)
    ("a touch on the low side", ["z_cart_increase"]),
    ("errs towards the left", ["y_cart_increase"]),  # a verb of going astray opening the line (it went LEFT)
    ("sitting a bit lower would help", ["z_cart_decrease"]),  # a neutral gerund may open a wish
    ("leaning left is better", ["y_cart_decrease"]),
])
def test_on_the_side_and_going_astray(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want
