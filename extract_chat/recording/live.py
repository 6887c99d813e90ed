"""Publish a session live to the Foxglove app over WebSocket (`--live`).

Why it is built this way:
- Same messages as the log: every topic's messages come from `messages.py`, the builder
  the session log uses; this module only decides the time (the wall clock: live
  messages carry `time.time_ns()`; the log keeps its own timeline) and the transport
  (a `foxglove-sdk` WebSocket server). It adds `/robot_description`, the URDF as a
  `std_msgs/msg/String`-shaped JSON message, which Foxglove's URDF layer reads.
- A turn's timed motion (the new plan's joint states and link transforms) is played at
  its own pace on a small player thread, so the arm previews the motion in Foxglove;
  the next turn or a run replaces what is still pending. Everything else goes out at
  once, on the caller's thread (the first message of a turn reaches a connected client
  within milliseconds: `bench` key `live_latency_ms`).
- Late joiners see the current picture: the last state of each "latched" topic (the
  scene, the path lines with their entities merged by id, the path poses, the arm's
  transforms and joints, the robot description) is sent again when a client subscribes
  to it. History topics (conversation, turns, template edits) are not replayed.
- Connected clients are counted as clients subscribed to at least one topic: the SDK
  reports subscriptions (and their end when a client leaves), not bare connections,
  and the Foxglove app subscribes as soon as a panel shows a topic.
- `foxglove` is imported inside `start_live_server` only: `--help` never loads it.
- Publishing never takes the session down: a failure to publish is counted and shown
  in the status, the conversation and the log go on.
"""

from __future__ import annotations

import functools
import threading
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.recording import foxglove as fg
from extract_chat.recording import messages as msg
from extract_chat.recording import schemas as sc
from extract_chat.scene import Scene, Trajectory

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8765
DEFAULT_ADDRESS = f"{DEFAULT_HOST}:{DEFAULT_PORT}"

ROBOT_DESCRIPTION_TOPIC = "/robot_description"
"""The URDF as `{"data": <xml>}`; only live (the log attaches the URDF as a file)."""
ROBOT_DESCRIPTION_SCHEMA = "std_msgs/msg/String"
_STRING_SCHEMA = (
    b'{"title":"std_msgs/msg/String","type":"object",'
    b'"properties":{"data":{"type":"string"}},"required":["data"]}'
)

LATCHED_TOPICS = (
    sc.SCENE_TOPIC,
    sc.TRAJECTORY_LINES_TOPIC,
    sc.TRAJECTORY_PATH_TOPIC,
    sc.TF_TOPIC,
    sc.JOINTS_TOPIC,
    ROBOT_DESCRIPTION_TOPIC,
)
"""Topics whose last state a client gets again when it subscribes."""

_SCENE_UPDATE_TOPICS = (sc.SCENE_TOPIC, sc.TRAJECTORY_LINES_TOPIC)


def _guarded(method):
    """A sink call that fails is counted, never raised: the log and the dialogue go on."""

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        try:
            return method(self, *args, **kwargs)
        except Exception as err:
            self.failures += 1
            self.last_error = f"{type(err).__name__}: {err}"
            return None

    return wrapper


def parse_address(text: str) -> tuple[str, int]:
    """`HOST:PORT` -> (host, port); a one-line `UserInputError` for anything else.

    Port 0 asks the system for a free port (tests)."""
    host, sep, port_text = str(text).strip().rpartition(":")
    host = host.strip("[]")
    if not sep or not host or not port_text.isdigit():
        raise UserInputError(
            f"--live-address {text!r}: expected HOST:PORT, e.g. {DEFAULT_ADDRESS}"
        )
    port = int(port_text)
    if not 0 <= port <= 65535:
        raise UserInputError(f"--live-address {text!r}: port must be 0-65535, got {port}")
    return host, port


