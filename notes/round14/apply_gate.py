"""Round 14: what `second_reading.may_apply` would have applied on the held-out pairs.

Reads /work/notes/r14/offers_<pair>.json, written by offers_heldout.py (the reader trained without
the pair), and counts, among the reader's offers, those the gate applies: right, wrong, must-not."""
import json
import sys

sys.path.insert(0, '.')
from extract_chat.language.learned_reader import Reading
from extract_chat.language.second_reading import may_apply

total = {"right": 0, "wrong": 0, "must-not": 0, "offers": 0, "offers right": 0}
for f in sys.argv[1:]:
    rows = [r for r in json.load(open(f)) if r['reader_offer']]
    n = {"right": 0, "wrong": 0, "must-not": 0}
    for r in rows:
        right = r['exp'] is not None and r['offer'] == r['exp'].split(',')
        total["offers"] += 1
        total["offers right"] += right
        if not may_apply(Reading(r['rl'], r['rp'], ()), r['reason'], r['u']):
            continue
        kind = "right" if right else ("must-not" if r['exp'] is None else "wrong")
        n[kind] += 1
        if kind != "right":
            print("   ", kind, r['u'])
    print(f, n)
    for k in n:
        total[k] += n[k]
print("all", total)
