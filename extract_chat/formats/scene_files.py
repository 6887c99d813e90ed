"""Read and write scene files: our native JSON and both LaTTe formats, auto-detected.

- native (`"format": "extract-chat-scene/1"`): metres, a declared frame, table height,
  optional robot, objects with sizes; documented in the README.
- LaTTe generator format: one sample per JSON object (`input_traj`, `output_traj`,
  `text`, `obj_names`, `obj_poses`, ...), in a JSON-lines file, a `{"0": sample, ...}`
  dict, or a single object.
- LaTTe derived sample format: one sample per file (`trajectory`, `objects`,
  `instruction`).
Both LaTTe formats use right = +x, front = +y, up = +z and normalised units.

Writing keeps the input's format and columns: we replace only the trajectory the
format keeps for a result (`output_traj` in the generator format, `trajectory`
otherwise) and leave every other key as it was.
"""

from __future__ import annotations

import copy
import json
from pathlib import Path

from extract_chat.atomic import atomic_open
from extract_chat.errors import SceneError
from extract_chat.scene import (
    LATTE_FRAME,
    Frame,
    Placement,
    Scene,
    SceneObject,
    Trajectory,
)

NATIVE = "native"
LATTE_GENERATOR = "latte-generator"
LATTE_SAMPLE = "latte-sample"
NATIVE_TAG = "extract-chat-scene/1"
MAX_FILE_BYTES = 512 * 1024 * 1024


def _read_text(path: Path) -> str:
    """The file's text; a missing, unreadable, huge, non-UTF-8 or empty file is a SceneError."""
    if not path.exists():
        raise SceneError(f"scene file {path} does not exist")
    if path.is_dir():
        raise SceneError(f"{path} is a folder; give a scene file")
    if path.stat().st_size > MAX_FILE_BYTES:
        raise SceneError(f"{path} is larger than {MAX_FILE_BYTES >> 20} MiB")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise SceneError(f"{path}: not UTF-8 text; a scene file is JSON") from None
    except OSError as err:
        raise SceneError(f"{path}: cannot read ({err.strerror})") from None
    if not text.strip():
        raise SceneError(f"{path} is empty")
    return text


def _read_json_documents(path: Path) -> list[dict]:
    """One JSON document, or JSON lines; errors name the line."""
    text = _read_text(path)
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as first:
        docs = []
        for number, line in enumerate(text.splitlines(), 1):
            if not line.strip():
                continue
            try:
                docs.append(json.loads(line))
            except json.JSONDecodeError:
                if number == 1 and first.lineno > 1:
                    raise SceneError(f"{path}: not valid JSON (line {first.lineno}, column {first.colno}: {first.msg})") from None
                raise SceneError(f"{path}: line {number} is not valid JSON") from None
        if not docs:
            raise SceneError(f"{path}: not valid JSON ({first.msg})") from None
        return docs
    return _documents(doc, path)


def _documents(doc: object, path: Path) -> list:
    """The samples one parsed JSON document holds: a `{"0": sample, ...}` dict, a list, or
    itself. An empty list is refused: every command would otherwise do nothing and
    succeed ("--index must be 0..-1", `eval` printing a table of zeros with exit 0)."""
    if isinstance(doc, dict) and doc and all(k.isdigit() and isinstance(v, dict) for k, v in doc.items()):
        return [doc[k] for k in sorted(doc, key=int)]
    if isinstance(doc, list):
        if not doc:
            raise SceneError(f"{path} holds no scene or sample (an empty JSON list)")
        return doc
    return [doc]


def detect_format(doc: object) -> str:
    if not isinstance(doc, dict):
        raise SceneError("a scene is a JSON object; see the README for the native format")
    if doc.get("format") == NATIVE_TAG or isinstance(doc.get("trajectory"), dict):
        return NATIVE
    if "input_traj" in doc:
        return LATTE_GENERATOR
    if "trajectory" in doc and "objects" in doc:
        return LATTE_SAMPLE
    raise SceneError(
        "unknown scene format: expected native ('format': 'extract-chat-scene/1'), "
        "LaTTe generator ('input_traj', ...) or LaTTe sample ('trajectory', 'objects', 'instruction')"
    )


