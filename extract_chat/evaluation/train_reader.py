"""Train the learned reader (`language.learned_reader`) on the language tuning files, or measure
it on files held out of its training.

    python -m extract_chat.evaluation.train_reader                 # retrain, write data/reader.npz
    python -m extract_chat.evaluation.train_reader --hold-out F... # train without F, report on F

Why a command and a committed file: the weights must be reproducible from the data in the
repository, and the assistant must not train (seconds, and scikit-learn) at start. A test checks
that the shipped file was trained on the shipped data (`data_hash`).
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import warnings
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import scipy.sparse

from extract_chat.atomic import atomic_open
from extract_chat.errors import UserInputError
from extract_chat.evaluation.devset import DevCase, load_devset
from extract_chat.evaluation.tuning_failures import tuning_files
from extract_chat.language.learned_reader import BLOCKS, READER_FILE, LearnedReader, reader_text

REGULARISATION = 4.0
"""Inverse L2 strength, chosen on set 11's validation set held out of training: 1, 4 and 16 tried;
4 read as many one-change lines right as 1 (94.7%) with more of them at p >= 0.6, 16 fewer (93.9%)."""
MIN_LINES_PER_TERM = 2


def label(case: DevCase) -> str:
    """The reader's label of a tuning line: its one feature kind, MULTI, or why nothing moves."""
    if case.expect is None:
        return "NO_unsupp" if case.unsupported or case.out_of_scope else "NO_clarify"
    if len(case.expect) > 1:
        return "MULTI"
    return case.expect[0].split(":")[0]


def data_hash(files: Sequence[Path]) -> str:
    digest = hashlib.sha256()
    for f in sorted(files, key=lambda p: p.name):
        digest.update(f.name.encode())
        digest.update(f.read_bytes())
    return digest.hexdigest()


def lines_of(files: Sequence[Path]) -> tuple[list[str], list[str]]:
    texts, labels = [], []
    for f in files:
        for case in load_devset(f):
            texts.append(reader_text(case.utterance, [o.name for o in case.scene.objects]))
            labels.append(label(case))
    return texts, labels


def train(files: Sequence[Path]) -> LearnedReader:
    from sklearn.feature_extraction.text import TfidfVectorizer
    from sklearn.linear_model import LogisticRegression

    texts, labels = lines_of(files)
    vectorizers = [TfidfVectorizer(analyzer=block, min_df=MIN_LINES_PER_TERM, sublinear_tf=True) for block in BLOCKS]
    x = scipy.sparse.hstack([v.fit_transform(texts) for v in vectorizers]).tocsr()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        model = LogisticRegression(C=REGULARISATION, max_iter=5000, class_weight="balanced").fit(x, labels)
    terms = [t for v in vectorizers for t in v.get_feature_names_out()]
    idf = np.concatenate([v.idf_ for v in vectorizers])
    return LearnedReader(terms, idf, model.coef_, model.intercept_, list(model.classes_), len(texts), data_hash(files))


def save(reader: LearnedReader, path: Path) -> None:
    """Write the weights whole or not at all (`atomic.atomic_open`): a crash never leaves half a reader."""
    with atomic_open(path, "wb") as f:
        np.savez_compressed(f, terms=np.array(reader.terms), idf=reader.idf.astype(np.float32),
                            coef=reader.coef.astype(np.float32), intercept=reader.intercept.astype(np.float32),
                            labels=np.array(reader.labels), trained_on=reader.trained_on, data_hash=reader.data_hash)


def report(reader: LearnedReader, files: Sequence[Path]) -> str:
    """How the reader alone does on held-out files, by the confidence the rescue uses."""
    rows = []
    for f in files:
        for case in load_devset(f):
            r = reader.read(case.utterance, [o.name for o in case.scene.objects])
            rows.append((label(case), r.label, r.probability))
    one = [(w, g, p) for w, g, p in rows if not w.startswith("NO_") and w != "MULTI"]
    out = [f"held out: {len(rows)} lines ({len(one)} one-change lines)",
           f"  one-change lines read right: {sum(w == g for w, g, _ in one) / max(1, len(one)):.1%}"]
    for floor in (0.6, 0.7, 0.8, 0.9):
        sure = [(w, g) for w, g, p in one if p >= floor]
        wrong_way = sum(w != g and w.rsplit("_", 1)[0] == g.rsplit("_", 1)[0] for w, g in sure)
        moved = sum(1 for w, g, p in rows if w.startswith("NO_") and p >= floor and not g.startswith("NO_") and g != "MULTI")
        out.append(f"  p >= {floor}: {len(sure)} one-change lines, right {sum(w == g for w, g in sure) / max(1, len(sure)):.1%}"
                   f", the other way {wrong_way}; must-not lines read as one change: {moved}")
    out.append(f"  labels: {dict(Counter(w for w, _, _ in rows))}")
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.train_reader", description=__doc__.split("\n")[0])
    parser.add_argument("--hold-out", nargs="*", default=[], metavar="FILE",
                        help="train without these files (names in extract_chat/data or paths) and report on them")
    parser.add_argument("--out", type=Path, default=None, help=f"where to write the weights (default {READER_FILE})")
    args = parser.parse_args(argv)
    try:
        files = tuning_files()
        held = [Path(h) if Path(h).is_file() else files[0].parent / h for h in args.hold_out]
        for h in held:
            if not h.is_file():
                raise UserInputError(f"--hold-out: no file {h}")
        if args.out is not None and not args.out.parent.is_dir():
            raise UserInputError(f"--out: no folder {args.out.parent} (create it, or name a file in an existing one)")
        train_files = [f for f in files if f.resolve() not in {h.resolve() for h in held}]
        reader = train(train_files)
        print(f"trained on {reader.trained_on} lines from {len(train_files)} files")
        if held:
            print(report(reader, held))
        if args.out is not None or not held:
            path = args.out or READER_FILE
            try:
                save(reader, path)
            except OSError as err:
                raise UserInputError(f"cannot write {path}: {err.strerror or err}") from None
            print(f"wrote {path}")
    except UserInputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
