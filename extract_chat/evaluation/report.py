"""One row per sample and the per-group summary of an evaluation run.

Why it is built this way:
- A row keeps every fact the summary and the worst-cases list need (the judge's
  verdict with both changes, the match, the DTW figures), so the summary is a pure
  reduction and `--json` can print it as it is.
- `accuracy` counts only judged samples (the judge says which it could not judge and
  why; those reasons are counted per group in `unjudged`). `size_ratio` is the median,
  over the samples judged right, of our change over the ground truth's on its dominant
  component: 1 is the ground truth's size.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

GROUPS = ("overall", "paper_overall", "novel", "dist", "cartesian", "speed")
"""The summary's groups; `paper_overall` is dist + cartesian (the paper removed speed),
`novel` the samples whose text is not a template phrase of their own scene."""


@dataclass
class SampleResult:
    """One sample's outcome. `correct` is None when the judge could not judge it
    (`unjudged` says why); `matched` is None when the text's intent is unknown."""

    index: int
    utterance: str
    change_type: str | None
    expected: tuple[str, ...]
    got: tuple[str, ...]
    confidence: float | None
    asked: bool
    reason: str | None
    matched: bool | None
    correct: bool | None
    novel: bool
    unjudged: str | None = None
    component: str | None = None
    truth_change: float | None = None
    our_change: float | None = None
    size_ratio: float | None = None
    dtw: float | None = None
    dtw_input: float | None = None
    dtw_wrong_axis: float | None = None
    best_w: float | None = None
    dtw_best_w: float | None = None
    robot_feasible: bool | None = None

    def to_json(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


def _mean(values: Iterable[float | None]) -> float | None:
    kept = [v for v in values if v is not None]
    return float(np.mean(kept)) if kept else None


def _median(values: Iterable[float | None]) -> float | None:
    kept = [v for v in values if v is not None]
    return float(np.median(kept)) if kept else None


def _rate(values: Iterable[bool | None]) -> float | None:
    kept = [bool(v) for v in values if v is not None]
    return float(np.mean(kept)) if kept else None


def summarise(rows: Sequence[SampleResult], *, robot: bool = False) -> dict:
    """n, n_judged, accuracy (over judged samples), size_ratio, unjudged (reason ->
    count), match_accuracy (where the intended features are known), clarification_rate,
    dtw (mean to the ground truth; None without one) and its references dtw_input
    (copying the input) and, for cartesian samples, dtw_wrong_axis and dtw_best_w."""
    out = {
        "n": len(rows),
        "n_judged": sum(r.correct is not None for r in rows),
        "accuracy": _rate(r.correct for r in rows),
        "size_ratio": _median(r.size_ratio for r in rows if r.correct),
        "unjudged": dict(Counter(r.unjudged for r in rows if r.correct is None and r.unjudged)),
        "match_accuracy": _rate(r.matched for r in rows),
        "clarification_rate": _rate(r.asked for r in rows) if rows else None,
        "dtw": _mean(r.dtw for r in rows),
        "dtw_input": _mean(r.dtw_input for r in rows),
    }
    for key in ("dtw_wrong_axis", "dtw_best_w"):
        value = _mean(getattr(r, key) for r in rows)
        if value is not None:
            out[key] = value
    if robot:
        out["robot_feasible_rate"] = _rate(r.robot_feasible for r in rows)
    return out


@dataclass
class EvalReport:
    rows: list[SampleResult]
    seconds: float
    robot: str | None = None
    meta: dict = field(default_factory=dict)

    def group(self, name: str) -> list[SampleResult]:
        if name == "overall":
            return self.rows
        if name == "paper_overall":
            return [r for r in self.rows if r.change_type in ("dist", "cartesian")]
        if name == "novel":
            return [r for r in self.rows if r.novel]
        return [r for r in self.rows if r.change_type == name]

    def summary(self) -> dict:
        return {name: summarise(self.group(name), robot=self.robot is not None) for name in GROUPS}

    def worst(self, k: int) -> list[SampleResult]:
        """Wrong samples first, the furthest from the ground truth (or least confident)
        first among them."""
        def key(r: SampleResult):
            wrong = r.correct is False
            far = r.dtw if r.dtw is not None else -(r.confidence or 0.0)
            return (not wrong, -far)

        return sorted((r for r in self.rows if r.correct is not True), key=key)[:k]
