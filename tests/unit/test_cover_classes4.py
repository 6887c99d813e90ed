"""Issue 14, fourth round (cover): in-scope lines that are clear but were asked about or
refused. Each class is shown with lines that are in no data file, and with the real words
near it that must stay themselves. Real model, real matcher."""

from __future__ import annotations

import pytest

from extract_chat.language.typos import correct_typos
from tests.conftest import KITCHEN, ids, line_scene

NAMES = [n for n, _ in KITCHEN]
SHELF = (("flower pot", (0.0, 0.1, 0.05)), ("teapot", (0.1, -0.05, 0.04)), ("toy car", (0.2, 0.0, 0.1)),
         ("sink", (-0.1, 0.0, 0.04)))
SHELF_NAMES = [n for n, _ in SHELF]


# --- misspelt object names -------------------------------------------------------------

@pytest.mark.parametrize("typed, meant, names", [
    ("nearer the appel", "nearer the apple", NAMES),  # a rare dictionary word far less frequent than "apple"
    ("away from the water jgu", "away from the water jug", NAMES),  # three letters, two swapped
    ("past the toy cra", "past the toy car", SHELF_NAMES),
    ("slower by the vse", "slower by the vase", ["vase", "lamp"]),  # three letters, one missed
    ("clear of the flowerpot", "clear of the flower pot", SHELF_NAMES),  # a name written joined
    ("clear of the flower-pot", "clear of the flower pot", SHELF_NAMES),
    ("closer to the tea pot", "closer to the teapot", SHELF_NAMES),  # written split
])
def test_a_slip_in_an_object_name_is_the_object(typed, meant, names):
    fixed, fixes = correct_typos(typed, names)
    assert fixed == meant and fixes


OBJECT_NEAR_MISSES = [
    # (real word, the scene word it is one or two edits from)
    ("cap", "cup"), ("coup", "cup"), ("mug", "cup"), ("bow", "bowl"), ("owl", "bowl"), ("bowel", "bowl"),
    ("howl", "bowl"), ("jog", "jug"), ("jig", "jug"), ("maple", "apple"), ("ample", "apple"), ("applet", "apple"),  # "cpu" (an acronym, no dictionary word) is the cup since safety8
    ("cat", "car"), ("jam", "jar"), ("skink", "sink"), ("sick", "sink"), ("kitten", "kettle"), ("pit", "pot"),
]


@pytest.mark.parametrize("word, scene_word", OBJECT_NEAR_MISSES)
def test_real_words_near_an_object_name_are_not_bent_into_it(word, scene_word):
    """A real, different word is another thing (refused as absent), never the scene's object."""
    names = [scene_word, "water jug"]
    fixed, fixes = correct_typos(f"further from the {word}", names)
    assert fixed == f"further from the {word}" and not fixes


