"""A minimal Foxglove WebSocket client (`websockets`, subprotocol `foxglove.sdk.v1`) for
the live-view tests: it reads `serverInfo` and `advertise`, subscribes, and validates
every data message against the JSON schema its channel advertises. Every wait is
bounded and waits for a message or a state, never for a fixed time.
"""

from __future__ import annotations

import asyncio
import json
import struct
import time

import jsonschema

WAIT_S = 60.0
"""Upper bound for any one wait (a loaded machine); a passing run takes milliseconds."""


async def wait_for(condition, pause=None) -> None:
    """Until `condition()` holds (bounded); `pause` lets an app run between checks."""
    deadline = time.monotonic() + WAIT_S
    while not condition():
        assert time.monotonic() < deadline, "condition not reached"
        if pause is not None:
            await pause()
        else:
            await asyncio.sleep(0.01)


class FoxgloveClient:
    """A minimal foxglove.sdk.v1 client: advertise -> subscribe -> decoded messages."""

    def __init__(self, ws) -> None:
        self.ws = ws
        self.server_info: dict = {}
        self.channels: dict[int, dict] = {}
        self.topic_of_subscription: dict[int, str] = {}
        self.validators: dict[str, jsonschema.Draft202012Validator] = {}
        self.received: list[tuple[str, dict, int]] = []
        """Every data message so far (topic, message, log time)."""
        self._unclaimed: list[tuple[str, dict]] = []

    @classmethod
    async def connect(cls, port: int):
        import websockets

        ws = await websockets.connect(
            f"ws://127.0.0.1:{port}", subprotocols=["foxglove.sdk.v1"], max_size=None
        )
        client = cls(ws)
        client.server_info = json.loads(await asyncio.wait_for(ws.recv(), WAIT_S))
        advertise = json.loads(await asyncio.wait_for(ws.recv(), WAIT_S))
        assert client.server_info["op"] == "serverInfo"
        assert advertise["op"] == "advertise"
        for ch in advertise["channels"]:
            client.channels[ch["id"]] = ch
            assert ch["encoding"] == "json" and ch["schemaEncoding"] == "jsonschema"
            client.validators[ch["topic"]] = jsonschema.Draft202012Validator(
                json.loads(ch["schema"])
            )
        return client

    @property
    def topics(self) -> set[str]:
        return {ch["topic"] for ch in self.channels.values()}

    async def subscribe(self, topics=None) -> None:
        subs = []
        for i, (cid, ch) in enumerate(sorted(self.channels.items())):
            if topics is None or ch["topic"] in topics:
                subs.append({"id": i + 1, "channelId": cid})
                self.topic_of_subscription[i + 1] = ch["topic"]
        await self.ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))

    async def next_message(self, topic: str, where=lambda m: True) -> dict:
        """The first message on `topic` matching `where` not returned before, validated;
        bounded wait."""
        for i, (got_topic, message) in enumerate(self._unclaimed):
            if got_topic == topic and where(message):
                del self._unclaimed[i]
                return message
        deadline = time.monotonic() + WAIT_S
        while True:
            frame = await asyncio.wait_for(self.ws.recv(), max(0.01, deadline - time.monotonic()))
            if isinstance(frame, str):
                continue  # status / unadvertise / advertise: not data
            op, sub_id, log_time_ns = struct.unpack_from("<BIQ", frame)
            assert op == 1
            got_topic = self.topic_of_subscription[sub_id]
            message = json.loads(frame[13:])
            self.validators[got_topic].validate(message)
            self.received.append((got_topic, message, log_time_ns))
            if got_topic == topic and where(message):
                return message
            self._unclaimed.append((got_topic, message))

    def forget_unclaimed(self) -> None:
        """Drop what was received but not asked for, so later waits see only new messages."""
        self._unclaimed.clear()

    async def close(self) -> None:
        await self.ws.close()
