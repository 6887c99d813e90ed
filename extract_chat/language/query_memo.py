"""An encoder whose query embeddings are remembered for as long as it lives.

`CachedEncoder` keeps template phrases (in memory and on disk) but never keeps what a
person typed: user text stays out of the cache folder. A run over many samples
(`correct --each`) or a timing loop (`bench`'s decision time) asks for the same texts
again and again across calls, so it wraps the shared encoder in this memo for the run;
nothing is written anywhere, and the memo goes when the run ends.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class QueryMemo:
    """The wrapped encoder, with `encode_query` answered from memory for texts seen before
    (each new text is encoded once, in one call per batch). Every other attribute (the
    phrase cache, `save`, `name`) is the wrapped encoder's."""

    def __init__(self, inner) -> None:
        self.inner = inner
        self._memo: dict[str, np.ndarray] = {}

    def __getattr__(self, name: str):
        return getattr(self.inner, name)

    def encode_query(self, texts: Sequence[str]) -> np.ndarray:
        if not texts:
            return self.inner.encode_query([])
        missing = [t for t in dict.fromkeys(texts) if t not in self._memo]
        if missing:
            self._memo.update(zip(missing, self.inner.encode_query(missing), strict=True))
        return np.stack([self._memo[t] for t in texts])
