"""The dev set files: well formed, not made of template phrases, and their expected
features exist in their scenes. The old dev set (tuning data) has both halves populated;
the report set (issue 14) is all report lines, in every new category."""

from __future__ import annotations

import json

import pytest

from extract_chat.errors import UserInputError
from extract_chat.evaluation.devset import (
    DEFAULT_DEVSET,
    REPORT_SET,
    TUNING_GROUPS,
    judge,
    load_devset,
)
from extract_chat.features.generate import generate_features


@pytest.fixture(scope="module", params=["devset", "reportset"])
def cases(request):
    return load_devset(DEFAULT_DEVSET if request.param == "devset" else REPORT_SET)


def test_every_group_is_in_both_halves():
    cases = load_devset(DEFAULT_DEVSET)
    for group in TUNING_GROUPS:
        splits = {c.split for c in cases if c.group == group}
        assert splits == {"tune", "report"}, group


def test_no_line_is_a_template_phrase(cases, manipulation_pack):
    """A template phrase matches itself at 1.0 and would measure nothing (the paper's own
    examples are exempt: one of them became a template phrase after its study)."""
    for c in cases:
        if c.group == "paper":
            continue
        phrases = {p.lower() for f in generate_features(c.scene, manipulation_pack) for p in f.phrases}
        assert c.utterance.lower() not in phrases, c.utterance


def test_expected_features_exist_in_the_scene(cases, manipulation_pack):
    for c in cases:
        ids = {f.id for f in generate_features(c.scene, manipulation_pack)}
        assert c.expect is None or set(c.expect) <= ids, (c.line, c.expect)
        for alt in c.also:
            assert set(alt) <= ids, (c.line, alt)
        assert set(c.confusable) <= ids, (c.line, c.confusable)


def test_the_report_set_covers_the_issue_categories():
    cases = load_devset(REPORT_SET)
    assert len(cases) >= 300
    assert {c.split for c in cases} == {"report"}
    groups = {c.group for c in cases}
    assert {"everyday", "typo", "near_miss", "unsupported", "absent_object", "half_doable"} <= groups
    assert len({c.utterance.lower() for c in cases}) == len(cases), "duplicate lines"
    for c in cases:
        if c.group in ("unsupported", "absent_object", "half_doable"):
            assert c.expect is None and c.unsupported, c.line
        if c.group == "near_miss":
            assert c.confusable, c.line


def test_a_bad_line_names_its_line_number(tmp_path):
    good = json.loads(DEFAULT_DEVSET.read_text().splitlines()[0])
    path = tmp_path / "d.jsonl"
    path.write_text(json.dumps(good) + "\n" + json.dumps({**good, "split": "train"}) + "\n")
    with pytest.raises(UserInputError, match=r"d\.jsonl:2: split"):
        load_devset(path)


def test_wrong_direction_is_counted(cases):
    """judge() flags an applied opposite as wrong direction, not just wrong."""
    from types import SimpleNamespace as NS

    case = next(c for c in cases if c.expect == ("z_cart_decrease",))
    up = NS(id="z_cart_increase", opposite_id="z_cart_decrease")
    down = NS(id="z_cart_decrease", opposite_id="z_cart_increase")
    result = NS(features=(NS(feature=up, intensity=1.0, amount=None),), needs_clarification=False,
                reason=None, out_of_scope=False, candidates=(NS(feature=up), NS(feature=down)))
    row = judge(case, result)
    assert row["wrong_direction"] and not row["correct"]


def test_an_acceptable_alternative_counts_and_a_confusable_is_flagged():
    from types import SimpleNamespace as NS

    from extract_chat.evaluation.devset import DevCase

    fast = NS(id="speed_increase", opposite_id="speed_decrease")
    left = NS(id="y_cart_decrease", opposite_id="y_cart_increase")
    case = DevCase(scene=None, utterance="x", expect=("obj_speed_increase:cup",), group="everyday",
                   split="report", also=(("speed_increase",),), confusable=("y_cart_decrease",))

    def result(feature):
        return NS(features=(NS(feature=feature, intensity=1.0, amount=None),), needs_clarification=False,
                  reason=None, out_of_scope=False, candidates=(NS(feature=fast), NS(feature=left)))

    assert judge(case, result(fast))["correct"]
    row = judge(case, result(left))
    assert row["turned"] and not row["correct"]
