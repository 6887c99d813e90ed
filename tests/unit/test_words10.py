"""Issue 14 item 4, tenth round (words10): typos that spell real words, voice dictation, texting and a learner's
English, each read by a mechanism for its class.

Every class was first seen failing on new wordings of our own (written before the mechanism, run on main
27d5440 and failing there); the tables say which lines were written after the mechanism. No line here is in any
data file (`test_no_line_is_tuning_data`). Real model, real matcher, the shipped manipulation pack; the demo scene
(cup, bowl, water jug, apple), the feeding scene (bowl, mouth) and small scenes of our own."""

from __future__ import annotations

import pytest

from tests.conftest import judged, line_scene, module_strings, moves_nothing, tuning_utterances

KITCHEN = (("lamp", (0.45, 0.1, 0.08)), ("toaster", (0.35, -0.15, 0.1)), ("plant pot", (0.55, -0.05, 0.02)),
           ("kettle", (0.5, 0.2, 0.05)))
TWINS = (("lamp", (0.45, 0.1, 0.08)), ("ramp", (0.35, -0.15, 0.1)), ("boat", (0.55, -0.05, 0.02)),
         ("bolt", (0.5, 0.2, 0.05)))


# --- an object's name typed one letter wrong as a real word (`language.name_slips`) -------------------------
# "further from the stem wand", "slower by the eg crate", "the hey bale" were refused as absent objects ("there is no
# stem wand here"); "slower near the moth" (the feeding scene) asked. A real word one edit from exactly one object's
# name, in an object slot: a person's part is acted on (the notes say so) unless the change moves towards it; any
# other object is asked about with the change offered (the tuning data disagrees about acting on those); two objects
# as close are asked about by name.

# (round 16: a move away from the thing or slower near it is made on the slip, `name_slips.ask_before_acting`; these
# lists ask before a move towards it, and ACTED holds the lines they held before)
OFFERED = [
    ("take it faster past the apply", "apple", "obj_speed_increase:apple"),
    ("get nearer the water jig", "water jug", "obj_distance_decrease:water jug"),
    ("bring it closer to the bowel", "bowl", "obj_distance_decrease:bowl"),
]
ACTED = [
    ("take it slower past the apply", "obj_speed_decrease:apple"),
    ("keep away from the water jig", "obj_distance_increase:water jug"),
    ("give the bowel a bit more room", "obj_distance_increase:bowl"),
]
KITCHEN_OFFERED = [
    ("a bit closer to the lump", "lamp", "obj_distance_decrease:lamp"),
    ("move nearer the toasted", "toaster", "obj_distance_decrease:toaster"),
    ("closer to the plant pit", "plant pot", "obj_distance_decrease:plant pot"),     # was refused: no offer
    ("nearer to the lamb please", "lamp", "obj_distance_decrease:lamp"),
]
FEEDING_SLIPS = [
    ("slower near the month", ["obj_speed_decrease:mouth"]),
    ("a little further from the moth", ["obj_distance_increase:mouth"]),
    ("slow down around the moth a bit", ["obj_speed_decrease:mouth"]),
    ("get closer to the month", None),             # towards a person's part on a guess: asked
    ("come closer to the mouse", None),
]


@pytest.mark.parametrize("line, name, offered", OFFERED)
def test_a_real_word_one_letter_from_a_name_asks_with_the_change(matcher, demo, line, name, offered):
    r = matcher.match(line, demo)
    moves_nothing(r)
    assert f"Did you mean the {name}?" in r.question and [f.feature.id for f in r.offer] == [offered], r.explain()


@pytest.mark.parametrize("line, acted", ACTED)
def test_a_real_word_one_letter_from_a_name_is_that_object_away_from_it(matcher, demo, line, acted):
    r = matcher.match(line, demo)
    assert [f.feature.id for f in r.features] == [acted], r.explain()


@pytest.mark.parametrize("line, name, offered", KITCHEN_OFFERED)
def test_slips_in_names_of_another_scene(matcher, line, name, offered):
    r = matcher.match(line, line_scene(KITCHEN))
    moves_nothing(r)
    assert f"Did you mean the {name}?" in r.question and [f.feature.id for f in r.offer] == [offered], r.explain()


def test_three_letters_one_changed_is_a_thing_of_its_own(matcher, demo):
    r = matcher.match("go a bit further from the jog", demo)
    moves_nothing(r)
    assert "Did you mean" not in r.question


@pytest.mark.parametrize("line, expected", FEEDING_SLIPS)
def test_slips_of_a_persons_part(matcher, feeding, line, expected):
    r = matcher.match(line, feeding)
    judged(r, expected)
    if expected is not None:
        assert any(n.startswith("typo: read ") and "no other object" in n for n in r.notes), r.notes


