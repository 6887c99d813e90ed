import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
asks = [("slower", -1), ("slow down", -1), ("go slower", -1), ("ease off", -1), ("take it easy", -1), ("faster", 1), ("speed up", 1), ("go quicker", 1), ("hurry", 1),
        ("it's too fast", -1), ("way too quick", -1), ("it's too slow", 1), ("it crawls", 1), ("it's rushing", -1), ("it dawdles", 1)]
places = ["near the {o}", "by the {o}", "around the {o}", "past the {o}", "when passing the {o}", "as it passes the {o}", "going past the {o}", "next to the {o}", "close to the {o}", "round the {o}", "at the {o}", "over the {o}"]
objs = [("cup", "cup"), ("bowl", "bowl"), ("jug", "water jug"), ("apple", "apple")]
tails = ["", " please", ", cheers", " a bit", " though"]
lines = []
for (a, s), p, (o, full), t in itertools.product(asks, places, objs, tails):
    exp = f"obj_speed_{'increase' if s > 0 else 'decrease'}:{full}"
    lines.append((f"{a} {p.format(o=o)}{t}", exp))
    if t == "":
        lines.append((f"{p.format(o=o)}, {a}", exp))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _ in lines], scene)
c = collections.Counter()
for (l, exp), r in zip(lines, res):
    got = [f.feature.id for f in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; kind = "ASK"
    elif got == [exp]:
        c["right"] += 1; continue
    else:
        opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
        kind = "FLIP" if any(opp.split(":")[0] in g for g in got) else "WRONG"; c[kind.lower()] += 1
    print(kind, repr(l), got, r.reason)
print(c, file=sys.stderr)
