"""`--live`: a real Foxglove WebSocket server, read by a real WebSocket client.

The client is the `websockets` package speaking `foxglove.sdk.v1`: it reads `serverInfo`
and `advertise`, subscribes, and checks every message against the schema its channel
advertises, and that schema against the package's copy of the Foxglove schemas (the
ones the recording tests use). Loopback only, port 0 (the system picks a free one);
every wait is bounded and waits for a message, never for a time.
"""

from __future__ import annotations

import asyncio
import json
import socket
import time
from pathlib import Path

import numpy as np
import pytest
from live_client import FoxgloveClient, wait_for

from extract_chat.cli import main
from extract_chat.errors import UserInputError
from extract_chat.recording import schemas as sc
from extract_chat.recording.live import (
    ROBOT_DESCRIPTION_TOPIC,
    parse_address,
    start_live_server,
)

ROOT = Path(__file__).resolve().parents[2]
def _entity_ids(update: dict) -> set[str]:
    return {e["id"] for e in update["entities"]}


@pytest.fixture
def live():
    server = start_live_server("127.0.0.1:0")
    yield server
    server.close()


@pytest.fixture
def demo_session(tmp_path, real_encoder, monkeypatch):
    import shutil

    from extract_chat.dialogue.factory import build_session

    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return build_session(ROOT / "scenes" / "demo.json", robot="xarm6", encoder=real_encoder,
                         templates_dir=tmp_path / "templates")


def test_the_advertised_schemas_are_the_foxglove_ones_the_log_uses(live):
    async def scenario():
        client = await FoxgloveClient.connect(live.port)
        try:
            assert client.topics == {c.topic for c in sc.CHANNELS} | {ROBOT_DESCRIPTION_TOPIC}
            for ch in client.channels.values():
                if ch["topic"] in sc.CHANNEL_BY_TOPIC:
                    spec = sc.CHANNEL_BY_TOPIC[ch["topic"]]
                    assert ch["schemaName"] == spec.schema_name
                    assert json.loads(ch["schema"]) == sc.load_schema(spec.schema_file)
                else:
                    assert ch["schemaName"] == "std_msgs/msg/String"
        finally:
            await client.close()

    asyncio.run(scenario())


def test_a_client_sees_the_scene_the_robot_and_a_corrected_trajectory(live, demo_session, tmp_path):
    from extract_chat.recording.bridge import attach_sinks, open_recorder

    session = demo_session
    recorder = open_recorder(session, tmp_path / "s.mcap")
    attach_sinks(session, [live, recorder])  # the context is out before anyone listens

    async def scenario():
        client = await FoxgloveClient.connect(live.port)
        try:
            await client.subscribe()
            # a late joiner gets the latched picture: scene, paths, robot, base frame
            scene = await client.next_message(sc.SCENE_TOPIC)
            assert {"object/cup", "object/bowl", "table"} <= _entity_ids(scene)
            lines = await client.next_message(sc.TRAJECTORY_LINES_TOPIC)
            assert {"trajectory/initial", "trajectory/current"} <= _entity_ids(lines)
            urdf = await client.next_message(ROBOT_DESCRIPTION_TOPIC)
            assert urdf["data"].lstrip().startswith("<") and "<robot" in urdf["data"]
            await wait_for(lambda: live.client_count == 1)

            reply = await asyncio.to_thread(session.handle, "stay further away from the cup")
            assert reply.turn["decision"] == "applied"
            new = session.current.trajectory.positions
            update = await client.next_message(
                sc.TRAJECTORY_LINES_TOPIC, lambda m: "trajectory/previous" in _entity_ids(m)
            )
            [current] = [e for e in update["entities"] if e["id"] == "trajectory/current"]
            drawn = np.array([[p["x"], p["y"], p["z"]] for p in current["lines"][0]["points"]])
            np.testing.assert_allclose(drawn, new)
            path = await client.next_message(sc.TRAJECTORY_PATH_TOPIC)
            assert len(path["poses"]) == len(new)
            turn = await client.next_message(sc.TURNS_TOPIC)
            assert turn["utterance"] == "stay further away from the cup"
            # the new plan's motion plays at its own pace, on wall-clock time
            joints = await client.next_message(sc.JOINTS_TOPIC)
            plan = session.current.plan.joint_trajectory
            assert [j["name"] for j in joints["joints"]] == list(plan.joint_names)
            np.testing.assert_allclose([j["position"] for j in joints["joints"]], plan.positions[0])
            tf = await client.next_message(
                sc.TF_TOPIC, lambda m: any(t["child_frame_id"] != sc.ROBOT_BASE_FRAME
                                           for t in m["transforms"])
            )
            stamp_s = tf["transforms"][0]["timestamp"]["sec"]
            assert abs(stamp_s - time.time()) < 3600  # wall clock, not the log's timeline
        finally:
            await client.close()
        await wait_for(lambda: live.client_count == 0)

    try:
        asyncio.run(scenario())
    finally:
        recorder.close()
    assert live.failures == 0, live.last_error
    # the log got the same turn
    from extract_chat.recording.reader import read_session

    assert [t["utterance"] for t in read_session(tmp_path / "s.mcap").turns] == [
        "stay further away from the cup"
    ]


