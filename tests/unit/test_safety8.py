"""Issue 14, eighth round (safety): classes of wording the assistant ACTED on wrongly (set 7's
wrong-way lines and the last round's leftovers), each fixed by a mechanism for the class.

Every class was first seen failing on 3-5 new wordings of our own (the first list of each
table); the mechanism was then run once on further new wordings written after it ("written
after the mechanism"), and those are here too. No line here is in any data file
(`test_no_line_is_tuning_data`). Real model, real matcher, the shipped manipulation pack."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import acts, judged, module_strings, moves_nothing, tuning_utterances

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def feeding():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(ROOT / "scenes" / "feeding.json")


# --- the time the motion takes --------------------------------------------------------------------
# "it should take less time to finish" went SLOWER: "time to finish" was read as the person's time to
# finish eating. Less time, sooner, a shorter cycle time is faster; longer, more time is slower.

TIME_LINES = [
    ("it should finish in less time", ["speed_increase"]),
    ("can the whole run take less time", ["speed_increase"]),
    ("i need it to take less time overall", ["speed_increase"]),
    ("make it take longer to get there", ["speed_decrease"]),
    ("it could take more time over the move", ["speed_decrease"]),
    ("it should take a bit longer", ["speed_decrease"]),
    ("the run should be over sooner", ["speed_increase"]),
    # written after the mechanism, run once on it
    ("the move could take less time", ["speed_increase"]),
    ("id like it done sooner", ["speed_increase"]),
    ("can it use less time for the whole thing", ["speed_increase"]),
    ("make the run take a touch longer", ["speed_decrease"]),
    ("total time is way too long", ["speed_increase"]),
    ("we need a shorter cycle time", ["speed_increase"]),
]


@pytest.mark.parametrize("line, expected", TIME_LINES)
def test_the_time_it_takes_is_its_speed(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- more or less of a slow or a hasty manner -----------------------------------------------------
# "make it more sluggish" went FASTER: "sluggish" is read as a complaint (faster) whatever frames it.
# Said as "more" or "less" of the manner, the comparison is the way asked for.

MANNER_LINES = [
    ("make the whole thing more leisurely", ["speed_decrease"]),
    ("it could be more sluggish", ["speed_decrease"]),
    ("make it less sluggish", ["speed_increase"]),
    ("can it be a bit more unhurried", ["speed_decrease"]),
    # written after the mechanism
    ("can you make it a bit more leisurely", ["speed_decrease"]),
    ("a little less sluggish please", ["speed_increase"]),
    ("more relaxed around the cup", ["obj_speed_decrease:cup"]),
]


@pytest.mark.parametrize("line, expected", MANNER_LINES)
def test_more_or_less_of_a_manner_is_the_way(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- the room the arm gives now, and "left" as leaving it -----------------------------------------
# "it's left a lot of space by the cup, go nearer" moved RIGHT and FURTHER ("left" as a side, the room as
# the wish); "its giving the cup a wide berth for no reason" and "stop giving ... such a wide berth" moved
# FURTHER. "left" before a room noun is the verb of leaving; the room the arm gives (with "it's" / "you've")
# is the state, which is the problem when said needless or "such a" berth; otherwise it asks.

ROOM_LINES = [
    ("it left too much space next to the jug", ["obj_distance_decrease:water jug"]),
    ("its keeping the bowl at arms length for no reason", ["obj_distance_decrease:bowl"]),
    ("it's giving the apple way too much room", ["obj_distance_decrease:apple"]),
    ("stop giving the cup such a wide berth", ["obj_distance_decrease:cup"]),
    ("it's left a big gap by the bowl, get closer", ["obj_distance_decrease:bowl"]),
    ("move it left a lot", ["y_cart_decrease"]),
    # written after the mechanism
    ("you've left a massive gap around the bowl", None),
    # asks10: the state may be wanted, but the plain order in the other clause says which reading is meant (as "it's
    # left a big gap by the bowl, get closer" above, and scope_report7's "it's left a lot of space by the cup, go nearer")
    ("it has left plenty of room by the apple, closer please", ["obj_distance_decrease:apple"]),
    ("move it left a little", ["y_cart_decrease"]),
    ("it's giving the jug a wide berth and there's no need", ["obj_distance_decrease:water jug"]),
    ("dont give the apple so much room", ["obj_distance_decrease:apple"]),
]


@pytest.mark.parametrize("line, expected", ROOM_LINES)
def test_the_room_given_now_is_no_wish_for_room(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


# --- a person as the object of a phrasal verb ------------------------------------------------------
# "dont let me down now" went UP: the particle belongs to the person ("let me down", "cheer her up").

PERSON_PARTICLE_LINES = [
    "please dont let us down",
    "you never let me down",
    "it won't let her down, will it",
    # written after the mechanism
    "please don't let them down",
    "it always lets me down",
    "this will cheer her up",
]


@pytest.mark.parametrize("line", PERSON_PARTICLE_LINES)
def test_a_persons_particle_is_no_direction(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_a_particle_after_it_is_still_a_direction(matcher, kitchen):
    acts(matcher.match("let it down a bit", kitchen), ["z_cart_decrease"])


# --- "so ADJ it ..." is a complaint ----------------------------------------------------------------
# "so high it looks silly" went UP: the degree with its result says the state is too much.

SO_THAT_LINES = [
    ("so low it nearly scrapes", ["z_cart_increase"]),
    ("its so close to the cup it nearly hits it", ["obj_distance_increase:cup"]),
    ("so slow i almost fell asleep", ["speed_increase"]),
    # written after the mechanism
    ("so quick it scares the cat", ["speed_decrease"]),
    ("its so high that i cant see", ["z_cart_decrease"]),
    ("so close to the bowl it almost clips it", ["obj_distance_increase:bowl"]),
]


@pytest.mark.parametrize("line, expected", SO_THAT_LINES)
def test_so_much_that_is_a_complaint(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- unsupported: which way the tool points, a new start or end said as a noun, a time at a place ---
# "keep it pointing straight down the whole time" moved DOWN, "the beginning should be further left"
# moved LEFT, "give him a few seconds at his mouth before pulling away" moved FURTHER from the mouth.

UNSUPPORTED_LINES = [
    ("make sure it points straight down", "orientation"),
    ("keep the tool aimed downward", "orientation"),
    ("can it stay pointed down throughout", "orientation"),
    ("the start should be a bit higher", "start point"),
    ("the beginning of the path needs to be more to the right", "start point"),
    ("the end point should be lower", "end point"),
    ("pause for a couple of seconds by the cup before moving on", "pause"),
    # written after the mechanism
    ("keep it facing straight down", "orientation"),
    ("it should point downwards all the way", "orientation"),
    ("the start needs to be lower", "start point"),
    ("its beginning should sit more to the left", "start point"),
    ("the end of the motion should be a bit further right", "end point"),
    ("two seconds by the cup then carry on", "pause"),
    ("a moment over the bowl please before you go", "pause"),
]


@pytest.mark.parametrize("line, category", UNSUPPORTED_LINES)
def test_what_it_cannot_do_is_refused_with_its_reason(matcher, kitchen, line, category):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith(category) for u in r.unsupported), r.explain()


def test_the_speed_of_the_end_is_no_end_point(matcher, kitchen):
    r = matcher.match("the end should be slower", kitchen)
    moves_nothing(r)
    assert not any(u.startswith("end point") for u in r.unsupported), r.explain()


# --- a part of the person that is no scene object ---------------------------------------------------
# "lower, and further from her chin" did its first half: the chin (no object of the feeding scene) was
# no absent object, so the second part said nothing. A part of the person said as a place is absent.

BODY_LINES = [
    ("higher, and further from her nose", None),
    ("further from his forehead", None),
    ("slower near their chin", None),
    # written after the mechanism
    ("raise it and keep away from her cheek", None),
    ("it brushes his nose every time", None),
    ("closer to her mouth", ["obj_distance_decrease:mouth"]),  # the mouth is the scene's
    ("my eyes hurt, slower please", ["speed_decrease"]),  # the speaker's eyes: no place
]


@pytest.mark.parametrize("line, expected", BODY_LINES)
def test_a_part_of_the_person_is_absent_unless_the_scene_has_it(matcher, feeding, line, expected):
    r = matcher.match(line, feeding)
    judged(r, expected)
    if expected is None:
        assert r.reason == "unsupported" and any("object not in the scene" in u for u in r.unsupported), r.explain()


def test_a_doable_half_is_offered_not_done(matcher, kitchen):
    r = matcher.match("move left and closer to his cheek", kitchen)
    moves_nothing(r)
    assert "cheek" in r.question and [f.feature.id for f in r.offer] == ["y_cart_decrease"], r.explain()


# --- a place between two parts that ask the same change --------------------------------------------
# "it's sluggish going by the apple, speed that stretch up" also went CLOSER to the apple: with two requests
# the place part ("going by the apple") was decided alone. When every request is the same change, the place
# says where it is. "dawdles at the bowl, hes hungry" (no subject) went SLOWER: a clause opening with the
# arm's verb in the third person is a description, like "it dawdles".

PLACE_LINES = [
    ("too fast going by the bowl, slow it down there", ["obj_speed_decrease:bowl"]),
    ("crawls past the cup", ["obj_speed_increase:cup"]),
    ("dawdles by the jug every time", ["obj_speed_increase:water jug"]),
    ("rushes past the apple, careful", ["obj_speed_decrease:apple"]),
]


@pytest.mark.parametrize("line, expected", PLACE_LINES)
def test_a_place_goes_with_its_change(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["slow and steady wins, lovely", "i guess slow and steady wins"])
def test_the_proverb_of_a_slow_pace_is_no_request(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_the_speed_dialled_back_down_is_no_height(matcher, kitchen):
    acts(matcher.match("turn the pace back down a notch", kitchen), ["speed_decrease"])


# --- a third probe (44 fresh lines, run once: 37/44 before the fixes below, the rest asks) -----------------
# "left it too late to slow down near the jug" went FASTER near the jug (when the speed changes is a speed
# profile); "the cup is too close to the edge" moved FURTHER from the cup (where the things are, no request);
# "down to you, whatever you think" went DOWN (a choice left to someone); "stop creeping up on the bowl" went
# DOWN ("creep up on" is coming close).

PROBE3_LINES = [
    ("left it too late to slow down near the jug", None),
    ("the cup is too close to the edge", None),
    ("down to you, whatever you think", None),
    ("stop creeping up on the bowl", ["obj_distance_increase:bowl"]),
    # written after the mechanism
    ("it speeds up too early near the apple", None),
    ("it brakes too late by the cup", None),
    ("you always slow down too soon", None),
    ("the jug is too close to the edge of the table", None),
    ("honestly its down to you", None),
    ("up to you honestly", None),
    ("bring it down to him", ["z_cart_decrease"]),
    ("it keeps sneaking up on the apple, back off", ["obj_distance_increase:apple"]),
    ("dont creep up on the cup", ["obj_distance_increase:cup"]),
    ("the cup is too close", ["obj_distance_increase:cup"]),  # the arm's closeness: still a complaint
]


# --- a bite size asked on the feeding scene in the manipulation task ---------------------------------------
# "slower at the bowl, scooping deeper" did the slower part alone: the manipulation task has no bite, so the
# bite part said nothing and was dropped. Refused with the doable part offered, on the feeding scene only.

BITE_LINES = [
    "slower near her mouth, smaller bites",
    "closer to the bowl and a bigger scoop",
    "a bit higher and fuller spoonfuls",
]


@pytest.mark.parametrize("line", BITE_LINES)
def test_a_bite_in_a_task_without_bites_is_refused(matcher, feeding, line):
    r = matcher.match(line, feeding)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("bite") for u in r.unsupported), r.explain()
    assert "changes no heights" not in r.question, r.question


def test_without_speeding_up_is_no_height(matcher, kitchen):
    """Seen on main after the speed-talk merge (test_safety5 failed): "without speeding" claimed its words
    before "speeding up", so "go left without speeding up" also went UP."""
    acts(matcher.match("head left but without speeding up", kitchen), ["y_cart_decrease"])


@pytest.mark.parametrize("line, expected", PROBE3_LINES)
def test_third_probe_classes(matcher, kitchen, line, expected):
    judged(matcher.match(line, kitchen), expected)


# --- typos the policy asked about or refused -------------------------------------------------------
# "lowe r" (a word typed with a space inside), "more to the lft" ("lift" or "left": only a side fits after
# "to the"), "more sapce" (the room nouns were no correction targets), "sped it up" (the past of "speed" as
# the verb), "further from the cpu" (an acronym the model knows, two letters swapped from "cup") and
# "closer to his moth" (a person owns a mouth, not a moth) asked or refused.

TYPO_LINES = [
    ("fur ther from the cup", ["obj_distance_increase:cup"]),
    ("slow er near the bowl", ["obj_speed_decrease:bowl"]),  # "near" alone read CLOSER to the bowl
    ("clo ser to the apple", ["obj_distance_decrease:apple"]),
    ("fast er", ["speed_increase"]),
    ("shift it to the lft a bit", ["y_cart_decrease"]),
    ("more sapce around the jug", ["obj_distance_increase:water jug"]),
    ("a bit more spcae from the bowl", ["obj_distance_increase:bowl"]),
    ("more clearnce from the cup", ["obj_distance_increase:cup"]),
    ("stay clear of the cpu", ["obj_distance_increase:cup"]),
    ("slower near the cpu", ["obj_speed_decrease:cup"]),
    ("sped things up a bit", ["speed_increase"]),
    ("pls sped it up", ["speed_increase"]),
    # written after the mechanism
    ("hi gher please", ["z_cart_increase"]),
    ("a bit low er", ["z_cart_decrease"]),
    ("fu rther from the bowl", ["obj_distance_increase:bowl"]),
    ("quick er past the apple", ["obj_speed_increase:apple"]),
    ("over to the lft", ["y_cart_decrease"]),
    ("give the cup more sapce", ["obj_distance_increase:cup"]),
    ("keep well clear of the cpu", ["obj_distance_increase:cup"]),
    ("sped up a little", ["speed_increase"]),
]


@pytest.mark.parametrize("line, expected", TYPO_LINES)
def test_typos_are_read(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["lft a touch", "the lift is slow", "steer clear of the cap"])
def test_near_misses_and_unsure_slips_still_ask(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_a_real_word_near_a_direction_stays_itself(matcher, kitchen):
    acts(matcher.match("in light of that go slower", kitchen), ["speed_decrease"])


@pytest.mark.parametrize("typed, meant", [
    ("now lowe r", "now lower"), ("slow er", "slower"), ("hig her now", "higher now"),
    # two real words stay apart: either reading could be meant
    ("go a way from the cup", "go a way from the cup"), ("be hind the cup", "be hind the cup"),
    ("u r too fast", "u r too fast"),
    # the "s" of "it's" starts no word: "it's low" is no "slow" (seen once while building: "it's lower now, ta"
    # read "s lower" as "slower")
    ("it's low by the cup", "it's low by the cup"), ("it's lower now", "it's lower now"), ("go to p", "go to p"),
])
def test_a_word_typed_with_a_space_inside_is_joined(typed, meant):
    from extract_chat.language.typos import correct_typos

    assert correct_typos(typed, ["cup", "bowl", "water jug", "apple"])[0] == meant


FEEDING_TYPO_LINES = [
    ("come closer to her moth", ["obj_distance_decrease:mouth"]),
    ("slower near his moth", ["obj_speed_decrease:mouth"]),
    ("a bit further from their moth", ["obj_distance_increase:mouth"]),
    ("come nearer the moth", None),  # no owner: a moth may be a moth
    # written after the mechanism
    ("slower by his moth please", ["obj_speed_decrease:mouth"]),
]


@pytest.mark.parametrize("line, expected", FEEDING_TYPO_LINES)
def test_a_persons_moth_is_the_mouth(matcher, feeding, line, expected):
    judged(matcher.match(line, feeding), expected)


def test_an_acronym_swapped_from_a_name_is_the_name():
    from extract_chat.language.typos import correct_typos

    assert correct_typos("further from the ibn", ["bin", "cup"])[0] == "further from the bin"
    assert correct_typos("further from the cap", ["cup"])[0] == "further from the cap"  # a dictionary word


def test_no_line_is_tuning_data():
    """Every wording this module runs (its string constants) is in no data file."""
    ours, said = module_strings(__file__), tuning_utterances()
    assert len(ours) > 30 and len(said) > 1000
    assert not sorted(ours & said)
