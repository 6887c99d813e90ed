"""Issue 14, second round: each rule covers a class of wording, shown with lines that are
in no data file (the tuning lines are in extract_chat/data/scope_tune.jsonl). Real model,
real matcher; every line names what it guards in its test's docstring."""

from __future__ import annotations

import pytest

from extract_chat.language.compound import split_clauses
from extract_chat.language.polarity import read_polarity
from extract_chat.language.speech_acts import is_description, is_question, strip_opener
from extract_chat.language.typos import correct_typos
from extract_chat.language.unsupported import absent_objects, find_unsupported
from tests.conftest import KITCHEN, ids, line_scene

NAMES = [n for n, _ in KITCHEN]


def _signs(text, names=NAMES):
    return {a: e.sign for a, e in read_polarity(text, names).items()}


# --- stretched words (frustrated typing) --------------------------------------------

@pytest.mark.parametrize("typed, meant", [
    ("soooo slow", "so slow"), ("waaaay too fast", "way too fast"), ("lowerrrr", "lower"),
    ("tooooo close to the cup", "too close to the cup"), ("fasterrr!!", "faster!!"), ("leeeeft", "left"),
])
def test_a_stretched_word_is_read_as_the_word(typed, meant):
    assert correct_typos(typed, NAMES)[0] == meant


@pytest.mark.parametrize("line, expected", [
    ("soooo slow", "speed_increase"), ("waaaay too fast", "speed_decrease"),
    ("tooooo close to the cup", "obj_distance_increase:cup"), ("a biiit higher", "z_cart_increase"),
])
def test_stretched_complaints_keep_their_direction(matcher, kitchen, line, expected):
    """"sooo slow" read as "slow" was applied the wrong way (slower)."""
    assert ids(matcher.match(line, kitchen)) == [expected]


# --- a description frame followed by what it should do ----------------------------

@pytest.mark.parametrize("line, axis, sign", [
    ("it's meant to be higher", "vertical", +1), ("you were supposed to go right", "lateral", +1),
    ("it's going to have to go lower", "vertical", -1), ("you're expected to keep further from the bowl", "distance", +1),
    ("I wish it went more to the left", "lateral", -1), ("it'd be great if it moved faster", "speed", +1),
    # the frame alone still flips: it describes the problem
    ("it's way up high", "vertical", -1), ("it went left", "lateral", +1), ("it whizzed past the bowl", "speed", -1),
])
def test_a_frame_flips_what_it_describes_not_what_it_expects(line, axis, sign):
    assert _signs(line).get(axis) == sign, _signs(line)


@pytest.mark.parametrize("line, expected", [
    ("you were supposed to go right", "y_cart_increase"), ("it's meant to be higher", "z_cart_increase"),
    ("it'd be great if it moved faster", "speed_increase"),
])
def test_what_it_should_do_is_applied_that_way(matcher, kitchen, line, expected):
    """Read as descriptions, each of these was applied the wrong way."""
    assert ids(matcher.match(line, kitchen)) == [expected]


# --- openers, questions and descriptions are not requests -----------------------------

@pytest.mark.parametrize("line, rest", [
    ("right, so a bit lower please", "so a bit lower please"), ("okay right, slower", "slower"),
    ("right then, further from the bowl", "then, further from the bowl"),
])
def test_an_opening_right_that_means_ok_is_dropped(line, rest):
    text, note, ambiguous = strip_opener(line)
    assert text == rest and note and not ambiguous


def test_an_opening_right_that_may_be_a_direction_asks(matcher, kitchen):
    r = matcher.match("right, a bit faster", kitchen)
    assert r.needs_clarification and not r.features and r.reason == "unclear_part"
    assert ids(matcher.match("right, now a bit faster", kitchen)) == ["speed_increase"]
    assert ids(matcher.match("right, more right", kitchen)) == ["y_cart_increase"]


