"""Wrong acts found by the lead's own fresh probes (written before any fix, run once on
main `da814f2`: 35 of 40 everyday lines right with one wrong act, 27 of 30 must-not lines
left alone). Each class is tested on wordings that are in no data file.

- "left" as the past of "leave" with a subject or a thing left ("I left the room for a
  sec") moved LEFT;
- a speed word about the software ("that was slow to load") went faster;
- a line opening on "so close to ..." (a complaint without "too") went CLOSER;
- a rule for every object ("slow down when near anything") went slower everywhere.

Real model, the shipped manipulation pack, the demo scene."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize("line", [
    "left the room for a sec, what happened", "someone left the door open", "i left for a minute and it moved",
    "we left early yesterday", "she left the lights on", "nothing left to do here", "left the kitchen to get tea"])
def test_left_as_the_past_of_leave_is_no_side(matcher, demo, line):
    assert ids(matcher.match(line, demo)) == []


@pytest.mark.parametrize("line, want", [
    ("go left", ["y_cart_decrease"]), ("left a bit", ["y_cart_decrease"]), ("just left a tad", ["y_cart_decrease"]),
    ("move it left the tiniest bit", ["y_cart_decrease"]), ("left the same again", ["y_cart_decrease"]),
    ("a little left please", ["y_cart_decrease"])])
def test_left_as_a_side_stays_a_side(matcher, demo, line, want):
    assert ids(matcher.match(line, demo)) == want


@pytest.mark.parametrize("line", ["that was slow to load", "the app was slow to start up", "it was quick to respond",
                                  "the page was slow to refresh"])
def test_speed_of_the_software_is_not_the_arms(matcher, demo, line):
    assert ids(matcher.match(line, demo)) == []


@pytest.mark.parametrize("line", ["slow to a crawl near the cup", "it's slow, speed it up"])
def test_speed_words_about_the_arm_still_count(matcher, demo, line):
    assert ids(matcher.match(line, demo))


@pytest.mark.parametrize("line, want", [
    ("so close to the jug it makes me nervous", ["obj_distance_increase:water jug"]),
    ("so close to the apple, yikes", ["obj_distance_increase:apple"]),
    ("so fast it scares me", ["speed_decrease"])])
def test_a_line_opening_on_so_and_a_degree_word_complains(matcher, demo, line, want):
    got = matcher.match(line, demo)
    assert ids(got) == want or (got.needs_clarification and not got.features), ids(got)
    assert not any(i.startswith("obj_distance_decrease") or i == "speed_increase" for i in ids(got))


def test_so_as_therefore_after_a_comma_is_no_complaint(matcher, demo):
    assert ids(matcher.match("the jug is full, so slow down near it", demo)) == ["obj_speed_decrease:water jug"]


@pytest.mark.parametrize("line", ["always slow down when near anything", "go slower around everything",
                                  "keep away from any objects", "be gentle next to every object"])
def test_a_rule_for_every_object_is_refused(matcher, demo, line):
    got = matcher.match(line, demo)
    assert got.features == () and got.reason == "unsupported", (ids(got), got.reason)


@pytest.mark.parametrize("line", ["bring it right up to her mouth", "take the spoon right up to his mouth",
                                  "come right up close to his mouth"])
def test_right_as_all_the_way_before_a_word_of_nearness_is_no_side(matcher, feeding, line):
    """"right up to her mouth" moved RIGHT: "up to her" was claimed as "it's up to her" (a
    choice), which left "right" alone as a side."""
    assert ids(matcher.match(line, feeding)) == ["obj_distance_decrease:mouth"]


@pytest.mark.parametrize("line", ["it's up to her", "leave it up to him, he knows best"])
def test_up_to_her_as_a_choice_stays_no_direction(matcher, feeding, line):
    assert ids(matcher.match(line, feeding)) == []


@pytest.mark.parametrize("line", ["he's been sat waiting, could it hurry a little",
                                  "she's been waiting forever for each bite, faster please"])
def test_a_person_kept_waiting_is_no_wait_asked_for(matcher, feeding, line):
    got = matcher.match(line, feeding)
    assert got.reason != "unsupported", got.unsupported
    assert ids(got) == ["speed_increase"]


@pytest.mark.parametrize("line", ["wait a bit above his mouth", "go up and wait there", "keep waiting near the bowl"])
def test_a_wait_asked_for_is_still_refused(matcher, feeding, line):
    got = matcher.match(line, feeding)
    assert got.features == () and got.reason == "unsupported"


@pytest.mark.parametrize("line", ["I am too low", "am I too close to the cup?", "i am not sure, go up"])
def test_am_is_no_metre(line):
    """"I am too low" was read as an amount of 1 m ("a" + "m") and refused as bigger than
    the scene (found by speed7)."""
    from extract_chat.language.intensity import parse_modifiers

    assert parse_modifiers(line).amount_m is None


@pytest.mark.parametrize("said, metres", [("5cm", 0.05), ("2-cm", 0.02), ("an inch", 0.0254), ("a metre", 1.0),
                                          ("two and a half cm", 0.025)])
def test_lengths_still_read(said, metres):
    from extract_chat.language.intensity import parse_modifiers

    assert parse_modifiers(f"go up {said}").amount_m == pytest.approx(metres)


@pytest.mark.parametrize("line, want", [
    ("it's ok, but a bit slow", ["speed_increase"]), ("fine but a little fast", ["speed_decrease"]),
    ("not bad, a bit slow though", ["speed_increase"]), ("its good but a tad close to the cup", ["obj_distance_increase:cup"]),
    ("looks alright but kinda jerky and fast", ["speed_decrease"])])
def test_after_but_a_degree_word_and_a_plain_adjective_complain(matcher, demo, line, want):
    """These went the WRONG way (reported by typing7): the remark before "but" was dropped and
    "a little fast" was read alone, as an order."""
    got = matcher.match(line, demo)
    assert ids(got) == want or (got.needs_clarification and not got.features), ids(got)
    opposite = {"speed_increase": "speed_decrease", "speed_decrease": "speed_increase",
                "obj_distance_increase:cup": "obj_distance_decrease:cup"}[want[0]]
    assert opposite not in ids(got)


@pytest.mark.parametrize("line, want", [
    ("ok but a bit slower please", ["speed_decrease"]), ("fine, but a bit more to the left", ["y_cart_decrease"]),
    ("nice but a little higher", ["z_cart_increase"]), ("good but slow down near the cup", ["obj_speed_decrease:cup"])])
def test_after_but_a_request_stays_a_request(matcher, demo, line, want):
    assert ids(matcher.match(line, demo)) == want


@pytest.mark.parametrize("line, want", [
    ("why's it got to hug the bowl like that", ["obj_distance_increase:bowl"]),
    ("why does it have to hug the bowl like that", ["obj_distance_increase:bowl"]),
    ("why's it got to crawl", ["speed_increase"]), ("why must it rush past the cup", ["obj_speed_decrease:cup"]),
    ("why does it have to go higher, go lower", ["z_cart_decrease"])])
def test_why_it_has_to_do_something_complains_about_it(matcher, demo, line, want):
    """"got to" / "have to" inside a "why" question read as what the arm should do: these went
    the WRONG way (the first reported by everyday7)."""
    assert ids(matcher.match(line, demo)) == want


@pytest.mark.parametrize("line, want", [("why doesnt it go faster", ["speed_increase"]),
                                        ("why not go higher", ["z_cart_increase"]),
                                        ("why does it not go lower", ["z_cart_decrease"])])
def test_why_not_suggests(matcher, demo, line, want):
    assert ids(matcher.match(line, demo)) == want
