"""`extract-chat eval` picks its judge from the file's first line: amounts, dev set or samples."""

from __future__ import annotations

from pathlib import Path

from extract_chat.evaluation.loading import AMOUNTS, DEVSET, SAMPLES, file_kind

DATA = Path(__file__).resolve().parents[2] / "extract_chat" / "data"


def test_each_shipped_dev_set_is_its_kind():
    assert file_kind(DATA / "amounts_devset.jsonl") == AMOUNTS
    assert file_kind(DATA / "devset.jsonl") == DEVSET


def test_anything_else_is_samples_for_the_loader_to_judge(tmp_path):
    blank_then_amounts = tmp_path / "a.jsonl"
    blank_then_amounts.write_text('\n{"utterance": "up 5 cm", "amounts": []}\n', encoding="utf-8")
    assert file_kind(blank_then_amounts) == AMOUNTS
    bad = tmp_path / "bad.jsonl"
    bad.write_text("{not json\n", encoding="utf-8")
    latin = tmp_path / "latin.jsonl"
    latin.write_bytes(b"\xff\xfe\n")
    for path in (bad, latin, tmp_path / "missing.jsonl", tmp_path):
        assert file_kind(path) == SAMPLES


def test_a_dialogue_file_is_read_like_the_other_kinds(tmp_path):
    """`is_dialogue_file` had its own copy of the first-line reader; now it is the shared one."""
    from extract_chat.evaluation.loading import DIALOGUES, is_dialogue_file

    script = tmp_path / "d.jsonl"
    script.write_text('\n{"id": "a", "turns": []}\n', encoding="utf-8")
    assert is_dialogue_file(script) and file_kind(script) == DIALOGUES
    bad = tmp_path / "bad.jsonl"
    bad.write_text("{not json\n", encoding="utf-8")
    latin = tmp_path / "latin.jsonl"
    latin.write_bytes(b"\xff\xfe\n")
    assert not any(is_dialogue_file(p) for p in (bad, latin, tmp_path / "missing.jsonl", tmp_path))
