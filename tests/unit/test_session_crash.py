"""A real `chat --headless` process killed with SIGKILL loses at most the turn in progress."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from extract_chat.cli import main
from extract_chat.recording.reader import read_session

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("live", [False, True], ids=["log only", "with --live"])
def test_sigkill_mid_session_keeps_every_answered_turn(tmp_path, capsys, live):
    """With `--live` too: the live server (port 0, loopback) must not weaken the log."""
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    session = tmp_path / "killed.mcap"
    env = dict(os.environ, XDG_CONFIG_HOME=str(tmp_path / "config"), HF_HUB_OFFLINE="1")
    live_args = ["--live", "--live-address", "127.0.0.1:0"] if live else []
    proc = subprocess.Popen(
        [sys.executable, "-m", "extract_chat", "chat", "--headless", "--robot", "none",
         "--session", str(session), "--templates", str(tmp_path / "templates"), *live_args],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT, env=env,
    )
    stack = contextlib.ExitStack()
    try:
        ready = proc.stdout.readline()
        assert ready.startswith("Ready")
        assert ("Live for Foxglove on ws://127.0.0.1:" in ready) == live
        client = _subscribed_client(ready, stack) if live else None
        if client is not None:  # subscribed: the latched scene is re-sent to it
            assert _wait_for_topic(client, "/scene")
        for line in ("go a bit lower", "stay further away from the cup", "/undo"):
            proc.stdin.write(line + "\n")
            proc.stdin.flush()
            assert proc.stdout.readline().strip()  # the reply is out, so the turn is on disk
        if client is not None:  # the live view saw the turns too
            assert _wait_for_topic(client, "/turns")
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
        stack.close()
    log = read_session(session)
    assert log.truncated
    assert [t["utterance"] for t in log.turns] == ["go a bit lower", "stay further away from the cup", "/undo"]
    assert [t["decision"] for t in log.turns] == ["applied", "applied", "undo"]
    # and the cut file replays: exit 0, with a note that it was cut
    assert main(["replay", str(session), "--headless"]) == 0
    assert "cut" in capsys.readouterr().err


def _subscribed_client(ready_line: str, stack):
    """A real foxglove.sdk.v1 client on the address the Ready line names, subscribed to
    every topic."""
    import json
    import re

    from websockets.sync.client import connect

    url = re.search(r"ws://[0-9.]+:\d+", ready_line).group(0)
    ws = stack.enter_context(connect(url, subprotocols=["foxglove.sdk.v1"], max_size=None, open_timeout=30))
    json.loads(ws.recv(timeout=30))  # serverInfo
    channels = json.loads(ws.recv(timeout=30))["channels"]
    ws.topics = {i + 1: ch["topic"] for i, ch in enumerate(channels)}
    ws.send(json.dumps({"op": "subscribe", "subscriptions": [
        {"id": i + 1, "channelId": ch["id"]} for i, ch in enumerate(channels)]}))
    return ws


def _wait_for_topic(ws, topic: str) -> bool:
    """Read frames (bounded) until one on `topic` arrives."""
    import struct

    for _ in range(10_000):
        frame = ws.recv(timeout=30)
        if isinstance(frame, bytes) and ws.topics.get(struct.unpack_from("<BI", frame)[1]) == topic:
            return True
    return False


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
