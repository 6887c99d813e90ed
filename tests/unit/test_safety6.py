"""Issue 14, sixth round (safety): classes of wording the assistant ACTED on wrongly (a wrong
direction, a feature too many, a move for a line that asks for none), found by probing with
wordings of our own. Each class was first seen failing on 3-5 new wordings; the mechanism that
fixes it is then shown on further new wordings written before it ran on them. No line here is
in any data file (`test_no_line_is_tuning_data` checks it). Real model, real matcher."""

from __future__ import annotations

import ast
import json
from pathlib import Path

import pytest

from extract_chat.language.polarity import read_polarity
from tests.conftest import KITCHEN, acts, moves_nothing

NAMES = [n for n, _ in KITCHEN]




# --- the particle of a speed verb, with its object between ("speed that bit up") -------------
# "it dawdles by the bowl, speed that bit up" moved UP as well: the "up" of the phrasal verb was
# read as a height once an object stood between the verb and its particle.

PARTICLE_LINES = [
    ("it's crawling by the cup, speed this part up", ["obj_speed_increase:cup"]),
    ("it rushes past the jug, slow that bit down", ["obj_speed_decrease:water jug"]),
    ("slow the stretch by the bowl down", ["obj_speed_decrease:bowl"]),
    ("speed the bit near the cup up", ["obj_speed_increase:cup"]),
    ("slow up a bit", ["speed_decrease"]),
    # written after the mechanism, run once on it
    ("it plods along by the apple, speed that stretch up", ["obj_speed_increase:apple"]),
    ("too jumpy near the jug, slow this bit down", ["obj_speed_decrease:water jug"]),
    ("slow up, it's too quick", ["speed_decrease"]),
    ("could you slow the approach down a touch", ["speed_decrease"]),
]


@pytest.mark.parametrize("line, expected", PARTICLE_LINES)
def test_the_particle_of_a_speed_verb_is_no_height(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["speed that bit up", "slow the last part down", "pep that bit up",
                                  "calm that part down", "hurry that stretch up"])
def test_a_speed_verb_with_its_object_reads_no_vertical(line):
    axes = read_polarity(line, NAMES)
    assert "vertical" not in axes and axes["speed"].sign != 0, axes


@pytest.mark.parametrize("line", ["speed the middle bit up", "slow the last part down", "speed the first half up a bit",
                                  "hurry the last stretch up"])
def test_the_speed_of_one_part_of_the_run_is_a_speed_profile(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("speed profile") for u in r.unsupported), r.explain()


def test_a_moving_verb_keeps_its_particle(matcher, kitchen):
    acts(matcher.match("bring it up a notch", kitchen), ["z_cart_increase"])
    assert read_polarity("slow it down and bring it up", NAMES)["vertical"].sign == 1


# --- a bare particle before a place says where ("slow down up there") ------------------------

@pytest.mark.parametrize("line, expected", [
    ("slow down up there", ["speed_decrease"]), ("speed up down there", ["speed_increase"]),
    ("up there it's too slow", ["speed_increase"]), ("down by the bowl it's too fast", ["obj_speed_decrease:bowl"]),
    ("up near the cup, go faster", ["obj_speed_increase:cup"]),
    # written after the mechanism
    ("slow down back there by the cup", ["obj_speed_decrease:cup"]), ("speed up over there", ["speed_increase"]),
    ("down near the bowl it drags, faster", ["obj_speed_increase:bowl"]),
])
def test_a_particle_before_a_place_is_where(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["go up near the cup and faster", "move it down there, slower", "down by 3 cm, and slower",
                                  "up by a couple of centimetres, then faster"])
def test_a_particle_after_a_moving_verb_stays_a_direction(line):
    assert read_polarity(line, NAMES)["vertical"].sign != 0


# --- approval of the motion as it is now ("now it's lower, perfect") --------------------------
# "that's way faster, great job" went SLOWER, "now it's lower, perfect" HIGHER: the description
# frame flipped what the person liked.

APPROVED = [
    "ooh that's fast, i like it", "that's way faster, great job", "now it's lower, perfect",
    "love that it goes slower near the cup now", "nice and slow, just how i like it", "yes! closer to the apple like that",
    # written after the mechanism
    "oh nice, it's quicker now, thanks", "it's higher now, that's much better", "further from the cup now, i like that",
    "good job, it's slower near the bowl now", "i love that it goes further left now",
    # the closing thanks is read off before the decision (main's discourse reader): the check reads the line
    "ahh it's further from the bowl now, cheers", "it's lower now, ta",
]


