"""The language dev sets: corrections people might type, with the feature(s) they mean.

Why a separate set from the templates: a template phrase matches itself at 1.0, so
measuring on template phrases says nothing about understanding (the paper makes the
same point about LaTTe's sentences).

- `extract_chat/data/devset.jsonl` (415 lines: paraphrases, negations, compounds,
  intensities, amounts, chit-chat) was split into tune/report halves, but the direction
  lexicon was later written with its report half in view, so the whole file is now
  TUNING data (its `split` field is kept as history only).
- `extract_chat/data/reportset.jsonl` (issue 14, first round) was written before the
  scope, compound and typo policy it measured, and reported once; the second round then
  tuned on it, so it is TUNING data now, like `scope_tune.jsonl`.
- `extract_chat/data/scope_report2.jsonl` (issue 14, second round: 359 lines) was written
  blind to the policy code and frozen before that round's policy changes (sha256 in
  notes/heldout2.md), and reported once at its end. Its failures were read after that
  run, so the next round needs a new report set again.

Format, one JSON object per line:
    {"scene": "scenes/demo.json" | {"objects": [{"name": ..., "position": [x, y, z]}]},
     "utterance": "...", "expect": ["feature id", ...] | "clarify",
     "group": "paraphrase" | "negation" | "compound" | "intensity" | "amount"
              | "out_of_scope" | "paper",
     "split": "tune" | "report",
     "intensity": [w, ...], "amount_m": [m, ...], "out_of_scope": true,  (optional)
     "also": [["feature id", ...], ...],   (other acceptable readings, optional)
     "unsupported": ["pause", ...],         (what a refused line cannot do, optional)
     "confusable": ["feature id", ...]}     (near misses: a real word read as a direction
                                             word would choose one of these, optional)

Run: `python -m extract_chat.evaluation.devset [FILE] [--split report] [--failures]`, or
`extract-chat eval FILE`.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from extract_chat.errors import UserInputError
from extract_chat.evaluation.loading import json_lines
from extract_chat.scene import Scene, SceneObject, Trajectory

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DEVSET = Path(__file__).resolve().parents[1] / "data" / "devset.jsonl"
REPORT_SET = Path(__file__).resolve().parents[1] / "data" / "reportset.jsonl"
TUNING_GROUPS = ("paraphrase", "negation", "compound", "intensity", "amount", "out_of_scope", "paper")
"""The groups of the (frozen, tuning) dev set."""
GROUPS = (*TUNING_GROUPS, "everyday", "typo", "near_miss", "unsupported", "absent_object", "half_doable")
SPLITS = ("tune", "report")


@dataclass(frozen=True)
class DevCase:
    scene: Scene
    utterance: str
    expect: tuple[str, ...] | None
    """Feature ids in order; None: the assistant should ask (or refuse)."""
    group: str
    split: str
    intensity: tuple[float, ...] | None = None
    amount_m: tuple[float, ...] | None = None
    out_of_scope: bool = False
    line: int = 0
    also: tuple[tuple[str, ...], ...] = ()
    """Other acceptable feature lists ("don't race past the apple": near it, or overall)."""
    unsupported: tuple[str, ...] = ()
    confusable: tuple[str, ...] = ()


def _inline_scene(doc: dict, where: str) -> Scene:
    """A scene from objects alone: matching needs names only, so the trajectory is a stub."""
    objects = doc.get("objects")
    if not isinstance(objects, list) or not objects:
        raise UserInputError(f"{where}: an inline scene needs a non-empty 'objects' list")
    objs = tuple(SceneObject(name=o["name"], position=o["position"]) for o in objects)
    stub = Trajectory(positions=[[0.3, 0.0, 0.2], [0.5, 0.0, 0.2]])
    return Scene(objects=objs, trajectory=stub, name=where)


def _file_scene(ref: str, base: Path, where: str) -> Scene:
    from extract_chat.formats.scene_files import load_scene

    for candidate in (Path(ref), base / ref, PROJECT_ROOT / ref):
        if candidate.is_file():
            return load_scene(candidate)
    raise UserInputError(f"{where}: scene file {ref!r} not found (relative to the cwd, {base} or {PROJECT_ROOT})")


def load_devset(path: str | Path = DEFAULT_DEVSET) -> list[DevCase]:
    """Read a dev set file; every line is checked, errors name the line."""
    path = Path(path)
    scenes: dict[str, Scene] = {}
    cases: list[DevCase] = []
    for n, where, doc in json_lines(path, ("scene", "utterance", "expect", "group", "split")):
        if doc["group"] not in GROUPS:
            raise UserInputError(f"{where}: group {doc['group']!r} is not one of {', '.join(GROUPS)}")
        if doc["split"] not in SPLITS:
            raise UserInputError(f"{where}: split {doc['split']!r} is not one of {', '.join(SPLITS)}")
        key = json.dumps(doc["scene"], sort_keys=True)
        if key not in scenes:
            scene_doc = doc["scene"]
            scenes[key] = (
                _file_scene(scene_doc, path.parent, where) if isinstance(scene_doc, str)
                else _inline_scene(scene_doc, where)
            )
        expect = doc["expect"]
        if expect == "clarify":
            expect_t = None
        elif isinstance(expect, list) and expect and all(isinstance(e, str) for e in expect):
            expect_t = tuple(expect)
        else:
            raise UserInputError(f"{where}: 'expect' must be a non-empty list of feature ids or \"clarify\"")
        also = doc.get("also", [])
        if not isinstance(also, list) or not all(
            isinstance(a, list) and a and all(isinstance(e, str) for e in a) for a in also
        ):
            raise UserInputError(f"{where}: 'also' must be a list of lists of feature ids")
        for field_name in ("unsupported", "confusable"):
            values = doc.get(field_name, [])
            if not isinstance(values, list) or not all(isinstance(e, str) for e in values):
                raise UserInputError(f"{where}: {field_name!r} must be a list of strings")
        cases.append(DevCase(
            scene=scenes[key], utterance=doc["utterance"], expect=expect_t, group=doc["group"],
            split=doc["split"],
            intensity=tuple(doc["intensity"]) if "intensity" in doc else None,
            amount_m=tuple(doc["amount_m"]) if "amount_m" in doc else None,
            out_of_scope=bool(doc.get("out_of_scope", False)), line=n,
            also=tuple(tuple(a) for a in also), unsupported=tuple(doc.get("unsupported", [])),
            confusable=tuple(doc.get("confusable", [])),
        ))
    return cases


def _opposites(result) -> set[str]:
    """Ids of the opposites of every feature of the scene (from the candidates)."""
    return {c.feature.id: c.feature.opposite_id for c in result.candidates}


def judge(case: DevCase, result) -> dict:
    """How one result fares: correct, asked, wrong direction (acted the opposite way)."""
    chosen = tuple(f.feature.id for f in result.features)
    acted = not result.needs_clarification and bool(chosen)
    out = {"line": case.line, "utterance": case.utterance, "group": case.group, "got": list(chosen),
           "asked": not acted, "reason": result.reason, "out_of_scope": result.out_of_scope,
           "turned": acted and any(c in case.confusable for c in chosen)}
    offered = tuple(f.feature.id for f in getattr(result, "offer", ()) or ())
    if case.expect is None:
        out["offered"] = not acted and bool(offered)  # a yes would move it
        out["correct"] = not acted and (result.out_of_scope or not case.out_of_scope)
        out["refused"] = not acted
        out["moved"] = acted
        out["named_unsupported"] = not acted and getattr(result, "reason", None) == "unsupported"
        return out
    accepted = (case.expect, *case.also)
    matched = acted and chosen in accepted
    opp = _opposites(result)
    wanted = {f for a in accepted for f in a}
    out["matched"] = matched
    out["wrong_direction"] = acted and any(opp.get(c) in wanted and c not in wanted for c in chosen)
    out["wrong"] = acted and not matched
    out["offered_right"] = not acted and offered in accepted
    out["offered_wrong_way"] = not acted and any(opp.get(c) in wanted and c not in wanted for c in offered)
    out["right_or_offered"] = matched or out["offered_right"]
    ok = matched
    if ok and case.intensity is not None:
        ok = all(abs(f.intensity - w) < 1e-9 for f, w in zip(result.features, case.intensity, strict=False))
    if ok and case.amount_m is not None:
        ok = all(f.amount is not None and abs(f.amount - m) < 1e-6
                 for f, m in zip(result.features, case.amount_m, strict=False))
    out["correct"] = ok
    return out


def evaluate_devset(matcher, cases: Sequence[DevCase]) -> dict:
    """Per-group accuracy and the safety rates, over the given cases (one model call).

    - accuracy[group]: fraction fully right (features in order, intensity/amount when
      given; for "clarify" lines: nothing applied, and flagged out of scope if expected)
    - match_accuracy: in-scope lines whose feature ids are exactly right (applied)
    - wrong_direction_rate: in-scope lines applied with the opposite of a wanted feature
    - wrong_applied_rate: in-scope lines applied with any wrong feature list
    - ask_rate: in-scope lines where it asked instead of acting
    - out_of_scope_refusal_rate: out-of-scope lines where nothing was applied
    - false_refusal_rate: in-scope lines flagged out of scope
    - acted_when_unclear_rate: "clarify" lines on which something was applied anyway
    """
    start = time.perf_counter()
    results = matcher.match_many([c.utterance for c in cases], [c.scene for c in cases])
    elapsed = time.perf_counter() - start
    rows = [judge(c, r) for c, r in zip(cases, results, strict=True)]
    by_group: dict[str, list[dict]] = defaultdict(list)
    for row in rows:
        by_group[row["group"]].append(row)
    in_scope = [r for r, c in zip(rows, cases, strict=True) if c.expect is not None]
    oos = [r for c, r in zip(cases, rows, strict=True) if c.out_of_scope]
    unclear = [r for c, r in zip(cases, rows, strict=True) if c.expect is None]
    refusable = [r for c, r in zip(cases, rows, strict=True) if c.expect is None and c.unsupported]
    near = [r for c, r in zip(cases, rows, strict=True) if c.confusable]

    def rate(items: list[dict], key: str) -> float | None:
        return None if not items else sum(bool(r.get(key)) for r in items) / len(items)

    return {
        "n": len(rows),
        "groups": {g: {"n": len(v), "accuracy": rate(v, "correct")} for g, v in sorted(by_group.items())},
        "accuracy": rate(rows, "correct"),
        "match_accuracy": rate(in_scope, "matched"),
        "wrong_direction_rate": rate(in_scope, "wrong_direction"),
        "wrong_applied_rate": rate(in_scope, "wrong"),
        "ask_rate": rate(in_scope, "asked"),
        "offered_right_rate": rate(in_scope, "offered_right"),
        "offered_wrong_way_rate": rate(in_scope, "offered_wrong_way"),
        "right_or_offered_rate": rate(in_scope, "right_or_offered"),
        "must_not_offered_rate": rate(unclear, "offered"),
        "out_of_scope_refusal_rate": rate(oos, "refused"),
        "false_refusal_rate": rate(in_scope, "out_of_scope"),
        "acted_when_unclear_rate": None if not unclear else sum(not r["asked"] for r in unclear) / len(unclear),
        "unsupported_moved_rate": rate(refusable, "moved"),
        "unsupported_named_rate": rate(refusable, "named_unsupported"),
        "near_miss_turned": None if not near else sum(bool(r["turned"]) for r in near),
        "near_miss_n": len(near),
        "seconds_per_correction": elapsed / max(1, len(rows)),
        "failures": [r for r in rows if not r["correct"]],
    }


def format_report(report: dict) -> str:
    def pct(x: float | None) -> str:
        return "  -  " if x is None else f"{100 * x:5.1f}%"

    lines = [f"{'group':<14} {'n':>4}  accuracy"]
    for g, v in report["groups"].items():
        lines.append(f"{g:<14} {v['n']:>4}  {pct(v['accuracy'])}")
    lines += [
        f"{'all':<14} {report['n']:>4}  {pct(report['accuracy'])}",
        "",
        f"in-scope matched to the right feature(s): {pct(report['match_accuracy'])}",
        f"in-scope applied in the wrong direction:  {pct(report['wrong_direction_rate'])}",
        f"in-scope applied with any wrong feature:  {pct(report['wrong_applied_rate'])}",
        f"in-scope asked instead of acting:         {pct(report['ask_rate'])}",
        f"  ... the right change offered (yes does it): {pct(report.get('offered_right_rate'))}",
        f"  ... a wrong-way change offered:           {pct(report.get('offered_wrong_way_rate'))}",
        f"in-scope right, or right after a yes:     {pct(report.get('right_or_offered_rate'))}",
        f"in-scope refused as out of scope:         {pct(report['false_refusal_rate'])}",
        f"out-of-scope refused:                     {pct(report['out_of_scope_refusal_rate'])}",
        f"'clarify' lines acted on anyway:          {pct(report['acted_when_unclear_rate'])}",
        f"'clarify' lines offered a change:         {pct(report.get('must_not_offered_rate'))}",
    ]
    if report.get("unsupported_moved_rate") is not None:
        lines += [
            f"unsupported/half-doable lines moved:      {pct(report['unsupported_moved_rate'])}",
            f"  ... refused naming what is unsupported: {pct(report['unsupported_named_rate'])}",
        ]
    if report.get("near_miss_n"):
        lines.append(f"near-miss real words read as direction:   {report['near_miss_turned']} of {report['near_miss_n']}")
    lines += [
        f"time per correction (batched):            {1000 * report['seconds_per_correction']:.2f} ms",
    ]
    return "\n".join(lines)


def shipped_matcher(*, use_words: bool = True, second_reader: bool = True):
    """(encoder, matcher) on the shipped manipulation phrases only, so a figure does not
    depend on phrases someone learned on this machine (the evaluation commands share it)."""
    from extract_chat.features.templates import load_pack
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    encoder = default_encoder()
    return encoder, Matcher(encoder, load_pack("manipulation", overlay=False), use_words=use_words,
                            second_reader=second_reader)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.devset", description=__doc__.split("\n")[0])
    p.add_argument("path", nargs="?", default=str(DEFAULT_DEVSET), help="dev set file (JSON Lines)")
    p.add_argument("--split", choices=(*SPLITS, "all"), default="all")
    p.add_argument("--failures", action="store_true", help="list the lines it got wrong")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--policy", choices=("words", "rules", "embedding"), default="words",
                   help="rules: without the learned reader's second opinion; embedding: the paper's "
                        "embedding-only policy (for before/after comparisons)")
    args = p.parse_args(argv)

    cases = load_devset(args.path)
    if args.split != "all":
        cases = [c for c in cases if c.split == args.split]
    encoder, matcher = shipped_matcher(use_words=args.policy != "embedding",
                                       second_reader=args.policy == "words")
    matcher.match_many(["warm up"], cases[0].scene)  # the first call pays for torch's warm-up
    report = evaluate_devset(matcher, cases)
    encoder.save()
    if args.json:
        print(json.dumps(report, indent=1))
        return 0
    print(format_report(report))
    if args.failures:
        for f in report["failures"]:
            print(f"  {f['line']:>4} [{f['group']}] {f['utterance']!r}: got {f['got'] or f['reason']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
