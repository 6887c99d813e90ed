"""The plain arguments the app is built from (the same ones `chat` parses)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class AppConfig:
    scene: str | Path | None = None
    task: str | None = None
    templates_dir: Path | None = None
    robot: str | None = None
    threshold: float = 0.6
    session_path: Path | None = None
    """Where to record the session (MCAP); None: not recorded."""
    encoder: object | None = None
    """A `CachedEncoder` to use instead of the real model (tests)."""
    cursor_blink: bool = True
    """False for screenshots (snapshot tests): a blinking cursor makes the screen depend on
    when it is taken, and on a busy machine that differs from run to run."""
    robot_ip: str | None = None
    """The real xArm's address for `/run xarm` (`--robot-ip`); None: only the simulator."""
    encoder_backend: str | None = None
    """How the real model runs ("onnx", the default, or "torch"; `--encoder`)."""
    exit_after: str | None = None
    """For `bench` only: "first-frame" quits once the first frame is painted, "ready"
    once the first correction (`EXIT_AFTER_CORRECTION`) is applied (exit 1 if it is not)."""
    live: object | None = None
    """A running `recording.live.LiveServer` to publish the session to (`--live`)."""


EXIT_AFTER_CORRECTION = "go up"
"""The correction `exit_after="ready"` sends as soon as the prompt accepts input."""