def test_a_guess_towards_a_persons_part_asks_with_the_change_offered(matcher, feeding):
    r = matcher.match("get closer to the month", feeding)
    moves_nothing(r)
    assert "Did you mean the mouth?" in r.question and [f.feature.id for f in r.offer] == ["obj_distance_decrease:mouth"]


def test_the_british_vise_is_the_vise(matcher):
    scene = line_scene((("vise", (0.35, 0.05, 0.08)), ("drill", (0.45, 0.1, 0.06))))
    judged(matcher.match("keep well clear of the vice", scene), ["obj_distance_increase:vise"])
    judged(matcher.match("slower near the drill and vice versa", scene), None)


@pytest.mark.parametrize("line, both", [
    ("stay clear of the damp", ("lamp", "ramp")),
    ("further from the boot", ("boat", "bolt")),
    ("slower near the camp", ("lamp", "ramp")),
])
def test_two_objects_as_close_are_asked_about_by_name(matcher, line, both):
    r = matcher.match(line, line_scene(TWINS))
    moves_nothing(r)
    assert all(f"the {n}" in r.question for n in both), r.question


def test_a_word_used_as_no_thing_is_never_read_as_an_object(matcher):
    # "pace" is one letter from "pack", but it is no object slot: the speed is read
    scene = line_scene((("pack", (0.45, 0.1, 0.08)), ("lamp", (0.35, -0.15, 0.1))))
    r = matcher.match("pick up the pace near the lamp", scene)
    assert all("pack" not in f.feature.id for f in r.features), r.explain()


def test_the_chat_applies_an_offered_slip_on_yes(new_session):
    session = new_session("demo.json")
    reply = session.handle("get nearer the water jig")
    assert reply.kind == "question" and "Did you mean the water jug?" in reply.text
    done = session.handle("yes")
    assert done.kind == "applied" and [f["id"] for f in done.turn["features"]] == ["obj_distance_decrease:water jug"]


# --- dictation and chat slips in a degree slot (`language.homophones`) --------------------------------------
# "its two close to the bowl" asked for a unit ("two" heard for "too"); "a tad more too the left" went RIGHT ("too
# the left" read as a complaint that it is too far left); "to much speed" asked. The first list was written before
# the mechanism (all failed on main, three of them the wrong way or the wrong feature).

DICTATION = [
    ("its two fast", ["speed_decrease"]),
    ("way two close to the cup", ["obj_distance_increase:cup"]),
    ("it is two high over the bowl", ["z_cart_decrease"]),
    ("thats two slow honestly", ["speed_increase"]),
    ("its getting two near the jug", ["obj_distance_increase:water jug"]),
    ("a bit more too the right", ["y_cart_increase"]),            # went LEFT on main
    ("move it too the left a little", ["y_cart_decrease"]),       # went RIGHT on main
    ("shift over too the right", ["y_cart_increase"]),            # went LEFT on main
    ("to much speed near the apple", ["obj_speed_decrease:apple"]),   # moved FURTHER from the apple on main
    ("way to much speed", ["speed_decrease"]),
    # written after the mechanism, run once
    ("its two quick near the apple", ["obj_speed_decrease:apple"]),
    ("a little more pu please", ["z_cart_increase"]),
    ("go pu a bit", ["z_cart_increase"]),
    ("move it pu slightly", ["z_cart_increase"]),
    ("it has way too much speed by the bowl", ["obj_speed_decrease:bowl"]),
    ("slide it too the left", ["y_cart_decrease"]),
    ("its two near the apple", ["obj_distance_increase:apple"]),
    ("two slow mate", ["speed_increase"]),
    ("nudge it too the right", ["y_cart_increase"]),
    ("way two much speed", ["speed_decrease"]),
    # a second dictation list (12, run once after the mechanisms above: 9/12; "foreword" for forward, "hire" before
    # a place, "four me" for "for me" were then read)
    ("slower buy the cup", ["obj_speed_decrease:cup"]),
    ("move it foreword a bit", ["x_cart_increase"]),
    ("go a bit hire over the bowl", ["z_cart_increase"]),
    ("it's way two fast four me", ["speed_decrease"]),
    ("its to close too the bowl", ["obj_distance_increase:bowl"]),
    ("dont go sew fast", ["speed_decrease"]),
    # numbers and words that stay themselves
    ("the two close ones are fine", None),
    ("two slow passes please", None),
]


