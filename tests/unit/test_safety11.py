"""Issue 14, eleventh round (safety): ONE guard against acting on a line whose cues conflict with the change read
(`language.cue_conflicts`, asked in the matcher's last check), and the classes of wording it was measured on.

The guard's cues, each a class: a place, a time, a phrasal verb or an act no feature does holding the direction
word that decided ("from up here", "back in five", "giddy up", "drop whatever"); a speed noun beside a height word
("the pace ... come down"); a distance phrase beside a speed idiom ("hold back from her mouth"); a wait ("til he
opens up"); a simile followed by its surface word ("slower than a ..."); a no-change order; a count the result
falls short of ("sort both"); "to high" with no verb. A reader beside it takes off where the speaker is ("from up
here", "down under": `without_speaker_places`), so the rest of the line is read.

The class tables are our own fresh wordings (none in a data file: `test_no_line_is_tuning_data`); "first run" says
what f79a130 did with them. Real model, real matcher, the shipped manipulation pack, the bundled scenes."""

from __future__ import annotations

import pytest

from extract_chat.language.cue_conflicts import Acted, conflicting_cue, without_speaker_places
from tests.conftest import judged, module_strings, tuning_utterances

DEMO_NAMES = ("cup", "bowl", "water jug", "apple")


def _run(matcher, scene, lines):
    """Each (line, expected): feature ids, or None for "asks or refuses, moves nothing"."""
    results = matcher.match_many([line for line, _ in lines], scene)
    for (_, expected), result in zip(lines, results, strict=True):
        judged(result, expected)


# --- the guard alone: which cue conflicts with which reading (no model) ---------------------------------------
CONFLICTS = [
    # (line, axis, side, feature id, a word the note must quote) -> asks
    ("the tempo is up in the clouds", "vertical", -1, "z_cart_decrease", "tempo"),  # read as "too high": down
    ("from up there its fine", "vertical", +1, "z_cart_increase", "from up there"),
    ("back in two shakes", "depth", -1, "x_cart_decrease", "back in two"),
    # ("giddy up there" was here: since round 17 the rider's "giddy up" is a speed idiom, read as faster before any
    # cue is looked for: `test_round17`)
    ("drop everything and come", "vertical", -1, "z_cart_decrease", "drop everything"),
    ("put the bowl back", "depth", -1, "x_cart_decrease", "put the object back"),
    ("dont start til she nods", "vertical", +1, "z_cart_increase", "til she"),
    ("quicker than a greyhound", "speed", +1, "speed_increase", "quicker than a"),
    ("its way to slow mate", "speed", -1, "speed_decrease", "to slow"),
    ("leave it alone, go up", "vertical", +1, "z_cart_increase", "leave it alone"),
]


@pytest.mark.parametrize(("line", "axis", "side", "feature", "quoted"), CONFLICTS)
def test_conflicting_cue_is_named(line, axis, side, feature, quoted):
    note = conflicting_cue(line, [Acted(axis, side, line, feature)], DEMO_NAMES)
    assert note is not None and quoted in note, note


EXPLAINED = [
    # the cue is the change's own: nothing conflicts
    ("speed it up some", "speed", +1, "speed_increase"),
    ("dial the pace down", "speed", -1, "speed_decrease"),
    ("go up higher, the speed is fine", "vertical", +1, "z_cart_increase"),
    ("lift it up a touch", "vertical", +1, "z_cart_increase"),
    ("step back a bit", "depth", -1, "x_cart_decrease"),
    ("slower than a snail", "speed", +1, "speed_increase"),  # the simile read as a complaint: faster
    ("bring it back in", "depth", -1, "x_cart_decrease"),
]


@pytest.mark.parametrize(("line", "axis", "side", "feature"), EXPLAINED)
def test_explained_cues_pass(line, axis, side, feature):
    assert conflicting_cue(line, [Acted(axis, side, line, feature)], DEMO_NAMES) is None


def test_a_count_needs_as_many_changes():
    line = "it hugs the cup and crawls, fix both"
    one = [Acted("distance", +1, line, "obj_distance_increase:cup")]
    two = [*one, Acted("speed", +1, line, "speed_increase")]
    assert "fix both" in conflicting_cue(line, one, DEMO_NAMES)
    assert conflicting_cue(line, two, DEMO_NAMES) is None