def load_scenes(path: str | Path) -> list[Scene]:
    """Every scene in a file (generator files may hold many samples)."""
    path = Path(path)
    docs = _read_json_documents(path)
    scenes = []
    for i, doc in enumerate(docs):
        try:
            scenes.append(scene_from_dict(doc, name=path.stem if len(docs) == 1 else f"{path.stem}#{i}"))
        except SceneError as err:
            where = f"{path}" if len(docs) == 1 else f"{path} sample {i}"
            raise SceneError(f"{where}: {err}") from None
    return scenes


def load_samples(path: str | Path) -> list[Scene | SceneError]:
    """Every sample of a file, each on its own: a sample that cannot be read is its
    `SceneError` and the others still load (a JSON Lines line that is not JSON is that
    sample's error). A file that cannot be read at all raises."""
    path = Path(path)
    text = _read_text(path)
    try:
        docs = _documents(json.loads(text), path)
    except json.JSONDecodeError:
        docs = []
        for number, line in enumerate(text.splitlines(), 1):
            if line.strip():
                try:
                    docs.append(json.loads(line))
                except json.JSONDecodeError as err:
                    docs.append(SceneError(f"{path}: line {number} is not valid JSON ({err.msg})"))
    out: list[Scene | SceneError] = []
    for i, doc in enumerate(docs):
        if isinstance(doc, SceneError):
            out.append(doc)
            continue
        where = f"{path}" if len(docs) == 1 else f"{path} sample {i}"
        try:
            if not isinstance(doc, dict):
                raise SceneError(f"expected a JSON object, got {type(doc).__name__}")
            out.append(scene_from_dict(doc, name=path.stem if len(docs) == 1 else f"{path.stem}#{i}"))
        except SceneError as err:
            out.append(SceneError(f"{where}: {err}"))
    return out


def load_scene(path: str | Path, index: int = 0) -> Scene:
    """One scene; `index` picks a sample from a file that holds many."""
    path = Path(path)
    docs = _read_json_documents(path)
    if not 0 <= index < len(docs):
        raise SceneError(f"{path} holds {len(docs)} sample(s); --index must be 0..{len(docs) - 1}")
    try:
        return scene_from_dict(docs[index], name=path.stem)
    except SceneError as err:
        where = f"{path}" if len(docs) == 1 else f"{path} sample {index}"
        raise SceneError(f"{where}: {err}") from None


def _require(doc: dict, key: str, what: str):
    if key not in doc:
        raise SceneError(f"missing {key!r} ({what})")
    return doc[key]


def scene_from_dict(doc: dict, name: str = "scene") -> Scene:
    kind = detect_format(doc)
    if kind == NATIVE:
        return _native(doc, name)
    if kind == LATTE_GENERATOR:
        return _latte_generator(doc, name)
    return _latte_sample(doc, name)


def _object(entry: object, i: int) -> SceneObject:
    if not isinstance(entry, dict):
        raise SceneError(f"objects[{i}] must be an object with 'name' and 'position'")
    allowed = ("name", "position", "radius", "extents", "id", "color", "size", "description")
    unknown = set(entry) - set(allowed)
    if unknown:
        raise SceneError(f"objects[{i}]: unknown key {sorted(unknown)[0]!r}; allowed: {', '.join(allowed)}")
    for key in ("id", "color", "size", "description"):
        if key in entry and not (isinstance(entry[key], str) and entry[key].strip()):
            raise SceneError(f"objects[{i}].{key} must be non-empty text, got {entry[key]!r}")
    return SceneObject(
        name=_require(entry, "name", f"objects[{i}]"),
        position=_require(entry, "position", f"objects[{i}] [x, y, z] in metres"),
        radius_m=entry.get("radius"),
        extents_m=entry.get("extents"),
        id=entry.get("id"),
        color=entry.get("color"),
        size=entry.get("size"),
        description=entry.get("description"),
    )