@pytest.mark.parametrize("line, expected", [
    ("give the appel a wider berth", "obj_distance_increase:apple"),
    ("keep well clear of the water jgu", "obj_distance_increase:water jug"),
])
def test_misspelt_objects_are_acted_on(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["give the maple a wider berth", "keep clear of the cap", "closer to the mug"])
def test_near_miss_objects_stay_absent(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


def test_a_joined_name_is_acted_on(matcher):
    r = matcher.match("keep well away from the flowerpot", line_scene(SHELF))
    assert ids(r) == ["obj_distance_increase:flower pot"], r.explain()


# --- two-letter slips of "up" ---------------------------------------------------------------

@pytest.mark.parametrize("typed", ["go uo", "lift it yp a bit", "move uo"])
def test_a_two_letter_slip_of_up_is_up(typed):
    fixed, _ = correct_typos(typed, NAMES)
    assert fixed.split()[-1] == "up" or " up " in fixed


# (words10: "pu" after a move or a degree word at the line's end is "up" (`homophones`), the tuning line "a bit more
# pu" asked; alone, or elsewhere, "pu" stays)
@pytest.mark.parametrize("typed", ["go on", "go in", "move it us", "the pu", "go ip", "go to"])
def test_two_letter_real_words_stay(typed):
    fixed, fixes = correct_typos(typed, NAMES)
    assert fixed == typed and not fixes


# --- polite "if" frames wrap a request; real conditions stay refused ----------------------

@pytest.mark.parametrize("line, expected", [
    ("if it's no hassle go right a bit", "y_cart_increase"),  # no comma: its "no" must flip nothing
    ("if that's ok with you, slower please", "speed_decrease"),
    ("if it wouldn't be too much bother, a little lower", "z_cart_decrease"),
    ("if you get a chance, further from the apple", "obj_distance_increase:apple"),
])
def test_a_polite_if_is_no_condition(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["if the bowl is in the way, go higher", "if it comes near the jug, slow down"])
def test_a_real_condition_is_still_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.reason == "unsupported", r.explain()


# --- a question about the motion, then a request: the request decides ------------------------

@pytest.mark.parametrize("line, expected", [
    ("was it meant to sit this low? bring it up", "z_cart_increase"),
    ("is it that close to the jug? move away from it", "obj_distance_increase:water jug"),
    ("is it going this slowly on purpose? speed it up", "speed_increase"),
])
def test_the_request_after_a_question_decides(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["can you pause at the cup? go higher", "is it too low?"])
def test_a_request_question_or_a_question_alone_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- "there": a change said at the place the other part names -------------------------------

@pytest.mark.parametrize("line, expected", [
    ("it zips by the jug, ease off there", "obj_speed_decrease:water jug"),
    ("it dawdles past the cup, quicker around there", "obj_speed_increase:cup"),
    ("it passes the bowl, slow it down near it", "obj_speed_decrease:bowl"),
    ("it's too close to the apple, back off there", "obj_distance_increase:apple"),
])
def test_a_change_said_there_is_local(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_there_does_not_join_contradicting_parts(matcher, kitchen):
    r = matcher.match("it creeps past the bowl, and slow down there", kitchen)
    assert not r.features, r.explain()


@pytest.mark.parametrize("line", ["wow, super speedy, I can barely keep up",
                                  "fantastic, lightning quick, I can hardly keep track"])
def test_a_sarcastic_opener_governs_every_part(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert ids(r) == ["speed_decrease"], r.explain()


# --- near and far that are no place ---------------------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("in the near future, stay further from the bowl", "obj_distance_increase:bowl"),
    ("so far, it's fine, just a bit lower", "z_cart_decrease"),
    ("far out, that's a lot better, but a tad closer to the cup", "obj_distance_decrease:cup"),
    ("it's so far from the bowl", "obj_distance_decrease:bowl"),  # a real "far" stays a place
])
def test_near_and_far_as_time_or_exclamation_are_no_direction(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- idiom families of speed and distance ---------------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("stamp on the accelerator", "speed_increase"), ("I can hardly follow it", "speed_decrease"), ("get your foot off the gas", "speed_decrease"),
    ("it takes an eon", "speed_increase"), ("I can hardly keep track of it", "speed_decrease"),
    ("it's one big blur", "speed_decrease"), ("be a little more urgent", "speed_increase"),
    ("snuggle up to the cup", "obj_distance_decrease:cup"), ("don't get cosy with the apple", "obj_distance_increase:apple"),
    ("it barrels past the jug", "obj_speed_decrease:water jug"),
    ("further out from the robot base", "x_cart_increase"), ("a bit closer to the robot", "x_cart_decrease"),
    ("it was a tight squeeze by the apple, give the apple more room", "obj_distance_increase:apple"),
])
def test_idiom_families(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["the gas bill is due", "what a blur of a week", "the robot base is grey",
                                  "the metal is cold"])
def test_idiom_words_alone_ask_for_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- one-word object names that are direction words elsewhere --------------------------------

SCULLERY = (("sink", (0.0, 0.1, 0.05)), ("kettle", (0.1, -0.05, 0.04)), ("top", (0.2, 0.0, 0.1)))


@pytest.mark.parametrize("line, expected", [
    ("stay clear of the sink", "obj_distance_increase:sink"), ("creep by the sink", "obj_speed_decrease:sink"),
    ("give the sink more space", "obj_distance_increase:sink"), ("closer to the top", "obj_distance_decrease:top"),
    ("it sinks too low near the kettle, go up", "z_cart_increase"),  # the verb is still a direction
])
def test_a_one_word_name_is_the_name_not_a_direction(matcher, line, expected):
    r = matcher.match(line, line_scene(SCULLERY))
    assert ids(r) == [expected], r.explain()


# --- more wordings of the same classes -----------------------------------------------------

