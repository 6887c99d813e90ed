"""Issues 14 and 15, twenty-third round: mends of set 22's misses read after its measurement (round 22's note lists
them) and of round 23's validation set (`notes/val23.md`), tested on fresh wordings, each beside a nearby line it must
leave as it was.

Every line is in no data file (`test_fresh_lines_are_in_no_data_file`) and was checked on main before the mend
(f2bce74: the comment says how it read there). The set-23 mends came after its blind measurement: no blind figure.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # a factor of "it" that names no speed and no amount the change can take asks (`matcher._factor_of_what`)
    ("too quick, double it", None),                                      # main went slower by the plain step
    ("a bit too low, double it", None),                                  # main went up by the plain step
    ("further from the apple, and triple it", None),                     # main went further by the plain step
    ("still too slow, so double it", ["speed_increase"]),                # as before: the speed's
    ("too quick, halve it", ["speed_decrease"]),                         # as before: the speed's
    # a hedge between commas after a verb of being is an aside (`brackets.join_comma_hedge`)
    ("it might be, perhaps, a touch close to the bowl", ["obj_distance_increase:bowl"]),
    ("this is, i think, rather too high", ["z_cart_decrease"]),          # as before
    ("it is a shade close to the bowl", ["obj_distance_increase:bowl"]),  # as before
    # speed added or taken off (`polarity`)
    ("blend in some tempo", ["speed_increase"]),                         # main asked
    ("add a dash of pace", ["speed_increase"]),                          # main asked
    ("lower softly, add some pace", None),                               # main went SLOWER and dropped the pace
    ("take a little pace off", ["speed_decrease"]),                      # as before
]

VAL23_DEMO = [
    # a countdown is no amount (`countdowns`)
    ("three, two, one, and a little lower please", ["z_cart_decrease"]),     # main asked how much
    ("five, four... further from the bowl", ["obj_distance_increase:bowl"]),  # main asked how much
    ("3, 2 cm higher", None),                                                # as before: two amounts
    # Early Modern English (`dialect_words`); a verb of speed no reader took (`Matcher._whole_or_nothing`)
    ("slow thy movement and go right a little", ["speed_decrease", "y_cart_increase"]),  # main went right only
    ("slow zork pace and rise a little", None),                              # main rose only
    # "pinch back" is no gripper (`unsupported`)
    ("pinch back the pace, it's racing", ["speed_decrease"]),                # main refused a gripper
    ("pinch the cup", None),                                                 # as before
    # a comparative of speed "towards" a thing is the speed there (`local_speed`)
    ("slower towards the apple", ["obj_speed_decrease:apple"]),              # main also went CLOSER
    ("faster towards the bowl", ["obj_speed_increase:bowl"]),                # main also went CLOSER
    ("slower towards the end", None),                                        # as before: a speed over time
    # a picture of the manner after a comma (`similes`)
    ("a bit left, the way a cat creeps", ["y_cart_decrease"]),               # main asked
    ("further from the jug, as if it were boiling", ["obj_distance_increase:water jug"]),  # as before
    # thanks for waiting is no pause (`unsupported`)
    ("thank you for waiting, now a little higher", ["z_cart_increase"]),     # main refused a pause
    ("go left and wait for a second", None),                                 # as before
    # "take your time" mocked by the impatience after it (`polarity`)
    ("lovely, take your time, I haven't got all day", ["speed_increase"]),   # main asked
    ("take your time, we have all day", ["speed_decrease"]),                 # as before
    # "i mean" with a comma after it mends the line (`repairs`)
    ("faster, i mean, slower", ["speed_decrease"]),                          # main asked
    ("up, i mean, a bit lower", ["z_cart_decrease"]),                        # as before
    # a picture after a verb of nearness or of speed, before the order (`similes`); a greeting before a state
    # then its remedy (`state_then_remedy`), but not a count
    ("it's brushing the bowl like a cat against a leg, further from the bowl", ["obj_distance_increase:bowl"]),  # asked
    ("hiya, this thing moving fast like a train, slower please", ["speed_decrease"]),   # main asked
    ("one, it's low. two, it's low. raise it", ["z_cart_increase"]),         # as before
]

SET23_DEMO = [
    # after set 23's measurement: a complaint asked as a question (`rhetorical.read_complaint_question`)
    ("is it meant to be brushing the bowl like that?", ["obj_distance_increase:bowl"]),   # main: a question
    ("does it really have to crawl like this?", ["speed_increase"]),                      # main: a question
    ("who taught it to swing so high over the jug?", ["z_cart_decrease"]),                # main: a question
    ("is there a medal for racing past the bowl?", ["obj_speed_decrease:bowl"]),          # main: a question
    ("would it be too much to ask for a little more to the left?", ["y_cart_decrease"]),  # as before
    ("is it supposed to go left here?", None),                                            # as before: a question
    # a region "up in", "down in" is no way (`polarity`)
    ("it's always windy up in Orkney", None),                                             # main went DOWN
    ("go down in small steps", ["z_cart_decrease"]),                                      # as before
    # tying up is a task (`unsupported`)
    ("tie it up to the bowl", None),                                                      # main went CLOSER
    # "easing off" is slower; "nay" mends; "pick up there" gathers pace; a speed record is too fast
    ("easing off past the cup", ["obj_speed_decrease:cup"]),                              # main asked
    ("higher... nay, lower", ["z_cart_decrease"]),                                        # main asked
    ("it's slow by the bowl, could it pick up there", ["obj_speed_increase:bowl"]),       # main refused a grasp
    ("pick the apple up off the table", None),                                            # as before: a grasp
    ("great, another speed record near the jug", ["obj_speed_decrease:water jug"]),       # main: out of scope
    # an "if" that asks is no condition; "would serve it well" is no task
    ("I wonder if it could go a bit lower", ["z_cart_decrease"]),                         # as before
    ("go slower if it gets near the cup", None),                                          # as before: a condition
    ("a bit more to the right would serve it well", ["y_cart_increase"]),                 # main refused a task
]

FEEDING = [
    # who slumps sits lower: no height shown (`postures`)
    ("a little lower, she's slumped in her seat", ["z_cart_decrease"]),     # main asked
    ("she has to duck her head, it's too low", ["z_cart_increase"]),         # as before
    # leaning back beside a height asked for is why (`room_talk._person_reaches`, `postures.PERSON_SUBJECT`)
    ("grandpa leans back on the cushion, so take the spoon down a bit", ["z_cart_decrease"]),   # main asked
    ("he leans back in his seat, so bring the spoon lower", ["z_cart_decrease"]),                # main also FURTHER
    ("she leans back from it, so raise the spoon", ["z_cart_increase"]),                        # as before
    ("he leans back", ["obj_distance_increase:mouth"]),                                         # as before
]


@pytest.mark.parametrize(("line", "expected"), DEMO + VAL23_DEMO + SET23_DEMO)
def test_round_23_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), FEEDING)
def test_round_23_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line, _ in DEMO + VAL23_DEMO + SET23_DEMO + FEEDING if line.lower() in said]


def test_an_unread_factor_says_what_it_cannot_tell(matcher, demo):
    r = matcher.match("a bit too low, double it", demo)
    assert r.needs_clarification and r.reason == "amount" and not r.features
    assert "'double it'" in r.question and "haven't changed anything" in r.question
    assert any(n.startswith("last check: 'double it'") for n in r.notes)


@pytest.mark.parametrize(("line", "read"), [
    ("it might be, just possibly, a shade close", "it might be just possibly a shade close"),
    ("that's, honestly, too slow", "that's honestly too slow"),
    ("go left, perhaps, and up", None),          # not after a verb of being: the commas may part two clauses
])
def test_a_hedge_between_commas_is_read_inline(line, read):
    from extract_chat.language.brackets import join_comma_hedge

    out, note = join_comma_hedge(line)
    assert (out if note else None) == read


@pytest.mark.parametrize("line", ["another 1 cm, bey", "1 cm more, prithee"])
def test_a_word_of_address_closing_a_follow_up_is_no_part(new_session, line):
    """val23's amounts: "another 2 cm, sha" asked "'sha' is not clear on its own" (the session, real model)."""
    session = new_session()
    session.handle("raise it by 2 cm")
    before = session.current.trajectory.positions[-1].copy()
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    assert (session.current.trajectory.positions[-1] - before)[2] == pytest.approx(0.01, abs=1e-3)


