"""Match a correction to the scene's features, and decide whether to act or to ask.

The paper's Eq. 4: the confidence of a feature is the highest cosine similarity between
the correction and any phrase of its textual description; the chosen feature is the
most confident. The whole decision policy lives here, so `match`, `correct`, `eval` and
the dialogue always decide alike:
- confidence <= threshold (0.6, the paper's): nothing is applied, a question is asked;
- the best two are opposites (further/closer, up/down) within `opposite_margin`: ask,
  because moving the wrong way is the worst failure.

Cost: phrase embeddings come from the `CachedEncoder`, so a correction costs one model
call (the utterance); a scene's phrase matrix is built once per (pack, objects).
"""

from __future__ import annotations

import threading
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.features.generate import generate_features
from extract_chat.features.model import Feature, fill_object
from extract_chat.features.templates import TemplatePack
from extract_chat.language.encoder import CachedEncoder
from extract_chat.language.intensity import parse_modifiers, strip_modifiers
from extract_chat.scene import Scene

MAX_UTTERANCE_CHARS = 1000
DEFAULT_THRESHOLD = 0.6
DEFAULT_OPPOSITE_MARGIN = 0.02
MIN_CANDIDATES = 5


def clean_utterance(text: str) -> str:
    """Normalise what was typed; empty, over-long or non-text input is a user error."""
    if not isinstance(text, str):
        raise UserInputError("a correction must be text")
    text = unicodedata.normalize("NFKC", text)
    text = "".join(" " if unicodedata.category(c).startswith("C") else c for c in text)
    text = " ".join(text.split())
    if not text:
        raise UserInputError("the correction is empty; say how the motion should change, e.g. 'go a bit lower'")
    if len(text) > MAX_UTTERANCE_CHARS:
        raise UserInputError(
            f"the correction is {len(text)} characters long; keep it under {MAX_UTTERANCE_CHARS}"
        )
    return text


@dataclass(frozen=True)
class Candidate:
    feature: Feature
    score: float
    phrase: str

    def to_json(self) -> dict:
        return {"id": self.feature.id, "score": round(float(self.score), 4), "phrase": self.phrase}


@dataclass(frozen=True)
class FeatureMatch:
    """A feature chosen for (part of) an utterance, with how much to apply it."""

    feature: Feature
    confidence: float
    phrase: str
    intensity: float = 1.0
    amount: float | None = None
    """Explicit magnitude in scene units ("5 cm" -> 0.05), overriding intensity."""
    text: str = ""
    """The part of the utterance this feature came from."""

    def to_json(self) -> dict:
        return {
            "id": self.feature.id,
            "template": self.feature.template.id,
            "object": None if self.feature.object is None else self.feature.object.name,
            "intensity": self.intensity,
            "amount": self.amount,
            "confidence": round(float(self.confidence), 4),
            "phrase": self.phrase,
        }


@dataclass(frozen=True)
class MatchResult:
    utterance: str
    features: tuple[FeatureMatch, ...]
    candidates: tuple[Candidate, ...]
    needs_clarification: bool = False
    question: str | None = None
    reason: str | None = None
    """Why it asks: "low_confidence", "opposites", "out_of_scope"; None when it acts."""
    out_of_scope: bool = False
    notes: tuple[str, ...] = field(default=())

    @property
    def best(self) -> Candidate | None:
        return self.candidates[0] if self.candidates else None

    @property
    def confidence(self) -> float | None:
        return None if self.best is None else float(self.best.score)

    def to_json(self) -> dict:
        best = self.best
        return {
            "utterance": self.utterance,
            "features": [f.to_json() for f in self.features],
            "confidence": None if best is None else round(float(best.score), 4),
            "phrase": None if best is None else best.phrase,
            "candidates": [c.to_json() for c in self.candidates],
            "needs_clarification": self.needs_clarification,
            "question": self.question,
            "reason": self.reason,
            "out_of_scope": self.out_of_scope,
        }

    def explain(self) -> str:
        """One paragraph: what was chosen and why, and what came next."""
        if not self.candidates:
            return "no features in this scene"
        lines = []
        for f in self.features:
            how = f"intensity {f.intensity:g}" if f.amount is None else f"amount {f.amount:g}"
            lines.append(f"{f.feature.id}: matched {f.phrase!r} at {f.confidence:.2f} ({how})")
        if self.needs_clarification:
            lines.append(f"asking: {self.reason.replace('_', ' ') if self.reason else 'unsure'}")
        others = ", ".join(f"{c.feature.id} {c.score:.2f}" for c in self.candidates[len(self.features) or 1:][:4])
        if others:
            lines.append(f"next: {others}")
        return "; ".join(lines)


