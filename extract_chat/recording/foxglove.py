"""Pure builders for the Foxglove JSON messages a session writes.

Why it is built this way:
- The Foxglove JSON schemas require every property (an entity with no arrows still
  needs `"arrows": []`), so each message is built in one function that always fills
  every field; callers pass only what they mean. Tests validate every builder's output.
- Builders take plain numbers and nanosecond stamps and return plain dicts: no I/O, no
  clock, so they are trivial to test and the recorder decides the time.
- Colours of the trajectory versions are fixed here so every recording reads the same:
  initial grey, previous orange, current green.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence

import numpy as np

from extract_chat.scene import SceneObject

Color = tuple[float, float, float, float]

INITIAL_COLOR: Color = (0.6, 0.6, 0.6, 1.0)
PREVIOUS_COLOR: Color = (1.0, 0.55, 0.0, 1.0)
CURRENT_COLOR: Color = (0.1, 0.8, 0.25, 1.0)
OBJECT_COLOR: Color = (0.25, 0.45, 0.95, 0.7)
TABLE_COLOR: Color = (0.55, 0.4, 0.25, 0.35)
LABEL_COLOR: Color = (1.0, 1.0, 1.0, 1.0)

LINE_THICKNESS_M = 0.005
"""Width of trajectory line strips in world units [m]."""

LABEL_FONT_SIZE_PX = 14.0

# Log levels of foxglove.Log
LOG_INFO = 2
LOG_WARNING = 3
LOG_ERROR = 4

# Entity ids on the trajectory topic
INITIAL_ENTITY = "trajectory/initial"
PREVIOUS_ENTITY = "trajectory/previous"
CURRENT_ENTITY = "trajectory/current"


def time_from_ns(stamp_ns: int) -> dict:
    """A Foxglove time `{"sec", "nsec"}` from nanoseconds since the recording's epoch."""
    if stamp_ns < 0:
        raise ValueError(f"Foxglove times cannot be negative, got {stamp_ns} ns")
    sec, nsec = divmod(int(stamp_ns), 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def ns_from_time(time: Mapping[str, int]) -> int:
    """Inverse of `time_from_ns`."""
    return int(time["sec"]) * 1_000_000_000 + int(time["nsec"])


def zero_duration() -> dict:
    """A zero lifetime: the entity stays until replaced or deleted."""
    return {"sec": 0, "nsec": 0}


def vector3(xyz: Sequence[float]) -> dict:
    x, y, z = (float(v) for v in xyz)
    return {"x": x, "y": y, "z": z}


def quaternion(xyzw: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> dict:
    x, y, z, w = (float(v) for v in xyzw)
    return {"x": x, "y": y, "z": z, "w": w}


def pose(position: Sequence[float], orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0)) -> dict:
    return {"position": vector3(position), "orientation": quaternion(orientation)}


def color(rgba: Color) -> dict:
    r, g, b, a = (float(v) for v in rgba)
    return {"r": r, "g": g, "b": b, "a": a}


def entity(
    entity_id: str,
    stamp_ns: int,
    *,
    frame_id: str,
    cubes: Iterable[dict] = (),
    spheres: Iterable[dict] = (),
    lines: Iterable[dict] = (),
    texts: Iterable[dict] = (),
    metadata: Mapping[str, str] | None = None,
) -> dict:
    """A SceneEntity with every list present (empty when unused), lifetime forever."""
    return {
        "timestamp": time_from_ns(stamp_ns),
        "frame_id": frame_id,
        "id": entity_id,
        "lifetime": zero_duration(),
        "frame_locked": False,
        "metadata": [{"key": str(k), "value": str(v)} for k, v in (metadata or {}).items()],
        "arrows": [],
        "cubes": list(cubes),
        "spheres": list(spheres),
        "cylinders": [],
        "lines": list(lines),
        "triangles": [],
        "texts": list(texts),
        "models": [],
    }


def deletion(entity_id: str, stamp_ns: int) -> dict:
    """Delete the entity with this id (type MATCHING_ID) on the same topic."""
    return {"timestamp": time_from_ns(stamp_ns), "type": 0, "id": entity_id}


def scene_update(entities: Iterable[dict] = (), deletions: Iterable[dict] = ()) -> dict:
    return {"deletions": list(deletions), "entities": list(entities)}


def text_label(text: str, position: Sequence[float], rgba: Color = LABEL_COLOR) -> dict:
    """A billboard text of constant screen size."""
    return {
        "pose": pose(position),
        "billboard": True,
        "font_size": LABEL_FONT_SIZE_PX,
        "scale_invariant": True,
        "color": color(rgba),
        "text": text,
    }


def rotation_quaternion(
    right: Sequence[float], forward: Sequence[float], up: Sequence[float]
) -> tuple:
    """Quaternion xyzw of the rotation whose columns are right, forward, up (orthonormal)."""
    m = np.column_stack([right, forward, up]).astype(float)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * np.sqrt(trace + 1.0)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    else:
        i = int(np.argmax(np.diag(m)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        v = [0.0, 0.0, 0.0]
        v[i] = s / 4
        v[j] = (m[j, i] + m[i, j]) / s
        v[k] = (m[k, i] + m[i, k]) / s
        q = (v[0], v[1], v[2], (m[k, j] - m[j, k]) / s)
    return tuple(float(x) for x in q)


def object_entity(
    obj: SceneObject, stamp_ns: int, *, frame_id: str, up: Sequence[float] = (0.0, 0.0, 1.0)
) -> dict:
    """One object: a box if it has extents, else a sphere of its size radius; a label above.

    Boxes are axis-aligned in the world frame (the scene stores no object orientation).
    """
    position = np.asarray(obj.position, dtype=float)
    shape = {"pose": pose(position), "color": color(OBJECT_COLOR)}
    if obj.extents_m is not None:
        cubes, spheres = [{**shape, "size": vector3(obj.extents_m)}], []
    else:
        diameter_m = 2.0 * obj.size_radius_m
        cubes, spheres = [], [{**shape, "size": vector3((diameter_m,) * 3)}]
    label_at = position + np.asarray(up, dtype=float) * (obj.size_radius_m + 0.03)
    # one of several same-named objects is shown as "the cup on the left" (its id in the entity id)
    text = obj.name if obj.ref == obj.name else obj.readable
    return entity(
        f"object/{obj.ref}",
        stamp_ns,
        frame_id=frame_id,
        cubes=cubes,
        spheres=spheres,
        texts=[text_label(text, label_at)],
        metadata={"name": obj.name, "id": obj.ref, "size_radius_m": f"{obj.size_radius_m:.4f}"},
    )


def table_entity(
    center: Sequence[float],
    size_m: Sequence[float],
    orientation: Sequence[float],
    stamp_ns: int,
    *,
    frame_id: str,
) -> dict:
    """The support surface as a thin translucent box (size along right, forward, up)."""
    box = {"pose": pose(center, orientation), "size": vector3(size_m), "color": color(TABLE_COLOR)}
    return entity("table", stamp_ns, frame_id=frame_id, cubes=[box], metadata={"name": "table"})


def line_strip(points: np.ndarray, rgba: Color, thickness_m: float = LINE_THICKNESS_M) -> dict:
    """A LinePrimitive of type LINE_STRIP through `points` (N x 3) in one colour."""
    return {
        "type": 0,
        "pose": pose((0.0, 0.0, 0.0)),
        "thickness": float(thickness_m),
        "scale_invariant": False,
        "points": [vector3(p) for p in np.asarray(points, dtype=float)],
        "color": color(rgba),
        "colors": [],
        "indices": [],
    }


def trajectory_entity(
    entity_id: str, positions: np.ndarray, rgba: Color, stamp_ns: int, *, frame_id: str, label: str
) -> dict:
    """A trajectory version as a line strip, with a label at its last waypoint."""
    positions = np.asarray(positions, dtype=float)
    return entity(
        entity_id,
        stamp_ns,
        frame_id=frame_id,
        lines=[line_strip(positions, rgba)],
        texts=[text_label(label, positions[-1], rgba)],
        metadata={"waypoints": str(len(positions))},
    )


def poses_in_frame(
    positions: np.ndarray, orientations: np.ndarray | None, stamp_ns: int, *, frame_id: str
) -> dict:
    """PosesInFrame of a path; identity orientation where the path has none."""
    positions = np.asarray(positions, dtype=float)
    if orientations is None:
        orientations = np.tile([0.0, 0.0, 0.0, 1.0], (len(positions), 1))
    return {
        "timestamp": time_from_ns(stamp_ns),
        "frame_id": frame_id,
        "poses": [
            pose(p, q)
            for p, q in zip(positions, np.asarray(orientations, dtype=float), strict=True)
        ],
    }


def log_message(text: str, stamp_ns: int, *, name: str, level: int = LOG_INFO) -> dict:
    """A foxglove.Log line; `name` says who spoke ("user", "assistant", "templates")."""
    return {
        "timestamp": time_from_ns(stamp_ns),
        "level": int(level),
        "message": text,
        "name": name,
        "file": "",
        "line": 0,
    }


def frame_transform(
    parent_frame_id: str,
    child_frame_id: str,
    translation: Sequence[float],
    rotation: Sequence[float],
    stamp_ns: int,
) -> dict:
    """The child frame's pose in the parent frame [m, quaternion xyzw]."""
    return {
        "timestamp": time_from_ns(stamp_ns),
        "parent_frame_id": parent_frame_id,
        "child_frame_id": child_frame_id,
        "translation": vector3(translation),
        "rotation": quaternion(rotation),
    }


def frame_transforms(transforms: Iterable[dict]) -> dict:
    return {"transforms": list(transforms)}


def joint_states(
    names: Sequence[str],
    positions: Sequence[float],
    stamp_ns: int,
    *,
    velocities: Sequence[float] | None = None,
    accelerations: Sequence[float] | None = None,
) -> dict:
    """JointStates at one instant [rad or m, per second, per second squared]."""
    joints = []
    for i, name in enumerate(names):
        joint = {"name": str(name), "position": float(positions[i])}
        if velocities is not None:
            joint["velocity"] = float(velocities[i])
        if accelerations is not None:
            joint["acceleration"] = float(accelerations[i])
        joints.append(joint)
    return {"timestamp": time_from_ns(stamp_ns), "joints": joints}


def quaternion_multiply(a: Sequence[float], b: Sequence[float]) -> np.ndarray:
    """Hamilton product a * b of quaternions xyzw."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ]
    )


def rotate(q: Sequence[float], v: Sequence[float]) -> np.ndarray:
    """Vector v rotated by the unit quaternion q (xyzw)."""
    conj = (-q[0], -q[1], -q[2], q[3])
    return quaternion_multiply(quaternion_multiply(q, (*v, 0.0)), conj)[:3]


def invert_pose(
    position: Sequence[float], rotation: Sequence[float]
) -> tuple[np.ndarray, np.ndarray]:
    """(p, q) of the inverse transform: if B sits at (p, q) in A, A sits at the result in B."""
    q = np.asarray(rotation, dtype=float)
    q = q / np.linalg.norm(q)
    q_inv = np.array([-q[0], -q[1], -q[2], q[3]])
    return -rotate(q_inv, position), q_inv
