"""Issue 14 and 15, fifteenth round: mends found on round 15's validation set, tested on fresh wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val15.md`), written here in words that
are in no data file (`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the line it
mends and the nearby line it must leave as it was.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line


@pytest.mark.parametrize(("line", "expected"), [
    # a learner's bare verb before a way is an order ("let it go ..."), not a description to remedy
    ("it go a bit more to the right", ["y_cart_increase"]),
    ("the arm go a little higher", ["z_cart_increase"]),
    ("it go up way too much", ["z_cart_decrease"]),                    # a degree word keeps it a complaint
    # Caribbean "doan" is "don't", not a slip of "down"
    ("doan rush it", ["speed_decrease"]),
    # a letter typed twice
    ("shift it a tad lefft", ["y_cart_decrease"]),
    ("it is sooo sloww", ["speed_increase"]),
    ("waay too high", ["z_cart_decrease"]),
    # a word no English list has, after a name at a clause's end: a particle or a word of address
    ("move away from the cup habibi", ["obj_distance_increase:cup"]),
    ("closer to the apple kanka, please", ["obj_distance_decrease:apple"]),
    ("further from the cup holder", None),                             # a real noun: another thing, refused
    # "drop it down" said alone is the arm's height; onto a thing it is a release
    ("it sits too high over the table, drop it down", ["z_cart_decrease"]),
    ("drop it down on the apple", None),
    # a simile between two parts is left out, the part after it kept
    ("a bit higher, like lifting a kite, please", ["z_cart_increase"]),
    ("drift a touch lower, like a leaf settling", ["z_cart_decrease"]),   # a thing doing it
    ("speed it up and lift it a smidge", ["speed_increase", "z_cart_increase"]),  # "speed it up" names no speed noun
    # "right" = fully after a verb of easing
    ("ease right off by the apple", ["obj_speed_decrease:apple"]),
    # how soon after a verb of repair is no speed
    ("it's much too close to the apple, sort that out quick", ["obj_distance_increase:apple"]),
    # where the motion ends is an end point, not a cut before "nearer"
    ("the arm should finish its journey nearer the cup", None),
    ("end the motion 3 cm beyond the apple", None),
    # asleep is too slow
    ("honestly it's half asleep", ["speed_increase"]),
])
def test_round_15_validation_mends(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), [
    # an exclamation of another language before its comma, a word of address before a statement
    ("alamak, much too slow and much too low, quicker and higher please", ["speed_increase", "z_cart_increase"]),
    ("dude it's too low and too quick", ["z_cart_increase", "speed_decrease"]),
    # a last clause that asks for the changes before it
    ("too slow. too low. sort out both", ["speed_increase", "z_cart_increase"]),
    # how it is, then its remedy said as a verb
    ("proper slow, my tea's gone cold, hurry it up", ["speed_increase"]),
    ("awfully high, bring it down", ["z_cart_decrease"]),
    # a negative question asks for the change
    ("couldn't it sit a touch higher", ["z_cart_increase"]),
    ("this is taking an age, could it not speed up", ["speed_increase"]),
    ("couldn't it go quite so fast", ["speed_decrease"]),            # a degree word keeps the negation
    ("can it not sweep past the apple so closely", ["obj_distance_increase:apple"]),
    # a quantity made more or less, in the passive, or with a noun before the speed
    ("the standoff from the apple needs to be increased", ["obj_distance_increase:apple"]),
    ("cut the approach speed around the apple", ["obj_speed_decrease:apple"]),
    # a state said of a moment is a profile, not a complaint
    ("begin slow, then quicken", None),
    ("slow down for two seconds, then hurry up", None),       # an order, then another: a profile, no state
    # the speed, the revs, the beat or a wait said too high is no height
    ("arm, velocity too high, cut it", ["speed_decrease"]),
    ("the revs are way too high", ["speed_decrease"]),
    ("take the bpm down a notch", ["speed_decrease"]),
    ("the lag by the apple is too long", ["obj_speed_increase:apple"]),
    # the speed kept, the downside of it, a hurry denied with its "up"
    ("keep up the pace and go left", ["y_cart_decrease"]),
    ("the downside is it's sluggish, speed it up", ["speed_increase"]),
    ("there's no need to hurry up, ease off", ["speed_decrease"]),
    # another thing said of, beside the speaker's own life and no order: nothing moves; beside a complaint, the complaint
    ("the printer downstairs is down again", None),
    ("my knees are killing me from kneeling all day", None),
    ("my gran is nervous, way too quick", ["speed_decrease"]),
    # a speed before every turn is a profile; laps are a shape; a position word before a noun names a thing
    ("ease off before every single bend", None),
    ("do three laps round the apple", None),
    ("slower near the side cabinet", None),
    # settling lower is the height, no end point; a complaint asked as a question is a complaint
    ("settle it a touch lower", ["z_cart_decrease"]),
    ("settle beside the apple", None),
    ("is it just me or is this horribly sluggish?", ["speed_increase"]),
    # the speed of the robot is the speed's, said not enough
    ("the velocity of the arm is inadequate, raise it please", ["speed_increase"]),   # "it" is the speed
    ("the pace is much too low, boost it", ["speed_increase"]),
    ("the speed is fine, lift it", ["z_cart_increase"]),
    # a question with an aside after its comma is still a question
    ("how high can it reach, out of curiosity?", None),
    ("how about slower, then", ["speed_decrease"]),          # a suggestion stays one
    # a slip right after a learner's bare verb may be the way
    ("mek it go hihger", ["z_cart_increase"]),
])
def test_round_15_tuning_mends(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), [
    ("lower it a touch, the audience sees it over the curtain", ["z_cart_decrease"]),
    ("we want it higher, the crowd can't see it over the lamp", ["z_cart_increase"]),
    ("a bit further left, the lamp is right there", None),   # the thing near the path: still blocks (scope9)
    # (round 16: the arm in the way of the speaker's own thing is the reason for the way asked, as set 14's "move it
    # right a bit its in the way of my monitor" reads)
    ("lift it a touch, it's in the way of my lamp", ["z_cart_increase"]),
    ("slower, the lamp is right there", None),          # a speed beside a place: maybe the speed there, refused
    ("go higher, mind the lamp", None),                 # an order about the thing the scene lacks
    ("a bit further left, and away from the lamp", None),
    ("a touch higher and don't hit the lamp", None),    # a negated contact is an order about it: half doable
    ("higher, and give the lamp more room", None),
])
def test_a_thing_the_scene_lacks_beside_a_way_to_go_is_its_reason(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    check_line(matcher, demo, line, expected)
    if expected:
        assert any(" is said as context" in n for n in result.notes), result.notes


@pytest.mark.parametrize(("line", "expected"), [
    ("the spon is way too low", ["z_cart_increase"]),      # the tool's name slipped, in a noun's slot: not "spin"
    ("spon much too quick", ["speed_decrease"]),
    ("spin the spoon", None),                               # a turn of the tool: refused
])
def test_the_tools_name_slipped_is_the_tool(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


MANDREL = {"objects": [{"name": "ring mandrel", "position": [0.45, 0.1, 0.05]},
                       {"name": "water jug", "position": [0.4, -0.1, 0.05]}]}


@pytest.mark.parametrize(("line", "expected"), [
    ("a touch further from the silver ring", None),      # a word of a name, not its head, with a word before it
    ("a touch further from the mandrel", ["obj_distance_increase:ring mandrel"]),
    ("slower by the cold water jug", ["obj_speed_decrease:water jug"]),   # a word before the whole name describes it
])
def test_a_word_of_a_name_said_as_another_thing(matcher, line, expected):
    from extract_chat.evaluation.devset import _inline_scene

    check_line(matcher, _inline_scene(MANDREL, "test"), line, expected)


def test_a_follow_up_with_a_word_of_another_language_after_a_comma(demo_session):
    s = demo_session
    assert s.handle("lower it 2 cm").kind == "applied"
    r = s.handle("1 cm more, mijo")
    assert r.kind == "applied", r.text


def test_a_slip_after_the_comma_is_mended_not_dropped():
    from extract_chat.language.discourse import strip_discourse

    assert strip_discourse("go up, fastr")[0] == "go up, fastr"   # the typo reader mends it later
    assert strip_discourse("nudge it up a smidgeon, mijo")[0] == "nudge it up a smidgeon"


def test_fresh_lines_are_in_no_data_file():
    from tests.conftest import module_strings, tuning_utterances

    assert not sorted((module_strings(__file__) - {"undo"}) & tuning_utterances())


@pytest.mark.parametrize(("line", "feature", "metres"), [
    ("it sits 3 cm too far right, shift it left by 3 cm", "y_cart_decrease", 0.03),   # the fault's amount is the remedy's
    ("it's 15 mm out, bring it down 15 mm", "z_cart_decrease", 0.015),
])
def test_one_amount_said_of_the_fault_and_of_the_remedy(matcher, demo, line, feature, metres):
    result = matcher.match(line, demo)
    assert [f.feature.id for f in result.features] == [feature], result.notes
    assert result.features[0].amount == pytest.approx(metres)


def test_the_beat_doubled_is_the_speed(matcher, demo):
    result = matcher.match("could you double the bpm", demo)
    assert [f.feature.id for f in result.features] == ["speed_increase"], result.notes


# --- after set 15's measurement (set 15 then tuning data; fresh wordings) ---------------------------------------


@pytest.mark.parametrize(("line", "expected"), [
    ("could it hurry up around the apple?", ["obj_speed_increase:apple"]),     # the "up" of "hurry up" kept
    ("down the line it gets too quick, ease off", ["speed_decrease"]),           # an idiom, no height
    ("it's flailing left, right and centre far too fast, calm down", ["speed_decrease"]),
    ("let's circle back on that. a touch lower", ["z_cart_decrease"]),         # a meeting's idiom, no shape
    ("circle round the apple", None),                                           # a shape: refused
    ("we're above the speed limit, take it down", ["speed_decrease"]),          # "it" is the speed
    ("quicker overall, but a gentle start", None),                              # a profile: refused
    ("it's rushing ahead of us, slower", ["speed_decrease"]),                   # no forward
    ("oh brilliant, it nearly clipped the apple. further from it please", ["obj_distance_increase:apple"]),
    ("hang on - can you hear me - make it a bit faster", ["speed_increase"]),   # a call's asides, no amount
    ("sorry, i was just jotting a number down", None),                        # an apology is no opener to cut
    ("in a meeting with the supplier, go a touch higher", ["z_cart_increase"]),  # the supplier is context
])
def test_round_15_report_mends(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)

