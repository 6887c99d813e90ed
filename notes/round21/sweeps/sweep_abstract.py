"""Sweep: a level of something abstract said high or low beside an order; the order alone is wanted (no height).
And the arm's own height said high or low, which must stay a height. Prints lines that do otherwise."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
levels = ["the risk of hitting the {o} is high", "there's a high risk of a bump with the {o}",
          "the chance of it clipping the {o} is pretty high", "the odds of a knock on the {o} are high",
          "the danger to the {o} is too high", "my stress level is high watching the {o}",
          "the probability of contact with the {o} is unacceptably high", "the risk to the {o} is low, but still"]
orders = [("keep further from the {o}", "obj_distance_increase:{o}"), ("give the {o} more room", "obj_distance_increase:{o}"),
          ("slow down near the {o}", "obj_speed_decrease:{o}"), ("move away from it", "obj_distance_increase:{o}")]
objs = ["cup", "apple", "bowl", "water jug"]
lines = []
for lv, (order, exp), o in itertools.product(levels, orders, objs):
    lines.append((f"{lv.format(o=o)}, {order.format(o=o)}", exp.format(o=o)))
# the arm's own height: stays a height
for line, exp in [("it's too high near the cup", "z_cart_decrease"), ("the arm is way too high", "z_cart_decrease"),
                  ("it goes too low over the bowl", "z_cart_increase"), ("the path is high, bring it down", "z_cart_decrease"),
                  ("the speed is too high", "speed_decrease"), ("the speed is too low", "speed_increase")]:
    lines.append((line, exp))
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
