"""Nothing the user had is lost: an output file that exists is refused unless --force
(`correct -o/--joint-csv/--joint-json`, `dataset generate -o`, the chat's `/export`), `-` reads
the utterances from stdin in `correct` as in `match`, and an argument that is not UTF-8 is a
one-line error instead of reaching the matcher with its bytes dropped."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pytest

from extract_chat.cli import main

ROOT = Path(__file__).resolve().parents[2]
DEMO = str(ROOT / "scenes" / "demo.json")


def test_dataset_generate_keeps_an_existing_file_unless_forced(tmp_path, capsys):
    target = tmp_path / "set.jsonl"
    target.write_text("mine\n")
    assert main(["dataset", "generate", "--n", "3", "-o", str(target)]) == 2
    err = capsys.readouterr().err
    assert "already exists" in err and "--force" in err and len(err.strip().splitlines()) == 1
    assert target.read_text() == "mine\n"
    assert main(["dataset", "generate", "--n", "3", "-o", str(target), "--force"]) == 0
    assert len(target.read_text().splitlines()) == 3


@pytest.mark.parametrize("flag", ["-o", "--joint-csv", "--joint-json"])
def test_correct_keeps_an_existing_output_unless_forced(tmp_path, capsys, flag, real_encoder):
    target = tmp_path / "out.file"
    target.write_text("mine\n")
    args = ["correct", DEMO, "go a bit lower", flag, str(target)]
    if flag != "-o":
        args += ["--robot", "xarm6"]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert f"{flag} {target} already exists" in err and "--force" in err
    assert target.read_text() == "mine\n"
    assert main([*args, "--force"]) == 0
    assert target.read_text() != "mine\n"


def test_correct_reads_utterances_from_stdin_with_a_dash(monkeypatch, capsys, real_encoder):
    monkeypatch.setattr(sys, "stdin", io.StringIO("go a bit higher\n\nmore\n"))
    assert main(["correct", DEMO, "-", "--json", "--robot", "none"]) == 0
    turns = json.loads(capsys.readouterr().out)["turns"]
    assert [t["utterance"] for t in turns] == ["go a bit higher", "more"]
    assert turns[0]["features"][0]["id"] == "z_cart_increase" and turns[1]["applied"]


def test_correct_refuses_a_dash_mixed_with_utterances_and_an_empty_stdin(monkeypatch, capsys):
    assert main(["correct", DEMO, "go up", "-"]) == 2
    assert "cannot be mixed" in capsys.readouterr().err
    monkeypatch.setattr(sys, "stdin", io.StringIO("\n\n"))
    assert main(["correct", DEMO, "-"]) == 2
    assert "no utterances on stdin" in capsys.readouterr().err


def test_an_argument_that_is_not_utf8_is_one_line_exit_2():
    """Run as a process: the bytes arrive as the OS gives them (surrogate escapes)."""
    done = subprocess.run([sys.executable, "-m", "extract_chat", "match", b"go \xffup"],
                          capture_output=True, cwd=ROOT, timeout=120)
    err = done.stderr.decode("utf-8", "replace")
    assert done.returncode == 2, err
    assert "argument 2" in err and "not UTF-8" in err and "Traceback" not in err
    assert not done.stdout


def test_export_keeps_an_existing_file_unless_forced(tmp_path, new_session):
    session = new_session()
    target = tmp_path / "mine.json"
    target.write_text("mine\n")
    reply = session.handle(f"/export {target}")
    assert reply.kind == "error" and "already exists" in reply.text and "--force" in reply.text
    assert target.read_text() == "mine\n"
    reply = session.handle(f"/export {target} --force")
    assert reply.kind == "info" and "Wrote" in reply.text
    assert json.loads(target.read_text())
    assert session.handle(f"/export {target} --force --force").kind == "error"


def test_ctrl_c_while_the_command_line_loads_is_exit_130_without_a_traceback(monkeypatch, capsys):
    """A Ctrl+C during start-up (importing and building the parser) used to print an import
    traceback and end the process by the signal; the entry point now maps it to 130."""
    import extract_chat.cli as cli
    from extract_chat.entry import run

    def interrupted():
        raise KeyboardInterrupt

    monkeypatch.setattr(cli, "build_parser", interrupted)
    monkeypatch.setattr(sys, "argv", ["extract-chat", "match", "go up"])
    assert run() == 130
    err = capsys.readouterr().err
    assert err == "extract-chat: interrupted\n"


def test_the_installed_command_is_the_guarded_entry_point():
    import tomllib

    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts == {"extract-chat": "extract_chat.entry:run"}


def test_chat_takes_the_scene_as_an_argument_and_a_scene_file_alone_opens_the_chat(capsys, monkeypatch):
    """`extract-chat chat scenes/feeding.json` and `extract-chat scenes/feeding.json` are
    what new users type; both used to be usage errors (--scene was the only way)."""
    from extract_chat.cli import build_parser

    args = build_parser().parse_args(["chat", "scenes/feeding.json", "--headless"])
    assert args.scene_file == "scenes/feeding.json"
    monkeypatch.setattr(sys, "stdin", io.StringIO(""))
    assert main(["scenes/feeding.json", "--headless", "--no-record", "--robot", "none"]) == 0
    assert "Scene 'feeding'" in capsys.readouterr().out
    assert main(["missing.json", "--headless", "--no-record"]) == 2
    assert capsys.readouterr().err.strip() == "extract-chat: error: scene file missing.json does not exist"
    assert main(["chat", "scenes/feeding.json", "--scene", "scenes/demo.json", "--headless"]) == 2
    assert "two scenes given" in capsys.readouterr().err


@pytest.mark.parametrize(("argv", "says"), [
    (["go up"], "'go up' is not a command; to try it as a correction: extract-chat match 'go up'"),
    (["scenes"], "scenes is a folder; give a scene file in it"),
])
def test_a_first_argument_that_is_a_sentence_or_a_folder_says_what_to_type(capsys, argv, says):
    with pytest.raises(SystemExit) as done:
        main(argv)
    assert done.value.code == 2
    err = capsys.readouterr().err
    assert says in err and len(err.strip().splitlines()) == 1
