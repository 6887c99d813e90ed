"""Issue 14, ninth round (place9): clear in-scope PLACE and DISTANCE lines the policy asked about.
Each class is tested with wordings written for this round that are in no data file (each was seen
failing before its fix, unless marked as a guard), and lines of the same shape that must keep asking
or stay as they were. Real model, real matcher."""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.language.height_talk import read_height_talk
from extract_chat.language.near_talk import read_near_talk
from tests.conftest import judged, module_strings, tuning_utterances

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def feeding():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(ROOT / "scenes" / "feeding.json")


@pytest.fixture(scope="module")
def feeding_matcher(real_encoder):
    """The feeding pack, as the assistant runs a feeding scene."""
    from extract_chat.features.templates import load_pack
    from extract_chat.language.matcher import Matcher

    return Matcher(real_encoder, load_pack("feeding", overlay=False))

# --- worry about a near collision (`language.near_talk`) ---------------------------------------------
# "it seems to go awfully near that cup, i do worry" and "does it have to go so near the apple?" asked
# (no direction words: "near" after a degree is a place), "oh sure, just skim the apple, why not" was
# refused as a contact, "nearly knocked the jug flying" read "flying" as a speed.


@pytest.mark.parametrize("line, expected", [
    ("the arm passes really near the cup and i'm scared it'll tip", "obj_distance_increase:cup"),
    ("it seems to pass rather near the water jug, that worries me", "obj_distance_increase:water jug"),
    ("it's uncomfortably near the cup", "obj_distance_increase:cup"),
    ("does it need to get that near the bowl?", "obj_distance_increase:bowl"),
    ("must it pass so close to the cup?", "obj_distance_increase:cup"),   # a guard: passed before
    ("it goes terribly close to the bowl, makes me nervous", "obj_distance_increase:bowl"),   # a guard
    ("honestly it gets very close to the apple, i'm a bit worried", "obj_distance_increase:apple"),   # a guard
])
def test_closeness_judged_with_a_worry_is_too_close(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line, expected", [
    ("great, nearly sent the cup flying", "obj_distance_increase:cup"),
    ("oh sure, just bash the bowl, why not", "obj_distance_increase:bowl"),
    ("yeah go on, graze the cup, what could go wrong", "obj_distance_increase:cup"),
    ("sure, clip the apple, be my guest", "obj_distance_increase:apple"),
    ("im afraid it will hit the apple", "obj_distance_increase:apple"),   # a guard: passed before
    ("it's too close to the bowl, i'm worried she knocks it", "obj_distance_increase:bowl"),   # a guard
])
def test_contact_mocked_feared_or_nearly_made_is_further(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line, expected", [
    ("it goes really close to the apple, perfect", None),
    ("it gets really close to the cup, nice", None),
    ("don't worry, it passes very near the apple on purpose", None),
    # (a wrong act on main after scope9 part 2, 'and that's fine' read as a remark and the closeness as a
    # complaint; then refused as "no fine in this scene" after safety9; asked since the lead's review: "fine"
    # is no object)
    ("i'm not worried, it goes really close to the bowl and that's fine", None),
    ("it goes near the cup, which is fine", None),
    ("can it go really close to the apple", "obj_distance_decrease:apple"),
    ("i'm not worried about the cup, it can go closer", "obj_distance_decrease:cup"),
])
def test_closeness_without_a_worry_is_left_as_typed(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected] if expected else None)


