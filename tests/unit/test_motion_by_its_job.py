"""The motion named by the job it does ("the whole cycle", "the routine", "everything") as the
subject of a complaint: read as the complaint, never as an order.

Found in review after scope9 and safety9 were merged (2026-12-17): "the whole cycle is a bit
slow" went SLOWER and "the whole cycle is a bit fast" FASTER (the adjective read as an order),
and "the cycle is too slow" was refused as "there is no cycle in this scene". Real model."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def demo_scene():
    from extract_chat.formats.scene_files import load_scene

    return load_scene(ROOT / "scenes" / "demo.json")


@pytest.mark.parametrize("line, expected", [
    ("the whole cycle is a bit slow", "speed_increase"),
    ("the whole cycle is a bit slow, pick it up a little", "speed_increase"),
    ("the cycle is too slow", "speed_increase"),
    ("everything is a bit slow", "speed_increase"),
    ("the whole cycle is a bit fast", "speed_decrease"),
    ("the process is way too fast", "speed_decrease"),
    ("the sequence seems a bit quick", "speed_decrease"),
    ("this operation is a touch sluggish", "speed_increase"),
])
def test_the_motion_named_by_its_job_is_the_subject_of_a_complaint(matcher, demo_scene, line, expected):
    result = matcher.match(line, demo_scene)
    assert not result.needs_clarification, result.notes
    assert [m.feature.id for m in result.features] == [expected], result.notes


@pytest.mark.parametrize("line", ["the cycle is too slow", "the routine is a bit too quick"])
def test_the_job_is_no_absent_object(matcher, demo_scene, line):
    result = matcher.match(line, demo_scene)
    assert result.reason != "absent_object" and "There is no" not in " ".join(result.notes), result.notes


# also found in review (pace9's report, wrong on main): a simile of slowness said as an ORDER is slower;
# said of the arm it stays the complaint (faster)
@pytest.mark.parametrize("line, expected", [
    ("go slow as a snail near the cup", "obj_speed_decrease:cup"),
    ("move slow as a snail", "speed_decrease"),
    ("please go slow as a tortoise past the bowl", "obj_speed_decrease:bowl"),
    ("can you go slow as a snail", "speed_decrease"),
    ("it's slow as a snail", "speed_increase"),
    ("it goes as slow as a snail", "speed_increase"),
])
def test_slow_as_a_snail_as_an_order_or_a_complaint(matcher, demo_scene, line, expected):
    result = matcher.match(line, demo_scene)
    assert [m.feature.id for m in result.features] == [expected], result.notes
