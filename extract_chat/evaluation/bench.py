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
- Cold start is timed from outside, as a person waits: fresh `extract-chat` processes,
  wall clock from spawn to exit, median of `COLD_REPEATS`, after one untimed run that
  makes sure the ONNX export and the phrase cache exist (`cold_first_result_s`, beside
  `cold_first_result_torch_s` for `--encoder torch`). The TUI runs in a pseudo-terminal
  with the hidden `chat --exit-after first-frame|ready`, and is timed by what it draws,
  as a person watching it: `tui_first_frame_s` until the first frame's loading state
  (`FIRST_FRAME_MARKER`) shows in the terminal, `tui_ready_s` until the reply to the
  first correction (`READY_MARKER`, "go up" applied) shows. The process must then exit
  0 (with `ready`, exit 1 means the correction was not applied). `tui_first_frame_exit_s`
  and `tui_ready_exit_s` are the same runs' spawn-to-exit times: they add Textual's
  teardown (restoring the terminal, joining its input thread: ~0.2-0.3 s), which no one
  waits for before seeing the screen. `encode_torch_ms` and
  `outside_encode_ms` put the ONNX path beside torch's in the same run.
  `correct_each_samples_per_s` is a fresh `correct --each` process over a
  `dataset generate --n 10000 --seed 0` file, wall clock, start-up included. Each
  figure is printed to stderr as soon as it is measured.
- `live_latency_ms` (from a turn's reply to its first message at a connected Foxglove
  client) comes from `evaluation.live_bench`.
- `references_ms` is what picking one of several same-named objects adds to a line
  (issue 20): reading the referring words and binding the instance, per line of the
  referring-expression dev set, the model's result computed beforehand. Goal <= 1 ms.
- `decision_ms_per_line` is the policy line (issue 14): the decision per line without the
  model (embeddings remembered, direction-word memo emptied each repeat), for the words
  policy (typos, scope, speech acts, compounds, lexicon) beside the embedding-only one, over
  `DECISION_UTTERANCES`. Goal: the words policy's p50 <= `DECISION_GOAL_MS` (0.19 ms, the
  figure before issue 14's policy, + 2 ms). The same figures stay in `policy_ms.decision`.
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import threading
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
    "cold_first_result_s": "<= 1.5 s and <= 0.4 x cold_first_result_torch_s",
    "tui_first_frame_s": "<= 0.5 s",
    "tui_ready_s": "<= 1.5 s",
    "encode_ms": "<= 0.5 x encode_torch_ms",
    "correct_each_samples_per_s": ">= 300",
    "live_latency_ms": "p90 <= 100 ms from a turn's reply to its first message at a Foxglove client",
    "references_ms": "<= 1 ms per line (p90)",
    "decision_ms_per_line": "words policy p50 <= 2.19 ms (0.19 ms before issue 14, + 2 ms)",
}
DECISION_GOAL_MS = 0.19 + 2.0
"""Issue 14's cost goal for the words policy's decision per line [ms, p50]."""
COLD_REPEATS = 5
COLD_MATCH = ["match", "--scene", "scenes/demo.json", "go up"]
"""The fresh process `cold_first_result_s` times (run from the project root)."""
EACH_SAMPLES = 10_000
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
DECISION_UTTERANCES = (*POLICY_UTTERANCES, "this is painfully slow", "go hihger", "grab the cup",
                       "go lower but pause at the cup")
"""Lines for the decision-only timing: the harder ones plus everyday wording, a typo, an
unsupported request and a half-doable compound (issue 14)."""


