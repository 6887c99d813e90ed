"""Curation on a session with known failures, recorded in-process with the real model."""

from __future__ import annotations

import io
import json
import shutil
from pathlib import Path

import pytest

from extract_chat import cli
from extract_chat.recording import read_session
from extract_chat.recording.curation import find_failures
from tests.conftest import record_demo_session

ROOT = Path(__file__).resolve().parents[2]
LINES = [
    "stay further away from the cup",  # success
    "mind the cup",
    "1",
    "no",  # opposites, answered by a number, learning declined
    "go lower",  # success
    "hover above it more",
    "no",
    "move up",
    "no",  # low confidence, "no", rephrased
]


@pytest.fixture(scope="module")
def recording(tmp_path_factory, real_encoder):
    _, path, templates = record_demo_session(tmp_path_factory.mktemp("curation"), real_encoder, LINES)
    log = read_session(path)
    assert log.turns[1]["decision"] == "clarified" and log.turns[5]["decision"] == "clarified", (
        "the recorded session no longer holds the clarifications these tests are about"
    )
    return path, templates


@pytest.fixture
def templates(recording, tmp_path, monkeypatch):
    """A fresh writable copy of the session's templates for each test."""
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    copy = tmp_path / "templates"
    shutil.copytree(recording[1], copy)
    return copy


def test_failures_carry_what_the_person_finally_chose(recording):
    failures = {f.utterance: f for f in find_failures(read_session(recording[0]))}
    mind = failures["mind the cup"]
    assert (mind.kind, mind.chosen, mind.said_no) == (
        "clarified",
        "obj_distance_increase:cup",
        False,
    )
    hover = failures["hover above it more"]
    assert (hover.chosen, hover.said_no) == ("z_cart_increase", True)
    assert "stay further away from the cup" not in failures


def test_json_proposes_the_number_answer_generalised_to_obj_and_writes_nothing(
    recording, templates, capsys
):
    before = (templates / "manipulation.toml").read_text()
    assert cli.main(["curate", str(recording[0]), "--json", "--templates", str(templates)]) == 0
    plan = json.loads(capsys.readouterr().out)
    proposals = {(p["template"], p["phrase"]) for p in plan["proposals"]}
    assert ("obj_distance_increase", "mind the {obj}") in proposals
    assert ("z_cart_increase", "hover above it more") in proposals
    assert plan["effect"]["fixed"] == 2 and plan["effect"]["successes_changed"] == []
    assert (templates / "manipulation.toml").read_text() == before


def test_apply_writes_and_rematch_then_shows_those_turns_no_longer_asking(
    recording, templates, capsys
):
    folder = str(recording[0].parent)  # a folder works like its files
    assert cli.main(["curate", folder, "--apply", "--templates", str(templates)]) == 0
    assert "added 'mind the {obj}' to obj_distance_increase" in capsys.readouterr().out
    assert "mind the {obj}" in (templates / "manipulation.toml").read_text()
    assert (
        cli.main(
            ["replay", str(recording[0]), "--rematch", "--json", "--templates", str(templates)]
        )
        == 1
    )
    rows = {r["utterance"]: r for r in map(json.loads, capsys.readouterr().out.splitlines())}
    new = rows["mind the cup"]["new"]
    assert (new["decision"], new["features"]) == ("applied", ["obj_distance_increase:cup"])
    assert rows["hover above it more"]["new"]["decision"] == "applied"
    assert not rows["go lower"]["changed"] and not rows["stay further away from the cup"]["changed"]
    # curated once, nothing is left to propose
    assert cli.main(["curate", str(recording[0]), "--json", "--templates", str(templates)]) == 0
    assert json.loads(capsys.readouterr().out)["proposals"] == []


def test_without_a_terminal_and_without_apply_nothing_is_written(
    recording, templates, capsys, monkeypatch
):
    monkeypatch.setattr("sys.stdin", io.StringIO("a\na\ny\n"))
    before = (templates / "manipulation.toml").read_text()
    assert cli.main(["curate", str(recording[0]), "--templates", str(templates)]) == 0
    assert "Nothing written" in capsys.readouterr().out
    assert (templates / "manipulation.toml").read_text() == before


def _plan(recording, templates):
    import argparse

    from extract_chat.commands.curate import collect_logs, curate

    args = argparse.Namespace(task=None, templates=templates, threshold=0.6)
    matchers: dict = {}
    return curate(
        collect_logs([recording[0]], lambda _: None), args, matchers, lambda _: None
    ), matchers


def _answers(*lines):
    it = iter(lines)

    def input_fn(_prompt: str) -> str:
        try:
            return next(it)
        except StopIteration:
            raise EOFError from None

    return input_fn


def test_review_that_ends_early_accepts_nothing(recording, templates):
    from extract_chat.commands.curate import review

    plan, matchers = _plan(recording, templates)
    assert review(plan, matchers, input_fn=_answers("a"), out=io.StringIO()) == []


def test_review_edit_keeps_the_persons_wording_and_rejects_a_phrase_without_obj(
    recording, templates
):
    from extract_chat.commands.curate import review

    plan, matchers = _plan(recording, templates)
    order = [p.phrase for p in plan.proposals]
    first = order.index("mind the {obj}")
    answers = ["s"] * len(order)
    answers[first : first + 1] = ["e", "mind the cup", "e", "please mind the {obj}"]
    out = io.StringIO()
    chosen = review(plan, matchers, input_fn=_answers(*answers, "y"), out=out)
    assert [(p.template, p.phrase) for p in chosen] == [
        ("obj_distance_increase", "please mind the {obj}")
    ]
    assert "needs {obj}" in out.getvalue()


def test_an_explicit_foreign_file_is_exit_2(tmp_path, capsys):
    bogus = tmp_path / "x.mcap"
    bogus.write_bytes(b"\x89PNG not a recording")
    assert cli.main(["curate", str(bogus), "--json"]) == 2
    assert "not an extract-chat session" in capsys.readouterr().err


def test_with_no_recorded_success_it_does_not_claim_none_would_change(tmp_path, real_encoder, capsys, monkeypatch):
    """A session of failures only used to say 'none of 0 recorded successes would change',
    a reassurance with nothing behind it; now it says nothing was there to check."""
    _, path, templates = record_demo_session(tmp_path, real_encoder, ["mind the cup", "1", "no"])
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    assert cli.main(["curate", str(path), "--plain", "--templates", str(templates)]) == 0
    out = capsys.readouterr().out
    assert "1 proposal(s)" in out, out
    assert "none of 0" not in out
    assert "no recorded success to check them against" in out


def test_an_answer_undone_right_after_is_described_as_undone(tmp_path, real_encoder, capsys, monkeypatch):
    """'move closer', '1' (applied), 'undo' was described 'answered '1'; -> never resolved'."""
    _, path, templates = record_demo_session(tmp_path, real_encoder, ["move closer", "1", "undo"])
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    assert cli.main(["curate", str(path), "--json", "--templates", str(templates)]) == 0
    doc = json.loads(capsys.readouterr().out)
    [failure] = [f for f in doc["failures"] if f["utterance"] == "move closer"]
    assert failure["how"] == "asked (which_object); answered '1'; -> obj_distance_decrease:cup, undone right after"
