"""Topics, schemas and the JSON form of our own types in a session recording.

Why it is built this way:
- Every channel is JSON with a JSON Schema, so Foxglove shows each message and the
  tests can validate each one against exactly the schema its channel claims. The
  Foxglove schemas are copied into the package (`schemas/foxglove/`) so a recording
  can be written without the repository around it.
- One table (`CHANNELS`) says which topic carries which schema; the recorder registers
  from it and the reader and tests look names up in it, so they cannot drift apart.
- A trajectory is stored as plain lists (`trajectory_to_dict`) and comes back as a
  validated `Trajectory` (`trajectory_from_dict`), which is what replay needs.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np

from extract_chat.scene import Trajectory

FORMAT_VERSION = "1"
"""Version of the recording layout (topics, schemas, metadata keys)."""

WORLD_FRAME = "world"
"""Frame id of the scene's world frame (every position in a scene is in it)."""

ROBOT_BASE_FRAME = "robot_base"
"""Frame id of the robot's base; link transforms on `/tf` are relative to it."""

SESSION_METADATA = "extract_chat.session"
"""Name of the metadata record written when a session starts."""

CONTEXT_METADATA = "extract_chat.context"
"""Name of the metadata record written with the scene context (scene, robot, templates)."""

TURN_SCHEMA = "extract_chat.Turn"
TEMPLATE_EDIT_SCHEMA = "extract_chat.TemplateEdit"
RUN_REPORT_SCHEMA = "extract_chat.RunReport"
RUN_CONTACT_SCHEMA = "extract_chat.RunContact"

# Topics
SCENE_TOPIC = "/scene"
"""SceneUpdate: the objects (spheres or boxes with labels) and the table."""
TRAJECTORY_LINES_TOPIC = "/trajectory/lines"
"""SceneUpdate: line strips of the initial (grey), previous (orange), current (green) path."""
TRAJECTORY_PATH_TOPIC = "/trajectory/path"
"""PosesInFrame: the current path's waypoints."""
CONVERSATION_TOPIC = "/conversation"
"""Log: the person's utterances (name "user") and the replies (name "assistant")."""
TURNS_TOPIC = "/turns"
"""extract_chat.Turn: one message per turn; the record replay and curation read."""
TEMPLATE_EDITS_TOPIC = "/templates/edits"
"""extract_chat.TemplateEdit: phrases added or forgotten during the session."""
JOINTS_TOPIC = "/robot/joints"
"""JointStates: the timed joint trajectory of a turn, sampled."""
TF_TOPIC = "/tf"
"""FrameTransforms: world -> robot base, and robot base -> each link over time."""
RUN_PLANNED_TOPIC = "/run/joints/planned"
"""JointStates: the joint trajectory a run was given, sampled, on the run's timeline."""
RUN_MEASURED_TOPIC = "/run/joints/measured"
"""JointStates: the joints measured during a run (simulated or read from the arm)."""
RUN_CONTACTS_TOPIC = "/run/contacts"
"""extract_chat.RunContact: a link touching the table or an object, when it started."""
RUNS_TOPIC = "/runs"
"""extract_chat.RunReport: one message per run, written last in the run."""


@dataclass(frozen=True)
class ChannelSpec:
    topic: str
    schema_name: str
    schema_file: str
    """Path of the schema inside `extract_chat/recording/schemas/`."""


