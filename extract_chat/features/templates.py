"""Task packs: load and validate `templates/*.toml`, and write learned phrases back safely.

Why it is built this way:
- Templates are data people edit by hand, so loading is strict and every error names
  the file and the key or line ("manipulation.toml line 42: duplicate id ...").
- A pack is one TOML file; packs are discovered from the folder, so a new task is a new
  file (plus its deformation functions, registered by name).
- Phrases the assistant learns go into a separate `learned = [...]` list of the feature,
  so shipped phrases and learned ones stay visibly apart and `/forget` can only remove
  what was learned. Write-back uses tomlkit (comments and layout survive), re-reads the
  file under a lock first (two sessions never lose each other's phrases), and replaces
  the file atomically (write a temporary file, fsync, rename).
- When the shipped folder is not writable (an installed package), learned phrases go to
  a user folder layered over it (`$XDG_CONFIG_HOME/extract-chat/templates`).
"""

from __future__ import annotations

import hashlib
import os
import re
import tomllib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from types import MappingProxyType

from extract_chat.atomic import atomic_open
from extract_chat.errors import TemplateError
from extract_chat.features.model import FeatureTemplate

DEFAULT_TASK = "manipulation"
_PACK_KEYS = {"name", "description", "version", "examples"}
_FEATURE_KEYS = {"id", "scene_specific", "opposite", "deformation", "params", "description", "phrases", "learned"}
_OVERLAY_FEATURE_KEYS = {"id", "learned"}
_PLACEHOLDER = re.compile(r"\{([^{}]*)\}")
_ID = re.compile(r"^[a-z][a-z0-9_]*$")
MAX_PHRASE_CHARS = 200


def default_templates_dir() -> Path:
    """`$EXTRACT_CHAT_TEMPLATES`, else the repository's `templates/` folder."""
    env = os.environ.get("EXTRACT_CHAT_TEMPLATES")
    if env:
        return Path(env)
    from extract_chat.resources import data_dir

    return data_dir("templates")


def user_templates_dir() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "extract-chat" / "templates"


@dataclass(frozen=True)
class TemplatePack:
    """One task pack: its templates in file order, where they came from, and a version."""

    name: str
    description: str
    templates: tuple[FeatureTemplate, ...]
    path: Path
    overlay_path: Path | None = None
    learned: Mapping[str, tuple[str, ...]] = field(default_factory=lambda: MappingProxyType({}))
    """Learned phrases per template id (already included in the templates' phrases)."""
    examples: tuple[str, ...] = ()
    """Corrections to suggest to a person who is stuck (`[pack] examples`; may hold {obj})."""

    @cached_property
    def version(self) -> str:
        """Short hash of every effective phrase: two packs that match alike share it."""
        h = hashlib.sha256()
        for t in self.templates:
            h.update(f"{t.id}|{t.deformation}|{sorted(t.params.items())}|".encode())
            for p in t.phrases:
                h.update(p.encode() + b"\n")
        return h.hexdigest()[:12]

    def get(self, template_id: str) -> FeatureTemplate:
        for t in self.templates:
            if t.id == template_id:
                return t
        raise TemplateError(
            f"unknown template id {template_id!r} in pack {self.name!r}; "
            f"known: {', '.join(t.id for t in self.templates)}"
        )

    def sources(self) -> dict[str, str]:
        """File name -> text of the files this pack was read from (for session logs)."""
        out = {self.path.name: self.path.read_text(encoding="utf-8")}
        if self.overlay_path is not None and self.overlay_path.exists():
            out[f"user/{self.overlay_path.name}"] = self.overlay_path.read_text(encoding="utf-8")
        return out


def discover_packs(templates_dir: Path | None = None) -> dict[str, Path]:
    """Pack name -> file, for every `*.toml` in the folder (the name is the file stem)."""
    folder = Path(templates_dir) if templates_dir else default_templates_dir()
    if not folder.is_dir():
        raise TemplateError(f"templates folder {folder} does not exist; pass --templates DIR")
    packs = {p.stem: p for p in sorted(folder.glob("*.toml"))}
    if not packs:
        raise TemplateError(f"templates folder {folder} holds no *.toml task packs")
    return packs


def load_pack(task: str = DEFAULT_TASK, templates_dir: Path | None = None, *, overlay: bool = True) -> TemplatePack:
    """Load and validate one task pack, with the user's learned phrases layered on."""
    packs = discover_packs(templates_dir)
    if task not in packs:
        raise TemplateError(f"unknown task {task!r}; available: {', '.join(packs)}")
    path = packs[task]
    doc = _parse(path)
    templates, learned = _validate(doc, path)
    overlay_path = user_templates_dir() / path.name if overlay else None
    if overlay_path is not None and overlay_path.exists() and overlay_path.resolve() != path.resolve():
        extra = _read_overlay(overlay_path, {t.id for t in templates})
        for tid, phrases in extra.items():
            learned[tid] = tuple(dict.fromkeys([*learned.get(tid, ()), *phrases]))
        templates = [_with_learned(t, learned.get(t.id, ())) for t in templates]
    pack_table = doc.get("pack", {})
    return TemplatePack(
        name=str(pack_table.get("name", task)),
        description=str(pack_table.get("description", "")),
        templates=tuple(templates),
        path=path,
        overlay_path=overlay_path,
        learned=MappingProxyType({k: tuple(v) for k, v in learned.items()}),
        examples=tuple(str(e) for e in pack_table.get("examples", ())),
    )


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except OSError as err:
        raise TemplateError(f"{path}: cannot read ({err.strerror})") from None
    except UnicodeDecodeError:
        raise TemplateError(f"{path}: not UTF-8 text") from None