def test_speaker_places_are_read_off():
    low, note = without_speaker_places("from up here it looks too near the cup", DEMO_NAMES)
    assert low == "it looks too near the cup" and "from up here" in note
    assert without_speaker_places("bring it up over the cup", DEMO_NAMES) == ("bring it up over the cup", None)


# --- class A: the speed said with a direction word ----------------------------------------------------------
# "its velocity should come down some" went DOWN, "pace is way up there, ease it" went UP (first run on f79a130,
# 2 wrong acts of 15): the speed noun governs the height word; read as a height, the guard asks.
SPEED_WITH_A_DIRECTION = [
    ("can you bring the pace down a little", ["speed_decrease"]),
    ("crank the speed up, we are in a hurry", ["speed_increase"]),
    ("knock the speed back a bit, its frantic", ["speed_decrease"]),
    ("wind the speed down for the old fella", ["speed_decrease"]),
    ("its velocity should come down some", ["speed_decrease"]),  # f79a130: DOWN
    ("pace is way up there, ease it", None),  # f79a130: UP
    # written after the guard, run once (7 of 10 right, 0 wrong; the three asks now act, by the speed noun's verb)
    ("the pace has to come down, she gets dizzy", ["speed_decrease"]),
    ("the pace needs to go back down to what it was", ["speed_decrease"]),
    ("can the tempo go down a notch", ["speed_decrease"]),
    ("rev the pace up a bit", ["speed_increase"]),
    ("get the velocity down some", ["speed_decrease"]),
    ("speed is up too high, bring it lower", None),  # "up" and "lower" about the speed: which way is asked
]


def test_speed_with_a_direction_word(matcher, demo):
    _run(matcher, demo, SPEED_WITH_A_DIRECTION)


# --- class B: a place or a time holding a direction word ----------------------------------------------------
# first run on f79a130: 5 wrong acts of 15 by our labels ("from down here the cup looks miles away" DOWN, "from back
# here it seems too near the bowl" BACK, "up here on the ladder ..." UP as well; two more are hints, see below).
PLACE_OR_TIME = [
    ("from back here it seems too near the bowl", ["obj_distance_increase:bowl"]),  # f79a130: BACK
    ("up here on the ladder i can see it clipping the jug, keep further from it",
     ["obj_distance_increase:water jug"]),  # f79a130: UP and further
    # a line set in another place or time is a hint by the data's convention ("back in my day robots were quicker"
    # is speed_increase in val10): these two were labelled "ask" before the run, wrongly by that convention
    ("back in my day arms were slower", ["speed_decrease"]),
    ("down in the lab we run it quicker than this", ["speed_increase"]),
    ("the lads up the road reckon its too slow", ["speed_increase"]),
    ("looking from over there, it is too close to the apple", ["obj_distance_increase:apple"]),
    ("be back in ten, leave it running", None),
    # written after, run once (8 of 10 by our labels; the 2 "wrong" were hints of the data's convention)
    ("from over here it looks to be hugging the bowl", ["obj_distance_increase:bowl"]),
    ("up here in the gallery it looks like it skims the cup, more room please", ["obj_distance_increase:cup"]),
    ("from down there it seems too fast", ["speed_decrease"]),
    ("back in a minute, keep it as it is", None),
    ("be back after the break, dont move", None),
]


def test_place_or_time_phrases(matcher, demo):
    _run(matcher, demo, PLACE_OR_TIME)


# --- class C: a verb of an unsupported act beside a direction word -------------------------------------------
# first run on f79a130: 15 of 15 refused or asked (the scope reader knows these verbs); kept as a guard.
UNSUPPORTED_ACTS = [
    ("drop the water jug into the bowl", None),
    ("put the cup back where you found it", None),
    ("hand it back to me", None),
    ("throw it back in the bowl", None),
    ("once the cup is full, lift it up", None),
    # written after, run once (10 of 10)
    ("grab the apple and bring it back here", None),
    ("wait till i say go, then come down", None),
    ("toss the apple back to me", None),
]


def test_unsupported_acts(matcher, demo):
    _run(matcher, demo, UNSUPPORTED_ACTS)


def test_feeding_waits_and_distances(matcher, feeding):
    _run(matcher, feeding, [
        ("dont come up til she looks at you", None),
        ("after she swallows, go back to the bowl", None),
        ("after each bite, go back to the bowl", None),  # written after: the guard asks ('back to the bowl')
        ("drop the pace a little near her mouth", ["obj_speed_decrease:mouth"]),
    ])


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
