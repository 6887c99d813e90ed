"""`extract-chat eval`: the paper's evaluation over LaTTe-style samples (or the dev set).

The work is in `extract_chat.evaluation.runner`; this module reads the arguments, shows
a progress bar on stderr, and prints either a table or one JSON object. A language dev
set file (JSON lines with "utterance" and "expect") is recognised and scored per group
instead, since it holds corrections, not trajectories.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from extract_chat.commands.common import (
    add_language_args,
    add_robot_arg,
    build_matcher,
    encoder_backend,
)

PAPER = {"overall": 0.8923, "dist": 0.8610, "cartesian": 0.9227,
         "dtw_overall": 2.639, "dtw_dist": 3.060, "dtw_cartesian": 2.210}
"""ExTraCT's reported numbers (65,261 LaTTe samples, speed removed)."""


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "eval",
        help="score the pipeline on LaTTe-style samples like the paper",
        description=(
            "Match and deform every sample of DATASET (a generated .jsonl file, a folder of "
            "LaTTe sample files, or one sample) and report the paper's accuracy per change "
            "type, the feature-matching accuracy, the clarification rate and DTW to the "
            "ground truth. A language dev set file is scored per group instead."
        ),
    )
    p.add_argument("dataset", metavar="DATASET", type=Path)
    p.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    p.add_argument("--limit", type=int, metavar="N", help="use only the first N samples")
    p.add_argument("--worst", type=int, default=10, metavar="K", help="list the K worst samples (default 10; 0: none)")
    p.add_argument("--regressions", action="store_true",
                   help="run both policies and list the samples the embedding-only policy got right "
                        "and ours gets wrong; exit 1 if there are any")
    p.add_argument("--policy", choices=("words", "embedding"), default="words",
                   help="words: embedding + direction words (default); embedding: the paper's embedding-only policy")
    add_language_args(p)
    add_robot_arg(p)
    p.set_defaults(func=run)


def build_eval_matcher(args: argparse.Namespace, task: str):
    """The app's matcher over the real model, with repeated queries encoded once."""
    from extract_chat.evaluation.runner import DedupingEncoder
    from extract_chat.language.encoder import default_encoder

    return build_matcher(args, task, encoder=DedupingEncoder(default_encoder(encoder_backend(args))),
                         use_words=getattr(args, "policy", "words") == "words")


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError
    from extract_chat.evaluation import runner

    if args.worst < 0:
        raise UserInputError(f"--worst must be 0 or more, got {args.worst}")
    if args.limit is not None and args.limit <= 0:
        raise UserInputError(f"--limit must be a positive number of samples, got {args.limit}")
    if args.regressions:
        return _run_regressions(args)
    if runner.is_devset_file(args.dataset):
        return _run_devset(args)
    scenes = runner.load_dataset(args.dataset, args.limit)
    robot = None
    spec = getattr(args, "robot", None)
    if spec is not None and spec.lower() != "none":
        from extract_chat.kinematics.robot import load_robot

        robot = load_robot(spec)
    matcher = build_eval_matcher(args, args.task or "manipulation")
    from tqdm import tqdm

    with tqdm(total=len(scenes), unit="sample", file=sys.stderr, desc="eval", disable=None) as bar:
        report = runner.evaluate(scenes, matcher, robot=robot, progress=bar.update)
    matcher.encoder.save()
    summary = report.summary()
    if args.json:
        print(json.dumps(summary))
        return 0
    print(format_table(summary, report))
    if args.worst:
        print()
        print(format_worst(report.worst(args.worst)))
    return 0


def _pct(x: float | None) -> str:
    return "    -" if x is None else f"{100 * x:5.1f}%"


def _num(x: float | None) -> str:
    return "    -" if x is None else f"{x:6.3f}"


