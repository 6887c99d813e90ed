"""Write a joint trajectory as a ROS 2 bag (rosbag2 folder, MCAP storage) for `ros2 bag play`.

Why it is built this way:
- `rosbags` writes rosbag2 in pure Python with the ROS 2 message definitions built in,
  so no ROS install is needed here. Messages are CDR-serialised against the ROS 2 Jazzy
  type store; the bag format is version 8 (the oldest `rosbags` writes; read by Jazzy
  and later).
- What goes in: `/joint_trajectory`, one `trajectory_msgs/msg/JointTrajectory` holding
  the whole plan (joint names as in the URDF, each point's positions, velocities and
  accelerations [rad, rad/s, rad/s^2] and `time_from_start`); for a run, also
  `/joint_states`, one `sensor_msgs/msg/JointState` per sample of the arm's state,
  stamped at the start time plus the sample's time.
- Nothing half-written: the bag is written in a hidden folder next to the target and
  renamed into place only when complete; an existing target is refused, never merged
  or overwritten. `check_bag_target` lets a command fail before doing any work.
- `rosbags` is imported inside the functions: `--help` never loads it.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from extract_chat.errors import UserInputError

TRAJECTORY_TOPIC = "/joint_trajectory"
JOINT_STATES_TOPIC = "/joint_states"
TRAJECTORY_TYPE = "trajectory_msgs/msg/JointTrajectory"
JOINT_STATE_TYPE = "sensor_msgs/msg/JointState"
BAG_VERSION = 8
FRAME_ID = "robot_base"


@dataclass(frozen=True)
class JointSamples:
    """States of the arm over time (a run): times [s] (M,), positions [rad] (M, nq),
    optional velocities [rad/s] (M, nq), named like the URDF's joints."""

    joint_names: tuple[str, ...]
    times_s: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray | None = None


def check_bag_target(directory: str | os.PathLike, *, flag: str = "--ros2-bag") -> Path:
    """The target folder, if a bag can be written there; else a one-line `UserInputError`."""
    path = Path(directory).expanduser()
    if path.exists() or path.is_symlink():
        raise UserInputError(f"{flag} {path}: already exists; give a new folder name (a bag is never overwritten)")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        raise UserInputError(f"{flag} {path}: folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UserInputError(f"{flag} {path}: folder {parent} is not writable")
    return path


def write_ros2_bag(
    directory: str | os.PathLike,
    trajectory,
    *,
    samples: JointSamples | None = None,
    start_ns: int | None = None,
    flag: str = "--ros2-bag",
) -> Path:
    """Write `trajectory` (a `kinematics.timing.JointTrajectory`) and optionally a run's
    `samples` as a rosbag2 folder at `directory`; returns its path.

    `start_ns`: the bag's start time (default: now); the trajectory message is stamped
    then, each sample at `start_ns + t`.
    """
    path = check_bag_target(directory, flag=flag)
    from rosbags.rosbag2 import StoragePlugin, Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    start_ns = time.time_ns() if start_ns is None else int(start_ns)
    names = [str(n) for n in trajectory.joint_names]
    message = _trajectory_message(store, trajectory, names, start_ns)
    states = [] if samples is None else _state_messages(store, samples, start_ns)

    staging = Path(tempfile.mkdtemp(prefix=f".{path.name}.partial-", dir=path.parent))
    try:
        staged = staging / path.name
        with Writer(staged, version=BAG_VERSION, storage_plugin=StoragePlugin.MCAP) as writer:
            conn = writer.add_connection(TRAJECTORY_TOPIC, TRAJECTORY_TYPE, typestore=store)
            writer.write(conn, start_ns, store.serialize_cdr(message, TRAJECTORY_TYPE))
            if states:
                conn = writer.add_connection(JOINT_STATES_TOPIC, JOINT_STATE_TYPE, typestore=store)
                for stamp_ns, state in states:
                    writer.write(conn, stamp_ns, store.serialize_cdr(state, JOINT_STATE_TYPE))
        if path.exists():
            raise UserInputError(f"{flag} {path}: appeared while writing; nothing written")
        os.rename(staged, path)
    except OSError as err:
        raise UserInputError(f"{flag} {path}: cannot write ({err.strerror or err})") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return path


def _stamp(store, stamp_ns: int, frame_id: str = FRAME_ID):
    Time = store.types["builtin_interfaces/msg/Time"]
    Header = store.types["std_msgs/msg/Header"]
    sec, nanosec = divmod(int(stamp_ns), 1_000_000_000)
    return Header(stamp=Time(sec=sec, nanosec=nanosec), frame_id=frame_id)


def _duration(store, seconds: float):
    Duration = store.types["builtin_interfaces/msg/Duration"]
    total_ns = int(round(float(seconds) * 1e9))
    sec, nanosec = divmod(total_ns, 1_000_000_000)
    return Duration(sec=sec, nanosec=nanosec)


def _trajectory_message(store, trajectory, names: Sequence[str], start_ns: int):
    Trajectory = store.types[TRAJECTORY_TYPE]
    Point = store.types["trajectory_msgs/msg/JointTrajectoryPoint"]
    positions = np.asarray(trajectory.positions, dtype=np.float64)
    velocities = np.asarray(trajectory.velocities, dtype=np.float64)
    accelerations = np.asarray(trajectory.accelerations, dtype=np.float64)
    empty = np.zeros(0, dtype=np.float64)
    points = [
        Point(
            positions=positions[i].copy(),
            velocities=velocities[i].copy(),
            accelerations=accelerations[i].copy(),
            effort=empty,
            time_from_start=_duration(store, t),
        )
        for i, t in enumerate(np.asarray(trajectory.times_s, dtype=float))
    ]
    return Trajectory(header=_stamp(store, start_ns), joint_names=list(names), points=points)


def _state_messages(store, samples: JointSamples, start_ns: int) -> list:
    JointState = store.types[JOINT_STATE_TYPE]
    positions = np.asarray(samples.positions, dtype=np.float64)
    velocities = None if samples.velocities is None else np.asarray(samples.velocities, dtype=np.float64)
    empty = np.zeros(0, dtype=np.float64)
    out = []
    for i, t in enumerate(np.asarray(samples.times_s, dtype=float)):
        stamp_ns = start_ns + int(round(t * 1e9))
        out.append((stamp_ns, JointState(
            header=_stamp(store, stamp_ns),
            name=[str(n) for n in samples.joint_names],
            position=positions[i].copy(),
            velocity=empty if velocities is None else velocities[i].copy(),
            effort=empty,
        )))
    return out
