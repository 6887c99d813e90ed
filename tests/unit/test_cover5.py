"""Issue 14, fifth round (cover): classes of clear everyday wording the policy asked about,
refused or read on the wrong axis. Each class is tested with wordings written for this round
that are in no data file (every one was seen failing before its fix), plus lines of the same
shape that must keep asking. Real model, real matcher."""

from __future__ import annotations

import pytest

from tests.conftest import ids

# --- a terse note: an axis label, a separator, then which way ---------------------------------
# "speed: down" was read as the height word "down" (the label was dropped as a colon preface);
# "height: a bit more" asked, since "more" alone names no axis.


@pytest.mark.parametrize("line, expected", [
    ("speed: down", "speed_decrease"),
    ("speed - up a bit", "speed_increase"),
    ("pace: more", "speed_increase"),
    ("tempo = up please", "speed_increase"),
    ("height: a bit more", "z_cart_increase"),
    ("distance to the cup: more", "obj_distance_increase:cup"),
    ("gap from the bowl -> smaller", "obj_distance_decrease:bowl"),
])
def test_a_label_note_is_read_on_the_labels_axis(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
    assert any("label says what to change" in n for n in r.notes)


@pytest.mark.parametrize("line", ["speed: whatever you think", "distance to the mug: more"])
def test_a_label_note_without_a_side_or_on_an_absent_object_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- an exclamative: "how fast it goes" says how the motion IS --------------------------------
# "it scares me how quickly it moves" went faster and "I hate how close it gets to the apple"
# closer: the wrong way. Liked ("I love how fast it goes") it is no request at all.


@pytest.mark.parametrize("line, expected", [
    ("it scares me how quickly it moves", "speed_decrease"),
    ("I'm nervous about how near it gets to the cup", "obj_distance_increase:cup"),
    ("it freaks me out how close it comes to the bowl", "obj_distance_increase:bowl"),
    ("I hate how close it gets to the apple", "obj_distance_increase:apple"),
    ("look how slowly it moves", "speed_increase"),
    ("I'm worried by how quick it is", "speed_decrease"),
    ("I can't believe how high the arm swings", "z_cart_decrease"),
])
def test_an_exclamative_complaint_is_read_the_other_way(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["I love how fast it goes", "amazing how close it gets to the cup",
                                  "how fast can it go?"])
def test_an_exclamative_that_likes_the_motion_or_a_question_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, r.explain()


# --- the watcher bored, sleepy or impatient wants it faster ------------------------------------


@pytest.mark.parametrize("line", ["I'm getting impatient", "this is boring to watch", "I'm nodding off here",
                                  "I'm falling asleep over here", "so boring near the bowl"])
def test_a_bored_watcher_wants_it_faster(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert [i.split(":")[0] for i in ids(r)] in (["speed_increase"], ["obj_speed_increase"]), r.explain()


@pytest.mark.parametrize("line", ["it's not boring at all", "I'm bored, tell me a joke", "the weather is boring"])
def test_boredom_about_something_else_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- a wish frame with adverbs or a feeling is no condition ------------------------------------
# "I'd really like it if it went higher" was refused as a condition ("if"): the frame only
# knew "I'd like it if" with nothing inside it.


@pytest.mark.parametrize("line, expected", [
    ("I'd really like it if it went higher", "z_cart_increase"),
    ("I would much prefer it if you stayed further from the bowl", "obj_distance_increase:bowl"),
    ("I'd honestly love it if it kept away from the apple", "obj_distance_increase:apple"),
    ("we would very much appreciate it if it went left", "y_cart_decrease"),
    ("I'd be happy if it stayed a bit further from the jug", "obj_distance_increase:water jug"),
])
def test_a_wish_with_adverbs_is_a_request(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["go higher if the cup is close", "I'd like it higher if it passes the bowl",
                                  "I'd really like it slower whenever it nears the cup"])
def test_a_real_condition_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


# --- a part of a scene object is that object ----------------------------------------------------
# "it nearly clips the handle of the cup" was refused: "handle" is no object of the scene.
# "too close to the left edge of the bowl" moved RIGHT: the side named the part, not a way.


@pytest.mark.parametrize("line, expected", [
    ("it nearly clips the handle of the cup", "obj_distance_increase:cup"),
    ("it scrapes past the lid of the water jug, give it room", "obj_distance_increase:water jug"),
    ("stay off the stem of the apple", "obj_distance_increase:apple"),
    ("too close to the left edge of the bowl", "obj_distance_increase:bowl"),
    ("it brushes the top rim of the cup", "obj_distance_increase:cup"),
])
def test_a_part_of_a_scene_object_is_the_object(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["further from the handle of the mug", "keep away from the rim of the vase",
                                  "grab the handle of the cup"])
def test_a_part_of_an_absent_object_or_a_grasp_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


# --- car pedals are no objects to hit -----------------------------------------------------------
# "hit the gas past the apple" was refused as hitting a thing on purpose.


@pytest.mark.parametrize("line, expected", [
    ("hit the gas past the apple", "obj_speed_increase:apple"),
    ("hit the brakes near the cup", "obj_speed_decrease:cup"),
    ("ok now hit the gas", "speed_increase"),
])
def test_a_pedal_idiom_with_a_contact_verb_is_speed(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["hit the cup", "just brush the bowl"])
def test_hitting_a_scene_object_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


# --- a neighbouring key in a short object name ---------------------------------------------------
# "closer to the cyp" was refused ("cyp" is no object of this scene).


@pytest.mark.parametrize("typed, meant", [
    ("closer to the cyp", "closer to the cup"),
    ("away from the jhg", "away from the jug"),
    ("keep clear of the cuo", "keep clear of the cup"),
])
def test_a_neighbouring_key_in_a_short_name_is_the_name(typed, meant):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, ["cup", "bowl", "water jug", "apple"])[0] == meant


@pytest.mark.parametrize("typed", ["further from the cop", "slower near the jig", "stay away from the mug",
                                   "near the cap", "go mow"])
def test_real_short_words_stay_themselves(typed):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, ["cup", "bowl", "water jug", "apple"]) == (typed, ())


