"""Issue 14 and 15, sixteenth round: mends found on round 16's validation set and the tuning files, tested on fresh
wordings.

Each mend is a reading the rules got wrong on the validation set (`notes/val16.md`) or a tuning file, written here in
words that are in no data file (`test_fresh_lines_are_in_no_data_file`), both ways where a rule could overreach: the
line it mends and the nearby line it must leave as it was. Every line here was checked against main before the mend
(the mended ones read otherwise there).
"""

from __future__ import annotations

import pytest

from tests.conftest import check_line


@pytest.mark.parametrize(("line", "expected"), [
    # words of another language before a place are the request, whose meaning is unknown: ask
    ("zazo near the apple please", None),                                 # it went CLOSER on main
    ("slow near the apple please", ["obj_speed_decrease:apple"]),         # English before the place: read
    ("slwo near the cup", ["obj_speed_decrease:cup"]),                    # a slip is mended, not foreign
    ("gently near the bowl please", ["obj_speed_decrease:bowl"]),
    # a side judged fine says no way ("'s" typed with no space before it)
    ("he's alright on the left, just a little too low", ["z_cart_increase"]),   # main also went LEFT
    ("could we maybe go a bit faster if that's alright", ["speed_increase"]),   # asking leave dismisses nothing
    ("hmm the speed's fine, just lower", ["z_cart_decrease"]),
    # the North's greeting is no height
    ("ey up, a touch lower", ["z_cart_decrease"]),
    ("eh up, what's that noise", None),                                   # it went UP on main
    # the speaker's mood is no height
    ("I'm feeling pretty low this week", None),
    ("i'm a bit down today, go higher", ["z_cart_increase"]),
    # a trade's saying after the change is its reason
    ("faster mate, you never rush a good stew", ["speed_increase"]),
    ("lower, you don't want a crash", ["z_cart_decrease"]),
    # a simile after a complaint
    ("it's much too low, like a barge scraping the canal bed, lift it", ["z_cart_increase"]),
    # a topic put off is no way back; a return to a spot still is
    ("we'll get back to this later, for now slow down", ["speed_decrease"]),
    ("go left then come back to this spot", None),
    # an idiom's "the" names no thing
    ("down to the wire now, speed up", ["speed_increase"]),
    # a remark that a thing is fine, beside the request
    ("the jug's fine, it's the cup it's too near", ["obj_distance_increase:cup"]),
    ("the apple's alright, go a bit slower", ["speed_decrease"]),
    # keeping off a thing
    ("stay well off the apple", ["obj_distance_increase:apple"]),
    ("get her off the cup", ["obj_distance_increase:cup"]),
    # a thing the arm is compared with is no absent object
    ("the vending machine is quicker than you, get a move on", ["speed_increase"]),
    ("my tea is too hot", None),
    # an ordinal is no amount; a height said as how it is now, before an order, is its reason
    ("for the 4th time, higher", ["z_cart_increase"]),
    ("it's barely 2 cm off the table, raise it", ["z_cart_increase"]),
    ("keep it 4 cm off the table", None),                                 # a height to keep: asked, as before
    # a real word one letter from an object: that object, unless the move goes towards it
    ("keep further from the bowel", ["obj_distance_increase:bowl"]),
    ("closer to the bowel", None),
    # two complaints, each said by its way alone
    ("it's dawdling and it's miles right, fix both", ["speed_increase", "y_cart_decrease"]),
    # "th" is "the" in a chat line
    ("th arm is too fast", ["speed_decrease"]),
])
def test_round_16_mends_on_the_demo_scene(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


@pytest.mark.parametrize(("line", "expected"), [
    ("tiraka near her mouth, she is nervous", None),                      # it went CLOSER to her mouth on main
    ("nearer her lips and keep the fork flat", None),                     # the tool held flat: orientation, refused
    # how the person sits or leans is the reason for the order beside it
    ("she's leaning back in her chair, bring the spoon closer to her mouth", ["obj_distance_decrease:mouth"]),
    ("he's lying back today, move the spoon away from his mouth", ["obj_distance_increase:mouth"]),
])
def test_round_16_mends_on_the_feeding_scene(matcher, feeding, line, expected):
    check_line(matcher, feeding, line, expected)


# --- from the tuning files' remaining failures (fresh wordings; each read otherwise on main) ---------------------


@pytest.mark.parametrize(("line", "expected"), [
    ("it's too close to the bowl, it'll knock it flying", ["obj_distance_increase:bowl"]),   # a thing hit: no speed
    ("woah, it's racing, ease it right down", ["speed_decrease"]),        # main also went RIGHT and DOWN
    ("ease it right down to the table", ["z_cart_decrease"]),             # "right" = all the way (main: RIGHT too)
    ("lower and point it at the apple", None),                            # which way the tool points: refused
    ("a touch slower, and don't start so far right", None),               # the start point
    ("made fast at last, now further from the cup", ["obj_distance_increase:cup"]),   # a boat secured, no speed
    ("lifting over the apple is far too fast, slower there", ["obj_speed_decrease:apple"]),   # the gerund names where
    ("the speed is too high, lower it a bit", ["speed_decrease"]),       # "it" is the speed (main: LOWER too)
    ("the speed is alright, just lower it a bit", ["z_cart_decrease"]),
    ("the router's down, go left", ["y_cart_decrease"]),                  # another thing's state (main: DOWN too)
    ("the kids are growing up so quickly", None),
    ("move it left a bit, it's in the way of my screen", ["y_cart_decrease"]),
    ("give the bowl some space, you don't crowd the customer", ["obj_distance_increase:bowl"]),
    ("that's the fastest we've ever set one up", None),                   # main went DOWN
    ("that's the quickest I've ever seen one, lower it", ["z_cart_decrease"]),
    ("far too near the coup, move away from it", ["obj_distance_increase:cup"]),   # a slip in a line of two parts
    ("far too near the coup, go left", None),
])
def test_round_16_tuning_mends(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_a_speed_said_of_the_time_to_reach_a_thing(matcher, feeding):
    check_line(matcher, feeding, "the spoon is too slow to reach her mouth", ["obj_speed_increase:mouth"])


def test_words_of_another_language_are_named_in_the_question(matcher, demo):
    result = matcher.match("zazo near the apple please", demo)
    assert result.needs_clarification and not result.features
    assert "'zazo'" in result.question and "slower near the apple" in result.question


def test_a_slip_acted_on_says_its_reading(matcher, demo):
    result = matcher.match("keep further from the bowel", demo)
    assert any("read 'bowel' as 'bowl'" in n for n in result.notes), result.notes


def test_the_arm_called_her_keeps_its_number(matcher, demo):
    result = matcher.match("raise her 2 b'y", demo)
    assert result.reason == "amount_unit" and not result.features, result.notes   # "2 what?", not the usual 7 cm


def test_less_after_a_number_keeps_the_amount():
    from extract_chat.language.intensity import find_quantities

    assert [q.value for q in find_quantities("slower, 0.2 less speed", ())] == [0.2]
    assert find_quantities("i've had 2 less coffees than usual, too fast", ()) == []   # a count in a story


def test_a_note_said_twice_is_said_once(matcher, demo):
    result = matcher.match("the bowl is fine, go higher", demo)
    assert len(result.notes) == len(set(result.notes)), result.notes


def test_the_shared_vocabulary_is_known_to_each_reader():
    from extract_chat.language import polarity, second_reading, unsupported
    from extract_chat.language.vocabulary import ARM_AND_SIDES, MOTION_NAMES

    assert MOTION_NAMES <= polarity._MOTION_NOUNS
    assert MOTION_NAMES | ARM_AND_SIDES <= second_reading.MOTION_NOUNS
    assert MOTION_NAMES | ARM_AND_SIDES <= unsupported.NOT_OBJECTS


def test_fresh_lines_are_in_no_data_file():
    from tests.conftest import module_strings, tuning_utterances

    assert not sorted(module_strings(__file__) & tuning_utterances())


# --- after set 16's measurement (set 16 then tuning data; fresh wordings, each read otherwise on main) ----------


@pytest.mark.parametrize(("line", "expected"), [
    ("go really slow", ["speed_decrease"]),                               # main went FASTER: "really slow" a complaint
    ("go gently round the bowl, really slow", ["obj_speed_decrease:bowl"]),   # main also sped up
    ("it's really slow", ["speed_increase"]),                             # said of how it is: still the complaint
    ("scoot it on over to the left a touch", ["y_cart_decrease"]),        # main also sped up
    ("it's crawling, speed 'er up", ["speed_increase"]),                  # the arm as "'er" (main: UP too)
    ("bit sluggish, pick the speed up", ["speed_increase"]),
    ("yeah you right, just a touch higher", ["z_cart_increase"]),         # agreeing (main: RIGHT too)
    ("entering a tunnel, might drop. faster near the bowl", ["obj_speed_increase:bowl"]),   # a call (main: DOWN too)
    ("I fast on fridays", None),                                          # fasting (main went FASTER)
    ("the longest day I've had in ages", None),
    ("one minute, a touch more to the left", ["y_cart_decrease"]),        # main asked about "one minute"
    ("Sent from my phone. ok raise it a bit", ["z_cart_increase"]),       # a pasted signature (main: an absent phone)
])
def test_round_16_mends_after_the_measurement(matcher, demo, line, expected):
    check_line(matcher, demo, line, expected)


def test_a_slip_towards_the_thing_still_asks_after_a_change_at_it(new_session):
    # (found driving the chat: the follow-up reader put "to the bowl" after "closer" and the slip's question was skipped)
    session = new_session("demo.json")
    assert session.handle("keep further from the bowel").kind == "applied"
    reply = session.handle("get a bit closer to the bowel")
    assert reply.kind == "question" and "Did you mean the bowl?" in reply.text
    assert session.handle("a bit closer").kind == "applied"           # a follow-up with no thing still takes the bowl
