"""`correct` reads a bare "no" or a bare number as the chat does (one function,
`dialogue.stray_answers`): it used to answer them with the whole feature list."""

from __future__ import annotations

import json
from pathlib import Path

from extract_chat.cli import main

DEMO = str(Path(__file__).resolve().parents[2] / "scenes" / "demo.json")


def _turns(capsys, *lines):
    code = main(["correct", DEMO, *lines, "--robot", "none", "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_a_bare_no_after_a_change_asks_what_should_be_different(capsys, real_encoder):
    code, doc = _turns(capsys, "go up", "no")
    assert code == 3 and doc["stopped_at"] == 1
    first, no = doc["turns"]
    assert first["applied"] and not no["applied"]
    assert no["question"].startswith(f"What should be different about '{first['effect']}'")


def test_a_bare_number_or_no_with_nothing_open_says_so(capsys, real_encoder):
    code, doc = _turns(capsys, "2")
    assert code == 3 and "no open question for '2'" in doc["turns"][0]["question"]
    code, doc = _turns(capsys, "no")
    assert code == 3 and "no change to say no to" in doc["turns"][0]["question"]