def format_table(summary: dict, report) -> str:
    head = f"{'group':<14}{'n':>7}  {'accuracy':>8}  {'match':>6}  {'asked':>6}  {'DTW':>6}  {'DTW copy':>8}"
    lines = [head, "-" * len(head)]
    labels = {"dist": "dist", "cartesian": "cartesian", "speed": "speed", "paper_overall": "paper (d+c)",
              "novel": "novel text", "overall": "overall"}
    for key in ("dist", "cartesian", "speed", "paper_overall", "novel", "overall"):
        g = summary[key]
        lines.append(
            f"{labels[key]:<14}{g['n']:>7}  {_pct(g['accuracy']):>8}  {_pct(g['match_accuracy']):>6}  "
            f"{_pct(g['clarification_rate']):>6}  {_num(g['dtw']):>6}  {_num(g['dtw_input']):>8}"
        )
    cart = summary["cartesian"]
    if cart.get("dtw_wrong_axis") is not None and cart["dtw"] is not None:
        if abs(cart["dtw"] - cart["dtw_wrong_axis"]) < 1e-9:
            verdict = "nothing to check: no cartesian change was applied"
        else:
            verdict = "ok" if cart["dtw"] < cart["dtw_wrong_axis"] else "AXIS SWAPPED?"
        lines.append(f"axis check: cartesian DTW {cart['dtw']:.3f} vs same shift on a wrong axis "
                     f"{cart['dtw_wrong_axis']:.3f} ({verdict})")
    overall = summary["overall"]
    if overall["n_judged"] < overall["n"]:
        lines.append(f"{overall['n'] - overall['n_judged']} samples have no known intent (text outside "
                     f"the generator's grammar): counted, not judged")
    if overall.get("robot_feasible_rate") is not None:
        lines.append(f"robot {report.robot}: {_pct(overall['robot_feasible_rate'])} of applied results executable "
                     f"(a refused one keeps the input)")
    lines.append(
        f"paper (ExTraCT, 65,261 LaTTe samples): overall {100 * PAPER['overall']:.2f}%, "
        f"dist {100 * PAPER['dist']:.2f}%, cartesian {100 * PAPER['cartesian']:.2f}%, "
        f"DTW {PAPER['dtw_overall']:.3f} / {PAPER['dtw_dist']:.3f} / {PAPER['dtw_cartesian']:.3f}"
    )
    rate = overall["n"] / report.seconds if report.seconds > 0 else float("inf")
    lines.append(f"{overall['n']} samples in {report.seconds:.1f} s ({rate:.0f} samples/s)")
    return "\n".join(lines)


def format_worst(rows) -> str:
    if not rows:
        return "worst cases: none (every judged sample correct)"
    lines = ["worst cases (utterance | expected | got | confidence, DTW to ground truth):"]
    for r in rows:
        got = ", ".join(r.got) if r.got else f"asked ({r.reason})"
        conf = "-" if r.confidence is None else f"{r.confidence:.2f}"
        dtw = "-" if r.dtw is None else f"{r.dtw:.3f}"
        lines.append(f"  #{r.index} {r.utterance!r} | {', '.join(r.expected) or '?'} | {got} | {conf}, {dtw}")
    return "\n".join(lines)


def _run_regressions(args: argparse.Namespace) -> int:
    """What passed under the paper's embedding-only decision and fails under ours."""
    from extract_chat.evaluation import runner

    outcomes = {}
    for policy in ("embedding", "words"):
        args.policy = policy
        matcher = build_eval_matcher(args, args.task or "manipulation")
        if runner.is_devset_file(args.dataset):
            from extract_chat.language.devset import evaluate_devset, load_devset

            cases = load_devset(args.dataset)[: args.limit]
            failed = {r["line"] for r in evaluate_devset(matcher, cases)["failures"]}
            outcomes[policy] = {c.line: (c.line not in failed, c.utterance) for c in cases}
        else:
            scenes = runner.load_dataset(args.dataset, args.limit)
            rows = runner.evaluate(scenes, matcher).rows
            outcomes[policy] = {r.index: (bool(r.correct), r.utterance) for r in rows if r.correct is not None}
        matcher.encoder.save()
    before, after = outcomes["embedding"], outcomes["words"]
    regressed = [k for k in before if before[k][0] and not after[k][0]]
    fixed = sum(1 for k in before if not before[k][0] and after[k][0])
    out = {"n": len(before), "regressed": len(regressed), "fixed": fixed,
           "examples": [before[k][1] for k in regressed[:20]]}
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{out['n']} samples: {fixed} fixed and {len(regressed)} regressed by the direction-word policy "
              "against the embedding-only decision")
        for text in out["examples"]:
            print(f"  regressed: {text!r}")
    return 1 if regressed else 0


def _run_devset(args: argparse.Namespace) -> int:
    from extract_chat.language.devset import evaluate_devset, format_report, load_devset

    cases = load_devset(args.dataset)
    if args.limit is not None:
        cases = cases[: args.limit]
    matcher = build_eval_matcher(args, args.task or "manipulation")
    report = evaluate_devset(matcher, cases)
    matcher.encoder.save()
    if args.json:
        print(json.dumps(report))
        return 0
    print(format_report(report))
    if args.worst:
        print()
        print("failures:")
        for f in report["failures"][: args.worst]:
            print(f"  line {f['line']} [{f['group']}] {f['utterance']!r}: got {f['got'] or f['reason']}")
    return 0