@pytest.mark.parametrize("line, expected", [
    # written after the fixes and run once (29 of 30 of that list right; 12 of 30 on main d00c79c)
    ("the arm keeps getting really near the apple and i hate it", "obj_distance_increase:apple"),
    ("yeah sure, bump the bowl, what could possibly go wrong", "obj_distance_increase:bowl"),
    ("nearly sent the apple flying there", "obj_distance_increase:apple"),
    ("it's halfway to the moon, lower", "z_cart_decrease"),
    ("practically scraping the bench the whole time", "z_cart_increase"),
    ("it curves way out past the bowl for no good reason", "obj_distance_decrease:bowl"),
    ("raise the retract plane a touch", "z_cart_increase"),
    ("ok robot you keep going too far left", "y_cart_increase"),
    ("it stays a good way off the bowl and i dont like it", "obj_distance_decrease:bowl"),
    # seen failing after them: a question of need on any verb
    ("must it swing so near the jug?", "obj_distance_increase:water jug"),
    # a guard: a worry beside a closeness asked for with a modal reads nothing
    ("i'm nervous but could it get really near the bowl", "obj_distance_decrease:bowl"),
])
def test_fresh_wordings_after_the_fixes(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


def test_near_talk_reads_only_what_it_claims():
    names = ["cup", "bowl", "water jug", "apple"]
    assert read_near_talk("it passes awfully near the jug", names)[0] == "it's too close to the jug"
    assert read_near_talk("it passes really near the jug", names) == ("it passes really near the jug", None)
    assert read_near_talk("i'm not scared it'll hit the cup", names)[1] is None
    assert read_near_talk("it passes awfully near the vase", names)[1] is None   # no scene object named
    assert read_near_talk("sure, go closer to the cup", names)[1] is None   # a grant, but no contact
    assert read_near_talk("i'm worried, can it go really close to the cup", names)[1] is None   # asked for


# --- the robot addressed by name, typed without a comma (`discourse.strip_discourse`) ------------------


@pytest.mark.parametrize("line, expected", [
    ("ok robot it keeps nearly hitting the bowl please back off", "obj_distance_increase:bowl"),
    ("hey robot you keep going too high", "z_cart_decrease"),
    ("yo robot can you go higher", "z_cart_increase"),
])
def test_the_robot_addressed_by_name_changes_nothing(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


# --- a height told as a picture (`language.height_talk`) -------------------------------------------------
# "way up in the stratosphere as usual" went UP (a high place read as the wish), "sky high again, bring it
# down" and "its way too low, practically dragging on the surface" asked (the picture a part with no way),
# "it hovers miles above everything" was out of scope.


@pytest.mark.parametrize("line, expected", [
    ("way up in the stratosphere as usual", "z_cart_decrease"),
    ("sky high again, bring it down", "z_cart_decrease"),
    ("it hovers miles above everything", "z_cart_decrease"),
    ("up with the birds again i see", "z_cart_decrease"),
    ("its towering over the bowl like a crane", "z_cart_decrease"),
    ("dragging along the table the whole way, lift it", "z_cart_increase"),
    ("it's at ankle height, come on", "z_cart_increase"),
    ("the path is sweeping the floor", "z_cart_increase"),
    ("it's up in the clouds, come down a bit", "z_cart_decrease"),   # a guard: passed before
    ("it's too low, basically skimming the floor", "z_cart_increase"),   # a guard
])
def test_a_height_told_as_a_picture_is_a_complaint(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line, expected", [
    ("take it up into the clouds", "z_cart_increase"),   # an order carries the picture: the wish
    ("can it go up near the ceiling", "z_cart_increase"),
    ("stop dragging on the table", "z_cart_increase"),
    ("it's nowhere near the ceiling", None),
])
def test_a_picture_after_an_order_or_a_denial_is_left_as_typed(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected] if expected else None)


def test_height_talk_reads_only_pictures():
    assert read_height_talk("its hovering way above the jug")[0] == "it's too high above the jug"
    assert read_height_talk("could it hover way above the jug")[1] is None
    assert read_height_talk("it's looming over his face")[1] is None   # over a person: too close, not high
    assert read_height_talk("the floor is wet") == ("the floor is wet", None)


# --- room judged excessive: a hyperbolic measure, a far detour, a detour judged (`language.room_talk`) ----
# "it gives the bowl a mile of space it doesnt need that" and "it swerves miles round the jug for no reason"
# asked, "it makes a massive detour round the cup, no need for that" was refused as a shape.


@pytest.mark.parametrize("line, expected", [
    ("it leaves the cup a mile of room it doesnt need", "obj_distance_decrease:cup"),
    ("it loops miles around the bowl for no reason", "obj_distance_decrease:bowl"),
    ("the arm arcs a mile out round the cup", "obj_distance_decrease:cup"),
    ("it detours way out around the apple, pointless", "obj_distance_decrease:apple"),
    ("it leaves oceans of room round the bowl, it doesnt need it", "obj_distance_decrease:bowl"),
    ("it takes a huge swerve around the bowl for no reason", "obj_distance_decrease:bowl"),
    ("it swings way wide of the jug, no need", "obj_distance_decrease:water jug"),   # a guard: passed before
    ("it goes miles round the apple, wasting time", "obj_distance_decrease:apple"),
])
def test_room_measured_in_hyperbole_or_judged_is_too_much(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


@pytest.mark.parametrize("line, expected", [
    ("it swerves round the jug nicely", None),
    ("swing miles round the jug", None),   # asked for, not said of the arm: it asks (never closer)
    ("make a detour round the cup", None),
])
def test_room_asked_for_or_not_judged_is_left_as_typed(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected] if expected else None)


