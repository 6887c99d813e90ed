import sys
sys.path.insert(0,'.')
from pathlib import Path
from extract_chat.evaluation.devset import load_devset, shipped_matcher
enc, m = shipped_matcher()
for f in sys.argv[1:]:
    cases=[c for c in load_devset(Path(f)) if c.expect is None]
    res=m.match_many([c.utterance for c in cases],[c.scene for c in cases])
    n=0
    for c,r in zip(cases,res):
        if r.offer and any(x.startswith("second reading:") for x in r.notes):
            n+=1; print(f"  [{c.group}] {c.utterance[:90]!r} -> {[x.feature.id for x in r.offer]} ({r.reason}) unsupp={list(c.unsupported)[:2]}")
    print(f, "must-not lines:", len(cases), "reader offers:", n)
