import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
KB = ["qwertyuiop", "asdfghjkl", "zxcvbnm"]
def near(c):
    for r, row in enumerate(KB):
        if c in row:
            i = row.index(c); out = set()
            for rr in (r - 1, r, r + 1):
                if 0 <= rr < 3:
                    for j in (i - 1, i, i + 1):
                        if 0 <= j < len(KB[rr]) and KB[rr][j] != c: out.add(KB[rr][j])
            return out
    return set()
def typos(w):
    out = set()
    for i in range(len(w) - 1): out.add(w[:i] + w[i+1] + w[i] + w[i+2:])
    for i in range(1, len(w)): out.add(w[:i] + w[i+1:])
    for i in range(len(w)): out.add(w[:i] + w[i] + w[i:])
    for i in range(1, len(w)):
        for c in near(w[i]): out.add(w[:i] + c + w[i+1:])
    out.discard(w)
    return sorted(out)
words = {"higher": ("go {} please", "z_cart_increase"), "lower": ("a bit {} please", "z_cart_decrease"),
         "left": ("move it {} a bit", "y_cart_decrease"), "right": ("move it {} a bit", "y_cart_increase"),
         "faster": ("{} please", "speed_increase"), "slower": ("{} please", "speed_decrease"),
         "quicker": ("a bit {}", "speed_increase"), "closer": ("{} to the cup", "obj_distance_decrease:cup"),
         "further": ("{} from the cup", "obj_distance_increase:cup"), "forward": ("move it {} a bit", "x_cart_increase"),
         "backward": ("move it {} a bit", "x_cart_decrease"), "upwards": ("move it {} a bit", "z_cart_increase"),
         "downwards": ("move it {} a bit", "z_cart_decrease"), "nearer": ("get {} to the bowl", "obj_distance_decrease:bowl"),
         "away": ("move {} from the bowl", "obj_distance_increase:bowl")}
lines = [(f.format(t), e, w) for w, (f, e) in words.items() for t in typos(w)]
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _, _ in lines], scene)
c = collections.Counter()
for (l, exp, w), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l)); continue
    if got == [exp]: c["right"] += 1; continue
    opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
    k = "FLIP" if opp in got else "WRONG"; c[k] += 1; print(k, repr(l), got)
print(c, file=sys.stderr)
