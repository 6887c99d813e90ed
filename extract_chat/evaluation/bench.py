"""Latency of each stage of a correction, and the evaluation's throughput.

Why it is built this way:
- Stages are timed separately with `time.perf_counter` after a warm-up call (the first
  torch call pays for its own set-up), and reported as p50/p90 over `repeats`, because a
  single number hides the jitter a person at the terminal feels.
- `match_ms` must exclude the model: the matcher is given an encoder that returns the
  utterance's embedding computed beforehand (`_PrecomputedQuery`), so the matcher's own
  public `match` is timed, policy included, without the encode.
- `end_to_end_ms` is what the person waits for without a robot: match (encode included)
  plus the deformation. The goal is <= 1.5 x `encode_ms`: the model should dominate.
- `startup_s` is measured in a fresh interpreter (imports, model load, first match),
  since in-process everything is already loaded.
- `new_scene_ms` is the cost a new scene adds to its first correction: building its
  feature index (phrases filled with its objects' names, embedded). "cold" uses names
  never seen (every phrase goes through the model), "cached" the same names again in a
  fresh matcher (embeddings from the phrase cache). It uses a private, in-memory phrase
  cache so made-up names never reach the user's disk cache.
- The robot stage figures come from `kinematics.bench.bench_kinematics`; the
  simulator's (`sim_rt_factor` and the demo run's figures) from `execution.bench`.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
import uuid
from collections.abc import Callable
from pathlib import Path

import numpy as np

from extract_chat.scene import Scene, SceneObject, Trajectory

WAYPOINT_COUNTS = (40, 200)
OBJECT_COUNTS = (1, 10, 100)
UTTERANCE = "stay a bit further away from the cup"
"""A distance correction: the costliest deformation of the manipulation pack."""
EVAL_SAMPLES = 500
PROJECT_ROOT = Path(__file__).resolve().parents[2]
GOALS = {
    "end_to_end_ms": "<= 1.5 x encode_ms (without the robot stage)",
    "eval_samples_per_s": ">= 83.3 (10,000 samples in under 2 minutes)",
    "sim_rt_factor": ">= 5 (the demo in the MuJoCo simulation, motion time per wall second)",
}
STAGES = ("encode_ms", "match_ms", "deform_ms", "ik_ms", "timing_ms", "end_to_end_ms")


def percentiles(samples_ms: list[float]) -> dict:
    return {"p50": float(np.percentile(samples_ms, 50)), "p90": float(np.percentile(samples_ms, 90))}


def _timed(fn: Callable[[], object], repeats: int) -> list[float]:
    """Milliseconds of `repeats` calls after one untimed warm-up call."""
    fn()
    out = []
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        fn()
        out.append((time.perf_counter() - t0) * 1e3)
    return out


def bench_scene(n_waypoints: int, objects: tuple[SceneObject, ...] | None = None) -> Scene:
    """The demo table scene (metres, xArm6 frame) with an n-waypoint arc over the cup."""
    s = np.linspace(0.0, 1.0, n_waypoints)
    positions = np.c_[0.25 + 0.25 * s, 0.15 * np.sin(np.pi * s) - 0.05, 0.12 + 0.06 * np.sin(np.pi * s)]
    if objects is None:
        objects = (
            SceneObject("cup", np.array([0.38, 0.05, 0.05])),
            SceneObject("bowl", np.array([0.3, -0.15, 0.04])),
            SceneObject("water jug", np.array([0.5, 0.15, 0.1])),
            SceneObject("apple", np.array([0.45, -0.2, 0.03])),
        )
    return Scene(objects=objects, trajectory=Trajectory(positions), table_z=0.0, name=f"bench-{n_waypoints}")


class _PrecomputedQuery:
    """An encoder whose queries are answered from embeddings computed beforehand, so
    timing the matcher leaves the model out; phrases still come from the real cache."""

    def __init__(self, inner, queries: dict[str, np.ndarray]) -> None:
        self.inner = inner
        self.queries = queries

    def __getattr__(self, name: str):
        return getattr(self.inner, name)

    def encode_query(self, texts):
        return np.stack([self.queries[t] for t in texts])


def bench_stages(matcher, n_waypoints: int, repeats: int) -> dict:
    """encode/match/deform/end-to-end p50/p90 [ms] for one trajectory length."""
    from extract_chat.language.intensity import strip_modifiers
    from extract_chat.language.matcher import Matcher
    from extract_chat.pipeline import apply_matches

    scene = bench_scene(n_waypoints)
    encoder = matcher.encoder
    query_text = strip_modifiers(UTTERANCE)
    encode = _timed(lambda: encoder.encode_query([query_text]), repeats)

    fixed = _PrecomputedQuery(encoder, {query_text: encoder.encode_query([query_text])[0]})
    scorer = Matcher(fixed, matcher.pack, threshold=matcher.threshold, opposite_margin=matcher.opposite_margin)
    match = _timed(lambda: scorer.match(UTTERANCE, scene), repeats)

    result = matcher.match(UTTERANCE, scene)
    deform = _timed(lambda: apply_matches(scene, scene.trajectory, result.features), repeats)

    def end_to_end():
        r = matcher.match(UTTERANCE, scene)
        return apply_matches(scene, scene.trajectory, r.features)

    total = _timed(end_to_end, repeats)
    return {"encode_ms": percentiles(encode), "match_ms": percentiles(match),
            "deform_ms": percentiles(deform), "end_to_end_ms": percentiles(total)}


POLICY_UTTERANCES = ("don't go any higher", "too close to the cup", "go up, then a bit to the left")


def bench_policy(matcher, repeats: int) -> dict:
    """Cost of the direction-word policy (negations, compounds) beside the paper's
    embedding-only decision: matching without the model, and whole corrections with it.
    A compound embeds its parts too, in the same call."""
    from extract_chat.language.matcher import Matcher

    scene = bench_scene(40, objects=(SceneObject("cup", np.array([0.0, 0.1, 0.05])),))
    out = {}
    for use_words, key in ((False, "embedding_only"), (True, "words")):
        m = Matcher(matcher.encoder, matcher.pack, threshold=matcher.threshold, use_words=use_words)
        m.match(POLICY_UTTERANCES[0], scene)  # warm the scene index
        out[f"{key}_ms"] = percentiles(_timed(lambda m=m: [m.match(u, scene) for u in POLICY_UTTERANCES], repeats))
    out["utterances"] = len(POLICY_UTTERANCES)
    return out


def bench_new_scene(matcher, repeats: int, object_counts: tuple[int, ...] = OBJECT_COUNTS) -> dict:
    """Feature-index build [ms] of a new scene per object count: cold (one try: at 100
    objects it embeds ~2,000 phrases) and cached (median over `repeats`)."""
    from extract_chat.language.encoder import CachedEncoder
    from extract_chat.language.matcher import Matcher

    private = CachedEncoder(matcher.encoder.encoder, persist=False)
    rng = np.random.default_rng(0)
    out = {}
    for k in object_counts:
        tag = uuid.uuid4().hex[:8]
        objects = tuple(SceneObject(f"item {tag} {i}", rng.uniform(-0.3, 0.3, 3)) for i in range(k))
        scene = bench_scene(40, objects)
        fresh = Matcher(private, matcher.pack, threshold=matcher.threshold)
        t0 = time.perf_counter()
        fresh.index(scene)
        cold = [(time.perf_counter() - t0) * 1e3]
        cached = []
        for _ in range(max(1, repeats)):
            fresh = Matcher(private, matcher.pack, threshold=matcher.threshold)
            t0 = time.perf_counter()
            fresh.index(scene)
            cached.append((time.perf_counter() - t0) * 1e3)
        out[str(k)] = {"cold": float(np.median(cold)), "cached": float(np.median(cached))}
    return out


def bench_startup() -> float:
    """Seconds from starting a fresh interpreter to a matcher that has answered once."""
    code = (
        "from extract_chat.features.templates import load_pack\n"
        "from extract_chat.language.encoder import default_encoder\n"
        "from extract_chat.language.matcher import Matcher\n"
        "from extract_chat.evaluation.bench import bench_scene, UTTERANCE\n"
        "Matcher(default_encoder(), load_pack('manipulation')).match(UTTERANCE, bench_scene(40))\n"
        "print('ready', flush=True)\n"
    )
    env = dict(os.environ, HF_HUB_OFFLINE="1", TRANSFORMERS_OFFLINE="1", TOKENIZERS_PARALLELISM="false")
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(PROJECT_ROOT), env.get("PYTHONPATH")) if p)
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env, cwd=str(PROJECT_ROOT))
    line = proc.stdout.readline() if proc.stdout else ""
    elapsed = time.perf_counter() - t0
    _, err = proc.communicate()
    if line.strip() != "ready":
        raise RuntimeError(f"startup benchmark: the fresh process failed: {err.strip()[-500:]}")
    return elapsed


def bench_eval(matcher, n_samples: int = EVAL_SAMPLES) -> float:
    """Samples per second of `evaluate` on generated samples, phrase cache warm (as it
    is with the disk cache after a first run)."""
    from extract_chat.evaluation import runner
    from extract_chat.evaluation.generator import generate_samples, sample_to_json
    from extract_chat.formats.scene_files import scene_from_dict
    from extract_chat.language.matcher import Matcher

    scenes = [scene_from_dict(sample_to_json(s), name=f"bench#{i}")
              for i, s in enumerate(generate_samples(n_samples, seed=7))]
    eval_matcher = Matcher(runner.DedupingEncoder(matcher.encoder), matcher.pack, threshold=matcher.threshold)
    phrases = {p for s in scenes for p in runner.scene_phrases(s, matcher.pack)}
    matcher.encoder.encode_phrases(sorted(phrases))
    report = runner.evaluate(scenes, eval_matcher)
    return n_samples / report.seconds


def run_bench(matcher, repeats: int = 20, *, eval_samples: int = EVAL_SAMPLES, robot: bool = True,
              startup: bool = True, object_counts: tuple[int, ...] = OBJECT_COUNTS) -> dict:
    """Every figure of `extract-chat bench` (stable keys; see the module docstring).

    `robot=False` / `startup=False` leave those figures None and `object_counts` trims
    `new_scene_ms`: for quick checks only, the command always measures everything."""
    scaling: dict[str, dict] = {}
    for n in WAYPOINT_COUNTS:
        scaling[str(n)] = bench_stages(matcher, n, repeats)
    if robot:
        from extract_chat.kinematics.bench import bench_kinematics

        kin = bench_kinematics(repeats)
        for n in WAYPOINT_COUNTS:
            scaling[str(n)]["ik_ms"] = kin["ik_ms"][str(n)]
            scaling[str(n)]["timing_ms"] = kin["timing_ms"][str(n)]
        from extract_chat.execution.bench import bench_sim

        sim = bench_sim()
    else:
        sim = {"sim_rt_factor": None}
        for n in WAYPOINT_COUNTS:
            scaling[str(n)]["ik_ms"] = scaling[str(n)]["timing_ms"] = None
    scaling = {n: {k: figures[k] for k in STAGES} for n, figures in scaling.items()}
    out: dict = dict(scaling["40"])
    out["scaling"] = scaling
    out["startup_s"] = bench_startup() if startup else None
    out["new_scene_ms"] = bench_new_scene(matcher, repeats, object_counts)
    out["eval_samples_per_s"] = bench_eval(matcher, eval_samples)
    out["policy_ms"] = bench_policy(matcher, repeats)
    out.update(sim)
    e2e, enc = out["end_to_end_ms"]["p50"], out["encode_ms"]["p50"]
    out["goals"] = {
        **GOALS,
        "end_to_end_over_encode": e2e / enc if enc > 0 else None,
        "end_to_end_met": bool(e2e <= 1.5 * enc),
        "eval_10000_s": 10000 / out["eval_samples_per_s"],
        "eval_met": bool(10000 / out["eval_samples_per_s"] < 120.0),
        "sim_met": None if out["sim_rt_factor"] is None else bool(out["sim_rt_factor"] >= 5.0),
    }
    out["repeats"] = repeats
    out["cpus"] = os.cpu_count()
    return out


def format_bench(res: dict) -> str:
    def fig(v):
        return "      -" if v is None else f"{v['p50']:7.2f} / {v['p90']:7.2f}"

    lines = [f"stage (ms, p50 / p90)     {'40 waypoints':>17}   {'200 waypoints':>17}"]
    for key in STAGES:
        lines.append(f"{key:<26}{fig(res['scaling']['40'][key]):>17}   {fig(res['scaling']['200'][key]):>17}")
    g = res["goals"]
    lines.append("")
    lines.append(f"end to end / encode: {g['end_to_end_over_encode']:.2f}x  (goal <= 1.5x: "
                 f"{'met' if g['end_to_end_met'] else 'NOT met'})")
    lines.append(f"eval: {res['eval_samples_per_s']:.0f} samples/s -> 10,000 in {g['eval_10000_s']:.0f} s "
                 f"(goal < 120 s: {'met' if g['eval_met'] else 'NOT met'})")
    if res.get("sim_rt_factor") is not None:
        lines.append(f"simulation of the demo: {res['sim_rt_factor']:.0f}x real time (goal >= 5x: "
                     f"{'met' if g['sim_met'] else 'NOT met'}), {res['sim_rt_factor_with_build']:.1f}x with the "
                     f"{res['sim_build_ms']:.0f} ms model build; {res['sim_contacts']} contacts, largest tracking "
                     f"error {res['sim_max_tracking_mm']:.1f} mm")
    if res["startup_s"] is not None:
        lines.append(f"startup to a ready matcher (fresh process): {res['startup_s']:.2f} s")
    lines.append("new scene, feature index build (ms):  objects   cold   cached")
    for k, v in res["new_scene_ms"].items():
        lines.append(f"{'':38}{k:>7} {v['cold']:7.1f} {v['cached']:8.2f}")
    pol = res.get("policy_ms")
    if pol:
        lines.append(f"{pol['utterances']} harder corrections (negation, complaint, compound), with the model: "
                     f"embedding only {pol['embedding_only_ms']['p50']:.1f} ms, with direction words "
                     f"{pol['words_ms']['p50']:.1f} ms (p50)")
    lines.append(f"({res['repeats']} repeats after warm-up, {res['cpus']} CPUs)")
    return "\n".join(lines)