def _parse(path: Path) -> dict:
    """The pack as plain data, read with the standard library's `tomllib` (every start
    reads the pack; tomlkit, which keeps comments for write-back, costs ~30 ms to import
    and is loaded only when a learned phrase is written)."""
    try:
        return tomllib.loads(_read_text(path))
    except tomllib.TOMLDecodeError as err:
        raise TemplateError(f"{path.name}: not valid TOML: {err}") from None


def _parse_for_edit(path: Path):
    """The file as a tomlkit document (comments and layout kept), to write it back."""
    import tomlkit
    from tomlkit.exceptions import ParseError

    try:
        return tomlkit.parse(_read_text(path))
    except ParseError as err:
        raise TemplateError(f"{path.name}: not valid TOML: {err}") from None


def _line_of(path: Path, needle: str, occurrence: int = 1) -> str:
    count = 0
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        if needle in line:
            count += 1
            if count == occurrence:
                return f" line {number}"
    return ""


def _check_phrase(phrase: object, where: str, scene_specific: bool) -> str:
    if not isinstance(phrase, str) or not phrase.strip():
        raise TemplateError(f"{where}: phrases must be non-empty strings, got {phrase!r}")
    if len(phrase) > MAX_PHRASE_CHARS:
        raise TemplateError(f"{where}: phrase longer than {MAX_PHRASE_CHARS} characters")
    names = _PLACEHOLDER.findall(phrase)
    stray = phrase.replace("{obj}", "")
    if any(n != "obj" for n in names) or "{" in stray or "}" in stray:
        raise TemplateError(f"{where}: malformed placeholder in {phrase!r}; the only placeholder is {{obj}}")
    if scene_specific and "{obj}" not in phrase:
        raise TemplateError(f"{where}: phrase {phrase!r} of a scene-specific template needs {{obj}}")
    if not scene_specific and "{obj}" in phrase:
        raise TemplateError(f"{where}: {{obj}} in {phrase!r}, but the template is not scene_specific")
    return " ".join(phrase.split())


def _validate(doc: Mapping, path: Path) -> tuple[list[FeatureTemplate], dict[str, tuple[str, ...]]]:
    from extract_chat.deformation import registry

    name = path.name
    unknown = set(doc) - {"pack", "feature"}
    if unknown:
        raise TemplateError(f"{name}: unknown top-level key {sorted(unknown)[0]!r}; expected [pack] and [[feature]]")
    pack = doc.get("pack", {})
    if not isinstance(pack, Mapping) or set(pack) - _PACK_KEYS:
        bad = sorted(set(pack) - _PACK_KEYS) if isinstance(pack, Mapping) else ["pack"]
        raise TemplateError(f"{name}: unknown key {bad[0]!r} in [pack]; allowed: {', '.join(sorted(_PACK_KEYS))}")
    features = doc.get("feature")
    if not isinstance(features, list) or not features:
        raise TemplateError(f"{name}: no [[feature]] tables")
    known_deformations = set(registry.names())
    templates: list[FeatureTemplate] = []
    learned: dict[str, tuple[str, ...]] = {}
    seen: dict[str, int] = {}
    for i, table in enumerate(features):
        if not isinstance(table, Mapping):
            raise TemplateError(f"{name}: feature #{i + 1} is not a table")
        tid = table.get("id")
        if not isinstance(tid, str) or not _ID.match(tid):
            raise TemplateError(f"{name}: feature #{i + 1}: 'id' must be lower_snake_case text, got {tid!r}")
        seen[tid] = seen.get(tid, 0) + 1
        needle = 'id = "' + tid + '"'
        where = f"{name}{_line_of(path, needle, seen[tid])} ({tid})"
        if seen[tid] > 1:
            raise TemplateError(f"{where}: duplicate id {tid!r}; ids are unique within a pack")
        extra = set(table) - _FEATURE_KEYS
        if extra:
            raise TemplateError(f"{where}: unknown key {sorted(extra)[0]!r}; allowed: {', '.join(sorted(_FEATURE_KEYS))}")
        scene_specific = table.get("scene_specific", False)
        if not isinstance(scene_specific, bool):
            raise TemplateError(f"{where}: scene_specific must be true or false")
        deformation = table.get("deformation")
        if deformation not in known_deformations:
            raise TemplateError(
                f"{where}: unknown deformation {deformation!r}; known: {', '.join(sorted(known_deformations))}"
            )
        phrases = table.get("phrases")
        if not isinstance(phrases, list) or not phrases:
            raise TemplateError(f"{where}: a template needs a non-empty 'phrases' list")
        own = [_check_phrase(p, where, scene_specific) for p in phrases]
        extra_learned = [_check_phrase(p, where, scene_specific) for p in table.get("learned", [])]
        params = table.get("params", {})
        if not isinstance(params, Mapping):
            raise TemplateError(f"{where}: params must be a table")
        params = {str(k): (v.unwrap() if hasattr(v, "unwrap") else v) for k, v in params.items()}
        templates.append(
            FeatureTemplate(
                id=tid,
                phrases=tuple(dict.fromkeys(own + extra_learned)),
                deformation=str(deformation),
                scene_specific=scene_specific,
                params=MappingProxyType(params),
                opposite=table.get("opposite"),
                description=str(table.get("description", "")),
                source_file=str(path),
            )
        )
        if extra_learned:
            learned[tid] = tuple(extra_learned)
    ids = {t.id for t in templates}
    for t in templates:
        if t.opposite is not None and t.opposite not in ids:
            raise TemplateError(f"{name} ({t.id}): opposite {t.opposite!r} is not a template of this pack")
    return templates, learned


