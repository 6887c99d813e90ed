"""Curation learns only what the person confirmed: a real recorded session (MCAP) holding
each case the curator must tell apart, with the real model."""

from __future__ import annotations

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
    "drift", "2", "no",                                # 0-2 answer to a question (number), learning declined
    "hover above it more", "no", "move up", "no",      # 3-6 rephrasing after "no"
    "gently by the bowl", "undo", "slow down",         # 7-9 a correction that replaced an undone one
    "mind the cup", "2", "yes",                        # 10-12 answered, and the learn offer accepted
    "hug the apple",                                   # 13 applied at low confidence, nobody objected
    "go up", "a bit more", "undo", "go left",          # 14-17 a follow-up, undone and replaced
    "the bowl", "closer",                              # 18-19 a line naming only an object
    "adjust it", "up",                                 # 20-21 a line naming no direction
]


@pytest.fixture(scope="module")
def recording(tmp_path_factory, real_encoder):
    _, path, _ = record_demo_session(tmp_path_factory.mktemp("confirmed"), real_encoder, LINES)
    turns = read_session(path).turns
    facts = {
        "drift asks": turns[0]["decision"] == "clarified",
        "hover asks": turns[3]["decision"] == "clarified",
        "gently by the bowl applies at low confidence": turns[7]["decision"] == "applied" and turns[7]["confidence"] < 0.7,
        "mind the cup asks": turns[10]["decision"] == "clarified",
        "learned": turns[12]["reply"].startswith("Learned"),
        "hug applies at low confidence": turns[13]["decision"] == "applied" and turns[13]["confidence"] < 0.7,
        "a bit more is a follow-up": turns[15]["kind"] == "followup",
        "the bowl asks which way": turns[18]["reason"] == "no_direction",
        "adjust it asks which way": turns[20]["reason"] == "no_direction",
    }
    assert all(facts.values()), f"the recording no longer holds its cases: {facts}"
    return path


@pytest.fixture
def pristine(tmp_path, monkeypatch):
    """Today's shipped templates (the live session learned into its own copy)."""
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return tmp_path / "templates"


def test_proposes_only_what_the_person_confirmed_with_its_evidence(recording, pristine, capsys):
    before = (pristine / "manipulation.toml").read_text()
    assert cli.main(["curate", str(recording), "--json", "--templates", str(pristine)]) == 0
    plan = json.loads(capsys.readouterr().out)
    proposals = {(p["template"], p["phrase"]): p for p in plan["proposals"]}
    assert set(proposals) == {
        ("x_cart_increase", "drift"),                      # answered "2"
        ("z_cart_increase", "hover above it more"),        # rephrased after "no"
        ("obj_distance_decrease", "mind the {obj}"),       # answered, offer accepted
    }
    assert "answered '2'" in proposals[("x_cart_increase", "drift")]["evidence"][0]
    assert "said no" in proposals[("z_cart_increase", "hover above it more")]["evidence"][0]
    assert "accepted to remember it" in proposals[("obj_distance_decrease", "mind the {obj}")]["evidence"][0]
    why = {u["utterance"]: u["why"] for u in plan["not_proposed"]}
    assert "decided alone" in why["hug the apple"]
    # undone, then "slow down": a failure (below), but since round 10 the word reader reads "gently by the bowl"
    # as slower near the bowl whatever its phrases say, so adding it to speed_decrease would change nothing:
    # the curator's effect check leaves it out, with that reason
    assert "would not change its decision" in why["gently by the bowl"]
    assert "no direction" in why["the bowl"] and "no direction" in why["adjust it"]
    said = {f["utterance"] for f in plan["failures"]}
    assert "a bit more" not in said  # a follow-up is never a failure, so never a proposal
    assert "decided alone" in why["go up"]  # applied at 0.65 and then followed up: still never confirmed
    assert (pristine / "manipulation.toml").read_text() == before


def test_a_follow_up_is_never_the_choice_for_an_undone_turn(recording):
    failures = {f.utterance: f for f in find_failures(read_session(recording))}
    assert "a bit more" not in failures
    assert failures["gently by the bowl"].chosen == "speed_decrease"
    assert failures["hug the apple"].chosen is None