@pytest.mark.parametrize("line, expected", [
    ("why so far left? go right", "y_cart_increase"),  # a complaint asked, then the request
    ("why so slow? faster", "speed_increase"),
    ("whenever you're ready, a little to the left", "y_cart_decrease"),  # politeness, no condition
    ("if it's no big deal, faster please", "speed_increase"),
    ("tap the brakes a little", "speed_decrease"), ("scale back the pace", "speed_decrease"),
    ("throttle it down", "speed_decrease"), ("give it some more oomph", "speed_increase"),
    ("it's moving at a glacial pace", "speed_increase"),  # a figure of speed said of the motion flips
    ("go at full tilt", "speed_increase"), ("it's going at full tilt", "speed_decrease"),
    ("it kept far too much distance from the apple", "obj_distance_decrease:apple"),
])
def test_more_wordings(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["why not go higher? go left", "whenever it nears the cup, go up"])
def test_a_request_question_or_a_condition_is_not_dropped(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert ids(r) != ["y_cart_decrease"] and ids(r) != ["z_cart_increase"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("step it up a bit", "speed_increase"),  # was read as higher
    ("near the apple, slow it right down", "obj_speed_decrease:apple"),  # was slower, right and down
    ("calm it right down", "speed_decrease"), ("shift down a gear", "speed_decrease"),
    ("go easier as you pass the cup", "obj_speed_decrease:cup"),
    ("it would really help if it went lower", "z_cart_decrease"),  # a wish said with "if"
    ("it keeps overshooting to the left, go right", "y_cart_increase"),
])
def test_phrasal_speed_and_wishes(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a reason, then "so slow down": the phrasal verb, never the complaint "so slow" ------------

@pytest.mark.parametrize("line, expected", [
    ("the bowl is hot, so slow down", "speed_decrease"),  # was faster and lower
    ("so slow down near the cup please", "obj_speed_decrease:cup"),
    ("it's so slow", "speed_increase"),  # the complaint stays a complaint
])
def test_so_slow_down_is_slower(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("it's really shy around the jug, get closer", "obj_distance_decrease:water jug"),
    ("the apple is bruised, keep away from it", "obj_distance_increase:apple"),
    ("the bowl is to the left, go right", "y_cart_increase"),
    ("move past the bowl, faster", "obj_speed_increase:bowl"), ("pass the apple, slower", "obj_speed_decrease:apple"),
    ("go the other way from the bowl", "obj_distance_increase:bowl"),
    ("+x a bit", "x_cart_increase"), ("go y- slightly", "y_cart_decrease"), ("a touch lefter", "y_cart_decrease"),
    ("clear the table by a wider margin", "z_cart_increase"),
    ("you're keeping the apple at arm's length", "obj_distance_decrease:apple"),
    ("keep the cup at arm's length", "obj_distance_increase:cup"),
])
def test_reasons_places_notation_and_margins(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["the bowl is on the left, the cup is nearer", "the bowl is on the left",
                                  "it's overly careful near the apple", "x-ray the bowl", "clear the table"])
def test_descriptions_and_unclear_care_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


def test_axis_notation_reads_signed_letters_only():
    from extract_chat.language.notation import read_axis_notation

    assert read_axis_notation("-z by 2 cm")[0] == "down by 2 cm"
    assert read_axis_notation("positive y")[0] == "right"
    for same in ("x-ray the cup", "a z-score", "the x- and y-axes"):
        assert read_axis_notation(same) == (same, None)
    assert read_axis_notation("-0.05 in z")[0] == "0.05 down"  # a signed amount on a named axis (round 6)


# --- two words typed as one; ties broken by the first letter ------------------------------

@pytest.mark.parametrize("typed, meant", [
    ("moveleft a bit", "move left a bit"), ("goup", "go up"), ("itleft", "it left"),
    ("a bit foward", "a bit forward"),  # "forward" and "toward" are one edit away; the f decides
])
def test_joined_words_and_first_letter_ties(typed, meant):
    assert correct_typos(typed, NAMES)[0] == meant


@pytest.mark.parametrize("word", ["leftover", "teacup", "downright", "fasten", "lowkey", "upshot", "downside",
                                  "rightmost", "upvote", "backup", "uptake", "lefty"])
def test_real_compounds_are_not_split(word):
    line = f"the {word} please"
    assert correct_typos(line, NAMES) == (line, ())


