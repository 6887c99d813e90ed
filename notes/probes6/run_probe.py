import sys
from extract_chat.language.matcher import Matcher
from extract_chat.language.encoder import default_encoder
from extract_chat.features.templates import load_pack
from extract_chat.formats.scene_files import load_scene
import os
m = Matcher(default_encoder(), load_pack(os.environ.get('PACK', 'manipulation'), overlay=False))
arg = sys.argv[2] if len(sys.argv) > 2 else 'scenes/demo.json'
if arg.startswith('inline:'):
    import json
    sys.path.insert(0, '.')
    from tests.conftest import line_scene
    s = line_scene(tuple((o['name'], tuple(o['position'])) for o in json.load(open(arg[7:]))['objects']))
else:
    s = load_scene(arg)
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1]) if l.strip()]
rs = m.match_many([r[0] for r in rows], s)
bad = 0
for (l, want), r in zip(rows, rs):
    got = ','.join(f.feature.id for f in r.features) or r.reason
    if (want == 'NOACT' and r.features) or (want != 'NOACT' and got != want):
        bad += 1; print(f"{l!r:58} want {want:28} got {got}")
print(f"{len(rows)-bad}/{len(rows)} right")