class LiveServer:
    """A running Foxglove WebSocket server fed with a session's messages.

    Build it with `start_live_server`. It takes the same calls as `SessionRecorder`
    (`record_context`, `record_turn`, `record_template_edit`, `record_run_sample`,
    `close`), which is what `bridge.attach_sinks` drives.
    """

    def __init__(
        self, server, context, channels: Mapping[str, Any], host: str, clock: Callable[[], int]
    ):
        self._server = server
        self._context = context  # the channels are advertised only while it lives
        self._channels = dict(channels)
        self.host = host
        self.port = int(server.port)
        self._clock = clock
        self._lock = threading.Lock()
        """Guards the latched state and orders publishing; never taken in server callbacks."""
        self._subs_lock = threading.Lock()
        self._latched: dict[str, dict] = {}
        self._entities: dict[str, dict[str, dict]] = {t: {} for t in _SCENE_UPDATE_TOPICS}
        self._subscriptions: dict[int, set[int]] = {}
        self._topic_by_channel = {ch.id(): topic for topic, ch in self._channels.items()}
        self._base_pose: msg.Pose = msg.world_to_base_identity()
        self._current: Trajectory | None = None
        self._run_start: tuple[int, int] | None = None
        """(wall clock, monotonic) [ns] of the run being played, None between runs."""
        self._run_last_s = 0.0
        self._player = _MotionPlayer(self._publish_one, self._resend)
        self._closed = False
        self._had_context = False
        self.published = 0
        """Messages sent (or offered to the server with no one listening)."""
        self.failures = 0
        self.last_error: str | None = None

    # -- status -------------------------------------------------------------------------

    @property
    def address(self) -> str:
        return f"{self.host}:{self.port}"

    @property
    def client_count(self) -> int:
        with self._subs_lock:
            return sum(1 for subs in self._subscriptions.values() if subs)

    @property
    def subscription_count(self) -> int:
        """Channel subscriptions over all clients (a client's subscribe request is applied
        one channel at a time, so this tells when all of it has landed)."""
        with self._subs_lock:
            return sum(len(subs) for subs in self._subscriptions.values())

    def status_text(self) -> str:
        """For the status line: `live 127.0.0.1:8765 (1 client)`."""
        n = self.client_count
        text = f"live {self.address} ({n} client{'' if n == 1 else 's'})"
        if self.failures:
            text += f", {self.failures} not sent"
        return text

    # -- the sink calls (same as SessionRecorder) -------------------------------------

    @_guarded
    def record_context(
        self,
        *,
        scene: Scene,
        scene_json: dict | None = None,
        templates: Mapping[str, str] | None = None,
        robot_urdf: str | None,
        robot_name: str | None = None,
    ) -> None:
        del scene_json, templates, robot_name  # the log's attachments; nothing to show live
        with self._lock:
            self._base_pose = msg.world_to_base(scene)
            self._current = scene.trajectory
            for t in _SCENE_UPDATE_TOPICS:
                self._entities[t].clear()
        self._player.cancel()
        stamp_ns = self._clock()
        out = msg.context_messages(scene, stamp_ns)
        if self._had_context:  # a new context (replay's steps): nothing of the old one stays
            clear = fg.scene_update([], [{**fg.deletion("", stamp_ns), "type": 1}])
            out = [msg.Outgoing(t, clear, stamp_ns) for t in _SCENE_UPDATE_TOPICS] + out
        self._had_context = True
        if robot_urdf is not None:
            out.append(
                msg.Outgoing(ROBOT_DESCRIPTION_TOPIC, msg.robot_description(robot_urdf), stamp_ns)
            )
        self._publish(out)

    @_guarded
    def record_turn(
        self,
        turn: Mapping[str, Any],
        *,
        before: Trajectory | None,
        after: Trajectory | None,
        joint_trajectory: Mapping[str, Any] | None = None,
        link_poses: msg.LinkPoses | None = None,
    ) -> None:
        with self._lock:
            current = next((t for t in (after, before, self._current) if t is not None), None)
            base_pose = self._base_pose
        turn = msg.complete_turn(turn, current)
        out = msg.turn_messages(
            turn,
            self._clock(),
            before=before,
            after=after,
            current=current,
            base_pose=base_pose,
            joint_trajectory=joint_trajectory,
            link_poses=link_poses,
        )
        now, later = [o for o in out if o.offset_ns == 0], [o for o in out if o.offset_ns > 0]
        if joint_trajectory is not None or link_poses:
            # new motion replaces what still plays; a turn without (a /run's reply, a
            # question) leaves a run's samples playing
            self._player.cancel()
            with self._lock:
                self._run_start = None
        self._publish(now)
        self._player.add([(time.monotonic_ns() + o.offset_ns, o) for o in later])
        with self._lock:
            if after is not None:
                self._current = after

    @_guarded
    def record_template_edit(self, edit: Mapping[str, Any]) -> None:
        self._publish(msg.template_edit_messages(edit, self._clock()))

    @_guarded
    def record_run_sample(
        self,
        joint_names: Sequence[str],
        positions: Sequence[float],
        *,
        velocities: Sequence[float] | None = None,
        links: Mapping[str, tuple[Sequence[float], Sequence[float]]] | None = None,
        time_s: float | None = None,
    ) -> None:
        """The arm's state during a run: JointStates and the links on `/tf`.

        Without `time_s`, published now (a real arm's samples arrive in real time). With
        `time_s` (seconds since the run started), played at the plan's pace: sample t
        goes out t seconds after the run's first sample, stamped with the wall clock of
        then, however fast the backend produced it (the simulator runs ~100x faster than
        real time). A `time_s` not after the last one starts a new run; a run replaces
        any motion preview still playing.
        """
        if time_s is None:
            self._player.cancel()
            with self._lock:
                base_pose, self._run_start = self._base_pose, None
            self._publish(
                msg.run_sample_messages(
                    joint_names, positions, self._clock(),
                    base_pose=base_pose, velocities=velocities, links=links,
                )
            )
            return
        with self._lock:
            if self._run_start is None or time_s <= self._run_last_s:
                self._player.cancel()
                self._run_start = (self._clock(), time.monotonic_ns())
            self._run_last_s = float(time_s)
            (wall0_ns, mono0_ns), base_pose = self._run_start, self._base_pose
        offset_ns = int(round(float(time_s) * 1e9))
        out = msg.run_sample_messages(
            joint_names, positions, wall0_ns + offset_ns,
            base_pose=base_pose, velocities=velocities, links=links,
        )
        self._player.add([(mono0_ns + offset_ns, o) for o in out])

    @_guarded
    def record_run(
        self,
        run: Mapping[str, Any],
        *,
        planned: Mapping[str, Any] | None = None,
        measured: Mapping[str, Any] | None = None,
    ) -> None:
        """A finished run: its summary line and report, after the run's samples still
        playing. The planned and measured joint series are the log's (the live view
        already showed the samples as the arm moved)."""
        del planned, measured
        with self._lock:
            run_start, last_s = self._run_start, self._run_last_s
        now = [o for o in msg.run_messages(run, self._clock(), planned=_NO_JOINTS, measured=_NO_JOINTS)
               if o.offset_ns == 0]
        if run_start is None:
            self._publish(now)
            return
        due_ns = run_start[1] + int(round(last_s * 1e9))
        stamp_ns = run_start[0] + int(round(last_s * 1e9))
        self._player.add([(due_ns, _restamped(o, stamp_ns)) for o in now])

    def drain(self, timeout_s: float) -> bool:
        """Wait until everything scheduled has gone out (bounded); True if it has."""
        return self._player.wait_idle(timeout_s)

    def close(self) -> None:
        """Stop the player and the server (idempotent)."""
        if self._closed:
            return
        self._closed = True
        self._player.stop()
        try:
            self._server.stop()
        except Exception:  # already stopped: nothing to do
            pass

    # -- publishing ---------------------------------------------------------------------

    def _publish(self, outgoing: Sequence[msg.Outgoing]) -> None:
        for o in outgoing:
            self._publish_one(o)

    def _publish_one(self, o: msg.Outgoing) -> None:
        if self._closed:
            return
        try:
            data = msg.encode(o.message)
            with self._lock:
                self._latch(o.topic, o.message)
                self._channels[o.topic].log(data, log_time=o.stamp_ns)
            self.published += 1
        except Exception as err:  # a live view must never end the conversation
            self.failures += 1
            self.last_error = f"{type(err).__name__}: {err}"

    def _latch(self, topic: str, message: dict) -> None:
        if topic in self._entities:
            entities = self._entities[topic]
            for d in message.get("deletions", ()):
                if d.get("type") == 1:  # ALL
                    entities.clear()
                else:
                    entities.pop(d.get("id"), None)
            for e in message.get("entities", ()):
                entities[e["id"]] = e
            self._latched[topic] = fg.scene_update(list(entities.values()))
        elif topic in LATCHED_TOPICS:
            self._latched[topic] = message

    def _resend(self, topic: str) -> None:
        """Send a latched topic's state again (to every subscriber: each is a full state)."""
        with self._lock:
            latched = self._latched.get(topic)
            if latched is None or self._closed:
                return
            try:
                self._channels[topic].log(msg.encode(latched), log_time=self._clock())
            except Exception as err:
                self.failures += 1
                self.last_error = f"{type(err).__name__}: {err}"

    # -- server callbacks (on the server's threads: no publishing from here) ------------

    def on_subscribe(self, client, channel) -> None:
        with self._subs_lock:
            self._subscriptions.setdefault(client.id, set()).add(channel.id)
        topic = self._topic_by_channel.get(channel.id)
        if topic in LATCHED_TOPICS:
            self._player.resend(topic)

    def on_unsubscribe(self, client, channel) -> None:
        with self._subs_lock:
            subs = self._subscriptions.get(client.id)
            if subs is not None:
                subs.discard(channel.id)
                if not subs:
                    del self._subscriptions[client.id]


