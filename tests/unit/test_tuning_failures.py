"""`python -m extract_chat.evaluation.tuning_failures`: the per-file failure lists every merge
is checked against. The judge must read the ground truth: the same line with a wrong
expectation is a failure, with the right one it is not."""

from __future__ import annotations

import json
from pathlib import Path

from extract_chat.evaluation.tuning_failures import main


def _write(path, rows):
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")


def test_failures_follow_the_ground_truth(tmp_path, capsys, real_encoder):
    data, out = tmp_path / "data", tmp_path / "out"
    data.mkdir()
    scene = str(Path(__file__).resolve().parents[2] / "scenes" / "demo.json")
    line = {"scene": scene, "utterance": "go up a bit", "group": "everyday", "split": "report"}
    _write(data / "scope_a.jsonl", [dict(line, expect=["z_cart_increase"])])
    _write(data / "scope_b.jsonl", [dict(line, expect=["z_cart_decrease"])])
    assert main(["--data", str(data), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "scope_a: 0 failures of 1 lines" in printed and "scope_b: 1 failures of 1 lines" in printed
    assert (out / "scope_a.txt").read_text() == ""
    assert "'go up a bit': got ['z_cart_increase']" in (out / "scope_b.txt").read_text()


def test_no_language_files_is_one_line_and_exit_2(tmp_path, capsys):
    assert main(["--data", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: no language tuning files") and "\n" not in err
