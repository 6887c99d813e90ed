"""Sweep: a picture of the speed (a comparison or a simile) then an order; the order agreeing with the picture's
complaint is applied. An order at odds with its picture ("slow as a tortoise, ease off") may be asked about or done as
ordered, never done against the order (FLIP). Prints lines that do otherwise."""
import sys, itertools, collections
sys.path.insert(0, '.')
from pathlib import Path
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
enc, m = shipped_matcher()
scene = load_scene(Path('scenes/demo.json'))
slow_pictures = ["slower than {x}", "slow as {x}", "it's slower than {x}", "it's no faster than {x}",
                 "it's as slow as {x}", "crawling like {x}", "it plods along like {x}"]
fast_pictures = ["faster than {x}", "quick as {x}", "it's faster than {x}", "it's no slower than {x}",
                 "zipping about like {x}", "it's racing like {x}"]
things = ["a tortoise", "a wet weekend", "treacle in january", "a queue at the post office", "a rocket",
          "a greyhound", "my nan on a sunday", "a bus in traffic"]
faster = ["speed it up", "faster please", "get a move on", "hurry up", "pick up the pace", "get it moving"]
slower = ["slow it down", "slower please", "ease off", "calm down", "take it easy"]
openers = ["", "honestly, ", "sure look, "]
lines = []
for pic, x, order, op in itertools.product(slow_pictures + fast_pictures, things, faster + slower, openers):
    slow = pic in slow_pictures
    agrees = (order in faster) == slow
    exp = ("speed_increase" if slow else "speed_decrease") if agrees else None
    ordered = "speed_increase" if order in faster else "speed_decrease"
    lines.append((f"{op}{pic.format(x=x)}, {order}", exp, ordered))
print(len(lines), file=sys.stderr)
res = m.match_many([l for l, _, _ in lines], scene)
c = collections.Counter()
for (l, exp, ordered), r in zip(lines, res):
    got = [x.feature.id for x in r.features]
    if exp is None:
        if not got:
            c["odds: asked"] += 1
        elif got == [ordered]:
            c["odds: as ordered"] += 1
        else:
            c["FLIP"] += 1; print("FLIP (against the order)", repr(l), got)
        continue
    if r.needs_clarification or not got:
        c["asked"] += 1; print("ASK", repr(l), r.reason); continue
    if got == [exp]:
        c["right"] += 1; continue
    opp = exp.replace("increase", "X").replace("decrease", "increase").replace("X", "decrease")
    k = "FLIP" if opp in got else "WRONG"; c[k] += 1; print(k, repr(l), got)
print(c, file=sys.stderr)
