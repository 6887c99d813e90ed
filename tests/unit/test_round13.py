"""Round 13, found on its validation set (`notes/val13.md`, written blind by a helper; the report set 13 was
frozen beside it and is not read here):

- one state denied and its opposite said ("it is not too slow, it is too fast") asked every time
  (`language.denied_state`); the learned reader offered the denied way on such lines of set 12;
- a term of address after the request ("slower past the spray bottle hun") was refused as an absent
  "spray bottle hun", and made a follow-up ("another 10 percent, boy") no follow-up (`discourse._TAIL`);
- an hour ("sorry its 4am, its too fast") was read as an amount and asked about (`intensity._EVENT_TIME_RE`);
- the tool named before a verbless change ("the spoon 2 cm higher and 25 percent slower") made the part
  unreadable and the line asked (`discourse._TOOL_FIRST`);
- a Geordie "divvent" (don't) was lost once the address "pet" was read (`language.dialect_words`): it went CLOSER;
- a Singlish particle after a follow-up ("one more centimetre lah", round 12's note) was no follow-up.

Every line here is fresh (in no data file)."""

from __future__ import annotations

import pytest

from extract_chat.language.denied_state import read_denied_state
from tests.conftest import acts, moves_nothing, tuning_utterances

DENIED_THEN_SAID = [
    ("it's not too high, it is too low", ["z_cart_increase"]),
    ("it isn't too quick, it's too slow", ["speed_increase"]),
    ("honestly it is not too fast, it is too slow", ["speed_increase"]),
    ("it's not too far right, it's too far left", ["y_cart_increase"]),
    ("it isn't too near the bowl, it's too far from it", ["obj_distance_decrease:bowl"]),
    ("it's not far from the water jug, it's too close", ["obj_distance_increase:water jug"]),
    ("the arm isn't too low, it's way too high", ["z_cart_decrease"]),
]
"""Both ways of every axis, with an object carried from the denied clause, a hedge and a degree."""

LEFT_TO_THE_RULES = [
    "it isn't too fast, but it's not too slow either",  # two limits, no request
    "not too high and not too low",
]