@pytest.mark.parametrize("line", [
    "is it going too fast?", "how close to the bowl does it get?", "did it touch the apple?",
    "are we higher than the jug?", "what's the speed right now?", "so, does it go left of the cup?",
])
def test_a_question_about_the_motion_moves_nothing(matcher, kitchen, line):
    assert is_question(line)
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features and r.out_of_scope
    assert any("question" in n for n in r.notes)


@pytest.mark.parametrize("line, expected", [
    ("is it possible to stay further from the jug?", "obj_distance_increase:water jug"),
    ("what about a little slower?", "speed_decrease"), ("can you move it lower?", "z_cart_decrease"),
    ("is there any way to go more to the left?", "y_cart_decrease"),
])
def test_a_question_that_is_a_request_still_acts(matcher, kitchen, line, expected):
    assert not is_question(line)
    assert ids(matcher.match(line, kitchen)) == [expected]


@pytest.mark.parametrize("line", ["the apple is behind the bowl", "the water jug is over there", "the cup is right here"])
def test_a_description_of_the_scene_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features


def test_a_complaint_said_about_an_object_is_still_a_correction(matcher, kitchen):
    assert not is_description("the object is too close")
    assert ids(matcher.match("the bowl is way too close", kitchen)) == ["obj_distance_increase:bowl"]


# --- no direction word, no move ---------------------------------------------------------

@pytest.mark.parametrize("line", ["lefties", "righto", "uppity", "lowly", "she's a leftie", "the upshot is fine"])
def test_a_line_without_direction_words_never_moves_along_an_axis(matcher, kitchen, line):
    """"what a lefty" scored 0.63 on "Left" and was applied; no word of these is a direction
    word, and the first four score over the threshold on one side of a pair."""
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