def _native(doc: dict, name: str) -> Scene:
    allowed = {"format", "name", "task", "robot", "units", "frame", "table", "placement", "objects",
               "trajectory", "instruction", "task_params", "description"}
    unknown = set(doc) - allowed
    if unknown:
        raise SceneError(f"unknown key {sorted(unknown)[0]!r}; allowed: {', '.join(sorted(allowed))}")
    traj = _require(doc, "trajectory", "{'positions': [[x, y, z], ...]}")
    if not isinstance(traj, dict):
        raise SceneError("'trajectory' must be an object with 'positions' (and optional 'speed', 'orientations')")
    trajectory = Trajectory(
        positions=_require(traj, "positions", "trajectory waypoints [[x, y, z], ...]"),
        speed=traj.get("speed"),
        orientations=traj.get("orientations"),
    )
    frame_doc = doc.get("frame") or {}
    if not isinstance(frame_doc, dict) or set(frame_doc) - {"right", "forward", "up"}:
        raise SceneError("'frame' must be {'right': [..], 'forward': [..], 'up': [..]}")
    frame = Frame(**{k: tuple(v) for k, v in frame_doc.items()}) if frame_doc else Frame()
    table = doc.get("table") or {}
    table_z = table.get("z") if isinstance(table, dict) else None
    if table_z is not None and not isinstance(table_z, int | float):
        raise SceneError("'table.z' must be a number (height of the table along up, metres)")
    placement = None
    if doc.get("placement") is not None:
        p = doc["placement"]
        if not isinstance(p, dict):
            raise SceneError("'placement' must be {'position': [x, y, z], 'quaternion': [x, y, z, w]}")
        placement = Placement(tuple(p.get("position", (0, 0, 0))), tuple(p.get("quaternion", (0, 0, 0, 1))))
    objects = doc.get("objects", [])
    if not isinstance(objects, list):
        raise SceneError("'objects' must be a list")
    return Scene(
        objects=tuple(_object(o, i) for i, o in enumerate(objects)),
        trajectory=trajectory,
        frame=frame,
        table_z=None if table_z is None else float(table_z),
        robot=doc.get("robot"),
        placement=placement,
        units=str(doc.get("units", "m")),
        name=str(doc.get("name", name)),
        instruction=doc.get("instruction"),
        task=doc.get("task"),
        task_params=dict(doc.get("task_params") or {}),
        source_format=NATIVE,
        source=doc,
    )


def _rows(value, what: str, min_cols: int = 3) -> tuple[list, list | None]:
    if not isinstance(value, list) or not value or not all(isinstance(r, list) for r in value):
        raise SceneError(f"{what} must be a list of [x, y, z, speed] rows")
    widths = {len(r) for r in value}
    if len(widths) != 1 or min(widths) < min_cols:
        raise SceneError(f"{what}: every row needs the same number (>= {min_cols}) of columns")
    positions = [r[:3] for r in value]
    speed = [r[3] for r in value] if widths.pop() >= 4 else None
    return positions, speed


def _latte_generator(doc: dict, name: str) -> Scene:
    positions, speed = _rows(doc["input_traj"], "input_traj")
    names = _require(doc, "obj_names", "object names")
    poses = _require(doc, "obj_poses", "object positions")
    if not isinstance(names, list) or not isinstance(poses, list) or len(names) != len(poses):
        raise SceneError("obj_names and obj_poses must be lists of the same length")
    objects = tuple(SceneObject(str(n), p[:3] if isinstance(p, list) else p) for n, p in zip(names, poses, strict=True))
    return Scene(
        objects=objects,
        trajectory=Trajectory(positions, speed),
        frame=LATTE_FRAME,
        units="units",
        name=name,
        instruction=doc.get("text"),
        source_format=LATTE_GENERATOR,
        source=doc,
    )


def _latte_sample(doc: dict, name: str) -> Scene:
    positions, speed = _rows(doc["trajectory"], "trajectory")
    objects = []
    for i, o in enumerate(doc["objects"]):
        if not isinstance(o, dict) or "name" not in o:
            raise SceneError(f"objects[{i}] must have 'name', 'x', 'y', 'z'")
        try:
            objects.append(SceneObject(str(o["name"]), [o["x"], o["y"], o["z"]]))
        except KeyError as err:
            raise SceneError(f"objects[{i}] is missing {err.args[0]!r}") from None
    return Scene(
        objects=tuple(objects),
        trajectory=Trajectory(positions, speed),
        frame=LATTE_FRAME,
        units="units",
        name=name,
        instruction=doc.get("instruction"),
        source_format=LATTE_SAMPLE,
        source=doc,
    )


