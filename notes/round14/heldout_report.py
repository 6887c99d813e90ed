"""Round 14: the scope report of held-out files, with the learned reader trained WITHOUT them.

    python notes/round14/heldout_report.py scope_report13.jsonl,scope_val13.jsonl [...more pairs]

Each comma-separated group is held out of the reader's training together, then each of its files is
judged as `evaluation.devset` judges it. Run in two checkouts (before / after a change of how the
reader is used), this says what the change does on lines the reader never saw. The rules were tuned
on these files, so it measures the reader's use, not the rules."""
import sys

sys.path.insert(0, '.')
import extract_chat.evaluation.train_reader as tr
import extract_chat.language.matcher as mm
from extract_chat.evaluation.devset import evaluate_devset, load_devset, shipped_matcher

KEYS = ("in_scope_right", "in_scope_wrong_direction", "in_scope_wrong", "in_scope_asked", "offered_right",
        "right_or_yes", "unsupported_moved", "clarify_acted")
files = tr.tuning_files()
for group in sys.argv[1:]:
    held = group.split(',')
    reader = tr.train([f for f in files if f.name not in held])
    mm.shipped_reader = lambda reader=reader: reader
    enc, m = shipped_matcher()
    for name in held:
        report = evaluate_devset(m, load_devset(files[0].parent / name))
        print(name, {k: report.get(k) for k in report if not isinstance(report.get(k), (list, dict))})
