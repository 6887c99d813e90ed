"""Write a session to MCAP as it happens, so every turn survives a crash.

Why it is built this way:
- Durability over compression: the writer uses small chunks and, after every turn and
  every template edit, `Writer.flush()` (which closes the chunk in progress) and then
  `os.fsync()`. A session killed by SIGKILL loses at most the turn being written; the
  reader recovers the rest from a file that has no footer.
- The clock is injected (`clock() -> ns`) and only read here; log times are forced to
  increase strictly, so replay and tests never depend on wall time.
- A turn's timed motion is laid out on the timeline after the turn: joint states and
  link transforms are logged at `turn stamp + t`, and the next turn is stamped no
  earlier than the end of that motion. Playing the file in Foxglove shows each motion
  in full before the next utterance.
- The Turn message is written last in its turn: a Turn in the file means everything
  else of that turn (log lines, lines, poses, joints, transforms) is there too.
- Frames: everything scene-related is in `world`. On `/tf`, `world -> robot_base` is
  the inverse of the scene's `Placement` (where the world sits in the base frame), and
  every link is published relative to `robot_base` (not chained), which is what forward
  kinematics returns; a link named like the base frame is skipped.
- Close only what we opened: a stream passed in stays open after `close()`.
"""

from __future__ import annotations

import io
import json
import os
import time
from collections.abc import Callable, Mapping, Sequence
from typing import IO, Any

import numpy as np
from mcap.writer import CompressionType, Writer

import extract_chat
from extract_chat.recording import foxglove as fg
from extract_chat.recording import schemas as sc
from extract_chat.scene import Scene, Trajectory

DEFAULT_CHUNK_SIZE_BYTES = 32 * 1024
"""Chunk size: small, so little is buffered between flushes [bytes]."""

DEFAULT_MAX_MOTION_SAMPLES = 100
"""At most this many JointStates / FrameTransforms messages per turn (evenly sampled)."""

_REPLY_LEVELS = {"error": fg.LOG_ERROR, "refused": fg.LOG_WARNING, "rejected": fg.LOG_WARNING}

LinkPoses = Sequence[tuple[float, Mapping[str, tuple[Sequence[float], Sequence[float]]]]]
"""(time [s], {link name: (position xyz [m], quaternion xyzw)}) in the robot base frame."""


def _json_default(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Trajectory):
        return sc.trajectory_to_dict(value)
    raise TypeError(f"cannot record a {type(value).__name__} as JSON")


def _encode(message: dict) -> bytes:
    return json.dumps(
        message, default=_json_default, allow_nan=False, separators=(",", ":")
    ).encode()


def _sample_indices(count: int, max_count: int) -> list[int]:
    """Up to `max_count` evenly spread indices of range(count), first and last included."""
    if count <= max_count:
        return list(range(count))
    return sorted({int(round(i)) for i in np.linspace(0, count - 1, max_count)})


