"""`/run [sim|xarm]`: run the current executable trajectory on a backend, reply with the report.

Why it is built this way: the dialogue stays headless and synchronous. Whoever drives the
session sets `session.execution` (`RunSettings`): the confirmation callable (a TUI dialog,
a typed "yes", `--yes`, or the default that refuses), a progress callback (the TUI's
progress bar) and the xArm's address. A run blocks `Session.handle` like any slow turn
(the TUI calls it in a worker); `RunSettings.stop()` (the Stop key, Escape) asks the
running backend to stop from another thread. The reply is one or two lines; the full
report rides on `Reply.run` for the explanation panel and the recorder. Simulators are
built once per robot and scene (building one takes a few hundred milliseconds).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from extract_chat.execution.backend import (
    REFUSED,
    Confirm,
    Progress,
    StopSignal,
    never_confirm,
    open_backend,
    run_to_report,
)

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session
    from extract_chat.dialogue.turns import Reply


@dataclass
class RunSettings:
    """How this session runs motions; set by the CLI or the TUI that drives it."""

    confirm: Confirm = never_confirm
    on_progress: Callable[[Progress], None] | None = None
    robot_ip: str | None = None
    progress_observers: list[Callable[[Progress], None]] = field(default_factory=list)
    """Also told about every progress sample (the live Foxglove view, `recording.bridge`)."""
    _backends: dict = field(default_factory=dict, repr=False)
    _active: StopSignal | None = field(default=None, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    @property
    def running(self) -> bool:
        return self._active is not None

    def stop(self, reason: str = "the Stop key") -> bool:
        """Ask the running motion to stop (any thread); False when nothing runs."""
        with self._lock:
            active = self._active
        if active is None:
            return False
        active.request(reason)
        return True

    def backend(self, name: str, robot, scene):
        """The backend for this robot and scene; the last simulator is kept for the next run."""
        cached = self._backends.get(name)
        if cached is not None and cached[0] is robot and cached[1] is scene:
            return cached[2]
        backend = open_backend(name, robot, scene, robot_ip=self.robot_ip)
        if name == "sim":
            self._backends[name] = (robot, scene, backend)
        return backend

    def progress_callback(self) -> Callable[[Progress], None] | None:
        """`on_progress` and every progress observer, as one callback (None if none)."""
        callbacks = [c for c in (self.on_progress, *self.progress_observers) if c is not None]
        if not callbacks:
            return None

        def tell_all(progress: Progress) -> None:
            for callback in callbacks:
                callback(progress)

        return tell_all

    def start(self) -> StopSignal:
        with self._lock:
            self._active = StopSignal()
            return self._active

    def finish(self) -> None:
        with self._lock:
            self._active = None


def run_current(session: Session, backend_name: str, info: dict) -> Reply:
    """Run the current trajectory's plan; the reply is the report's summary."""
    snap = session.current
    if session.robot is None:
        return session.reply("refused", "Nothing to run: there is no robot (use /robot xarm6).",
                             decision="refused", reason="no robot", **info)
    if snap.plan is None:
        why = snap.problem or "it has no joint plan"
        return session.reply("refused", f"Not running: the current trajectory is not executable ({why}).",
                             decision="refused", reason="not executable", **info)
    settings: RunSettings = session.execution
    backend = settings.backend(backend_name, session.robot, session.scene)
    stop = settings.start()
    try:
        report = run_to_report(backend.execute(snap.plan, stop=stop, confirm=settings.confirm),
                               settings.progress_callback())
    finally:
        settings.finish()
    session.runs.append(report)
    if report.outcome == REFUSED:
        kind, decision = "refused", "refused"
    elif report.exit_code == 0:
        kind, decision = "info", "info"
    else:
        kind, decision = "error", "error"
    reply = session.reply(kind, report.summary(), decision=decision, reason=f"run {report.outcome}", **info)
    return replace(reply, run=report)
