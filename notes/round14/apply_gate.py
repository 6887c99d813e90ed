"""Round 14: what `second_reading.may_apply` would have applied on the held-out pairs.

Reads the offers_<pair>.json that offers_heldout.py writes (the reader trained without the pair),
and counts, among the reader's offers, those the gate applies: right, wrong, must-not. Run
offers_heldout.py in a checkout from BEFORE the gate (main ec16eed), where every reading is still an
offer, then this script in this round's checkout:

    (main)  python notes/round14/offers_heldout.py scope_report13.jsonl,scope_val13.jsonl   # and 12, 11
    (here)  python notes/round14/apply_gate.py /work/notes/r14/offers_scope_report1[123].jsonl.json

Round 14: 56 offers, 54 right; the gate applies 27, none wrong, none on a must-not line."""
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
        if not may_apply(Reading(r['rl'], r['rp'], ()), r['reason'], r['u'], r.get('names', ())):
            continue
        kind = "right" if right else ("must-not" if r['exp'] is None else "wrong")
        n[kind] += 1
        if kind != "right":
            print("   ", kind, r['u'])
    print(f, n)
    for k in n:
        total[k] += n[k]
print("all", total)
