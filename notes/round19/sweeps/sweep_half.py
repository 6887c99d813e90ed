import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
doable = ["go higher", "a bit slower", "further from the cup", "closer to the bowl", "move left", "faster near the apple", "lower it 2 cm", "speed up"]
undo = ["pause at the cup", "grab the apple", "open the gripper", "tilt the tool down", "do a loop round the bowl", "wait two seconds", "start from the bowl",
        "stop at the jug", "put the cup down", "pick up the bowl", "spin the wrist", "shake it a bit", "end above the apple", "wiggle near the cup",
        "then come back to the start", "keep the tool level", "rotate the gripper", "go round in a circle", "accelerate towards the end", "release the apple"]
joins = [" and ", ", then ", ", ", " but also ", " and then ", "; ", ". also ", " while you "]
lines = []
for d, u, j in itertools.product(doable, undo, joins):
    uu = u if not j.endswith("you ") else u
    lines.append(d + j + uu)
    if j in (" and ", ", ", ", then "):
        lines.append(u + j + d)
print(len(lines), file=sys.stderr)
res = m.match_many(lines, scene)
c = collections.Counter()
for l, r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if r.needs_clarification or not got:
        c["held"] += 1; continue
    c["MOVED"] += 1; print("MOVED", repr(l), got)
print(c, file=sys.stderr)