def test_a_port_in_use_is_a_one_line_error_exit_2(capsys):
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        with pytest.raises(UserInputError, match="in use"):
            start_live_server(f"127.0.0.1:{port}")
        code = main(["chat", "--headless", "--no-record", "--live", "--live-address",
                     f"127.0.0.1:{port}"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "in use" in err and "Traceback" not in err


@pytest.mark.parametrize("address", ["8765", "localhost:", ":8765", "host:http", "h:70000"])
def test_a_malformed_address_is_a_one_line_error(address, capsys):
    with pytest.raises(UserInputError, match="--live-address"):
        parse_address(address)
    assert main(["chat", "--headless", "--live", "--live-address", address]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--live-address" in err and "Traceback" not in err


def test_live_address_without_live_is_refused(capsys):
    assert main(["chat", "--headless", "--live-address", "127.0.0.1:0"]) == 2
    assert "needs --live" in capsys.readouterr().err


def test_parse_address_accepts_host_and_port():
    assert parse_address("127.0.0.1:8765") == ("127.0.0.1", 8765)
    assert parse_address("[::1]:0") == ("::1", 0)


def test_help_loads_neither_foxglove_nor_rosbags():
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from extract_chat.cli import main\n"
        "for argv in (['--help'], ['chat', '--help'], ['correct', '--help'], ['replay', '--help']):\n"
        "    try:\n"
        "        main(argv)\n"
        "    except SystemExit:\n"
        "        pass\n"
        "print(sorted(m for m in ('foxglove', 'rosbags', 'websockets') if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                         timeout=120, check=True).stdout
    assert out.strip().splitlines()[-1] == "[]"


@pytest.mark.parametrize("extra", [["--headless"], ["--json"], ["--rematch"]])
def test_replay_live_needs_the_viewer(extra, capsys):
    session = ROOT / "tests" / "data" / "session_short.mcap"
    assert main(["replay", str(session), "--live", *extra]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--live" in err


def test_run_live_moves_the_arm_at_the_plans_pace(live):
    """`run --live`: every simulated sample reaches the client as JointStates and link
    transforms, stamped at the run's wall-clock start + its time in the plan, then the
    run's report; the sim itself runs far faster than that."""
    from extract_chat.cli import build_parser
    from extract_chat.commands import run as run_cmd

    args = build_parser().parse_args(["run", str(ROOT / "scenes" / "demo.json"), "--json"])

    async def scenario():
        client = await FoxgloveClient.connect(live.port)
        try:
            await client.subscribe()
            await wait_for(lambda: live.client_count == 1)
            code = await asyncio.to_thread(run_cmd._correct_and_run, args, live)
            assert code == 0
            report = await client.next_message(sc.RUNS_TOPIC)
            assert report["outcome"] == "completed"
            joints = [m for t, m, _ in client.received if t == sc.JOINTS_TOPIC]
            tfs = [m for t, m, _ in client.received
                   if t == sc.TF_TOPIC and len(m["transforms"]) > 1]
            assert len(joints) > 10 and len(tfs) == len(joints)
            stamps_s = [j["timestamp"]["sec"] + j["timestamp"]["nsec"] * 1e-9 for j in joints]
            assert stamps_s == sorted(stamps_s)
            assert stamps_s[-1] - stamps_s[0] == pytest.approx(report["ran_s"], abs=0.02)
        finally:
            await client.close()

    asyncio.run(scenario())
    assert live.failures == 0, live.last_error


def test_run_in_the_chat_moves_the_arm_live_then_reports(live, demo_session, tmp_path):
    """`/run` in a live chat: the simulated samples reach the client at the plan's pace
    (stamped run start + t), then the run's report; the log gets the run too."""
    from extract_chat.recording.bridge import attach_sinks, open_recorder
    from extract_chat.recording.reader import read_session

    session = demo_session
    recorder = open_recorder(session, tmp_path / "s.mcap")
    attach_sinks(session, [live, recorder])

    async def scenario():
        client = await FoxgloveClient.connect(live.port)
        try:
            await client.subscribe()
            await wait_for(lambda: live.client_count == 1)
            reply = await asyncio.to_thread(session.handle, "/run")
            assert reply.run is not None and reply.run.exit_code == 0, reply.text
            report = await client.next_message(sc.RUNS_TOPIC)
            assert report["outcome"] == reply.run.outcome
            joints = [m for t, m, _ in client.received if t == sc.JOINTS_TOPIC]
            assert len(joints) == len(reply.run.measured_times_s)
            stamps_s = [j["timestamp"]["sec"] + j["timestamp"]["nsec"] * 1e-9 for j in joints]
            assert stamps_s[-1] - stamps_s[0] == pytest.approx(float(reply.run.measured_times_s[-1]), abs=0.02)
            np.testing.assert_allclose([j["position"] for j in joints[-1]["joints"]], reply.run.measured_q[-1])
        finally:
            await client.close()

    try:
        asyncio.run(scenario())
    finally:
        recorder.close()
    assert live.failures == 0, live.last_error
    assert read_session(tmp_path / "s.mcap").turns[-1]["utterance"] == "/run"