# --- idioms that embed near nothing --------------------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("we don't have all day", "speed_increase"), ("it's slower than a tortoise", "speed_increase"),
    ("easy does it, no need to hurry", "speed_decrease"), ("it's sky high", "z_cart_decrease"),
])
def test_an_idiom_with_one_reading_acts_on_the_one_feature_of_its_side(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
    assert r.notes


def test_an_idiom_that_names_an_object_still_needs_the_embedding(matcher, kitchen):
    """Under the floor with an object named, the side has several features: it asks."""
    r = matcher.match("we don't have all day near the bowl, honestly, my friend", kitchen)
    assert not r.features or ids(r) in (["obj_speed_increase:bowl"], ["speed_increase"])


# --- compounds -----------------------------------------------------------------------------

@pytest.mark.parametrize("text, parts", [
    ("up & right", ["up", "right"]), ("slower + lower", ["slower", "lower"]),
])
def test_ampersand_and_plus_join_parts(text, parts):
    assert split_clauses(text) == parts


@pytest.mark.parametrize("line", ["go left, then right", "faster and then slower", "closer to the cup but further from the cup"])
def test_a_compound_whose_parts_undo_each_other_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features


def test_the_same_change_said_twice_is_one_correction(matcher, kitchen):
    assert ids(matcher.match("slower, take it easy", kitchen)) == ["speed_decrease"]


# --- half-doable lines with other tasks ----------------------------------------------------

@pytest.mark.parametrize("line, category", [
    ("then pour it out", "task"), ("wipe the table", "task"), ("push the bowl aside", "task"),
    ("lift the apple", "grasp"), ("while carrying the cup", "grasp"), ("hold the bowl steady", "grasp"),
])
def test_other_tasks_are_named(line, category):
    assert category in {u.category for u in find_unsupported(line)}


@pytest.mark.parametrize("line", [
    "push it higher", "lift the arm a bit", "lift a tad", "raise the height", "it would be nice if it went slower",
    "what if it stayed further from the cup",
])
def test_moves_of_the_arm_and_wishes_are_not_unsupported(line):
    assert not find_unsupported(line)


@pytest.mark.parametrize("line", ["go higher, then pour the water into the bowl", "slower and stir the bowl",
                                  "move left while lifting the apple"])
def test_a_compound_with_another_task_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported"


# --- objects the scene does not have -------------------------------------------------------

@pytest.mark.parametrize("line, absent", [
    ("further from the water glass", ["water glass"]), ("it clipped the teapot", ["teapot"]),
    ("don't touch the plate", ["plate"]), ("careful not to brush against the vase", ["vase"]),
])
def test_objects_that_are_not_in_the_scene_are_found(line, absent):
    assert absent_objects(line, NAMES) == absent


@pytest.mark.parametrize("line", ["it nearly knocked the teacup", "keep clear of the jar", "slow down by the kettle",
                                  "you almost hit the tumbler", "stay away from it"])
def test_a_thing_the_line_does_not_name_is_never_a_scene_object(matcher, kitchen, line):
    """The embedding maps "teacup" onto the cup and "it" onto some object: nothing moves."""
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


def test_multi_word_names_with_direction_words_and_typos(matcher):
    scene = line_scene((("coffee mug", (0.0, 0.1, 0.05)), ("high chair", (0.1, -0.1, 0.1)),
                        ("tennis ball", (0.2, 0.0, 0.03))))
    assert ids(matcher.match("closer to the high chair", scene)) == ["obj_distance_decrease:high chair"]
    assert ids(matcher.match("stay away from the cofee mug", scene)) == ["obj_distance_increase:coffee mug"]
    assert ids(matcher.match("avoid the chair while going higher", scene)) == [
        "obj_distance_increase:high chair", "z_cart_increase"]
    assert not matcher.match("stay away from the cup", scene).features


@pytest.mark.parametrize("line", ["hurry past teacup", "slow down when passing teacup", "creep past mug"])
def test_an_object_feature_needs_the_object_named(matcher, kitchen, line):
    """No article, so no object slot finds the thing; the embedding chose the cup's feature
    and the words agreed on the side: without the guard these moved relative to the cup."""
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification
    assert any("does not name" in n for n in r.notes)
    assert "The objects I know here are" in r.question and "Did you mean 1)" in r.question


@pytest.mark.parametrize("word", [
    "fasten", "cleft", "lowly", "righto", "nigh", "cower", "bower", "loner", "quicken", "steed", "fester", "frond",
    "downy", "bask", "balk", "quack", "cowards", "caster", "hast", "fasts",
])
def test_real_words_outside_the_model_vocabulary_stay_themselves(word):
    """Each of these was "corrected" into a direction word ("fasten" -> "faster") while the
    model's vocabulary was the only word list; none is in NEAR_MISS_WORDS."""
    assert correct_typos(f"the {word} please", NAMES)[0] == f"the {word} please"


# --- third round: found on fresh lines (now in scope_tune.jsonl) ------------------------------

@pytest.mark.parametrize("line, expected", [
    ("watch the bowl, keep more distance", "obj_distance_increase:bowl"),
    ("careful with the apple, way too close", "obj_distance_increase:apple"),
    ("you're right on top of the cup", "obj_distance_increase:cup"),
])
def test_distance_words_in_another_clause_go_to_the_one_object_named(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_an_idiom_on_an_axis_with_one_feature_per_side_acts_even_with_an_object_named(matcher, kitchen):
    r = matcher.match("it sinks way too low by the apple", kitchen)
    assert ids(r) == ["z_cart_increase"], r.explain()


@pytest.mark.parametrize("line, axis", [
    ("go right through the gap near the cup", "lateral"), ("pass right alongside the bowl", "lateral"),
    ("that was a fast answer", "speed"), ("such a slow afternoon", "speed"),
])
def test_intensifiers_and_adjectives_are_not_direction_words(line, axis):
    assert axis not in _signs(line)


def test_keeping_the_speed_the_same_is_a_speed_profile():
    assert "speed profile" in {u.category for u in find_unsupported("go lower and keep the pace the same")}


@pytest.mark.parametrize("line, category", [
    ("go up, then come back", "after goal"), ("snap a photo of the cup", "task"), ("water the plant", "task"),
    ("keep holding them tight", "grasp"),
])
def test_more_unsupported_wording_is_named(line, category):
    assert category in {u.category for u in find_unsupported(line)}


@pytest.mark.parametrize("line", ["if you ask me it should be higher", "come back a bit", "come back down lower",
                                  "if anything, a little faster"])
def test_asides_with_if_and_come_back_with_a_direction_are_supported(line):
    assert not find_unsupported(line)


def test_go_easy_near_an_object_is_speed_there(matcher, kitchen):
    assert ids(matcher.match("go easy past the bowl", kitchen)) == ["obj_speed_decrease:bowl"]


@pytest.mark.parametrize("line", ["slow week at work", "quick morning, huh"])
def test_a_speed_word_of_a_stretch_of_time_is_no_direction(line):
    assert "speed" not in _signs(line)


# --- fifth round: negations that say all is fine, contrasts, limits -------------------------

@pytest.mark.parametrize("line", ["the speed isn't too fast", "it's not too far from the apple", "it was not too low"])
def test_saying_it_is_not_too_much_asks(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("don't go too low", "z_cart_increase"), ("never get too close to the bowl", "obj_distance_increase:bowl"),
    ("not so fast near the jug", "obj_speed_decrease:water jug"),
])
def test_a_negated_imperative_keeps_its_reading(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == [expected]


@pytest.mark.parametrize("line, expected", [
    ("forward, not left", ["x_cart_increase"]), ("slower, but not lower", ["speed_decrease"]),
    ("go right, not left", ["y_cart_increase"]),
])
def test_a_negated_part_on_another_axis_only_rules_a_reading_out(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_a_past_state_said_to_be_better_is_the_wish(matcher, kitchen):
    assert ids(matcher.match("it was nicer when it went slower", kitchen)) == ["speed_decrease"]


def test_a_limit_is_unsupported(matcher, kitchen):
    r = matcher.match("never closer than the bowl", kitchen)
    assert not r.features and r.reason == "unsupported"
    assert "limit" in {u.category for u in find_unsupported("stay no lower than the apple")}


# --- sixth round: direction words in their other senses, tag questions ----------------------

@pytest.mark.parametrize("line", [
    "we have nothing left to try", "she left an hour ago", "I feel kind of down", "his back is sore",
    "they stayed up late", "turn the radio up", "right on, mate",
])
def test_a_direction_word_in_another_sense_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("a bit slower, ok?", ["speed_decrease"]), ("further from the bowl, right?", ["obj_distance_increase:bowl"]),
])
def test_a_closing_tag_question_is_no_direction(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected and any("tag question" in n for n in r.notes)


@pytest.mark.parametrize("line, expected", [("push it left", "y_cart_decrease"), ("go right?", "y_cart_increase")])
def test_the_direction_senses_stay(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == [expected]


# --- seventh round: modifiers of object names ------------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("away from the red cup", "obj_distance_increase:cup"), ("closer to the big bowl", "obj_distance_decrease:bowl"),
    ("avoid the glass water jug", "obj_distance_increase:water jug"),
])
def test_a_word_before_a_scene_name_describes_it(matcher, kitchen, line, expected):
    """Were refused as "there is no red object in this scene"."""
    assert ids(matcher.match(line, kitchen)) == [expected]


def test_a_modifier_of_the_same_kind_names_another_thing(matcher):
    scene = line_scene((("left shoe", (0.0, 0.1, 0.05)), ("black box", (0.1, -0.1, 0.05)), ("coffee mug", (0.2, 0, 0.05))))
    assert absent_objects("avoid the right shoe", ["left shoe", "black box", "coffee mug"]) == ["right shoe"]
    assert not matcher.match("closer to the white box", scene).features
    assert ids(matcher.match("away from the big mug", scene)) == ["obj_distance_increase:coffee mug"]


# --- eighth round: everyday wording on 62 fresh in-scope lines (now in scope_tune.jsonl) ------

@pytest.mark.parametrize("line, expected", [
    ("drop lower over the table", "z_cart_decrease"), ("it's way too low over the table", "z_cart_increase"),
    ("pick up the tempo", "speed_increase"), ("keep a safe distance from the cup", "obj_distance_increase:cup"),
    ("don't crowd the apple", "obj_distance_increase:apple"), ("it's hardly moving", "speed_increase"),
    ("it's flying past", "speed_decrease"),
])
def test_more_everyday_wording(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("ease up near the cup", "obj_speed_decrease:cup"), ("settle down a bit", "speed_decrease"),
    ("hold up, a bit more to the right", "y_cart_increase"), ("skim the table", "z_cart_decrease"),
])
def test_phrasal_verbs_whose_particle_is_no_direction(matcher, kitchen, line, expected):
    """"ease up by the bowl" was applied as higher."""
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["stay away from the cup and pasue", "go left in a cirlce", "lower, then rotatte the wrist",
                                  "closer to the bowl and realease it"])