@pytest.mark.parametrize("line", APPROVED)
def test_approval_of_the_motion_as_it_ismoves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)


@pytest.mark.parametrize("line, expected", [
    ("great job, now go higher", ["z_cart_increase"]), ("perfect, but a bit more to the left", ["y_cart_decrease"]),
    ("thanks, faster please", ["speed_increase"]), ("nice work, but a bit slower please", ["speed_decrease"]),
    ("perfect, now a touch further from the jug", ["obj_distance_increase:water jug"]), ("thanks, slower", ["speed_decrease"]),
    # sarcasm keeps its reading: a word of harm or "again" says the praise is a complaint
    ("oh brilliant, faster again", ["speed_decrease"]), ("it scrapes the table, great job", ["z_cart_increase"]),
])
def test_praise_beside_a_request_or_sarcasm_stillacts(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- a request taken back in the same line ("go faster, just kidding") --------------------

@pytest.mark.parametrize("line", [
    "go faster, just kidding", "go faster, i was joking", "lower it, or actually leave it",
    # written after the mechanism
    "go up... nah forget it", "slower near the apple, never mind", "a bit to the left, just joking",
    "move closer to the bowl, actually no", "up, or actually, leave it as it is",
])
def test_a_request_taken_backmoves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert "took" in r.question, r.question


@pytest.mark.parametrize("line, expected", [
    ("ignore that, go higher", ["z_cart_increase"]), ("it's too fast, no kidding", ["speed_decrease"]),
    ("never mind that, go left", ["y_cart_decrease"]), ("leave it higher", ["z_cart_increase"]),
])
def test_a_retraction_before_the_request_or_an_insistence_takes_nothing_back(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- a suggestion said to be unneeded after all ("faster would be nice but it's fine as is") --

@pytest.mark.parametrize("line", [
    "faster would be nice but it's fine as is", "it could go left, but honestly it's fine",
    "i guess it could be higher, nah it's ok",
    # written after the mechanism
    "slower would be better, but it's ok really", "maybe a bit further from the cup, nah it's fine",
    "go lower i guess, actually it's all good", "could be a touch quicker, but honestly it's fine as it is",
])
def test_a_suggestion_withdrawn_as_finemoves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_a_bare_its_fine_reassures_and_the_request_stands(matcher, kitchen):
    acts(matcher.match("go higher, it's fine, the cup is out of the way", kitchen), ["z_cart_increase"])


# --- a negative question whose subject is the change ("wouldn't slower be safer?") ----------
# it went FASTER: the "n't" flipped the change it suggests.

@pytest.mark.parametrize("line, expected", [
    ("wouldn't slower be safer?", ["speed_decrease"]),
    # written after the mechanism
    ("isn't lower better here?", ["z_cart_decrease"]), ("wouldn't further from the jug be safer?", ["obj_distance_increase:water jug"]),
    ("doesn't slower make more sense near the cup?", ["obj_speed_decrease:cup"]),
])
def test_a_negative_question_about_a_change_suggests_it(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- "(it) sure is speedy": the description with its subject left out ---------------------

@pytest.mark.parametrize("line, expected", [
    ("sure is speedy today", ["speed_decrease"]),
    # written after the mechanism
    ("sure is slow today", ["speed_increase"]), ("sure looks low", ["z_cart_increase"]),
    ("it sure goes close to the bowl", ["obj_distance_increase:bowl"]),
])
def test_sure_is_describes_the_motion(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- a contrast with another axis ("more to the right rather than up") ----------------------
# it moved DOWN and dropped the right: "the right rather" was read as "the right idea" (a noun
# after the adjective), and "rather than up" as a request for down.

@pytest.mark.parametrize("line, expected", [
    ("more to the right rather than up", ["y_cart_increase"]), ("faster instead of higher", ["speed_increase"]),
    ("go left not up", ["y_cart_decrease"]),
    # written after the mechanism
    ("to the left rather than higher", ["y_cart_decrease"]), ("go faster instead of further from the cup", ["speed_increase"]),
    ("closer to the bowl as opposed to lower", ["obj_distance_decrease:bowl"]), ("move right not down", ["y_cart_increase"]),
    ("instead of going left, slow down", ["speed_decrease"]),
])
def test_a_contrast_on_another_axis_is_no_request(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", [("rather than left, go right", ["y_cart_increase"]),
                                            ("not up, down", ["z_cart_decrease"])])
def test_a_contrast_on_the_same_axis_is_the_request(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", ["shift to the right because the cup is there", "to the left unless that's hard",
                                  "to the right whilst passing the bowl", "go to the right sorry"])
def test_a_side_after_to_the_is_a_way_whatever_follows(line):
    assert "lateral" in read_polarity(line, NAMES), line


def test_the_right_idea_is_still_no_side():
    assert "lateral" not in read_polarity("that's the right idea", NAMES)


# --- a place after a word of restraint ("easy near the bowl") ----------------------------
# "faster overall, but easy near the bowl" moved CLOSER to the bowl; "hold back a bit near the
# apple" too: "near" was read as "closer" though only the place of the care.

@pytest.mark.parametrize("line", [
    "hold back a bit near the apple", "hold back by the cup", "steady past the apple", "steady near the jug",
    "quicker overall, but easy around the cup",
])
def test_a_place_after_restraint_is_no_distance(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    assert not any("distance" in f.feature.id for f in r.features), r.explain()
    assert "distance" not in read_polarity(line.split(",")[-1], NAMES)


@pytest.mark.parametrize("line", ["too jumpy near the jug", "too wobbly by the bowl", "far too shaky near the cup"])
def test_too_and_another_word_before_a_place_is_no_distance(line):
    assert "distance" not in read_polarity(line, NAMES)


def test_too_near_is_still_further():
    assert read_polarity("it's far too near the cup", NAMES)["distance"].sign == 1


# --- near misses: a side as a subject, "right," as a word of discourse, other senses ------

@pytest.mark.parametrize("line", [
    "left side looks tidy", "right side looks a bit messy", "the top part looks great",
    "right, i'm off for lunch", "right, who wants tea", "alright, let's try again",
    "i'm so far behind on my emails", "looking forward to lunch", "looking forward to seeing it run",
    "left it running overnight", "i left them on the bench", "lift is broken in our building", "drop is fine",
    "sorry, running a bit slow today",
    # what the speaker did: "i left it on the table" moved DOWN ("on the table")
    "i left it on the table", "we moved the cup left", "i put the bowl down near the jug", "sorry, i knocked the apple over",
])
def test_near_misses_move_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)


@pytest.mark.parametrize("line, expected", [("right, now go left", ["y_cart_decrease"]), ("keep left it's safer", ["y_cart_decrease"])])
def test_right_as_discourse_leaves_the_request(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line, expected", [("i said go left, remember", ["y_cart_decrease"]), ("we want it lower", ["z_cart_decrease"])])
def test_what_the_speaker_said_or_wants_is_still_a_request(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


def test_a_bare_right_before_another_direction_still_asks(matcher, kitchen):
    r = matcher.match("right. go up", kitchen)
    moves_nothing(r)
    assert "'right'" in r.question


# --- a return to an earlier state, and a bound ("no closer than now") ------------------------

@pytest.mark.parametrize("line", ["move right, then back to where it was", "go left, then back to how it was",
                                  "put it back to the original position"])
def test_a_return_is_no_depth(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)


@pytest.mark.parametrize("line", ["no closer to the cup than now", "no further from the jug than this",
                                  "no slower than now please", "go no lower than the bowl"])
def test_a_boundmoves_nothing(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)


# --- the same change near an object and all the way ("it crawls by the jug, speed up") ------

@pytest.mark.parametrize("line, expected", [
    ("it crawls by the jug, speed up", ["obj_speed_increase:water jug"]),
    ("up by the jug it crawls, speed up", ["obj_speed_increase:water jug"]),
    ("slower, and gently near the bowl", ["obj_speed_decrease:bowl"]),
])
def test_a_change_said_again_with_its_place_is_made_there_once(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


def test_a_speed_up_overall_and_a_slow_down_near_a_thing_are_both_done(matcher, kitchen):
    acts(matcher.match("faster overall, but take it easy near the cup", kitchen), ["speed_increase", "obj_speed_decrease:cup"])


# --- one subject list for both description frames (`polarity._MOTION_SUBJECT`) -------------
# "its path swerves to the left" went LEFT: any regular verb made a description only after "it"
# or "the arm/path/...", not after "its path", "this thing", "the hand", "its route".

@pytest.mark.parametrize("line, expected", [
    ("its path swerves to the left", ["y_cart_increase"]), ("this thing swerves left every time", ["y_cart_increase"]),
    ("the hand swoops low over the bowl", ["z_cart_increase"]), ("its route bends towards the jug", ["obj_distance_increase:water jug"]),
    ("your approach veers right", ["y_cart_decrease"]), ("that move drifts right", ["y_cart_decrease"]),
])
def test_any_verb_after_the_motion_as_subject_describes_it(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- a part that says "the opposite there", a constraint, a place left out -----------------
# "faster, but the opposite near the jug" moved CLOSER to the jug; "go up, but don't go faster"
# slowed down too; "slower, though not near the apple" moved away from the apple.

@pytest.mark.parametrize("line", [
    "faster, but the opposite near the jug", "left, and the other way near the jug",
    # written after the mechanism
    "slower, and the reverse around the bowl", "go higher, but the other way round by the apple",
    "closer to the cup and vice versa for the jug",
])
def test_the_opposite_somewhere_elsemoves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    ("go up, but don't go faster", ["z_cart_increase"]),
    # written after the mechanism
    ("move left, but don't go lower", ["y_cart_decrease"]), ("raise it, just don't go faster", ["z_cart_increase"]),
    ("higher, but don't slow down", ["z_cart_increase"]),
])
def test_a_constraint_on_another_axis_is_no_change(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


@pytest.mark.parametrize("line", [
    "slower, though not near the apple",
    # written after the mechanism
    "faster, though not by the cup", "slow down, just not near the bowl", "quicker, although not around the apple",
])
def test_a_speed_change_except_near_a_thing_is_refused(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("except") for u in r.unsupported), r.explain()


@pytest.mark.parametrize("line", ["gentle round the jug, and faster elsewhere",
                                  "slower by the cup and quicker for the rest of the way"])
def test_elsewhere_is_except(matcher, kitchen, line):
    r = matcher.match(line, kitchen)
    moves_nothing(r)
    assert r.reason == "unsupported" and any(u.startswith("except") for u in r.unsupported), r.explain()


# --- a doubt about the need, a request doubted at once ----------------------------------
# "not sure it needs to be any lower" went HIGHER ("be any" read as a complaint).

@pytest.mark.parametrize("line", [
    "not sure it needs to be any lower", "hmm, lower maybe, or maybe not", "possibly higher, possibly not",
    # written after the mechanism
    "i don't think it has to go any faster", "not convinced it should be further from the cup",
    "i doubt it needs to be higher", "left perhaps, or perhaps not", "slower near the jug, maybe not",
])
def test_a_doubted_changemoves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


@pytest.mark.parametrize("line, expected", [
    ("why would you go left there?", ["y_cart_increase"]),
    # written after the mechanism
    ("why would it go so close to the bowl?", ["obj_distance_increase:bowl"]), ("why'd you go up there?", ["z_cart_decrease"]),
])
def test_why_would_it_complains(matcher, kitchen, line, expected):
    acts(matcher.match(line, kitchen), expected)


# --- the feeding scene: discourse and a side of the face ------------------------------------

@pytest.mark.parametrize("line", ["right, she's finished", "left side of her mouth is sore", "right, he's had enough for now"])
def test_feeding_remarks_move_nothing(matcher, line):
    from extract_chat.formats.scene_files import load_scene

    scene = load_scene(Path(__file__).resolve().parents[2] / "scenes" / "feeding.json")
    moves_nothing(matcher.match(line, scene))


@pytest.mark.parametrize("line", ["by her mouth, go slower", "up by her mouth, go slower", "slow down, by his mouth"])
def test_feeding_speed_tied_to_the_mouth_by_a_clause_of_place_is_refused(real_encoder, line):
    # "up by her mouth, go slower" slowed the whole feeding motion once its "up" was read as a place:
    # the place stood in a clause of its own, beside the speed's (`local_speed.speed_place`)
    from extract_chat.features.templates import load_pack
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import Matcher

    scene = load_scene(Path(__file__).resolve().parents[2] / "scenes" / "feeding.json")
    r = Matcher(real_encoder, load_pack("feeding", overlay=False)).match(line, scene)
    moves_nothing(r)
    assert r.reason == "unsupported" and [f.feature.id for f in r.offer] == ["speed_decrease"], r.explain()


# --- a line read whole with no direction word, whose parts have one -------------------------
# "keep it up, it's going great" moved UP: cut at the comma, "keep it up" lost the praise that
# makes it "go on as you are".

@pytest.mark.parametrize("line", [
    "keep it up, it's going great", "keep that up, nice work",
    # written after the mechanism
    "keep it up, you're doing great", "keep this up, looking good",
])
def test_keep_it_up_with_praise_aftermoves_nothing(matcher, kitchen, line):
    moves_nothing(matcher.match(line, kitchen))


def test_keep_it_up_high_is_still_a_height(matcher, kitchen):
    acts(matcher.match("keep it up high, nice work", kitchen), ["z_cart_increase"])


# --- the wordings above are our own ------------------------------------------------------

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
    assert len(ours) > 100 and len(said) > 1000
    assert not sorted(ours & said)