def bench_decision(matcher, repeats: int) -> dict:
    """Decision time per line [ms] without the model (embeddings remembered), for both
    policies: what the words policy (scope, typos, compounds, lexicon) adds per line."""
    from extract_chat.language.matcher import Matcher
    from extract_chat.language.polarity import forget_readings
    from extract_chat.language.query_memo import QueryMemo

    scene = bench_scene(40, objects=(SceneObject("cup", np.array([0.0, 0.1, 0.05])),))
    memo = QueryMemo(matcher.encoder)  # each query embedded once: the repeats time the decision alone
    lines = list(DECISION_UTTERANCES)
    out = {}
    for use_words, key in ((False, "embedding_only"), (True, "words")):
        m = Matcher(memo, matcher.pack, threshold=matcher.threshold, use_words=use_words,
                    second_reader=matcher.second_reader and use_words)
        m.match_many(lines, scene)
        def once(m=m):
            forget_readings()  # the direction-word memo would make repeats free: time a first reading
            return m.match_many(lines, scene)

        per_line = [t / len(lines) for t in _timed(once, max(repeats, 20))]
        out[f"{key}_ms_per_line"] = percentiles(per_line)
    return out


def bench_policy(matcher, repeats: int) -> dict:
    """Cost of the direction-word policy (negations, compounds) beside the paper's
    embedding-only decision: matching without the model, and whole corrections with it.
    A compound embeds its parts too, in the same call."""
    from extract_chat.language.matcher import Matcher

    scene = bench_scene(40, objects=(SceneObject("cup", np.array([0.0, 0.1, 0.05])),))
    out = {}
    for use_words, key in ((False, "embedding_only"), (True, "words")):
        m = Matcher(matcher.encoder, matcher.pack, threshold=matcher.threshold, use_words=use_words,
                    second_reader=matcher.second_reader and use_words)
        m.match(POLICY_UTTERANCES[0], scene)  # warm the scene index
        out[f"{key}_ms"] = percentiles(_timed(lambda m=m: [m.match(u, scene) for u in POLICY_UTTERANCES], repeats))
    out["utterances"] = len(POLICY_UTTERANCES)
    return out


def bench_references(matcher, repeats: int) -> dict:
    """Per-line cost [ms] of the reference resolver (see the module docstring)."""
    from extract_chat.evaluation.references import load_scripts
    from extract_chat.language.matcher import Matcher

    m = Matcher(matcher.encoder, matcher.pack, threshold=matcher.threshold)
    lines = [(text, s.scene) for s in load_scripts() for text in s.lines]
    plain = m.match_many([t for t, _ in lines], [s for _, s in lines])  # the model's part, untimed
    per_line: list[float] = []
    for _ in range(max(1, repeats)):
        t0 = time.perf_counter()
        for (text, scene), result in zip(lines, plain, strict=True):
            m._bind_instances(result, m._reference(text, scene, None), scene, None)
        per_line.append((time.perf_counter() - t0) * 1e3 / len(lines))
    return {**percentiles(per_line), "lines": len(lines)}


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


def _cli_env() -> dict:
    env = dict(os.environ, HF_HUB_OFFLINE="1", TRANSFORMERS_OFFLINE="1", TOKENIZERS_PARALLELISM="false")
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(PROJECT_ROOT), env.get("PYTHONPATH")) if p)
    return env


def fresh_process_s(args: list[str], *, terminal: bool = False, timeout_s: float = 600.0,
                    ok_codes: tuple[int, ...] = (0,)) -> float:
    """Wall seconds of one fresh `extract-chat ARGS` process, spawn to exit, output
    discarded; `terminal` runs it in a pseudo-terminal (for the TUI). A run that exits
    with a code outside `ok_codes` raises."""
    argv = [sys.executable, "-m", "extract_chat", *args]
    if terminal:
        code, seconds, out = run_in_terminal(argv, env=_cli_env(), timeout_s=timeout_s)
        err = out[-500:].decode(errors="replace")
    else:
        t0 = time.perf_counter()
        proc = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                              env=_cli_env(), cwd=str(PROJECT_ROOT), timeout=timeout_s)
        seconds, code, err = time.perf_counter() - t0, proc.returncode, proc.stderr[-500:]
    if code not in ok_codes:
        raise RuntimeError(f"benchmark: `extract-chat {' '.join(args)}` exited {code}: {err.strip()}")
    return seconds


def run_in_terminal(argv: list[str], *, env: dict | None = None, timeout_s: float = 120.0,
                    columns: int = 120, rows: int = 40) -> tuple[int, float, bytes]:
    """Run `argv` with a pseudo-terminal as its stdin/stdout/stderr, reading what it
    draws so it never blocks: (exit code, wall seconds, output)."""
    code, seconds, output, _ = _run_in_terminal(argv, env=env, timeout_s=timeout_s, columns=columns, rows=rows)
    return code, seconds, output