# a second fresh list of the three classes (30 lines, run once on the mechanisms above: 27/30; the two wrong ways,
# "your going to fast" FASTER and "your to close to the cup" CLOSER, were "to" for "too" after a subject or a verb in
# -ing, now read; "plz b more careful near da bowl" asked for "b": now "be", and it asks, as "be more careful near the
# bowl" does: further or slower)
SECOND_LIST = [
    ("slighlty higher please", ["z_cart_increase"]),
    ("moev it left a bit", ["y_cart_decrease"]),
    ("sloww down near the bowl", ["obj_speed_decrease:bowl"]),
    ("your going to fast", ["speed_decrease"]),                   # went FASTER
    ("your to close to the cup", ["obj_distance_increase:cup"]),  # went CLOSER
    ("you are to slow", ["speed_increase"]),
    ("its to far from the bowl", ["obj_distance_decrease:bowl"]),
    ("u r 2 close 2 the cup", ["obj_distance_increase:cup"]),
    ("ur 2 fast", ["speed_decrease"]),
    ("mor slow pls", ["speed_decrease"]),
    ("please, more far from the cup", ["obj_distance_increase:cup"]),
    ("it is too much fast", ["speed_decrease"]),
    ("more little fast please", ["speed_increase"]),
    ("is too near of the bowl", ["obj_distance_increase:bowl"]),
    ("make more slow near apple", ["obj_speed_decrease:apple"]),
    ("the arm is very near of jug, go more far", ["obj_distance_increase:water jug"]),
    ("closer 2 apple please", ["obj_distance_decrease:apple"]),   # "2" before a thing of the scene
    ("move 2 bowl a bit", ["obj_distance_decrease:bowl"]),
    ("plz b more careful near da bowl", None),
]


# texting (15 lines written before the mechanism: 12/15; "cn u go slwr", "go fstr", "thx, now slwr pls" were
# refused: a word typed without its vowels is the one direction word with those consonants (`typos`), "cn", "thx")
TEXTED = [
    ("pls go hgher", ["z_cart_increase"]),
    ("cn u go slwr", ["speed_decrease"]),
    ("gt closer 2 da cup", ["obj_distance_decrease:cup"]),
    ("ur way 2 close 2 the bowl", ["obj_distance_increase:bowl"]),
    ("go fstr", ["speed_increase"]),
    ("its 2 fast ngl", ["speed_decrease"]),
    ("thx, now slwr pls", ["speed_decrease"]),
    ("can u b quicker", ["speed_increase"]),
    # written after the mechanism, run once
    ("a bit fstr near the cup", ["obj_speed_increase:cup"]),
    ("hghr pls", ["z_cart_increase"]),
    ("go lwr a bit", ["z_cart_decrease"]),
    ("clsr 2 the bowl", ["obj_distance_decrease:bowl"]),
    ("slwr near the jug thx", ["obj_speed_decrease:water jug"]),
    ("lft a touch", None),          # "left" or "lift": the same consonants, so it asks
    ("stp near the cup", None),
]


