"""Issue 14, eighth round (place8): clear in-scope PLACE and DISTANCE lines that the policy asked
about or refused. Each class is tested with wordings written for this round that are in no data
file (each was seen failing before its fix), and lines of the same shape that must keep asking or
stay refused. Real model, real matcher."""

from __future__ import annotations

import pytest

from extract_chat.language.notation import read_axis_words
from tests.conftest import ids, judged

# --- a technician's verbs and sign words on an axis letter ------------------------------------------
# "bump the z up a little" was refused as a contact, "drop the z height a touch" as putting something
# down, "z plus a little" and "offset it negative in z" as out of scope, "increase x a bit" asked: the
# lexicon reads neither a verb of amount on a letter nor a sign word after it (`notation.read_axis_words`).


@pytest.mark.parametrize("line, expected", [
    ("nudge the z up a hair", "z_cart_increase"),
    ("lower the z a little please", "z_cart_decrease"),
    ("bump x up a bit", "x_cart_increase"),
    ("decrease y a little", "y_cart_decrease"),
    ("increase the y value a touch", "y_cart_increase"),
    ("shift it positive in x", "x_cart_increase"),
    ("move it negative along y", "y_cart_decrease"),
    ("x minus a bit", "x_cart_decrease"),
    ("more z please", "z_cart_increase"),
    ("the z is a bit low, raise it", "z_cart_increase"),
    ("knock the z down a notch", "z_cart_decrease"),
    ("reduce the z height slightly", "z_cart_decrease"),
    ("add 2 cm to z", "z_cart_increase"),
    ("take a bit off the z height", "z_cart_decrease"),
    ("bring x down", "x_cart_decrease"),   # a letter's value, not a height (it moved DOWN)
])
def test_a_verb_or_sign_word_on_an_axis_letter_says_the_way(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "the x factor is missing",
    "from a to z it was fine",
    "thanks x",
    "the x and y look fine",
    "raise the z down",          # a verb and a sign word that disagree
    "the z is fine",
    "what is the z value now",
    "it's 2 x 3 cm",
])
def test_a_letter_that_is_no_axis_or_no_way_moves_nothing(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)


def test_axis_words_leave_other_lines_as_typed():
    assert read_axis_words("2x faster") == ("2x faster", None)
    assert read_axis_words("y is it so slow") == ("y is it so slow", None)
    assert read_axis_words("raise the z down")[1] is None
    assert read_axis_words("drop the z height a touch")[0] == "go down a touch"


# --- a place told as a picture: the surface by any name, the high places, "out front", the robot -------
# "it sails over the bench too high" and "sit a fair bit lower over the desk" were refused (the bench and
# the desk are no objects of the scene), "its floating up near the ceiling" too, "its practically kissing
# the table" asked, "too far out front" disagreed with itself, "could it hover a touch further above
# everything" was out of scope, "it stays too close to the robot" read nothing.


@pytest.mark.parametrize("line, expected", [
    ("its practically touching the ceiling", "z_cart_decrease"),
    ("it skims over the desk too low", "z_cart_increase"),
    ("it could pass a bit higher over the counter", "z_cart_increase"),
    ("it brushes the desk on the way", "z_cart_increase"),
    ("it's practically scraping the worktop", "z_cart_increase"),
    ("it keeps touching the table", "z_cart_increase"),
    ("it should be well above the bench", "z_cart_increase"),
    ("can it go up towards the ceiling a bit", "z_cart_increase"),
    ("it's hugging the robot too much, push it out further", "x_cart_increase"),
    ("it's a bit too close to the robot", "x_cart_increase"),
    ("hug the robot base a bit more", "x_cart_decrease"),
    ("could it go a little further above the objects", "z_cart_increase"),
    ("it should sit a bit further below where it is", "z_cart_decrease"),
])
def test_a_place_told_as_a_picture_says_the_way(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "closer to the workbench",        # the aim of a distance: an absent object, asked about
    "put it on the desk",
    "the desk lamp is too bright",
    "the moon is full tonight",
    "the roof is leaking again",
    "the ceiling light is flickering",
    "i put my coffee on the counter",
    "it's nowhere near the ceiling",
    "touch the table with the tip",
])
def test_surfaces_and_high_places_alone_move_nothing(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)


