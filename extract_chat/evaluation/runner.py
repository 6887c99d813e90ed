"""Run the whole pipeline over LaTTe-style samples: match, deform, then judge and score.

Why it is built this way:
- Every sample goes through what a user's correction goes through: the matcher (its
  public API, so the policy under test is the one the app uses) and `apply_matches`.
  A sample that needs clarification applies nothing, so its output is its input: the
  judge never counts that as right, and it counts in the clarification rate.
- Whether the output is right is the judge's call (`judge.py`), which reads the change
  off the sample's ground truth; the labels (`grammar.py`) are used only for the
  feature-matching accuracy. DTW figures come from `scoring.py`, the summary from
  `report.py`; this module only runs the pipeline and fills the rows.
- The utterances are matched in chunks of `CHUNK` with one model call per chunk, and the
  DTW figures run once per chunk on the whole batch, which is what makes 10,000 samples
  take seconds.
- The method under test sees only what a user would give it (the text, the objects, the
  input path); the sample's `locality_factor` and ground truth are for the judge.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence

import numpy as np

from extract_chat.errors import InfeasibleTrajectory, UserInputError
from extract_chat.evaluation import judge, scoring
from extract_chat.evaluation.grammar import (
    intent_of,
    is_template_text,
    same_features,
    scene_phrases,
)
from extract_chat.evaluation.report import EvalReport, SampleResult
from extract_chat.pipeline import apply_matches
from extract_chat.scene import Scene

CHUNK = 512
"""Utterances per model call (and per batched DTW)."""


def evaluate(
    scenes: Sequence[Scene],
    matcher,
    *,
    robot=None,
    progress: Callable[[int], object] | None = None,
) -> EvalReport:
    """Match, deform, judge and score every sample; see the module docstring.

    `robot` (a loaded `Robot`) adds the robot stage: a result it refuses keeps the
    previous trajectory, as in the app. `progress(k)` is called after each chunk.
    """
    start = time.perf_counter()
    truths = [_truth_of(s) for s in scenes]  # a malformed ground truth fails before any work
    rows: list[SampleResult] = []
    for lo in range(0, len(scenes), CHUNK):
        chunk = list(scenes[lo:lo + CHUNK])
        rows.extend(_evaluate_chunk(chunk, truths[lo:lo + CHUNK], lo, matcher, robot))
        if progress is not None:
            progress(len(chunk))
    return EvalReport(rows, time.perf_counter() - start, robot=None if robot is None else robot.name)


def _truth_of(scene: Scene) -> judge.GroundTruth | str:
    """The sample's ground truth (or why it has none); a malformed one is a user error."""
    try:
        return judge.truth_of(scene.source, scene.instruction or "")
    except ValueError as err:
        raise UserInputError(f"{scene.name}: {err}") from None


def _apply(scene: Scene, result, robot):
    """Our output for one match result (the input when it asked), and whether the robot
    stage accepted it (None without a robot)."""
    trajectory = scene.trajectory
    if result.needs_clarification or not result.features:
        return trajectory, None
    applied = apply_matches(scene, trajectory, result.features).trajectory
    if robot is None:
        return applied, None
    from extract_chat.kinematics.plan import plan_trajectory

    try:
        plan_trajectory(robot, scene, applied)
    except InfeasibleTrajectory:
        return trajectory, False
    return applied, True


def _evaluate_chunk(chunk: list[Scene], chunk_truths: list, offset: int, matcher, robot) -> list[SampleResult]:
    # phrases of every scene of the chunk in one model call: the matcher would otherwise
    # encode each new scene's missing phrases separately (hundreds of small calls on a
    # cold cache); afterwards they are cache hits
    phrases = [scene_phrases(s, matcher.pack) for s in chunk]
    matcher.encoder.encode_phrases(list(dict.fromkeys(p for ps in phrases for p in ps)))
    results = matcher.match_many([s.instruction or "" for s in chunk], chunk)
    rows: list[SampleResult] = []
    truths: list[judge.GroundTruth | None] = []
    outputs: list[np.ndarray] = []
    for i, (scene, result) in enumerate(zip(chunk, results, strict=True)):
        intent = intent_of(scene)
        trajectory, feasible = _apply(scene, result, robot)
        ours = scoring.as_rows4(trajectory)
        asked = bool(result.needs_clarification)
        got = () if asked else tuple(f.feature.id for f in result.features)
        truth = chunk_truths[i]
        verdict = judge.judge(truth, ours) if isinstance(truth, judge.GroundTruth) else judge.Verdict(None, unjudged=truth)
        change_type = truth.change_type if isinstance(truth, judge.GroundTruth) else None
        if change_type is None and intent is not None:
            change_type = intent.change_type
        rows.append(SampleResult(
            index=offset + i,
            utterance=scene.instruction or "",
            change_type=change_type,
            expected=() if intent is None else intent.features,
            got=got,
            confidence=result.confidence,
            asked=asked,
            reason=result.reason,
            matched=None if intent is None else (not asked and same_features(intent.features, got)),
            correct=verdict.correct,
            novel=not is_template_text(scene, matcher.pack, phrases[i]),
            unjudged=verdict.unjudged,
            component=verdict.component,
            truth_change=verdict.truth,
            our_change=verdict.ours,
            size_ratio=verdict.size_ratio,
            robot_feasible=feasible,
        ))
        truths.append(truth if isinstance(truth, judge.GroundTruth) else None)
        outputs.append(ours)
    _dtw_chunk(rows, truths, outputs)
    return rows


def _dtw_chunk(rows: list[SampleResult], truths: list, outputs: list[np.ndarray]) -> None:
    """The DTW figures of the chunk's samples that have a ground truth of our length."""
    have = [i for i, t in enumerate(truths) if t is not None and t.output_rows.shape == outputs[i].shape]
    if not have:
        return
    figures = scoring.dtw_figures(
        np.stack([truths[i].input_rows for i in have]),
        np.stack([outputs[i] for i in have]),
        np.stack([truths[i].output_rows for i in have]),
        np.array([truths[i].change_type == "cartesian" for i in have]),
    )
    for k, i in enumerate(have):
        for key, values in figures.items():
            value = float(values[k])
            setattr(rows[i], key, None if np.isnan(value) else value)
