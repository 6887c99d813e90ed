"""The fast (ONNX) encoder: same embeddings as the torch path, no torch once exported,
a damaged cached file is exported again, and the embedding cache keeps the backends apart."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DEVSET = ROOT / "extract_chat" / "data" / "devset.jsonl"


def _template_phrases() -> list[str]:
    """Every phrase of every shipped pack, `{obj}` filled with an everyday name."""
    from extract_chat.features.model import fill_object
    from extract_chat.features.templates import discover_packs, load_pack

    out = []
    for name in discover_packs(ROOT / "templates"):
        pack = load_pack(name, ROOT / "templates", overlay=False)
        for t in pack.templates:
            out += [fill_object(p, "water jug") for p in t.phrases]
    return sorted(set(out))


def _devset_lines() -> list[str]:
    lines = [json.loads(line) for line in DEVSET.read_text(encoding="utf-8").splitlines() if line.strip()]
    return sorted({d["utterance"] for d in lines})


@pytest.fixture(scope="module")
def onnx_encoder():
    from extract_chat.language.encoder import make_encoder

    return make_encoder("onnx")  # uncached: the embedding cache is bypassed


@pytest.fixture(scope="module")
def torch_encoder():
    from extract_chat.language.encoder import make_encoder

    return make_encoder("torch")


def test_onnx_matches_torch_on_every_template_phrase_and_devset_line(onnx_encoder, torch_encoder):
    texts = _template_phrases() + _devset_lines()
    assert len(texts) > 400  # both sources were read
    a, b = onnx_encoder.encode(texts), torch_encoder.encode(texts)
    assert a.shape == b.shape == (len(texts), 384)
    np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1.0, atol=1e-5)
    cos = (a * b).sum(axis=1)
    worst = int(np.argmin(cos))
    assert cos[worst] >= 1 - 1e-4, f"{texts[worst]!r}: cos {cos[worst]:.6f}"


def test_long_text_is_truncated_like_sentence_transformers(onnx_encoder, torch_encoder):
    """Beyond the model's 256 tokens both paths cut the text the same way."""
    text = " ".join(["stay further away from the cup"] * 80)
    a, b = onnx_encoder.encode([text, "go up"]), torch_encoder.encode([text, "go up"])
    assert (a * b).sum(axis=1).min() >= 1 - 1e-4


def test_a_fresh_process_with_the_exported_file_imports_no_torch(onnx_encoder):
    code = (
        "import sys\n"
        "from extract_chat.language.encoder import default_encoder\n"
        "enc = default_encoder()\n"
        "assert enc.encoder.backend == 'onnx' and not enc.encoder.exported\n"
        "enc.encode_query(['go up'])\n"
        "print(sorted(m for m in ('torch', 'transformers', 'sentence_transformers') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                         env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=300)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def _copy_export(onnx_encoder, folder: Path) -> Path:
    from extract_chat.language.onnx_encoder import checksum_path

    path = folder / "model.onnx"
    shutil.copyfile(onnx_encoder.path, path)
    shutil.copyfile(checksum_path(onnx_encoder.path), checksum_path(path))
    return path


def test_an_intact_cached_file_is_used_as_it_is(tmp_path, onnx_encoder):
    from extract_chat.language.onnx_encoder import OnnxEncoder

    notes = []
    assert OnnxEncoder(_copy_export(onnx_encoder, tmp_path), notify=notes.append).exported is False
    assert notes == []


@pytest.mark.parametrize("damage", ["truncated", "garbage", "weights changed", "empty", "no checksum"])
def test_a_damaged_cached_file_is_exported_again(tmp_path, onnx_encoder, damage):
    from extract_chat.language.onnx_encoder import OnnxEncoder, checksum_path

    path = _copy_export(onnx_encoder, tmp_path)
    data = bytearray(path.read_bytes())
    if damage == "truncated":
        data = data[: len(data) // 2]
    elif damage == "garbage":
        data = bytearray(os.urandom(4096))
    elif damage == "weights changed":  # same size, parses, gives other numbers
        mid = len(data) // 2
        data[mid:mid + 400_000] = bytes(400_000)
    elif damage == "empty":
        data = bytearray()
    else:
        checksum_path(path).unlink()
    path.write_bytes(bytes(data))
    notes = []
    enc = OnnxEncoder(path, notify=notes.append)
    assert enc.exported and len(notes) == 1 and "unusable" in notes[0]
    cos = float(enc.encode(["go up"])[0] @ onnx_encoder.encode(["go up"])[0])
    assert cos >= 1 - 1e-5
    assert OnnxEncoder(path).exported is False  # the new file is reused as it is


def test_two_processes_exporting_at_once_leave_one_good_file(tmp_path):
    code = (
        "import sys\nfrom pathlib import Path\n"
        "from extract_chat.language.onnx_encoder import OnnxEncoder\n"
        "e = OnnxEncoder(Path(sys.argv[1]), notify=lambda text: None)\n"
        "print(float(e.encode(['go up'])[0] @ e.encode(['go up'])[0]))\n"
    )
    path = tmp_path / "model.onnx"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    procs = [subprocess.Popen([sys.executable, "-c", code, str(path)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, cwd=ROOT, env=env) for _ in range(2)]
    for p in procs:
        out, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
        assert float(out) == pytest.approx(1.0, abs=1e-5)
    assert [p.name for p in tmp_path.iterdir() if p.suffix == ".tmp"] == []
    from extract_chat.language.onnx_encoder import OnnxEncoder

    assert OnnxEncoder(path).exported is False


def test_the_embedding_cache_file_depends_on_the_backend(tmp_path):
    from extract_chat.language.encoder import CachedEncoder, SentenceTransformerEncoder
    from extract_chat.language.onnx_encoder import OnnxEncoder

    class Named:  # the cache needs only the name; the real classes carry it
        def __init__(self, name):
            self.name = name

    names = [OnnxEncoder.name, SentenceTransformerEncoder.name]
    paths = {CachedEncoder(Named(n), tmp_path).path for n in names}
    assert len(paths) == 2 and all("onnx" in n or "torch" in n for n in names)


def test_the_cli_offers_exactly_the_backends():
    from extract_chat.commands.common import ENCODER_BACKENDS
    from extract_chat.language.encoder import BACKENDS

    assert ENCODER_BACKENDS == BACKENDS
