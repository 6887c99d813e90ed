"""Build a `Session` from plain arguments: one factory for the CLI, the TUI and tests."""

from __future__ import annotations

from pathlib import Path

from extract_chat.dialogue.engine import Session
from extract_chat.features.templates import load_pack
from extract_chat.formats.scene_files import load_scene
from extract_chat.language.encoder import CachedEncoder, default_encoder
from extract_chat.language.matcher import DEFAULT_THRESHOLD, Matcher
from extract_chat.resources import default_scene_for, robot_spec_for


def build_session(
    scene_path: str | Path | None = None,
    *,
    task: str | None = None,
    templates_dir: Path | None = None,
    robot: str | None = None,
    threshold: float = DEFAULT_THRESHOLD,
    encoder: CachedEncoder | None = None,
    encoder_backend: str | None = None,
    rate_hz: float = 100.0,
) -> Session:
    """`robot`: a name/path, "none", or None for the scene's default (native: its robot or
    the xArm6; LaTTe files: none). `encoder` replaces the real model (tests); otherwise
    `encoder_backend` picks how it runs ("onnx", the default, or "torch")."""
    scene = load_scene(scene_path or default_scene_for(task))
    task = task or scene.task or "manipulation"
    pack = load_pack(task, templates_dir)
    # the robot stage first: when the TUI loads the model in a second thread, importing
    # SciPy and Pinocchio here overlaps with it instead of waiting for it
    spec = robot_spec_for(scene, robot)
    robot_obj = None
    if spec is not None:
        from extract_chat.kinematics import timing  # noqa: F401  (SciPy: the Session times the path)
        from extract_chat.kinematics.robot import load_robot

        robot_obj = load_robot(spec)
    matcher = Matcher(encoder or default_encoder(encoder_backend), pack, threshold=threshold)
    return Session(scene, matcher, robot=robot_obj, task=task, templates_dir=templates_dir, rate_hz=rate_hz)