CHANNELS: tuple[ChannelSpec, ...] = (
    ChannelSpec(SCENE_TOPIC, "foxglove.SceneUpdate", "foxglove/SceneUpdate.json"),
    ChannelSpec(TRAJECTORY_LINES_TOPIC, "foxglove.SceneUpdate", "foxglove/SceneUpdate.json"),
    ChannelSpec(TRAJECTORY_PATH_TOPIC, "foxglove.PosesInFrame", "foxglove/PosesInFrame.json"),
    ChannelSpec(CONVERSATION_TOPIC, "foxglove.Log", "foxglove/Log.json"),
    ChannelSpec(TURNS_TOPIC, TURN_SCHEMA, "turn.json"),
    ChannelSpec(TEMPLATE_EDITS_TOPIC, TEMPLATE_EDIT_SCHEMA, "template_edit.json"),
    ChannelSpec(JOINTS_TOPIC, "foxglove.JointStates", "foxglove/JointStates.json"),
    ChannelSpec(TF_TOPIC, "foxglove.FrameTransforms", "foxglove/FrameTransforms.json"),
    ChannelSpec(RUN_PLANNED_TOPIC, "foxglove.JointStates", "foxglove/JointStates.json"),
    ChannelSpec(RUN_MEASURED_TOPIC, "foxglove.JointStates", "foxglove/JointStates.json"),
    ChannelSpec(RUN_CONTACTS_TOPIC, RUN_CONTACT_SCHEMA, "run_contact.json"),
    ChannelSpec(RUNS_TOPIC, RUN_REPORT_SCHEMA, "run_report.json"),
)

CHANNEL_BY_TOPIC: dict[str, ChannelSpec] = {c.topic: c for c in CHANNELS}

MESSAGE_ENCODING = "json"
SCHEMA_ENCODING = "jsonschema"

TURN_REQUIRED_KEYS: tuple[str, ...] = (
    "index",
    "utterance",
    "kind",
    "decision",
    "reason",
    "reply",
    "features",
    "candidates",
    "confidence",
    "phrase",
    "question",
    "answer_to",
    "intensity",
    "template_version",
    "effect",
    "executable",
    "duration_s",
    "trajectory",
)
"""Keys every Turn must have (mirrors `required` in turn.json; a test checks they agree)."""

RUN_REQUIRED_KEYS: tuple[str, ...] = (
    "run", "after_turn", "backend", "target", "outcome", "exit_code", "summary", "lines",
    "stop_reason", "planned_duration_s", "ran_s", "max_tracking_error_m", "contacts", "bug",
)
"""Keys every RunReport must have (mirrors `required` in run_report.json)."""

TEMPLATE_EDIT_REQUIRED_KEYS: tuple[str, ...] = (
    "action",
    "feature",
    "phrase",
    "file",
    "template_version",
)


@cache
def schema_bytes(schema_file: str) -> bytes:
    """A schema shipped in the package as compact JSON, as written into the MCAP.

    Compact because the summary repeats every schema uncompressed: the indented
    SceneUpdate schema alone is 50 kB.
    """
    text = resources.files("extract_chat.recording").joinpath("schemas", schema_file).read_bytes()
    return json.dumps(json.loads(text), separators=(",", ":"), ensure_ascii=False).encode()


def load_schema(schema_file: str) -> dict:
    """A schema shipped in the package, parsed (a fresh dict each call)."""
    return json.loads(schema_bytes(schema_file))


def schema_for_topic(topic: str) -> dict:
    return load_schema(CHANNEL_BY_TOPIC[topic].schema_file)


def trajectory_to_dict(trajectory: Trajectory) -> dict:
    """The JSON form of a trajectory: positions [m], optional speed and quaternions xyzw."""
    return {
        "positions": trajectory.positions.tolist(),
        "speed": None if trajectory.speed is None else trajectory.speed.tolist(),
        "orientations": None
        if trajectory.orientations is None
        else trajectory.orientations.tolist(),
    }


def trajectory_from_dict(data: dict) -> Trajectory:
    """Inverse of `trajectory_to_dict`; validates like any trajectory (SceneError if bad)."""
    speed = data.get("speed")
    orientations = data.get("orientations")
    return Trajectory(
        positions=np.asarray(data["positions"], dtype=float),
        speed=None if speed is None else np.asarray(speed, dtype=float),
        orientations=None if orientations is None else np.asarray(orientations, dtype=float),
    )
