"""`bench` key `live_latency_ms`: from a turn's reply to its first message at a connected
Foxglove client (goal: within 100 ms).

Why it is measured this way:
- Real parts end to end: a real dialogue session on the demo scene with the xArm6 (so a
  correction carries its plan and link poses), the real `LiveServer` on a free loopback
  port, and a real WebSocket client (`websockets`, `foxglove.sdk.v1`) subscribed to every
  topic, on its own thread in the same process so both ends read one clock
  (`time.perf_counter_ns`).
- "The reply" is the moment the engine hands it to its observers: a stamping observer
  is put first, before the sinks. "Its first message" is the turn's first `/conversation`
  line (the person's utterance), recognised by its text, so a motion preview still
  playing from the turn before cannot be mistaken for it.
- Each turn waits for its message before the next one starts (bounded), so turns do not
  overlap; corrections and `/undo` alternate so every turn changes the path.
"""

from __future__ import annotations

import asyncio
import json
import queue
import struct
import threading
import time

import numpy as np

from extract_chat.resources import default_scene_for

UTTERANCES = ("go a bit lower", "/undo")
WAIT_S = 30.0
GOAL_MS = 100.0


def bench_live_latency(matcher, repeats: int = 20) -> dict:
    """p50/p90 [ms] over `repeats` turns, after one warm-up turn pair."""
    from extract_chat.dialogue.engine import Session
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.kinematics.robot import load_robot
    from extract_chat.recording.bridge import attach_sinks
    from extract_chat.recording.live import start_live_server

    scene = load_scene(default_scene_for("manipulation"))
    session = Session(scene, matcher, robot=load_robot("xarm6"), task=matcher.pack.name)
    live = start_live_server("127.0.0.1:0")
    client = _ClientThread(live.port)
    try:
        attach_sinks(session, [live])
        reply_ns: list[int] = []
        session.observers.insert(0, lambda reply: reply_ns.append(time.perf_counter_ns()))
        client.start()
        # every channel, not just one: a turn published before the server has applied the
        # /conversation subscription would never reach the client
        client.wait_ready(lambda: live.subscription_count >= client.channel_count)
        samples_ms = []
        for i in range(2 + repeats):
            utterance = UTTERANCES[i % len(UTTERANCES)]
            session.handle(utterance)
            received_ns = client.wait_for_line(utterance)
            if i >= 2:  # warm-up: the first encode and plan
                samples_ms.append((received_ns - reply_ns[-1]) / 1e6)
    finally:
        client.stop()
        live.close()
    p50, p90 = (float(np.percentile(samples_ms, q)) for q in (50, 90))
    return {"p50": p50, "p90": p90, "turns": len(samples_ms), "goal_ms": GOAL_MS,
            "met": bool(p90 <= GOAL_MS)}


class _ClientThread:
    """A foxglove.sdk.v1 client on its own event loop thread; it puts (receive time, text)
    of every `/conversation` message on a queue."""

    def __init__(self, port: int) -> None:
        self.port = port
        self.lines: queue.Queue = queue.Queue()
        self._subscribed = threading.Event()
        self.channel_count = 0
        """How many channels the client asked for (set before `_subscribed`)."""
        self._error: BaseException | None = None
        self._loop = asyncio.new_event_loop()
        self._thread = threading.Thread(target=self._run, name="bench live client", daemon=True)
        self._stop: asyncio.Event | None = None

    def start(self) -> None:
        self._thread.start()

    def wait_ready(self, condition) -> None:
        deadline = time.monotonic() + WAIT_S
        if not self._subscribed.wait(WAIT_S):
            raise RuntimeError(f"live bench: the client did not subscribe ({self._error})")
        while not condition():
            if time.monotonic() > deadline:
                raise RuntimeError("live bench: the server did not see the client")
            time.sleep(0.005)

    def wait_for_line(self, text: str) -> int:
        deadline = time.monotonic() + WAIT_S
        while True:
            try:
                received_ns, line = self.lines.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                raise RuntimeError(f"live bench: no message for {text!r} ({self._error})") from None
            if line == text:
                return received_ns

    def stop(self) -> None:
        if self._stop is not None:
            self._loop.call_soon_threadsafe(self._stop.set)
        self._thread.join(timeout=WAIT_S)

    def _run(self) -> None:
        try:
            self._loop.run_until_complete(self._main())
        except BaseException as err:  # reported by the waits
            self._error = err
        finally:
            self._loop.close()

    async def _main(self) -> None:
        import websockets

        self._stop = asyncio.Event()
        async with websockets.connect(
            f"ws://127.0.0.1:{self.port}", subprotocols=["foxglove.sdk.v1"], max_size=None
        ) as ws:
            await ws.recv()  # serverInfo
            advertise = json.loads(await ws.recv())
            topics = {}
            subs = []
            for i, ch in enumerate(advertise["channels"]):
                topics[i + 1] = ch["topic"]
                subs.append({"id": i + 1, "channelId": ch["id"]})
            self.channel_count = len(subs)
            await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
            self._subscribed.set()
            stop = asyncio.ensure_future(self._stop.wait())
            while not self._stop.is_set():
                recv = asyncio.ensure_future(ws.recv())
                done, _ = await asyncio.wait({recv, stop}, return_when=asyncio.FIRST_COMPLETED)
                if recv not in done:
                    recv.cancel()
                    break
                frame = recv.result()
                now_ns = time.perf_counter_ns()
                if isinstance(frame, bytes) and frame[:1] == b"\x01":
                    _, sub_id, _ = struct.unpack_from("<BIQ", frame)
                    if topics.get(sub_id) == "/conversation":
                        self.lines.put((now_ns, json.loads(frame[13:])["message"]))


def main() -> None:
    """`python -m extract_chat.evaluation.live_bench`: this figure alone, as JSON."""
    import argparse

    from extract_chat.commands.common import build_matcher

    matcher = build_matcher(argparse.Namespace(templates=None, threshold=0.6, encoder=None), "manipulation")
    print(json.dumps(bench_live_latency(matcher, 20)))


if __name__ == "__main__":
    main()