def test_a_neighbouring_key_slip_in_a_name_is_acted_on(matcher, kitchen):
    r = matcher.match("closer to the cyp", kitchen)
    assert ids(r) == ["obj_distance_decrease:cup"], r.explain()


# --- how it was before: a past state asks, a comparison with before complains ------------------------
# "it was quicker yesterday" went SLOWER (the past frame read as a complaint). main (safety5) decided
# that a past state with "last time" may be the wish or the problem, so it asks; the same now holds
# for "yesterday", "this morning", "a minute ago". A comparison ("lower than before") or "too" still
# complains.


@pytest.mark.parametrize("line", ["it was quicker yesterday", "it stayed further from the bowl this morning",
                                  "a minute ago it was nearer the apple"])
def test_a_past_state_with_a_time_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it dipped lower than before", "z_cart_increase"),
    ("it went higher than last time", "z_cart_decrease"),
    ("it was too fast yesterday", "speed_decrease"),
])
def test_a_comparison_with_before_complains(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- separable phrasal verbs: the object between verb and particle --------------------------------
# "back it off from the cup" moved back, "pep things up near the jug" up, "ease it off near the
# bowl" closer.


@pytest.mark.parametrize("line, expected", [
    ("back it off from the cup", "obj_distance_increase:cup"),
    ("liven it up", "speed_increase"),
    ("pep things up near the jug", "obj_speed_increase:water jug"),
    ("rev it up a bit", "speed_increase"),
    ("ease it off near the bowl", "obj_speed_decrease:bowl"),
])
def test_a_separated_phrasal_verb_keeps_its_meaning(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- speed adjectives the lexicon lacked ---------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("less hasty", "speed_decrease"),
    ("it's so frantic", "speed_decrease"),
    ("it's a bit poky", "speed_increase"),
    ("way too lethargic", "speed_increase"),
    ("it plods along", "speed_increase"),
])
def test_speed_adjectives_are_speed(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- crowding a thing as one crowds a person ------------------------------------------------------
# "it's breathing down the cup's neck" moved UP, "all up in the apple's business" DOWN.


@pytest.mark.parametrize("line, expected", [
    ("it's breathing down the cup's neck", "obj_distance_increase:cup"),
    ("it's all up in the apple's business", "obj_distance_increase:apple"),
    ("it's in the bowl's face", "obj_distance_increase:bowl"),
    ("it's hogging the space near the bowl", "obj_distance_increase:bowl"),
    ("it invades the jug's personal bubble", "obj_distance_increase:water jug"),
    # the height idioms stay height
    ("up in the air near the cup", "z_cart_increase"),
    ("it's up in the clouds", "z_cart_decrease"),
])
def test_crowding_idioms_are_distance(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- idioms of time in the past tense --------------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("that took ages", "speed_increase"),
    ("it took forever past the apple", "obj_speed_increase:apple"),
])
def test_a_slowness_idiom_in_the_past_tense_is_faster(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- "nobody" and "no one" negate like "not" ------------------------------------------------------
# "nobody said it had to be this slow" went SLOWER.


@pytest.mark.parametrize("line, expected", [
    ("nobody said it had to be this slow", "speed_increase"),
    ("no one wants it that close to the cup", "obj_distance_increase:cup"),
    ("nobody asked it to go this fast", "speed_decrease"),
])
def test_nobody_negates(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- the motion as someone watches it is described, and feelings are no motion words ----------------
# "I'm on edge watching it whip past the bowl" went FASTER there; "it gives me the creeps how near
# it goes to the apple" slowed down near it ("creeps").


@pytest.mark.parametrize("line, expected", [
    ("I'm on edge watching it whip past the bowl", "obj_speed_decrease:bowl"),
    ("it gives me the creeps how near it goes to the apple", "obj_distance_increase:apple"),
    ("I saw it drop so low near the cup", "z_cart_increase"),
    ("watching it is like watching paint dry", "speed_increase"),
])
def test_a_watched_motion_is_a_description(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a thing said to need room; height or speed lost or gained; learners' forms -------------------


@pytest.mark.parametrize("line, expected", [
    ("the bowl could use some breathing room", "obj_distance_increase:bowl"),
    ("the apple wants its space", "obj_distance_increase:apple"),
    ("the jug needs more room", "obj_distance_increase:water jug"),
    ("it could stand to lose some height", "z_cart_decrease"),
    ("it should gain a little height", "z_cart_increase"),
    ("it can lose some speed near the cup", "obj_speed_decrease:cup"),
    ("gain some speed", "speed_increase"),
    ("please not so fastly", "speed_decrease"),
    ("lesser speed", "speed_decrease"),
])
def test_room_height_and_speed_said_as_nouns(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- the same change for another object ---------------------------------------------------------------
# "slower near the cup, the bowl too" and "closer to the bowl, same for the apple" asked (a part
# that names an object and no direction); now the first part's change is made there too.


@pytest.mark.parametrize("line, expected", [
    ("keep away from the apple, the jug as well", ["obj_distance_increase:apple", "obj_distance_increase:water jug"]),
    ("slower past the bowl, likewise the cup", ["obj_speed_decrease:bowl", "obj_speed_decrease:cup"]),
    ("closer to the cup, then the same with the apple", ["obj_distance_decrease:cup", "obj_distance_decrease:apple"]),
    ("faster near the jug, and the apple also", ["obj_speed_increase:water jug", "obj_speed_increase:apple"]),
    ("further from the bowl and from the cup too", ["obj_distance_increase:bowl", "obj_distance_increase:cup"]),
])
def test_a_change_said_again_for_another_object_is_made_there_too(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()
    assert any("the same change there" in n for n in r.notes)


def test_the_amount_goes_with_the_repeat(matcher, kitchen):
    r = matcher.match("2 cm further from the cup, the bowl too", kitchen)
    assert ids(r) == ["obj_distance_increase:cup", "obj_distance_increase:bowl"], r.explain()
    assert [f.amount for f in r.features] == [pytest.approx(0.02)] * 2


@pytest.mark.parametrize("line", [
    "further from the cup, and to the jug",  # "to" is not the way of "further from"
    "higher, the bowl too",  # the first change is about no object
    "stay away from both the cup and the bowl",  # one line about two objects, no repeat word
    "further from the cup, and also the mug",  # the mug is no object of this scene
])
def test_no_repeat_is_read_where_the_words_do_not_say_one(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert len(r.features) != 2, r.explain()


# --- verbs of contact and of fast motion the lexicon lacked; a gerund that opens a clause describes ----
# (a desk scene: names of two words, and no cup)

DESK = (("coffee mug", (0.35, 0.05, 0.05)), ("laptop", (0.5, -0.15, 0.02)), ("vase", (0.45, 0.1, 0.12)),
        ("potted plant", (0.4, -0.1, 0.1)))


@pytest.fixture(scope="module")
def desk():
    from tests.conftest import line_scene

    return line_scene(DESK)


@pytest.mark.parametrize("line, expected", [
    ("it almost toppled the vase", "obj_distance_increase:vase"),
    ("it nearly tipped the vase over", "obj_distance_increase:vase"),
    ("it jostles the plant", "obj_distance_increase:potted plant"),
    ("it dinged the laptop", "obj_distance_increase:laptop"),
    ("it's cutting it fine with the vase", "obj_distance_increase:vase"),
    ("it whooshes by the mug", "obj_speed_decrease:coffee mug"),
    ("it careens around the vase", "obj_speed_decrease:vase"),
    ("it buzzes past the laptop", "obj_speed_decrease:laptop"),
])
def test_contact_and_fast_motion_verbs(matcher, desk, line, expected):
    r = matcher.match(line, desk)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["bang on, that's perfect"])
def test_bang_on_is_praise(matcher, desk, line):
    assert not matcher.match(line, desk).features


@pytest.mark.parametrize("line, wrong", [
    # each sped up near the object before: the gerund was read as the wish
    ("speeding past the laptop, slow down", "obj_speed_increase:laptop"),
    ("crawling by the vase again", "obj_speed_decrease:vase"),
    ("whooshing past the plant, ease off", "obj_speed_increase:potted plant"),
])
def test_a_gerund_opening_a_clause_describes_the_motion(matcher, desk, line, wrong):
    r = matcher.match(line, desk)
    assert r.features and wrong not in ids(r), r.explain()
    assert all(f.feature.id.split(":")[0] in ("speed_decrease", "obj_speed_decrease", "speed_increase",
                                               "obj_speed_increase") for f in r.features)
    side = {"obj_speed_increase": +1, "speed_increase": +1, "obj_speed_decrease": -1, "speed_decrease": -1}
    assert len({side[i.split(":")[0]] for i in ids(r)}) == 1, r.explain()  # one way, never both


def test_a_gerund_of_a_wish_stays_a_request(matcher, kitchen):
    r = matcher.match("please going more higher", kitchen)
    assert ids(r) == ["z_cart_increase"], r.explain()


# --- "but not too ..." limits the change before it -------------------------------------------------
# "a bit higher, but not too high" asked ("opposites"): the limit was read as a second request.


@pytest.mark.parametrize("line, expected", [
    ("a bit higher, but not too high", "z_cart_increase"),
    ("closer to the bowl but not too close", "obj_distance_decrease:bowl"),
    ("faster, though not too fast", "speed_increase"),
    ("higher, not too high though", "z_cart_increase"),
    ("go left, but not too far left", "y_cart_decrease"),
])
def test_a_limit_after_a_change_keeps_the_change(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["it's not too slow, go faster", "faster, it is not too fast"])
def test_a_statement_that_it_is_not_too_much_is_no_limit(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


# --- room with its modifiers ---------------------------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("give the jug a touch more elbow room", "obj_distance_increase:water jug"),
    ("leave the bowl some extra wiggle room", "obj_distance_increase:bowl"),
    ("the apple could use a bit of space", "obj_distance_increase:apple"),
    ("some extra clearance around the bowl please", "obj_distance_increase:bowl"),
])
def test_room_with_modifiers_is_distance(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_wiggle_is_still_a_shape(matcher, kitchen):
    r = matcher.match("add a wiggle near the cup", kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


# --- text speak: "2" for "to" ---------------------------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("move 2 the left", "y_cart_decrease"),
    ("closer 2 the cup", "obj_distance_decrease:cup"),
    ("go 2 the right a bit", "y_cart_increase"),
])
def test_a_2_before_the_is_to(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
    assert any("read '2' as 'to'" in n for n in r.notes)


@pytest.mark.parametrize("line, amount", [("up 2 cm", 0.02)])
def test_a_2_with_a_unit_stays_an_amount(matcher, kitchen, line, amount):
    r = matcher.match(line, kitchen)
    assert r.features and r.features[0].amount == pytest.approx(amount), r.explain()


# --- a thing sat on is a thing crowded ------------------------------------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("it sits right on top of the apple", "obj_distance_increase:apple"),
    ("it's perched on the cup", "obj_distance_increase:cup"),
    ("it's parked on the jug", "obj_distance_increase:water jug"),
])
def test_sitting_on_a_thing_is_too_close(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_sitting_on_the_table_is_no_object(matcher, kitchen):
    assert not any(i.startswith("obj_") for i in ids(matcher.match("it sits on the table", kitchen)))


# --- an elliptic why-question, or a question of need, complains -------------------------------------
# "why so close to the cup?" moved CLOSER; "is it really necessary to go this fast?" was refused as
# a question about the motion.


@pytest.mark.parametrize("line, expected", [
    ("why so close to the cup?", "obj_distance_increase:cup"),
    ("why so low over the bowl?", "z_cart_increase"),
    ("how come this slow?", "speed_increase"),
    ("is it really necessary to go this fast?", "speed_decrease"),
    ("do we really need to be so close to the bowl?", "obj_distance_increase:bowl"),
])
def test_a_why_so_or_need_question_complains(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_plain_question_of_need_asks(matcher, kitchen):
    assert not matcher.match("do we need to go higher?", kitchen).features


# --- a speed or height idiom holds a keyword of something unsupported -----------------------------


@pytest.mark.parametrize("line, expected", [
    ("get a wiggle on", "speed_increase"),  # "wiggle" was a shape
    ("shake a leg", "speed_increase"),  # "shake" was a task
    ("drop it down a tad", "z_cart_decrease"),  # "drop it down" was releasing a thing
])
def test_an_idiom_holding_an_unsupported_keyword_is_the_idiom(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["shake the cup", "wiggle near the cup", "drop it down", "smack the apple",
                                  "crank up the speed little by little"])
def test_the_unsupported_request_itself_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


@pytest.mark.parametrize("line, expected", [
    ("look lively", "speed_increase"),
    ("chop-chop", "speed_increase"),
    ("cool your jets", "speed_decrease"),
    ("it's going at a million miles an hour", "speed_decrease"),
    ("this pace is insane", "speed_decrease"),
    ("climb a bit", "z_cart_increase"),
    ("get some altitude", "z_cart_increase"),
])
def test_more_speed_and_height_idioms(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a negated harm suggests -------------------------------------------------------------------------
# "it wouldn't kill it to go faster" went SLOWER ("wouldn't" negated "faster").


@pytest.mark.parametrize("line, expected", [
    ("it wouldn't kill it to go faster", "speed_increase"),
    ("a little less speed wouldn't go amiss", "speed_decrease"),
    ("it won't do any harm to go higher", "z_cart_increase"),
])
def test_a_negated_harm_is_a_suggestion(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- words of force are words of speed ----------------------------------------------------------------
# "softer near the jug" moved CLOSER to it; "less aggressive near the bowl" moved further from it.


@pytest.mark.parametrize("line, expected", [
    ("softer near the jug", "obj_speed_decrease:water jug"),
    ("could it be a bit less aggressive near the bowl?", "obj_speed_decrease:bowl"),
    ("it's too aggressive", "speed_decrease"),
    ("it's a bit violent", "speed_decrease"),
    ("calmer please", "speed_decrease"),
    ("more relaxed pace", "speed_decrease"),
])
def test_words_of_force_are_speed(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_soft_thing_is_no_request(matcher, kitchen):
    assert not matcher.match("the apple is soft", kitchen).features


# --- slowness and speed said as a question, a sight or a blink -------------------------------------


@pytest.mark.parametrize("line, expected", [
    ("is it even moving?", "speed_increase"),
    ("did it fall asleep?", "speed_increase"),
    ("are we there yet?", "speed_increase"),
    ("it's like watching grass grow", "speed_increase"),
    ("I blinked and it was done", "speed_decrease"),
    ("it's over before I can see it", "speed_decrease"),
    ("it's nowhere near the bowl", "obj_distance_decrease:bowl"),
])
def test_slowness_and_speed_said_indirectly(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_plain_question_about_moving_asks(matcher, kitchen):
    assert not matcher.match("is it moving?", kitchen).features


# --- found on a fresh probe written after the fixes above (run once, then fixed) ---------------------
# each went the wrong way or was refused on that first run


@pytest.mark.parametrize("line, expected", [
    ("honestly the speed is glacial", "speed_increase"),  # went slower: the speed as a described subject
    ("the pace feels sluggish today", "speed_increase"),
    ("the cup is feeling crowded", "obj_distance_increase:cup"),  # went closer
    ("it's right up against the jug", "obj_distance_increase:water jug"),  # went right, up and closer
    ("why's it so close to the apple", "obj_distance_increase:apple"),  # went closer: "why's"
    ("is very fast, please less", "speed_decrease"),  # went faster: a copula with no subject
    ("it almost drags on the table", "z_cart_increase"),  # was refused as dragging a thing, then went lower
    ("pick it up a notch, pace-wise", "speed_increase"),  # refused as picking a thing up
    ("it's going like a bat out of hell", "speed_decrease"),
])
def test_fresh_probe_lines(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["pick it up", "pick it up a bit", "the speed is fine", "drag the cup along the table"])
def test_fresh_probe_neighbours_move_nothing(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features


# --- a second fresh probe (40 lines, run once: 80.0% in scope right, one wrong way), then fixed ----------


@pytest.mark.parametrize("line, expected", [
    ("it need go more up", "z_cart_increase"),  # went DOWN: "need" was read as a past tense ("-ed")
    ("it need to be lower", "z_cart_decrease"),
    ("it's a tad overeager", "speed_decrease"),
    ("overeager near the cup", "obj_speed_decrease:cup"),
    ("a little loftier please", "z_cart_increase"),
    ("bowl -- give space", "obj_distance_increase:bowl"),
])
def test_second_probe_lines(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_learner_speed_up_complaint_keeps_its_frame(matcher, kitchen):
    # "speed" ends in "ed": the frame must still read it ("it speed up too much" wants slower)
    assert ids(matcher.match("it speed up too much", kitchen)) == ["speed_decrease"]


# --- enough for harm is too much ----------------------------------------------------------------------
# "it gets near enough to clip the bowl" asked (read as satisfied). (Shyness alone, "it seems a
# little shy near the cup", stays a question: test_scope_classes4 decides so.)


@pytest.mark.parametrize("line, expected", [
    ("it gets near enough to clip the bowl", "obj_distance_increase:bowl"),
    ("it's fast enough to scare me", "speed_decrease"),
])
def test_enough_for_harm(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["a bit hesitant by the apple",  # slow or far: it asks
                                  "it acts shy around the jug",
                                  "that's close enough to the cup, thanks"])  # satisfied
def test_hesitance_and_satisfaction_ask(matcher, kitchen, line):
    assert not matcher.match(line, kitchen).features
