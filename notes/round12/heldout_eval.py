"""Round 12: the whole policy (rules + the learned reader's offers) on tuning files held out of the READER's
training (the rules were tuned on them; the reader never saw them). From the project root:

    PYTHONPATH=$PWD python notes/round12/heldout_eval.py scope_report11.jsonl,scope_val11.jsonl \
        scope_val11.jsonl,scope_report11.jsonl
(first argument: the files the reader is trained without; second: the files to report on)
"""
import sys
sys.path.insert(0, '.')
from pathlib import Path
import extract_chat.evaluation.train_reader as tr
import extract_chat.language.learned_reader as lr
import extract_chat.language.matcher as mm
from extract_chat.evaluation.devset import load_devset, evaluate_devset, format_report, shipped_matcher
held = sys.argv[1].split(','); evalf = sys.argv[2].split(',')
files = tr.tuning_files()
reader = tr.train([f for f in files if f.name not in held])
mm.shipped_reader = lambda: reader
enc, m = shipped_matcher()
for f in evalf:
    p = Path(f) if '/' in f else files[0].parent / f
    cases = [c for c in load_devset(p) if c.split == 'report']
    rep = evaluate_devset(m, cases)
    print('==', f); print(format_report(rep))
    if len(sys.argv) > 3:
        for x in rep['failures']: print(f"  {x['line']:>4} [{x['group']}] {x['utterance']!r}: got {x['got'] or x['reason']}")
