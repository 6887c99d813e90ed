"""A second reader of a line, learned from the tuning data: which single change it asks for.

Why: on eleven rounds of blind sets the hand-written rules reached 88-89% of in-scope lines and
asked about most of the rest, and each round's new rules bought about nothing on the next fresh
set. The tuning files now hold ~8,900 labelled lines, enough for a plain linear model over word
and letter n-grams to read a one-change line right 94% of the time on a set it never saw (set 11
and its validation set, held out: `python -m extract_chat.evaluation.train_reader --hold-out ...`).
It is used only as a second opinion where the rules ask (`language.second_reading`), never to
overrule a rule that acted, and never where the rules found something it cannot judge.

The model: tf-idf over letter 2-5-grams inside words and word 1-3-grams of the line (typos mended,
scene objects masked), then a multinomial logistic regression over 15 labels: the 12 feature kinds
("z_cart_decrease", "obj_speed_increase", ...), "MULTI" (several changes), "NO_unsupp" (a request
the features cannot express) and "NO_clarify" (no change asked). Trained by
`extract_chat.evaluation.train_reader` (scikit-learn); read here with numpy only, because importing
scikit-learn's text module takes ~2 s, longer than the whole assistant's start.
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from extract_chat.language.typos import correct_typos

READER_FILE = Path(__file__).resolve().parent.parent / "data" / "reader.npz"
CHAR_SIZES = (2, 3, 4, 5)
WORD_SIZES = (1, 2, 3)
_WORD = re.compile(r"[a-z']+")


def reader_text(utterance: str, object_names: Iterable[str]) -> str:
    """The line as the reader sees it: typos mended, lower case, each scene object's name
    (longest first) replaced by "the thing", so "closer to the cup" and "closer to the
    metronome" are one line to it and no object name carries a direction ("the the thing" after
    an article is kept: "thing" alone was tried and moved one more must-not line of set 11's
    validation set)."""
    text, _ = correct_typos(utterance, list(object_names))
    text = text.lower()
    for name in sorted(object_names, key=len, reverse=True):
        text = text.replace(name.lower(), "the thing")
    return text


def char_terms(text: str) -> list[str]:
    """Letter 2-5-grams of each word padded with spaces, "c:"-prefixed: they carry typos and
    word parts ("hihg" still shares " hi" and "gh " with "high")."""
    terms: list[str] = []
    for word in text.split():
        padded = f" {word} "
        for n in CHAR_SIZES:
            terms.extend("c:" + padded[i:i + n] for i in range(len(padded) - n + 1))
    return terms


def word_terms(text: str) -> list[str]:
    """Word 1-3-grams, "w:"-prefixed: they carry negation and idiom ("not so", "pick it up")."""
    words = _WORD.findall(text)
    return ["w:" + " ".join(words[i:i + n]) for n in WORD_SIZES for i in range(len(words) - n + 1)]


BLOCKS = (char_terms, word_terms)
"""Each block is tf-idf'd and L2-normalised on its own, then the two are put side by side (a
long line's many letter n-grams would otherwise drown its few word n-grams). The training
command hands these very functions to scikit-learn, so training and reading cannot drift."""


@dataclass(frozen=True)
class Reading:
    label: str
    probability: float
    evidence: tuple[str, ...]
    """The word n-grams that weighed most for the label, for the note ("speed it up")."""


class LearnedReader:
    """The trained weights: vocabulary, idf, coefficients (labels x terms), intercepts."""

    def __init__(self, terms: Sequence[str], idf: np.ndarray, coef: np.ndarray, intercept: np.ndarray,
                 labels: Sequence[str], trained_on: int, data_hash: str):
        self.index = {t: i for i, t in enumerate(terms)}
        self.terms = list(terms)
        self.idf = np.asarray(idf, dtype=np.float64)
        self.coef = np.asarray(coef, dtype=np.float64)
        self.intercept = np.asarray(intercept, dtype=np.float64)
        self.labels = list(labels)
        self.trained_on = int(trained_on)
        self.data_hash = data_hash

    @classmethod
    def load(cls, path: Path = READER_FILE) -> LearnedReader:
        with np.load(path, allow_pickle=False) as z:
            return cls(z["terms"].tolist(), z["idf"], z["coef"], z["intercept"], z["labels"].tolist(),
                       int(z["trained_on"]), str(z["data_hash"]))

    def vector(self, text: str) -> tuple[np.ndarray, np.ndarray]:
        """(term indices, values): per block, sublinear tf x idf, L2-normalised, as
        scikit-learn's TfidfVectorizer(sublinear_tf=True) computes it (tests compare the two)."""
        indices, values = [], []
        for block in BLOCKS:
            counts = Counter(i for i in (self.index.get(t) for t in block(text)) if i is not None)
            if not counts:
                continue
            idx = np.fromiter(counts, dtype=int, count=len(counts))
            v = np.array([1.0 + math.log(counts[i]) for i in idx]) * self.idf[idx]
            indices.append(idx)
            values.append(v / np.linalg.norm(v))
        if not indices:
            return np.zeros(0, dtype=int), np.zeros(0)
        return np.concatenate(indices), np.concatenate(values)

    def _softmax(self, idx: np.ndarray, values: np.ndarray) -> np.ndarray:
        scores = self.intercept + self.coef[:, idx] @ values
        scores = np.exp(scores - scores.max())
        return scores / scores.sum()

    def read(self, utterance: str, object_names: Iterable[str]) -> Reading:
        idx, values = self.vector(reader_text(utterance, list(object_names)))
        p = self._softmax(idx, values)
        best = int(p.argmax())
        weight = self.coef[best, idx] * values
        words = [(w, self.terms[i][2:]) for w, i in zip(weight, idx, strict=True) if self.terms[i].startswith("w:") and w > 0]
        evidence = tuple(t for _, t in sorted(words, reverse=True)[:3])
        return Reading(self.labels[best], float(p[best]), evidence)


@lru_cache(maxsize=1)
def shipped_reader() -> LearnedReader:
    """The reader trained on the shipped tuning files (loaded once, ~20 ms)."""
    return LearnedReader.load()
