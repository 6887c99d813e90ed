"""Amounts as people say them (issue 15, second round): numbers in words, decimal commas,
approximate amounts and ranges, vague amounts and maximum distances (asked about), more
speed factors and minimum-distance phrasings, amounts in follow-ups and in every part of a
compound, a local speed factor the robot caps, and the judge in a compound.

Parsing is checked alone; the rest with the real model, the real robot stage (xArm6
through Pinocchio and Ruckig) where a robot matters, and the real dialogue."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.language.intensity import parse_modifiers, strip_modifiers
from tests.conftest import line_scene

ROOT = Path(__file__).resolve().parents[2]
LATTE_RULE = ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"
LATTE_TUB = ROOT / "extract_chat" / "data" / "amounts" / "latte_tub.json"


# --- parsing -------------------------------------------------------------------------

@pytest.mark.parametrize("text, metres", [
    ("go five centimetres higher", 0.05), ("move twenty-five millimetres to the left", 0.025),
    ("thirty two mm lower", 0.032), ("one and a half centimetres right", 0.015), ("2 and a half cm up", 0.025),
    ("go 1/2 inch lower", 0.0127), ("a quarter of an inch up", 0.00635), ("lower it by a centimetre", 0.01),
    ("go up a foot", 0.3048), ("5 cms lower", 0.05), ("go up 2,5 cm", 0.025), ("move 1,000 mm up", 1.0),
])
def test_numbers_in_words_fractions_and_commas_are_lengths(text, metres):
    m = parse_modifiers(text)
    assert m.amount_m == pytest.approx(metres) and m.count == 1


def test_a_decimal_comma_and_a_couple_are_said_in_the_notes():
    assert parse_modifiers("go up 2,5 cm").notes == ("'2,5 cm' read as 2.5 cm (a decimal comma)",)
    m = parse_modifiers("a couple of centimetres lower")
    assert m.amount_m == pytest.approx(0.02) and "read as 2 centimetres" in m.notes[0]


# ("go up 5ish cm" is read as approximate since round 6: test_amounts6)
@pytest.mark.parametrize("text, words", [("go up 5b cm", "5b"), ("go up 1e3 mm", "1e3"), ("move 3x2 left", "3x2")])
def test_every_digit_is_an_amount_or_asked_about(text, words):
    """A number in a form no pattern reads is still an amount (asked about), never dropped."""
    m = parse_modifiers(text)
    assert m.count == 1 and m.unknown == words


@pytest.mark.parametrize("text, metres", [("go up 2in", 0.0508), ("go up 2 in", 0.0508), ("2 in higher", 0.0508)])
def test_inches_as_in_where_in_cannot_start_a_phrase(text, metres):
    assert parse_modifiers(text).amount_m == pytest.approx(metres)
    assert parse_modifiers("go up 2 in the middle").amount_m is None


def test_one_alone_is_no_number():
    assert parse_modifiers("go up one more time").count == 0
    assert parse_modifiers("the other one").count == 0
    assert parse_modifiers("go up two").number == 2.0


@pytest.mark.parametrize("text, metres", [
    ("go about 3 cm lower", 0.03), ("roughly 2 cm to the left", 0.02), ("move forward 4 cm or so", 0.04),
    ("approximately 10 mm up", 0.01),
])
def test_approximate_amounts_are_used_as_said_and_say_so(text, metres):
    m = parse_modifiers(text)
    assert m.amount_m == pytest.approx(metres) and m.count == 1
    assert len(m.notes) == 1 and "approximate" in m.notes[0]
    assert not re.search(r"\b(?:about|roughly|approximately|or so)\b", strip_modifiers(text))


@pytest.mark.parametrize("text, metres", [
    ("go 2-3 cm up", 0.025), ("move between 2 and 4 cm to the right", 0.03), ("go 2 to 3 cm lower", 0.025),
    ("1 or 2 cm higher", 0.015), ("3 cm to 5 cm back", 0.04),
])
def test_a_range_is_read_as_its_middle_and_says_so(text, metres):
    m = parse_modifiers(text)
    assert m.amount_m == pytest.approx(metres) and m.count == 1 and "range" in m.notes[0]


@pytest.mark.parametrize("text", ["a few centimetres higher", "move several millimetres left",
                                  "stay within 10 cm of the cup", "no further than 15 cm from the bowl",
                                  "at most 5 cm from the bowl"])
def test_vague_amounts_and_maximum_distances_are_unclear_not_numbers(text):
    m = parse_modifiers(text, ["cup", "bowl"])
    assert m.unclear and m.amount_m is None and m.number is None and m.count == 1


@pytest.mark.parametrize("text", ["stay at least 10 cm above the table", "go to 20 cm above the table",
                                  "move at a height of 20 cm", "keep it 15 cm high"])
def test_a_height_is_unclear_not_a_change(text):
    m = parse_modifiers(text)
    assert m.unclear and "not to a height" in m.unclear and m.amount_m is None
    assert parse_modifiers("stay 2 cm higher over the apple", ["apple"]).amount_m == pytest.approx(0.02)


@pytest.mark.parametrize("text", ["stay twice as far from the cup", "halve the distance to the bowl",
                                  "go half as high"])
def test_a_factor_of_a_distance_is_unclear(text):
    m = parse_modifiers(text, ["cup", "bowl"])
    assert m.unclear and "not by a factor" in m.unclear and m.factor is None


@pytest.mark.parametrize("text", ["go at 10 cm per second", "go 5 cm/s slower"])
def test_a_speed_in_cm_per_second_is_not_a_length(text):
    m = parse_modifiers(text)
    assert m.unknown and m.amount_m is None


@pytest.mark.parametrize("text, factor", [
    ("slow down by a factor of 2", 0.5), ("speed up by a factor of three", 3.0), ("slower by a factor of 0.5", 0.5),
    ("make it a third slower", 2 / 3), ("a quarter faster", 1.25), ("go at 50% speed", 0.5),
    ("reduce it to 80% of the current speed", 0.8), ("three times the speed", 3.0), ("at 2x speed", 2.0),
    ("halve the speed", 0.5), ("triple the speed", 3.0), ("at double speed", 2.0), ("three quarters speed", 0.75),
    ("half again as fast", 1.5), ("go five times as fast", 5.0), ("a 20% speed increase", 1.2),
    ("slow down by a third", 2 / 3), ("speed up by a quarter", 1.25), ("while slowing down by half", 0.5),
    ("accelerating by 20%", 1.2), ("slow down to 80%", 0.8), ("reduce the speed to 50 percent", 0.5),
    ("go x2 faster", 2.0), ("go 3× slower", 1 / 3),
])
def test_more_speed_factors(text, factor):
    m = parse_modifiers(text)
    assert m.factor == pytest.approx(factor) and m.count == 1
    assert m.implied == (("speed", 1 if factor > 1 else -1),)


def test_a_factor_without_a_way_is_no_factor():
    m = parse_modifiers("change the speed by a factor of 2")
    assert m.factor is None and m.unknown == "by a factor of 2"


@pytest.mark.parametrize("text, metres", [
    ("don't come within 15 cm of the bowl", 0.15), ("keep a 16 cm gap from the water jug", 0.16),
    ("stay more than 14 cm from the bowl", 0.14), ("keep a minimum distance of 12 cm from the bowl", 0.12),
    ("keep 10 cm of clearance from the bowl", 0.1), ("stay 10 cm or more from the cup", 0.1),
    ("never come closer than 8 cm to the cup", 0.08),
])
def test_more_minimum_distance_phrasings(text, metres):
    m = parse_modifiers(text, ["cup", "bowl", "water jug"])
    assert m.at_least and m.amount_m == pytest.approx(metres) and ("distance", 1) in m.implied


def test_a_distance_of_n_more_says_further():
    m = parse_modifiers("keep a distance of 0.1 more from the butternut squash", ["butternut squash"])
    assert not m.at_least and m.number == pytest.approx(0.1) and m.implied == (("distance", 1),)


def test_direction_words_are_read_without_the_amounts():
    assert parse_modifiers("right by 0.1").residual == "right"  # not the idiom "right by (the cup)"


@pytest.mark.parametrize("text", ["another 2 cm", "2 more cm", "a further 2 cm", "yet another 2 cm",
                                  "5 mm more please", "0.05 more", "do it again by 2 cm", "an extra 2 cm",
                                  "move it another 3 cm", "by another 2 cm", "another half inch"])
def test_follow_up_amounts_are_repeats(text):
    assert parse_modifiers(text).repeat


# --- the matcher with the real model ----------------------------------------------------

@pytest.fixture(scope="module")
def kitchen():
    return line_scene((("cup", (0.0, 0.1, 0.05)), ("bowl", (0.1, -0.05, 0.04)), ("apple", (-0.1, 0.0, 0.04))))


@pytest.fixture(scope="module")
def latte_tub():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(LATTE_TUB)


@pytest.fixture(scope="module")
def latte_rule():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(LATTE_RULE)


def _acts(result):
    assert not result.needs_clarification, result.question
    return [(f.feature.id, f.amount, f.factor, f.min_distance) for f in result.features]


def test_a_latte_compound_with_right_by_acts_on_both_parts(matcher, latte_tub):
    assert _acts(matcher.match("right by 0.1 and down by 0.05", latte_tub)) == [
        ("y_cart_increase", pytest.approx(0.1), None, None), ("z_cart_decrease", pytest.approx(0.05), None, None)]


def test_a_distance_of_n_more_is_further_on_latte(matcher, latte_rule):
    got = _acts(matcher.match("keep a distance of 0.1 more from the butternut squash", latte_rule))
    assert got == [("obj_distance_increase:butternut squash", pytest.approx(0.1), None, None)]


def test_three_parts_each_keep_their_amount(matcher, kitchen):
    assert _acts(matcher.match("go up 2 cm, 3 cm to the left and 20% slower", kitchen)) == [
        ("z_cart_increase", pytest.approx(0.02), None, None), ("y_cart_decrease", pytest.approx(0.03), None, None),
        ("speed_decrease", None, pytest.approx(0.8), None)]


def test_an_approximate_amount_is_explained_in_the_match(matcher, kitchen):
    r = matcher.match("go about 3 cm higher", kitchen)
    assert _acts(r) == [("z_cart_increase", pytest.approx(0.03), None, None)]
    assert "approximate" in r.features[0].amount_note and any("approximate" in n for n in r.notes)


@pytest.mark.parametrize("utterance", ["a few centimetres higher", "no further than 15 cm from the bowl",
                                       "stay within 10 cm of the cup", "go at 10 cm per second"])
def test_amounts_that_give_no_number_or_a_maximum_are_asked_about(matcher, kitchen, utterance):
    r = matcher.match(utterance, kitchen)
    assert r.needs_clarification and not r.features


def test_a_maximum_distance_says_what_it_can_do(matcher, kitchen):
    r = matcher.match("no further than 15 cm from the bowl", kitchen)
    assert r.reason == "amount" and "not within a distance" in r.question


# --- the dialogue ---------------------------------------------------------------------------

@pytest.fixture
def templates(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return tmp_path / "templates"


def _session(templates, encoder, scene=ROOT / "scenes" / "demo.json", robot="none"):
    from extract_chat.dialogue.factory import build_session

    return build_session(scene, templates_dir=templates, robot=robot, encoder=encoder)


def _z(s):
    return s.current.trajectory.positions[10:, 2]


def test_another_2_cm_repeats_the_last_change_by_2_cm(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("go 3 cm higher")
    z = _z(s).copy()
    r = s.handle("another 2 cm")
    assert r.kind == "applied" and r.turn["kind"] == "followup"
    assert np.median(_z(s) - z) == pytest.approx(0.02, abs=1e-4)
    rec = r.turn["amounts"][0]
    assert rec["words"] == "2 cm" and rec["status"] == "applied" and rec["asked"] == pytest.approx(0.02)
    assert "by 2 cm" in r.turn["explanation"]


def test_a_bare_number_more_is_scene_units_on_latte(templates, real_encoder):
    s = _session(templates, real_encoder, LATTE_RULE)
    s.handle("up 0.1")
    z = _z(s).copy()
    r = s.handle("0.05 more")
    assert r.kind == "applied" and np.median(_z(s) - z) == pytest.approx(0.05, abs=1e-4)


def test_a_bare_number_more_on_a_metric_scene_asks_the_unit_then_repeats(templates, real_encoder):
    """After a change with no unit ("go higher") "2 more" asks the unit; after one said in cm it is
    2 cm more, said so (round 10, the brief: the last change's unit carries; it asked "2 what?")."""
    s = _session(templates, real_encoder)
    s.handle("go higher")
    z = _z(s).copy()
    q = s.handle("2 more")
    assert q.kind == "question" and q.turn["reason"] == "amount_unit" and np.array_equal(_z(s), z)
    assert q.turn["amounts"] == [{"words": "2", "status": "asked", "reason": "amount_unit", "why": q.text}]
    a = s.handle("cm")
    assert a.kind == "applied" and a.turn["kind"] == "followup"
    assert np.median(_z(s) - z) == pytest.approx(0.02, abs=1e-4)
    s = _session(templates, real_encoder)
    s.handle("go 3 cm higher")
    z = _z(s).copy()
    r = s.handle("2 more")
    assert r.kind == "applied" and "in cm, the unit of turn 1" in r.text
    assert np.median(_z(s) - z) == pytest.approx(0.02, abs=1e-4)


def test_less_by_an_amount_takes_that_much_back_as_one_step(templates, real_encoder):
    s = _session(templates, real_encoder)
    z0 = _z(s).copy()
    s.handle("go 4 cm higher")
    n = len(s.history)
    r = s.handle("1 cm less")
    assert r.kind == "applied" and len(s.history) == n  # replaces the 4 cm: one history entry
    assert np.median(_z(s) - z0) == pytest.approx(0.03, abs=1e-4)


def test_less_by_an_amount_after_a_change_without_one_goes_back_by_it(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("go higher")
    z = _z(s).copy()
    r = s.handle("2 cm less")
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["z_cart_decrease"]
    assert np.median(z - _z(s)) == pytest.approx(0.02, abs=1e-4)


def test_a_follow_up_cue_does_not_swallow_an_amount_it_cannot_use(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("go 3 cm lower")
    before = s.current
    r = s.handle("make it take 5 seconds less")
    assert r.kind in ("question", "refused") and s.current is before
    assert r.turn["amounts"] and r.turn["amounts"][0]["words"] == "5 seconds"


def test_an_amount_for_the_wrong_kind_of_change_is_asked_about(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("half the speed")
    before = s.current
    r = s.handle("another 2 cm")
    assert r.kind == "question" and s.current is before and r.turn["amounts"][0]["status"] == "asked"


def test_an_approximate_amount_is_said_in_the_reply_and_record(templates, real_encoder):
    s = _session(templates, real_encoder)
    r = s.handle("go about 3 cm higher")
    assert r.kind == "applied" and "approximate" in r.text
    rec = r.turn["amounts"][0]
    assert rec["words"] == "about 3 cm" and "approximate" in rec["note"] and rec["status"] == "applied"


def test_a_local_speed_up_the_robot_caps_reports_what_it_reached(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    before = s.current
    r = s.handle("twice as fast near the cup")
    rec = r.turn["amounts"][0]
    cup = s.scene.find_object("cup").position
    i = int(np.argmin(np.linalg.norm(before.trajectory.positions - cup, axis=1)))
    t0, t1 = np.diff(before.plan.waypoint_times_s), np.diff(s.current.plan.waypoint_times_s)
    measured = (t0[i - 1] + t0[i]) / (t1[i - 1] + t1[i])
    assert measured < 1.8  # the robot's limits cap it
    assert rec["capped"] and rec["status"] == "capped" and rec["reached"] == pytest.approx(measured)
    assert f"Faster x{measured:.2f} near the cup (asked x2.00: capped by the robot's limits)" in r.text


def test_a_local_slow_down_the_robot_reaches_is_not_capped(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    r = s.handle("half as fast near the cup")
    rec = r.turn["amounts"][0]
    assert not rec["capped"] and rec["reached"] == pytest.approx(0.5, rel=0.05)


# --- the judge ----------------------------------------------------------------------------

def test_a_shift_is_read_outside_the_radius_of_an_object_the_line_pushes_from():
    """Pushing away from the jug moves the path near it along "back" too; the shift the
    person asked for is read where only it acts (and still fails when it is wrong)."""
    from types import SimpleNamespace

    from extract_chat.evaluation.amounts import Amount, measure
    from extract_chat.scene import Trajectory

    scene = line_scene((("jug", (0.3, 0.0, 0.2)),))
    p0 = scene.trajectory.positions
    near = np.linalg.norm(p0 - scene.find_object("jug").position, axis=1) < 0.3
    back = -scene.frame.direction("forward")
    p1 = p0 + 0.02 * back + np.where(near, 0.03, 0.0)[:, None] * back  # 2 cm back, 3 cm more near the jug
    before = SimpleNamespace(trajectory=Trajectory(p0))
    after = SimpleNamespace(trajectory=Trajectory(p1))
    shift = Amount("shift", 0.02, direction="back")
    push = Amount("min_distance", 0.1, object="jug")
    assert measure(scene, before, after, shift) > 0.03  # read everywhere, the push counts
    assert measure(scene, before, after, shift, [push]) == pytest.approx(0.02)
    wrong = SimpleNamespace(trajectory=Trajectory(p0 + np.where(near, 0.05, 0.0)[:, None] * back))
    assert measure(scene, before, wrong, shift, [push]) == pytest.approx(0.0)



_VOCABULARY = ["half", "a", "an", "quarter", "of", "couple", "few", "2", "2,5", "1,000", "1/2", "0", "0/0", "twenty",
               "five", "-", "and", "to", "or", "between", "cm", "mm", "inch", "m", "%", "percent", "times", "x",
               "faster", "slower", "speed", "by", "factor", "at", "least", "within", "from", "the", "cup", "more",
               "less", "about", "or so", "per", "second", "/s", "third", "again", "another", "keep", "away"]


def test_no_line_of_amount_words_makes_the_parser_raise():
    """Any mix of the words the amount patterns look for parses (a crash here would be a
    traceback in the chat)."""
    from hypothesis import given, settings
    from hypothesis import strategies as st

    @settings(max_examples=400, deadline=None, derandomize=True)
    @given(st.lists(st.sampled_from(_VOCABULARY), min_size=1, max_size=7))
    def check(words):
        text = " ".join(words)
        m = parse_modifiers(text, ["cup"])
        strip_modifiers(text, ["cup"])
        assert m.count >= 0

    check()


# --- amounts the robot stage cannot do whole; shared amounts; where vs which way ----------

def test_a_length_the_robot_can_mostly_do_is_capped_at_what_it_can_and_says_why(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    x = s.current.trajectory.positions[10:, 0].copy()
    r = s.handle("go 20 cm forward")  # the end of the path would leave the arm's reach
    rec = r.turn["amounts"][0]
    reached = float(np.median(s.current.trajectory.positions[10:, 0] - x))
    assert r.kind == "applied" and s.current.plan is not None  # planned: no limit violated
    assert 0.16 < reached < 0.2 and rec["capped"] and rec["status"] == "capped"
    assert rec["asked"] == pytest.approx(0.2) and rec["reached"] == pytest.approx(reached, abs=1e-3)
    assert rec["why"] in r.text and "move forward by 20.0 cm" in r.text and f"Forward {100 * reached:.1f} cm" in r.text


def test_a_length_the_robot_can_do_only_part_of_is_offered_then_applied_on_yes(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    before = s.current
    z = _z(s).copy()
    q = s.handle("go 12 cm lower")  # into the cup's clearance: about half of it can be done
    assert q.kind == "question" and s.current is before and "It can do" in q.text
    assert q.turn["amounts"][0]["status"] == "asked" and q.turn["amounts"][0]["asked"] == pytest.approx(0.12)
    a = s.handle("yes")
    reached = float(np.median(z - _z(s)))
    rec = a.turn["amounts"][0]
    assert a.kind == "applied" and 0.03 < reached < 0.096 and s.current.plan is not None
    assert rec["capped"] and rec["asked"] == pytest.approx(0.12) and rec["reached"] == pytest.approx(reached, abs=1e-3)
    assert rec["why"] in a.text


def test_an_offer_of_part_of_an_amount_declined_moves_nothing(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    before = s.current
    s.handle("go 12 cm lower")
    assert s.handle("no").kind == "info" and s.current is before


def test_a_length_the_robot_can_barely_start_is_still_refused(templates, real_encoder):
    s = _session(templates, real_encoder, robot="xarm6")
    before = s.current
    r = s.handle("go 50 cm lower")  # into the table: less than a fifth of it can be done
    assert r.kind == "refused" and s.current is before and r.turn["amounts"][0]["status"] == "refused"


@pytest.mark.parametrize("scene, line", [(ROOT / "scenes" / "demo.json", "go up 3 metres"), (LATTE_TUB, "go up two")])
def test_a_length_beyond_the_whole_scene_is_asked_about(templates, real_encoder, scene, line):
    s = _session(templates, real_encoder, scene)
    before = s.current
    r = s.handle(line)
    assert r.kind == "question" and s.current is before and "more than the whole scene" in r.text


@pytest.mark.parametrize("text, number", [("go up two tenths", 0.2), ("go up zero point one", 0.1),
                                          ("move left zero point zero five", 0.05), ("up one tenth", 0.1),
                                          ("go up a quarter", 0.25)])
def test_decimals_and_fractions_in_words(text, number):
    assert parse_modifiers(text).number == pytest.approx(number)


def test_an_amount_said_once_after_bare_directions_is_each_ones(matcher, kitchen):
    r = matcher.match("up and left by 2 cm", kitchen)
    assert _acts(r) == [("z_cart_increase", pytest.approx(0.02), None, None),
                        ("y_cart_decrease", pytest.approx(0.02), None, None)]
    assert any("said once" in n for n in r.notes)
    plain = _acts(matcher.match("go up and 3 cm to the right", kitchen))  # the amount leads its own part
    assert plain == [("z_cart_increase", None, None, None), ("y_cart_increase", pytest.approx(0.03), None, None)]


def test_by_a_third_is_a_factor_in_a_compound_part(matcher, kitchen):
    got = _acts(matcher.match("raise it 2 cm, move it 1 cm right, then slow down by a third", kitchen))
    assert got[-1] == ("speed_decrease", None, pytest.approx(2 / 3), None)


def test_higher_near_an_object_is_never_closer_to_it(matcher, kitchen):
    """"near the cup" says where; with a direction word it is not "get closer" (which
    would move the arm towards the cup: the wrong way)."""
    for line in ("go 5 cm higher near the cup", "go higher near the cup", "move left near the apple"):
        r = matcher.match(line, kitchen)
        assert all(f.feature.template.deformation != "object_distance" for f in r.features), line


@pytest.mark.parametrize("line", ["no, 4 cm", "make it 4 cm instead", "I meant 4 cm", "actually, 4 cm"])
def test_a_new_amount_for_the_change_in_effect_replaces_it(templates, real_encoder, line):
    s = _session(templates, real_encoder)
    z0 = _z(s).copy()
    s.handle("go up 2 cm")
    n = len(s.history)
    r = s.handle(line)
    assert r.kind == "applied" and r.turn["kind"] == "followup" and len(s.history) == n
    assert np.median(_z(s) - z0) == pytest.approx(0.04, abs=1e-4)
    assert r.turn["amounts"][0]["words"] == "4 cm"


def test_an_amount_alone_after_a_change_asks_more_or_instead(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("go up 2 cm")
    before = s.current
    r = s.handle("4 cm")
    assert r.kind == "question" and s.current is before and "4 cm more" in r.text and "no, 4 cm" in r.text
    assert r.turn["amounts"][0]["status"] == "asked"


@pytest.mark.parametrize("text, value, kind", [
    ("raise it by an inch and a half", 0.0381, "amount_m"), ("a centimetre and a half lower", 0.015, "amount_m"),
    ("speed it up by 10 percent", 1.1, "factor"),
])
def test_and_a_half_after_the_unit_and_speed_it_up(text, value, kind):
    assert getattr(parse_modifiers(text), kind) == pytest.approx(value)


def test_recorded_amount_records_fit_the_turn_schema(tmp_path, real_encoder):
    """Applied, approximate, asked and refused amounts, through a real MCAP recording."""
    import jsonschema

    from extract_chat.recording import schemas
    from extract_chat.recording.reader import read_session
    from tests.conftest import record_demo_session

    _, path, _ = record_demo_session(tmp_path, real_encoder, [
        "go about 3 cm higher", "2 more", "cm", "a few cm lower", "rotate the gripper by 90 degrees", "no, 1 cm"])
    turns = read_session(path).turns
    statuses = [a["status"] for t in turns for a in t["amounts"]]
    assert {"applied", "asked", "refused"} <= set(statuses)
    for turn in turns:
        jsonschema.validate(turn, schemas.load_schema("turn.json"))


def test_a_bare_number_in_a_compound_part_asks_the_unit_for_the_whole_line(templates, real_encoder):
    s = _session(templates, real_encoder)
    p0 = s.current.trajectory.positions.copy()
    q = s.handle("go up 2 and left 3")
    assert q.kind == "question" and q.turn["reason"] == "amount_unit" and "every number" in q.text
    a = s.handle("cm")
    assert [f["id"] for f in a.turn["features"]] == ["z_cart_increase", "y_cart_decrease"]
    np.testing.assert_allclose(np.median((s.current.trajectory.positions - p0)[10:], axis=0), [0, 0.03, 0.02],
                               atol=1e-4)


@pytest.mark.parametrize("line", ["another 20%", "20% more", "a further 20 percent"])
def test_a_per_cent_follow_up_repeats_a_speed_change(templates, real_encoder, line):
    s = _session(templates, real_encoder)
    s.handle("go 20% slower")
    scale = s.current.trajectory.speed.copy()
    r = s.handle(line)
    assert r.kind == "applied" and r.turn["kind"] == "followup"
    np.testing.assert_allclose(s.current.trajectory.speed, scale * 0.8)


def _closest(s, name):
    centre = s.scene.find_object(name).position
    return float(np.min(np.linalg.norm(s.current.trajectory.positions - centre, axis=1)))


@pytest.mark.parametrize("line", ["no, the other way, 3 cm", "wrong direction, by 3 cm", "oops, 3 cm the other way"])
def test_the_other_way_with_an_amount_replaces_by_that_amount(templates, real_encoder, line):
    """Never read as a fresh line ('opposite direction by 1 cm' once moved the path back).
    Said as a mistake; without one ("the other way, 3 cm") it is asked (test_amounts5)."""
    s = _session(templates, real_encoder)
    d0 = _closest(s, "cup")
    s.handle("stay 2 cm further from the cup")
    r = s.handle(line)
    assert r.kind == "applied" and [f["id"] for f in r.turn["features"]] == ["obj_distance_decrease:cup"]
    assert _closest(s, "cup") - d0 == pytest.approx(-0.03, abs=2e-3)  # instead of the 2 cm further


def test_the_same_for_another_object_with_an_amount_uses_it(templates, real_encoder):
    s = _session(templates, real_encoder)
    s.handle("stay 2 cm further from the cup")
    d0 = _closest(s, "bowl")
    r = s.handle("same for the bowl, 3 cm")
    assert [f["id"] for f in r.turn["features"]] == ["obj_distance_increase:bowl"]
    assert _closest(s, "bowl") - d0 == pytest.approx(0.03, abs=2e-3)


def _surface(s, name):
    from extract_chat.deformation.distance import path_distance

    obj = s.scene.find_object(name)
    return path_distance(s.current.trajectory.positions, obj.position) - obj.size_radius_m


@pytest.mark.parametrize("line, target", [("no, 18 cm", 0.18), ("make it 20 cm", 0.20), ("5 cm more", 0.20)])
def test_a_follow_up_length_after_a_minimum_distance_is_about_the_target(templates, real_encoder, line, target):
    """'no, 18 cm' after 'at least 15 cm' is at least 18 cm, not a push of 18 cm further."""
    s = _session(templates, real_encoder)
    s.handle("keep at least 15 cm from the bowl")
    r = s.handle(line)
    assert r.kind == "applied" and r.turn["features"][0]["min_distance"] == pytest.approx(target)
    assert _surface(s, "bowl") == pytest.approx(target, abs=3e-3)


def test_a_distance_change_that_falls_short_says_so(manipulation_pack):
    """"15 cm further from the bowl" on the demo path: pushed that far, a part of the path
    the push does not reach becomes the closest, so the approach grows by less; the
    report says capped and why (it said applied)."""
    from extract_chat.deformation.registry import DeformRequest, apply
    from extract_chat.features.generate import generate_features
    from extract_chat.formats.scene_files import load_scene

    scene = load_scene(ROOT / "scenes" / "demo.json")
    feature = next(f for f in generate_features(scene, manipulation_pack) if f.id == "obj_distance_increase:bowl")
    report = apply(DeformRequest(feature, scene, scene.trajectory, amount=0.15)).amount
    assert report.reached < 0.14 and report.capped and "another part of the path" in report.why
