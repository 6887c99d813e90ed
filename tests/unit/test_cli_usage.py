"""Usage mistakes on every subcommand: one line on stderr that names what to fix, exit 2."""

from __future__ import annotations

import pytest

from extract_chat.cli import COMMANDS, main

NEEDS = {"match": ["go up"], "correct": ["scenes/demo.json", "go up"], "run": ["scenes/demo.json"],
         "replay": ["sessions/examples/demo.mcap"], "curate": ["sessions/examples/demo.mcap"],
         "dataset": ["generate", "--n", "3", "-o", "out.jsonl"], "eval": ["data.jsonl"]}
"""What each subcommand needs besides the bad option (`dataset generate` is the one action)."""


def _usage_error(capsys, argv: list[str]) -> str:
    with pytest.raises(SystemExit) as exit_info:
        main(argv)
    err = capsys.readouterr().err
    assert exit_info.value.code == 2
    assert len(err.splitlines()) == 1, err
    return err.strip()


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("where", ["alone", "first", "last"])
def test_an_unknown_option_is_named_by_its_subcommand(capsys, command, where):
    """`match --bogus "go up"` said "required: UTTERANCE" (alone) or left the subcommand out."""
    rest = NEEDS.get(command, [])
    argv = {"alone": ["--bogus"], "first": ["--bogus", *rest], "last": [*rest, "--bogus"]}[where]
    prog = "extract-chat dataset generate" if command == "dataset" and where != "alone" else f"extract-chat {command}"
    if command == "dataset" and where == "first":
        prog = "extract-chat dataset"  # before the action: the dataset parser's own
    err = _usage_error(capsys, [command, *argv])
    assert err == f"{prog}: error: unknown option --bogus (see --help)"


def test_a_near_miss_option_is_suggested(capsys):
    err = _usage_error(capsys, ["match", "--jsn", "go up"])
    assert "unknown option --jsn; did you mean --json?" in err


def test_a_value_and_an_abbreviation_are_not_unknown_options():
    from extract_chat.cli import build_parser

    args = build_parser().parse_args(["correct", "scenes/demo.json", "--thr=0.5", "-oout.json", "go up"])
    assert args.threshold == 0.5 and str(args.output) == "out.json" and args.utterances == ["go up"]
    args = build_parser().parse_args(["match", "--scene", "scenes/demo.json", "-", "--json"])
    assert args.utterances == ["-"] and args.json


@pytest.mark.parametrize("command", ["chat", "bench", "replay"])
def test_an_extra_argument_is_named_by_its_subcommand(capsys, command):
    needs = ["scenes/demo.json"] if command == "chat" else NEEDS.get(command, [])  # chat [SCENE_FILE]
    argv = [command, *needs, "stray"]
    assert _usage_error(capsys, argv) == f"extract-chat {command}: error: unexpected argument: stray (see --help)"


@pytest.mark.parametrize(("argv", "says"), [
    (["match"], "extract-chat match: error: the following arguments are required: UTTERANCE"),
    (["correct"], "extract-chat correct: error: the following arguments are required: SCENE_FILE"),
    (["run"], "extract-chat run: error: the following arguments are required: SCENE_FILE"),
    (["replay"], "extract-chat replay: error: the following arguments are required: FILE"),
    (["curate"], "extract-chat curate: error: the following arguments are required: FILE_OR_DIR"),
    (["eval"], "extract-chat eval: error: the following arguments are required: DATASET"),
    (["dataset"], "extract-chat dataset: error: give an action: generate"),
    (["dataset", "generate"], "extract-chat dataset generate: error: the following arguments are required: --n, -o"),
    (["match", "--scene"], "extract-chat match: error: argument --scene: expected one argument"),
])
def test_a_missing_argument_is_one_line(capsys, argv, says):
    """`dataset` alone printed its whole help."""
    assert _usage_error(capsys, argv).startswith(says)


@pytest.mark.parametrize("argv", [
    ["correct", "scenes/demo.json", "go up", "--rate", "0"],
    ["correct", "--each", "scenes/demo.json", "--say", "go up", "--rate", "0"],
    ["run", "scenes/demo.json", "--rate", "0"],
])
def test_a_rate_out_of_range_is_the_same_line_everywhere(capsys, argv):
    """One check (`correct.check_rate`) for the three ways in, before any work."""
    assert main(argv) == 2
    out = capsys.readouterr()
    assert out.out == "" and out.err == "extract-chat: error: --rate must be between 1 and 1000 Hz, got 0.0\n"


@pytest.mark.parametrize(("word", "hint"), [("mach", "; did you mean match?"), ("bogus", "")])
def test_an_unknown_command_is_named_with_the_commands(capsys, word, hint):
    """It was argparse's "argument COMMAND: invalid choice: ..." with every choice quoted."""
    assert _usage_error(capsys, [word, "go up"]) == (
        f"extract-chat: error: unknown command {word!r}{hint} (commands: {', '.join(COMMANDS)}) (see --help)")


@pytest.mark.parametrize("argv", [
    ["chat", "--headless", "--robot", "none", "--session"],
    ["chat", "--session"],
    ["run", "scenes/demo.json", "--record"],
])
def test_a_recording_is_never_written_over(capsys, tmp_path, argv):
    """`--session F` / `--record F` truncated an earlier recording of that name."""
    earlier = tmp_path / "earlier.mcap"
    earlier.write_bytes(b"yesterday's session")
    assert main([*argv, str(earlier)]) == 2
    out = capsys.readouterr()
    assert out.err == (f"extract-chat: error: {argv[-1]} {earlier} already exists; give a new file name "
                       "(a recording is never overwritten)\n")
    assert earlier.read_bytes() == b"yesterday's session"


@pytest.mark.parametrize("argv", [
    ["correct", "{f}", "go up"],
    ["match", "--scene", "{f}", "go up"],
    ["eval", "{f}"],
    ["run", "{f}"],
])
def test_a_file_holding_an_empty_json_list_is_one_line_and_exit_2(capsys, tmp_path, argv):
    """'[]' was '--index must be 0..-1' for correct, and eval printed a table of zeros with exit 0."""
    path = tmp_path / "empty_list.json"
    path.write_text("[]\n")
    assert main([a.replace("{f}", str(path)) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err.strip() == f"extract-chat: error: {path} holds no scene or sample (an empty JSON list)"


def test_correct_each_reports_an_empty_json_list_as_that_files_error(capsys, tmp_path):
    import json

    path = tmp_path / "empty_list.json"
    path.write_text("[]\n")
    assert main(["correct", "--each", str(path), "--say", "go up"]) == 2
    [row] = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert row["status"] == 2 and row["index"] is None and "holds no scene or sample" in row["error"]
