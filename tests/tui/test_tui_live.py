"""`--live` in the apps: the status line shows the address and the connected clients;
the replay viewer shows each step to a real Foxglove WebSocket client."""

from __future__ import annotations

import numpy as np
import pytest
from live_client import FoxgloveClient, wait_for

from extract_chat.recording import schemas as sc
from extract_chat.recording.live import start_live_server
from extract_chat.tui.widgets.status import StatusLine


@pytest.fixture
def live():
    server = start_live_server("127.0.0.1:0")
    yield server
    server.close()


async def test_the_status_line_shows_the_address_and_the_clients(harness, live):
    async with harness(live=live) as h:
        status = h.app.query_one(StatusLine)
        assert f"live 127.0.0.1:{live.port} (0 clients)" in status.text
        client = await FoxgloveClient.connect(live.port)
        try:
            await client.subscribe()
            await wait_for(lambda: "(1 client)" in status.text, h.pilot.pause)
            reply = await h.say("go a bit lower")
            assert reply.turn["decision"] == "applied"
            message = await client.next_message(
                sc.CONVERSATION_TOPIC, lambda m: m["message"] == "go a bit lower"
            )
            assert message["name"] == "user"
        finally:
            await client.close()
        await wait_for(lambda: "(0 clients)" in status.text, h.pilot.pause)


async def test_replay_live_shows_each_step(tmp_path, encoder, live):
    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_recorder
    from extract_chat.recording.reader import read_session
    from extract_chat.tui.replay import ReplayApp

    path = tmp_path / "s.mcap"
    session = build_session(None, robot="none", encoder=encoder)
    recorder = attach_recorder(session, path)
    for line in ("go up", "/undo"):
        session.handle(line)
    recorder.close()
    log = read_session(path)

    app = ReplayApp(log, live=live)
    async with app.run_test(size=(120, 40)) as pilot:
        client = await FoxgloveClient.connect(live.port)
        try:
            await client.subscribe()
            scene = await client.next_message(sc.SCENE_TOPIC)
            assert "object/cup" in {e["id"] for e in scene["entities"]}
            await pilot.press("n")
            turn = await client.next_message(sc.TURNS_TOPIC)
            assert turn["utterance"] == "go up"
            lines = await client.next_message(
                sc.TRAJECTORY_LINES_TOPIC,
                lambda m: "trajectory/previous" in {e["id"] for e in m["entities"]},
            )
            [current] = [e for e in lines["entities"] if e["id"] == "trajectory/current"]
            drawn = [[p["x"], p["y"], p["z"]] for p in current["lines"][0]["points"]]
            np.testing.assert_allclose(drawn, log.turns[0]["trajectory"]["positions"])
            await wait_for(lambda: "(1 client)" in str(app.query_one("#replay-head").render()),
                           pilot.pause)
            # back to the start: the turn's lines are cleared, the initial picture returns
            client.forget_unclaimed()  # everything of step 1 has been read (its /turns came)
            await pilot.press("home")
            cleared = await client.next_message(
                sc.TRAJECTORY_LINES_TOPIC, lambda m: [d["type"] for d in m["deletions"]] == [1]
            )
            assert cleared["entities"] == []
            # the server sends each topic in order, but not one topic after another: a line of
            # step 1 may still arrive after its /turns (it did on a loaded machine), so wait for
            # the first picture that is not step 1's
            initial = await client.next_message(
                sc.TRAJECTORY_LINES_TOPIC,
                lambda m: "trajectory/previous" not in {e["id"] for e in m["entities"]} and m["entities"],
            )
            assert {e["id"] for e in initial["entities"]} == {"trajectory/initial", "trajectory/current"}
        finally:
            await client.close()
