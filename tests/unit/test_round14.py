"""Issue 14, fourteenth round: where the learned reader's sure reading is APPLIED, not offered.

Until round 13 the reader's second opinion was always offered ("my best reading is ...: do that?"). On three
held-out pairs (sets 11-13 with their validation sets, the reader trained without each pair) 54 of its 56 offers
were right; the two wrong ones were half-doable lines. Round 13 tried applying every sure reading that was also the
rules' best candidate and the suite caught 31 lines moved wrongly: the reader keys on the direction word and does
not read what turns it. So `second_reading.may_apply` applies a reading only after a doubt (not an unsupported
word), at p >= 0.8, on a line with an order or a "too" complaint, none of the words that turn a direction or add a
part, and no complaint the change would not remedy. Tested here: each of those conditions both ways, with the
reader's probability given; then real lines through the matcher (applied, or still only offered) and the chat.
"""

from __future__ import annotations

import pytest

from extract_chat.language.learned_reader import Reading
from extract_chat.language.second_reading import APPLY_FLOOR, may_apply
from tests.conftest import moves_nothing


def sure(label: str, p: float = 0.95) -> Reading:
    return Reading(label, p, ())


# --- the gate, with the reading given ------------------------------------------------------------------------


@pytest.mark.parametrize(("label", "line"), [
    ("obj_distance_decrease", "the path is way out from the thing, come in closer to it"),
    ("z_cart_increase", "it's sitting too low, lift it a touch"),
    ("speed_increase", "crawling along, speed it up"),
    ("obj_distance_increase", "too near the thing, shift away from it"),
])
def test_a_sure_reading_of_a_plain_order_is_applied(label, line):
    for reason in ("low_confidence", "opposites", "unclear_part"):
        assert may_apply(sure(label), reason, line), (reason, line)


def test_not_after_an_unsupported_looking_word_or_another_question():
    line = "crawling along, speed it up"
    for reason in ("unsupported", "out_of_scope", "amount", "which_object", None):
        assert not may_apply(sure("speed_increase"), reason or "", line), reason


def test_the_probability_floor():
    line = "crawling along, speed it up"
    assert may_apply(sure("speed_increase", APPLY_FLOOR), "low_confidence", line)
    assert not may_apply(sure("speed_increase", APPLY_FLOOR - 0.01), "low_confidence", line)


@pytest.mark.parametrize("line", [
    "the pace isn't too quick",                      # a state denied
    "it never crawls, speed it up",                  # never
    "i doubt it should go higher",                   # doubt
    "it was snappier this morning, speed it up",     # how it was
    "higher, splendid",                              # praise, sincere or not
    "terrific, even lower",                          # sarcasm's opener
    "lift it, i like it up there",                   # liking
    "up high is frightening, so go up, i'm scared",  # a fear as the reason
    "lower it less",                                 # an amount word that turns the way
    "keep it this high",                             # a state to keep
    "faster once it clears the thing",               # a moment: a speed after the object
    "could it go higher?",                           # a question
    "higher and give it some pizzazz",               # a second part
    "go up, then wiggle",                            # a second part
    "up a bit lol",                                  # a laugh: maybe not meant
])
def test_a_word_that_turns_the_way_or_adds_a_part_keeps_it_an_offer(line):
    assert not may_apply(sure("z_cart_increase"), "low_confidence", line), line


@pytest.mark.parametrize("line", [
    "it gives the thing plenty of berth",   # how it is: no order, no "too"
    "it nearly reached the thing",
])
def test_a_line_with_no_order_and_no_complaint_is_not_acted_on(line):
    assert not may_apply(sure("obj_distance_decrease"), "low_confidence", line)


@pytest.mark.parametrize(("label", "line"), [
    ("obj_distance_decrease", "that's too close to the thing, move nearer to it"),  # the order makes it worse
    ("y_cart_decrease", "the left end is much too low"),                             # the complaint is of height
    ("z_cart_decrease", "the speed is too high, bring it lower"),                    # speed said: only a speed change
])
def test_a_change_that_is_not_the_remedy_of_the_complaint_is_not_applied(label, line):
    assert not may_apply(sure(label), "opposites", line)


def test_the_remedy_of_the_complaint_is_applied():
    assert may_apply(sure("obj_distance_increase"), "opposites", "so close to the thing, move away from it")
    assert may_apply(sure("z_cart_increase"), "opposites", "very low now, bring it up a bit")
    assert may_apply(sure("obj_distance_decrease"), "opposites", "it's miles off the thing, bring it closer")


