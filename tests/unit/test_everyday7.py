"""Issue 14, seventh round (everyday): classes of clear in-scope everyday wording that the policy
asked about or refused. Each class is tested with wordings written for this round that are in no
data file (each was seen failing before its fix), plus lines of the same shape that must keep
asking or stay refused. Real model, real matcher."""

from __future__ import annotations

import pytest

from extract_chat.language.jargon import read_jargon
from tests.conftest import ids, line_scene

# --- a technician's nouns: the feed, the traverse, the standoff; "plus z" -----------------------
# "bump the feed rate" was refused as bumping a thing, "more standoff at the jug" asked, "up the feed
# rate a bit" moved the path UP and "feed rate down please" DOWN (a wrong feature: the height word's
# object was a speed the lexicon did not know). The trade nouns are renamed to the plain ones once
# (`language.jargon`), so every reader of "the speed" and "the clearance" reads them.


@pytest.mark.parametrize("line, expected", [
    ("increase the standoff from the cup", "obj_distance_increase:cup"),
    ("less standoff to the bowl", "obj_distance_decrease:bowl"),
    ("bigger standoff around the water jug please", "obj_distance_increase:water jug"),
    ("cut the standoff at the apple", "obj_distance_decrease:apple"),
    ("up the feed rate a bit", "speed_increase"),
    ("drop the feed a touch", "speed_decrease"),
    ("raise the feed", "speed_increase"),
    ("feed rate down please", "speed_decrease"),
    ("ease the feed rate", "speed_decrease"),
    ("run it hotter", "speed_increase"),
    ("offset the path in minus z", "z_cart_decrease"),
    ("shift everything plus y a bit", "y_cart_increase"),
    ("up the speed a bit", "speed_increase"),   # plain English with the same shape had moved UP
])
def test_trade_nouns_are_read_as_the_plain_ones(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "feed the cat later",        # a verb with its object
    "the standoff is fine",      # a part said fine
    "what is the feed rate",     # a question
])
def test_trade_nouns_ask_for_nothing_by_themselves(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


def test_feed_is_the_feeding_in_a_pack_with_bites():
    """"reduce the feed" in the feeding task may be less food: only "feed rate" is renamed there."""
    assert read_jargon("reduce the feed", bites=True) == ("reduce the feed", None)
    assert read_jargon("reduce the feed rate", bites=True)[0] == "reduce the speed"
    assert read_jargon("feed her slower")[1] is None
    assert read_jargon("back the feed off")[0] == "back the speed off"


# --- polite "if" wrappers: the wish after its "if", a question of minding, "if poss" ---------------
# "if it could come back a bit toward the robot, that'd be ideal", "would you mind terribly if it came
# a bit further left" and "I'd be ever so grateful if it hurried" were refused as conditions. An "if"
# is a wish when praise or thanks is all that follows its clause, when it is a modal clause alone ("if
# it could go a touch higher"), or after "would you mind"; the wished modal reads as "please", so a
# wished contact ("it would be nice if it could nudge the cup") is refused as the contact it asks.


@pytest.mark.parametrize("line, expected", [
    ("if it could go a touch higher, that would be grand", "z_cart_increase"),
    ("would you mind awfully if it slowed down a little", "speed_decrease"),  # "slowed down" had moved DOWN
    ("I'd be ever so thankful if it kept further from the bowl", "obj_distance_increase:bowl"),
    ("move it right a bit if poss", "y_cart_increase"),
    ("if it could hurry up a bit, that'd be great", "speed_increase"),
    ("if the arm could stay clear of the cup, that would be perfect", "obj_distance_increase:cup"),
    ("do you mind if it goes a little slower", "speed_decrease"),
    ("if it would just go a tad more to the left, cheers", "y_cart_decrease"),
    ("shift it rightish a touch", "y_cart_increase"),
])
def test_a_polite_if_is_a_request(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "if it gets near the cup, slow down",
    "if the bowl moves, go higher",
    "slow down if it's close to the bowl",
    "if it reaches the jug, that would be bad",
    "if it hits the cup slow down",
    "if it could hit the cup",                       # a wished contact: refused, never "further"
    "it would be nice if it could nudge the cup",
    "if the arm could knock the bowl over, great",
])
def test_a_condition_or_a_wished_contact_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- a near collision said with any verb ---------------------------------------------------------
# "it nearly took the cup out", "fr it almost yeeted the cup", "it nearly clobbers the rapid charger"
# and "it's practically scraping the paint can" asked: each verb was missing from the contact list,
# and no list holds them all. "nearly" / "almost" / "practically" before any verb of doing and a thing
# is a near miss of that thing: further. Not a verb of arriving, stopping or passing ("it nearly
# reached the cup" may be too far), nor a place ("it's almost at the bowl").