def drawn_in_terminal_s(argv: list[str], marker: bytes, *, timeout_s: float = 120.0) -> float:
    """Wall seconds from spawning `argv` in a pseudo-terminal until `marker` first shows
    in what it draws (the exit and Textual's teardown not counted); raises if the process
    fails or never draws it."""
    return drawn_and_exit_s(argv, marker, timeout_s=timeout_s)[0]


def drawn_and_exit_s(argv: list[str], marker: bytes, *, timeout_s: float = 120.0) -> tuple[float, float]:
    """(seconds until `marker` shows, seconds until the process exited) of one run of
    `argv` in a pseudo-terminal; raises if it fails or never draws the marker."""
    code, seconds, output, marker_s = _run_in_terminal(argv, env=_cli_env(), timeout_s=timeout_s, marker=marker)
    if code != 0 or marker_s is None:
        raise RuntimeError(f"benchmark: {' '.join(argv[2:])} exited {code} "
                           f"{'without drawing ' + repr(marker) if marker_s is None else ''}: "
                           f"{output[-300:].decode(errors='replace').strip()}")
    return marker_s, seconds


def _run_in_terminal(argv: list[str], *, env: dict | None, timeout_s: float, columns: int = 120,
                     rows: int = 40, marker: bytes | None = None) -> tuple[int, float, bytes, float | None]:
    """`run_in_terminal`, plus the seconds until `marker` first appeared (None: never)."""
    import fcntl
    import pty
    import struct
    import termios

    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", rows, columns, 0, 0))
    env = dict(env or os.environ, TERM="xterm-256color")
    t0 = time.perf_counter()
    proc = subprocess.Popen(argv, stdin=slave, stdout=slave, stderr=slave, env=env,
                            cwd=str(PROJECT_ROOT), close_fds=True, start_new_session=True)
    os.close(slave)
    output = bytearray()
    seen: list[float] = []

    def drain() -> None:
        while True:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # the child closed the terminal
                return
            if not chunk:
                return
            output.extend(chunk)
            if marker is not None and not seen and marker in output[-(len(chunk) + len(marker)):]:
                seen.append(time.perf_counter() - t0)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    try:
        code = proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        raise
    finally:
        seconds = time.perf_counter() - t0
        reader.join(timeout=5)
        os.close(master)
    return code, seconds, bytes(output), (seen[0] if seen else None)


def _median_of(args: list[str], repeats: int, *, terminal: bool = False) -> dict:
    fresh_process_s(args, terminal=terminal)  # untimed: exports / fills caches if needed
    runs = [fresh_process_s(args, terminal=terminal) for _ in range(repeats)]
    median = statistics.median(runs)
    print(f"bench: extract-chat {' '.join(args)}: median {median:.2f} s of {[round(r, 2) for r in runs]}",
          file=sys.stderr, flush=True)
    return {"median": median, "runs": runs}


FIRST_FRAME_MARKER = b"Loading the language model"
"""The prompt's placeholder in the TUI's first frame (its loading state)."""
READY_MARKER = b"OK: move up"
"""The start of the reply to `tui.config.EXIT_AFTER_CORRECTION` ("go up") once applied."""


def _drawn_median_of(args: list[str], marker: bytes, repeats: int) -> dict:
    """Median seconds until `marker` is drawn (and the same runs' spawn-to-exit times)."""
    argv = [sys.executable, "-m", "extract_chat", *args]
    drawn_in_terminal_s(argv, marker)  # untimed, as in `_median_of`
    runs = [drawn_and_exit_s(argv, marker) for _ in range(repeats)]
    drawn, exits = [r[0] for r in runs], [r[1] for r in runs]
    median = statistics.median(drawn)
    print(f"bench: extract-chat {' '.join(args)}: {marker.decode()!r} drawn after median {median:.2f} s "
          f"of {[round(r, 2) for r in drawn]} (exit {statistics.median(exits):.2f} s)", file=sys.stderr, flush=True)
    return {"median": median, "runs": drawn, "exit_median": statistics.median(exits), "exit_runs": exits}


