"""A real `chat --headless` process killed with SIGKILL loses at most the turn in progress."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

from extract_chat.cli import main
from extract_chat.recording.reader import read_session

ROOT = Path(__file__).resolve().parents[2]


def test_sigkill_mid_session_keeps_every_answered_turn(tmp_path, capsys):
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    session = tmp_path / "killed.mcap"
    env = dict(os.environ, XDG_CONFIG_HOME=str(tmp_path / "config"), HF_HUB_OFFLINE="1")
    proc = subprocess.Popen(
        [sys.executable, "-m", "extract_chat", "chat", "--headless", "--robot", "none",
         "--session", str(session), "--templates", str(tmp_path / "templates")],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT, env=env,
    )
    try:
        assert proc.stdout.readline().startswith("Ready")
        for line in ("go a bit lower", "stay further away from the cup", "/undo"):
            proc.stdin.write(line + "\n")
            proc.stdin.flush()
            assert proc.stdout.readline().strip()  # the reply is out, so the turn is on disk
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
    log = read_session(session)
    assert log.truncated
    assert [t["utterance"] for t in log.turns] == ["go a bit lower", "stay further away from the cup", "/undo"]
    assert [t["decision"] for t in log.turns] == ["applied", "applied", "undo"]
    # and the cut file replays: exit 0, with a note that it was cut
    assert main(["replay", str(session), "--headless"]) == 0
    assert "cut" in capsys.readouterr().err