@pytest.mark.parametrize("line, expected", TEXTED)
def test_texting(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("line, expected", SECOND_LIST)
def test_a_second_fresh_list(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("typed", ["the foreword of the book", "four cm lower", "go up four times"])
def test_homophones_outside_their_slot_stay(typed):
    from extract_chat.language.homophones import read_homophones

    assert read_homophones(typed)[0] == typed


@pytest.mark.parametrize("typed", ["it's going to close in on the cup", "its going to slow down", "plan b is fine",
                                   "we are going to move it", "keep 2 cm from the cup",
                                   "you are to slow down near the cup"])
def test_an_infinitive_and_a_number_stay(typed):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, ["cup", "bowl", "water jug", "apple"])[0] == typed


@pytest.mark.parametrize("line, expected", DICTATION)
def test_dictation_in_a_degree_slot(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


# --- direction and idiom words typed wrong (`language.typos`) -------------------------------------------------
# "froward" is a dictionary word (so it was never corrected), "closet" a common one, "acsend" had no target near it,
# "hugigng" and "taek" were no target's slips: each line asked or was refused. The first list was written before
# the mechanism (the five first lines failed on main).

DIRECTION_SLIPS = [
    ("go froward a touch", ["x_cart_increase"]),
    ("bring it froward slightly", ["x_cart_increase"]),
    ("acsend a little more", ["z_cart_increase"]),
    ("stop huggign the bowl", ["obj_distance_increase:bowl"]),
    ("closet to the jug", ["obj_distance_decrease:water jug"]),
    ("decsend a bit", ["z_cart_decrease"]),                       # (these passed on main already)
    ("tkae it slow near the cup", ["obj_speed_decrease:cup"]),
    # written after the mechanism, run once
    ("push it froward a little", ["x_cart_increase"]),
    ("dorp a bit lower", ["z_cart_decrease"]),
    ("get father from the jug", ["obj_distance_increase:water jug"]),
    ("neater to the bowl please", ["obj_distance_decrease:bowl"]),
    ("taek it slow by the cup", ["obj_speed_decrease:cup"]),
    ("stop huggin the apple", ["obj_distance_increase:apple"]),
    ("acsend a touch", ["z_cart_increase"]),
    ("be gentel near the bowl", ["obj_speed_decrease:bowl"]),
    # nouns stay nouns
    ("put it in the closet to the left", None),
]


@pytest.mark.parametrize("line, expected", DIRECTION_SLIPS)
def test_direction_and_idiom_slips(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


@pytest.mark.parametrize("typed", ["the froward please", "the closet to the cup", "the pu", "the fats are bad"])
def test_words_in_a_nouns_slot_stay_themselves(typed):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, ["cup", "bowl", "water jug", "apple"]) == (typed, ())


# --- a learner's English (`language.texting`, the reasons of `matcher`) ----------------------------------------
# "robot go more slow please, is scary" went FASTER (read as "the robot goes slower": a description, complained of);
# "is going very slowly, can be more rapid?" asked opposites ("is going very slowly" read as an order);
# "the robot it go too fast, i am afraid for the cup" asked what the fear should change. The first list was written
# before the mechanism (two failed on main, one the wrong way).

LEARNER = [
    ("robot go more slow please", ["speed_decrease"]),
    ("can be more slow?", ["speed_decrease"]),
    ("please robot, more rapid", ["speed_increase"]),
    ("is very fast, can be slow more?", ["speed_decrease"]),
    ("it go very near the cup, please go far", ["obj_distance_increase:cup"]),
    ("the arm it is too much near bowl", ["obj_distance_increase:bowl"]),
    ("i am afraid, robot go too quick", ["speed_decrease"]),
    ("is going very slowly, can be more quick?", ["speed_increase"]),        # asked opposites on main
    ("robot is go very high, more low please", ["z_cart_decrease"]),
    ("please make more distance to apple", ["obj_distance_increase:apple"]),
    ("why robot go so slow? more fast please", ["speed_increase"]),
    ("the robot it is very near to bowl, please keep the distance", ["obj_distance_increase:bowl"]),
    ("robot move more slow near cup, i am scared", ["obj_speed_decrease:cup"]),   # went FASTER near the cup on main
    # written after the mechanism, run once
    ("robot come more slow near bowl please", ["obj_speed_decrease:bowl"]),
    ("arm go more fast please", ["speed_increase"]),
    ("is moving very slow, please more quick", ["speed_increase"]),
    ("was going too high, please more low", ["z_cart_decrease"]),
    ("please keep distance, it go very near to apple", ["obj_distance_increase:apple"]),
    ("robot go more high please", ["z_cart_increase"]),
    ("is very fast, i am afraid for the apple", ["speed_decrease"]),
    ("machine move more slow please, i am nervous", ["speed_decrease"]),
    ("its way too quick, im worried about the bowl", ["speed_decrease"]),
    ("go lower, i am a bit scared for the apple", ["z_cart_decrease"]),
    # a third list (15, run once after the mechanisms above: 14/15; "robot you go very fast, please slow" went FASTER:
    # a learner's "you go very fast" describes, now "you're going very fast")
    ("robot you go very fast, please slow", ["speed_decrease"]),
    ("it is moving too much quick near the bowl", ["obj_speed_decrease:bowl"]),
    ("i want that robot go more far from cup", ["obj_distance_increase:cup"]),
    ("is possible more fast?", ["speed_increase"]),
    ("it pass very close the apple, more far please", ["obj_distance_increase:apple"]),
    ("is too much high, you can go down?", ["z_cart_decrease"]),
    ("it touch almost the jug, please more distance", ["obj_distance_increase:water jug"]),
    # written after that fix, run once
    ("you go too close to the cup", ["obj_distance_increase:cup"]),
    ("u go way too slow", ["speed_increase"]),
    ("robot, you move so fast, i am scared", ["speed_decrease"]),
    ("you go very close the bowl, more far please", ["obj_distance_increase:bowl"]),
    # descriptions stay descriptions, questions stay questions
    ("robot go too fast", ["speed_decrease"]),
    ("robot go very slow", ["speed_increase"]),
    ("is it going slower now?", None),
    ("i am worried about the bowl", None),
]


@pytest.mark.parametrize("line, expected", LEARNER)
def test_a_learners_english(matcher, demo, line, expected):
    judged(matcher.match(line, demo), expected)


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 20 and len(said) > 1000
    assert not sorted(ours & said)
