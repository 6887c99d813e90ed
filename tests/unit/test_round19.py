"""Issue 14 and 15, nineteenth round: mends found on round 19's validation set and the tuning files, tested on fresh
wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val19.md`) or a tuning file, written here in
words that are in no data file (`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the
line it mends and the nearby line it must leave as it was. Every mended line here was checked against main before the
mend (it read otherwise there); the lines marked "as before" read the same on main and guard the rule's edge.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # "no" and a comparative alone: "no, slower" or "no slower than this": opposite readings, so it asks
    ("no slower please", None),                                            # main went FASTER
    ("no higher thanks", None),                                            # main went DOWN
    ("no, slower please", ["speed_decrease"]),                             # as before: the comma says it
    # please of other languages opening a request without its comma
    ("palihug the cup is too close, keep away from it", ["obj_distance_increase:cup"]),   # main refused a task
    ("chonde go a bit lower", ["z_cart_decrease"]),                        # as before
    # a thing taken by its part is a grasp
    ("could the arm take the cup by the rim?", None),                      # main went CLOSER to the cup
    ("take the scenic route by the edge of the table", None),              # as before: a way taken, no grasp
    # "bounces too near" says how it goes there; a bounce asked for stays a shape
    ("it bounces too near the jug, give it more room", ["obj_distance_increase:water jug"]),   # main refused
    ("make it bounce past the bowl", None),                                # as before
    # the helm's "steady as you go" is no speed over time
    ("steady as you go, a bit slower", ["speed_decrease"]),                # main refused a speed profile
    # a task only pictured, over the whole motion's time
    ("it's slow enough to knit a scarf while it runs, quicker", ["speed_increase"]),   # main asked
    # a state said twice after its subject is "very"
    ("it slow slow near the jug", ["obj_speed_increase:water jug"]),       # main went SLOWER there
    ("it fast fast", ["speed_decrease"]),                                  # main went FASTER
    ("wha happen? it slow slow, quicken it", ["speed_increase"]),          # main asked "opposites"
    # after a complaint of the speed the same way, a bare "bring it down" is the speed's
    ("much too quick, bring it down a touch", ["speed_decrease"]),         # main also went DOWN
    ("too high, ease it down a touch", ["z_cart_decrease"]),               # as before
    # a simile before the way, or opening the line
    ("easy, like climbing up a ladder, slower", ["speed_decrease"]),       # main also went UP
    ("like stepping down off a kerb, go higher", ["z_cart_increase"]),     # main asked
    # a theatre's cues and lights: never the motion
    ("curtain up! a bit to the left", ["y_cart_decrease"]),                # main also went UP
    ("the lights went down, bring it closer to the cup", ["obj_distance_decrease:cup"]),   # as before
    # good enough somewhere, beside the request for another place
    ("quick enough near the jug, slower near the apple", ["obj_speed_decrease:apple"]),   # main asked
    ("not quick enough near the jug", ["obj_speed_increase:water jug"]),   # as before: negated, the complaint

    # round 19's sweeps: "plus" joins two changes; two different speed words are no speed over time
    ("further from the bowl plus a touch higher", ["obj_distance_increase:bowl", "z_cart_increase"]),   # main refused
    ("a touch slower and quicker near the jug", ["speed_decrease", "obj_speed_increase:water jug"]),    # main refused
    ("quicker and quicker", None),                                         # as before: a speed over time
]

FEEDING = [
    ("his mouth can't quite reach the spoon", ["obj_distance_decrease:mouth"]),   # main went FURTHER
    ("back the spoon off from his mouth a bit", ["obj_distance_increase:mouth"]),  # main went BACK
    ("ease off close to his chin", None),                                  # as before: no chin in the scene
]


@pytest.mark.parametrize(("line", "expected"), FEEDING)
def test_round_19_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_19_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in [*DEMO, *FEEDING] if line.lower() in said]


def test_no_and_a_comparative_asks_with_both_readings(matcher, demo):
    r = matcher.match("no quicker please", demo)
    assert r.needs_clarification and not r.features
    assert '"no, quicker"' in r.question and '"no quicker than it is now"' in r.question


def test_a_thing_never_the_motion_is_said_in_the_notes(matcher, demo):
    r = matcher.match("the music went up too fast, go slower", demo)
    assert [f.feature.id for f in r.features] == ["speed_decrease"]
    assert any("never the motion" in n for n in r.notes)


def test_half_that_again_after_half_the_speed_halves_it_again(new_session):
    """val19: "half that again" after "half the speed" was x0.71 (half the change, on top); every writer of our data
    reads it as the same halving again."""
    session = new_session("demo.json", robot="xarm6")
    d0 = session.current.plan.duration_s
    assert session.handle("go at half the speed").kind == "applied"
    d1 = session.current.plan.duration_s
    reply = session.handle("half that again")
    assert reply.kind == "applied", reply.text
    assert d1 / d0 == pytest.approx(2.0, rel=1e-3)
    assert session.current.plan.duration_s / d1 == pytest.approx(2.0, rel=1e-3)


def test_half_that_again_after_a_length_is_still_half_of_it_on_top(new_session):
    session = new_session("demo.json")
    session.handle("lower it 4 cm")
    assert session.handle("half that again").kind == "applied"   # as before: 2 cm more (`test_amounts5`)


def test_a_repair_whose_amount_is_in_words_never_keeps_the_old_amount(matcher, demo):
    r = matcher.match("left 2 cm, sorry, right three cm", demo)   # as before: it asks (never "right 2 cm")
    assert [(f.feature.id, f.amount) for f in r.features] in ([], [("y_cart_increase", pytest.approx(0.03))]), r.notes


@pytest.mark.parametrize(("line", "amount", "feature"), [
    ("up 3 cm, sorry, up 4 cm", 0.04, "z_cart_increase"),          # main asked: two amounts for one change
    ("left 2 cm, sorry, right 3 cm", 0.03, "y_cart_increase"),     # main went RIGHT 2 cm: the amount mended lost
    ("up 2 cm no wait down", 0.02, "z_cart_decrease"),             # as before: the way mended, the amount kept
])
def test_a_repair_that_says_its_amount_restates_the_change(matcher, demo, line, amount, feature):
    result = matcher.match(line, demo)
    assert [(f.feature.id, f.amount) for f in result.features] == [(feature, pytest.approx(amount))], result.notes


AFTER_SET_19 = [
    # Hawaiian Pidgin (`language.hawaii_pidgin`)
    ("dat ting stay choke fast, ease off", ["speed_decrease"]),            # as before
    ("shoots, lift um up little bit", ["z_cart_increase"]),                # "shoots" read as a speed on main
    ("stay close to the jug", ["obj_distance_decrease:water jug"]),         # as before: the English order
    # a thing that is never the motion, said in one clause, or where it was
    ("the queue at the bakery was so slow today", None),                   # main went FASTER
    ("the apples went down a treat at the fete", None),                    # main went DOWN
    ("that bowl took me all week", None),                                  # main went FASTER near the bowl
    # a thing left at a place; a speed more and more
    ("lower, then drop it at the bowl", None),                             # main went LOWER: half the line
    ("further from the jug, slowing down more and more", None),            # main went further and slower
    # a road's number is no amount; Detroit's "doe"; similes of a thing or of the speaker
    ("faster, it crawls like the A1 on a bank holiday", ["speed_increase"]),   # as before
    ("it's a bit near the bowl doe, give it room", ["obj_distance_increase:bowl"]),   # main refused a "bowl doe"
    ("it's dragging like a cart with no wheels, quicker", ["speed_increase"]),   # as before
    ("it's moving like I'm climbing up a ladder, faster please", ["speed_increase"]),   # main asked
    # a time after "by" is no end point
    ("it's that slow we'll finish by teatime, speed up", ["speed_increase"]),   # main refused an end point
    ("finish by the apple", None),                                         # as before: an end point
    # the speed said in set 19's languages
    ("kahora near the cup", ["obj_speed_decrease:cup"]),                   # main asked
    ("noki noki past the cup", ["obj_speed_increase:cup"]),                # main asked
    ("malembe, that is how we say hello", None),                           # a lone "malembe" opens a remark too
]


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_19)
def test_round_19_mends_after_set_19(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_set_19_lines_are_fresh():
    said = tuning_utterances()
    assert not [line for line, _ in AFTER_SET_19 if line.lower() in said]


@pytest.mark.parametrize(("line", "plain"), [
    ("**1.25x** the current speed", "1.25x the current speed"),
    ("`left` by 3 cm", "left by 3 cm"),
    ("- go higher", "go higher"),
    ("*slower* please", "slower please"),
    ("move 5*2 cm", "move 5*2 cm"),                    # a lone star stays
    ("closer to the water_jug", "closer to the water_jug"),   # so does an underscore inside a word
])
def test_markdown_marks_are_taken_off(line, plain):
    from extract_chat.language.matcher import clean_utterance

    assert clean_utterance(line) == plain


def test_a_follow_up_with_hawaiian_pidgin_and_address(new_session):
    session = new_session("demo.json")
    assert session.handle("move it 2 cm to the left").kind == "applied"
    assert session.handle("brah, anodda 2 cm").kind == "applied"          # refused on main


def test_back_with_its_amount_before_a_side_is_that_side(matcher, demo):
    r = matcher.match("back 2 cm to the left", demo)
    assert [(f.feature.id, f.amount) for f in r.features] == [("y_cart_decrease", pytest.approx(0.02))], r.notes