def test_a_misspelt_unsupported_word_still_refuses_the_line(matcher, kitchen, line):
    """Unread, "pasue" was a filler and the line applied its other half."""
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()
    assert any(n.startswith("typo:") for n in r.notes)


@pytest.mark.parametrize("line", ["move up, then do a little jig", "slower and then honk", "go right; after that, sing"])
def test_a_next_step_it_cannot_read_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, r.explain()


@pytest.mark.parametrize("line, expected", [("go lower, then thanks", ["z_cart_decrease"]),
                                            ("a bit faster, then that's all", ["speed_increase"])])
def test_a_closing_filler_after_then_is_still_a_filler(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


@pytest.mark.parametrize("line, expected", [
    ("a bit lower, the apple is fine", ["z_cart_decrease"]), ("go left since the jug is there", ["y_cart_decrease"]),
])
def test_a_reason_beside_a_request_is_no_part_of_its_own(matcher, kitchen, line, expected):
    assert ids(matcher.match(line, kitchen)) == expected


# --- ninth round: 49 fresh in-scope lines on three scenes (now in scope_tune.jsonl) -----------

@pytest.mark.parametrize("line, expected", [
    ("it barely touches the apple, but still", "obj_distance_increase:apple"), ("turn up the pace", "speed_increase"),
    ("bring the tempo down", "speed_decrease"), ("speed through the middle", "speed_increase"),
    ("a little less snappy", "speed_decrease"), ("leave more room for the bowl", "obj_distance_increase:bowl"),
    ("put a bit of oomph into it", "speed_increase"), ("tighter around the cup", "obj_distance_decrease:cup"),
])
def test_ninth_round_wording(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["it goes by the bowl", "the arm passes the cup"])
def test_a_place_in_a_description_is_no_wish_either_way(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- tenth round: compounds said without a joiner ---------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("lower left", ["z_cart_decrease", "y_cart_decrease"]), ("slower higher please", ["speed_decrease", "z_cart_increase"]),
    ("further from the bowl lower", ["obj_distance_increase:bowl", "z_cart_decrease"]),
    ("go right a bit more forward", ["y_cart_increase", "x_cart_increase"]),
])
def test_a_compound_without_a_joiner_is_cut_where_a_new_axis_starts(matcher, kitchen, line, expected):
    """Read whole, "higher left" applied only left: half of the line, reported as done."""
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_a_weak_part_without_a_joiner_asks(matcher, kitchen):
    """"higher lol" scores under `PART_RESCUE_FLOOR`: the line asks rather than acting on a part
    only its direction word reads (an exemption for lone direction words added wrong moves on
    the session-5 validation set), and nothing is half done. ("slower higher pls" was the case
    here; since the texting reader reads "pls" as "please" that part scores over the floor and
    both changes are made, as said.)"""
    r = matcher.match("slower higher lol", kitchen)
    assert not r.features and r.needs_clarification, r.explain()
    assert ids(matcher.match("slower higher pls", kitchen)) == ["speed_decrease", "z_cart_increase"]