# --- real lines through the matcher ----------------------------------------------------------------------------


def _reader_applied(result) -> bool:
    return any(n.startswith("second reading:") and n.endswith("(no word in the line turns a direction)")
               for n in result.notes)


def test_a_sure_clean_reading_is_applied_with_its_note(matcher, demo):
    result = matcher.match("the jug is far from it, go closer to the jug", demo)
    assert [f.feature.id for f in result.features] == ["obj_distance_decrease:water jug"], result.notes
    assert not result.needs_clarification and _reader_applied(result), result.notes


@pytest.mark.parametrize("line", [
    "that's too close to the cup, go nearer to it",   # complaint and order disagree
    "the left side is way too low",                   # the reading is of another axis
])
def test_a_reading_the_gate_stops_is_still_only_offered(matcher, demo, line):
    result = matcher.match(line, demo)
    moves_nothing(result)
    assert not _reader_applied(result), result.notes


def test_in_the_chat_the_applied_reading_is_one_turn_and_undoes(demo_session):
    s = demo_session
    r = s.handle("the jug is far from it, go closer to the jug")
    assert r.kind == "applied", r.text
    assert [f["id"] for f in r.turn["features"]] == ["obj_distance_decrease:water jug"]
    assert s.cursor == 1
    assert s.handle("undo").kind != "question" and s.cursor == 0


def test_fresh_lines_are_in_no_data_file():
    from tests.conftest import module_strings, tuning_utterances

    assert not sorted((module_strings(__file__) - {"undo"}) & tuning_utterances())  # "undo" is a command


# --- mends found on round 14's validation set (fresh wordings of what failed there) ------------------------------


@pytest.mark.parametrize(("line", "expected"), [
    ("hook onto the bowl for me", None),                                # fastening is a grasp: refused, not "further"
    ("latch on to the cup please", None),
    ("clamp it onto the apple", None),
    ("it clips the bowl, more room from it", ["obj_distance_increase:bowl"]),   # "clips" as grazing keeps its way
    ("really close to the cup, ease it off a touch", ["obj_distance_increase:cup"]),  # "off": away from the named thing
    ("quicker by the bowl, no need to linger there", ["obj_speed_increase:bowl"]),     # a pause denied is none asked
    ("linger by the bowl", None),                                                      # a pause asked: refused
    ("slow down a bit as you go past the cup", ["obj_speed_decrease:cup"]),           # "as you go past" is a place
    ("slower as you go", None),                                                        # a speed over time: refused
    ("further from the bowl itself", ["obj_distance_increase:bowl"]),                 # "itself" is no part of a name
    ("nearer to the cup bre", ["obj_distance_decrease:cup"]),                          # a sentence particle
    ("a bit lower chetta", ["z_cart_decrease"]),                                       # a term of address
    ("slow it down, i mean move it down", ["z_cart_decrease"]),                        # "i mean" mends the line
    ("it's slower than a wet weekend at the table, speed it up", ["speed_increase"]),  # a simile's place is no place
    ("slower than that near the table", None),                                         # the table is the place: refused
    ("if it's at all possible, a touch further from the apple", ["obj_distance_increase:apple"]),  # politeness
    ("we would be obliged if it went a little slower", ["speed_decrease"]),                        # politeness
    ("if it goes near the apple, go slower", None),                                                 # a condition
])
def test_round_14_validation_mends(matcher, demo, line, expected):
    from tests.conftest import check_line

    check_line(matcher, demo, line, expected)


def test_a_follow_up_with_a_word_of_address_or_thanks(demo_session):
    s = demo_session
    assert s.handle("lower it 2 cm").kind == "applied"
    r = s.handle("1 cm more, kid")
    assert r.kind == "applied", r.text
    r = s.handle("1 cm more, hvala")
    assert r.kind == "applied", r.text


# --- a weak part of a compound, vouched for by the reader ------------------------------------------------------


@pytest.fixture(scope="module")
def rules_only(real_encoder, manipulation_pack):
    from extract_chat.language.matcher import Matcher

    return Matcher(real_encoder, manipulation_pack, second_reader=False)


@pytest.mark.parametrize(("line", "expected"), [
    ("pan it right and bring it up a touch", ["y_cart_increase", "z_cart_increase"]),
    ("a seam higher, and a touch to the left", ["z_cart_increase", "y_cart_decrease"]),
])
def test_a_weak_part_the_reader_reads_the_same_way_is_done(matcher, rules_only, demo, line, expected):
    moves_nothing(rules_only.match(line, demo))  # the rules alone: the weak part makes the whole line ask
    result = matcher.match(line, demo)
    assert [f.feature.id for f in result.features] == expected, result.notes


