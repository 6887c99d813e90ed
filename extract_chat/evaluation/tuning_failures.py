"""The failures of every language tuning file, one list per file, for diffing two versions
of the policy: `python -m extract_chat.evaluation.tuning_failures [--out DIR]`.

Why: every policy change is accepted only if it adds no failure on any tuning file (all of
`extract_chat/data/`'s language files have been read, so their figures are fits, not
measurements: the blind sets measure). Before this module the lists were made by a shell
loop outside the repository; now the command the README cites is the one that produced
the figures. One model, one batched call per file; prints "file: failures of lines" and,
with --out, writes DIR/<file>.txt with one "line [group] 'utterance': got X" per failure,
sorted, so `diff -r OLD NEW` shows what a change broke or fixed."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from extract_chat.errors import UserInputError

DATA_DIR = Path(__file__).resolve().parents[1] / "data"
LANGUAGE_FILES = ("devset.jsonl", "reportset.jsonl", "scope_*.jsonl")
"""The language tuning files (the amounts, refs and dialogue files have their own judges)."""


def tuning_files(data_dir: Path = DATA_DIR) -> list[Path]:
    found = sorted({p for pattern in LANGUAGE_FILES for p in data_dir.glob(pattern)})
    if not found:
        raise UserInputError(f"no language tuning files (devset.jsonl, reportset.jsonl, scope_*.jsonl) in {data_dir}")
    return found


def failure_lines(report: dict) -> list[str]:
    """The devset judge's failures as sortable lines (the same as `devset --failures`)."""
    return sorted(f"{f['line']:>6} [{f['group']}] {f['utterance']!r}: got {f['got'] or f['reason']}"
                  for f in report["failures"])


def main(argv: Sequence[str] | None = None) -> int:
    from extract_chat.evaluation.devset import evaluate_devset, load_devset, shipped_matcher

    p = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.tuning_failures",
                                description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, help="write one failure list per file into this directory")
    p.add_argument("--data", type=Path, default=DATA_DIR, help="the directory of the language files")
    args = p.parse_args(argv)
    try:
        files = tuning_files(args.data)
        if args.out is not None:
            args.out.mkdir(parents=True, exist_ok=True)
        encoder, matcher = shipped_matcher()
        total = 0
        for path in files:
            cases = load_devset(path)
            lines = failure_lines(evaluate_devset(matcher, cases))
            total += len(lines)
            print(f"{path.stem}: {len(lines)} failures of {len(cases)} lines")
            if args.out is not None:
                (args.out / f"{path.stem}.txt").write_text("".join(line + "\n" for line in lines), encoding="utf-8")
        encoder.save()
    except (UserInputError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"total: {total} failures in {len(files)} files")
    return 0


if __name__ == "__main__":
    sys.exit(main())
