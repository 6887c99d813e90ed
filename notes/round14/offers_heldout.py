"""Round 14 analysis: with the reader trained WITHOUT the named files, every line of those files
where the matcher offers a change (the rules asked, the reader offered): the offer, the rules' top
candidate, the reader's probability, the expected. Written to /work/notes/r14/offers_<first>.json."""
import json
import sys
from collections import Counter

sys.path.insert(0, '.')
import extract_chat.evaluation.train_reader as tr
import extract_chat.language.matcher as mm
from extract_chat.evaluation.devset import load_devset, shipped_matcher

held = sys.argv[1].split(',')
files = tr.tuning_files()
reader = tr.train([f for f in files if f.name not in held])
mm.shipped_reader = lambda: reader
enc, m = shipped_matcher()
rows = []
for f in held:
    cases = list(load_devset(files[0].parent / f))
    res = m.match_many([c.utterance for c in cases], [c.scene for c in cases])
    for c, r in zip(cases, res):
        if not r.needs_clarification:
            continue
        names = [o.name for o in c.scene.objects]
        rd = reader.read(c.utterance, names)
        top = r.candidates[0].feature.id if r.candidates else None
        rows.append(dict(f=f, u=c.utterance, names=names, exp=None if c.expect is None else ",".join(c.expect), group=c.group,
                         reason=r.reason, finding=r.finding, top=top, rl=rd.label, rp=round(rd.probability, 3),
                         offer=[x.feature.id for x in r.offer], unsupported=list(r.unsupported),
                         reader_offer=any(n.startswith("second reading:") for n in r.notes)))
json.dump(rows, open(f"/work/notes/r14/offers_{held[0]}.json", "w"), indent=0)
print(len(rows), Counter(r['reason'] for r in rows), sum(r['reader_offer'] for r in rows))
