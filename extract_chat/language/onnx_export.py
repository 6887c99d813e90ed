"""Export the installed all-MiniLM-L6-v2 to ONNX, once, for the fast encoder.

This is the only module on the ONNX path that imports torch and transformers, and it
runs only when the cached file is missing or unusable. Recipe (checked on this stack):
the legacy exporter (`dynamo=False`), opset 17, of the model's `AutoModel` wrapped so
that `forward(input_ids, attention_mask)` passes keywords (in transformers 5 positional
arguments collide with `use_cache`); batch and sequence axes dynamic. The embedding
torch gives a probe sentence is stored in the file's metadata, so a later load can tell
a good file from a damaged one. Each file is written to a temporary name and renamed.
"""

from __future__ import annotations

import io
import json
import os
import zlib
from pathlib import Path

from extract_chat.atomic import atomic_open


def export_model(model_dir: Path, out_path: Path, checksum_path: Path, *, opset: int, probe_text: str, probe_key: str) -> None:
    """Write `out_path`, then its size and CRC-32 to `checksum_path` (each atomically);
    raises OSError when the cache folder is not writable."""
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("TRANSFORMERS_OFFLINE", "1")
    os.environ.setdefault("TRANSFORMERS_VERBOSITY", "error")
    import warnings

    import onnx
    import torch
    from transformers import AutoModel
    from transformers.utils import logging as hf_logging

    from extract_chat.language.onnx_encoder import load_tokenizer, mean_pool_normalise

    hf_logging.disable_progress_bar()
    model = AutoModel.from_pretrained(str(model_dir), local_files_only=True)
    model.eval()

    class _Keywords(torch.nn.Module):
        def __init__(self, inner) -> None:
            super().__init__()
            self.inner = inner

        def forward(self, input_ids, attention_mask):
            return self.inner(input_ids=input_ids, attention_mask=attention_mask).last_hidden_state

    wrapped = _Keywords(model)
    tokenizer = load_tokenizer(model_dir)
    enc = tokenizer.encode_batch([probe_text, "go up"])
    ids = torch.tensor([e.ids for e in enc], dtype=torch.long)
    mask = torch.tensor([e.attention_mask for e in enc], dtype=torch.long)
    with torch.no_grad():  # before the export, which leaves the module in another state
        hidden = wrapped(ids[:1], mask[:1]).numpy()
    probe = mean_pool_normalise(hidden, mask[:1].numpy())[0]
    buffer = io.BytesIO()
    with torch.no_grad(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        torch.onnx.export(
            wrapped, (ids, mask), buffer, dynamo=False, opset_version=opset,
            input_names=["input_ids", "attention_mask"], output_names=["last_hidden_state"],
            dynamic_axes={"input_ids": {0: "batch", 1: "sequence"},
                          "attention_mask": {0: "batch", 1: "sequence"},
                          "last_hidden_state": {0: "batch", 1: "sequence"}},
        )
    proto = onnx.load_from_string(buffer.getvalue())
    entry = proto.metadata_props.add()
    entry.key = probe_key
    entry.value = json.dumps([float(x) for x in probe])
    out_path.parent.mkdir(parents=True, exist_ok=True)
    data = proto.SerializeToString()
    with atomic_open(out_path, "wb") as f:
        f.write(data)
    with atomic_open(checksum_path, "w") as f:
        f.write(json.dumps({"size": len(data), "crc32": zlib.crc32(data)}) + "\n")
