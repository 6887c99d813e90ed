"""Sweep: corrections written as telegrams (STOP as the full stop), in capitals or not, one to three clauses; and stops
that are orders, which must stay refused. Prints lines that ask, flip or go wrong."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
# (state clause, order clause, expected): the state is the complaint, the order its remedy
pairs = [("too high", "lower", "z_cart_decrease"), ("too low", "higher", "z_cart_increase"),
         ("too fast", "slower", "speed_decrease"), ("too slow", "faster", "speed_increase"),
         ("too close to cup", "move away", "obj_distance_increase:cup"),
         ("too near the bowl", "further from bowl", "obj_distance_increase:bowl"),
         ("too far from apple", "closer to apple", "obj_distance_decrease:apple"),
         ("arm too far left", "go right", "y_cart_increase"), ("arm too far right", "go left", "y_cart_decrease"),
         ("path too high near jug", "lower there", None)]
shapes = ["{s} STOP {o} STOP", "{o} STOP", "{s} STOP {o} PLEASE STOP", "{s} STOP {s} STOP {o} STOP"]
cases = ["upper", "lower"]
lines = []
for (s, o, exp), shape, case in itertools.product(pairs, shapes, cases):
    if exp is None:
        continue
    line = shape.format(s=s, o=o)
    if shape == "{o} STOP" and len(o.split()) < 3:
        continue  # a one-word order then STOP is too short to be a telegram (`_shouted_single`): left to the stop
    lines.append((line.upper() if case == "upper" else line.lower(), exp))
# stops that are orders: refused (None)
for line in ["PLEASE STOP", "STOP STOP STOP", "GO LEFT AND STOP", "LOWER THEN STOP", "stop at the cup", "STOP AT THE CUP STOP",
             "PAUSE AT CUP STOP", "WAIT AT BOWL STOP THEN LOWER STOP", "go left, stop", "JUST STOP", "I SAID STOP",
             "slower and then stop", "TOO FAST STOP STOP NOW"]:
    lines.append((line, None))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _ in lines], scene)
c = collections.Counter()
for (l, exp), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if exp is None:
        if got:
            c["MOVED"] += 1; print("MOVED", repr(l), got)
        else:
            c["held"] += 1
        continue
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if got == [exp]:
        c["right"] += 1; continue
    opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
    k = "FLIP" if opp in got else "WRONG"; c[k] += 1; print(k, repr(l), got)
print(c, file=sys.stderr)
