"""A speed tied to one place, in a pack that only changes the whole motion's speed
(feeding), is refused with the whole-motion change offered; it used to slow the whole
feeding motion and reply "OK: feed slower" (seen in a QA session)."""

from __future__ import annotations

import pytest

from extract_chat.formats.scene_files import load_scene
from extract_chat.language.local_speed import speed_place
from extract_chat.language.matcher import Matcher


@pytest.fixture(scope="module")
def feeding(real_encoder):
    from pathlib import Path

    from extract_chat.features.templates import load_pack

    root = Path(__file__).resolve().parents[2]
    return Matcher(real_encoder, load_pack("feeding", root / "templates")), load_scene(root / "scenes" / "feeding.json")


@pytest.mark.parametrize("line", ["slow down when you get close to my mouth", "slower near the mouth",
                                  "go faster past the bowl", "a bit slower as you approach my mouth"])
def test_a_speed_for_one_place_is_refused_and_the_whole_motion_offered(feeding, line):
    matcher, scene = feeding
    r = matcher.match(line, scene)
    assert r.needs_clarification and r.reason == "unsupported" and not r.features, r
    assert [f.feature.template.id for f in r.offer] in (["speed_decrease"], ["speed_increase"])
    assert "only near the" in r.question and r.unsupported[0].startswith("local speed")


@pytest.mark.parametrize("line", ["feed slower", "slow down a bit", "a bit faster please"])
def test_a_speed_for_the_whole_motion_still_acts(feeding, line):
    matcher, scene = feeding
    r = matcher.match(line, scene)
    assert not r.needs_clarification and r.features[0].feature.template.id.startswith("speed_"), r


def test_the_kitchen_pack_keeps_its_speed_near_an_object(matcher, kitchen):
    r = matcher.match("slow down when you get close to the bowl", kitchen)
    assert [f.feature.id for f in r.features] == ["obj_speed_decrease:bowl"]


@pytest.mark.parametrize(("line", "place"), [("slower near the mouth", "mouth"), ("slower by my mouth", "mouth"),
                                             ("slower", None), ("slow down, the mouth is fine", None)])
def test_the_place_is_found_only_after_a_place_word(line, place):
    assert speed_place(line, ["bowl", "mouth"]) == place


@pytest.mark.parametrize("line", ["slower near the table", "go slower close to the floor"])
def test_a_speed_near_the_table_is_refused_not_cut_into_a_move_down(matcher, kitchen, line):
    """"slower near the table" was cut into "slower" and "near the table" and moved DOWN."""
    r = matcher.match(line, kitchen)
    assert r.needs_clarification and not r.features and r.reason == "unsupported"
    assert [f.feature.id for f in r.offer] == ["speed_decrease"]


def test_a_table_in_a_clause_of_its_own_is_a_change_of_its_own(matcher, kitchen):
    r = matcher.match("slower, and closer to the table", kitchen)
    assert [f.feature.id for f in r.features] == ["speed_decrease", "z_cart_decrease"]


@pytest.mark.parametrize(("line", "offer"), [("bigger bites and higher", "bitesize_increase"),
                                             ("faster and closer to the mouth", "speed_increase"),
                                             ("bring it closer to my mouth and slower", "speed_decrease")])
def test_a_part_the_task_cannot_change_is_never_dropped(feeding, line, offer):
    """The feeding pack has no heights or distances: these applied their first half and
    dropped the rest without a word."""
    matcher, scene = feeding
    r = matcher.match(line, scene)
    assert r.needs_clarification and not r.features and r.reason == "unsupported", r
    assert [f.feature.id for f in r.offer] == [offer] and "can't change" in r.question


def test_a_tiny_bit_is_an_amount_not_a_bite(feeding):
    matcher, scene = feeding
    assert [f.feature.id for f in matcher.match("a tiny bit slower", scene).features] == ["speed_decrease"]
    assert [f.feature.id for f in matcher.match("tiny bites please", scene).features] == ["bitesize_decrease"]


@pytest.mark.parametrize(("line", "want"), [("too big", "bitesize_decrease"), ("that's too big", "bitesize_decrease"),
                                            ("the bites are too big", "bitesize_decrease"),
                                            ("too small", "bitesize_increase"),
                                            ("big bites please", "bitesize_increase"),
                                            ("small bites please", "bitesize_decrease")])
def test_a_carer_saying_too_big_means_a_smaller_bite(feeding, line, want):
    """"too big" was asked about with speed options (QA pass): it is the bite."""
    matcher, scene = feeding
    assert [f.feature.id for f in matcher.match(line, scene).features] == [want]
