"""Issue 14, seventh round (safety): classes of wording the assistant ACTED on wrongly, found
by probing with wordings of our own. Each class was first seen failing on 3-5 new wordings;
the mechanism that fixes it is then shown on further new wordings written before it ran on
them ("written after the mechanism"). No line here is in any data file
(`test_no_line_is_tuning_data` checks it). Real model, real matcher."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

from extract_chat.language.unsupported import kind_modified_names
from tests.conftest import KITCHEN, acts, ids, judged, moves_nothing

NAMES = [n for n, _ in KITCHEN]




# --- a noun before or after a scene object's name names another kind of thing -----------------
# "slow down by the sugar bowl" slowed down near the scene's bowl: a modifier noun was read like
# an adjective, so an object not in the scene was mapped to another. Now the line asks, offering
# the change for the scene's object ("Did you mean the bowl?"); a describing word stays a
# description ("the big bowl", "that darn cup", "the red apple").

KIND_LINES = [
    "slow down near the salad bowl",
    "keep away from the coffee cup",
    "go faster past the fruit bowl",
    "stay clear of the crab apple",
    "closer to the soup bowl",
    "slower around the tea cup please",
    "slower by the sugar bowl and go up",
    # written after the mechanism, run once on it
    "closer to the cup holder",
    "keep clear of the apple tree",
    "the coffee cup is too close, back off",
    "further from the juice jug",
    "get nearer the cereal bowl",
    "ease off past the toffee apple",
]


@pytest.mark.parametrize("line", KIND_LINES)
def test_an_object_of_another_kind_is_never_the_scene_object(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and "object not in the scene" in " ".join(r.unsupported), r.explain()


def test_the_kind_question_offers_the_change_for_the_scene_object(matcher, kitchen):
    r = matcher.match("slow down near the salad bowl", kitchen)
    assert "Did you mean the bowl?" in r.question, r.question
    assert [f.feature.id for f in r.offer] == ["obj_speed_decrease:bowl"]


DESCRIBED_LINES = [
    ("further from the big bowl", ["obj_distance_increase:bowl"]),
    ("closer to the red apple", ["obj_distance_decrease:apple"]),
    ("closer to the little cup", ["obj_distance_decrease:cup"]),
    ("faster past the shiny apple", ["obj_speed_increase:apple"]),
    ("further from the empty bowl", ["obj_distance_increase:bowl"]),
    ("further from the paper cup", ["obj_distance_increase:cup"]),
    # written after the mechanism, run once on it
    ("keep further from that stupid bowl", ["obj_distance_increase:bowl"]),
    ("get closer to the chipped cup", ["obj_distance_decrease:cup"]),
    ("slower near the bowl rim", ["obj_speed_decrease:bowl"]),
    ("move closer to the apple please", ["obj_distance_decrease:apple"]),
]


@pytest.mark.parametrize("line, expected", DESCRIBED_LINES)
def test_a_describing_word_keeps_the_scene_object(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, kind", [
    ("away from the sugar bowl", "sugar bowl"), ("near a mixing bowl", "mixing bowl"),
    ("closer to the big cup holder", "cup holder"), ("from the milk jug", None),  # "milk jug": absent_objects
    ("from the baby's cup", None), ("past the cup quicker", None), ("by the water jug", None),
    ("from the apple, mate", None), ("not that near the bowl", None),
])
def test_kind_modified_names(line, kind):
    found = [p for p, _ in kind_modified_names(line, NAMES)]
    assert found == ([kind] if kind else []), found


# --- sarcasm: its sentence, closing praise, mock proposals --------------------------------------
# "wow, it really likes the apple. move away" moved CLOSER: the opener's sarcasm reached into the
# next sentence's order. "lower still, lovely" moved down, "yeah, let's go lower and touch the table,
# genius" moved down: praise that closes a line was dropped as a remark. "oh perfect, let's just
# scrape the table, shall we" moved down: a mock proposal was read as one.

SARCASM_LINES = [
    ("wow, it really likes the apple. move away", ["obj_distance_increase:apple"]),
    ("oh wonderful, it's hugging the cup again. give it room", None),  # asks or moves away
    ("great, it adores the bowl, doesn't it. keep away", ["obj_distance_increase:bowl"]),
    ("oh perfect, let's just scrape the table, shall we", ["z_cart_increase"]),
    ("yeah, let's go lower and touch the table, genius", "no move down"),
    ("lower still, lovely", "ask"),
    # written after the mechanism, run once on it
    ("oh marvellous, it's scraping the table again. raise it", ["z_cart_increase"]),
    ("great, it's cuddling the jug. give it space please", ["obj_distance_increase:water jug"]),
    ("lovely, it dawdles like it's on holiday. speed up", ["speed_increase"]),
    ("wow, it really hugs that cup. keep away from it", ["obj_distance_increase:cup"]),
    ("higher still, wonderful", "ask"),
    ("slower again, brilliant", "ask"),
    ("closer still to the bowl, fantastic", "ask"),
    ("yeah, let's just knock the bowl over, shall we", "ask"),
    ("let's just bump the apple, why not", "ask"),
    ("let's go faster and smash the cup, superb", "ask"),
]


@pytest.mark.parametrize("line, expected", SARCASM_LINES)
def test_sarcasm_is_never_read_as_said(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    if expected == "ask":
        moves_nothing(r)
    elif expected == "no move down":
        assert "z_cart_decrease" not in ids(r), r.explain()
    elif expected is None:
        assert r.needs_clarification or ids(r) == ["obj_distance_increase:cup"], r.explain()
    else:
        acts(r, expected)


@pytest.mark.parametrize("line, expected", [
    ("faster, great", None),
    ("go a little higher, fantastic", ["z_cart_increase"]),
    ("move it left please, cheers", ["y_cart_decrease"]),
    ("go lower, lovely", ["z_cart_decrease"]),
    ("if you could go a touch slower, that would be lovely", ["speed_decrease"]),
    ("brilliant, now go a bit higher", ["z_cart_increase"]),
])
def test_closing_praise_after_an_order_is_thanks(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    if expected is None:
        moves_nothing(r)  # a bare way word then praise: approval, sarcasm or thanks
    else:
        acts(r, expected)


# --- a new start or end point in new words: any verb of starting or ending with a place ----------
# "set out from the right side instead" moved right, "start off higher up" moved up, "launch from
# somewhere else, a bit left" moved left, "wrap up the motion on top of the bowl" moved closer: the
# start and end lists named phrasings one by one. Now a verb of starting or ending (with its
# particle: "kick off", "set out", "wrap up") followed within three words by a place is a new
# start or end point (`unsupported._START_VERB`, `_END_VERB`, `_PLACE_COMPLEMENT`).

ENDPOINT_LINES = [
    "set out from the right side instead",
    "start off higher up",
    "launch from somewhere else, a bit left",
    "wrap up the motion on top of the bowl",
    # written after the mechanism, run once on it
    "begin the run over by the apple",
    "it should kick off next to the jug",
    "head out from the left side",
    "end the thing beside the bowl",
    "it needs to park itself on the cup",
    "settle on top of the jug when it's done",
    "tee off from somewhere higher",
    "closer to the bowl, then touch down next to the apple",
]


@pytest.mark.parametrize("line", ENDPOINT_LINES)
def test_a_new_start_or_end_in_new_words_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert any(u.startswith(("start point", "end point")) for u in r.unsupported), r.explain()


@pytest.mark.parametrize("line, expected", [
    ("stop crowding the cup so much", ["obj_distance_increase:cup"]),
    ("the start is fine, just go a bit higher", ["z_cart_increase"]),
])
def test_start_and_end_words_without_a_new_place_still_act(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- near misses by part of speech: a side word as an adjective, "left" as a verb, "a lift" as a ride --
# "my lower back is killing me, go slower" also moved down and back, "left my phone in the van" moved
# left, "he needs a lift home" moved up, "it pulls up just short of the jug" moved down, "back the revs
# off a bit" moved back. The words are claimed before any direction reads them (`polarity._IDIOMS`).

NEAR_MISS_LINES = [
    ("my lower back is killing me, go slower", ["speed_decrease"]),
    ("her right knee is bad, so slower please", ["speed_decrease"]),
    ("my lower back hurts, just keep away from the cup", ["obj_distance_increase:cup"]),
    ("his upper arm is in the way, anyway go faster", ["speed_increase"]),
    ("the guests left early, now go higher", ["z_cart_increase"]),
    ("my sister left for work, anyway slower", ["speed_decrease"]),
    ("left my phone in the van", None),
    ("can I get a lift to the station", None),
    ("he needs a lift home", None),
    ("it pulls up just short of the jug", None),
    ("back the revs off a bit", ["speed_decrease"]),
    ("back the feed rate right off", ["speed_decrease"]),
    ("my back is sore", None),
    # written after the mechanism, run once on it
    ("their front door is open, anyway higher please", ["z_cart_increase"]),
    ("my left ear is ringing, slow it down", ["speed_decrease"]),
    ("our back garden needs work", None),
    ("your right sleeve is caught, go further from the bowl", ["obj_distance_increase:bowl"]),
    ("everyone left already", None),
    ("the cleaner left early today, so go faster", ["speed_increase"]),
    ("left your charger on the desk", None),
    ("could you give me a lift tomorrow", None),
    ("the lift in our block is broken again", None),
    ("it pulls up way short of the apple", None),
    ("back the motor off a notch", ["speed_decrease"]),
]


@pytest.mark.parametrize("line, expected", NEAR_MISS_LINES)
def test_a_real_word_near_a_direction_stays_itself(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    judged(r, expected)


@pytest.mark.parametrize("line, expected", [
    ("move it to my left", ["y_cart_decrease"]),
    ("a bit more to her right", ["y_cart_increase"]),
    ("go over to my right", ["y_cart_increase"]),
    ("on your left a bit more", ["y_cart_decrease"]),
])
def test_a_side_after_a_preposition_and_a_possessive_is_a_way(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- room the arm gives now is a state, and "it can go nearer" is a way -----------------------------
# "it gives the cup a wide berth" moved FURTHER: the idiom of a request ("give the cup a wide berth"),
# said of what the arm does, was read as the request. "it can go nearer" after it was dropped as a
# place ("nearer the cup" says where), so the line went the wrong way. Now the room given is the
# state (it asks) and a comparative that ends its clause is a way.

GIVEN_LINES = [
    ("it gives the cup a wide berth", None),
    ("it keeps well clear of the bowl", None),
    ("it steers well clear of the jug every time", None),
    # written after the mechanism, run once on it
    ("it leaves the bowl a huge margin", None),
    ("the arm gave the apple plenty of space last run", None),
    # asks10: the berth alone may be wanted (asks, above); "it could get nearer" in its own clause says which is meant
    ("it always gives the jug a wide berth, it could get nearer", ["obj_distance_decrease:water jug"]),
    ("it's giving the cup tons of room, it may come nearer", ["obj_distance_decrease:cup"]),
    ("give the cup a wide berth", ["obj_distance_increase:cup"]),
    ("please give the bowl more room", ["obj_distance_increase:bowl"]),
    ("it's way too far from the apple, it should go nearer", ["obj_distance_decrease:apple"]),
    ("slower nearer the jug", ["obj_speed_decrease:water jug"]),
]


@pytest.mark.parametrize("line, expected", GIVEN_LINES)
def test_room_the_arm_gives_is_the_state_not_the_request(matcher, kitchen, line, expected):
    r = matcher.match(line, kitchen)
    judged(r, expected)


# --- the motion's 's is "is" before a place or a degree -------------------------------------------
# "the whole path's off to the right, I want it on the other side" style lines went RIGHT: "path's"
# was read as a possessive, so no description frame flipped the side it is on now.

@pytest.mark.parametrize("line, expected", [
    ("the route's drifting left, fix it", ["y_cart_increase"]),
    ("the whole motion's off to the left, other side please", ["y_cart_increase"]),
    ("the movement's really sluggish", ["speed_increase"]),
    ("the path's end is fine, just higher", ["z_cart_increase"]),  # a possessive stays one
])
def test_the_motions_s_is_is_before_a_place(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["finish in half the time", "start on cue and go higher"])
def test_a_time_after_a_verb_of_ending_is_no_place(line):
    from extract_chat.language.unsupported import find_unsupported

    assert not [u for u in find_unsupported(line) if u.category in ("start point", "end point")]


# --- an action said alongside the change, as a participle clause: all or nothing ---------------------
# "further right, keeping the tool level" style lines did the change and dropped the clause without a
# word ("higher, holding the cup steady" moved up): the clause has no direction word, so it was read as
# a filler. A verb in -ing with words after it, after the request, is a part of the line; when no
# feature can do it, nothing is applied and the reply says so.

ALONGSIDE_LINES = [
    "higher, holding the cup steady",
    "faster, keeping the gripper open",
    "a bit left, staying level",
    # written after the mechanism, run once on it
    "move it left, keeping the tool pointed straight down",
    "slower near the jug, tipping it gently",
    "go higher, carrying the cup level",
    "further from the bowl, rotating the wrist slowly",
    "a bit lower, gripping tighter",
    "higher near the cup, remaining upright the whole time",
]


@pytest.mark.parametrize("line", ALONGSIDE_LINES)
def test_an_action_alongside_the_change_is_not_dropped(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    ("slow down, passing the jug", ["obj_speed_decrease:water jug"]),
    ("closer to the apple, avoiding the cup", ["obj_distance_decrease:apple", "obj_distance_increase:cup"]),
    ("higher please, cheers mate", ["z_cart_increase"]),
])
def test_a_place_or_a_way_in_ing_stillacts(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    data = Path(__file__).resolve().parents[2] / "extract_chat" / "data"
    said = set()
    for path in data.glob("*.jsonl"):
        for row in path.read_text(encoding="utf-8").splitlines():
            if row.strip():
                record = json.loads(row)
                said.update(t["say"].lower() for t in record.get("turns", ()))
                if "utterance" in record:
                    said.add(record["utterance"].lower())
    tree = ast.parse(Path(__file__).read_text(encoding="utf-8"))
    ours = {n.value.lower() for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
