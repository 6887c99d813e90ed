"""Where the shipped data lives: templates/, robots/, scenes/ and the sessions folder.

In a checkout (and an editable install) they are the repository's top-level folders,
which people edit by hand. A regular install copies them to
`<prefix>/share/extract-chat/` (pyproject `data-files`), where they are read-only, so
learned phrases go to the user's templates layer. Sessions are recorded relative to where
the command runs (`sessions_dir`), never into the installed or checked-out tree from elsewhere.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARE = Path(sys.prefix) / "share" / "extract-chat"
SCENE_FOR_TASK = {"manipulation": "demo.json", "feeding": "feeding.json"}


def data_dir(name: str) -> Path:
    """The folder `name` (templates, robots, scenes): the checkout's, else the installed copy."""
    for candidate in (REPO_ROOT / name, SHARE / name):
        if candidate.is_dir():
            return candidate
    return REPO_ROOT / name  # not found: callers report the path they looked at


def default_scene_for(task: str | None) -> Path:
    """The bundled scene a task opens with (the demo table for manipulation)."""
    return data_dir("scenes") / SCENE_FOR_TASK.get(task or "manipulation", "demo.json")


def sessions_dir() -> Path:
    """Where recordings go: `$EXTRACT_CHAT_SESSIONS`; else a writable `sessions/` folder in
    the current folder (the checkout's, when run from it as `make chat` does, or one the
    user keeps); else `$XDG_DATA_HOME/extract-chat/sessions` (default ~/.local/share).

    Never the checkout's sessions/ when run from elsewhere: a recording belongs near where
    the person is working (or in their data folder), not in a source tree they may not
    know about; and a plain folder never gets a `sessions/` created in it."""
    env = os.environ.get("EXTRACT_CHAT_SESSIONS")
    if env:
        return Path(env)
    here = Path("sessions")
    if here.is_dir() and os.access(here, os.W_OK):
        return here.resolve()
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "extract-chat" / "sessions"


def default_session_path(sessions_dir: Path) -> Path:
    """A new recording's name in `sessions_dir`: its start time (here, not in `recording`,
    so the chat can name it before its first frame without importing MCAP)."""
    import time

    stamp = time.strftime("%Y-%m-%dT%H-%M-%S")
    path = sessions_dir / f"{stamp}.mcap"
    n = 1
    while path.exists():
        n += 1
        path = sessions_dir / f"{stamp}-{n}.mcap"
    return path


def robot_spec_for(scene, requested: str | None) -> str | None:
    """The robot to plan with, or None for the pure Cartesian pipeline.

    `requested` (from --robot) wins; otherwise the robot the scene declares, the xArm6
    for native scenes that declare none, and none for LaTTe files (normalised units)."""
    spec = requested
    if spec is None:
        if scene.source_format != "native":
            return None
        spec = scene.robot or "xarm6"
    return None if spec.lower() == "none" else spec


def check_robot_spec(spec: str) -> None:
    """Fail with the words `load_robot` uses when `spec` names no robot config or file:
    a cheap check (no Pinocchio) for the chat to run before its screen opens; loading
    the robot, which validates the URDF and limits, happens in the app's worker."""
    from extract_chat.errors import RobotError

    path = Path(spec).expanduser()
    suffix = path.suffix.lower()
    if suffix == ".toml" and not path.is_file():
        raise RobotError(f"robot config {spec!r} does not exist")
    if suffix == ".urdf" and not path.is_file():
        raise RobotError(f"robot description {spec!r} does not exist")
    robots = data_dir("robots")
    if suffix not in (".toml", ".urdf") and not (robots / f"{spec}.toml").is_file():
        names = sorted(p.stem for p in robots.glob("*.toml"))
        raise RobotError(
            f"unknown robot {spec!r}; valid robots: {', '.join(names)} "
            "(or a path to a .urdf or .toml file)"
        )
