import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
parts = [("go higher", "z_cart_increase"), ("a bit slower", "speed_decrease"), ("further from the cup", "obj_distance_increase:cup"),
         ("closer to the bowl", "obj_distance_decrease:bowl"), ("move left", "y_cart_decrease"), ("faster near the apple", "obj_speed_increase:apple"),
         ("a touch forward", "x_cart_increase"), ("speed up", "speed_increase"), ("lower", "z_cart_decrease"), ("more to the right", "y_cart_increase"),
         ("keep away from the jug", "obj_distance_increase:water jug"), ("back a bit", "x_cart_decrease")]
joins = [" and ", ", then ", ", ", " and also ", " and then ", "; ", ". also ", " plus ", " as well as ", ", and "]
lines = []
for (a, ea), (b, eb), j in itertools.product(parts, parts, joins):
    if ea.split(":")[0].rsplit("_", 1)[0] == eb.split(":")[0].rsplit("_", 1)[0]:
        continue
    lines.append((a + j + b, [ea, eb]))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _ in lines], scene)
c = collections.Counter()
for (l, e), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if sorted(got) == sorted(e): c["right"] += 1; continue
    c["WRONG"] += 1; print("WRONG", repr(l), got)
print(c, file=sys.stderr)