# --- writing --------------------------------------------------------------------------


def scene_to_dict(scene: Scene, trajectory: Trajectory | None = None) -> dict:
    """The scene in its own format, with `trajectory` as the result where the format
    keeps one (generator: `output_traj`; others: `trajectory`)."""
    traj = trajectory or scene.trajectory
    if scene.source_format == LATTE_GENERATOR:
        doc = copy.deepcopy(scene.source or {})
        width = len(doc.get("input_traj", [[0, 0, 0, 0]])[0])
        doc["output_traj"] = [row[:width] for row in _full_rows(traj, width)]
        return doc
    if scene.source_format == LATTE_SAMPLE:
        doc = copy.deepcopy(scene.source or {})
        width = len(doc.get("trajectory", [[0, 0, 0, 0]])[0])
        doc["trajectory"] = [row[:width] for row in _full_rows(traj, width)]
        return doc
    doc = copy.deepcopy(scene.source) if scene.source else native_dict(scene)
    out = {"positions": traj.positions.tolist()}
    if traj.speed is not None:
        out["speed"] = traj.speed.tolist()
    if traj.orientations is not None:
        out["orientations"] = traj.orientations.tolist()
    doc["trajectory"] = out
    return doc


def _full_rows(traj: Trajectory, width: int) -> list[list[float]]:
    rows = traj.as_rows()
    if width >= 4 and traj.speed is None:
        rows = [r + [0.0] for r in rows]
    return rows


def native_dict(scene: Scene) -> dict:
    """A native scene document for any scene (used for new scenes and session logs)."""
    doc: dict = {
        "format": NATIVE_TAG,
        "name": scene.name,
        "units": scene.units,
        "frame": scene.frame.to_dict(),
        "objects": [],
        "trajectory": {"positions": scene.trajectory.positions.tolist()},
    }
    if scene.task:
        doc["task"] = scene.task
    if scene.robot:
        doc["robot"] = scene.robot
    if scene.table_z is not None:
        doc["table"] = {"z": scene.table_z}
    if scene.placement is not None:
        doc["placement"] = {"position": list(scene.placement.position), "quaternion": list(scene.placement.quaternion)}
    for o in scene.objects:
        entry: dict = {"name": o.name, "position": o.position.tolist()}
        if o.radius_m is not None:
            entry["radius"] = o.radius_m
        if o.extents_m is not None:
            entry["extents"] = list(o.extents_m)
        if o.ref != o.name:
            entry["id"] = o.ref
        for key in ("color", "size", "description"):
            if getattr(o, key):
                entry[key] = getattr(o, key)
        doc["objects"].append(entry)
    if scene.trajectory.speed is not None:
        doc["trajectory"]["speed"] = scene.trajectory.speed.tolist()
    if scene.trajectory.orientations is not None:
        doc["trajectory"]["orientations"] = scene.trajectory.orientations.tolist()
    if scene.instruction:
        doc["instruction"] = scene.instruction
    if scene.task_params:
        doc["task_params"] = dict(scene.task_params)
    return doc


def write_scene(scene: Scene, path: str | Path, trajectory: Trajectory | None = None) -> None:
    """Write atomically (temp file + rename): a crash never leaves half a file."""
    path = Path(path)
    doc = scene_to_dict(scene, trajectory)
    text = json.dumps(doc) + "\n" if scene.source_format == LATTE_GENERATOR else json.dumps(doc, indent=2) + "\n"
    atomic_write_text(path, text)


def atomic_write_text(path: Path, text: str) -> None:
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise SceneError(f"cannot write {path}: folder {parent} does not exist")
    try:
        with atomic_open(path) as f:
            f.write(text)
    except OSError as err:
        raise SceneError(f"cannot write {path} ({err.strerror})") from None
