"""Sweep: complaint frame x degree x state x joiner x remedy; print lines that flip, replace, or ask."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
frames = ["it's {d}{s}", "its {d}{s}", "it is {d}{s}", "this is {d}{s}", "the arm is {d}{s}", "it {d}{s}", "{d}{s}", "it moves {d}{s2}", "it's going {d}{s2}", "honestly it's {d}{s}"]
degrees = ["too ", "so ", "way too ", "really ", "far too ", "a bit too ", "very ", "kind of "]
states = [("slow", "slowly", "speed_increase", ["faster", "speed it up", "quicker please", "pick up the pace"]),
          ("fast", "fast", "speed_decrease", ["slower", "slow it down", "ease off", "calm it down"]),
          ("high", None, "z_cart_decrease", ["lower", "bring it down", "drop it a bit", "go lower"]),
          ("low", None, "z_cart_increase", ["higher", "lift it", "raise it a bit", "go up a bit"]),
          ("close to the cup", None, "obj_distance_increase:cup", ["further away", "back off", "give it more room", "move away from it"]),
          ("far from the cup", None, "obj_distance_decrease:cup", ["closer", "get nearer", "move in closer", "bring it closer to it"])]
joiners = [", ", ". ", " - ", " so ", "... ", "! ", ", please ", " and "]
lines = []
for f, d, (s, s2, exp, rems), j in itertools.product(frames, degrees, states, joiners):
    if "{s2}" in f and s2 is None:
        continue
    for r in rems[:2] if j not in (", ",) else rems:
        lines.append((f.format(d=d, s=s, s2=s2 or s) + j + r, exp))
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
        kind = "FLIP" if opp in got else "WRONG"
        c[kind.lower()] += 1
    print(kind, repr(l), got, r.reason)
print(c, file=sys.stderr)
