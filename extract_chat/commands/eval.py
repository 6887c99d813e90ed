"""`extract-chat eval`: score the pipeline on LaTTe-style samples (or the dev set).

The work is in `extract_chat.evaluation` (`runner` runs the pipeline, `judge` reads each
sample's ground truth, `tables` prints); this module reads the arguments, shows a
progress bar on stderr, and dispatches on the kind of file (`loading.file_kind`): each
kind has one function that scores it (`SCORERS`) and, if `--regressions` applies to it,
one that gives per-line outcomes (`OUTCOMES`), so a new kind of file is an entry or two
in the tables below.
A dialogue dev set (JSON lines with "turns") is run script by script in fresh sessions
(`extract_chat.evaluation.dialogues`).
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


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "eval",
        help="score the pipeline on LaTTe-style samples like the paper",
        description=(
            "Match and deform every sample of DATASET (a generated .jsonl file, a folder of "
            "LaTTe sample files, or one sample) and judge each output against the sample's "
            "ground truth: right when it changes the way the ground truth does. Also reports "
            "the feature-matching accuracy, the clarification rate and DTW to the ground "
            "truth. A language dev set file is scored per group instead, and an amounts dev set "
            "(lines with \"amounts\") by the applied magnitudes."
        ),
    )
    p.add_argument("dataset", metavar="DATASET", type=Path)
    out = p.add_mutually_exclusive_group()
    out.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    out.add_argument("--markdown", action="store_true",
                     help="run both policies and print the README's accuracy table (samples only)")
    p.add_argument("--limit", type=int, metavar="N", help="use only the first N samples")
    p.add_argument("--worst", type=int, default=10, metavar="K", help="list the K worst samples (default 10; 0: none)")
    p.add_argument("--regressions", action="store_true",
                   help="run both policies and list the samples the embedding-only policy got right "
                        "and ours gets wrong; exit 1 if there are any")
    p.add_argument("--split", choices=("tune", "report", "all"), default="all",
                   help="dev sets only (language, amounts, referring-expression, dialogue): score this half; "
                        "LaTTe samples have no halves")
    p.add_argument("--policy", choices=("words", "rules", "embedding"), default="words",
                   help="words: embedding + direction words + the learned reader where they ask (default); "
                        "rules: without the learned reader; embedding: the paper's embedding-only policy")
    add_language_args(p)
    add_robot_arg(p)
    p.set_defaults(func=run)


def build_eval_matcher(args: argparse.Namespace, task: str):
    """The app's matcher over the real model (`CachedEncoder.encode_query` encodes a text
    repeated in a chunk once; generated sets repeat their texts a lot)."""
    from extract_chat.language.encoder import default_encoder

    return build_matcher(args, task, encoder=default_encoder(encoder_backend(args)),
                         use_words=getattr(args, "policy", "words") != "embedding",
                         second_reader=getattr(args, "policy", "words") == "words")


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError
    from extract_chat.evaluation import loading

    if args.worst < 0:
        raise UserInputError(f"--worst must be 0 or more, got {args.worst}")
    if args.limit is not None and args.limit <= 0:
        raise UserInputError(f"--limit must be a positive number of samples, got {args.limit}")
    kind = loading.file_kind(args.dataset)
    if args.split != "all" and kind == loading.SAMPLES and args.dataset.exists():
        raise UserInputError(f"--split picks the tune or report half of a dev set; {args.dataset} holds LaTTe "
                             "samples, which have no halves (use --limit N for fewer)")
    if args.markdown and kind != loading.SAMPLES:
        raise UserInputError(f"--markdown prints the LaTTe table; {args.dataset} holds no LaTTe samples (it is a {kind} dev set)")
    if args.regressions and kind in OUTCOMES:
        return _run_regressions(args, kind)
    if args.markdown:
        return _run_markdown(args)
    return SCORERS[kind](args)


# --- LaTTe samples -----------------------------------------------------------------------


def _evaluate_samples(args: argparse.Namespace, scenes, *, robot=None):
    """One run of the runner over `scenes` with the policy in `args`, progress on stderr."""
    from tqdm import tqdm

    from extract_chat.evaluation import runner

    matcher = build_eval_matcher(args, args.task or "manipulation")
    with tqdm(total=len(scenes), unit="sample", file=sys.stderr, desc=f"eval ({args.policy})",
              disable=None) as bar:
        report = runner.evaluate(scenes, matcher, robot=robot, progress=bar.update)
    matcher.encoder.save()
    return report


def _run_samples(args: argparse.Namespace) -> int:
    from extract_chat.evaluation import loading, tables

    scenes = loading.load_dataset(args.dataset, args.limit)
    robot = None
    spec = getattr(args, "robot", None)
    if spec is not None and spec.lower() != "none":
        from extract_chat.kinematics.robot import load_robot

        robot = load_robot(spec)
    report = _evaluate_samples(args, scenes, robot=robot)
    summary = report.summary()
    if args.json:
        print(json.dumps(summary))
        return 0
    print(tables.format_table(summary, report))
    if args.worst:
        print()
        print(tables.format_worst(report.worst(args.worst)))
    return 0


def _sample_outcomes(args: argparse.Namespace) -> dict:
    """Per sample index: (judged right, text), for the judged samples."""
    from extract_chat.evaluation import loading

    return _judged(_evaluate_samples(args, loading.load_dataset(args.dataset, args.limit)))


def _judged(report) -> dict:
    """Per judged sample index: (right, text); samples without ground truth are left out."""
    return {r.index: (bool(r.correct), r.utterance) for r in report.rows if r.correct is not None}


def _run_markdown(args: argparse.Namespace) -> int:
    """The README's table: both policies over the same samples, one command."""
    from extract_chat.evaluation import loading, tables

    scenes = loading.load_dataset(args.dataset, args.limit)
    summaries, outcomes = {}, {}
    for policy in ("embedding", "words"):
        args.policy = policy
        report = _evaluate_samples(args, scenes)
        summaries[policy] = report.summary()
        outcomes[policy] = _judged(report)
    print(tables.markdown_table(summaries["words"], summaries["embedding"], _compare(outcomes)))
    return 0


