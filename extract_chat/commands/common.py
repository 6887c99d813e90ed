"""Arguments and wiring shared by the subcommands."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ENCODER_BACKENDS = ("onnx", "torch")
"""`--encoder` choices (the same as `language.encoder.BACKENDS`, which is not imported at
parse time; a test keeps the two equal)."""


def _threshold(text: str) -> float:
    """--threshold: a confidence in [0, 1] (argparse turns the error into one usage line)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number between 0 and 1, got {text!r}") from None
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be between 0 and 1, got {value:g}")
    return value


def add_language_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--task", metavar="NAME", help="task pack in the templates folder (default: the scene's task, else manipulation)")
    p.add_argument("--templates", metavar="DIR", type=Path, help="folder of task packs (default: the shipped templates/)")
    p.add_argument("--threshold", type=_threshold, default=0.6, metavar="X",
                   help="ask instead of acting at confidence <= X (default 0.6, the paper's)")
    p.add_argument("--encoder", choices=ENCODER_BACKENDS, default=ENCODER_BACKENDS[0],
                   help="how to run the language model: onnx (default; starts in about a second) "
                        "or torch (sentence-transformers; seconds of imports)")


def add_robot_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", metavar="NAME|PATH|none",
                   help="robot for the feasibility stage (default: the scene's robot; xarm6 for native scenes; none for LaTTe files)")


def add_live_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--live", action="store_true",
                   help="serve the session live to the Foxglove app (WebSocket, foxglove.sdk.v1)")
    p.add_argument("--live-address", metavar="HOST:PORT", default=None,
                   help="where to serve --live (default 127.0.0.1:8765; port 0 picks a free one)")


def start_live(args: argparse.Namespace):
    """The live server when `--live` was given (None otherwise); a bad address or a port
    in use is a one-line error before any screen opens."""
    from extract_chat.errors import UserInputError

    if not getattr(args, "live", False):
        if getattr(args, "live_address", None) is not None:
            raise UserInputError("--live-address needs --live")
        return None
    from extract_chat.recording.live import DEFAULT_ADDRESS, start_live_server

    return start_live_server(args.live_address or DEFAULT_ADDRESS)


def task_for(args: argparse.Namespace, scene=None) -> str:
    if getattr(args, "task", None):
        return args.task
    if scene is not None and scene.task:
        return scene.task
    return "manipulation"


def build_matcher(args: argparse.Namespace, task: str, *, encoder=None, use_words: bool = True,
                  second_reader: bool = True):
    """The task pack (validated) and the real model behind the caches (or `encoder`)."""
    from extract_chat.features.templates import load_pack
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    pack = load_pack(task, args.templates)
    return Matcher(encoder or default_encoder(encoder_backend(args)), pack, threshold=args.threshold, use_words=use_words,
                   second_reader=second_reader)


def encoder_backend(args: argparse.Namespace) -> str:
    """The `--encoder` chosen (commands without the option get the default)."""
    return getattr(args, "encoder", None) or ENCODER_BACKENDS[0]


def robot_spec_for(args: argparse.Namespace, scene) -> str | None:
    """The robot to use, or None for the pure Cartesian pipeline."""
    from extract_chat.resources import robot_spec_for as default_spec

    return default_spec(scene, getattr(args, "robot", None))


def tolerant_stdin(stream=None):
    """stdin that yields undecodable bytes as surrogate escapes instead of raising.

    Under a strict UTF-8 locale (en_US.UTF-8) one stray byte in piped input raised
    UnicodeDecodeError out of the read: a traceback, and the headless chat ended. With
    the escapes the line arrives and is refused on its own (`not_utf8`)."""
    stream = sys.stdin if stream is None else stream
    reconfigure = getattr(stream, "reconfigure", None)
    if reconfigure is not None:
        try:
            reconfigure(errors="surrogateescape")
        except (ValueError, OSError):  # a closed or unusual stream: read it as it is
            pass
    return stream


def not_utf8(line: str) -> bool:
    """Does this line hold bytes that were not UTF-8 (surrogate escapes)?"""
    return any("\udc80" <= ch <= "\udcff" for ch in line)


def read_utterances_stdin() -> list[str]:
    """One utterance per non-blank stdin line; a line that is not UTF-8 is a user error
    naming the line (it used to reach the matcher as an empty correction, or raise)."""
    from extract_chat.errors import UserInputError

    out = []
    for number, line in enumerate(tolerant_stdin(), 1):
        if not_utf8(line):
            raise UserInputError(f"stdin line {number} is not UTF-8 text; give the utterances as UTF-8")
        if line.strip():
            out.append(line.rstrip("\n"))
    return out


def utterances_or_stdin(utterances: list[str]) -> list[str]:
    """The utterances as given, or, for a lone `-`, one per stdin line (`match`, `correct`)."""
    from extract_chat.errors import UserInputError

    if utterances == ["-"]:
        utterances = read_utterances_stdin()
        if not utterances:
            raise UserInputError("no utterances on stdin (one per line)")
    elif "-" in utterances:
        raise UserInputError("'-' (read stdin) cannot be mixed with utterances")
    return list(utterances)


def check_output_file(flag: str, path: Path | None, *, force: bool | None = None) -> None:
    """An output named on the command line is checked before any work is done (a model
    load, a plan, a run): a file name in a folder that exists, not a folder itself.

    `force`: False refuses a file that exists (someone's earlier result is never replaced
    unless they say `--force`); None (callers that make their own rule) does not check."""
    from extract_chat.errors import UserInputError

    if path is not None and (path.is_dir() or not path.parent.exists()):
        raise UserInputError(f"{flag} {path}: give a file name in an existing folder")
    if force is False and path is not None and path.exists():
        raise UserInputError(f"{flag} {path} already exists; add --force to replace it, or give a new file name")


def add_force_arg(p) -> None:
    """`--force`: replace output files that exist (shared by the commands that write them)."""
    p.add_argument("--force", action="store_true", help="replace output files that already exist")


def check_new_recording(flag: str, path: Path | None) -> None:
    """A recording named on the command line (`chat --session`, `run --record`) is a new
    file: an existing one is someone's earlier session, so it is refused, never replaced."""
    from extract_chat.errors import UserInputError

    check_output_file(flag, path)
    if path is not None and path.exists():
        raise UserInputError(f"{flag} {path} already exists; give a new file name (a recording is never overwritten)")
