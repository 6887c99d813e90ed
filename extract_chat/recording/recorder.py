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
- What is written comes from `messages.py`, the builder the live Foxglove server
  (`live.py`) uses too; this module decides only the log's timeline and the I/O.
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

from mcap.writer import CompressionType, Writer

import extract_chat
from extract_chat.recording import messages as msg
from extract_chat.recording import schemas as sc
from extract_chat.recording.messages import DEFAULT_MAX_MOTION_SAMPLES, LinkPoses
from extract_chat.scene import Scene, Trajectory

DEFAULT_CHUNK_SIZE_BYTES = 32 * 1024
"""Chunk size: small, so little is buffered between flushes [bytes]."""

__all__ = ["DEFAULT_CHUNK_SIZE_BYTES", "DEFAULT_MAX_MOTION_SAMPLES", "LinkPoses", "SessionRecorder"]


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
        self._base_pose: msg.Pose = msg.world_to_base_identity()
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
            data=msg.encode(message),
            publish_time=stamp_ns,
        )
        self._last_ns = max(self._last_ns, stamp_ns)

    def _write_all(self, outgoing: Sequence[msg.Outgoing]) -> None:
        """Write in order; timed motion may be later than what follows it (log times
        need not be written in order), and the next stamp comes after all of it."""
        for o in outgoing:
            self._write(o.topic, o.message, o.stamp_ns)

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
            json.dumps(scene_json, indent=1, default=msg.json_default).encode(),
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
        self._write_all(msg.context_messages(scene, stamp_ns))
        self._base_pose = msg.world_to_base(scene)
        self._current = scene.trajectory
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
        else the current trajectory. `joint_trajectory`, `link_poses`: the turn's timed
        motion, see `messages.motion_messages`.
        """
        self._check_open()
        current = next((t for t in (after, before, self._current) if t is not None), None)
        turn = msg.complete_turn(turn, current)  # fail before writing anything of this turn
        stamp_ns = self._stamp()
        self._write_all(
            msg.turn_messages(
                turn,
                stamp_ns,
                before=before,
                after=after,
                current=current,
                base_pose=self._base_pose,
                joint_trajectory=joint_trajectory,
                link_poses=link_poses,
                max_motion_samples=self._max_motion_samples,
            )
        )
        if after is not None:
            self._current = after
        self._sync()

    def record_template_edit(self, edit: Mapping[str, Any]) -> None:
        """Record a phrase added to or forgotten from a template; flushed like a turn."""
        self._check_open()
        msg.template_edit_messages(edit, 0)  # validate before taking a stamp
        self._write_all(msg.template_edit_messages(edit, self._stamp()))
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
        each contact is logged when it started; the report is written last
        (`messages.run_messages`).
        """
        self._check_open()
        msg.check_run(run)  # fail before writing anything of this run
        self._write_all(
            msg.run_messages(
                run,
                self._stamp(),
                planned=planned,
                measured=measured,
                max_motion_samples=self._max_motion_samples,
            )
        )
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


def _media_type(name: str) -> str:
    suffix = os.path.splitext(name)[1].lower()
    return {
        ".toml": "application/toml",
        ".json": "application/json",
        ".yaml": "application/yaml",
        ".yml": "application/yaml",
    }.get(suffix, "text/plain")
