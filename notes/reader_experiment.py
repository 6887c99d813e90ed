"""The learned reader tried in round 6 and dropped (README, "Round 6"): a logistic regression
on the frozen MiniLM embedding, trained on the older tuning files, tested on set 5 and its
validation set. Prints the lines the rules asked about where the reader agrees with the policy's
top candidate, the must-not lines where it would move, and the veto check on acted lines.

    PYTHONPATH=$PWD python notes/reader_experiment.py
(from the project root, on main as of fb6f327; scikit-learn comes with sentence-transformers)
"""
import sys, collections, numpy as np
sys.path.insert(0, '.')
from extract_chat.evaluation.devset import load_devset, judge
from extract_chat.language.encoder import default_encoder
from extract_chat.language.typos import correct_typos
from extract_chat.features.templates import load_pack
from extract_chat.language.matcher import Matcher
from sklearn.linear_model import LogisticRegression
D = 'extract_chat/data/'
TRAIN = ['devset', 'reportset', 'scope_tune', 'scope_report2', 'scope_report3', 'scope_report4']
TEST = ['scope_report5', 'scope_val5']
kind = lambda f: f.split(':')[0]
def label(c):
    if c.expect is None: return 'none'
    return kind(c.expect[0]) if len(c.expect) == 1 else None
def text(c):
    names = [o.name for o in c.scene.objects]
    t, _ = correct_typos(c.utterance, names); t = t.lower()
    for n in sorted(names, key=lambda n: -len(n)): t = t.replace(n.lower(), 'the thing')
    return t
enc = default_encoder()
E = lambda ts: np.asarray(enc.encode_query(list(ts)))
tr = [c for f in TRAIN for c in load_devset(D + f + '.jsonl') if label(c)]
clf = LogisticRegression(C=4, max_iter=4000, class_weight='balanced').fit(E([text(c) for c in tr]), [label(c) for c in tr])
m = Matcher(enc, load_pack('manipulation', overlay=False))
te = [c for f in TEST for c in load_devset(D + f + '.jsonl')]
res = m.match_many([c.utterance for c in te], [c.scene for c in te])
P = clf.predict_proba(E([text(c) for c in te])); pred = clf.classes_[P.argmax(1)]; conf = P.max(1)
first_before = first_after = nask = 0
agree = collections.Counter()
for c, r, p, q in zip(te, res, pred, conf):
    j = judge(c, r)
    top = kind(r.candidates[0].feature.id) if r.candidates else None
    if c.expect is not None and len(c.expect) == 1 and j['asked']:
        nask += 1; want = kind(c.expect[0])
        first_before += top == want; first_after += p == want
        if p == top:
            agree[('in', p == want, q >= 0.5, q >= 0.7)] += 1
            print(f'  IN  agree {q:.2f} {"OK " if p==want else "BAD"} {p:22s} {r.reason:16s} {c.utterance!r}')
    if c.expect is None and p == top and p != 'none':
        agree[('mn', q >= 0.5, q >= 0.7)] += 1
        print(f'  MN  agree {q:.2f} {p:22s} {r.reason:16s} {c.utterance!r}')
print('asked in-scope', nask, 'first option right: embedding', first_before, 'reader', first_after)
print(agree)
print('--- veto check on acted lines')
vc = collections.Counter()
for c, r, p, q in zip(te, res, pred, conf):
    j = judge(c, r)
    if j['asked'] or len(r.features) != 1: continue
    got = kind(r.features[0].feature.id)
    for thr in (0.6, 0.8, 0.9):
        if p != got and q >= thr:
            vc[(thr, 'right-act' if j['correct'] else 'WRONG-act')] += 1
            if thr == 0.8: print(f'  veto {q:.2f} reader {p:22s} got {got:22s} ok={j["correct"]} {c.utterance!r}')
print(sorted(vc.items()))
sing = [(c, p) for c, p in zip(te, pred) if c.expect is not None and len(c.expect) == 1]
print('reader alone, one-feature lines right: %d of %d' % (sum(p == kind(c.expect[0]) for c, p in sing), len(sing)))