@pytest.mark.parametrize("line", ["another 1 cm, no", "another 1 cm, the other way", "another 1 cm, stop"])
def test_a_closing_word_that_turns_or_stops_still_asks(new_session, line):
    session = new_session()
    session.handle("raise it by 2 cm")
    assert session.handle(line).kind != "applied"


def test_a_side_complained_of_as_too_much_is_no_disagreement():
    """The reader retrained on val23 read "too much to the right" as right at p=0.80; the rules' left remedies the
    complaint, so the gate does not ask (`second_reading._FAR_TO_A_SIDE`)."""
    from extract_chat.language.learned_reader import Reading
    from extract_chat.language.second_reading import disagreement

    assert disagreement(Reading("y_cart_increase", 0.95, ()), "y_cart_decrease", "too much to the right") is None
    assert disagreement(Reading("y_cart_increase", 0.95, ()), "y_cart_decrease", "move it over to the left") == "other_way"


@pytest.mark.parametrize("line", ["dont come any nearer to the bowl", "it shouldnt be this high", "cant be any lower"])
def test_a_turning_word_typed_without_its_apostrophe_is_still_turning(line):
    """The retrained reader read "dont go any higher" (the example session's line) as up at 0.80: the gate asked."""
    from extract_chat.language.learned_reader import Reading
    from extract_chat.language.second_reading import disagreement

    assert disagreement(Reading("obj_distance_decrease", 0.99, ()), "obj_distance_increase", line) is None



def test_an_amount_asked_as_too_much_to_ask_is_kept(matcher, demo):
    """Set 23's amounts: "is 1.5 cm higher too much to ask?" went up by the plain step, its amount read as a state
    after "is" and dropped without a word (`rhetorical._X_TOO_MUCH_TO_ASK`)."""
    r = matcher.match("is 3 cm further from the bowl too much to ask?", demo)
    assert [f.feature.id for f in r.features] == ["obj_distance_increase:bowl"]
    assert r.features[0].amount == pytest.approx(0.03)


@pytest.mark.parametrize("line", ["does it go too far left?", "does it move too fast near the bowl?"])
def test_a_yes_or_no_question_about_the_motion_stays_a_question(matcher, demo, line):
    """Only "does it have to ..." (or "why does it", "must it") is a complaint asked as a question."""
    r = matcher.match(line, demo)
    assert r.needs_clarification and not r.features
