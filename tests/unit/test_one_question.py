"""`match --json` and the chat ask the same question, with the same options, for the same line."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from extract_chat.cli import main
from extract_chat.dialogue.factory import build_session
from extract_chat.dialogue.questions import ANSWER_HINT
from extract_chat.language.questions import describe

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "scenes" / "demo.json"

ASKING = {
    "drift": "low_confidence",
    "shift it over a little": "no_direction",  # names a change but no direction: which way?
    "move up down": "opposites",
    "stay between the cup and the bowl": "several_objects",
}


@pytest.fixture
def templates(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return tmp_path / "templates"


@pytest.mark.parametrize("line", list(ASKING))
def test_match_json_and_the_chat_ask_the_same_question(line, templates, real_encoder, capsys):
    assert main(["match", "--json", "--scene", str(DEMO), "--templates", str(templates), line]) == 3
    printed = json.loads(capsys.readouterr().out)
    assert printed["needs_clarification"] and printed["reason"] == ASKING[line]

    session = build_session(DEMO, templates_dir=templates, robot="none", encoder=real_encoder)
    reply = session.handle(line)
    assert reply.kind == "question"
    assert reply.text == f"{printed['question']} {ANSWER_HINT}"
    assert reply.turn["question"] == reply.text
    # the numbers in the question are the options the chat reads an answer against
    for i, option in enumerate(session._pending.options, 1):
        assert f"{i}) {describe(option)}" in printed["question"]
    assert f"{len(session._pending.options) + 1}) " not in printed["question"]
    assert [c["id"] for c in printed["candidates"][:len(session._pending.options)]] == [
        f.id for f in session._pending.options]


def test_a_number_answers_a_two_object_question(templates, real_encoder):
    """The several-objects question lists options, so a number picks one (`match` used to ask "which one?" without numbers)."""
    session = build_session(DEMO, templates_dir=templates, robot="none", encoder=real_encoder)
    assert session.handle("stay between the cup and the bowl").kind == "question"
    chosen = session._pending.options[1]
    reply = session.handle("2")
    assert reply.kind == "applied" and reply.turn["features"][0]["id"] == chosen.id
