"""`eval --split`: honoured by every dev set that has halves, refused (one line, exit 2)
where it means nothing: LaTTe samples have no tune/report halves."""

from __future__ import annotations

import json

import pytest

from extract_chat.cli import main
from extract_chat.evaluation import generator


def _latte_file(tmp_path):
    path = tmp_path / "latte.jsonl"
    path.write_text("".join(json.dumps(generator.sample_to_json(s)) + "\n"
                            for s in generator.generate_samples(3, seed=1)), encoding="utf-8")
    return path


@pytest.mark.parametrize("half", ["tune", "report"])
def test_split_on_latte_samples_is_a_one_line_error(capsys, tmp_path, half):
    """It was silently ignored: every sample was scored, as if the half had been."""
    code = main(["eval", str(_latte_file(tmp_path)), "--split", half])
    out = capsys.readouterr()
    assert code == 2 and out.out == ""
    assert out.err.strip() == (f"extract-chat: error: --split picks the tune or report half of a dev set; "
                               f"{tmp_path / 'latte.jsonl'} holds LaTTe samples, which have no halves "
                               "(use --limit N for fewer)")


def test_a_missing_file_is_still_named_as_missing(capsys, tmp_path):
    assert main(["eval", str(tmp_path / "nothing.jsonl"), "--split", "report"]) == 2
    assert "nothing.jsonl does not exist" in capsys.readouterr().err


def _devset_file(tmp_path):
    lines = [("go up", ["z_cart_increase"], "tune"), ("go down", ["z_cart_decrease"], "tune"),
             ("go higher", ["z_cart_increase"], "tune"), ("go lower", ["z_cart_decrease"], "report")]
    path = tmp_path / "dev.jsonl"
    path.write_text("".join(json.dumps({"scene": "scenes/demo.json", "utterance": u, "expect": e,
                                        "group": "paraphrase", "split": s}) + "\n" for u, e, s in lines),
                    encoding="utf-8")
    return path


@pytest.mark.parametrize(("half", "n"), [("tune", 3), ("report", 1), ("all", 4)])
def test_split_on_a_language_dev_set_scores_that_half(capsys, tmp_path, real_encoder, half, n):
    """The language dev set has halves (`python -m extract_chat.evaluation.devset --split`
    honours them); `eval FILE --split` scored the whole file."""
    assert main(["eval", str(_devset_file(tmp_path)), "--split", half, "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["n"] == n


def test_a_half_with_no_lines_is_a_one_line_error(capsys, tmp_path):
    path = tmp_path / "dev.jsonl"
    path.write_text(json.dumps({"scene": "scenes/demo.json", "utterance": "go up", "expect": ["z_cart_increase"],
                                "group": "paraphrase", "split": "tune"}) + "\n", encoding="utf-8")
    assert main(["eval", str(path), "--split", "report"]) == 2
    assert capsys.readouterr().err.strip() == f"extract-chat: error: {path} has no lines in the report half"


@pytest.mark.parametrize(("half", "n"), [("report", 1), ("all", 4)])
def test_regressions_on_a_language_dev_set_compare_that_half(capsys, tmp_path, real_encoder, half, n):
    """`--regressions` runs both policies over the same lines as the plain run."""
    assert main(["eval", str(_devset_file(tmp_path)), "--split", half, "--regressions", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["n"] == n and out["regressed"] == 0


def test_regressions_on_a_dialogue_dev_set_count_its_scripts(capsys, real_encoder):
    from pathlib import Path

    small = Path(__file__).resolve().parents[1] / "data" / "dialogues_small.jsonl"
    assert main(["eval", str(small), "--split", "tune", "--regressions", "--json"]) == 0
    tune = json.loads(capsys.readouterr().out)
    assert main(["eval", str(small), "--regressions", "--json"]) == 0
    both = json.loads(capsys.readouterr().out)
    assert 0 < tune["n"] < both["n"] == 3