def bench_cold(repeats: int = COLD_REPEATS) -> dict:
    """Fresh-process start-up figures (see the module docstring)."""
    tui = ["chat", "--no-record", "--exit-after"]
    return {
        "onnx": _median_of(COLD_MATCH, repeats),
        "torch": _median_of([*COLD_MATCH, "--encoder", "torch"], repeats),
        "tui_first_frame": _drawn_median_of([*tui, "first-frame"], FIRST_FRAME_MARKER, repeats),
        "tui_ready": _drawn_median_of([*tui, "ready"], READY_MARKER, repeats),
    }


def bench_correct_each(n_samples: int = EACH_SAMPLES) -> dict:
    """Samples per second of one fresh `correct --each` process over `n_samples` generated
    samples (seed 0), start-up included. Exit 3 is fine: a few generated samples ask.
    The phrase cache is as the earlier runs left it (warm once any run has seen the set)."""
    with tempfile.TemporaryDirectory(prefix="extract-chat-bench-") as folder:
        data = Path(folder) / f"latte-{n_samples}.jsonl"
        fresh_process_s(["dataset", "generate", "--n", str(n_samples), "--seed", "0", "-o", str(data)])
        seconds = fresh_process_s(["correct", "--each", str(data)], ok_codes=(0, 3))
    return {"samples": n_samples, "seconds": seconds, "samples_per_s": n_samples / seconds}


def bench_torch_beside(matcher, repeats: int) -> dict:
    """The torch path's encode and end-to-end figures (40 waypoints) beside the matcher's."""
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    torch_matcher = Matcher(default_encoder("torch"), matcher.pack, threshold=matcher.threshold)
    figures = bench_stages(torch_matcher, 40, repeats)
    torch_matcher.encoder.save()
    return figures


def bench_eval(matcher, n_samples: int = EVAL_SAMPLES) -> float:
    """Samples per second of `evaluate` on generated samples, phrase cache warm (as it
    is with the disk cache after a first run)."""
    from extract_chat.evaluation import runner
    from extract_chat.evaluation.generator import generate_samples, sample_to_json
    from extract_chat.formats.scene_files import scene_from_dict
    from extract_chat.language.matcher import Matcher

    scenes = [scene_from_dict(sample_to_json(s), name=f"bench#{i}")
              for i, s in enumerate(generate_samples(n_samples, seed=7))]
    eval_matcher = Matcher(matcher.encoder, matcher.pack, threshold=matcher.threshold)
    phrases = {p for s in scenes for p in runner.scene_phrases(s, matcher.pack)}
    matcher.encoder.encode_phrases(sorted(phrases))
    report = runner.evaluate(scenes, eval_matcher)
    return n_samples / report.seconds


