"""The status line: robot, scene, templates, session file, live address and clients,
executable and duration.

A pure `status_text(session, session_path, live)` builds the words so the CLI-free tests and
the widget agree; the widget only displays it.
"""

from __future__ import annotations

from pathlib import Path

from textual.widgets import Static


def short_path(path) -> str:
    """A path as the person would type it: relative to the working folder when inside it."""
    p = Path(path)
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(p)


def status_text(session, session_path=None, live=None) -> str:
    robot = session.robot.name if session.robot is not None else "none"
    pack = session.matcher.pack
    snap = session.current
    if session.robot is None:
        run = "Cartesian only (no robot)"
    elif snap.plan is not None:
        run = f"executable, {snap.plan.duration_s:.1f} s"
    else:
        run = "NOT executable" + (f": {snap.problem}" if snap.problem else "")
    record = short_path(session_path) if session_path else "not recorded"
    name = session.scene.name or "scene"
    return (
        f"robot {robot} | scene {name!r} | templates {pack.name} ({short_path(pack.path)}) | "
        f"session {record} | {'' if live is None else live.status_text() + ' | '}change {session.cursor}/{len(session.history) - 1} | {run}"
    )


class StatusLine(Static):
    DEFAULT_CSS = """
    StatusLine { height: auto; }
    """

    def __init__(self, **kwargs) -> None:
        super().__init__("Loading the language model...", markup=False, **kwargs)
        self.text = ""

    def show(self, session, session_path=None, live=None) -> None:
        text = status_text(session, session_path, live)
        if text != self.text:
            self.text = text
            self.update(text)
