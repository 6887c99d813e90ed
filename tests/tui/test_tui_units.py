"""Pieces of the UI that need no terminal: input history, projections, import direction."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

from extract_chat.scene import Frame
from extract_chat.tui.widgets.prompt import InputHistory
from extract_chat.tui.widgets.trajectory import project


def test_history_up_saves_the_draft_and_down_restores_it():
    h = InputHistory()
    h.push("a")
    h.push("b")
    assert h.older("draft") == "b"
    assert h.older("b") == "a"
    assert h.older("a") is None  # nothing older: the value stays
    assert h.newer() == "b"
    assert h.newer() == "draft"
    assert h.newer() is None  # not walking any more


def test_history_skips_blanks_and_immediate_repeats():
    h = InputHistory()
    for line in ("go up", "go up", "  ", "go left"):
        h.push(line)
    assert h.entries == ["go up", "go left"]


def test_history_is_bounded():
    h = InputHistory(limit=3)
    for i in range(10):
        h.push(str(i))
    assert h.entries == ["7", "8", "9"]


def test_projection_uses_the_scene_frame_not_raw_axes():
    frame = Frame(right=(0.0, -1.0, 0.0), forward=(1.0, 0.0, 0.0), up=(0.0, 0.0, 1.0))
    pts = np.array([[0.3, 0.2, 0.1]])
    right, forward = project(pts, frame, ("right", "forward"))
    assert right[0] == -0.2 and forward[0] == 0.3
    fwd, up = project(pts, frame, ("forward", "up"))
    assert fwd[0] == 0.3 and up[0] == 0.1


def test_the_dialogue_engine_imports_no_textual():
    code = (
        "import sys, extract_chat.dialogue.engine, extract_chat.dialogue.factory; "
        "bad = [m for m in sys.modules if m.startswith(('textual', 'extract_chat.tui'))]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=Path(__file__).resolve().parents[2],
    )
    assert done.returncode == 0, done.stdout + done.stderr