def run_bench(matcher, repeats: int = 20, *, eval_samples: int = EVAL_SAMPLES, robot: bool = True,
              startup: bool = True, object_counts: tuple[int, ...] = OBJECT_COUNTS,
              cold: bool = True, torch: bool = True, each_samples: int = EACH_SAMPLES,
              live: bool = True) -> dict:
    """Every figure of `extract-chat bench` (stable keys; see the module docstring).

    `robot=False` / `startup=False` / `cold=False` (fresh processes) / `torch=False` leave
    those figures None and `object_counts` trims `new_scene_ms`: for quick checks only,
    the command always measures everything."""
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
    out["live_latency_ms"] = None
    if live and robot:
        from extract_chat.evaluation.live_bench import bench_live_latency

        out["live_latency_ms"] = bench_live_latency(matcher, repeats)
    out["references_ms"] = bench_references(matcher, repeats)
    out["policy_ms"]["decision"] = bench_decision(matcher, repeats)
    decision = out["policy_ms"]["decision"]
    out["decision_ms_per_line"] = {"words": decision["words_ms_per_line"],
                                   "embedding_only": decision["embedding_only_ms_per_line"],
                                   "lines": len(DECISION_UTTERANCES)}
    e2e, enc = out["end_to_end_ms"]["p50"], out["encode_ms"]["p50"]
    out["goals"] = {
        **GOALS,
        "end_to_end_over_encode": e2e / enc if enc > 0 else None,
        "end_to_end_met": bool(e2e <= 1.5 * enc),
        "eval_10000_s": 10000 / out["eval_samples_per_s"],
        "eval_met": bool(10000 / out["eval_samples_per_s"] < 120.0),
        "sim_met": None if out["sim_rt_factor"] is None else bool(out["sim_rt_factor"] >= 5.0),
        "live_latency_met": None if out["live_latency_ms"] is None else out["live_latency_ms"]["met"],
        "references_met": bool(out["references_ms"]["p90"] <= 1.0),
        "decision_met": bool(out["decision_ms_per_line"]["words"]["p50"] <= DECISION_GOAL_MS),
    }
    out["encoder"] = getattr(matcher.encoder, "name", None)
    beside = bench_torch_beside(matcher, repeats) if torch else None
    out["encode_torch_ms"] = None if beside is None else beside["encode_ms"]
    backend = getattr(getattr(matcher.encoder, "encoder", None), "backend", "default")
    out["outside_encode_ms"] = {
        backend: e2e - enc,
        "torch": None if beside is None else beside["end_to_end_ms"]["p50"] - beside["encode_ms"]["p50"],
    }
    figures = bench_cold() if cold else None
    each = bench_correct_each(each_samples) if cold else None
    out["cold_first_result_s"] = None if figures is None else figures["onnx"]["median"]
    out["cold_first_result_torch_s"] = None if figures is None else figures["torch"]["median"]
    out["tui_first_frame_s"] = None if figures is None else figures["tui_first_frame"]["median"]
    out["tui_ready_s"] = None if figures is None else figures["tui_ready"]["median"]
    out["tui_first_frame_exit_s"] = None if figures is None else figures["tui_first_frame"]["exit_median"]
    out["tui_ready_exit_s"] = None if figures is None else figures["tui_ready"]["exit_median"]
    out["cold_runs_s"] = None if figures is None else {k: v["runs"] for k, v in figures.items()}
    if figures is not None:
        out["cold_runs_s"].update({f"{k}_exit": v["exit_runs"] for k, v in figures.items() if "exit_runs" in v})
    out["correct_each"] = each
    out["correct_each_samples_per_s"] = None if each is None else each["samples_per_s"]
    out["goals"].update(_cold_goals(out))
    out["repeats"] = repeats
    out["cpus"] = os.cpu_count()
    out["load_average"] = list(os.getloadavg())
    return out


def _cold_goals(out: dict) -> dict:
    """Met / not met for the start-up goals (None where not measured)."""
    def check(value, limit):
        return None if value is None else bool(value <= limit)

    cold, cold_torch = out["cold_first_result_s"], out["cold_first_result_torch_s"]
    enc_torch = out["encode_torch_ms"]
    each = out["correct_each_samples_per_s"]
    return {
        "cold_over_torch": None if cold is None or not cold_torch else cold / cold_torch,
        "cold_met": None if cold is None else bool(cold <= 1.5 and cold <= 0.4 * cold_torch),
        "tui_first_frame_met": check(out["tui_first_frame_s"], 0.5),
        "tui_ready_met": check(out["tui_ready_s"], 1.5),
        "encode_over_torch": None if enc_torch is None else out["encode_ms"]["p50"] / enc_torch["p50"],
        "encode_met": None if enc_torch is None else bool(out["encode_ms"]["p50"] <= 0.5 * enc_torch["p50"]),
        "correct_each_met": None if each is None else bool(each >= 300),
    }


def met(flag: bool | None) -> str:
    """A goal's verdict in `format_bench`: "met", "NOT met", or "-" when not measured."""
    return "-" if flag is None else ("met" if flag else "NOT met")