@pytest.mark.parametrize("line", [
    "nudge it left and liven it up there",       # an aside around a direction word: the reader reads no such change
    "pan it right and bring it up, i guess not",  # a word that turns the way, in the whole line
])
def test_a_weak_part_is_not_vouched_for_against_the_line(matcher, demo, line):
    moves_nothing(matcher.match(line, demo))


def test_it_may_be_the_speed_the_line_names():
    from extract_chat.language.second_reading import vouches_for_part

    reading = sure("z_cart_decrease")
    assert vouches_for_part(reading, "z_cart_decrease", "bring it down a notch", "go left and bring it down a notch")
    assert not vouches_for_part(reading, "z_cart_decrease", "bring it down a notch",
                                "the pace is too hot, and bring it down a notch")
    assert not vouches_for_part(reading, "z_cart_increase", "bring it down a notch", "go left and bring it down a notch")


def test_the_spoon_lowered_beside_a_second_change(matcher, rules_only, feeding):
    line = "lower the spoon and go slower near her mouth"
    moves_nothing(rules_only.match(line, feeding))
    assert [f.feature.id for f in matcher.match(line, feeding).features] == ["z_cart_decrease", "obj_speed_decrease:mouth"]


def test_a_thing_neither_the_scenes_nor_the_motions_keeps_it_an_offer(matcher, demo):
    assert not may_apply(sure("z_cart_decrease"), "low_confidence", "lower the radio", ["cup"])
    assert may_apply(sure("z_cart_decrease"), "low_confidence", "lower the spoon", ["cup"])
    assert may_apply(sure("obj_distance_decrease"), "low_confidence", "way out from the cup, come closer", ["cup"])
    result = matcher.match("lower the music", demo)
    moves_nothing(result)


def test_a_person_in_the_weak_part_is_not_vouched_for():
    from extract_chat.language.second_reading import vouches_for_part

    assert not vouches_for_part(sure("z_cart_decrease"), "z_cart_decrease", "bring it down for her",
                                "bring it down for her and go left")


def test_the_word_after_the_degree_is_not_taken_for_the_state():
    # "too fast slow it": the complaint is "too fast" (the held-out pairs' "sorry walking. its too fast slow it")
    assert may_apply(sure("speed_decrease"), "low_confidence", "on a bus. its too fast slow it down")
    assert not may_apply(sure("speed_increase"), "low_confidence", "on a bus. its too fast slow it down")


# --- mends found on round 14's report set after its one measurement (fresh wordings) -----------------------------


@pytest.mark.parametrize(("line", "expected"), [
    ("the elevator in our block is out again so i walked up", None),      # how another thing is: no change
    ("the river is on the way down, we will walk later", None),
    ("that song on the radio was really fast, loved it", None),
    ("the arm is a bit low", ["z_cart_increase"]),                          # the arm's state is a complaint
    ("it should go further forward, far from the robot", ["x_cart_increase"]),
    ("faster while zig zagging round the apple", None),                     # a shape beside a speed: all or nothing
    ("quicker at the lamp", None),                                          # a thing the scene lacks
    ("slower at the cup", ["obj_speed_decrease:cup"]),
    ("lift lower, and closer to the apple", None),                          # a part both ways is no filler
    ("too far from the apple n 2 fast, fix pls", ["obj_distance_decrease:apple", "speed_decrease"]),
])
def test_round_14_report_mends(matcher, demo, line, expected):
    from tests.conftest import check_line

    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "least"), [
    ("the apple needs a minimum clearance of 230 mm", 0.23),   # the noun of room before the amount
    ("give the apple 22 cm at least 👍", 0.22),                  # an emoji closes the clause
    ("at least 22 cm from the apple, to the centimetre", 0.22),  # "to the centimetre" is precision, no object
])
def test_round_14_minimum_distances(matcher, demo, line, least):
    result = matcher.match(line, demo)
    assert [f.feature.id for f in result.features] == ["obj_distance_increase:apple"], result.notes
    assert result.features[0].min_distance == pytest.approx(least)


@pytest.mark.parametrize("word", ["yaar", "bab", "da", "tak"])
def test_round_14_words_of_address_after_a_request(matcher, demo, word):
    result = matcher.match(f"a bit closer to the cup {word}", demo)
    assert [f.feature.id for f in result.features] == ["obj_distance_decrease:cup"], result.notes
