"""`extract-chat dataset generate`: write LaTTe-style samples as JSON lines.

The file is written to a temporary file beside the target and renamed at the end, so
an interrupted run never leaves a half-written dataset under the requested name. A file
that exists is refused unless `--force` is given: a dataset someone made is not replaced
by a typo in `-o`.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from extract_chat.atomic import atomic_open
from extract_chat.errors import UserInputError

PROGRESS_MIN_SAMPLES = 1000
"""Below this many samples the run is too short for a progress bar."""


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "dataset",
        help="generate LaTTe-style benchmark samples",
        description="Generate LaTTe-style benchmark samples with independent ground truth.",
    )
    actions = parser.add_subparsers(dest="dataset_command", metavar="ACTION")
    generate = actions.add_parser(
        "generate",
        help="write N samples as JSON lines",
        description="Write N LaTTe generator-format samples (one JSON object per line).",
    )
    generate.add_argument("--n", type=int, required=True, help="number of samples (> 0)")
    generate.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    generate.add_argument("-o", "--output", type=Path, required=True, help="output .jsonl file")
    generate.add_argument("--force", action="store_true", help="replace the output file if it exists")
    generate.set_defaults(func=run_generate)
    parser.set_defaults(func=lambda args: _missing_action(parser))


def _missing_action(parser: argparse.ArgumentParser) -> int:
    """`extract-chat dataset` alone: one usage line (exit 2) naming the actions."""
    parser.error("give an action: generate")
    return 2


def run_generate(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from extract_chat.evaluation.generator import generate_samples, sample_to_json

    if args.n <= 0:
        raise UserInputError(f"--n must be a positive number of samples, got {args.n}")
    output: Path = args.output
    folder = output.parent if str(output.parent) else Path(".")
    if not folder.is_dir():
        raise UserInputError(f"output folder {folder} does not exist; create it or pick another -o")
    if output.is_dir():
        raise UserInputError(f"-o {output} is a folder; give a file name")
    if output.exists() and not args.force:
        raise UserInputError(f"-o {output} already exists; add --force to replace it, or give a new file name")
    try:
        with (
            atomic_open(output) as out,
            tqdm(
                total=args.n,
                unit="sample",
                file=sys.stderr,
                disable=True if args.n < PROGRESS_MIN_SAMPLES else None,
            ) as bar,
        ):
            for sample in generate_samples(args.n, args.seed, progress=bar.update):
                out.write(json.dumps(sample_to_json(sample)))
                out.write("\n")
    except OSError as err:
        raise UserInputError(f"cannot write {output} ({err.strerror}); nothing was written") from None
    print(f"wrote {args.n} samples to {output}", file=sys.stderr)
    return 0
