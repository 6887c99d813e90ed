"""Compiled regular expressions built from scene words (object names), kept in one cache.

Why: the policy builds a pattern per object name ("\\bwater[\\s-]+jugs?\\b") on every line.
`re` keeps only its last 512 patterns, so a run over thousands of LaTTe samples, each
with its own names, compiled them again and again: a fifth of `correct --each`'s time.
"""

from __future__ import annotations

import re
from functools import lru_cache


@lru_cache(maxsize=16384)
def compiled(pattern: str, flags: int = 0) -> re.Pattern:
    """`re.compile(pattern, flags)`, remembered (16,384 patterns: a few MB at most)."""
    return re.compile(pattern, flags)
