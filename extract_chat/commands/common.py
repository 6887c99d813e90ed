"""Arguments and wiring shared by the subcommands."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from extract_chat.errors import UserInputError


def add_language_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--task", metavar="NAME", help="task pack in the templates folder (default: the scene's task, else manipulation)")
    p.add_argument("--templates", metavar="DIR", type=Path, help="folder of task packs (default: the shipped templates/)")
    p.add_argument("--threshold", type=float, default=0.6, metavar="X",
                   help="ask instead of acting at confidence <= X (default 0.6, the paper's)")


def add_robot_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", metavar="NAME|PATH|none",
                   help="robot for the feasibility stage (default: the scene's robot; xarm6 for native scenes; none for LaTTe files)")


def task_for(args: argparse.Namespace, scene=None) -> str:
    if getattr(args, "task", None):
        return args.task
    if scene is not None and scene.task:
        return scene.task
    return "manipulation"


def build_matcher(args: argparse.Namespace, task: str):
    """The real model behind the caches, and the task pack (validated)."""
    from extract_chat.features.templates import load_pack
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    if not 0.0 <= args.threshold <= 1.0:
        raise UserInputError(f"--threshold must be between 0 and 1, got {args.threshold}")
    pack = load_pack(task, args.templates)
    return Matcher(default_encoder(), pack, threshold=args.threshold)


def robot_spec_for(args: argparse.Namespace, scene) -> str | None:
    """The robot to use, or None for the pure Cartesian pipeline."""
    from extract_chat.resources import robot_spec_for as default_spec

    return default_spec(scene, getattr(args, "robot", None))


def read_utterances_stdin() -> list[str]:
    return [line.rstrip("\n") for line in sys.stdin if line.strip()]
