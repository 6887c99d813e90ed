"""`correct --each`: many scenes in one process, one JSON line per sample, the exit status
each sample would have had alone, and bad files as per-sample errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from extract_chat.cli import main

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def samples(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("each") / "six.jsonl"
    assert main(["dataset", "generate", "--n", "6", "--seed", "3", "-o", str(path)]) == 0
    return path


def _lines(capsys) -> list[dict]:
    return [json.loads(line) for line in capsys.readouterr().out.splitlines()]


def test_every_sample_is_its_own_scene_and_matches_correct_alone(samples, capsys, real_encoder):
    assert main(["correct", "--each", str(samples)]) == 0
    lines = _lines(capsys)
    assert [(d["file"], d["index"], d["status"]) for d in lines] == [(str(samples), i, 0) for i in range(6)]
    for i in (0, 5):
        assert main(["correct", str(samples), "--index", str(i), "--json"]) == 0
        alone = json.loads(capsys.readouterr().out)
        assert lines[i]["result"] == alone


def test_bad_files_and_samples_are_per_sample_errors_and_the_highest_status_wins(tmp_path, samples, capsys, real_encoder):
    good = samples.read_text().splitlines()
    mixed = tmp_path / "mixed.jsonl"
    mixed.write_text("\n".join([good[0], "{not json", good[1], '{"text": "go up"}']) + "\n")
    missing = tmp_path / "nope.json"
    code = main(["correct", "--each", str(mixed), str(missing), str(ROOT / "scenes" / "demo.json")])
    lines = _lines(capsys)
    assert [(Path(d["file"]).name, d["index"], d["status"]) for d in lines] == [
        ("mixed.jsonl", 0, 0), ("mixed.jsonl", 1, 2), ("mixed.jsonl", 2, 0), ("mixed.jsonl", 3, 2),
        ("nope.json", None, 2), ("demo.json", 0, 2),
    ]
    assert "line 2 is not valid JSON" in lines[1]["error"]
    assert "does not exist" in lines[4]["error"]
    assert "no instruction" in lines[5]["error"]  # a native scene needs --say
    assert all("\n" not in d.get("error", "") for d in lines)
    assert code == 2


def test_say_corrects_every_sample_and_a_question_is_status_3(capsys, real_encoder):
    demo = str(ROOT / "scenes" / "demo.json")
    assert main(["correct", "--each", demo, demo, "--say", "go up", "--robot", "none"]) == 0
    lines = _lines(capsys)
    assert [d["status"] for d in lines] == [0, 0]
    assert lines[0]["result"]["turns"][0]["features"][0]["id"] == "z_cart_increase"
    assert main(["correct", "--each", demo, "--say", "make it nicer", "--robot", "none"]) == 3
    (line,) = _lines(capsys)
    assert line["status"] == 3 and line["result"]["stopped_at"] == 0


@pytest.mark.parametrize("extra, words", [
    (["-o", "out.json"], "-o writes one scene"),
    (["--joint-csv", "j.csv"], "--joint-csv"),
    (["--index", "2"], "--index"),
])
def test_each_refuses_single_scene_options_with_one_line(samples, capsys, extra, words):
    assert main(["correct", "--each", str(samples), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert words in captured.err and captured.err.count("\n") == 1


def test_say_without_each_is_refused(samples, capsys):
    assert main(["correct", str(samples), "--say", "go up"]) == 2
    assert "--say is for --each" in capsys.readouterr().err
