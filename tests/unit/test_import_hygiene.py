"""Start-up stays light: `--help`, usage and bad-input errors and `replay --headless`
import no model, no Pinocchio and no Textual, and the TUI paints its first frame before
any of the heavy imports (each checked in a fresh process's `sys.modules`, as harlequin's
import-hygiene test does). New subcommands are covered by walking `cli.COMMANDS`."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HEAVY = ("torch", "transformers", "sentence_transformers", "onnxruntime", "tokenizers", "pinocchio",
         "textual", "mujoco", "foxglove", "rosbags", "scipy", "sklearn", "xarm")
FIRST_FRAME_LATER = ("filelock", "tomlkit", "plotext", "textual_plotext", "extract_chat.tui.palette", "extract_chat.tui.screens.help",
                     "extract_chat.dialogue.factory", "extract_chat.language.encoder")
"""Lighter modules the TUI's first frame does without: the lock and the comment-keeping
TOML writer for learned phrases, the plots (placeholders until there is a path), the
command palette's provider, the help screen, the dialogue and the encoder module."""
RUNNER = (
    "import atexit, json, os, sys\n"
    "atexit.register(lambda: open(os.environ['HYGIENE_OUT'], 'w').write(json.dumps(sorted(sys.modules))))\n"
    "from extract_chat.cli import main\n"
    "sys.exit(main(sys.argv[1:]))\n"
)


def _heavy_after(tmp_path, args, *, allowed=()) -> tuple[int, list[str], str]:
    out = tmp_path / "modules.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT), HYGIENE_OUT=str(out))
    proc = subprocess.run([sys.executable, "-c", RUNNER, *args], capture_output=True, text=True, cwd=ROOT,
                          env=env, timeout=300, stdin=subprocess.DEVNULL)
    modules = json.loads(out.read_text())
    heavy = sorted({m.split(".")[0] for m in modules} & (set(HEAVY) - set(allowed)))
    return proc.returncode, heavy, proc.stderr


def _help_commands() -> list[list[str]]:
    """Every subcommand (and nested action) the parser knows, as `... --help` argv."""
    import argparse

    from extract_chat.cli import COMMANDS, build_parser

    def walk(parser, prefix):
        found = []
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for name, sub in action.choices.items():
                    found.append([*prefix, name])
                    found += walk(sub, [*prefix, name])
        return found

    commands = walk(build_parser(), [])
    assert {c[0] for c in commands} == set(COMMANDS)  # every registered module was reached
    return [[], *commands]


@pytest.mark.parametrize("command", _help_commands(), ids=lambda c: " ".join(c) or "top")
def test_help_imports_nothing_heavy(tmp_path, command):
    code, heavy, err = _heavy_after(tmp_path, [*command, "--help"])
    assert code == 0, err
    assert heavy == []


@pytest.mark.parametrize("args", [
    ["--version"],
    ["frobnicate"],
    ["match"],                                    # missing argument
    ["correct", "scenes/demo.json", "--no-such-flag"],
    ["match", "--threshold", "2", "go up"],
    ["match", "--encoder", "tpu", "go up"],
    ["match", "--scene", "/nonexistent.json", "go up"],
    ["correct", "/nonexistent.json", "go up"],
    ["correct", "scenes/demo.json"],              # no instruction of its own
    ["correct", "--each", "scenes/demo.json", "-o", "x.json"],
    ["chat", "--scene", "/nonexistent.json"],
    ["chat", "--robot", "r2d2"],
    ["chat", "--headless", "--scene", "/nonexistent.json"],
    ["eval", "/nonexistent.jsonl"],
    ["bench", "--repeats", "0"],
    ["replay", "/nonexistent.mcap"],
    ["curate", "/nonexistent.mcap"],
], ids=" ".join)
def test_usage_and_bad_input_errors_import_nothing_heavy(tmp_path, args):
    code, heavy, err = _heavy_after(tmp_path, args)
    assert code in (0, 2), err
    assert heavy == []


@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_replay_headless_imports_no_model(tmp_path, extra):
    code, heavy, err = _heavy_after(tmp_path, ["replay", "--headless", *extra, "sessions/examples/demo.mcap"])
    assert code == 0, err
    assert heavy == []


def test_the_tui_paints_its_first_frame_before_any_heavy_import(tmp_path):
    """In a real pseudo-terminal: the app quits right after its first frame; by then
    Textual is loaded and nothing of the model or the robot is."""
    from extract_chat.evaluation.bench import run_in_terminal

    out = tmp_path / "modules.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT), HYGIENE_OUT=str(out))
    code, _, screen = run_in_terminal([sys.executable, "-c", RUNNER, "chat", "--no-record", "--exit-after",
                                       "first-frame"], env=env, timeout_s=300)
    assert code == 0, screen[-500:]
    assert b"Loading the language model" in screen  # the loading state was drawn
    loaded = set(json.loads(out.read_text()))
    modules = {m.split(".")[0] for m in loaded}
    assert "textual" in modules
    assert sorted(modules & (set(HEAVY) - {"textual"})) == []
    # not needed for the first frame either: imported when first used (issue 19)
    assert sorted(loaded & set(FIRST_FRAME_LATER)) == []


def test_the_chat_reaches_its_first_correction_without_scipy_or_torch(tmp_path):
    """The TUI's ready path (the session with the xArm6's robot stage, then one applied
    correction) loads the ONNX model and Pinocchio but not SciPy (the robot stage's
    spline is `kinematics.spline`), torch or transformers: each costs a large share
    of the 1.5 s the issue allows to the first correction."""
    out = tmp_path / "modules.json"
    env = dict(os.environ, PYTHONPATH=str(ROOT), HYGIENE_OUT=str(out))
    script = (
        "import atexit, json, os, sys\n"
        "atexit.register(lambda: open(os.environ['HYGIENE_OUT'], 'w').write(json.dumps(sorted(sys.modules))))\n"
        "from extract_chat.dialogue.factory import build_session\n"
        "reply = build_session(None).handle('go a bit lower')\n"
        "assert reply.kind == 'applied', reply.text\n"
    )
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT, env=env,
                          timeout=300, stdin=subprocess.DEVNULL)
    assert proc.returncode == 0, proc.stderr[-800:]
    modules = {m.split(".")[0] for m in json.loads(out.read_text())}
    assert {"onnxruntime", "pinocchio"} <= modules
    assert sorted(modules & {"scipy", "torch", "transformers", "sentence_transformers", "sklearn"}) == []
