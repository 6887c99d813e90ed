"""Round 22: would asking where the learned reader disagrees with the rules have caught the lines applied the
wrong way, or moved though they must not, on sets 19-21, and what would it cost?

Each set is read by its own round's start (policy and reader before the set was seen): a worktree per round
(19: 07ee074, 20: 34777fb, 21: 9baf4c7) and `disagree_read.py`, run in it, writes each line's rules decision and the
reader's top label and probability to /tmp/veto{19,20,21}.json:
    PYTHONPATH=WT HF_HUB_OFFLINE=1 python notes/round22/disagree_read.py extract_chat/data/scope_report19.jsonl /tmp/veto19.json
This script then applies `second_reading.disagreement` (today's) to those rows and counts what it would ask on (the
matcher's other conditions approximated: a flip by the rules' "(negated)" note; amounts, which it leaves alone, not
known here)."""
import json

from extract_chat.language.learned_reader import Reading
from extract_chat.language.second_reading import disagreement

total = {"ww": [0, 0], "mn": [0, 0], "right": [0, 0], "other_wrong": [0, 0]}
for r in (19, 20, 21):
    rows = json.load(open(f"/tmp/veto{r}.json"))
    for x in rows:
        if x["asked"] or len(x["kinds"]) != 1:
            continue
        kind = "mn" if x["expect"] is None else ("ww" if x["wrong_dir"] else ("right" if x["matched"] else "other_wrong"))
        verdict = disagreement(Reading(x["label"], x["p"], ()), x["kinds"][0], x["u"])
        # the matcher counts the other way only where the rules flipped a word: their notes say "(negated)" then
        hit = verdict == "no_change" or (verdict == "other_way" and any("(negated)" in n for n in x.get("notes", ())))
        total[kind][0] += hit
        total[kind][1] += 1
        if hit:
            print(r, kind, x["label"], round(x["p"], 2), x["kinds"], "|", x["u"])
for k, (h, n) in total.items():
    print(f"{k}: asked on {h} of {n} (one-change acts)")
