"""speed8's shortcuts compute exactly what the plain code computed, bit for bit.

- `distance._offsets_and_distances` is `np.linalg.norm(positions - center, axis=1)`'s own
  arithmetic; `path_distance` keeps `np.clip`'s value; `start_ramp` is made once per length.
- `SceneIndex.scores` (the phrase layout worked out once per index) picks the same best
  phrase as a plain argmax per feature, ties included.
- `unsupported.kind_modified_names` skips a name the line does not spell: then neither of
  the name's patterns matches (held on every tuning line against many names).
Decisions and deformations were also dumped before and after on every tuning line and 2,000
generated samples (identical); these tests keep the shortcuts honest after later edits.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from extract_chat.deformation import distance, profiles
from extract_chat.features.generate import generate_features
from extract_chat.features.templates import load_pack
from extract_chat.language import unsupported
from extract_chat.language.matcher import SceneIndex, _candidates
from extract_chat.scene import Scene, SceneObject, Trajectory

DATA = Path(__file__).resolve().parents[2] / "extract_chat" / "data"


def _random_paths(seed: int = 0):
    rng = np.random.default_rng(seed)
    for n in (2, 3, 5, 40, 200):
        for scale in (1e-4, 0.3, 5.0):
            positions = rng.normal(size=(n, 3)) * scale
            center = rng.normal(size=3) * scale
            yield positions, center
            repeated = positions.copy()
            repeated[1:3] = repeated[0]  # zero-length segments
            yield repeated, center
            yield positions, positions[n // 2].copy()  # a waypoint at the centre: distance 0


def test_distances_are_numpys_norm_bit_for_bit():
    for positions, center in _random_paths():
        offsets, d = distance._offsets_and_distances(positions, center)
        np.testing.assert_array_equal(offsets, positions - center[None, :])
        assert d.tobytes() == np.linalg.norm(positions - center[None, :], axis=1).tobytes()
        assert distance.closest_distance(positions, center) == float(
            np.min(np.linalg.norm(positions - center[None, :], axis=1)))


def _plain_path_distance(positions: np.ndarray, center: np.ndarray) -> float:
    a, b = positions[:-1], positions[1:]
    ab = b - a
    t = np.einsum("ij,ij->i", center[None, :] - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    foot = a + np.clip(t, 0.0, 1.0)[:, None] * ab
    return float(np.min(np.linalg.norm(foot - center[None, :], axis=1)))


def test_path_distance_is_the_plain_formula_bit_for_bit():
    for positions, center in _random_paths(1):
        assert distance.path_distance(positions, center) == _plain_path_distance(positions, center)
    # the centre on a segment's line before its start and after its end (t < 0, t > 1), and on it
    line = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    for x in (-1.0, -0.0, 0.0, 0.5, 1.0, 3.0):
        center = np.array([x, 0.25, -0.0])
        assert distance.path_distance(line, center) == _plain_path_distance(line, center)


def test_the_start_ramp_is_made_once_per_length_and_cannot_be_changed():
    for n in (2, 3, 4, 5, 6, 40, 200):
        ramp = profiles.start_ramp(n)
        k = max(1, min(profiles.START_RAMP_WAYPOINTS, n - 1))
        assert ramp.tobytes() == profiles.smoothstep(np.arange(n) / k).tobytes()
        assert profiles.start_ramp(n) is ramp
        with pytest.raises(ValueError):
            ramp[0] = 1.0


def _plain_rows(index: SceneIndex, query: np.ndarray) -> np.ndarray:
    sims = query @ index.vectors.T
    counts = np.diff(np.append(index.starts, len(index.phrases)))
    return np.array([[s + int(np.argmax(sims[q, s:s + c])) for s, c in zip(index.starts, counts, strict=True)]
                     for q in range(len(query))])


def test_scene_index_scores_pick_the_plain_argmax_ties_included():
    scene = Scene(objects=(SceneObject("cup", np.array([0.4, 0.0, 0.05])), SceneObject("bowl", np.array([0.3, 0.2, 0.04]))),
                  trajectory=Trajectory(np.c_[np.linspace(0.2, 0.5, 10), np.zeros(10), np.full(10, 0.1)]))
    features = generate_features(scene, load_pack("manipulation"))
    phrases, starts = [], []
    for f in features:
        starts.append(len(phrases))
        phrases.extend(f.phrases)
    rng = np.random.default_rng(2)
    vectors = rng.normal(size=(len(phrases), 8)).astype(np.float32)
    vectors[starts[1] + 1] = vectors[starts[1]]  # a tie inside one feature: the first row wins, as argmax
    index = SceneIndex(tuple(features), tuple(phrases), vectors, np.asarray(starts, dtype=int))
    for query in (rng.normal(size=(1, 8)).astype(np.float32), rng.normal(size=(3, 8)).astype(np.float32),
                  vectors[[starts[1]]]):
        best, rows = index.scores(query)
        np.testing.assert_array_equal(rows, _plain_rows(index, query))
        assert best.tobytes() == np.maximum.reduceat(query @ vectors.T, index.starts, axis=1).tobytes()
    cands = _candidates(index, vectors[[starts[1]]])
    order = np.argsort(-best[0], kind="stable")
    assert [(c.feature.id, c.score, c.phrase) for c in cands] == [
        (features[j].id, float(best[0, j]), phrases[rows[0, j]]) for j in order]


def _tuning_lines() -> list[str]:
    lines = []
    for path in sorted(DATA.glob("*.jsonl")):
        for row in path.read_text(encoding="utf-8").splitlines():
            if row.strip():
                doc = json.loads(row)
                for key in ("utterance", "say", "answer"):
                    if isinstance(doc.get(key), str):
                        lines.append(doc[key])
    return list(dict.fromkeys(lines))


NAMES = ("cup", "bowl", "water jug", "apple", "coffee mug", "glass jar", "left shoe", "sugar bowl", "tea pot",
         "plant", "laptop", "red box", "hen-of-the-woods", "mouth", "spoon", "o'brien's hat", "table lamp")


def test_a_name_the_line_does_not_spell_matches_neither_kind_pattern():
    skipped = 0
    for line in _tuning_lines():
        low = unsupported.normalise(line)
        for name in NAMES:
            words, said, after = unsupported._kind_patterns(name)
            if not all(w in low for w in words):
                skipped += 1
                assert said.search(low) is None and after.search(low) is None, (line, name)
    assert skipped > 1000
    assert unsupported.kind_modified_names("slow down by the sugar bowl", ["bowl"]) == [("sugar bowl", "bowl")]
    assert unsupported.kind_modified_names("slow down by the sugar bowl", ["cup", "bowl"]) == [("sugar bowl", "bowl")]
    assert unsupported.kind_modified_names("slow down by the bowl", ["cup"]) == []
