import sys
sys.path.insert(0,'.')
from extract_chat.evaluation.devset import shipped_matcher
from extract_chat.formats.scene_files import load_scene
from pathlib import Path
import extract_chat.language.matcher as mm
enc, m = shipped_matcher()
scene = load_scene(Path(sys.argv[1]))
for line in sys.stdin:
    line=line.strip()
    if not line: continue
    r = m.match(line, scene)
    print(f"{line!r}: reason={r.reason} feats={[f.feature.id for f in r.features]} offer={[f.feature.id for f in r.offer]}")
    for n in r.notes: print("     ", n[:200])
