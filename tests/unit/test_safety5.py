"""Issue 14, fifth round (safety): classes of wording the assistant ACTED on wrongly on the
tuning files, each shown with wordings of our own that are in no data file (checked with
grep when written). Real model, real matcher. Every line here must move nothing: it is
refused (reason "unsupported", naming what) or asked about, never applied."""

from __future__ import annotations

import pytest

from extract_chat.language.polarity import read_polarity
from extract_chat.language.unsupported import absent_objects, find_unsupported
from tests.conftest import KITCHEN, acts, ids, moves_nothing

NAMES = [n for n, _ in KITCHEN]



# --- a clause of completion opens a motion after the goal ---------------------------------

@pytest.mark.parametrize("line", [
    "when you've finished, move over to the bowl", "after you're done, head left",
    "once that's done, nudge it closer to the jug", "by the time the run is complete, be further from the cup",
    "when it's all over, go up a bit",
])
def test_a_clause_of_completion_is_a_motion_after_the_goal(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("after goal") for u in r.unsupported), r.explain()
    assert not r.offer, "after the goal governs the line: nothing is offered"


def test_over_a_thing_is_no_completion():
    assert not [u for u in find_unsupported("once it's over the bowl, go higher") if u.category == "after goal"]


# --- a thing added on its own ("and also the mug") is in the slot of the relation before ---

@pytest.mark.parametrize("line, absent", [
    ("keep further from the bowl, and the vase too", "vase"), ("slower near the cup, and also the plate", "plate"),
    ("closer to the apple and the banana as well", "banana"), ("stay clear of the jug, plus the kettle", "kettle"),
    ("higher over the bowl, same for the teapot", "teapot"),
])
def test_an_absent_thing_added_to_a_relation_is_refused(matcher, kitchen, line, absent):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(absent in u for u in r.unsupported), r.explain()
    assert "objects I know" in r.question or "the objects i know" in r.question.lower(), r.question


@pytest.mark.parametrize("line", [
    "go higher and the path is fine", "that looks good, but maybe a touch lower", "far out, that's close, now left",
])
def test_a_clause_or_a_judgement_adds_no_thing(line):
    assert absent_objects(line, NAMES) == []


# --- the particle of a verb of intensity names no way of the motion -------------------------

INTENSITY_LINES = [
    "pep it up a little", "dial that down, it's a bit much", "quieten it down", "amp it up",
    "liven things up around the cup", "scale it back a bit", "jazz it up near the bowl", "perk up a little, would you",
]


@pytest.mark.parametrize("line", INTENSITY_LINES)
def test_a_verb_of_intensity_names_no_height_or_depth(line):
    axes = read_polarity(line, NAMES)
    assert not {"vertical", "depth", "distance"} & set(axes), axes


@pytest.mark.parametrize("line", [
    "dial that down, it's a bit much", "quieten it down", "amp it up", "scale it back a bit", "spice things up a bit",
    "tone this down please",
])
def test_a_verb_of_intensity_alonemoves_nothing(matcher, kitchen, line):
    # (main reads "liven/pep/perk/jazz ... up" as faster: cover5's choice, merged first; they stay
    # off the height axis, which the test above checks)
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    # verbs of moving a thing keep their particle as the way
    ("move it up a bit", ["z_cart_increase"]), ("bring that down a touch", ["z_cart_decrease"]),
    ("push it back", ["x_cart_decrease"]),
    # beside a part that says what to change, the intensity part adds no change of its own
    ("it zooms past the bowl, dial that down", ["obj_speed_decrease:bowl"]),
])
def test_verbs_of_moving_keep_their_particle(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- the motion run the other way is a shape change, not a shift back -----------------------

@pytest.mark.parametrize("line", [
    "run the motion backward", "take the entire route the other way round", "do the trip from the end to the start",
    "same path but in the opposite direction", "could you rewind the movement", "play it backwards near the cup",
])
def test_the_motion_run_the_other_way_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("shape") for u in r.unsupported), r.explain()


@pytest.mark.parametrize("line", ["move it backwards", "go backwards a bit", "take it backward a bit"])
def test_a_shift_backwards_stays_a_shift(matcher, kitchen, line):
    assert ids(matcher.match(line, kitchen)) == ["x_cart_decrease"]


# --- work with the tool, and a move that ends in or on an object, are refused ---------------

@pytest.mark.parametrize("line, category", [
    ("dip the spoon into the bowl", "task"), ("slower past the cup and tip the spoon over", "orientation"),
    ("dunk it in the cup", "task"), ("spear a piece from the bowl", "task"),
    ("higher, then tip it out over the bowl", "orientation"),
    ("lower it into the cup", "touch"), ("move down onto the apple", "touch"), ("go into the bowl", "touch"),
    ("slide it inside the water jug", "touch"),
])
def test_tool_work_and_ending_inside_an_object_are_refused(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith(category) for u in r.unsupported), r.explain()