class SessionRecorder:
    """Records one session: context, turns and template edits, into one MCAP file.

    `path_or_stream`: a file path (opened and closed here) or a binary stream (left
    open). `clock`: nanoseconds, e.g. `time.time_ns` or a fake for tests. `metadata`:
    extra facts for the session record (task, robot, template_version, ...).
    """

    def __init__(
        self,
        path_or_stream: str | os.PathLike | IO[bytes],
        *,
        clock: Callable[[], int] = time.time_ns,
        metadata: Mapping[str, object] | None = None,
        chunk_size_bytes: int = DEFAULT_CHUNK_SIZE_BYTES,
        max_motion_samples: int = DEFAULT_MAX_MOTION_SAMPLES,
    ):
        self._clock = clock
        self._last_ns = -1
        self._max_motion_samples = max_motion_samples
        self._owns_stream = isinstance(path_or_stream, str | os.PathLike)
        self._stream: IO[bytes] = (
            open(path_or_stream, "wb") if self._owns_stream else path_or_stream  # noqa: SIM115
        )
        self._closed = False
        self._current: Trajectory | None = None
        self._world_to_base = (np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]))
        self._writer = Writer(
            self._stream, chunk_size=chunk_size_bytes, compression=CompressionType.ZSTD
        )
        self._writer.start(profile="", library=f"extract-chat/{extract_chat.__version__}")
        schema_ids: dict[str, int] = {}
        self._channel_ids: dict[str, int] = {}
        for spec in sc.CHANNELS:
            if spec.schema_name not in schema_ids:
                schema_ids[spec.schema_name] = self._writer.register_schema(
                    spec.schema_name, sc.SCHEMA_ENCODING, sc.schema_bytes(spec.schema_file)
                )
            self._channel_ids[spec.topic] = self._writer.register_channel(
                spec.topic, sc.MESSAGE_ENCODING, schema_ids[spec.schema_name]
            )
        start_ns = self._stamp()
        session = {
            "format_version": sc.FORMAT_VERSION,
            "extract_chat_version": extract_chat.__version__,
            "start_time_ns": str(start_ns),
        }
        session.update({str(k): str(v) for k, v in (metadata or {}).items() if v is not None})
        self._writer.add_metadata(sc.SESSION_METADATA, session)
        self._sync()

    # -- time and I/O ---------------------------------------------------------------

    def _stamp(self, at_least_ns: int | None = None) -> int:
        """A log time from the clock, strictly after every log time written so far."""
        stamp_ns = max(int(self._clock()), self._last_ns + 1, at_least_ns or 0)
        self._last_ns = stamp_ns
        return stamp_ns

    def _write(self, topic: str, message: dict, stamp_ns: int) -> None:
        self._writer.add_message(
            self._channel_ids[topic],
            log_time=stamp_ns,
            data=_encode(message),
            publish_time=stamp_ns,
        )
        self._last_ns = max(self._last_ns, stamp_ns)

    def _sync(self) -> None:
        """Close the chunk, push it to the OS and to the disk."""
        self._writer.flush()
        try:
            os.fsync(self._stream.fileno())
        except (AttributeError, OSError, io.UnsupportedOperation):
            pass  # BytesIO, pipes: nothing to sync

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("this session recording is closed")

    # -- what the dialogue engine calls -----------------------------------------------

    def record_context(
        self,
        *,
        scene: Scene,
        scene_json: dict,
        templates: Mapping[str, str],
        robot_urdf: str | None,
        robot_name: str | None,
    ) -> None:
        """Attach what a replay needs (scene, templates, URDF) and draw the initial scene.

        `templates` maps each template file's name (as it should be restored) to its text.
        """
        self._check_open()
        stamp_ns = self._stamp()
        w = self._writer
        w.add_attachment(
            stamp_ns,
            stamp_ns,
            "scene.json",
            "application/json",
            json.dumps(scene_json, indent=1, default=_json_default).encode(),
        )
        for name, text in templates.items():
            w.add_attachment(
                stamp_ns, stamp_ns, f"templates/{name}", _media_type(name), text.encode()
            )
        if robot_urdf is not None:
            w.add_attachment(
                stamp_ns, stamp_ns, "robot.urdf", "application/xml", robot_urdf.encode()
            )
        w.add_metadata(
            sc.CONTEXT_METADATA,
            {
                "scene_name": scene.name,
                "robot_name": robot_name or "",
                "task": scene.task or "",
                "templates": ",".join(templates),
                "frame": sc.WORLD_FRAME,
                "waypoints": str(len(scene.trajectory)),
            },
        )

        up = scene.frame.up
        entities = [
            fg.object_entity(o, stamp_ns, frame_id=sc.WORLD_FRAME, up=up) for o in scene.objects
        ]
        if scene.table_z is not None:
            entities.append(_table(scene, stamp_ns))
        self._write(sc.SCENE_TOPIC, fg.scene_update(entities), stamp_ns)
        initial = scene.trajectory
        self._write(
            sc.TRAJECTORY_LINES_TOPIC,
            fg.scene_update(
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
            ),
            stamp_ns,
        )
        self._write(
            sc.TRAJECTORY_PATH_TOPIC,
            fg.poses_in_frame(
                initial.positions, initial.orientations, stamp_ns, frame_id=sc.WORLD_FRAME
            ),
            stamp_ns,
        )
        self._world_to_base = _world_to_base(scene)
        self._write(sc.TF_TOPIC, fg.frame_transforms([self._base_transform(stamp_ns)]), stamp_ns)
        self._current = initial
        self._sync()

    def record_turn(
        self,
        turn: Mapping[str, Any],
        *,
        before: Trajectory | None,
        after: Trajectory | None,
        joint_trajectory: Mapping[str, Any] | None = None,
        link_poses: LinkPoses | None = None,
    ) -> None:
        """Record one turn, then flush and fsync.

        `before`/`after`: the trajectory before and after the turn (None when the turn
        changed nothing; `before` None also clears the orange "previous" line).
        `turn["trajectory"]` may be left out: it is filled from `after`, else `before`,
        else the current trajectory. `joint_trajectory`: `{"joint_names": [...],
        "times_s": [...], "positions": [[...], ...]}` with optional `"velocities"` and
        `"accelerations"` [rad, rad/s, rad/s^2]. `link_poses`: see `LinkPoses`.
        """
        self._check_open()
        stamp_ns = self._stamp()
        turn = dict(turn)
        current = next((t for t in (after, before, self._current) if t is not None), None)
        if "trajectory" not in turn:
            if current is None:
                raise ValueError(
                    "turn has no 'trajectory' and no trajectory is known to fill it in"
                )
            turn["trajectory"] = sc.trajectory_to_dict(current)
        missing = [k for k in sc.TURN_REQUIRED_KEYS if k not in turn]
        if missing:
            raise ValueError(f"turn {turn.get('index')!r} is missing {', '.join(missing)}")
        data = _encode(turn)  # fail before writing anything of this turn

        self._write(
            sc.CONVERSATION_TOPIC,
            fg.log_message(str(turn["utterance"]), stamp_ns, name="user"),
            stamp_ns,
        )
        if turn["reply"]:
            level = _REPLY_LEVELS.get(turn["decision"], fg.LOG_INFO)
            self._write(
                sc.CONVERSATION_TOPIC,
                fg.log_message(str(turn["reply"]), stamp_ns, name="assistant", level=level),
                stamp_ns,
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
        self._write(sc.TRAJECTORY_LINES_TOPIC, fg.scene_update(entities, deletions), stamp_ns)
        if current is not None:
            self._write(
                sc.TRAJECTORY_PATH_TOPIC,
                fg.poses_in_frame(
                    current.positions, current.orientations, stamp_ns, frame_id=sc.WORLD_FRAME
                ),
                stamp_ns,
            )

        end_ns = stamp_ns
        if joint_trajectory is not None:
            end_ns = max(end_ns, self._write_joints(joint_trajectory, stamp_ns))
        if link_poses:
            end_ns = max(end_ns, self._write_links(link_poses, stamp_ns))

        self._writer.add_message(
            self._channel_ids[sc.TURNS_TOPIC], log_time=stamp_ns, data=data, publish_time=stamp_ns
        )
        self._last_ns = max(self._last_ns, end_ns)
        if after is not None:
            self._current = after
        self._sync()

    def record_template_edit(self, edit: Mapping[str, Any]) -> None:
        """Record a phrase added to or forgotten from a template; flushed like a turn."""
        self._check_open()
        missing = [k for k in sc.TEMPLATE_EDIT_REQUIRED_KEYS if k not in edit]
        if missing:
            raise ValueError(f"template edit is missing {', '.join(missing)}")
        if edit["action"] not in ("add", "forget"):
            raise ValueError(
                f"template edit action must be 'add' or 'forget', got {edit['action']!r}"
            )
        stamp_ns = self._stamp()
        verb = "added" if edit["action"] == "add" else "forgot"
        self._write(
            sc.CONVERSATION_TOPIC,
            fg.log_message(
                f"{verb} {edit['phrase']!r} for {edit['feature']} ({edit['file']}, version {edit['template_version']})",
                stamp_ns,
                name="templates",
            ),
            stamp_ns,
        )
        self._write(sc.TEMPLATE_EDITS_TOPIC, dict(edit), stamp_ns)
        self._sync()

    def record_run(
        self,
        run: Mapping[str, Any],
        *,
        planned: Mapping[str, Any],
        measured: Mapping[str, Any],
    ) -> None:
        """Record one run of a motion (simulated or on an arm), then flush and fsync.

        `run`: the RunReport record (`RUN_REQUIRED_KEYS`; contacts as dicts with
        `start_s`). `planned`/`measured`: joint trajectories shaped like `record_turn`'s
        `joint_trajectory` (`joint_names`, `times_s`, `positions`). Both are laid out on
        the timeline after the last message, so the run plays after the turn it followed;
        each contact is logged when it started; the report is written last.
        """
        self._check_open()
        missing = [k for k in sc.RUN_REQUIRED_KEYS if k not in run]
        if missing:
            raise ValueError(f"run {run.get('run')!r} is missing {', '.join(missing)}")
        data = _encode(dict(run))
        stamp_ns = self._stamp()
        level = fg.LOG_ERROR if run["bug"] else fg.LOG_INFO if run["exit_code"] == 0 else fg.LOG_WARNING
        self._write(sc.CONVERSATION_TOPIC, fg.log_message(str(run["summary"]), stamp_ns, name="run", level=level),
                    stamp_ns)
        end_ns = max(stamp_ns, self._write_joints(planned, stamp_ns, topic=sc.RUN_PLANNED_TOPIC))
        end_ns = max(end_ns, self._write_joints(measured, stamp_ns, topic=sc.RUN_MEASURED_TOPIC))
        for contact in run["contacts"]:
            t_ns = stamp_ns + int(round(float(contact["start_s"]) * 1e9))
            self._write(sc.RUN_CONTACTS_TOPIC, {"run": run["run"], **contact}, t_ns)
            end_ns = max(end_ns, t_ns)
        self._writer.add_message(
            self._channel_ids[sc.RUNS_TOPIC], log_time=stamp_ns, data=data, publish_time=stamp_ns
        )
        self._last_ns = max(self._last_ns, end_ns)
        self._sync()

    def close(self) -> None:
        """Write the summary and footer; close the file only if we opened it."""
        if self._closed:
            return
        self._closed = True
        self._writer.finish()
        self._stream.flush()
        if self._owns_stream:
            os.fsync(self._stream.fileno())
            self._stream.close()

    def __enter__(self) -> SessionRecorder:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    # -- motion ---------------------------------------------------------------------

    def _write_joints(
        self, joint_trajectory: Mapping[str, Any], stamp_ns: int, *, topic: str = sc.JOINTS_TOPIC
    ) -> int:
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
        end_ns = stamp_ns
        for i in _sample_indices(len(times_s), self._max_motion_samples):
            t_ns = stamp_ns + int(round(times_s[i] * 1e9))
            self._write(
                topic,
                fg.joint_states(
                    names,
                    positions[i],
                    t_ns,
                    velocities=None if velocities is None else velocities[i],
                    accelerations=None if accelerations is None else accelerations[i],
                ),
                t_ns,
            )
            end_ns = max(end_ns, t_ns)
        return end_ns

    def _write_links(self, link_poses: LinkPoses, stamp_ns: int) -> int:
        end_ns = stamp_ns
        for i in _sample_indices(len(link_poses), self._max_motion_samples):
            time_s, links = link_poses[i]
            t_ns = stamp_ns + int(round(float(time_s) * 1e9))
            transforms = [self._base_transform(t_ns)]
            transforms += [
                fg.frame_transform(sc.ROBOT_BASE_FRAME, name, position, quat, t_ns)
                for name, (position, quat) in links.items()
                if name != sc.ROBOT_BASE_FRAME
            ]
            self._write(sc.TF_TOPIC, fg.frame_transforms(transforms), t_ns)
            end_ns = max(end_ns, t_ns)
        return end_ns

    def _base_transform(self, stamp_ns: int) -> dict:
        position, quat = self._world_to_base
        return fg.frame_transform(sc.WORLD_FRAME, sc.ROBOT_BASE_FRAME, position, quat, stamp_ns)


def _optional_rows(rows: object) -> np.ndarray | None:
    return None if rows is None else np.asarray(rows, dtype=float)


def _media_type(name: str) -> str:
    suffix = os.path.splitext(name)[1].lower()
    return {
        ".toml": "application/toml",
        ".json": "application/json",
        ".yaml": "application/yaml",
        ".yml": "application/yaml",
    }.get(suffix, "text/plain")


def _world_to_base(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """The robot base's pose in the world: the inverse of the scene's placement."""
    if scene.placement is None:
        return np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
    return fg.invert_pose(scene.placement.position, scene.placement.quaternion)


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