@pytest.mark.parametrize("line, expected", [
    ("it's nowhere near fast enough", "speed_increase"),  # was slower: the wrong way
    ("it's far from high enough", "z_cart_increase"), ("it's hardly quick enough", "speed_increase"),
    ("it's barely far enough from the bowl", "obj_distance_increase:bowl"),
    ("it isn't nearly far enough right", "y_cart_increase"),  # "enough" before the word
    ("stay far from the cup", "obj_distance_increase:cup"),  # a real "far" stays a place
])
def test_not_nearly_enough_wants_more(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


# --- a thing's place or a reason beside the request; fixed phrases with direction words --------

@pytest.mark.parametrize("line, expected", [
    ("the window is on the right, so go a bit left", "y_cart_decrease"),  # where a thing is, then the request
    ("since the apple is soft, pass it slowly", "obj_speed_decrease:apple"),  # "it" is the thing the reason names
    ("because the cup is full, take it slow near it", "obj_speed_decrease:cup"),
    ("it might look nicer if it were a bit higher", "z_cart_increase"),  # a wish said with "if"
    ("at first glance it's fine, but go a bit more left", "y_cart_decrease"),  # "at first" is no place
    ("back in a minute, meanwhile go faster", "speed_increase"),  # no "back"
    ("if it were left to me, slower", "speed_decrease"),  # no "left"
    ("bring it down to earth a little", "z_cart_decrease"),  # the phrase can still be a request
    ("before, it went lower, I liked that", "z_cart_decrease"),  # what it did before, wanted again
])
def test_places_reasons_and_fixed_phrases(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_complaint_about_before_still_flips(matcher, kitchen):
    """(Since safety4's round "do that again" beside another part may also ask: never faster.)"""
    r = matcher.match("last time it went too fast, don't do that again", kitchen)
    assert ids(r) in (["speed_decrease"], []), r.explain()


@pytest.mark.parametrize("line, expected", [
    ("sort of fast if you ask me", "speed_decrease"),  # a degree word and a plain adjective judge the motion
    ("rather low, honestly", "z_cart_increase"), ("pretty far from the bowl", "obj_distance_decrease:bowl"),
    ("move pretty slowly", "speed_decrease"), ("keep it fairly high", "z_cart_increase"),  # requests: the verb first
    ("ok, dial it down a notch", "speed_decrease"),  # was slower and lower
    ("get a wriggle on", "speed_increase"),
    ("it keeps rubbing against the jug", "obj_distance_increase:water jug"),
    ("it drifts too far right, bring it back left", "y_cart_decrease"),  # "back" before a side is a return
])
def test_degree_judgements_and_more_idioms(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_head_noun_that_holds_a_task_word_is_the_object(matcher):
    scene = line_scene((("salt shaker", (0.0, 0.1, 0.05)), ("plate", (0.1, -0.05, 0.04))))
    r = matcher.match("a bit closer to the shaker", scene)
    assert ids(r) == ["obj_distance_decrease:salt shaker"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("move closer to the apple, I can't reach it", "obj_distance_decrease:apple"),  # the speaker's body is why
    ("it's too high, I have to stretch up", "z_cart_decrease"),
    ("a bit lower, I keep having to reach up", "z_cart_decrease"),
])
def test_the_speakers_body_is_the_reason(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("avoid going so high", "z_cart_decrease"),  # was higher: "avoid" before a gerund negates it
    ("avoid getting near the bowl", "obj_distance_increase:bowl"), ("avoid the bowl", "obj_distance_increase:bowl"),
    ("enough crawling", "speed_increase"), ("enough of the racing", "speed_decrease"),
])
def test_avoid_and_enough_before_a_gerund_negate(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["that's low enough", "quick enough now, thanks", "near enough to the apple",
                                  "far enough right"])
def test_enough_said_as_satisfied_moves_nothing(matcher, kitchen, line):
    """Each moved before (lower, faster, closer, right): satisfied is no direction."""
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


@pytest.mark.parametrize("line, expected", [
    ("by the bowl, it gets too close", "obj_distance_increase:bowl"),  # a clause that only places
    ("near the jug, you're too close", "obj_distance_increase:water jug"),
    ("concerning the apple, it's much too close", "obj_distance_increase:apple"),  # a topic is no act on it
])
def test_a_placing_clause_and_a_topic_are_no_change_of_their_own(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


def test_a_change_said_twice_in_a_compound_is_done_once(matcher, kitchen):
    r = matcher.match("it dawdles by the bowl; speed up there, and go a bit left", kitchen)
    assert ids(r) == ["obj_speed_increase:bowl", "y_cart_decrease"], r.explain()
    r = matcher.match("left, then higher, then left again", kitchen)
    assert ids(r) == ["y_cart_decrease", "z_cart_increase"], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("make some room for the jug", "obj_distance_increase:water jug"), ("make room for the bowl", "obj_distance_increase:bowl"),
    ("go the long way around the cup", "obj_distance_increase:cup"), ("cut the corner by the apple", "obj_distance_decrease:apple"),
    ("keep out of the jug's way", "obj_distance_increase:water jug"), ("with less haste", "speed_decrease"),
    ("put a bit more space between it and the bowl", "obj_distance_increase:bowl"),
])
def test_room_and_haste_idioms(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line, expected", [
    ("creep it forward a touch", "x_cart_increase"),  # was slower and forward: "creep it" is moving a little
    ("dial it back by the jug", "obj_speed_decrease:water jug"),  # was back (depth)
    ("creep past the apple", "obj_speed_decrease:apple"),  # "creep" alone is still slow
])
def test_creep_it_and_dial_it_back(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