# --- what a complaint about the room around a thing wants -------------------------------------------
# "it gives the bowl a huge wide margin for no reason" and "don't give the toast rack such a wide berth"
# disagreed with themselves, "its giving the cup a wide berth for no reason" moved FURTHER, "the big
# distance from apple, is not necessary" asked, "the drill press is miles from the path" read "miles
# from" as the wish, "more gap next to the apple" read its "next to" as a nearness, "nearly a collision
# with the cup" and "the apple gets buzzed every pass" read nothing, "the egg timer's gonna go flying,
# ease off it" read two speeds (`language.room_talk`, `polarity`).


@pytest.mark.parametrize("line, expected", [
    ("it leaves the jug a massive gap for no reason, get closer", "obj_distance_decrease:water jug"),
    ("there's no need for such a big margin around the cup", "obj_distance_decrease:cup"),
    ("stop giving the apple so much room", "obj_distance_decrease:apple"),
    ("the big distance from the cup is not needed", "obj_distance_decrease:cup"),
    ("the bowl is miles away from it, bring it nearer", "obj_distance_decrease:bowl"),
    ("a bit more space beside the cup please", "obj_distance_increase:cup"),
    ("extra clearance near the jug", "obj_distance_increase:water jug"),
    ("nearly a collision with the jug there", "obj_distance_increase:water jug"),
    ("the cup gets skimmed every time", "obj_distance_increase:cup"),
    ("the apple's going to go flying, back off it", "obj_distance_increase:apple"),
    ("give the bowl such a wide berth, it's fragile", "obj_distance_increase:bowl"),  # the wish, no excess judged
])
def test_a_complaint_about_room_says_which_way(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "the room is fine for no reason",
    "the cup is miles better now",
    "the bowl is far from perfect",
    "the jug is miles away, thank god",
    "the gap to the jug is not necessary to change",
])
def test_room_words_that_judge_nothing_move_nothing(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)


def test_room_talk_reads_only_judged_room():
    from extract_chat.language.room_talk import read_room_talk

    names = ["cup", "bowl"]
    assert read_room_talk("give the cup a huge berth", names) == ("give the cup a huge berth", None)
    assert read_room_talk("it gives the cup a wide berth for no reason", names)[0] == "it gives the cup too much berth"
    assert read_room_talk("ease off the bowl", names)[0] == "back off the bowl"
    assert read_room_talk("ease off a bit", names)[1] is None


# --- a drift said, then the way back; a side from a person's words ------------------------------------
# "bring it back across to the left" read its "back" as a depth (asked), "it's creeping too far to the
# right" read "creeping" as a speed, "the spoon's veering off to her right" was no description of the
# motion (its "'s"), so its "right" was the wish and the line disagreed with itself.


@pytest.mark.parametrize("line, expected", [
    ("it's creeping too far to the right, bring it back over to the left", "y_cart_decrease"),
    ("it drifts over to the left, bring it back to the right", "y_cart_increase"),
    ("the spoon's veering off to the left, shift it right a touch", "y_cart_increase"),
    ("it creeps over to the right every time, nudge it left", "y_cart_decrease"),
])
def test_a_drift_then_the_way_back_is_the_way_back(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


# --- terse notes, a small move's verbs, wishes said with praise -------------------------------------
# "further fwd" was out of scope, "scootch it left" was read as "smooth" (a shape, refused), "if it were
# a smidge further left that would be perfect" read "left that" as the past of "leave", "would be ace if
# it came a bit nearer" was a condition (its praise word unknown).


@pytest.mark.parametrize("line, expected", [
    ("a bit more fwd", "x_cart_increase"),
    ("bit further bwd", "x_cart_decrease"),
    ("scootch it up a bit", "z_cart_increase"),
    ("scooched a bit right", "y_cart_increase"),
    ("would be ace if it came a bit nearer the bowl", "obj_distance_decrease:bowl"),
    ("that'd be bang on if it sat a bit lower", "z_cart_decrease"),
    ("if it were a little further right that would be great", "y_cart_increase"),
    ("it would be a big help if it went a touch further from the cup", "obj_distance_increase:cup"),
])
def test_terse_notes_and_wishes_say_the_way(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "it would be dangerous if it went closer to the cup",   # a warning, no wish: a condition
    "it'd be bad if it got nearer the bowl",
    "would be a disaster if it went lower",
    "fwd this to my boss",
])
def test_conditions_that_are_no_wish_move_nothing(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)


