"""Retrospective: would a 'reader disagrees -> ask' gate have caught wrong-way / must-not moves on
a blind set, with the policy and reader of that round's start? Run with PYTHONPATH=<worktree>."""
import json, sys
from extract_chat.evaluation.devset import load_devset, judge, shipped_matcher
from extract_chat.language.learned_reader import shipped_reader
cases = load_devset(sys.argv[1])
cases = [c for c in cases if c.split == 'report'] if hasattr(cases[0], 'split') else cases
enc, m = shipped_matcher()
res = m.match_many([c.utterance for c in cases], [c.scene for c in cases])
rd = shipped_reader()
out = []
for c, r in zip(cases, res):
    j = judge(c, r)
    names = [o.name for o in c.scene.objects]
    reading = rd.read(c.utterance, names)
    kinds = [f.feature.template.id for f in r.features]
    out.append(dict(u=c.utterance, expect=None if c.expect is None else list(c.expect), got=j['got'], kinds=kinds,
                    asked=j['asked'], wrong_dir=j.get('wrong_direction', False), matched=j.get('matched'),
                    moved=j.get('moved'), label=reading.label, p=reading.probability, reason=r.reason,
                    offer=[f.feature.id for f in r.offer], offered_right=j.get('offered_right'),
                    offered_wrong_way=j.get('offered_wrong_way'), notes=list(r.notes)))
json.dump(out, open(sys.argv[2], 'w'), indent=0)
print(len(out))