def format_bench(res: dict) -> str:
    def fig(v):
        return "      -" if v is None else f"{v['p50']:7.2f} / {v['p90']:7.2f}"

    lines = [f"stage (ms, p50 / p90)     {'40 waypoints':>17}   {'200 waypoints':>17}"]
    for key in STAGES:
        lines.append(f"{key:<26}{fig(res['scaling']['40'][key]):>17}   {fig(res['scaling']['200'][key]):>17}")
    g = res["goals"]
    lines.append("")
    lines.append(f"end to end / encode: {g['end_to_end_over_encode']:.2f}x  (goal <= 1.5x: "
                 f"{met(g['end_to_end_met'])})")
    lines.append(f"eval: {res['eval_samples_per_s']:.0f} samples/s -> 10,000 in {g['eval_10000_s']:.0f} s "
                 f"(goal < 120 s: {met(g['eval_met'])})")
    if res.get("sim_rt_factor") is not None:
        lines.append(f"simulation of the demo: {res['sim_rt_factor']:.0f}x real time (goal >= 5x: "
                     f"{met(g['sim_met'])}), {res['sim_rt_factor_with_build']:.1f}x with the "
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
        dec = pol.get("decision")
        if dec:
            lines.append(f"decision per line without the model ({len(DECISION_UTTERANCES)} lines): embedding only "
                         f"{dec['embedding_only_ms_per_line']['p50']:.2f} ms, words policy "
                         f"{dec['words_ms_per_line']['p50']:.2f} ms (p50; goal <= {DECISION_GOAL_MS:.2f} ms: "
                         f"{met(res['goals'].get('decision_met'))})")
    if res.get("encode_torch_ms") is not None:
        lines.append(f"encode (one utterance, p50): {res['encoder']} {res['encode_ms']['p50']:.2f} ms, torch "
                     f"{res['encode_torch_ms']['p50']:.2f} ms ({g['encode_over_torch']:.2f}x; goal <= 0.5x: "
                     f"{met(g['encode_met'])}); outside encoding (end to end - encode): "
                     + ", ".join(f"{k} {v:.2f} ms" for k, v in res["outside_encode_ms"].items()))
    if res.get("cold_first_result_s") is not None:
        lines.append(f"fresh `extract-chat {' '.join(COLD_MATCH)}` (median of {COLD_REPEATS}): "
                     f"{res['cold_first_result_s']:.2f} s; --encoder torch {res['cold_first_result_torch_s']:.2f} s "
                     f"({g['cold_over_torch']:.2f}x; goal <= 1.5 s and <= 0.4x: {met(g['cold_met'])})")
        lines.append(f"TUI, drawn in the terminal: first frame {res['tui_first_frame_s']:.2f} s (goal <= 0.5 s: "
                     f"{met(g['tui_first_frame_met'])}), first correction applied {res['tui_ready_s']:.2f} s (goal <= "
                     f"1.5 s: {met(g['tui_ready_met'])}); the same runs to their exit: "
                     f"{res['tui_first_frame_exit_s']:.2f} s / {res['tui_ready_exit_s']:.2f} s")
        each = res["correct_each"]
        lines.append(f"correct --each, {each['samples']} samples in a fresh process: {each['seconds']:.1f} s, "
                     f"{each['samples_per_s']:.0f} samples/s (goal >= 300: {met(g['correct_each_met'])})")
    lat = res.get("live_latency_ms")
    if lat:
        lines.append(f"live view: first message at a Foxglove client {lat['p50']:.1f} / {lat['p90']:.1f} ms "
                     f"after the reply (p50 / p90; goal p90 <= {lat['goal_ms']:.0f} ms: "
                     f"{met(g['live_latency_met'])})")
    ref = res.get("references_ms")
    if ref:
        lines.append(f"which-object resolution: {ref['p50']:.3f} / {ref['p90']:.3f} ms per line (p50 / p90, "
                     f"{ref['lines']} dev set lines; goal <= 1 ms: "
                     f"{met(g.get('references_met'))})")
    load = res.get("load_average")
    lines.append(f"({res['repeats']} repeats after warm-up, {res['cpus']} CPUs"
                 + (f", load average {load[0]:.1f} at the end)" if load else ")"))
    return "\n".join(lines)