_NO_JOINTS = {"joint_names": [], "times_s": [], "positions": np.zeros((0, 0))}


def _restamped(o: msg.Outgoing, stamp_ns: int) -> msg.Outgoing:
    """The same message at another time (its Foxglove timestamp too, when it has one)."""
    message = dict(o.message)
    if "timestamp" in message:
        message["timestamp"] = fg.time_from_ns(stamp_ns)
    return msg.Outgoing(o.topic, message, stamp_ns, o.offset_ns)


def start_live_server(
    address: str = DEFAULT_ADDRESS, *, clock: Callable[[], int] = time.time_ns
) -> LiveServer:
    """Start the WebSocket server on `HOST:PORT` and advertise every topic.

    A malformed address, or a port already in use, is a one-line `UserInputError`."""
    host, port = parse_address(address)
    import foxglove

    from extract_chat import __version__

    context = foxglove.Context()
    channels = {}
    schemas: dict[str, Any] = {}
    for spec in sc.CHANNELS:
        if spec.schema_name not in schemas:
            schemas[spec.schema_name] = foxglove.Schema(
                name=spec.schema_name,
                encoding=sc.SCHEMA_ENCODING,
                data=sc.schema_bytes(spec.schema_file),
            )
        channels[spec.topic] = foxglove.Channel(
            spec.topic,
            message_encoding=sc.MESSAGE_ENCODING,
            schema=schemas[spec.schema_name],
            context=context,
        )
    channels[ROBOT_DESCRIPTION_TOPIC] = foxglove.Channel(
        ROBOT_DESCRIPTION_TOPIC,
        message_encoding=sc.MESSAGE_ENCODING,
        schema=foxglove.Schema(
            name=ROBOT_DESCRIPTION_SCHEMA, encoding=sc.SCHEMA_ENCODING, data=_STRING_SCHEMA
        ),
        context=context,
    )
    listener = _Listener()
    try:
        server = foxglove.start_server(
            name=f"extract-chat {__version__}",
            host=host,
            port=port,
            context=context,
            server_listener=listener,
        )
    except RuntimeError as err:
        reason = str(err).removeprefix("FoxgloveError: ").removeprefix("Failed to bind port: ")
        hint = " (is another extract-chat or Foxglove bridge running? pick one with --live-address)"
        if "in use" not in reason:
            hint = ""
        raise UserInputError(f"cannot serve live on {host}:{port}: {reason}{hint}") from None
    live = LiveServer(server, context, channels, host, clock)
    listener.target = live
    return live


