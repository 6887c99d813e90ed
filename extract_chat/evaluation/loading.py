"""Reading what `extract-chat eval` is given: which kind of file, and its samples.

Why it is built this way:
- `eval` scores several kinds of file (LaTTe samples, the language dev set, and more as
  they come); `file_kind` names the kind from the file itself, so the command is a
  small dispatch on that name and a new kind is one more branch here and there.
- Kinds are told apart by peeking at the first non-empty JSON line: an amounts dev set
  line has "utterance" and "amounts", a dev set line "utterance" and "expect"; anything else is read as samples, whose loader gives
  the one-line error when they are not LaTTe samples either.
"""

from __future__ import annotations

import json
from pathlib import Path

from extract_chat.errors import UserInputError
from extract_chat.scene import Scene

SAMPLES = "samples"
DEVSET = "devset"
AMOUNTS = "amounts"
REFERENCES = "references"
DIALOGUES = "dialogues"


def _first_document(path: Path) -> object | None:
    """The first non-empty line of a file as JSON, or None when it is not one."""
    if not path.is_file():
        return None
    try:
        with path.open(encoding="utf-8") as f:
            for line in f:
                if line.strip():
                    return json.loads(line)
    except (UnicodeDecodeError, ValueError, OSError):
        return None
    return None


def is_dialogue_file(path: Path) -> bool:
    """A dialogue dev set (JSON lines of scripts whose first object has "turns")."""
    doc = _first_document(Path(path))
    return isinstance(doc, dict) and "turns" in doc


def is_devset_file(path: Path) -> bool:
    """A language dev set file (JSON lines with "utterance" and "expect")."""
    doc = _first_document(Path(path))
    return isinstance(doc, dict) and "utterance" in doc and "expect" in doc


def is_references_file(path: Path) -> bool:
    """A referring-expression dev set (JSON lines of scripts: "lines" and "expect")."""
    doc = _first_document(Path(path))
    return isinstance(doc, dict) and "lines" in doc and "expect" in doc


def is_amounts_file(path: Path) -> bool:
    """An amounts dev set (JSON lines with "utterance" and "amounts")."""
    doc = _first_document(Path(path))
    return isinstance(doc, dict) and "utterance" in doc and "amounts" in doc


def file_kind(path: str | Path) -> str:
    """`DIALOGUES` (JSON lines with "turns"), `AMOUNTS` (a dev set whose lines carry
    "amounts"), `REFERENCES` (scripts about which of several objects), `DEVSET`, or
    `SAMPLES` (a generated file, LaTTe sample files, or a folder of them)."""
    path = Path(path)
    if is_dialogue_file(path):
        return DIALOGUES
    if is_amounts_file(path):
        return AMOUNTS
    if is_references_file(path):
        return REFERENCES
    return DEVSET if is_devset_file(path) else SAMPLES


def load_dataset(path: str | Path, limit: int | None = None) -> list[Scene]:
    """Samples from a generated file, a single sample file, or a folder of sample files
    (`*.json`, `*.jsonl`, sorted by name)."""
    from extract_chat.formats.scene_files import load_scenes

    path = Path(path)
    if limit is not None and limit <= 0:
        raise UserInputError(f"--limit must be a positive number of samples, got {limit}")
    if not path.exists():
        raise UserInputError(f"dataset {path} does not exist")
    files = sorted(p for p in path.iterdir() if p.suffix in (".json", ".jsonl")) if path.is_dir() else [path]
    if not files:
        raise UserInputError(f"folder {path} holds no .json or .jsonl sample files")
    scenes: list[Scene] = []
    for file in files:
        scenes.extend(load_scenes(file))
        if limit is not None and len(scenes) >= limit:
            break
    scenes = scenes[:limit] if limit is not None else scenes
    unusable = [s for s in scenes if s.source_format not in ("latte-generator", "latte-sample")]
    if unusable:
        raise UserInputError(
            f"{unusable[0].name}: eval needs LaTTe samples (generator or derived format), "
            f"got a {unusable[0].source_format} scene"
        )
    return scenes


def json_lines(path: str | Path, required: tuple[str, ...] = ()):
    """(line number, where, document) for each non-blank line of a JSON Lines dev set file.

    Shared by every dev set reader (language, amounts, dialogues, references): the file
    must be readable text, each line a JSON object holding the `required` keys; errors are
    one line naming the file and line (`where` = "name:line", for the caller's own checks).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise UserInputError(f"cannot read {path} ({getattr(err, 'strerror', None) or err})") from None
    for n, raw in enumerate(text.splitlines(), 1):
        if not raw.strip():
            continue
        where = f"{path.name}:{n}"
        try:
            doc = json.loads(raw)
        except json.JSONDecodeError as err:
            raise UserInputError(f"{where}: not JSON ({err.msg})") from None
        if not isinstance(doc, dict):
            raise UserInputError(f"{where}: expected a JSON object")
        for key in required:
            if key not in doc:
                raise UserInputError(f"{where}: missing {key!r}")
        yield n, where, doc
