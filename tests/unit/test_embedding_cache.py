"""The phrase-embedding disk cache (`CachedEncoder`): an index plus memory-mapped vectors.

What must hold: a restart encodes nothing it has seen; a damaged, truncated or foreign
cache is ignored (encoded again), never used for wrong vectors and never fatal; two
processes saving at once leave an index whose vectors file matches it; the first
format (`.npz`) is read once and converted. The encoder here is `HashingEncoder`
(these tests are about the file, not about language)."""

from __future__ import annotations

import json
import multiprocessing

import numpy as np
import pytest

from extract_chat.language.encoder import CachedEncoder, HashingEncoder


class Counting(HashingEncoder):
    """HashingEncoder that counts the texts it was asked to encode."""

    name = "counting-test-encoder"

    def __init__(self):
        super().__init__()
        self.encoded: list[str] = []

    def encode(self, texts):
        self.encoded += list(texts)
        return super().encode(texts)


PHRASES = ["go up", "move left", "further from the cup", "slower near the bowl"]


def _saved(tmp_path, phrases=PHRASES) -> CachedEncoder:
    cache = CachedEncoder(Counting(), tmp_path)
    cache.encode_phrases(phrases)
    cache.save()
    return cache


def test_a_restart_encodes_nothing_it_has_seen_and_gets_the_same_vectors(tmp_path):
    first = _saved(tmp_path)
    again = CachedEncoder(Counting(), tmp_path)
    vectors = again.encode_phrases(PHRASES)
    assert again.encoder.encoded == []
    np.testing.assert_array_equal(vectors, first.encode_phrases(PHRASES))
    again.encode_phrases(["go down"])  # a new phrase is encoded, alone
    assert again.encoder.encoded == ["go down"]


def test_saving_again_keeps_one_vectors_file_named_by_the_index(tmp_path):
    cache = _saved(tmp_path)
    cache.encode_phrases(["go down"])
    cache.save()
    index = json.loads(cache.path.read_text())
    assert sorted(p.name for p in tmp_path.glob("*.npy")) == [index["vectors"]]
    assert index["texts"] == [*PHRASES, "go down"]


@pytest.mark.parametrize("damage", ["index_garbage", "index_wrong_rows", "vectors_missing",
                                    "vectors_truncated", "other_model", "path_escape"])
def test_a_damaged_cache_is_encoded_again_never_used(tmp_path, damage):
    cache = _saved(tmp_path)
    index = json.loads(cache.path.read_text())
    vectors_file = tmp_path / index["vectors"]
    if damage == "index_garbage":
        cache.path.write_text("{not json")
    elif damage == "index_wrong_rows":
        index["texts"] = index["texts"][:-1]
        cache.path.write_text(json.dumps(index))
    elif damage == "vectors_missing":
        vectors_file.unlink()
    elif damage == "vectors_truncated":
        vectors_file.write_bytes(vectors_file.read_bytes()[:100])
    elif damage == "other_model":
        index["model"] = "some-other-model"
        cache.path.write_text(json.dumps(index))
    elif damage == "path_escape":
        index["vectors"] = "../elsewhere.npy"
        cache.path.write_text(json.dumps(index))
    again = CachedEncoder(Counting(), tmp_path)
    again.encode_phrases(PHRASES)
    assert again.encoder.encoded == PHRASES


def test_the_first_format_is_read_once_and_converted(tmp_path):
    old = CachedEncoder(Counting(), tmp_path)
    vectors = old.encoder.encode(PHRASES)
    np.savez(tmp_path / "counting-test-encoder.npz", texts=np.array(PHRASES, dtype=str), vectors=vectors)
    converted = CachedEncoder(Counting(), tmp_path)
    np.testing.assert_array_equal(converted.encode_phrases(PHRASES), vectors)
    assert converted.encoder.encoded == []
    converted.save()
    assert not (tmp_path / "counting-test-encoder.npz").exists() and converted.path.exists()


def _save_many(folder: str, tag: str) -> None:
    for i in range(15):
        cache = CachedEncoder(Counting(), __import__("pathlib").Path(folder))
        cache.encode_phrases([f"{tag} phrase {i}", *PHRASES])
        cache.save()


def test_two_processes_saving_at_once_leave_a_consistent_cache(tmp_path):
    ctx = multiprocessing.get_context("spawn")
    workers = [ctx.Process(target=_save_many, args=(str(tmp_path), tag)) for tag in ("a", "b")]
    for w in workers:
        w.start()
    for w in workers:
        w.join(timeout=300)
        assert w.exitcode == 0
    cache = CachedEncoder(Counting(), tmp_path)
    assert cache._memory, "the cache that was left is readable"
    for text, vector in cache._memory.items():  # every row is the vector of its own text
        np.testing.assert_array_equal(vector, HashingEncoder().encode([text])[0])