# --- a technician's heights and paths (`language.jargon`), the arm as a place (`language.robot_frame`),
# words spelt with a digit (`language.texting`) -----------------------------------------------------------
# "raise the traverse height a bit" went FASTER ("traverse" alone is the speed), "offset the whole toolpath
# plus z by a hair" asked, "shove the whole thing a bit further out, away from the arm" asked (only "the
# robot" was a place), "too high m8" asked about the amount "m8".


@pytest.mark.parametrize("line, expected", [
    ("drop the traverse height", "z_cart_decrease"),
    ("lift the clearance plane a little", "z_cart_increase"),
    ("raise the safe height a bit", "z_cart_increase"),
    ("nudge the toolpath up a touch", "z_cart_increase"),
    ("bring the approach height down a touch", "z_cart_decrease"),
    ("shift the tool path left a bit", "y_cart_decrease"),
    ("please run the traverse hotter", "speed_increase"),   # guards: the speed and the room stay themselves
    ("more clearance around the cup", "obj_distance_increase:cup"),
    ("push it further out, away from the arm", "x_cart_increase"),
    ("bring it in closer to the arm", "x_cart_decrease"),
    ("it's too close to the arm, move it out", "x_cart_increase"),
    ("the arm goes too close to the cup", "obj_distance_increase:cup"),   # a guard: the arm as the subject
    ("too low m8", "z_cart_increase"),
    ("bit more left m8", "y_cart_decrease"),
])
def test_machine_words_the_arm_as_a_place_and_digit_words(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


# --- a verb of lingering before a place says where it stays (`polarity`) ----------------------------------
# "could it not hang about so far to the right?" named a speed beside the side and asked; "it loiters too far
# left" went FASTER and left.


@pytest.mark.parametrize("line, expected", [
    ("it hangs around way too high", "z_cart_decrease"),
    ("it loiters too far left", "y_cart_increase"),
    ("why does it linger so low", "z_cart_increase"),
    ("it lingers too far from the cup", "obj_distance_decrease:cup"),
    ("it lingers near the cup", "obj_speed_increase:cup"),   # guards: a place of lingering stays a speed there
    ("stop loitering by the bowl", "obj_speed_increase:bowl"),
])
def test_lingering_before_a_place_is_the_place(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), [expected])


# --- the spoon far from the mouth, the person reaching or leaning back (`language.room_talk`) -------------
# "the spoon stays a long way off his mouth, he has to lean" asked, "she has to lean back, its too close" went
# BACK (the person's lean read as the robot's way).


@pytest.mark.parametrize("line, expected", [
    ("the spoon stays miles from her mouth, she has to lean forward", "obj_distance_decrease:mouth"),
    ("it stops a long way off his mouth", "obj_distance_decrease:mouth"),
    ("he has to stretch to reach the spoon", "obj_distance_decrease:mouth"),
    ("she keeps craning her neck out for the spoon", "obj_distance_decrease:mouth"),
    ("she has to lean back, its too close", "obj_distance_increase:mouth"),
    ("he leans away from the spoon", "obj_distance_increase:mouth"),
    ("stay a long way off his mouth", None),   # asked for, not said of the spoon: it asks
])
def test_the_spoon_far_off_or_the_person_reaching(matcher, feeding, line, expected):
    """On the feeding scene with the manipulation pack (as the dev sets are run)."""
    judged(matcher.match(line, feeding), [expected] if expected else None)


@pytest.mark.parametrize("line", [
    "it stops a long way off his mouth",
    "she has to lean back, its too close",
    "he has to stretch to reach the spoon",
])
def test_in_the_feeding_pack_the_reach_is_refused_never_a_way(feeding_matcher, feeding, line):
    """The feeding pack has no distance: refused, and never read as a way ("lean back" went BACK)."""
    r = feeding_matcher.match(line, feeding)
    judged(r, None)
    assert r.reason == "unsupported", r.explain()


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 20 and len(said) > 1000
    assert not sorted(ours & said)
