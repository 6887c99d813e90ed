"""The template regression guard: a committed session must decide as recorded.

`sessions/examples/demo.mcap` was recorded with the shipped templates (corrections,
negations, a compound, a question, out-of-scope, undo). If a template edit changes how
any of its corrections is decided, `replay --rematch` exits 1 and this test fails: look
at what changed, and re-record the example only if the new decisions are right.
"""

from __future__ import annotations

from pathlib import Path

from extract_chat.cli import main

EXAMPLE = Path(__file__).resolve().parents[2] / "sessions" / "examples" / "demo.mcap"


def test_shipped_templates_decide_the_example_session_as_recorded(capsys, real_encoder, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))  # no user-learned phrases
    code = main(["replay", str(EXAMPLE), "--rematch"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "decide as recorded" in out
