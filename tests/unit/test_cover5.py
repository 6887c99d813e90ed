"""Issue 14, fifth round (cover): classes of clear everyday wording the policy asked about,
refused or read on the wrong axis. Each class is tested with wordings written for this round
that are in no data file (every one was seen failing before its fix), plus lines of the same
shape that must keep asking. Real model, real matcher."""

from __future__ import annotations

import pytest

from tests.conftest import ids

# --- a terse note: an axis label, a separator, then which way ---------------------------------
# "speed: down" was read as the height word "down" (the label was dropped as a colon preface);
# "height: a bit more" asked, since "more" alone names no axis.


@pytest.mark.parametrize("line, expected", [
    ("speed: down", "speed_decrease"),
    ("speed - up a bit", "speed_increase"),
    ("pace: more", "speed_increase"),
    ("tempo = up please", "speed_increase"),
    ("height: a bit more", "z_cart_increase"),
    ("distance to the cup: more", "obj_distance_increase:cup"),
    ("gap from the bowl -> smaller", "obj_distance_decrease:bowl"),
])
def test_a_label_note_is_read_on_the_labels_axis(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()
    assert any("label says what to change" in n for n in r.notes)


@pytest.mark.parametrize("line", ["speed: whatever you think", "distance to the mug: more"])
def test_a_label_note_without_a_side_or_on_an_absent_object_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()


# --- an exclamative: "how fast it goes" says how the motion IS --------------------------------
# "it scares me how quickly it moves" went faster and "I hate how close it gets to the apple"
# closer: the wrong way. Liked ("I love how fast it goes") it is no request at all.


@pytest.mark.parametrize("line, expected", [
    ("it scares me how quickly it moves", "speed_decrease"),
    ("I'm nervous about how near it gets to the cup", "obj_distance_increase:cup"),
    ("it freaks me out how close it comes to the bowl", "obj_distance_increase:bowl"),
    ("I hate how close it gets to the apple", "obj_distance_increase:apple"),
    ("look how slowly it moves", "speed_increase"),
    ("I'm worried by how quick it is", "speed_decrease"),
    ("I can't believe how high the arm swings", "z_cart_decrease"),
])
def test_an_exclamative_complaint_is_read_the_other_way(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    assert ids(r) == [expected], r.explain()


@pytest.mark.parametrize("line", ["I love how fast it goes", "amazing how close it gets to the cup",
                                  "how fast can it go?"])
def test_an_exclamative_that_likes_the_motion_or_a_question_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features and r.needs_clarification, r.explain()


# --- the watcher bored, sleepy or impatient wants it faster ------------------------------------


@pytest.mark.parametrize("line", ["I'm getting impatient", "this is boring to watch", "I'm nodding off here",
                                  "I'm falling asleep over here", "so boring near the bowl"])
def test_a_bored_watcher_wants_it_faster(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert [i.split(":")[0] for i in ids(r)] in (["speed_increase"], ["obj_speed_increase"]), r.explain()


@pytest.mark.parametrize("line", ["it's not boring at all", "I'm bored, tell me a joke", "the weather is boring"])
def test_boredom_about_something_else_moves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not r.features, r.explain()