def _read_overlay(path: Path, ids: set[str]) -> dict[str, tuple[str, ...]]:
    doc = _parse(path)
    out: dict[str, tuple[str, ...]] = {}
    for table in doc.get("feature", []):
        tid = table.get("id")
        if tid not in ids or set(table) - _OVERLAY_FEATURE_KEYS:
            raise TemplateError(f"{path}: feature {tid!r} is not in the shipped pack or has keys other than id/learned")
        out[tid] = tuple(" ".join(str(p).split()) for p in table.get("learned", []))
    return out


def _with_learned(t: FeatureTemplate, learned: Iterable[str]) -> FeatureTemplate:
    from dataclasses import replace

    return replace(t, phrases=tuple(dict.fromkeys([*t.phrases, *learned])))


# --- write-back -----------------------------------------------------------------------


def _writable(path: Path) -> bool:
    return os.access(path, os.W_OK) and os.access(path.parent, os.W_OK)


def learned_target(pack: TemplatePack) -> Path:
    """The file a learned phrase goes to: the pack itself, or the user overlay."""
    if _writable(pack.path):
        return pack.path
    if pack.overlay_path is None:
        raise TemplateError(f"{pack.path} is read-only and no user templates folder is configured")
    return pack.overlay_path


def _atomic_write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)  # the user layer may not exist yet
    with atomic_open(path) as f:
        f.write(text)


def _edit_learned(pack: TemplatePack, template_id: str, phrase: str, *, add: bool) -> Path:
    """Add or remove one learned phrase in the target file; returns the file written."""
    template = pack.get(template_id)
    phrase = _check_phrase(phrase, f"phrase for {template_id}", template.scene_specific)
    import tomlkit
    from filelock import FileLock, Timeout  # only when writing: not on the start-up path

    target = learned_target(pack)
    try:
        lock = FileLock(str(target) + ".lock", timeout=10)
        lock.acquire()
    except (Timeout, OSError) as err:
        raise TemplateError(f"cannot lock {target} for writing ({err}); is it writable?") from None
    try:
        if target.exists():
            doc = _parse_for_edit(target)
        else:
            doc = tomlkit.document()
            doc.add(tomlkit.comment(f"Phrases learned by extract-chat, layered over {pack.path.name}"))
        tables = doc.get("feature")
        if tables is None:
            tables = tomlkit.aot()
            doc.append("feature", tables)
        table = next((t for t in tables if t.get("id") == template_id), None)
        if table is None:
            if not add:
                raise TemplateError(f"{phrase!r} is not a learned phrase of {template_id}")
            table = tomlkit.table()
            table.add("id", template_id)
            tables.append(table)
            table = tables[-1]
        learned = table.get("learned")
        if learned is None:
            learned = tomlkit.array()
            learned.multiline(True)
            table["learned"] = learned
            learned = table["learned"]
        current = [str(p) for p in learned]
        folded = [p.casefold() for p in current]
        if add:
            if phrase.casefold() in folded or phrase.casefold() in (p.casefold() for p in template.phrases):
                return target  # never duplicated
            learned.append(phrase)
        else:
            if phrase.casefold() not in folded:
                raise TemplateError(
                    f"{phrase!r} is not a learned phrase of {template_id}; learned: "
                    + (", ".join(repr(p) for p in current) or "none")
                )
            del learned[folded.index(phrase.casefold())]
        try:
            _atomic_write(target, tomlkit.dumps(doc))
        except OSError as err:
            raise TemplateError(f"cannot write {target} ({err.strerror}); the phrase was not saved") from None
        return target
    finally:
        lock.release()


def add_phrase(pack: TemplatePack, template_id: str, phrase: str) -> Path:
    """Append a learned phrase to a template (no-op when already there)."""
    return _edit_learned(pack, template_id, phrase, add=True)


def forget_phrase(pack: TemplatePack, template_id: str, phrase: str) -> Path:
    """Remove a learned phrase (shipped phrases cannot be forgotten)."""
    return _edit_learned(pack, template_id, phrase, add=False)
