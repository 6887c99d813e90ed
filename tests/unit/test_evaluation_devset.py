"""The dev set file: well formed, not made of template phrases, both halves populated,
and its expected features exist in its scenes."""

from __future__ import annotations

import json

import pytest

from extract_chat.errors import UserInputError
from extract_chat.evaluation.devset import DEFAULT_DEVSET, GROUPS, judge, load_devset
from extract_chat.features.generate import generate_features


@pytest.fixture(scope="module")
def cases():
    return load_devset()


def test_every_group_is_in_both_halves(cases):
    for group in GROUPS:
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
