"""Issue 14 and 15, eighteenth round: mends found on round 18's validation set and the tuning files, tested on fresh
wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val18.md`) or a tuning file, written here in
words that are in no data file (`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the
line it mends and the nearby line it must leave as it was. Every mended line here was checked against main before the
mend (it read otherwise there); the lines marked "as before" read the same on main and guard the rule's edge.
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line, tuning_utterances

DEMO = [
    # West African Pidgin (`language.pidgin`): "e" is "it", "ADJ too much" is "too ADJ", "small" after a move "a bit"
    ("ahah, e slow too much o", ["speed_increase"]),                       # main went SLOWER
    ("e fast too much near the apple", ["obj_speed_decrease:apple"]),      # main went FASTER ("too much near")
    ("sharp sharp, it dey drag", ["speed_increase"]),                      # main refused
    ("make e go higher small", ["z_cart_increase"]),                       # as before
    ("dont slow too much near the cup", ["obj_speed_increase:cup"]),       # as before: "slow" is the verb here
    # a comparison with a picture opening the line is how the motion is; the request after it answers it
    ("slower than a Tuesday queue at the post office, speed up", ["speed_increase"]),   # main asked
    ("faster than the express on the main line, slow it down", ["speed_decrease"]),     # main asked "opposites"
    # a run is a measure, not a picture: the rules ask (opposites); since round 19 (the reader retrained with val19) the
    # learned reader reads it as the complaint it is and applies the speed-up (p=0.80, over its floor of 0.70)
    ("slower than the last run, speed up", ["speed_increase"]),
    ("slower than the ferry at low tide", None),                           # as before: alone it asks
    # the motion itself is no thing nudged
    ("nudge the route a little further right", ["y_cart_increase"]),       # main refused a touch
    ("nudge the cup a little to the right", None),                         # as before: a thing is touched
    # a speed word heads its compound and keeps its way
    ("it goes too twitchy-fast near the jug, calm it down", ["obj_speed_decrease:water jug"]),   # main asked
    ("its blazing-fast", ["speed_decrease"]),                              # main: no direction word
    # a ship's engine orders
    ("dead slow ahead past the bowl", ["obj_speed_decrease:bowl"]),        # main also went FORWARD
    ("full ahead, no dawdling", ["speed_increase"]),                       # main went FORWARD
    # "go ahead" as leave
    ("go ahead and raise it", ["z_cart_increase"]),                        # main also went FORWARD
    ("sure go ahead", None),
    ("go ahead a touch", ["x_cart_increase"]),                             # as before: with a degree it is the move
    # the change said as a noun
    ("a slight reduction in pace would help", ["speed_decrease"]),         # main asked
    ("could we have an increase of the height", ["z_cart_increase"]),      # main asked
    # leave asked is no condition
    ("if we may, a bit further from the bowl", ["obj_distance_increase:bowl"]),   # main refused a condition
    # an act asked beside a change is half the line
    ("higher, and then do a little jig", None),                            # as before
    ("go right, and do a cartwheel", None),                                # main went RIGHT, the act dropped
    ("please kindly reposition it higher, cheers", ["z_cart_increase"]),   # as before
    # a bare state with a tag question is how the motion is
    ("well slow innit", ["speed_increase"]),                               # main went SLOWER
    ("bare quick innit", ["speed_decrease"]),                             # main asked
    ("way too high, eh", ["z_cart_decrease"]),                             # as before
    ("dead slow near the cup", ["obj_speed_decrease:cup"]),                # as before: the order
    # the filler "like" before a statement of degree
    ("like it is proper slow", ["speed_increase"]),                        # main went SLOWER
    ("its well slow", ["speed_increase"]),                                 # main asked: "well" is "very"
    # the speaker's phone, and a thing got off a friend
    ("wifi keeps going down here, bear with me", None),                    # main went DOWN
    ("nicked it off my brother years ago", None),                          # as before
    ("the battery is low, so lower it quickly", ["z_cart_decrease"]),      # main refused an absent battery
    ("so lower it, please", ["z_cart_decrease"]),                          # main went UP: "so low(er) it" a complaint
    ("so low it nearly scrapes", ["z_cart_increase"]),                     # as before
    # a word puzzle talked about
    ("nine across, six letters, 'higher up': any thoughts?", None),        # main went UP
    ("go down 3 cm", ["z_cart_decrease"]),                                 # as before
    # found by a sweep of openers and closings round plain requests (`notes/round18/end.md`)
    ("a touch more to the right now", ["y_cart_increase"]),                # main: "right now" (at once), it asked
    ("shift it back then", ["x_cart_decrease"]),                           # main: "back then" (a time), it asked
    ("i preferred it back then", None),                                    # as before: a time
    ("and speed up as well", ["speed_increase"]),                          # main refused a speed profile
    ("speed up as it gets going", None),                                   # as before: a profile
    ("further from the apple yeah", ["obj_distance_increase:apple"]),      # main: an absent "apple yeah"
    ("wait go a bit higher", ["z_cart_increase"]),                         # main refused a pause
    ("wait up, slow down", None),                                          # as before: "wait up" is a wait
]


@pytest.mark.parametrize(("line", "expected"), DEMO)
def test_round_18_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    assert not [line for line in [*(d[0] for d in DEMO), *PIDGIN_READ, "up by one hundred and fifteen mm"]
                if line.lower() in said]


PIDGIN_READ = {
    "e slow too much": "it's too slow",
    "when e reach the jug make e slow down small": "when it reach the jug make it slow down a bit",
    "make it dey far from the cup": "make it be far from the cup",
    "the arm quick too much": "the arm is too quick",
    "e.g. lower it": "e.g. lower it",                  # the letter in an abbreviation is no pronoun
    "make the bites small": "make the bites small",    # a size, not "a bit"
    "the left small cup": "the left small cup",        # "small" before a noun is a size
    "it's far too much rice": "it's far too much rice",  # the English degree (the suite caught it: a distance)
}


@pytest.mark.parametrize(("line", "english"), PIDGIN_READ.items())
def test_pidgin_is_read_only_where_it_cannot_be_english(line, english):
    from extract_chat.language.pidgin import read_pidgin

    out, note = read_pidgin(line)
    assert out == english
    assert (note is None) == (line == english), note


def test_a_pidgin_reading_is_named_in_the_notes(matcher, demo):
    result = matcher.match("abeg e fast too much", demo)
    assert [f.feature.id for f in result.features] == ["speed_decrease"], result.notes
    assert any("West African Pidgin" in n and "'fast too much' (too fast)" in n for n in result.notes), result.notes


def test_needs_with_a_participle_is_needs_to_be():
    from extract_chat.language.dialect_words import read_dialect_words

    assert read_dialect_words("the spoon needs tucked in a bit")[0] == "the spoon needs to be tucked in a bit"
    assert read_dialect_words("it needs to be lowered")[1] is None


def test_the_speakers_own_words_are_no_absent_thing(matcher, demo):
    """"my earlier suggestion" is what the speaker said, not a thing the scene lacks (main refused it as absent)."""
    check_line(matcher, demo, "pursuant to my earlier suggestion, slower past the jug", ["obj_speed_decrease:water jug"])


@pytest.mark.parametrize(("line", "amount"), [
    ("up by one hundred and fifteen mm", 0.115),      # main moved 15 mm: "one hundred and" was no number
    ("up by two hundred millimetres", 0.2),           # main asked
    ("up by a hundred and five mm", 0.105),
])
def test_hundreds_in_words_are_a_number(matcher, demo, line, amount):
    result = matcher.match(line, demo)
    assert [(f.feature.id, f.amount) for f in result.features] == [("z_cart_increase", pytest.approx(amount))], result.notes


def test_la_closing_a_follow_up_is_a_particle(new_session):
    """val18: "another 5 mm, la" asked what "la" meant (the particle, as "lah" is)."""
    session = new_session("demo.json")
    assert session.handle("raise it 3 cm").kind == "applied"
    assert session.handle("another 4 mm, la").kind == "applied"
    assert session.handle("another 3 mm, bye").kind == "applied"      # set 18: Bermuda's "bye" (boy), asked on main


@pytest.mark.parametrize(("line", "expected"), [
    # a person's reaction opening the line is why; the rest is the change asked
    ("she pulls away, ease the spoon back a touch", ["x_cart_decrease"]),   # main asked
    ("he pulls back sharply, lower it a bit", ["z_cart_decrease"]),        # main also went FURTHER from the mouth
    ("grandad recoils, lower it", ["z_cart_decrease"]),                    # as before
    # (round 20: as "she leans away from it", a recoil: the spoon comes too close; it asked only as its "right"
    # broke the pattern)
    ("she leans right away from it", ["obj_distance_increase:mouth"]),
])
def test_round_18_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


AFTER_SET_18 = [
    # set 18's misses, mended after its measurement (set 18 is tuning data now), in fresh words
    ("abeg, why e dey fast like this", ["speed_decrease"]),                # the end run's one wrong way, reworded
    ("hle, buhoro buhoro near the cup", ["obj_speed_decrease:cup"]),       # main asked
    ("yego, and move it a touch left", ["y_cart_decrease"]),               # main asked
    ("vuba vuba, lutfan", ["speed_increase"]),
    ("lower the arm a podi bit, karunakarala", ["z_cart_decrease"]),       # main refused
    ('"moved further from the cup". fine. now a touch higher', ["z_cart_increase"]),   # main also went FURTHER again
    ('"faster" please', ["speed_increase"]),                               # as before: the request in marks stays
    ('"a touch lower" and slower please', ["z_cart_decrease", "speed_decrease"]),   # quoted words in a sentence stay
    ("it's... really quite slow... faster then", ["speed_increase"]),      # main asked
    ("it has to hurry up, rain or no rain", ["speed_increase"]),           # main asked: an act alongside
    ("further off the jug, duck", ["obj_distance_increase:water jug"]),    # main also went DOWN
    ("our guests are waiting, can it go a bit faster", ["speed_increase"]),   # main refused a wait
    ("my shoulders ache from hammering all week", None),                   # main went FASTER
    ("we drove down to the coast on sunday, hon", None),                   # as before (main: an absent coast)
    ("point the spoon towards the bowl", None),                            # main went CLOSER: an orientation
    ("that thing slower than a bus in traffic, speed it up", ["speed_increase"]),   # as before
    ("nudge it forward, towards the near edge", ["x_cart_increase"]),      # main refused an absent "near edge"
]


@pytest.mark.parametrize(("line", "expected"), AFTER_SET_18)
def test_round_18_mends_after_set_18(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_set_18_lines_are_fresh():
    said = tuning_utterances()
    assert not [line for line, _ in AFTER_SET_18 if line.lower() in said]


def test_a_bare_amount_before_down_is_no_word_puzzle(matcher):
    """"0.1 down, 0.2 left" on a LaTTe file (scene units) is two moves, not a crossword's "N down," (the puzzle reader
    took it for a clue number on the last read)."""
    from pathlib import Path

    from extract_chat.formats.scene_files import load_scene

    scene = load_scene(Path(__file__).resolve().parents[2] / "extract_chat" / "data" / "refs" / "latte_two_boxes.json")
    result = matcher.match("0.1 down, 0.2 left", scene)
    assert sorted(f.feature.id for f in result.features) == ["y_cart_decrease", "z_cart_decrease"], result.notes
    assert not any("puzzle" in n for n in result.notes), result.notes