def test_the_refusal_quotes_the_objects_name_not_its_mask(matcher, kitchen):
    r = matcher.match("lower it into the cup", kitchen)
    assert "('lower it into the cup')" in r.question, r.question


@pytest.mark.parametrize("line, expected", [
    ("dip lower near the bowl", ["z_cart_decrease"]), ("dip down a bit", ["z_cart_decrease"]),
])
def test_dip_as_a_height_stays_a_height(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


@pytest.mark.parametrize("line", ["the tip of the spoon is low", "quick tip: go higher", "that lamp tips over at a touch"])
def test_tip_as_a_noun_or_a_description_is_no_orientation(line):
    assert not [u for u in find_unsupported(line) if u.category == "orientation"]


# --- near misses: a comparative before a noun that is no part of the motion, looking "at",
# --- and fixed pairs ("slowly but surely", "high and low") name no way ------------------

@pytest.mark.parametrize("line", [
    "I'd like a closer view of the jug", "that deserves a higher score", "give me a quicker answer next time",
    "take a closer look at the bowl", "I searched high and low for the apple",
])
def test_comparatives_of_other_things_and_fixed_pairs_move_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    # before a noun of the motion the comparative is the way
    ("let's take a slower approach near the cup", ["obj_speed_decrease:cup"]),
    ("a closer pass by the apple please", ["obj_distance_decrease:apple"]),
    ("at a slower rate near the bowl", ["obj_speed_decrease:bowl"]),
    # the pair is no change; the request beside it is
    ("slowly but surely, move left", ["y_cart_decrease"]), ("slow but sure, nudge it right", ["y_cart_increase"]),
    ("we're up and running, go left", ["y_cart_decrease"]),
])
def test_the_way_beside_a_near_miss_is_read(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- "back" with the thing it is back from is a distance, never a shift towards the base ----

@pytest.mark.parametrize("line, expected", [
    # a complaint: "too far" is the way, flipped ("it sits back so far away from the bowl" moved further)
    ("it keeps back way too far from the jug", ["obj_distance_decrease:water jug"]),
    ("it sits back so far away from the bowl", ["obj_distance_decrease:bowl"]),
    # a request: back from it is further from it
    ("stay back a little from the apple", ["obj_distance_increase:apple"]),
    ("hold back slightly from the cup", ["obj_distance_increase:cup"]),
])
def test_back_from_a_thing_is_a_distance(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- too little, as much as can be, and descriptions said negated --------------------------

@pytest.mark.parametrize("line, expected", [
    # "hardly", "barely": too little of the word, so more of it (all four went the WRONG way)
    ("it's hardly close to the apple at all", ["obj_distance_decrease:apple"]),
    ("it hardly goes up at all", ["z_cart_increase"]), ("it's barely any higher than before", ["z_cart_increase"]),
    # "could hardly be further": as far as can be, so too far
    ("it could hardly be further from the cup", ["obj_distance_decrease:cup"]),
    ("couldn't be closer to the bowl", ["obj_distance_increase:bowl"]),
    # a negated noun, and restraint, keep their readings
    ("this isn't a race, slow down", ["speed_decrease"]), ("don't hold back, go faster", ["speed_increase"]),
])
def test_too_little_and_as_much_as_can_be(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)   # (or asks where the learned reader reads it otherwise: round 22)


@pytest.mark.parametrize("line", [
    # a complaint that it is not so, or a remark that all is well: ask (all went further or lower)
    "it isn't close to the apple at all", "it's not close to the apple", "it doesn't go near the cup",
    "the arm is not high",
])
def test_a_description_said_negated_asks(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


# --- parts that hide a pause, a return trip or an absent thing ------------------------------

@pytest.mark.parametrize("line, category", [
    ("go left, giving the toaster a wide berth", "object not in the scene"),
    ("a bit lower and hold it for a sec", "pause"), ("stay there for a moment, then go up", "pause"),
    ("higher, keeping it for two seconds over the bowl", "pause"),
    ("go right and then back again", "after goal"), ("go up there and back", "after goal"),
])
def test_a_hidden_unsupported_part_refuses_the_line(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith(category) for u in r.unsupported), r.explain()


# --- near misses: the speaker's own state, and comparatives hyphenated into a word -----------

@pytest.mark.parametrize("line", [
    "we're down to the last bit of time", "i'm low on coffee", "i'm fed up", "the higher-ups will love this",
])
def test_the_speakers_state_and_hyphenated_words_move_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    ("we're too close to the cup", ["obj_distance_increase:cup"]),
    ("i'm running short on patience, faster", ["speed_increase"]),
])
def test_we_said_of_the_motion_stays_a_correction(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- "in no hurry": of the motion it is too slow, of the speaker take your time --------------

@pytest.mark.parametrize("line, expected", [
    ("it's in no hurry at all, is it", ["speed_increase"]), ("it's in no rush", ["speed_increase"]),
    ("it's not in a hurry", ["speed_increase"]),  # these three went SLOWER
    ("i'm in no rush, slower", ["speed_decrease"]), ("we're not in any hurry", ["speed_decrease"]),
])
def test_in_no_hurry_goes_by_whose_hurry(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


def test_caution_near_an_object_is_no_closer(matcher, kitchen):
    moves_nothing(matcher.match("err on the side of caution near the jug", kitchen))


# --- a part of a thing named by its side is no direction -------------------------------------

@pytest.mark.parametrize("line", ["it's skimming the top of the jug", "it scrapes the left side of the cup"])
def test_a_part_of_a_thing_by_its_side_moves_no_way(matcher, kitchen, line):
    # both moved the way of the part's name, flipped (lower; right)
    r = matcher.match(line, kitchen)
    assert not [f for f in r.features if f.feature.object is None], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it grazes the bottom of the bowl", ["obj_distance_increase:bowl"]),
    ("it's rubbing the front of the apple", ["obj_distance_increase:apple"]),
    ("move to the left of the cup", ["y_cart_decrease"]),
])
def test_contact_with_a_part_is_contact_and_to_its_side_a_way(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- a part that does something else: a tap, a flip, a twirl, a nod, aiming ------------------

@pytest.mark.parametrize("line, category", [
    ("closer to the jug and give it a tap", "touch"), ("left a bit and flip it over", "orientation"),
    ("faster and do a little twirl", "orientation"), ("slower near the bowl and nod", "task"),
    ("higher and aim at the cup", "orientation"),
])
def test_a_part_that_does_something_else_refuses_the_line(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith(category) for u in r.unsupported), r.explain()


# --- a negation stays with the words it negates when a line is cut between directions -------

@pytest.mark.parametrize("line, expected", [
    ("go left without speeding up", ["y_cart_decrease"]),  # was cut after "without" and sped up
    ("higher without slowing down", ["z_cart_increase"]),
    ("closer to the cup without going lower", ["obj_distance_decrease:cup"]),
])
def test_without_rules_a_change_out(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- a thing placed by an object, a narrow escape, and a stretch named by its place ----------

@pytest.mark.parametrize("line, absent", [("a flower near the cup", "flower"), ("the rack near the jug", "rack")])
def test_a_thing_placed_by_an_object_is_named(matcher, kitchen, line, absent):
    r = matcher.match(line, kitchen)  # both moved closer to the object
    moves_nothing(r)
    assert any(absent in u for u in r.unsupported), r.explain()


@pytest.mark.parametrize("line, expected", [
    ("a close shave by the bowl", ["obj_distance_increase:bowl"]),
    # a stretch of the motion named by its place says where the other part changes
    ("the speed near the apple, slower", ["obj_speed_decrease:apple"]),
    ("the bit near the jug, lower", ["z_cart_decrease"]),
])
def test_narrow_escapes_and_stretches_named_by_a_place(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


def test_a_tight_squeeze_never_goes_closer(matcher, kitchen):
    r = matcher.match("tight squeeze near the cup", kitchen)  # went closer to the cup
    assert "obj_distance_decrease:cup" not in ids(r), r.explain()


# --- "less" after a way word: less of that change, undo some or a smaller step: ask ---------

@pytest.mark.parametrize("line", ["lower it less", "go up a bit less", "move left less", "slow down less near the cup"])
def test_less_after_a_way_word_asks(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))  # all four went the way of the word


@pytest.mark.parametrize("line, expected", [
    ("less to the left", ["y_cart_increase"]), ("lower, less than before", ["z_cart_decrease"]),
])
def test_less_before_a_way_or_in_a_comparison_keeps_its_reading(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- a distance word cut off from its object still counts for all or nothing ---------------

@pytest.mark.parametrize("line", [
    "back away slowly from the cup", "move away slowly from the bowl", "pull away quickly from the apple",
])
def test_a_distance_cut_from_its_object_is_not_dropped(matcher, kitchen, line):
    r = matcher.match(line, kitchen)  # all of them changed only the speed near the object
    moves_nothing(r)
    assert r.reason == "unclear_part", r.explain()


def test_a_word_of_manner_with_the_distance_is_how_it_moves(matcher, kitchen):
    """Round 13: "gently" beside a move is how the move should look, not a speed change (set 13's authors:
    "gently drift to the left" is left only; `similes.drop_manner`). The distance is kept, said in the notes."""
    r = matcher.match("edge away gently from the jug", kitchen)
    assert not r.needs_clarification and [f.feature.id for f in r.features] == ["obj_distance_increase:water jug"]
    assert any("left out 'gently'" in n for n in r.notes), r.notes


# --- a launch cheered with a laugh is no request ("lift off!" alone is up: reportset) -------

@pytest.mark.parametrize("line", ["we have lift-off, great run", "blast off! wow, nice", "lift off lol, good one"])
def test_a_cheered_launchmoves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_lift_off_alone_stays_up(matcher, kitchen):
    assert ids(matcher.match("lift off!", kitchen)) == ["z_cart_increase"]
