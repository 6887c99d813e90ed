"""Atomic writes: all or nothing, usual modes, no temp files left behind."""

from __future__ import annotations

import os

import pytest

from extract_chat.atomic import atomic_open


def test_a_failed_write_leaves_the_old_file_and_no_temp(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text("old\n")
    with pytest.raises(RuntimeError), atomic_open(path) as f:
        f.write("half")
        raise RuntimeError("crash mid-write")
    assert path.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.toml"]


def test_modes_are_kept_or_usual(tmp_path):
    old = tmp_path / "old.txt"
    old.write_text("x")
    os.chmod(old, 0o640)
    with atomic_open(old) as f:
        f.write("y")
    assert old.read_text() == "y" and (old.stat().st_mode & 0o777) == 0o640
    umask = os.umask(0o022)
    try:
        with atomic_open(tmp_path / "new.bin", "wb") as f:
            f.write(b"z")
    finally:
        os.umask(umask)
    assert ((tmp_path / "new.bin").stat().st_mode & 0o777) == 0o644
