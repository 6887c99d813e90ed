"""Round 13 analysis: on files held out of the reader's training, every line where the rules ask:
reason, the rules' top candidate, the reader's reading, the expected. Prints gate tallies."""
import sys, json
sys.path.insert(0, '.')
from pathlib import Path
from collections import Counter
import extract_chat.evaluation.train_reader as tr
import extract_chat.language.learned_reader as lr
import extract_chat.language.matcher as mm
from extract_chat.language.second_reading import why_not
from extract_chat.evaluation.devset import load_devset, shipped_matcher
held = sys.argv[1].split(',')
files = tr.tuning_files()
reader = tr.train([f for f in files if f.name not in held])
mm.shipped_reader = lambda: reader
enc, m = shipped_matcher()
rows = []
for f in held:
    cases = [c for c in load_devset(files[0].parent / f)]
    res = m.match_many([c.utterance for c in cases], [c.scene for c in cases])
    for c, r in zip(cases, res):
        if not r.needs_clarification:
            continue
        names = [o.name for o in c.scene.objects]
        rd = reader.read(c.utterance, names)
        top = r.candidates[0].feature if r.candidates else None
        topid = None if top is None else (top.template.id + ("" if top.object is None else ":" + top.object.name))
        exp = None if c.expect is None else ",".join(c.expect)
        gate = why_not(r.reason, r.unsupported, bool(r.offer), r.notes, c.utterance)
        rows.append(dict(f=f, u=c.utterance, exp=exp, reason=r.reason, top=topid, topscore=None if not r.candidates else round(float(r.candidates[0].score),3),
                         rl=rd.label, rp=round(rd.probability, 3), gate=gate, offer=[x.feature.id for x in r.offer]))
json.dump(rows, open(f"/work/notes/r13/asked_{held[0]}.json", "w"), indent=0)
print(len(rows), Counter(r['reason'] for r in rows))
