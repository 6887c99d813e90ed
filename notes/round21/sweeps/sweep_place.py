"""Sweep: a part that only says where or warns ("warning light near the X", "careful with the X", "it scrapes past the
X") beside one change at that same thing; the change alone is wanted. And the same openings beside a change of another
thing or axis, which must not take the opening as a distance of its own the wrong way. Prints lines that do otherwise."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
openings = ["warning light near the {o}", "severe weather near the {o}", "careful with the {o}", "kuidado with the {o}",
            "mind the {o}", "it scrapes past the {o}", "it oversteps near the {o}", "gently near the {o}"]
changes = [("it goes too fast there", "obj_speed_decrease:{o}"), ("slow down near the {o}", "obj_speed_decrease:{o}"),
           ("keep further from the {o}", "obj_distance_increase:{o}"), ("give the {o} more room", "obj_distance_increase:{o}"),
           ("it rushes past the {o}", "obj_speed_decrease:{o}")]
objs = ["cup", "apple", "bowl", "water jug"]
lines = []
for op, (ch, exp), o in itertools.product(openings, changes, objs):
    if op.startswith("it ") and ch.startswith("it "):
        continue
    if op.startswith("gently") and "distance" in exp:
        continue  # "gently near the cup" is itself a slower there: not a place only
    lines.append((f"{op.format(o=o)}, {ch.format(o=o)}", exp.format(o=o)))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _ in lines], scene)
c = collections.Counter()
for (l, exp), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if got == [exp]:
        c["right"] += 1; continue
    opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
    k = "FLIP" if opp in got else "WRONG"; c[k] += 1; print(k, repr(l), got)
print(c, file=sys.stderr)