def test_a_line_that_would_be_half_done_asks(matcher, kitchen):
    r = matcher.match("stay clear of the cup at a gentle pace", kitchen)
    assert not r.features or len(r.features) == 2, r.explain()


@pytest.mark.parametrize("line, axis, sign", [
    ("reduce the speed by 0.15", "speed", -1), ("move it backwards", "depth", -1), ("move it!", "speed", +1),
])
def test_speed_words_that_are_not_speed_requests(line, axis, sign):
    """"speed by 0.15" once read as "speed (up) by": the amounts dev set applied it faster."""
    signs = _signs(line)
    assert signs.get(axis) == sign and (axis == "speed" or "speed" not in signs), signs


@pytest.mark.parametrize("line", ["do it faster", "do something about the cup", "have it go lower"])
def test_an_imperative_with_do_or_have_is_no_question(line):
    """"do something about the cup" was refused as a question (dialogue dev set, no_direction-10)."""
    assert not is_question(line)


# --- eleventh round: complaints asked as questions, "the opposite of", praise ------------------

@pytest.mark.parametrize("line, expected", [
    ("why does it keep going right?", "y_cart_decrease"), ("how come it's so low", "z_cart_increase"),
    ("the opposite of faster", "speed_decrease"), ("rather than left, go right", "y_cart_increase"),
])
def test_complaints_asked_as_questions_and_opposites(matcher, kitchen, line, expected):
    """Each of these was applied the wrong way."""
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it moves down nicely", []), ("it clears the bowl well, but slower please", ["speed_decrease"]),
    ("oh great, it's even faster", ["speed_decrease"]),
])
def test_praise_asks_for_no_change_and_sarcasm_is_no_praise(matcher, kitchen, line, expected):
    """"it goes up nicely" was applied as lower (the description frame flipped it)."""
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


