import sys, os, shutil, tempfile
sys.path.insert(0, sys.argv[1])
d = tempfile.mkdtemp(); os.environ["XDG_CONFIG_HOME"] = d + "/config"
from pathlib import Path
ROOT = Path(sys.argv[1])
shutil.copytree(ROOT / "templates", d + "/templates")
from extract_chat.dialogue.factory import build_session
from extract_chat.language.encoder import default_encoder
enc = default_encoder()
convs = [l.split(' | ') for l in open(sys.argv[2]).read().strip().split('\n')]
for conv in convs:
    s = build_session(ROOT / "scenes" / os.environ.get("SCENE", "demo.json"), templates_dir=Path(d + "/templates"), robot="none", encoder=enc)
    print('----')
    for line in conv:
        r = s.handle(line.strip())
        print(f'  > {line.strip()!r}: [{r.kind}] {r.text[:int(os.environ.get("W","110"))]}')
