"""Piped input that is not UTF-8, in a real process under a strict UTF-8 locale.

`PYTHONIOENCODING=utf-8:strict` gives stdin the error handler Python picks for a locale
such as en_US.UTF-8 (this machine only has C.UTF-8, where Python escapes bad bytes
itself): there a stray byte raised UnicodeDecodeError out of the read, a traceback.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _run(tmp_path, args, data: bytes) -> subprocess.CompletedProcess:
    env = dict(os.environ, XDG_CONFIG_HOME=str(tmp_path / "config"), HF_HUB_OFFLINE="1",
               PYTHONIOENCODING="utf-8:strict")
    return subprocess.run([sys.executable, "-m", "extract_chat", *args], input=data, capture_output=True,
                          cwd=ROOT, env=env, timeout=120)


def test_headless_chat_refuses_the_line_and_goes_on(tmp_path):
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    proc = _run(tmp_path, ["chat", "--headless", "--no-record", "--robot", "none", "--templates",
                           str(tmp_path / "templates")], b"go up\n\xff\xfe bad\ngo down\n")
    err = proc.stderr.decode("utf-8", "replace")
    assert proc.returncode == 0 and "Traceback" not in err, err
    lines = proc.stdout.decode().splitlines()
    assert len(lines) == 4, lines  # Ready, then one reply per line
    assert lines[1].startswith("OK: move up")
    assert lines[2] == "! That line is not UTF-8 text, so I cannot read it; type it again."
    assert lines[3].startswith("OK: move down")


def test_match_from_stdin_names_the_line_and_exits_2(tmp_path):
    proc = _run(tmp_path, ["match", "-"], b"go up\n\xff\xfe bad\n")
    assert proc.returncode == 2
    assert proc.stderr.decode() == "extract-chat: error: stdin line 2 is not UTF-8 text; give the utterances as UTF-8\n"
    assert proc.stdout == b""