class _Listener:
    """Forwards the server's subscription callbacks to the `LiveServer` once it exists."""

    def __init__(self) -> None:
        self.target: LiveServer | None = None

    def on_subscribe(self, client, channel) -> None:
        if self.target is not None:
            self.target.on_subscribe(client, channel)

    def on_unsubscribe(self, client, channel) -> None:
        if self.target is not None:
            self.target.on_unsubscribe(client, channel)


class _MotionPlayer:
    """Publishes timed messages at their offsets from when `play` was called, on one
    daemon thread; `cancel` drops what has not gone out yet. Also sends latched states
    again for new subscribers (`resend`), so the server's callbacks never publish."""

    def __init__(
        self, publish: Callable[[msg.Outgoing], None], resend: Callable[[str], None]
    ) -> None:
        self._publish = publish
        self._resend_topic = resend
        self._cond = threading.Condition()
        self._pending: list[tuple[int, msg.Outgoing]] = []
        self._resends: list[str] = []
        self._busy = False
        self._stopped = False
        self._thread: threading.Thread | None = None

    def add(self, items: Sequence[tuple[int, msg.Outgoing]]) -> None:
        """Schedule (monotonic due time [ns], message) pairs beside what is pending."""
        if not items:
            return
        with self._cond:
            self._pending = sorted([*self._pending, *items], key=lambda item: item[0])
            self._start()
            self._cond.notify()

    def wait_idle(self, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while self._pending or self._resends or self._busy:
                remaining = deadline - time.monotonic()
                if remaining <= 0 or self._stopped:
                    return False
                self._cond.wait(min(remaining, 0.05))
        return True

    def resend(self, topic: str) -> None:
        with self._cond:
            if topic not in self._resends:
                self._resends.append(topic)
            self._start()
            self._cond.notify()

    def _start(self) -> None:
        if self._thread is None and not self._stopped:
            self._thread = threading.Thread(
                target=self._run, name="extract-chat live", daemon=True
            )
            self._thread.start()

    def cancel(self) -> None:
        with self._cond:
            self._pending = []
            self._cond.notify()

    def stop(self) -> None:
        with self._cond:
            self._stopped = True
            self._pending = []
            self._cond.notify()
        if self._thread is not None:
            self._thread.join(timeout=2.0)

    def _run(self) -> None:
        while True:
            with self._cond:
                while not self._stopped and not self._resends:
                    if self._pending:
                        wait_s = (self._pending[0][0] - time.monotonic_ns()) / 1e9
                        if wait_s <= 0:
                            break
                        self._cond.wait(wait_s)
                    else:
                        self._cond.wait()
                if self._stopped:
                    return
                if self._resends:
                    topic, item = self._resends.pop(0), None
                else:
                    topic, (_, item) = None, self._pending.pop(0)
                self._busy = True
            try:
                if topic is not None:
                    self._resend_topic(topic)
                else:
                    self._publish(item)
            finally:
                with self._cond:
                    self._busy = False
                    self._cond.notify_all()


class ReplayPublisher:
    """Shows a recorded session live as the replay viewer steps through it.

    At position -1 the recorded context (scene, initial path, robot description); at
    turn k, that turn's messages from the same builder, with the path before it as the
    "previous" line. No motion: the turn records hold the Cartesian path, and the
    recorded joint samples stay in the file (open it in Foxglove to play them).
    """

    def __init__(self, live: LiveServer, scene: Scene, turns: Sequence[Mapping[str, Any]],
                 robot_urdf: str | None) -> None:
        self.live = live
        self.scene = scene
        self.turns = list(turns)
        self.robot_urdf = robot_urdf

    def _trajectory(self, position: int) -> Trajectory:
        if position < 0:
            return self.scene.trajectory
        return sc.trajectory_from_dict(self.turns[position]["trajectory"])

    def show(self, position: int) -> None:
        self.live.record_context(scene=self.scene, robot_urdf=self.robot_urdf)
        if position < 0:
            return
        self.live.record_turn(
            self.turns[position],
            before=self._trajectory(position - 1),
            after=self._trajectory(position),
        )
