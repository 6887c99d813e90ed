import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
ways = [("up", "z_cart_increase"), ("down", "z_cart_decrease"), ("left", "y_cart_decrease"), ("right", "y_cart_increase"),
        ("forward", "x_cart_increase"), ("back", "x_cart_decrease"), ("higher", "z_cart_increase"), ("lower", "z_cart_decrease"),
        ("to the left", "y_cart_decrease"), ("to the right", "y_cart_increase")]
amts = [("2 cm", 0.02), ("2cm", 0.02), ("20 mm", 0.02), ("20mm", 0.02), ("two centimetres", 0.02), ("an inch", 0.0254), ("1 inch", 0.0254),
        ("3.5 cm", 0.035), ("0.03 m", 0.03), ("15 millimetres", 0.015), ("half a centimetre", 0.005), ("a centimetre", 0.01), ("5 centimeters", 0.05)]
verbs = ["", "move it ", "go ", "bring it ", "shift it ", "nudge it ", "take it ", "can you move it ", "please go "]
tails = ["", " please", ", thanks", " mate"]
lines = []
for (w, f), (a, v), vb, t in itertools.product(ways, amts, verbs, tails):
    if t and vb not in ("", "move it "):
        continue
    lines.append((f"{vb}{w} {a}{t}", f, v))
    lines.append((f"{vb}{a} {w}{t}", f, v))
    if not t and vb:
        lines.append((f"{vb}{w} by {a}", f, v))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _, _ in lines], scene)
c = collections.Counter()
for (l, f, v), r in zip(lines, res):
    got = [(x.feature.id, x.amount) for x in r.features]
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if len(got) == 1 and got[0][0] == f and got[0][1] is not None and abs(got[0][1] - v) < 1e-6:
        c["right"] += 1; continue
    if len(got) == 1 and got[0][0] == f:
        c["amount"] += 1; print("AMOUNT", repr(l), got); continue
    c["wrong"] += 1; print("WRONG", repr(l), got)
print(c, file=sys.stderr)