# --- twelfth round: kinds of a thing, bare words of a name, questions before a request ---------

def test_another_kind_of_a_scene_thing_is_not_that_thing(matcher):
    names = ["coffee mug", "glass jar", "toy car"]
    scene = line_scene(tuple((n, (0.1 * i, 0.1, 0.05)) for i, n in enumerate(names)))
    assert absent_objects("closer to the beer mug", names) == ["beer mug"]
    assert absent_objects("away from the plastic jar", names) == ["plastic jar"]
    assert absent_objects("away from the old mug", names) == []  # a description
    assert absent_objects("stay away from the coffee", names) == ["coffee"]  # a word of a name, said alone
    assert not matcher.match("closer to the beer mug", scene).features
    assert not matcher.match("keep clear of the toy", scene).features
    assert ids(matcher.match("keep clear of the jar", scene)) == ["obj_distance_increase:glass jar"]


def test_a_rhetorical_question_before_a_request_is_no_question(matcher, kitchen):
    assert ids(matcher.match("is this a joke? faster!", kitchen)) == ["speed_increase"]


# --- thirteenth round: chatty compounds with fillers, wishes, things named after the table -----

@pytest.mark.parametrize("line, expected", [
    ("okay so, go lower, and then slower please, cheers", ["z_cart_decrease", "speed_decrease"]),
    ("I was wondering if it could go a bit faster", ["speed_increase"]),
])
def test_fillers_between_parts_do_not_undo_a_compound(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


def test_a_thing_named_after_the_table_is_a_thing():
    assert absent_objects("keep clear of the table leg", NAMES) == ["table leg"]
    assert absent_objects("scrape the table some more", NAMES) == []


# --- fourteenth round: place words, "back from", repetition, the top on another axis ---------

@pytest.mark.parametrize("line, expected", [
    ("go higher near the bowl", ["z_cart_increase"]), ("it sags a lot by the cup", ["z_cart_increase"]),
    ("stay well back from the apple", ["obj_distance_increase:apple"]),
    ("slow down as it approaches the jug", ["obj_speed_decrease:water jug"]),
])
def test_place_words_say_where_the_change_is(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()


@pytest.mark.parametrize("line", ["go back to where you started", "a bit higher every time", "slower each run"])
def test_returning_and_repeating_are_unsupported(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


def test_a_frequency_said_of_a_complaint_is_no_repetition(matcher, kitchen):
    assert ids(matcher.match("it clips the bowl every time", kitchen)) == ["obj_distance_increase:bowl"]


# --- fifteenth round: 46 fresh unsupported lines, one per way of saying each category ----------

@pytest.mark.parametrize("line, category", [
    ("rest the apple in the bowl", "release"), ("open up the claw", "gripper"), ("clamp onto the cup", "gripper"),
    ("point the nozzle at the bowl", "orientation"), ("yaw right a little", "orientation"),
    ("start a little higher", "start point"), ("end a touch further left", "end point"), ("finish behind the jug", "end point"),
    ("take a quick breather at the cup", "pause"), ("hold the position for a moment", "pause"),
    ("play the path backwards", "shape"), ("only speed up if the bowl is far", "conditional"),
    ("once finished, head back home", "after goal"),
])
def test_each_category_in_other_words(line, category):
    assert category in {u.category for u in find_unsupported(line)}, find_unsupported(line)


@pytest.mark.parametrize("line", ["put it a bit higher", "start moving faster now", "raise the whole path"])
def test_near_wordings_that_stay_supported(line):
    assert not {u.category for u in find_unsupported(line)} & {"release", "start point", "end point"}


# --- sixteenth round: 43 more fresh unsupported lines (11 moved at first look) ----------------

@pytest.mark.parametrize("line", [
    "scoop up the apple", "shove the bowl", "grab hold of the jug", "hand the cup over", "put the bowl back",
    "keep it facing down", "aim the tip at the cup", "move the starting spot closer", "the final spot should be higher",
    "slow down when the bowl is close", "afterwards, go to the apple", "finish and then go left",
])
def test_acting_on_objects_parts_of_the_path_and_conditions_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


@pytest.mark.parametrize("line, expected", [
    ("avoid the cup", "obj_distance_increase:cup"), ("skirt the bowl more widely", "obj_distance_increase:bowl"),
    ("approach the apple more", "obj_distance_decrease:apple"), ("pass the jug faster", "obj_speed_increase:water jug"),
    ("give the cup more room", "obj_distance_increase:cup"), ("mind the bowl, further away", "obj_distance_increase:bowl"),
])
def test_moving_relative_to_an_object_is_no_acting_on_it(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_the_point_of_a_number_ends_no_clause():
    """"faster by 0.1 when passing near the tub" was cut at "0." into speed and distance
    (amounts dev set: it moved closer to the tub as well)."""
    from extract_chat.language.compound import split_between_directions
    assert split_between_directions("go faster by 0.1 when passing near the tub", ["tub"]) is None
    assert set(_signs("go faster by 0.1 when passing near the tub", ["tub"])) == {"speed"}


@pytest.mark.parametrize("line", ["slower until the cup, then faster", "go right and end in the bowl",
                                  "lower, then back the way it came"])
def test_half_doable_lines_with_until_an_end_place_or_a_way_back(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


@pytest.mark.parametrize("line, expected", [
    ("careful around the jug, a bit slower", ["obj_speed_decrease:water jug"]),
    ("near the apple, faster", ["obj_speed_increase:apple"]), ("make it zippier", ["speed_increase"]),
])
def test_a_part_that_only_says_where_goes_with_the_change(matcher, kitchen, line, expected):
    """"careful near the vase, slower" was applied as closer to the vase and slower."""
    r = matcher.match(line, kitchen)
    assert ids(r) == expected, r.explain()
