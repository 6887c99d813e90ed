"""Round 12: a list of fresh lines ("line|feature ids" or "line|ASK") on the demo scene, the rules alone beside the
whole policy (as first run, when the reader still acted; today an offer counts as asked). From the project root:
    PYTHONPATH=$PWD python notes/round12/runfresh.py notes/round12/fresh2.txt
"""
import sys; sys.path.insert(0, '.')
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
sc = load_scene('scenes/demo.json')
rows = [l.rstrip('\n').split('|') for l in open(sys.argv[1]) if l.strip()]
enc, rules = shipped_matcher(second_reader=False)
from extract_chat.language.matcher import Matcher
words = Matcher(rules.encoder, rules.pack, second_reader=True)
tot = {'rules': 0, 'words': 0}
for u, e in rows:
    want = None if e == 'ASK' else e.split(',')
    out = []
    for name, m in (('rules', rules), ('words', words)):
        r = m.match(u, sc)
        got = None if r.needs_clarification else [f.feature.id for f in r.features]
        ok = got == want
        tot[name] += ok
        out.append(f"{name}:{'ok ' if ok else 'BAD'} {got or r.reason}")
    print(' | '.join(out), '|', u)
print(tot, 'of', len(rows))
