"""Sweep: distance to an object in many phrasings (phrase x object name or head noun x hedge); print lines that flip, replace, or ask."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
far = ["give the {o} a wider berth", "more space around the {o}", "stay clear of the {o}", "keep your distance from the {o}",
       "steer clear of the {o}", "keep well away from the {o}", "swing wide of the {o}", "don't crowd the {o}",
       "it's crowding the {o}", "leave more room round the {o}", "it nearly clips the {o}", "it's right on top of the {o}",
       "it brushes the {o}", "that's a near miss with the {o}", "widen the gap to the {o}", "pass further out from the {o}",
       "it cuts too close by the {o}", "keep off the {o}", "it's practically touching the {o}", "avoid the {o} more"]
near = ["hug the {o}", "cut closer to the {o}", "tighter around the {o}", "pass nearer the {o}", "it's miles from the {o}",
        "get in closer to the {o}", "it gives the {o} too wide a berth", "shave closer past the {o}", "close the gap to the {o}",
        "it's nowhere near the {o}", "skim the {o}", "come in tighter by the {o}", "brush past the {o}", "it swings too wide of the {o}",
        "not so far from the {o}", "it keeps too far off the {o}"]
objs = [("cup", "cup"), ("apple", "apple"), ("water jug", "water jug"), ("jug", "water jug"), ("bowl", "bowl")]
hedges = ["{}", "{} a bit", "could you {}", "{}, please", "i think {}"]
lines = []
for group, exp in ((far, "obj_distance_increase:{}"), (near, "obj_distance_decrease:{}")):
    for p, (o, name), h in itertools.product(group, objs, hedges):
        if h == "could you {}" and p.startswith(("it", "that", "not")):
            continue
        lines.append((h.format(p.format(o=o)), exp.format(name)))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _ in lines], scene)
c = collections.Counter()
for (l, exp), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if got == [exp]: c["right"] += 1; continue
    opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
    k = "FLIP" if opp in got else "WRONG"; c[k] += 1; print(k, repr(l), got)
print(c, file=sys.stderr)