@dataclass(frozen=True)
class SceneIndex:
    """The scene's features and their phrases as one embedding matrix."""

    features: tuple[Feature, ...]
    phrases: tuple[str, ...]
    vectors: np.ndarray
    """(P, d) unit embeddings, rows grouped by feature."""
    starts: np.ndarray
    """Index of each feature's first row (for np.maximum.reduceat)."""

    def scores(self, queries: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Q, F) confidence per feature and (Q, F) row of the best phrase."""
        sims = queries @ self.vectors.T
        best = np.maximum.reduceat(sims, self.starts, axis=1)
        counts = np.diff(np.append(self.starts, len(self.phrases)))
        # the row of each feature's best phrase
        rows = np.empty_like(best, dtype=int)
        for j, (s, c) in enumerate(zip(self.starts, counts, strict=True)):
            rows[:, j] = s + np.argmax(sims[:, s:s + c], axis=1)
        return best, rows


class Matcher:
    """Scores utterances against a scene's features and applies the decision policy."""

    def __init__(
        self,
        encoder: CachedEncoder,
        pack: TemplatePack,
        *,
        threshold: float = DEFAULT_THRESHOLD,
        opposite_margin: float = DEFAULT_OPPOSITE_MARGIN,
    ):
        self.encoder = encoder
        self.pack = pack
        self.threshold = threshold
        self.opposite_margin = opposite_margin
        self._indexes: dict[tuple, SceneIndex] = {}
        self._lock = threading.Lock()

    def with_pack(self, pack: TemplatePack) -> Matcher:
        """The same policy and caches over another (e.g. freshly learned) pack."""
        m = Matcher(self.encoder, pack, threshold=self.threshold, opposite_margin=self.opposite_margin)
        return m

    # --- the scene's phrase matrix ---------------------------------------------------

    def index(self, scene: Scene) -> SceneIndex:
        key = (self.pack.version, tuple(o.name for o in scene.objects))
        with self._lock:
            cached = self._indexes.get(key)
        if cached is not None:
            return cached
        features = generate_features(scene, self.pack)
        phrases: list[str] = []
        starts: list[int] = []
        for f in features:
            starts.append(len(phrases))
            phrases.extend(f.phrases)
        vectors = self.encoder.encode_phrases(phrases)
        idx = SceneIndex(tuple(features), tuple(phrases), vectors, np.asarray(starts, dtype=int))
        with self._lock:
            if len(self._indexes) > 512:
                self._indexes.clear()
            self._indexes[key] = idx
        return idx

    # --- matching --------------------------------------------------------------------

    def match(self, utterance: str, scene: Scene) -> MatchResult:
        return self.match_many([utterance], [scene])[0]

    def match_many(self, utterances: Sequence[str], scenes: Sequence[Scene] | Scene) -> list[MatchResult]:
        """Match many utterances with ONE model call (scenes: one per utterance, or one)."""
        if isinstance(scenes, Scene):
            scenes = [scenes] * len(utterances)
        texts = [clean_utterance(u) for u in utterances]
        queries = self.encoder.encode_query([strip_modifiers(t) for t in texts]) if texts else []
        results = []
        for text, query, scene in zip(texts, queries, scenes, strict=True):
            results.append(self._decide(text, query[None, :], scene))
        return results

    def _decide(self, text: str, query: np.ndarray, scene: Scene) -> MatchResult:
        index = self.index(scene)
        if not index.features:
            return MatchResult(text, (), (), True, "This task has no features for this scene.", "no_features")
        best, rows = index.scores(query)
        order = np.argsort(-best[0], kind="stable")
        candidates = tuple(
            Candidate(index.features[j], float(best[0, j]), index.phrases[rows[0, j]]) for j in order
        )
        top = candidates[0]
        mods = parse_modifiers(text)
        if top.score <= self.threshold:
            return self._ask(text, candidates, "low_confidence", scene)
        if len(candidates) > 1:
            second = candidates[1]
            if (
                top.feature.opposite_id == second.feature.id
                and top.score - second.score < self.opposite_margin
            ):
                return self._ask(text, candidates, "opposites", scene)
        chosen = FeatureMatch(
            feature=top.feature,
            confidence=top.score,
            phrase=top.phrase,
            intensity=mods.intensity,
            amount=mods.amount_m,
            text=text,
        )
        return MatchResult(text, (chosen,), candidates)

    def _ask(self, text: str, candidates: tuple[Candidate, ...], reason: str, scene: Scene) -> MatchResult:
        options = clarification_options(candidates, reason)
        listed = ", ".join(f"{i}) {describe(c.feature)}" for i, c in enumerate(options, 1))
        if reason == "opposites":
            question = f"Those two read almost alike to me. Did you mean {listed}?"
        else:
            question = f"I'm not sure what you mean. Did you mean {listed}?"
        return MatchResult(text, (), candidates, True, question, reason)


def clarification_options(candidates: Sequence[Candidate], reason: str, n: int = 3) -> list[Candidate]:
    """The options a question offers: the opposite pair, or the top n distinct features."""
    if reason == "opposites":
        return list(candidates[:2])
    return list(candidates[:n])


def describe(feature: Feature) -> str:
    """The feature in words a person would use ("keep further away from the bowl")."""
    text = feature.template.description or feature.template.id.replace("_", " ")
    if feature.object is not None:
        return fill_object(text.replace("{obj}", "the {obj}"), feature.object.name)
    return text