@pytest.mark.parametrize(("line", "expected"), DENIED_THEN_SAID)
def test_the_state_said_is_what_changes(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    acts(result, expected)
    assert any("only rules out the other way" in n for n in result.notes), result.notes


@pytest.mark.parametrize("line", LEFT_TO_THE_RULES)
def test_other_denials_are_not_rewritten(matcher, demo, line):
    assert read_denied_state(line, ["cup", "bowl"]) == (line, None)
    moves_nothing(matcher.match(line, demo))


def test_a_state_of_another_axis_said_after_a_denial_is_what_changes(matcher, demo):
    """Round 20 (val20, a blind writer: "it's not too low, it's too fast" is slower): a denial of one axis, then a state of
    another, is read as the state said (round 13 left it to the rules, which asked)."""
    result = matcher.match("it's not too slow, it's too high", demo)
    acts(result, ["z_cart_decrease"])
    assert any("says what is fine" in n for n in result.notes), result.notes


def test_the_object_goes_with_the_state_said():
    out, note = read_denied_state("it isnt too far from the cup, its too close", ["cup", "bowl"])
    assert out == "its too close to the cup" and note
    out, _ = read_denied_state("it's not too close to the bowl, it's too far from it", ["cup", "bowl"])
    assert out == "it's too far from the bowl"


ADDRESSED = [
    ("a little lower hun", ["z_cart_decrease"]),
    ("keep clear of the bowl, love", ["obj_distance_increase:bowl"]),
    ("slower by the apple my dear", ["obj_speed_decrease:apple"]),
    ("closer to the cup, boss", ["obj_distance_decrease:cup"]),
]
STILL_AN_OBJECT = [("move away from the boy", "boy"), ("get closer to that pet", "pet")]


@pytest.mark.parametrize(("line", "expected"), ADDRESSED)
def test_a_term_of_address_is_left_out(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


@pytest.mark.parametrize(("line", "word"), STILL_AN_OBJECT)
def test_a_word_after_the_or_that_stays_a_thing(matcher, demo, line, word):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert any(word in u for u in result.unsupported), result.unsupported  # absent, never mapped to another


def test_geordie_dont_keeps_its_negation(matcher, demo):
    acts(matcher.match("divvent gan near the bowl pet", demo), ["obj_distance_increase:bowl"])


@pytest.mark.parametrize(("line", "expected"), [
    ("it's 2am and it's too quick, slow it", ["speed_decrease"]),
    ("a bit higher, it's 11 pm here", ["z_cart_increase"]),
])
def test_an_hour_is_no_amount(matcher, demo, line, expected):
    result = matcher.match(line, demo)
    acts(result, expected)
    assert all(f.amount is None for f in result.features)


def test_the_tool_named_before_a_verbless_change(matcher, demo):
    result = matcher.match("the spoon 3 cm lower and 10 percent faster", demo)
    acts(result, ["z_cart_decrease", "speed_increase"])
    assert result.features[0].amount == pytest.approx(0.03)


@pytest.mark.parametrize("follow", ["another 2 cm lah", "2 cm more, love", "and another 2 cm, boss"])
def test_a_follow_up_with_a_particle_or_an_address(demo_session, follow):
    s = demo_session
    assert s.handle("go up 2 cm").kind == "applied"
    r = s.handle(follow)
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == ["z_cart_increase"]


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    lines = [*(a for a, _ in DENIED_THEN_SAID), *LEFT_TO_THE_RULES, *(a for a, _ in ADDRESSED),
             *(a for a, _ in STILL_AN_OBJECT), "divvent gan near the bowl pet", "it's 2am and it's too quick, slow it",
             "a bit higher, it's 11 pm here", "the spoon 3 cm lower and 10 percent faster"]
    assert not [line for line in lines if line in said]


@pytest.mark.parametrize("line", ["now it's lower, perfect", "oh nice, it's quicker now, thanks"])
def test_an_approval_is_offered_no_change(matcher, demo, line):
    """The rules ask at a low similarity before their approval check: the learned reader offered "lower" for
    "now it's lower, perfect" (mend13 saw it)."""
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert not result.offer, result.notes


SAID_ANOTHER_WAY = [
    ("a bit lower, like you're sliding under a shelf", "demo", ["z_cart_decrease"]),   # a simile: no grasp, no shelf
    ("go a touch higher, like stepping over a puddle", "demo", ["z_cart_increase"]),
    ("the altitude is too low, raise it", "demo", ["z_cart_increase"]),               # a height by another name
    ("widen the separation from the bowl", "demo", ["obj_distance_increase:bowl"]),
    ("redcue the speed", "demo", ["speed_decrease"]),                                  # a typo of "reduce"
    ("slower near the mouth of my grandma", "feeding", ["obj_speed_decrease:mouth"]),  # whose mouth: no absent grandma
]
STILL_ASKED_OR_REFUSED = [
    "up all night, so sorry",               # awake: no height, no speed
    "like watching paint dry",              # the simile IS the request: left to the speed idioms (it asks or acts faster)
]


@pytest.mark.parametrize(("line", "scene", "expected"), SAID_ANOTHER_WAY)
def test_other_ways_of_saying_a_change(matcher, request, line, scene, expected):
    acts(matcher.match(line, request.getfixturevalue(scene)), expected)


def test_up_all_night_is_no_height(matcher, demo):
    result = matcher.match(STILL_ASKED_OR_REFUSED[0], demo)
    moves_nothing(result)


def test_a_simile_that_is_the_request_is_kept():
    from extract_chat.language.similes import drop_trailing_simile

    assert drop_trailing_simile(STILL_ASKED_OR_REFUSED[1]) == (STILL_ASKED_OR_REFUSED[1], None)
    assert drop_trailing_simile("it's like watching paint dry, speed up")[1] is None
    assert drop_trailing_simile("slower, like carrying soup")[0] == "slower"


def test_more_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    lines = [*(a for a, _, _ in SAID_ANOTHER_WAY), *STILL_ASKED_OR_REFUSED]
    assert not [line for line in lines if line in said]


STATE_THEN_REMEDY = [
    ("well slow mate, quicker", ["speed_increase"]),
    ("fast. slower please", ["speed_decrease"]),
    ("this one low, higher", ["z_cart_increase"]),
    ("a million times faster", ["speed_increase"]),  # a large number word is a factor (capped, with the reason)
]
LEFT_AS_SAID = ["slower, faster", "still fast, faster", "slow near the cup, faster after it", "not slow, faster"]


@pytest.mark.parametrize(("line", "expected"), STATE_THEN_REMEDY)
def test_a_bare_state_then_its_remedy(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_a_large_number_word_is_a_factor(matcher, demo):
    (change,) = matcher.match("a million times faster", demo).features
    assert change.factor == pytest.approx(1e6)


@pytest.mark.parametrize("line", LEFT_AS_SAID)
def test_other_pairs_are_left_as_said(line):
    from extract_chat.language.state_then_remedy import read_state_then_remedy

    assert read_state_then_remedy(line, ["cup"]) == (line, None)


def test_state_lines_are_fresh():
    said = tuning_utterances()
    assert not [line for line in [*(a for a, _ in STATE_THEN_REMEDY), *LEFT_AS_SAID] if line in said]


# --- found on set 13 after its one measurement (tuning data then: no blind figure) ---------------------------------

MANNER_IS_NO_SPEED = [
    ("ease it a touch higher, smoothly", ["z_cart_increase"]),
    ("delicately, slide a bit to the right", ["y_cart_increase"]),
    ("tenderly come closer to the bowl", ["obj_distance_decrease:bowl"]),
]
MANNER_KEPT = [("gently past the cup", None), ("gently, and slower", ["speed_decrease"])]
SPEED_IT = [
    ("way too much speed on that, take it down", ["speed_decrease"]),
    ("the pace is sluggish, crank it up", ["speed_increase"]),
    ("slow him down a bit", ["speed_decrease"]),
]


@pytest.mark.parametrize(("line", "expected"), MANNER_IS_NO_SPEED)
def test_a_word_of_manner_beside_a_move_is_no_speed(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_a_word_of_manner_alone_or_with_a_speed_stays():
    from extract_chat.language.similes import drop_manner

    for line, _ in MANNER_KEPT:
        assert drop_manner(line) == (line, None)


@pytest.mark.parametrize(("line", "expected"), SPEED_IT)
def test_it_is_the_speed_the_line_names(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_it_is_the_height_when_the_speed_is_fine(matcher, demo):
    acts(matcher.match("the pace is fine now, bring it down", demo), ["z_cart_decrease"])


def test_a_speed_kept_perfectly_constant_is_a_profile(matcher, demo):
    result = matcher.match("bit quicker, but hold the pace completely steady", demo)
    moves_nothing(result)
    assert any(u.startswith("speed profile") for u in result.unsupported), result.unsupported


def test_set13_lines_are_fresh():
    said = tuning_utterances()
    lines = [*(a for a, _ in (*MANNER_IS_NO_SPEED, *MANNER_KEPT, *SPEED_IT)), "the pace is fine now, bring it down",
             "bit quicker, but hold the pace completely steady"]
    assert not [line for line in lines if line in said]


@pytest.mark.parametrize(("line", "expected"), [
    ("by my reckoning it wants to go 3 cm lower", ["z_cart_decrease"]),   # the speaker's reckoning: no absent "reckoning"
    ("by my count, the bowl is too close, further from it", ["obj_distance_increase:bowl"]),
    ("keep at least 18 cm from the cup, gently", ["obj_distance_increase:cup"]),  # manner beside a minimum distance
    ("2 cm further left, krub", ["y_cart_decrease"]),
])
def test_found_on_set13_amounts(matcher, demo, line, expected):
    acts(matcher.match(line, demo), expected)


def test_set13_amount_lines_are_fresh():
    said = tuning_utterances()
    lines = ["by my reckoning it wants to go 3 cm lower", "by my count, the bowl is too close, further from it",
             "keep at least 18 cm from the cup, gently", "2 cm further left, krub"]
    assert not [line for line in lines if line in said]
