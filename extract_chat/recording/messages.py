"""What a session publishes, topic by topic: one builder for the log and the live view.

Why it is built this way:
- The session log (`recorder.py`) and the live Foxglove server (`live.py`) must show the
  same thing, so neither composes messages itself: both ask these functions for a list
  of `Outgoing` (topic, message, stamp) and only decide *when* (the log's own timeline,
  or the wall clock) and *where* (an MCAP chunk, or a WebSocket) they go.
- Pure: no I/O and no clock. The caller passes the stamp of the event; timed motion
  (joint states, link transforms) is laid out at `stamp + t` and carries its offset, so
  the log writes it on its timeline and the live server plays it at that pace.
- The Turn record is last in a turn's list: in the log, a Turn in the file means every
  other message of that turn is there too.
- Frames: everything scene-related is in `world`; `world -> robot_base` is the inverse of
  the scene's `Placement`, and every link is published relative to `robot_base` (what
  forward kinematics returns); a link named like the base frame is skipped.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from extract_chat.recording import foxglove as fg
from extract_chat.recording import schemas as sc
from extract_chat.scene import Scene, Trajectory

DEFAULT_MAX_MOTION_SAMPLES = 100
"""At most this many JointStates / FrameTransforms messages per turn (evenly sampled)."""

_REPLY_LEVELS = {"error": fg.LOG_ERROR, "refused": fg.LOG_WARNING, "rejected": fg.LOG_WARNING}

LinkPoses = Sequence[tuple[float, Mapping[str, tuple[Sequence[float], Sequence[float]]]]]
"""(time [s], {link name: (position xyz [m], quaternion xyzw)}) in the robot base frame."""

Pose = tuple[np.ndarray, np.ndarray]
"""(position xyz [m], quaternion xyzw)."""


@dataclass(frozen=True)
class Outgoing:
    """One message to publish: on `topic`, at `stamp_ns`; `offset_ns` after the event
    it belongs to (0 for everything but timed motion)."""

    topic: str
    message: dict
    stamp_ns: int
    offset_ns: int = 0


def json_default(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Trajectory):
        return sc.trajectory_to_dict(value)
    raise TypeError(f"cannot record a {type(value).__name__} as JSON")


def encode(message: dict) -> bytes:
    """Compact JSON of a message; NaN and infinities are refused (JSON has none)."""
    return json.dumps(
        message, default=json_default, allow_nan=False, separators=(",", ":")
    ).encode()


def sample_indices(count: int, max_count: int) -> list[int]:
    """Up to `max_count` evenly spread indices of range(count), first and last included."""
    if count <= max_count:
        return list(range(count))
    return sorted({int(round(i)) for i in np.linspace(0, count - 1, max_count)})


def world_to_base_identity() -> Pose:
    return np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])


def world_to_base(scene: Scene) -> Pose:
    """The robot base's pose in the world: the inverse of the scene's placement."""
    if scene.placement is None:
        return world_to_base_identity()
    return fg.invert_pose(scene.placement.position, scene.placement.quaternion)


def base_transform(base_pose: Pose, stamp_ns: int) -> dict:
    position, quat = base_pose
    return fg.frame_transform(sc.WORLD_FRAME, sc.ROBOT_BASE_FRAME, position, quat, stamp_ns)


def robot_description(urdf: str) -> dict:
    """The URDF as a `std_msgs/msg/String`-shaped message (what Foxglove's URDF layer reads
    from a topic)."""
    return {"data": urdf}


def context_messages(scene: Scene, stamp_ns: int) -> list[Outgoing]:
    """The initial picture: objects and table, the initial path (as both "initial" and
    "current"), its poses, and where the robot base stands in the world."""
    up = scene.frame.up
    entities = [
        fg.object_entity(o, stamp_ns, frame_id=sc.WORLD_FRAME, up=up) for o in scene.objects
    ]
    if scene.table_z is not None:
        entities.append(_table(scene, stamp_ns))
    initial = scene.trajectory
    lines = fg.scene_update(
        [
            fg.trajectory_entity(
                fg.INITIAL_ENTITY,
                initial.positions,
                fg.INITIAL_COLOR,
                stamp_ns,
                frame_id=sc.WORLD_FRAME,
                label="initial",
            ),
            fg.trajectory_entity(
                fg.CURRENT_ENTITY,
                initial.positions,
                fg.CURRENT_COLOR,
                stamp_ns,
                frame_id=sc.WORLD_FRAME,
                label="current",
            ),
        ]
    )
    path = fg.poses_in_frame(
        initial.positions, initial.orientations, stamp_ns, frame_id=sc.WORLD_FRAME
    )
    tf = fg.frame_transforms([base_transform(world_to_base(scene), stamp_ns)])
    return [
        Outgoing(sc.SCENE_TOPIC, fg.scene_update(entities), stamp_ns),
        Outgoing(sc.TRAJECTORY_LINES_TOPIC, lines, stamp_ns),
        Outgoing(sc.TRAJECTORY_PATH_TOPIC, path, stamp_ns),
        Outgoing(sc.TF_TOPIC, tf, stamp_ns),
    ]


def complete_turn(turn: Mapping[str, Any], current: Trajectory | None) -> dict:
    """The turn with its trajectory filled in from `current` when left out; refuses a
    turn missing a required key (before anything of it is published)."""
    turn = dict(turn)
    if "trajectory" not in turn:
        if current is None:
            raise ValueError("turn has no 'trajectory' and no trajectory is known to fill it in")
        turn["trajectory"] = sc.trajectory_to_dict(current)
    missing = [k for k in sc.TURN_REQUIRED_KEYS if k not in turn]
    if missing:
        raise ValueError(f"turn {turn.get('index')!r} is missing {', '.join(missing)}")
    encode(turn)  # not JSON: fail now, not half-way through the turn
    return turn


def turn_messages(
    turn: Mapping[str, Any],
    stamp_ns: int,
    *,
    before: Trajectory | None,
    after: Trajectory | None,
    current: Trajectory | None,
    base_pose: Pose,
    joint_trajectory: Mapping[str, Any] | None = None,
    link_poses: LinkPoses | None = None,
    max_motion_samples: int = DEFAULT_MAX_MOTION_SAMPLES,
) -> list[Outgoing]:
    """Everything one turn publishes, the Turn record last.

    `turn` as returned by `complete_turn`. `before`/`after`: the trajectory before and
    after the turn (None when the turn changed nothing; `before` None also deletes the
    orange "previous" line). `current`: the trajectory after the turn. Motion: see
    `motion_messages`.
    """
    out = [
        Outgoing(
            sc.CONVERSATION_TOPIC,
            fg.log_message(str(turn["utterance"]), stamp_ns, name="user"),
            stamp_ns,
        )
    ]
    if turn["reply"]:
        level = _REPLY_LEVELS.get(turn["decision"], fg.LOG_INFO)
        out.append(
            Outgoing(
                sc.CONVERSATION_TOPIC,
                fg.log_message(str(turn["reply"]), stamp_ns, name="assistant", level=level),
                stamp_ns,
            )
        )
    entities, deletions = [], []
    if before is not None:
        entities.append(
            fg.trajectory_entity(
                fg.PREVIOUS_ENTITY,
                before.positions,
                fg.PREVIOUS_COLOR,
                stamp_ns,
                frame_id=sc.WORLD_FRAME,
                label="previous",
            )
        )
    else:
        deletions.append(fg.deletion(fg.PREVIOUS_ENTITY, stamp_ns))
    if after is not None:
        entities.append(
            fg.trajectory_entity(
                fg.CURRENT_ENTITY,
                after.positions,
                fg.CURRENT_COLOR,
                stamp_ns,
                frame_id=sc.WORLD_FRAME,
                label="current",
            )
        )
    out.append(
        Outgoing(sc.TRAJECTORY_LINES_TOPIC, fg.scene_update(entities, deletions), stamp_ns)
    )
    if current is not None:
        out.append(
            Outgoing(
                sc.TRAJECTORY_PATH_TOPIC,
                fg.poses_in_frame(
                    current.positions, current.orientations, stamp_ns, frame_id=sc.WORLD_FRAME
                ),
                stamp_ns,
            )
        )
    out += motion_messages(
        stamp_ns,
        base_pose=base_pose,
        joint_trajectory=joint_trajectory,
        link_poses=link_poses,
        max_motion_samples=max_motion_samples,
    )
    out.append(Outgoing(sc.TURNS_TOPIC, turn, stamp_ns))
    return out


def motion_messages(
    stamp_ns: int,
    *,
    base_pose: Pose,
    joint_trajectory: Mapping[str, Any] | None,
    link_poses: LinkPoses | None,
    max_motion_samples: int = DEFAULT_MAX_MOTION_SAMPLES,
) -> list[Outgoing]:
    """A timed motion from `stamp_ns` on: sampled JointStates and link FrameTransforms.

    `joint_trajectory`: `{"joint_names": [...], "times_s": [...], "positions": [[...], ...]}`
    with optional `"velocities"` and `"accelerations"` [rad, rad/s, rad/s^2].
    `link_poses`: see `LinkPoses`.
    """
    out: list[Outgoing] = []
    if joint_trajectory is not None:
        out += joint_states_messages(joint_trajectory, stamp_ns, max_motion_samples=max_motion_samples)
    if link_poses:
        for i in sample_indices(len(link_poses), max_motion_samples):
            time_s, links = link_poses[i]
            offset_ns = int(round(float(time_s) * 1e9))
            t_ns = stamp_ns + offset_ns
            out.append(
                Outgoing(sc.TF_TOPIC, links_transforms(base_pose, links, t_ns), t_ns, offset_ns)
            )
    return out


def joint_states_messages(
    joint_trajectory: Mapping[str, Any],
    stamp_ns: int,
    *,
    topic: str = sc.JOINTS_TOPIC,
    max_motion_samples: int = DEFAULT_MAX_MOTION_SAMPLES,
) -> list[Outgoing]:
    """Sampled JointStates of a timed joint trajectory, each at `stamp_ns + t`."""
    names = list(joint_trajectory["joint_names"])
    times_s = np.asarray(joint_trajectory["times_s"], dtype=float)
    positions = np.asarray(joint_trajectory["positions"], dtype=float)
    velocities = _optional_rows(joint_trajectory.get("velocities"))
    accelerations = _optional_rows(joint_trajectory.get("accelerations"))
    if positions.shape != (len(times_s), len(names)):
        raise ValueError(
            f"joint trajectory: positions shape {positions.shape}, expected "
            f"({len(times_s)}, {len(names)}) for {len(times_s)} times and {len(names)} joints"
        )
    out = []
    for i in sample_indices(len(times_s), max_motion_samples):
        offset_ns = int(round(times_s[i] * 1e9))
        t_ns = stamp_ns + offset_ns
        out.append(
            Outgoing(
                topic,
                fg.joint_states(
                    names,
                    positions[i],
                    t_ns,
                    velocities=None if velocities is None else velocities[i],
                    accelerations=None if accelerations is None else accelerations[i],
                ),
                t_ns,
                offset_ns,
            )
        )
    return out


def check_run(run: Mapping[str, Any]) -> None:
    missing = [k for k in sc.RUN_REQUIRED_KEYS if k not in run]
    if missing:
        raise ValueError(f"run {run.get('run')!r} is missing {', '.join(missing)}")
    encode(dict(run))


def run_messages(
    run: Mapping[str, Any],
    stamp_ns: int,
    *,
    planned: Mapping[str, Any],
    measured: Mapping[str, Any],
    max_motion_samples: int = DEFAULT_MAX_MOTION_SAMPLES,
) -> list[Outgoing]:
    """A finished run: its summary line, planned and measured joints from `stamp_ns` on,
    each contact when it started, and the RunReport last."""
    check_run(run)
    level = fg.LOG_ERROR if run["bug"] else fg.LOG_INFO if run["exit_code"] == 0 else fg.LOG_WARNING
    out = [
        Outgoing(
            sc.CONVERSATION_TOPIC,
            fg.log_message(str(run["summary"]), stamp_ns, name="run", level=level),
            stamp_ns,
        )
    ]
    out += joint_states_messages(
        planned, stamp_ns, topic=sc.RUN_PLANNED_TOPIC, max_motion_samples=max_motion_samples
    )
    out += joint_states_messages(
        measured, stamp_ns, topic=sc.RUN_MEASURED_TOPIC, max_motion_samples=max_motion_samples
    )
    for contact in run["contacts"]:
        offset_ns = int(round(float(contact["start_s"]) * 1e9))
        out.append(
            Outgoing(
                sc.RUN_CONTACTS_TOPIC,
                {"run": run["run"], **contact},
                stamp_ns + offset_ns,
                offset_ns,
            )
        )
    out.append(Outgoing(sc.RUNS_TOPIC, dict(run), stamp_ns))
    return out


def links_transforms(
    base_pose: Pose,
    links: Mapping[str, tuple[Sequence[float], Sequence[float]]],
    stamp_ns: int,
) -> dict:
    """FrameTransforms of world -> base and base -> every link at one instant."""
    transforms = [base_transform(base_pose, stamp_ns)]
    transforms += [
        fg.frame_transform(sc.ROBOT_BASE_FRAME, name, position, quat, stamp_ns)
        for name, (position, quat) in links.items()
        if name != sc.ROBOT_BASE_FRAME
    ]
    return fg.frame_transforms(transforms)


def run_sample_messages(
    joint_names: Sequence[str],
    positions: Sequence[float],
    stamp_ns: int,
    *,
    base_pose: Pose,
    velocities: Sequence[float] | None = None,
    links: Mapping[str, tuple[Sequence[float], Sequence[float]]] | None = None,
) -> list[Outgoing]:
    """One measured (or simulated) state during a run: JointStates, and the links on /tf."""
    out = [
        Outgoing(
            sc.JOINTS_TOPIC,
            fg.joint_states(joint_names, positions, stamp_ns, velocities=velocities),
            stamp_ns,
        )
    ]
    if links:
        out.append(Outgoing(sc.TF_TOPIC, links_transforms(base_pose, links, stamp_ns), stamp_ns))
    return out


def template_edit_messages(edit: Mapping[str, Any], stamp_ns: int) -> list[Outgoing]:
    """A phrase added to or forgotten from a template: a log line and the edit record."""
    missing = [k for k in sc.TEMPLATE_EDIT_REQUIRED_KEYS if k not in edit]
    if missing:
        raise ValueError(f"template edit is missing {', '.join(missing)}")
    if edit["action"] not in ("add", "forget"):
        raise ValueError(
            f"template edit action must be 'add' or 'forget', got {edit['action']!r}"
        )
    verb = "added" if edit["action"] == "add" else "forgot"
    text = (
        f"{verb} {edit['phrase']!r} for {edit['feature']} ({edit['file']}, "
        f"version {edit['template_version']})"
    )
    return [
        Outgoing(
            sc.CONVERSATION_TOPIC, fg.log_message(text, stamp_ns, name="templates"), stamp_ns
        ),
        Outgoing(sc.TEMPLATE_EDITS_TOPIC, dict(edit), stamp_ns),
    ]


def _optional_rows(rows: object) -> np.ndarray | None:
    return None if rows is None else np.asarray(rows, dtype=float)


def _table(scene: Scene, stamp_ns: int) -> dict:
    """A thin box at the table height under the objects and the path, 10 cm margin."""
    right, forward, up = (
        np.asarray(v) for v in (scene.frame.right, scene.frame.forward, scene.frame.up)
    )
    points = np.vstack([scene.trajectory.positions] + [o.position[None] for o in scene.objects])
    r, f = points @ right, points @ forward
    thickness_m, margin_m = 0.01, 0.1
    center = (
        right * (r.min() + r.max()) / 2
        + forward * (f.min() + f.max()) / 2
        + up * (scene.table_z - thickness_m / 2)
    )
    size = (r.max() - r.min() + 2 * margin_m, f.max() - f.min() + 2 * margin_m, thickness_m)
    return fg.table_entity(
        center, size, fg.rotation_quaternion(right, forward, up), stamp_ns, frame_id=sc.WORLD_FRAME
    )