@pytest.mark.parametrize("line, expected", [
    ("the arm almost took out the apple", "obj_distance_increase:apple"),
    ("it practically flattened the cup", "obj_distance_increase:cup"),
    ("it very nearly toppled the water jug", "obj_distance_increase:water jug"),
    ("nearly clipped the apple again", "obj_distance_increase:apple"),
    ("it just about bashed into the cup", "obj_distance_increase:cup"),
    ("it very nearly smacked the jug", "obj_distance_increase:water jug"),
])
def test_a_near_collision_with_any_verb_is_further(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "it nearly reached the cup",
    "it almost got to the apple",
    "it's almost at the bowl",
    "it nearly stopped at the cup",
    "it nearly passed the bowl",
    "it almost made it to the apple",
])
def test_nearly_arriving_is_no_near_collision(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not any(f.feature.id.startswith("obj_distance_increase") for f in r.features), r.explain()


# --- too much room, room said too big or too small, and the motion short of a thing ----------------
# "it gives the water jug a ridiculously wide berth, it can go nearer" went FURTHER (the berth is the
# wish's word), "it gives the water jug way too much room" asked, and "it pulls up a bit short of her
# mouth, she has to lean in" moved DOWN. Words of excess before a room word are a complaint: closer;
# a size alone is the wish ("plenty of room around the bowl"); the motion described short of a thing
# is too far from it (the order "stop short of the cup" is a stop, and asks).


@pytest.mark.parametrize("line, expected", [
    ("it leaves far too much space around the cup", "obj_distance_decrease:cup"),
    ("it keeps way too much distance from the bowl", "obj_distance_decrease:bowl"),
    ("too much room around the apple", "obj_distance_decrease:apple"),
    ("it swings a silly wide berth round the water jug", "obj_distance_decrease:water jug"),
    ("the gap to the cup is way too big", "obj_distance_decrease:cup"),
    ("the gap to the apple is too small", "obj_distance_increase:apple"),
    ("it stops short of the apple", "obj_distance_decrease:apple"),
    ("it falls a bit short of the bowl", "obj_distance_decrease:bowl"),
    ("don't give the apple too much room", "obj_distance_decrease:apple"),
    ("plenty of room around the bowl please", "obj_distance_increase:bowl"),
    ("not enough room around the bowl", "obj_distance_increase:bowl"),
])
def test_room_said_too_much_or_too_little(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "is there too much room around the apple?",
    "stop short of the cup",
    "stop just short of the bowl",
])
def test_a_question_of_room_or_a_stop_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


FEEDING = (("bowl", (0.0, 0.1, 0.03)), ("mouth", (0.2, -0.1, 0.3)))


@pytest.mark.parametrize("line", [
    "he keeps leaning forward to get the food, bring it nearer his mouth",
    "it doesn't quite reach her mouth",
    "there's way too much space between the spoon and her mouth",
])
def test_the_person_fed_stretching_for_the_spoon_is_closer(matcher, line):
    r = matcher.match(line, line_scene(FEEDING))
    assert ids(r) == ["obj_distance_decrease:mouth"], r.explain()


# --- complaints said as a question, pedal and size words, a surface cleared by a hair -------------
# "is there a reason it's hugging the jug?" was refused as a question, "what's with it racing past the
# jug?" went FASTER (its "what's with" read as a request), "the pace is too much, bring it down" moved
# the path DOWN, "not so heavy on the gas", "it's sitting too tall in the air" and "it barely clears the
# tabletop" were out of scope. A reason asked for what the motion does, and "what's with it ...", frame
# a description (the problem); the speed said too much and a heavy foot are slower; "tall" judged of
# the motion is height (not "the tower is tall"); a surface cleared by a hair is too low.


@pytest.mark.parametrize("line, expected", [
    ("is there a reason it's crowding the bowl?", "obj_distance_increase:bowl"),
    ("any reason it hugs the apple so tightly?", "obj_distance_increase:apple"),
    ("what's with it racing past the jug?", "obj_speed_decrease:water jug"),
    ("could it not crowd the cup so much", "obj_distance_increase:cup"),
    ("the pace is too much, bring it down", "speed_decrease"),
    ("a bit heavy on the gas there", "speed_decrease"),
    ("don't be so heavy on the throttle", "speed_decrease"),
    ("it's riding too tall over the table", "z_cart_decrease"),
    ("the arm sits way too tall", "z_cart_decrease"),
    ("it only just clears the table", "z_cart_increase"),
    ("the tower is tall, so lower please", "z_cart_decrease"),
    ("it's a tall order, but go faster", "speed_increase"),
    ("take things real easy near the cup", "obj_speed_decrease:cup"),   # "take it nice and easy" was out of scope
])
def test_complaints_asked_or_said_with_pedal_and_size_words(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", [
    "is there a reason for the speed?",   # a reason for a thing: a question
    "don't ease off the gas",             # a negated pedal idiom of less: unsure
    "it barely clears the bowl",          # over it or beside it: asks
    "don't take it easy",                 # a negated idiom: unsure
])
def test_a_question_or_an_unsure_pedal_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()
