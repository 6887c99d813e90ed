"""Issue 15, third round: decimal and bare speed factors ("speed it up 1.5x"), minimum
distances said the other way round ("between it and the jug", "give the jug 15 cm of
room", "15 cm away from the jug at least"), "3 cm less" after a minimum distance, "20%"
alone, and "5 cm more" after a two-part compound. The session tests use the real model
and the xArm6 robot stage on the demo scene; the amounts are read off the trajectories."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.deformation.distance import path_distance
from extract_chat.language.intensity import parse_modifiers, reword_clearance

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("text, factor", [
    ("speed it up 1.5x", 1.5), ("speed up x1.5", 1.5), ("slow down 2x", 0.5), ("slow down 0.5x", 0.5),
    ("speed it up 3 times", 3.0), ("make it a factor of 1.5 faster", 1.5), ("2.5x slower", 0.4),
    ("1.5 times faster", 1.5), ("50% faster", 1.5),
])
def test_decimal_and_bare_speed_factors(text, factor):
    m = parse_modifiers(text)
    assert m.factor == pytest.approx(factor) and m.count == 1


def test_a_bare_factor_takes_its_way_from_its_own_part_of_a_compound():
    # "lower" is a slower word, but it belongs to the other part
    assert parse_modifiers("go lower and speed it up 1.5x").factor == pytest.approx(1.5)
    assert parse_modifiers("go up 2 cm, then slow down 2x").factor == pytest.approx(0.5)


@pytest.mark.parametrize("text", ["make it 2x", "cup x2", "move 2x higher"])
def test_a_bare_factor_without_a_speed_word_is_not_a_speed(text):
    assert parse_modifiers(text).factor is None


@pytest.mark.parametrize("text, said", [
    ("keep a minimum of 15 cm between it and the jug", "keep a minimum of 15 cm from the jug"),
    ("keep 15 cm between the jug and the gripper", "keep 15 cm from the jug"),
    ("give the water jug 15 cm of room", "keep at least 15 cm from the water jug"),
    ("15 cm away from the jug at least", "at least 15 cm away from the jug"),
    ("stay between the cup and the bowl", "stay between the cup and the bowl"),
    ("move 10 cm away from the jug", "move 10 cm away from the jug"),
])
def test_minimum_distances_said_the_other_way_round(text, said):
    assert reword_clearance(text) == said


@pytest.fixture
def xarm(tmp_path, monkeypatch, real_encoder):
    from extract_chat.dialogue.factory import build_session

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return build_session(ROOT / "scenes" / "demo.json", templates_dir=tmp_path / "templates", robot="xarm6",
                         encoder=real_encoder)


def _clearance(session, name):
    obj = next(o for o in session.scene.objects if o.name == name)
    return path_distance(session.current.trajectory.positions, obj.position) - obj.radius_m  # from its surface


@pytest.mark.parametrize("line, ratio", [("slow down 2.5x", 2.5), ("go up 2 cm and slow it down x2", 2.0)])
def test_a_decimal_or_bare_factor_sets_the_planned_duration(xarm, line, ratio):
    d0 = xarm.current.plan.duration_s
    reply = xarm.handle(line)
    assert reply.kind == "applied", reply.text
    assert xarm.current.plan.duration_s / d0 == pytest.approx(ratio, rel=0.05)
    [rec] = [a for a in reply.turn["amounts"] if a["kind"] == "speed_factor"]
    assert rec["asked"] == pytest.approx(1 / ratio) and rec["status"] == "applied"


def test_speed_it_up_one_and_a_half_times_is_applied_or_capped_with_the_value_reached(xarm):
    d0 = xarm.current.plan.duration_s
    reply = xarm.handle("speed it up 1.5x")
    assert reply.kind == "applied", reply.text
    reached = d0 / xarm.current.plan.duration_s
    [rec] = reply.turn["amounts"]
    assert rec["asked"] == pytest.approx(1.5) and reached > 1.0
    assert rec["capped"] == (reached < 1.5 * 0.999) and rec["reached"] == pytest.approx(reached, rel=1e-3)


def test_a_factor_in_a_follow_up(xarm):
    xarm.handle("go 20% slower")
    d0 = xarm.current.plan.duration_s
    reply = xarm.handle("1.5x faster")
    assert reply.kind == "applied", reply.text
    assert d0 / xarm.current.plan.duration_s == pytest.approx(1.5, rel=0.05)


@pytest.mark.parametrize("line", ["keep a minimum of 15 cm between it and the jug",
                                  "keep 15 cm between the gripper and the water jug",
                                  "give the jug 15 cm of room", "15 cm away from the jug at least",
                                  "keep 15 cm of clearance from the jug", "no closer than 15 cm to the jug"])
def test_minimum_distance_phrasings_reach_the_target(xarm, line):
    assert _clearance(xarm, "water jug") < 0.15
    reply = xarm.handle(line)
    assert reply.kind == "applied", reply.text
    assert _clearance(xarm, "water jug") == pytest.approx(0.15, abs=0.005)
    [rec] = reply.turn["amounts"]
    assert rec["kind"] == "min_distance" and rec["asked"] == pytest.approx(0.15)


def test_less_after_a_minimum_distance_lowers_the_target(xarm):
    start = _clearance(xarm, "bowl")
    xarm.handle("keep at least 15 cm from the bowl")
    assert _clearance(xarm, "bowl") == pytest.approx(0.15, abs=0.005)
    reply = xarm.handle("3 cm less")
    assert reply.kind == "applied", reply.text
    assert start < 0.12 and _clearance(xarm, "bowl") == pytest.approx(0.12, abs=0.005)
    assert "at least 12.0 cm" in reply.text and len(xarm.history) == 2  # replaced, one history entry
    too_much = xarm.handle("15 cm less")
    assert too_much.kind == "question" and "undo" in too_much.text


@pytest.mark.parametrize("line", ["20%", "by 20%"])
def test_a_per_cent_alone_asks_of_what(xarm, line):
    before = xarm.current
    reply = xarm.handle(line)
    assert reply.kind == "question" and "faster" in reply.text and "slower" in reply.text
    assert xarm.current is before
    assert reply.turn["amounts"][0]["status"] == "asked"


def test_another_per_cent_after_a_move_asks_and_after_a_speed_change_repeats(xarm):
    xarm.handle("go up 2 cm")
    before = xarm.current
    assert xarm.handle("another 20%").kind == "question" and xarm.current is before
    xarm.handle("go 20% slower")
    d0 = xarm.current.plan.duration_s
    assert xarm.handle("another 20%").kind == "applied"
    assert xarm.current.plan.duration_s / d0 == pytest.approx(1.25, rel=0.05)


def test_more_after_a_two_part_compound_applies_to_both_and_says_so(xarm):
    p0 = xarm.current.trajectory.positions[-1].copy()
    xarm.handle("go up 2 cm and 3 cm to the left")
    first = xarm.current.trajectory.positions[-1] - p0
    assert abs(first[1]) == pytest.approx(0.03, abs=1e-3)
    reply = xarm.handle("2 cm more")
    assert reply.kind == "applied", reply.text
    assert "move up by 2 cm then move left by 2 cm" in reply.text
    shift = xarm.current.trajectory.positions[-1] - p0
    assert shift[2] == pytest.approx(0.04, abs=1e-3) and shift[1] == pytest.approx(first[1] * 5 / 3, abs=1e-3)
    assert [a["asked"] for a in reply.turn["amounts"]] == pytest.approx([0.02, 0.02])
    assert np.isfinite(shift).all()


def test_the_turn_record_gives_the_effect_as_done_like_the_reply(xarm):
    """A capped speed-up: the record's `effect` (shown in the TUI's explanation panel) is the
    value reached, as the reply says, not the deformation's asked-for figure."""
    d0 = xarm.current.plan.duration_s
    reply = xarm.handle("go twice as fast")
    assert reply.kind == "applied", reply.text
    reached = d0 / xarm.current.plan.duration_s
    assert reached < 1.9  # the xArm6's limits cap it (the case this test is about)
    effect = reply.turn["effect"]
    assert effect.lower() in reply.text.lower()
    assert f"x{reached:.2f}" in effect and "capped" in effect, effect


@pytest.mark.parametrize("text, said", [
    ("keep the bowl at least 15 cm away", "keep at least 15 cm from the bowl"),
    ("hold the water jug 12 cm clear", "hold at least 12 cm from the water jug"),
    ("15 cm clearance around the bowl", "keep at least 15 cm from the bowl"),
    ("a 14 cm margin from the jug please", "keep at least 14 cm from the jug please"),
    ("keep it 15 cm away from the bowl", "keep it 15 cm away from the bowl"),  # the arm, then the object: as it was
])
def test_minimum_distances_said_object_first_or_as_a_clearance(text, said):
    assert reword_clearance(text) == said
