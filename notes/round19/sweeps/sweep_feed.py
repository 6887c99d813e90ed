import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/feeding.json'))
parts = ["her mouth", "his mouth", "the mouth", "her lips", "his lips", "her face", "his chin", "him", "her"]
reqs = [("the spoon is too close to {p}", "obj_distance_increase:mouth"), ("it comes too near {p}", "obj_distance_increase:mouth"),
        ("keep the spoon further from {p}", "obj_distance_increase:mouth"), ("back the spoon off from {p}", "obj_distance_increase:mouth"),
        ("the spoon stops too far from {p}", "obj_distance_decrease:mouth"), ("bring the spoon closer to {p}", "obj_distance_decrease:mouth"),
        ("{p} can't reach the spoon", "obj_distance_decrease:mouth"), ("get it nearer to {p}", "obj_distance_decrease:mouth"),
        ("slower near {p}", "obj_speed_decrease:mouth"), ("it rushes at {p}", "obj_speed_decrease:mouth"), ("gentler as it gets to {p}", "obj_speed_decrease:mouth"),
        ("too fast coming up to {p}", "obj_speed_decrease:mouth"), ("it crawls to {p}, quicker", "obj_speed_increase:mouth")]
wraps = ["{}", "{} please", "{}, she's nervous", "ok {}", "{} a little"]
lines = [(w.format(r.format(p=p)), e) for (r, e), p, w in itertools.product(reqs, parts, wraps)]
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
