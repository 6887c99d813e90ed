"""Explicit amounts (issue 15): parsing, each deformation's magnitude, the matcher and
the dialogue with the real model, and the amounts judge reading the trajectories."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.deformation.distance import path_distance
from extract_chat.deformation.registry import DeformRequest, apply
from extract_chat.features.model import Feature
from extract_chat.language.intensity import parse_modifiers, strip_modifiers, with_unit
from extract_chat.scene import SceneObject
from tests.conftest import line_scene

ROOT = Path(__file__).resolve().parents[2]
LATTE = ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"


# --- parsing -------------------------------------------------------------------------

@pytest.mark.parametrize("text, metres", [
    ("go 5 cm lower", 0.05), ("lower it by half an inch", 0.0127), ("two inches back", 0.0508),
    ("pull it back 3cm", 0.03), ("raise the path by 0.03 m", 0.03), ("30 mm to the left", 0.03),
])
def test_lengths_with_units_are_metres(text, metres):
    m = parse_modifiers(text)
    assert m.amount_m == pytest.approx(metres) and m.count == 1 and m.number is None


@pytest.mark.parametrize("text, number", [("up 0.2", 0.2), ("go down by 0.1", 0.1), ("0.05 to the right", 0.05),
                                          ("go 10 to the right", 10.0), ("forward 4", 4.0)])
def test_a_number_without_a_unit_is_a_bare_number(text, number):
    m = parse_modifiers(text)
    assert m.number == pytest.approx(number) and m.amount_m is None and m.count == 1


@pytest.mark.parametrize("text, factor", [
    ("half the speed", 0.5), ("go at half speed", 0.5), ("twice as fast", 2.0), ("twice as slow", 0.5),
    ("three times slower", 1 / 3), ("make it 4 times slower", 0.25), ("1.2 times faster", 1.2),
    ("go five times as fast", 5.0), ("5x faster", 5.0), ("slow down by half", 0.5), ("cut the speed by half", 0.5),
    ("speed up by half", 1.5), ("20% slower", 0.8), ("go 30 percent slower", 0.7),
    ("increase the speed by 20%", 1.2), ("half as fast near the cup", 0.5),
])
def test_speed_factors(text, factor):
    m = parse_modifiers(text)
    assert m.factor == pytest.approx(factor) and m.count == 1
    assert m.implied == (("speed", 1 if factor > 1 else -1),)


@pytest.mark.parametrize("text, metres, number", [
    ("stay at least 15 cm from the bowl", 0.15, None), ("keep 20 cm away from the cup", 0.2, None),
    ("never get closer than 14 cm to the bowl", 0.14, None), ("stay no less than 10 cm from the apple", 0.1, None),
    ("keep a minimum of 25 cm from the apple", 0.25, None), ("keep at least 0.1 away from the tub", None, 0.1),
])
def test_minimum_distances(text, metres, number):
    m = parse_modifiers(text)
    assert m.at_least and m.amount_m == (None if metres is None else pytest.approx(metres)) and m.number == number
    assert ("distance", 1) in m.implied


@pytest.mark.parametrize("text", ["stay 4 cm further from the cup", "keep 3 cm more distance from the jug",
                                  "come 2 cm closer to the bowl", "move 30 mm to the left"])
def test_a_change_is_not_a_minimum(text):
    assert not parse_modifiers(text).at_least


@pytest.mark.parametrize("text, words", [("rotate the gripper by 90 degrees", "90 degrees"), ("go 2 kg lower", "2 kg"),
                                         ("go 3 seconds faster", "3 seconds"), ("move 20% closer to the cup", "20%"),
                                         ("go up by half", "by half")])
def test_units_no_feature_uses_are_flagged_not_dropped(text, words):
    m = parse_modifiers(text)
    assert m.unknown == words and m.count == 1


def test_every_amount_in_a_line_is_counted():
    assert parse_modifiers("left by 0.2 and up by 0.1").count == 2
    assert parse_modifiers("go up 2 cm and half the speed").count == 2
    assert parse_modifiers("go up").count == 0
    assert parse_modifiers("stay away from cup 2", ["cup 2"]).count == 0  # a number in a name is no amount


def test_a_follow_up_amount_is_marked_as_a_repeat():
    assert parse_modifiers("5 cm more").repeat and parse_modifiers("5 cm more").amount_m == pytest.approx(0.05)
    assert parse_modifiers("another 2 cm").repeat
    assert parse_modifiers("0.05 more").repeat
    assert not parse_modifiers("keep 3 cm more distance from the jug").repeat
    assert not parse_modifiers("go 5 cm lower").repeat


def test_stripped_text_keeps_the_direction_of_factors_and_minimums():
    assert strip_modifiers("go down by 0.1") == "go down"
    assert strip_modifiers("three times slower") == "slower"
    assert strip_modifiers("stay at least 15 cm from the bowl") == "stay away from the bowl"


def test_a_unit_answer_completes_a_bare_number():
    assert with_unit("go up 2", "cm") == "go up 2 cm"
    assert with_unit("move left by 3", "Centimetres.") == "move left by 3 centimetres"
    assert with_unit("go up 2", "kg") is None
    assert with_unit("go up", "cm") is None


# --- each deformation's magnitude ------------------------------------------------------

def _request(pack, scene, template_id, obj=None, **kw):
    t = pack.get(template_id)
    return DeformRequest(Feature(t, scene.find_object(obj) if obj else None), scene, scene.trajectory, **kw)


def test_a_cartesian_amount_is_the_shift_of_the_full_weight_waypoints(manipulation_pack):
    scene = line_scene()
    out = apply(_request(manipulation_pack, scene, "z_cart_decrease", amount=0.05))
    shift = out.trajectory.positions - scene.trajectory.positions
    np.testing.assert_allclose(shift[4:, 2], -0.05, atol=1e-12)
    assert out.amount.kind == "shift" and out.amount.reached == pytest.approx(0.05) and not out.amount.capped


def test_a_distance_amount_changes_the_closest_approach_by_it(manipulation_pack):
    scene = line_scene((("cup", (0.0, 0.1, 0.05)),))
    out = apply(_request(manipulation_pack, scene, "obj_distance_increase", "cup", amount=0.04))
    assert out.measures["closest_after"] - out.measures["closest_before"] == pytest.approx(0.04, abs=1e-6)
    assert out.amount.reached == pytest.approx(0.04, abs=1e-6) and not out.amount.capped


def test_closer_than_the_clearance_allows_is_capped_and_says_why(manipulation_pack):
    scene = line_scene((("cup", (0.0, 0.1, 0.05)),))
    out = apply(_request(manipulation_pack, scene, "obj_distance_decrease", "cup", amount=0.15))
    assert out.amount.capped and "clearance" in out.amount.why and out.amount.why in out.notes
    assert -out.amount.reached < 0.15


def test_at_least_reaches_the_target_from_the_surface_on_the_whole_path(manipulation_pack):
    scene = line_scene((("cup", (0.0, 0.1, 0.05)),))
    cup = scene.find_object("cup")
    before = path_distance(scene.trajectory.positions, cup.position) - cup.size_radius_m
    out = apply(_request(manipulation_pack, scene, "obj_distance_increase", "cup", min_distance=0.2))
    after = path_distance(out.trajectory.positions, cup.position) - cup.size_radius_m
    assert before < 0.2 <= after + 1e-3 and after < 0.2 * 1.05
    assert out.amount.kind == "min_distance" and not out.amount.capped
    np.testing.assert_allclose(out.trajectory.positions[0], scene.trajectory.positions[0])


def test_at_least_with_the_start_too_near_is_capped_and_says_so(manipulation_pack):
    scene = line_scene((("cup", (-0.3, 0.1, 0.2)),))  # 10 cm from the first waypoint
    out = apply(_request(manipulation_pack, scene, "obj_distance_increase", "cup", min_distance=0.2))
    assert out.amount.capped and "start of the path" in out.amount.why and out.amount.reached < 0.2


def test_at_least_already_met_changes_nothing(manipulation_pack):
    scene = line_scene((("cup", (0.0, 0.5, 0.05)),))
    out = apply(_request(manipulation_pack, scene, "obj_distance_increase", "cup", min_distance=0.1))
    np.testing.assert_array_equal(out.trajectory.positions, scene.trajectory.positions)
    assert "already" in out.notes[0] and not out.amount.capped


@pytest.mark.parametrize("factor", [0.5, 1 / 3, 2.0])
def test_a_native_speed_factor_multiplies_the_timing_scale(manipulation_pack, factor):
    scene = line_scene()
    out = apply(_request(manipulation_pack, scene, "speed_increase" if factor > 1 else "speed_decrease", factor=factor))
    np.testing.assert_allclose(out.trajectory.speed, factor)
    assert out.amount.reached == pytest.approx(factor) and not out.amount.capped


def test_a_native_speed_factor_beyond_the_scale_bounds_is_capped(manipulation_pack):
    scene = line_scene()
    out = apply(_request(manipulation_pack, scene, "speed_increase", factor=10.0))
    assert out.amount.capped and out.amount.reached == pytest.approx(4.0) and "fastest" in out.amount.why


def test_a_latte_speed_factor_scales_the_non_negative_speed(manipulation_pack):
    from extract_chat.formats.scene_files import load_scene

    scene = load_scene(LATTE)
    out = apply(_request(manipulation_pack, scene, "speed_decrease", factor=0.5))
    np.testing.assert_allclose(out.trajectory.speed + 0.3, 0.5 * (scene.trajectory.speed + 0.3))
    add = apply(_request(manipulation_pack, scene, "speed_increase", amount=0.2))
    np.testing.assert_allclose(add.trajectory.speed - scene.trajectory.speed, 0.2)
    assert add.amount.kind == "speed_change" and add.amount.reached == pytest.approx(0.2)


# --- the matcher with the real model ----------------------------------------------------

@pytest.fixture(scope="module")
def kitchen():
    return line_scene((("cup", (0.0, 0.1, 0.05)), ("bowl", (0.1, -0.05, 0.04)), ("apple", (-0.1, 0.0, 0.04))))


@pytest.fixture(scope="module")
def latte():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(LATTE)


def _one(result):
    assert not result.needs_clarification, result.question
    return [(f.feature.id, f.amount, f.factor, f.min_distance) for f in result.features]


@pytest.mark.parametrize("utterance, expected", [
    ("half the speed", ("speed_decrease", None, 0.5, None)),
    ("twice as fast", ("speed_increase", None, 2.0, None)),
    ("half as fast near the cup", ("obj_speed_decrease:cup", None, 0.5, None)),
    ("stay at least 15 cm from the bowl", ("obj_distance_increase:bowl", None, None, 0.15)),
    ("at least 5 cm from the bowl", ("obj_distance_increase:bowl", None, None, 0.05)),
    ("go 5 cm lower", ("z_cart_decrease", 0.05, None, None)),
])
def test_amounts_go_with_the_feature_they_mean(matcher, kitchen, utterance, expected):
    got = _one(matcher.match(utterance, kitchen))
    assert len(got) == 1
    fid, amount, factor, minimum = got[0]
    assert fid == expected[0]
    for value, want in ((amount, expected[1]), (factor, expected[2]), (minimum, expected[3])):
        assert value == (None if want is None else pytest.approx(want))


def test_bare_numbers_are_scene_units_on_latte_files_and_asked_about_on_metric_scenes(matcher, kitchen, latte):
    assert _one(matcher.match("up 0.2", latte)) == [("z_cart_increase", pytest.approx(0.2), None, None)]
    r = matcher.match("go up 2", kitchen)
    assert r.needs_clarification and r.reason == "amount_unit" and "cm" in r.question and not r.features


def test_amounts_in_every_part_of_a_compound(matcher, kitchen, latte):
    assert _one(matcher.match("left by 0.2 and up by 0.1", latte)) == [
        ("y_cart_decrease", pytest.approx(0.2), None, None), ("z_cart_increase", pytest.approx(0.1), None, None)]
    assert _one(matcher.match("go up 2 cm and half the speed", kitchen)) == [
        ("z_cart_increase", pytest.approx(0.02), None, None), ("speed_decrease", None, pytest.approx(0.5), None)]


@pytest.mark.parametrize("utterance", ["slow down by 5 cm", "go 2 kg lower", "go 3 seconds faster",
                                       "move half the speed to the left"])
def test_an_amount_the_feature_cannot_use_is_asked_about(matcher, kitchen, utterance):
    r = matcher.match(utterance, kitchen)
    assert r.needs_clarification and not r.features


# --- the dialogue -------------------------------------------------------------------------

@pytest.fixture
def templates(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return tmp_path / "templates"


def test_the_unit_question_then_the_answer_applies_the_amount(templates, real_encoder):
    from extract_chat.dialogue.factory import build_session

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="none", encoder=real_encoder)
    z0 = s.current.trajectory.positions[-1, 2]
    q = s.handle("go up 2")
    assert q.kind == "question" and q.turn["reason"] == "amount_unit"
    a = s.handle("cm")
    assert a.kind == "applied"
    assert s.current.trajectory.positions[-1, 2] - z0 == pytest.approx(0.02)
    [rec] = a.turn["amounts"]
    assert rec["kind"] == "shift" and rec["asked"] == pytest.approx(0.02) and rec["words"] == "2 cm"


def test_a_speed_factor_the_robot_caps_says_so_with_the_value_reached(templates, real_encoder):
    from extract_chat.dialogue.factory import build_session

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    d0 = s.current.plan.duration_s
    slow = s.handle("half the speed")
    assert slow.kind == "applied" and s.current.plan.duration_s / d0 == pytest.approx(2.0, rel=1e-3)
    assert not slow.turn["amounts"][0]["capped"]
    fast = s.handle("ten times faster")
    rec = fast.turn["amounts"][0]
    reached = s.history[-2].plan.duration_s / s.current.plan.duration_s
    assert rec["capped"] and rec["reached"] == pytest.approx(reached) and reached < 10
    assert rec["why"] in fast.text and f"x{reached:.2f}" in fast.text


def test_a_capped_speed_factor_says_the_value_reached_before_the_value_asked(templates, real_encoder):
    from extract_chat.dialogue.factory import build_session

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    d0 = s.current.plan.duration_s
    fast = s.handle("twice as fast")
    reached = d0 / s.current.plan.duration_s
    assert fast.kind == "applied" and 1 < reached < 2
    assert f"Faster x{reached:.2f} (asked x2.00: capped by the robot's limits)." in fast.text
    assert "Faster x2.00" not in fast.text and fast.text.count("x2.00") == 1
    assert "speed scale capped" not in fast.text  # the robot stage's note would say it twice
    assert s.handle("/undo").text == f"Undone: faster x{reached:.2f} (asked x2.00: capped by the robot's limits)."


def test_a_plain_faster_the_robot_caps_says_the_value_reached_too(templates, real_encoder):
    from extract_chat.dialogue.factory import build_session

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    d0 = s.current.plan.duration_s
    fast = s.handle("go faster")
    reached = d0 / s.current.plan.duration_s
    assert fast.kind == "applied" and 1 < reached < 1.45
    assert f"Faster x{reached:.2f} (asked x1.50: capped by the robot's limits)." in fast.text
    again = s.handle("go faster")
    assert again.kind == "refused" and "fastest speed" in again.text
    assert s.current.plan.duration_s == pytest.approx(d0 / reached)


def _xarm_session(templates, real_encoder):
    from extract_chat.dialogue.factory import build_session

    return build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)


def test_the_stored_speed_scale_is_the_one_the_robot_ran(templates, real_encoder):
    from extract_chat.kinematics.plan import max_speed_scale

    s = _xarm_session(templates, real_encoder)
    s.handle("go a lot faster")
    assert s.current.plan.speed_capped
    assert float(s.current.trajectory.speed.max()) == pytest.approx(max_speed_scale(s.robot))


def test_slower_after_a_capped_faster_slows_down_what_ran(templates, real_encoder):
    s = _xarm_session(templates, real_encoder)
    fast = s.handle("go a lot faster")
    assert "capped by the robot's limits" in fast.text
    d_fast = s.current.plan.duration_s
    slow = s.handle("go slower")
    assert slow.kind == "applied" and "The same speed" not in slow.text
    assert d_fast / s.current.plan.duration_s == pytest.approx(1 / 1.5, rel=0.03)


def test_half_the_speed_after_a_capped_twice_as_fast_halves_what_ran(templates, real_encoder):
    s = _xarm_session(templates, real_encoder)
    s.handle("twice as fast")
    d_fast = s.current.plan.duration_s
    half = s.handle("half the speed")
    rec = half.turn["amounts"][0]
    assert s.current.plan.duration_s / d_fast == pytest.approx(2.0, rel=0.03)
    assert not rec["capped"] and rec["reached"] == pytest.approx(0.5, rel=0.03)


def test_correct_halves_the_speed_that_ran_after_a_capped_speed_up(capsys):
    from extract_chat.cli import main

    demo = str(ROOT / "scenes" / "demo.json")
    durations = []
    for lines in (["twice as fast"], ["twice as fast", "half the speed"]):
        assert main(["correct", demo, *lines, "--json"]) == 0
        durations.append(json.loads(capsys.readouterr().out)["duration_s"])
    assert durations[1] / durations[0] == pytest.approx(2.0, rel=0.03)


def test_local_faster_after_a_capped_faster_is_refused_as_no_change(templates, real_encoder):
    s = _xarm_session(templates, real_encoder)
    s.handle("go a lot faster")
    d_fast = s.current.plan.duration_s
    n = len(s.history)
    near = s.handle("go faster near the cup")
    assert near.kind == "refused" and "Faster x1.43" not in near.text and "fastest speed" in near.text
    assert len(s.history) == n and s.current.plan.duration_s == d_fast


def test_undo_after_the_clamp_restores_the_previous_scale_exactly(templates, real_encoder):
    from extract_chat.kinematics.plan import max_speed_scale

    s = _xarm_session(templates, real_encoder)
    s.handle("go slower")
    before = s.current
    s.handle("ten times faster")
    assert float(s.current.trajectory.speed.max()) == pytest.approx(max_speed_scale(s.robot))
    s.handle("/undo")
    assert s.current is before
    np.testing.assert_array_equal(s.current.trajectory.speed, before.trajectory.speed)
    assert dict(s.current.state) == dict(before.state)


# --- the judge --------------------------------------------------------------------------

def _devset(tmp_path, lines):
    path = tmp_path / "amounts.jsonl"
    path.write_text("".join(json.dumps(d) + "\n" for d in lines), encoding="utf-8")
    return path


def test_the_judge_reads_the_magnitude_off_the_trajectory_and_can_fail(tmp_path, real_encoder, manipulation_pack):
    from extract_chat.evaluation.amounts import evaluate_amounts, load_amounts_devset
    from extract_chat.language.matcher import Matcher

    shift = {"kind": "shift", "direction": "down"}
    path = _devset(tmp_path, [
        {"scene": "scenes/demo.json", "utterance": "go 5 cm lower", "expect": ["z_cart_decrease"],
         "amounts": [dict(shift, value=0.05)], "group": "unit", "split": "tune"},
        # the same words judged against a different stated amount: the 5 cm applied is not 10 cm
        {"scene": "scenes/demo.json", "utterance": "go 5 cm lower", "expect": ["z_cart_decrease"],
         "amounts": [dict(shift, value=0.10)], "group": "unit", "split": "tune"},
        {"scene": "scenes/demo.json", "utterance": "go up 2", "expect": "ask", "amounts": [], "group": "bare",
         "split": "tune"},
    ])
    report = evaluate_amounts(Matcher(real_encoder, manipulation_pack), load_amounts_devset(path))
    outcomes = [r["outcome"] for r in report["rows"]]
    assert outcomes == ["honoured", "silent", "asked"]
    assert report["rows"][0]["measured"] == [pytest.approx(0.05, abs=1e-4)]
    assert report["silently_dropped"] == 1


def test_a_bad_amounts_file_is_one_line_error(tmp_path):
    from extract_chat.errors import UserInputError
    from extract_chat.evaluation.amounts import load_amounts_devset

    path = _devset(tmp_path, [{"scene": "scenes/demo.json", "utterance": "up", "expect": ["z_cart_increase"],
                               "amounts": [{"kind": "shift", "value": 0.1}], "group": "g", "split": "tune"}])
    with pytest.raises(UserInputError, match="amounts.jsonl:1: a shift amount needs a 'direction'"):
        load_amounts_devset(path)


def test_min_distance_measure_uses_the_surface_and_the_segments():
    from extract_chat.evaluation.amounts import _segment_distance

    pts = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    assert _segment_distance(pts, np.array([0.0, 0.3, 0.0])) == pytest.approx(0.3)  # between the waypoints
    obj = SceneObject("cup", np.array([0.0, 0.3, 0.0]), radius_m=0.05)
    assert _segment_distance(pts, obj.position) - obj.size_radius_m == pytest.approx(0.25)


def test_number_words_inside_object_names_are_not_amounts():
    assert parse_modifiers("walk further away from the three-toed sloth", ["three-toed sloth"]).count == 0
