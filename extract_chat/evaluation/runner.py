"""Run the whole pipeline over LaTTe-style samples and score it the way the paper does.

Why it is built this way:
- Every sample goes through what a user's correction goes through: the matcher (its
  public API, so the policy under test is the one the app uses) and `apply_matches`.
  A sample that needs clarification applies nothing, so its output is its input: it is
  never correct, and it counts in the clarification rate.
- The utterances are matched in chunks of `CHUNK` with one model call per chunk; the
  paper's cartesian sweep and the DTW to the ground truth run once per chunk on the
  whole batch (`metrics.dtw_pairs`), which is what makes 10,000 samples take seconds.
- What a sample *means* (change type, direction, object) comes from its labels
  (`change_type`, `expected_features` of our generator). Files without labels (LaTTe's
  derived sample format) are read with the generator's phrase grammar
  (`intent_from_text`); a text outside that grammar is counted but not judged.
- Distances use the paper's radius 0.3 (our deformation's default), never the sample's
  `locality_factor`: the method under test does not know it.
- The swapped-axis guard: for cartesian samples we also score the same shift moved to
  another axis (`wrong_axis`) against the ground truth; our output must be closer.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from extract_chat.deformation.cartesian import sweep
from extract_chat.deformation.distance import DEFAULT_RADIUS
from extract_chat.errors import InfeasibleTrajectory, UserInputError
from extract_chat.evaluation import metrics
from extract_chat.features.generate import generate_features
from extract_chat.features.templates import TemplatePack
from extract_chat.pipeline import apply_matches
from extract_chat.scene import Scene, SceneObject, name_key

CHUNK = 512
"""Utterances per model call (and per batched sweep)."""
CHANGE_TYPES = ("dist", "cartesian", "speed")
GROUPS = ("overall", "paper_overall", "novel", "dist", "cartesian", "speed")
"""The summary's groups; `paper_overall` is dist + cartesian (the paper removed speed),
`novel` the samples whose text is not a template phrase of their own scene."""


# --- what a sample means --------------------------------------------------------------


@dataclass(frozen=True)
class Intent:
    """The correction a sample asks for, as our feature ids and the facts the judge needs.

    `sign` is +1 for further/faster (and for the cartesian direction, which is
    `direction`, a world unit vector), -1 for closer/slower. `source` says where the
    intent came from: "labels" (the file's) or "grammar" (read from the text).
    """

    change_type: str
    features: tuple[str, ...]
    sign: float = 1.0
    direction: np.ndarray | None = None
    obj: SceneObject | None = None
    source: str = "labels"


_CART_WORDS = {
    "left": "y_cart_decrease", "right": "y_cart_increase", "front": "x_cart_increase",
    "back": "x_cart_decrease", "top": "z_cart_increase", "upper part": "z_cart_increase",
    "bottom part": "z_cart_decrease", "bottom": "z_cart_decrease",
}
_CART_RE = re.compile(r"^(?:(?:stay on the|go to the)\s+)?(left|right|front|back|top|upper part|bottom part|bottom)$")
_DOWN_RE = re.compile(r"^(?:go|stay) down$")
_DIST_RE = re.compile(r"\b(closer to|further away from|smaller distance from|bigger distance from) the (?P<obj>.+)$")
_SPEED_RE = re.compile(r"\b(faster|slower|increase the speed|reduce the speed)\b")
_PLACE_RE = re.compile(
    r"\b(?:when passing close to|while passing next to|when passing near|nearby|"
    r"in the surrounding of|in the proximity of) the (?P<obj>.+)$"
)


def intent_from_text(text: str, scene: Scene) -> tuple[str, tuple[str, ...]] | None:
    """(change type, expected feature ids) of a text under the generator's grammar, or
    None when the text is outside it (or names no object of the scene)."""
    t = " ".join(text.lower().split())

    def named(raw: str) -> SceneObject | None:
        return scene.find_object(raw)

    m = _SPEED_RE.search(t)
    if m:
        change = "increase" if m.group(1) in ("faster", "increase the speed") else "decrease"
        place = _PLACE_RE.search(t)
        if place is None:
            return "speed", (f"speed_{change}",)
        obj = named(place.group("obj"))
        return None if obj is None else ("speed", (f"obj_speed_{change}:{obj.name}",))
    m = _DIST_RE.search(t)
    if m:
        obj = named(m.group("obj"))
        change = "increase" if m.group(1) in ("further away from", "bigger distance from") else "decrease"
        return None if obj is None else ("dist", (f"obj_distance_{change}:{obj.name}",))
    m = _CART_RE.match(t)
    if m:
        return "cartesian", (_CART_WORDS[m.group(1)],)
    if _DOWN_RE.match(t):
        return "cartesian", ("z_cart_decrease",)
    return None


def _split_id(feature_id: str) -> tuple[str, str | None]:
    template, _, obj = feature_id.partition(":")
    return template, (name_key(obj) if obj else None)


def intent_of(scene: Scene, pack: TemplatePack) -> Intent | None:
    """The sample's intent from its labels, else from its text; None if unknown."""
    source = scene.source or {}
    labels = source.get("expected_features")
    change_type = source.get("change_type")
    origin = "labels"
    if not labels or change_type not in CHANGE_TYPES:
        parsed = intent_from_text(scene.instruction or "", scene)
        if parsed is None:
            return None
        change_type, labels = parsed
        origin = "grammar"
    features = tuple(str(f) for f in labels)
    template_id, obj_key = _split_id(features[0])
    obj = None
    if obj_key is not None:
        obj = scene.find_object(obj_key)
        if obj is None:
            raise UserInputError(f"{scene.name}: expected feature {features[0]!r} names no object of the sample")
    template = pack.get(template_id)
    direction = None
    sign = 1.0
    if change_type == "cartesian":
        direction = scene.frame.direction(str(template.params["direction"]))
    else:
        sign = 1.0 if float(template.params.get("sign", 1)) >= 0 else -1.0
    return Intent(str(change_type), features, sign, direction, obj, origin)


def scene_phrases(scene: Scene, pack: TemplatePack) -> list[str]:
    """Every phrase of the scene's features, `{obj}` filled with its object names."""
    return [p for f in generate_features(scene, pack) for p in f.phrases]


def is_template_text(scene: Scene, pack: TemplatePack, phrases: Sequence[str] | None = None) -> bool:
    """Whether the sample's text (lower-cased) is one of our template phrases filled with
    its own object names: such a sample tests the copy, not the understanding."""
    text = " ".join((scene.instruction or "").lower().split())
    phrases = scene_phrases(scene, pack) if phrases is None else phrases
    return any(text == p.lower() for p in phrases)


class DedupingEncoder:
    """A `CachedEncoder` that embeds each distinct query once per call.

    Generated datasets repeat texts a lot (every cartesian sample is one of 26 phrases,
    and the matcher strips intensity words before encoding), so about half of 10,000
    utterances are duplicates; the model is the cost, so they are encoded once. Every
    other attribute (phrase cache, `save`, `name`) is the wrapped encoder's.
    """

    def __init__(self, inner) -> None:
        self.inner = inner

    def __getattr__(self, name: str):
        return getattr(self.inner, name)

    def encode_query(self, texts: Sequence[str]) -> np.ndarray:
        unique = list(dict.fromkeys(texts))
        if len(unique) == len(texts):
            return self.inner.encode_query(list(texts))
        vectors = self.inner.encode_query(unique)
        where = {t: i for i, t in enumerate(unique)}
        return vectors[[where[t] for t in texts]]


# --- reading datasets -----------------------------------------------------------------


def is_devset_file(path: Path) -> bool:
    """A language dev set file (JSON lines with "utterance" and "expect") rather than
    samples: peeks at the first non-empty line only."""
    import json

    if not path.is_file():
        return False
    try:
        with path.open(encoding="utf-8") as f:
            for line in f:
                if line.strip():
                    doc = json.loads(line)
                    return isinstance(doc, dict) and "utterance" in doc and "expect" in doc
    except (UnicodeDecodeError, ValueError, OSError):
        return False
    return False


def load_dataset(path: str | Path, limit: int | None = None) -> list[Scene]:
    """Samples from a generated file, a single sample file, or a folder of sample files
    (`*.json`, `*.jsonl`, sorted by name)."""
    from extract_chat.formats.scene_files import load_scenes

    path = Path(path)
    if limit is not None and limit <= 0:
        raise UserInputError(f"--limit must be a positive number of samples, got {limit}")
    if not path.exists():
        raise UserInputError(f"dataset {path} does not exist")
    files = sorted(p for p in path.iterdir() if p.suffix in (".json", ".jsonl")) if path.is_dir() else [path]
    if not files:
        raise UserInputError(f"folder {path} holds no .json or .jsonl sample files")
    scenes: list[Scene] = []
    for file in files:
        scenes.extend(load_scenes(file))
        if limit is not None and len(scenes) >= limit:
            break
    scenes = scenes[:limit] if limit is not None else scenes
    unusable = [s for s in scenes if s.source_format not in ("latte-generator", "latte-sample")]
    if unusable:
        raise UserInputError(
            f"{unusable[0].name}: eval needs LaTTe samples (generator or derived format), "
            f"got a {unusable[0].source_format} scene"
        )
    return scenes


# --- scoring --------------------------------------------------------------------------


@dataclass
class SampleResult:
    """One sample's outcome. `correct` is None when the sample has no known intent."""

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
    dtw: float | None = None
    dtw_input: float | None = None
    dtw_wrong_axis: float | None = None
    sweep_weight: float | None = None
    robot_feasible: bool | None = None

    def to_json(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


def as_rows4(traj) -> np.ndarray:
    """(N, 4) xyz + speed (zeros when the trajectory has none): LaTTe's DTW columns."""
    speed = np.zeros(len(traj)) if traj.speed is None else np.asarray(traj.speed, dtype=float)
    return np.column_stack([traj.positions, speed])


def wrong_axis(input_rows: np.ndarray, output_rows: np.ndarray) -> np.ndarray:
    """The same path change moved to another axis (x -> y -> z -> x): what a swapped
    axis in the cartesian deformation would have produced."""
    out = np.array(input_rows, dtype=float, copy=True)
    out[:, :3] += np.roll(output_rows[:, :3] - input_rows[:, :3], 1, axis=1)
    return out


def cartesian_candidates(input_rows: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Our cartesian deformation of the input for every sweep weight, speed kept: (K, N, 4)."""
    shifted = sweep(input_rows[:, :3], np.asarray(direction, dtype=float), metrics.SWEEP_WEIGHTS)
    speed = np.broadcast_to(input_rows[None, :, 3:], (shifted.shape[0], input_rows.shape[0], 1))
    return np.concatenate([shifted, speed], axis=2)


def sweep_weights(inputs: np.ndarray, outputs: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """The paper's sweep for many samples at once: for each, the weight w in -2.5..2.5
    whose cartesian deformation of the input along the intended direction best
    reproduces the output (DTW over xyz + speed). Correct when w > 0; 0 is wrong."""
    candidates = np.stack([cartesian_candidates(i, d) for i, d in zip(inputs, directions, strict=True)])
    return metrics.sweep_best_weights(candidates, np.asarray(outputs, dtype=float))


def judge_change(intent: Intent, inp: np.ndarray, out: np.ndarray) -> bool:
    """Whether a dist or speed output moved the way the intent says (rows (N, 4)):
    the closest distance to the object, or the mean speed (within the paper's radius of
    the object for a local change)."""
    if intent.change_type == "dist":
        return metrics.distance_correct(inp, out, intent.obj.position, intent.sign)
    mask = None
    if intent.obj is not None:
        mask = metrics.locality_mask(inp, intent.obj.position, DEFAULT_RADIUS)
    return metrics.speed_correct(inp[:, 3], out[:, 3], intent.sign, mask)


def _matched(expected: Sequence[str], got: Sequence[str]) -> bool:
    return [_split_id(e) for e in expected] == [_split_id(g) for g in got]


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
        out = {name: summarise(self.group(name), robot=self.robot is not None) for name in GROUPS}
        return out

    def worst(self, k: int) -> list[SampleResult]:
        """Wrong samples first, the furthest from the ground truth (or least confident)
        first among them."""
        def key(r: SampleResult):
            wrong = r.correct is False
            far = r.dtw if r.dtw is not None else -(r.confidence or 0.0)
            return (not wrong, -far)

        return sorted((r for r in self.rows if r.correct is not True), key=key)[:k]


def _mean(values: Iterable[float | None]) -> float | None:
    kept = [v for v in values if v is not None]
    return float(np.mean(kept)) if kept else None


def _rate(values: Iterable[bool | None]) -> float | None:
    kept = [bool(v) for v in values if v is not None]
    return float(np.mean(kept)) if kept else None


def summarise(rows: Sequence[SampleResult], *, robot: bool = False) -> dict:
    """n, accuracy (over judged samples), match_accuracy (where the intended features are
    known), clarification_rate, dtw (mean to the ground truth; None without one), and the
    references: dtw_input (copying the input) and, for cartesian, dtw_wrong_axis."""
    out = {
        "n": len(rows),
        "n_judged": sum(r.correct is not None for r in rows),
        "accuracy": _rate(r.correct for r in rows),
        "match_accuracy": _rate(r.matched for r in rows),
        "clarification_rate": _rate(r.asked for r in rows) if rows else None,
        "dtw": _mean(r.dtw for r in rows),
        "dtw_input": _mean(r.dtw_input for r in rows),
    }
    wrong = _mean(r.dtw_wrong_axis for r in rows)
    if wrong is not None:
        out["dtw_wrong_axis"] = wrong
    if robot:
        out["robot_feasible_rate"] = _rate(r.robot_feasible for r in rows)
    return out


def evaluate(
    scenes: Sequence[Scene],
    matcher,
    *,
    robot=None,
    progress: Callable[[int], object] | None = None,
) -> EvalReport:
    """Match, deform and judge every sample; see the module docstring for the rules.

    `robot` (a loaded `Robot`) adds the robot stage: a result it refuses keeps the
    previous trajectory, as in the app. `progress(k)` is called after each chunk.
    """
    start = time.perf_counter()
    rows: list[SampleResult] = []
    for lo in range(0, len(scenes), CHUNK):
        chunk = list(scenes[lo:lo + CHUNK])
        rows.extend(_evaluate_chunk(chunk, lo, matcher, robot))
        if progress is not None:
            progress(len(chunk))
    return EvalReport(rows, time.perf_counter() - start, robot=None if robot is None else robot.name)


def _evaluate_chunk(chunk: list[Scene], offset: int, matcher, robot) -> list[SampleResult]:
    # phrases of every scene of the chunk in one model call: the matcher would otherwise
    # encode each new scene's missing phrases separately (hundreds of small calls on a
    # cold cache); afterwards they are cache hits
    phrases = [scene_phrases(s, matcher.pack) for s in chunk]
    matcher.encoder.encode_phrases(list(dict.fromkeys(p for ps in phrases for p in ps)))
    results = matcher.match_many([s.instruction or "" for s in chunk], chunk)
    rows: list[SampleResult] = []
    inputs, outputs, intents = [], [], []
    for i, (scene, result) in enumerate(zip(chunk, results, strict=True)):
        intent = intent_of(scene, matcher.pack)
        trajectory = scene.trajectory
        feasible = None
        if not result.needs_clarification and result.features:
            applied = apply_matches(scene, trajectory, result.features).trajectory
            if robot is not None:
                from extract_chat.kinematics.plan import plan_trajectory

                try:
                    plan_trajectory(robot, scene, applied)
                    feasible = True
                except InfeasibleTrajectory:
                    feasible, applied = False, trajectory
            trajectory = applied
        inp, out = as_rows4(scene.trajectory), as_rows4(trajectory)
        got = tuple(f.feature.id for f in result.features) if not result.needs_clarification else ()
        row = SampleResult(
            index=offset + i,
            utterance=scene.instruction or "",
            change_type=None if intent is None else intent.change_type,
            expected=() if intent is None else intent.features,
            got=got,
            confidence=result.confidence,
            asked=bool(result.needs_clarification),
            reason=result.reason,
            matched=None if intent is None else (not result.needs_clarification and _matched(intent.features, got)),
            correct=None,
            novel=not is_template_text(scene, matcher.pack, phrases[i]),
            robot_feasible=feasible,
        )
        if intent is not None:
            if row.asked:
                row.correct = False
            elif intent.change_type != "cartesian":
                row.correct = judge_change(intent, inp, out)
        rows.append(row)
        inputs.append(inp)
        outputs.append(out)
        intents.append(intent)
    _sweep_chunk(rows, inputs, outputs, intents)
    _dtw_chunk(rows, chunk, inputs, outputs)
    return rows


def _sweep_chunk(rows, inputs, outputs, intents) -> None:
    """The paper's cartesian accuracy for the chunk's applied cartesian samples, batched."""
    todo = [i for i, (r, it) in enumerate(zip(rows, intents, strict=True))
            if it is not None and it.change_type == "cartesian" and not r.asked]
    if not todo:
        return
    weights = sweep_weights(np.stack([inputs[i] for i in todo]), np.stack([outputs[i] for i in todo]),
                            np.stack([intents[i].direction for i in todo]))
    for i, w in zip(todo, weights, strict=True):
        rows[i].sweep_weight = float(w)
        rows[i].correct = bool(w > 0)  # w = 0: no direction, wrong


def _dtw_chunk(rows, chunk, inputs, outputs) -> None:
    """DTW of our output (and of the plain input) to the ground truth, where there is one;
    for cartesian samples also of the wrong-axis variant."""
    have = [i for i, s in enumerate(chunk) if (s.source or {}).get("output_traj") is not None]
    if not have:
        return
    truth = np.stack([np.asarray(chunk[i].source["output_traj"], dtype=float) for i in have])
    if truth.shape[2] < 4:
        truth = np.concatenate([truth, np.zeros((*truth.shape[:2], 4 - truth.shape[2]))], axis=2)
    ours = np.stack([outputs[i] for i in have])
    plain = np.stack([inputs[i] for i in have])
    d_ours = metrics.dtw_pairs(ours, truth[:, :, :4])
    d_plain = metrics.dtw_pairs(plain, truth[:, :, :4])
    for k, i in enumerate(have):
        rows[i].dtw, rows[i].dtw_input = float(d_ours[k]), float(d_plain[k])
    cart = [k for k, i in enumerate(have) if rows[i].change_type == "cartesian"]
    if cart:
        swapped = np.stack([wrong_axis(plain[k], ours[k]) for k in cart])
        d_wrong = metrics.dtw_pairs(swapped, truth[cart, :, :4])
        for k, d in zip(cart, d_wrong, strict=True):
            rows[have[k]].dtw_wrong_axis = float(d)
