"""`QueryMemo`: the one run-long memo of query embeddings (`correct --each`, the bench)."""

from __future__ import annotations

import numpy as np

from extract_chat.language.encoder import CachedEncoder, HashingEncoder
from extract_chat.language.query_memo import QueryMemo


class _Counting(HashingEncoder):
    def __init__(self) -> None:
        super().__init__()
        self.seen: list[list[str]] = []

    def encode(self, texts):
        self.seen.append(list(texts))
        return super().encode(texts)


def test_each_text_is_encoded_once_across_calls_and_rows_keep_their_order():
    model = _Counting()
    memo = QueryMemo(CachedEncoder(model, persist=False))
    first = memo.encode_query(["go up", "left", "go up"])
    second = memo.encode_query(["left", "slower", "go up"])
    assert model.seen == [["go up", "left"], ["slower"]]
    expected = HashingEncoder()
    assert np.allclose(first, expected.encode(["go up", "left", "go up"]))
    assert np.allclose(second, expected.encode(["left", "slower", "go up"]))


def test_everything_else_is_the_wrapped_encoders():
    inner = CachedEncoder(_Counting(), persist=False)
    memo = QueryMemo(inner)
    assert memo.name == inner.name and memo.save == inner.save
    assert np.allclose(memo.encode_phrases(["move up"]), inner.encode_phrases(["move up"]))
    assert memo.encode_query([]).shape[0] == 0