# --- the language dev set ----------------------------------------------------------------


def _devset_report(args: argparse.Namespace) -> tuple[list, dict]:
    """The language dev set's lines (`_devset_cases`) and their report under `args`' policy."""
    from extract_chat.evaluation.devset import evaluate_devset

    cases = _devset_cases(args)
    matcher = build_eval_matcher(args, args.task or "manipulation")
    report = evaluate_devset(matcher, cases)
    matcher.encoder.save()
    return cases, report


def _run_devset(args: argparse.Namespace) -> int:
    from extract_chat.evaluation.devset import format_report

    _, report = _devset_report(args)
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


def _devset_cases(args: argparse.Namespace) -> list:
    """The language dev set's lines in `--split` (all by default), the first `--limit`."""
    from extract_chat.errors import UserInputError
    from extract_chat.evaluation.devset import load_devset

    cases = load_devset(args.dataset)
    half = _half(args)
    if half is not None:
        cases = [c for c in cases if c.split == half]
        if not cases:
            raise UserInputError(f"{args.dataset} has no lines in the {half} half")
    return cases[: args.limit]


def _half(args: argparse.Namespace) -> str | None:
    """The dev set's split to run (None: both)."""
    return None if args.split in (None, "all") else args.split


def _dialogue_summary(args: argparse.Namespace, *, progress: bool = False) -> tuple[list, dict]:
    """The dialogue scripts in `--split` (the first `--limit`), each run in a fresh session
    under `args`' policy, and their summary; `progress` shows a bar on stderr."""
    from tqdm import tqdm

    from extract_chat.evaluation import dialogues

    scripts = dialogues.load_dialogues(args.dataset, _half(args))[: args.limit]
    matcher = build_eval_matcher(args, args.task or "manipulation")
    with tqdm(total=len(scripts), unit="script", file=sys.stderr, desc="dialogues",
              disable=None if progress else True) as bar:
        summary = dialogues.evaluate_dialogues(scripts, matcher, base=args.dataset.parent,
                                               task=args.task or "manipulation", templates_dir=args.templates,
                                               robot=args.robot or "none", progress=bar.update)
    matcher.encoder.save()
    return scripts, summary


def _run_dialogues(args: argparse.Namespace) -> int:
    from extract_chat.evaluation import dialogues

    _, summary = _dialogue_summary(args, progress=True)
    if args.json:
        print(json.dumps(summary))
        return 0
    print(dialogues.format_report(summary))
    if args.worst:
        print()
        print(dialogues.format_failures(summary, args.worst))
    return 0


def _dialogue_outcomes(args: argparse.Namespace) -> dict:
    """Per dialogue script: (every turn right, its id)."""
    scripts, summary = _dialogue_summary(args)
    wrong = {f["id"] for f in summary["failures"]}
    return {s.id: (s.id not in wrong, s.id) for s in scripts}


def _devset_outcomes(args: argparse.Namespace) -> dict:
    """Per dev set line: (passed, utterance)."""
    cases, report = _devset_report(args)
    failed = {r["line"] for r in report["failures"]}
    return {c.line: (c.line not in failed, c.utterance) for c in cases}


# --- dispatch ------------------------------------------------------------------------------

def _run_amounts(args: argparse.Namespace) -> int:
    from extract_chat.evaluation.amounts import run as run_amounts

    return run_amounts(args.dataset, split=args.split, as_json=args.json, failures=args.worst)


def _run_references(args: argparse.Namespace) -> int:
    from extract_chat.evaluation.references import main as run_references

    argv = [str(args.dataset), "--split", args.split] + (["--json"] if args.json else [])
    return run_references(argv + (["--failures"] if args.worst else []))


SCORERS = {"samples": _run_samples, "devset": _run_devset, "amounts": _run_amounts, "references": _run_references,
           "dialogues": _run_dialogues}
"""File kind (`loading.file_kind`) -> the function that scores and prints it."""
OUTCOMES = {"samples": _sample_outcomes, "devset": _devset_outcomes, "dialogues": _dialogue_outcomes}
"""File kind -> per-item outcomes {key: (right, text)} under the policy in args."""


def _compare(outcomes: dict) -> dict:
    """What the direction-word policy fixed and broke against the embedding-only one."""
    before, after = outcomes["embedding"], outcomes["words"]
    regressed = [k for k in before if before[k][0] and k in after and not after[k][0]]
    fixed = sum(1 for k in before if not before[k][0] and k in after and after[k][0])
    return {"n": len(before), "regressed": len(regressed), "fixed": fixed,
            "examples": [before[k][1] for k in regressed[:20]]}


def _run_regressions(args: argparse.Namespace, kind: str) -> int:
    """What passed under the paper's embedding-only decision and fails under ours."""
    outcomes = {}
    for policy in ("embedding", "words"):
        args.policy = policy
        outcomes[policy] = OUTCOMES[kind](args)
    out = _compare(outcomes)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{out['n']} samples: {out['fixed']} fixed and {out['regressed']} regressed by the direction-word "
              "policy against the embedding-only decision")
        for text in out["examples"]:
            print(f"  regressed: {text!r}")
    return 1 if out["regressed"] else 0