# --- two objects that share one change; the robot as the place ---------------------------------------
# "further from the cup and the bowl" asked ("the bowl" named an object but no way); "pull it in towards
# the robot and lower it a bit" asked (the robot-relative part scored under the part floor), and "reel
# it in toward the robot" reads "back" only as a verb's particle: it must never do the other half alone.


@pytest.mark.parametrize("line, expected", [
    ("closer to the bowl and the water jug", ["obj_distance_decrease:bowl", "obj_distance_decrease:water jug"]),
    ("keep away from the apple and the cup", ["obj_distance_increase:apple", "obj_distance_increase:cup"]),
    ("slower near the cup and the jug", ["obj_speed_decrease:cup", "obj_speed_decrease:water jug"]),
    ("further from the cup and faster", ["obj_distance_increase:cup", "speed_increase"]),
    ("pull it in towards the robot and lower it a bit", ["x_cart_decrease", "z_cart_decrease"]),
    ("move it towards the robot and lower it", ["x_cart_decrease", "z_cart_decrease"]),
    ("draw it back in towards the robot", ["x_cart_decrease"]),
    ("reel it back", ["x_cart_decrease"]),
])
def test_shared_changes_and_places_by_the_robot(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", [
    "stay away from both the cup and the bowl",   # one line about two objects (tuning data: asks)
    "stay between the cup and the bowl",
    "further from the cup or the bowl",
    "away from the cup and the mug",               # the mug is no object of the scene
])
def test_two_objects_without_a_shared_change_move_nothing(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)


def test_a_place_by_the_robot_is_never_dropped_from_a_compound(matcher, kitchen):
    """Said as "back", "reel it in toward the robot" was a verb's particle, and the drop was done alone."""
    r = matcher.match("reel it in toward the robot and drop it a touch", kitchen)
    assert ids(r) in ([], ["x_cart_decrease", "z_cart_decrease"]), r.explain()


def test_the_robot_frame_keeps_scene_objects_named_robot():
    from extract_chat.language.robot_frame import read_robot_frame

    assert read_robot_frame("closer to the robot", ["toy robot"]) == ("closer to the robot", None)
    assert read_robot_frame("too close to the robot", ["cup"])[0] == "too far back"
    assert read_robot_frame("keep away from her arm", ["mouth"])[1] is None


# --- the path's shape said with a height; room a thing is left; a quantity of room beside a thing -----
# "the arc is too tall, flatten it down toward the tabletop" was refused as a change of shape, "it's left
# a lot of space by the cup, go nearer" went RIGHT and FURTHER ("left" as a side), "some extra space next
# to the jug" was refused as an absent "extra space".


@pytest.mark.parametrize("line, expected", [
    ("the curve is way too high", "z_cart_decrease"),
    ("the arc is too tall", "z_cart_decrease"),
    ("it has left a huge gap by the bowl, get closer", "obj_distance_decrease:bowl"),
    ("it's left heaps of room by the jug, go in nearer", "obj_distance_decrease:water jug"),
    ("some extra space next to the jug please", "obj_distance_increase:water jug"),
    ("a bit of breathing room beside the cup", "obj_distance_increase:cup"),
    ("it keeps sailing too close to the wind by the bowl", "obj_distance_increase:bowl"),   # "wind" was an absent thing
])
def test_shape_words_with_a_height_and_room_left(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line", [
    "make it arc over the cup",        # a shape: refused
    "curve around the bowl",
    "the extra chair next to the jug",  # a thing that is not in the scene
    "it's playing with fire near the cup",   # a risk, but of speed or of room: asks
    "the wind is strong today",
])
def test_shapes_and_absent_things_stay_refused(matcher, kitchen, line):
    judged(matcher.match(line, kitchen), None)
