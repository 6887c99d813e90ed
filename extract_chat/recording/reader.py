"""Read a session recording back, including one whose writer died mid-session.

Why it is built this way:
- A finished file is read with mcap's seeking reader (it uses the summary and reads
  only the chunks of the topics we want). A file without a valid footer (killed,
  truncated, still being written) makes that reader fail or find no summary; then one
  sequential pass over the records (`mcap.stream_reader.StreamReader`, the layer under
  `NonSeekingReader`) collects every complete chunk, attachment and metadata record
  before the damage, and the log is marked `truncated`. One pass, because a
  `NonSeekingReader` allows only one query and we need messages, attachments and
  metadata; the end of a cut file surfaces as `EndOfFile` or a bare `struct.error`
  (or worse, for a cut inside a record header), so the pass catches broadly.
- Whether a file is ours is decided by content, not by name: session metadata or a
  `/turns` channel with the `extract_chat.Turn` schema. Anything else is a user
  mistake (a wrong path), reported as `UserInputError` in one line.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import IO

from mcap.exceptions import InvalidMagic
from mcap.reader import make_reader
from mcap.records import Attachment, Channel, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader

from extract_chat.errors import UserInputError
from extract_chat.recording import schemas as sc
from extract_chat.scene import Trajectory

_MESSAGE_TOPICS = (sc.TURNS_TOPIC, sc.TEMPLATE_EDITS_TOPIC, sc.RUNS_TOPIC)


@dataclass
class SessionLog:
    """What a recording holds that replay and curation need.

    `metadata`: record name -> key/values. `attachments`: name -> bytes (`scene.json`,
    `templates/<file>`, `robot.urdf`). `turns`/`template_edits`/`runs`: decoded JSON in
    file order. `truncated`: the file had no valid footer (the session did not close).
    """

    metadata: dict[str, dict[str, str]]
    attachments: dict[str, bytes]
    turns: list[dict]
    template_edits: list[dict]
    truncated: bool
    path: str
    topics: set[str] = field(default_factory=set)
    runs: list[dict] = field(default_factory=list)

    @property
    def session(self) -> dict[str, str]:
        """The session metadata (version, start time, task, robot, template version)."""
        return self.metadata.get(sc.SESSION_METADATA, {})

    @property
    def scene_json(self) -> dict | None:
        """The scene file as recorded (None if the session died before its context)."""
        data = self.attachments.get("scene.json")
        return None if data is None else json.loads(data)

    @property
    def templates(self) -> dict[str, str]:
        """Template file name -> text, as they were when the session started."""
        prefix = "templates/"
        return {
            name[len(prefix) :]: data.decode()
            for name, data in self.attachments.items()
            if name.startswith(prefix)
        }

    @property
    def robot_urdf(self) -> str | None:
        data = self.attachments.get("robot.urdf")
        return None if data is None else data.decode()

    def final_trajectory(self) -> Trajectory | None:
        """The trajectory current after the last recorded turn (None: no turns)."""
        return sc.trajectory_from_dict(self.turns[-1]["trajectory"]) if self.turns else None


def read_session(path_or_stream: str | os.PathLike | IO[bytes]) -> SessionLog:
    """Read a recording; a cut or unfinished file gives what it holds, `truncated=True`."""
    if isinstance(path_or_stream, str | os.PathLike):
        path = os.fspath(path_or_stream)
        try:
            with open(path, "rb") as f:
                return _read(f, path)
        except FileNotFoundError:
            raise UserInputError(f"{path}: no such session file") from None
        except IsADirectoryError:
            raise UserInputError(f"{path}: is a directory, not a session file") from None
    return _read(path_or_stream, getattr(path_or_stream, "name", "<stream>"))


def _read(f: IO[bytes], path: str) -> SessionLog:
    start = f.tell() if f.seekable() else 0
    log = _read_seeking(f, path) if f.seekable() else None
    if log is None:
        if f.seekable():
            f.seek(start)
        log = _read_sequential(f, path)
    ours = sc.SESSION_METADATA in log.metadata or sc.TURNS_TOPIC in log.topics
    if not ours:
        raise UserInputError(f"{path}: not an extract-chat session (no {sc.TURN_SCHEMA} channel)")
    return log


def _read_seeking(f: IO[bytes], path: str) -> SessionLog | None:
    """Read a finished file through its summary; None if it has none or is damaged."""
    try:
        reader = make_reader(f)
        summary = reader.get_summary()
        if summary is None:
            return None
        topics = {
            c.topic
            for c in summary.channels.values()
            if c.topic != sc.TURNS_TOPIC or _is_turn_schema(summary.schemas.get(c.schema_id))
        }
        log = SessionLog({}, {}, [], [], truncated=False, path=path, topics=topics)
        for _schema, channel, message in reader.iter_messages(
            topics=list(_MESSAGE_TOPICS), log_time_order=False
        ):
            _add_message(log, channel, message)
        for attachment in reader.iter_attachments():
            log.attachments[attachment.name] = bytes(attachment.data)
        for metadata in reader.iter_metadata():
            log.metadata.setdefault(metadata.name, {}).update(metadata.metadata)
        return log
    except UserInputError:
        raise
    except Exception:  # noqa: BLE001 - any damage means: fall back to the sequential pass
        return None


def _read_sequential(f: IO[bytes], path: str) -> SessionLog:
    """One pass over the records up to the first damage; `truncated` unless a footer ends it."""
    log = SessionLog({}, {}, [], [], truncated=True, path=path)
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    try:
        for record in StreamReader(f).records:
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
                if record.topic != sc.TURNS_TOPIC or _is_turn_schema(schemas.get(record.schema_id)):
                    log.topics.add(record.topic)
            elif isinstance(record, Message):
                channel = channels.get(record.channel_id)
                if channel is not None and channel.topic in _MESSAGE_TOPICS:
                    _add_message(log, channel, record)
            elif isinstance(record, Attachment):
                log.attachments[record.name] = bytes(record.data)
            elif isinstance(record, Metadata):
                log.metadata.setdefault(record.name, {}).update(record.metadata)
            elif isinstance(record, Footer):
                log.truncated = False
    except InvalidMagic:
        if not (log.metadata or log.topics):
            raise UserInputError(
                f"{path}: not an extract-chat session (not an MCAP file)"
            ) from None
        log.truncated = True  # the closing magic is damaged
    except Exception:  # noqa: BLE001 - EndOfFile, struct.error, zstd errors on a cut chunk ...
        log.truncated = True
    return log


def _is_turn_schema(schema: Schema | None) -> bool:
    return schema is not None and schema.name == sc.TURN_SCHEMA


def _add_message(log: SessionLog, channel: Channel, message: Message) -> None:
    try:
        data = json.loads(message.data)
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise UserInputError(
            f"{log.path}: a message on {channel.topic} is not valid JSON; the file is corrupt"
        ) from None
    if channel.topic == sc.TURNS_TOPIC:
        log.turns.append(data)
    elif channel.topic == sc.TEMPLATE_EDITS_TOPIC:
        log.template_edits.append(data)
    elif channel.topic == sc.RUNS_TOPIC:
        log.runs.append(data)


__all__ = ["SessionLog", "read_session"]
