"""`--ros2-bag DIR`: a rosbag2 folder (MCAP storage) read back with `rosbags`, checked
against the plan; bad targets are one line, exit 2, and nothing is half-written."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from extract_chat.cli import main
from extract_chat.errors import UserInputError
from extract_chat.formats import ros2_bag
from extract_chat.formats.ros2_bag import JointSamples, write_ros2_bag

ROOT = Path(__file__).resolve().parents[2]
DEMO = str(ROOT / "scenes" / "demo.json")


def read_bag(path: Path) -> dict[str, list]:
    """Every message per topic, deserialised with rosbags' own ROS 2 types."""
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS2_JAZZY)
    out: dict[str, list] = {}
    assert "storage_identifier: mcap" in (path / "metadata.yaml").read_text()
    with Reader(path) as reader:
        for conn, stamp_ns, data in reader.messages():
            out.setdefault(conn.topic, []).append(
                (conn.msgtype, stamp_ns, store.deserialize_cdr(data, conn.msgtype))
            )
    return out


def _no_leftovers(folder: Path) -> None:
    assert not [p for p in folder.iterdir() if ".partial-" in p.name]


def test_correct_writes_the_plan_as_a_joint_trajectory_bag(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    bag = tmp_path / "bag"
    code = main(["correct", DEMO, "go a bit lower", "--robot", "xarm6", "--json",
                 "--ros2-bag", str(bag)])
    assert code == 0
    plan = json.loads(capsys.readouterr().out)["joint_trajectory"]
    assert (bag / "metadata.yaml").is_file() and list(bag.glob("*.mcap"))
    topics = read_bag(bag)
    assert set(topics) == {ros2_bag.TRAJECTORY_TOPIC}
    [(msgtype, _, msg)] = topics[ros2_bag.TRAJECTORY_TOPIC]
    assert msgtype == "trajectory_msgs/msg/JointTrajectory"
    assert msg.joint_names == plan["joint_names"]
    assert len(msg.points) == len(plan["points"]) > 10
    for got, want in zip(msg.points, plan["points"], strict=True):
        np.testing.assert_allclose(got.positions, want["positions"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got.velocities, want["velocities"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(got.accelerations, want["accelerations"], rtol=0, atol=1e-12)
        t = got.time_from_start.sec + got.time_from_start.nanosec * 1e-9
        assert t == pytest.approx(want["time_from_start"], abs=1e-9)
    _no_leftovers(tmp_path)


def test_run_samples_go_in_as_joint_states(tmp_path):
    from extract_chat.kinematics.timing import JointTrajectory

    times = np.linspace(0.0, 1.0, 11)
    positions = np.column_stack([np.sin(times + k) for k in range(6)])
    names = tuple(f"joint{k + 1}" for k in range(6))
    plan = JointTrajectory(names, times, positions, np.cos(positions), -positions)
    samples = JointSamples(names, times, positions + 1e-3, np.cos(positions))
    bag = write_ros2_bag(tmp_path / "run", plan, samples=samples, start_ns=5_000_000_000)
    topics = read_bag(bag)
    states = topics[ros2_bag.JOINT_STATES_TOPIC]
    assert len(states) == 11
    for (msgtype, stamp_ns, state), t, p in zip(states, times, samples.positions, strict=True):
        assert msgtype == "sensor_msgs/msg/JointState"
        assert stamp_ns == 5_000_000_000 + int(round(t * 1e9))
        assert state.header.stamp.sec * 10**9 + state.header.stamp.nanosec == stamp_ns
        assert state.name == list(names)
        np.testing.assert_allclose(state.position, p)
    [(_, _, traj)] = topics[ros2_bag.TRAJECTORY_TOPIC]
    np.testing.assert_allclose(np.array([pt.positions for pt in traj.points]), positions)


def test_an_existing_folder_is_refused_and_left_alone(tmp_path, capsys):
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "keep.txt").write_text("mine")
    code = main(["correct", DEMO, "go a bit lower", "--robot", "xarm6", "--ros2-bag", str(bag)])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "already exists" in err
    assert [p.name for p in bag.iterdir()] == ["keep.txt"]
    assert (bag / "keep.txt").read_text() == "mine"


def test_a_missing_or_file_parent_is_one_line_exit_2(tmp_path, capsys):
    (tmp_path / "a_file").write_text("x")
    for target in (tmp_path / "no" / "bag", tmp_path / "a_file" / "bag"):
        assert main(["correct", DEMO, "go a bit lower", "--robot", "xarm6",
                     "--ros2-bag", str(target)]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and "does not exist" in err and "Traceback" not in err


def test_ros2_bag_needs_a_robot(tmp_path, capsys):
    assert main(["correct", DEMO, "go a bit lower", "--robot", "none",
                 "--ros2-bag", str(tmp_path / "bag")]) == 2
    assert "need a robot" in capsys.readouterr().err
    assert not (tmp_path / "bag").exists()


def test_a_turn_that_does_not_apply_writes_no_bag(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    code = main(["correct", DEMO, "make it nicer", "--robot", "xarm6",
                 "--ros2-bag", str(tmp_path / "bag")])
    assert code != 0
    assert "not writing" in capsys.readouterr().err
    assert not (tmp_path / "bag").exists()
    _no_leftovers(tmp_path)


def test_a_failure_while_writing_leaves_nothing(tmp_path, monkeypatch):
    from rosbags.rosbag2 import Writer

    from extract_chat.kinematics.timing import JointTrajectory

    def broken_write(self, *args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(Writer, "write", broken_write)
    times = np.linspace(0.0, 1.0, 5)
    plan = JointTrajectory(("j1",), times, times[:, None], times[:, None], times[:, None])
    with pytest.raises(UserInputError, match="cannot write"):
        write_ros2_bag(tmp_path / "bag", plan)
    assert list(tmp_path.iterdir()) == []


def test_export_ros2_bag_in_the_chat(tmp_path, real_encoder, monkeypatch):
    import shutil

    from extract_chat.dialogue.factory import build_session

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    session = build_session(ROOT / "scenes" / "demo.json", robot="xarm6", encoder=real_encoder,
                            templates_dir=tmp_path / "templates")
    assert session.handle("go a bit lower").turn["decision"] == "applied"
    bag = tmp_path / "chat bag"
    reply = session.handle(f"/export '{bag}' --ros2-bag")
    assert reply.kind == "info" and "ROS 2 bag" in reply.text
    plan = session.current.plan.joint_trajectory
    [(_, _, msg)] = read_bag(bag)[ros2_bag.TRAJECTORY_TOPIC]
    assert msg.joint_names == list(plan.joint_names)
    np.testing.assert_allclose(np.array([p.positions for p in msg.points]), plan.positions)
    # the same folder again is refused, and the bag is unchanged
    before = sorted((p.name, p.stat().st_size) for p in bag.iterdir())
    again = session.handle(f"/export '{bag}' --ros2-bag")
    assert again.kind == "error" and "already exists" in again.text
    assert sorted((p.name, p.stat().st_size) for p in bag.iterdir()) == before
    wrong = session.handle(f"/export '{tmp_path / 'x'}' --ros3-bag")
    assert wrong.kind == "error" and "usage" in wrong.text
    assert not (tmp_path / "x").exists()


def test_run_writes_the_plan_and_the_measured_joint_states(tmp_path, capsys):
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.kinematics.plan import plan_trajectory
    from extract_chat.kinematics.robot import load_robot

    bag = tmp_path / "run bag"
    code = main(["run", DEMO, "--json", "--ros2-bag", str(bag)])
    assert code == 0
    report = json.loads(capsys.readouterr().out)["run"]
    scene = load_scene(DEMO)
    plan = plan_trajectory(load_robot("xarm6"), scene, scene.trajectory, rate_hz=100.0).joint_trajectory
    topics = read_bag(bag)
    [(_, start_ns, traj)] = topics[ros2_bag.TRAJECTORY_TOPIC]
    assert traj.joint_names == list(plan.joint_names)
    np.testing.assert_allclose(np.array([p.positions for p in traj.points]), plan.positions, atol=1e-12)
    states = topics[ros2_bag.JOINT_STATES_TOPIC]
    assert len(states) > 10
    assert all(s.name == list(plan.joint_names) for _, _, s in states)
    last_s = (states[-1][1] - start_ns) / 1e9
    assert last_s == pytest.approx(report["ran_s"], abs=0.02)
    # the measured joints follow the plan (the sim tracks within millimetres)
    np.testing.assert_allclose(states[-1][2].position, plan.positions[-1], atol=0.05)


def test_run_checks_the_bag_folder_before_moving(tmp_path, capsys):
    bag = tmp_path / "bag"
    bag.mkdir()
    assert main(["run", DEMO, "--ros2-bag", str(bag)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "already exists" in err
    assert list(bag.iterdir()) == []
