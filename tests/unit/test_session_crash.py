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


def test_the_arm_is_placed_in_world_by_the_robot_config(tmp_path, real_encoder):
    """The demo scene has no placement of its own: the log must use the xArm6 config's,
    so the links drawn in Foxglove stand where the planner put them."""
    import numpy as np

    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_recorder

    session = build_session(ROOT / "scenes" / "demo.json", robot="xarm6", encoder=real_encoder,
                            templates_dir=ROOT / "templates")
    path = tmp_path / "s.mcap"
    recorder = attach_recorder(session, path)
    session.handle("/scene")
    recorder.close()
    log = read_session(path)
    placement = log.scene_json["placement"]
    assert np.allclose(placement["position"], session.robot.placement_for(session.scene).position)
    assert np.allclose(placement["position"], [0.40, 0.0, 0.0])
