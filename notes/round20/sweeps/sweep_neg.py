"""Sweep: a state said with a negation or "less" (frame x state x object x wrap); print lines that flip, replace, or ask."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
# (state word, what is wanted when the state is denied)
states = [("fast", "speed_decrease"), ("quick", "speed_decrease"), ("slow", "speed_increase"),
          ("high", "z_cart_decrease"), ("low", "z_cart_increase"),
          ("close to the {o}", "obj_distance_increase:{o}"), ("near the {o}", "obj_distance_increase:{o}"),
          ("far from the {o}", "obj_distance_decrease:{o}")]
frames = ["don't go so {s}", "not so {s}", "don't be so {s}", "it shouldn't be this {s}", "less {s}",
          "not as {s}", "stop being so {s}", "no need to be so {s}", "quit being so {s}", "it doesn't need to be so {s}",
          "never this {s}", "don't get so {s}", "not this {s}, please", "nowhere near as {s}"]
objs = ["cup", "apple", "water jug", "bowl"]
wraps = ["{}", "{} please", "hey, {}", "{}, thanks"]
lines = []
for (s, exp), f, w in itertools.product(states, frames, wraps):
    for o in (objs if "{o}" in s else [None]):
        if f.startswith("less ") and s.startswith(("near", "close", "far")) and w != "{}":
            continue
        lines.append((w.format(f.format(s=s.format(o=o))), exp.format(o=o)))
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
