"""`extract-chat chat` (also plain `extract-chat`): the conversation.

The Textual app by default; `--headless` runs the same engine over stdin/stdout, one
line in, one reply out (for scripts, tests and screen readers), `--json` one JSON
object per reply. Every session is recorded to <start time>.mcap in the sessions folder
(`resources.sessions_dir`: ./sessions/ when the current folder has one, as the checkout
does, else $XDG_DATA_HOME/extract-chat/sessions/) unless `--no-record` (or to
`--session FILE`); a new name never replaces a file that is there.
"""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import contextmanager, nullcontext
from pathlib import Path

from extract_chat.commands.common import (
    add_language_args,
    add_live_args,
    add_robot_arg,
    check_new_recording,
    robot_spec_for,
    start_live,
)


def register(subparsers) -> None:
    p = subparsers.add_parser("chat", help="talk to the robot about its motion (the default command)",
                              description="Open the assistant on a scene (default: the bundled demo scene).")
    p.add_argument("scene_file", nargs="?", metavar="SCENE_FILE",
                   help="scene file (native or LaTTe), the same as --scene; default: the bundled demo")
    p.add_argument("--scene", metavar="FILE", help="scene file (native or LaTTe); default: the bundled demo")
    p.add_argument("--headless", action="store_true", help="no UI: read lines on stdin, print replies")
    p.add_argument("--json", action="store_true", help="with --headless: one JSON object per reply")
    p.add_argument("--session", metavar="FILE", type=Path,
                   help="record to this new MCAP file (default: a new file named by the start time in ./sessions/ "
                        "when the current folder has one, else in $XDG_DATA_HOME/extract-chat/sessions/, "
                        "default ~/.local/share; $EXTRACT_CHAT_SESSIONS overrides both)")
    p.add_argument("--no-record", action="store_true", help="do not record the session")
    p.add_argument("--exit-after", choices=("first-frame", "ready"), help=argparse.SUPPRESS)
    # ^ for `extract-chat bench`: quit once the first frame is painted, or once the first
    #   correction is applied (exit 1 if it is not), to time the TUI's start from outside
    p.add_argument("--robot-ip", metavar="ADDRESS",
                   help="a real xArm's address, for /run xarm (asks before it moves: a dialog, or a typed yes)")
    add_language_args(p)
    add_robot_arg(p)
    add_live_args(p)
    p.set_defaults(func=run)


def _scene_argument(args) -> None:
    """`chat SCENE_FILE` and `chat --scene FILE` are the same; both at once is a mistake."""
    from extract_chat.errors import UserInputError

    if args.scene_file is not None:
        if args.scene is not None and args.scene != args.scene_file:
            raise UserInputError(f"two scenes given ({args.scene_file} and --scene {args.scene}); give one")
        args.scene = args.scene_file


def _session_path(args) -> Path | None:
    from extract_chat.errors import UserInputError
    from extract_chat.resources import default_session_path

    if args.no_record:
        return None
    if args.session is not None:
        if args.session.is_dir():
            raise UserInputError(f"--session {args.session} is a folder; give a file name")
        if not args.session.parent.exists():
            raise UserInputError(f"--session: folder {args.session.parent} does not exist")
        check_new_recording("--session", args.session)
        return args.session
    from extract_chat.resources import sessions_dir

    folder = sessions_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise UserInputError(f"cannot create the sessions folder {folder} ({err.strerror}); use --session FILE or --no-record") from None
    return default_session_path(folder)


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError

    _scene_argument(args)
    if args.json and not args.headless:
        raise UserInputError("--json needs --headless")
    if args.headless:
        _check_robot_ip(args)
        from extract_chat.commands.common import tolerant_stdin

        return run_headless(args, tolerant_stdin(sys.stdin), sys.stdout)
    _check_inputs(args)
    session_path = _session_path(args)
    live = start_live(args)  # a bad address or a busy port: one line, before the screen
    try:
        from extract_chat.tui.app import make_app

        app = make_app(scene=args.scene, task=args.task, templates_dir=args.templates, robot=args.robot,
                       threshold=args.threshold, session_path=session_path, encoder_backend=args.encoder,
                       exit_after=args.exit_after, robot_ip=args.robot_ip, live=live)
        app.run()
    finally:
        if live is not None:
            live.close()
    return app.return_code or 0


def _check_inputs(args) -> None:
    """Fail fast, before the screen switches, on a bad scene, task, templates or robot
    name: a one-line error and exit 2 rather than an app that cannot start. All cheap:
    the model and the robot (Pinocchio) load in the app's worker once the first frame
    is on the screen; a robot file that names a robot but does not load is shown there."""
    from extract_chat.features.templates import load_pack
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.resources import check_robot_spec, default_scene_for

    scene = load_scene(args.scene or default_scene_for(args.task))
    load_pack(args.task or scene.task or "manipulation", args.templates)
    spec = robot_spec_for(args, scene)
    if spec is not None:
        check_robot_spec(spec)
    _check_robot_ip(args, scene)


def _check_robot_ip(args, scene=None) -> None:
    """--robot-ip only serves `/run xarm`, which needs a robot: with none (--robot none,
    or a LaTTe file) it is a one-line error rather than a /run that refuses later."""
    from extract_chat.errors import UserInputError

    if args.robot_ip is None:
        return
    if scene is None:
        from extract_chat.formats.scene_files import load_scene
        from extract_chat.resources import default_scene_for

        scene = load_scene(args.scene or default_scene_for(args.task))
    if robot_spec_for(args, scene) is None:
        raise UserInputError("--robot-ip is for /run xarm, which needs a robot: drop --robot none "
                             "or give --robot NAME")


def run_headless(args, stdin, stdout) -> int:
    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_sinks, open_recorder

    path = _session_path(args)
    live = start_live(args)
    session = recorder = None
    try:
        session = build_session(args.scene, task=args.task, templates_dir=args.templates, robot=args.robot,
                                threshold=args.threshold, encoder_backend=args.encoder)
        recorder = open_recorder(session, path) if path is not None else None
        attach_sinks(session, [s for s in (live, recorder) if s is not None])
        lines = TypedLines(stdin, session.execution)
        session.execution.robot_ip = args.robot_ip
        session.execution.confirm = typed_yes(lines, stdout, as_json=args.json)
        intro = f"Ready: {session.scene_text()} Type /help for commands."
        if session.initial.problem:
            intro += f" Warning: the initial trajectory is not executable: {session.initial.problem}"
        if path is not None:
            intro += f" Recording to {path}."
        if live is not None:
            intro += f" Live for Foxglove on ws://{live.address}."
        _emit(stdout, args.json, {"kind": "info", "text": intro, "session": None if path is None else str(path),
                                  "live": None if live is None else live.address})
        converse(session, lines, stdout, as_json=args.json)
    finally:
        if session is not None:
            session.matcher.encoder.save()
        if recorder is not None:
            recorder.close()
        if live is not None:
            live.close()
    return 0


def converse(session, lines, stdout, *, as_json: bool) -> None:
    """One reply per line until the end of input or /quit (`lines`: a `TypedLines`)."""
    while True:
        line = lines.readline()
        if not line:
            break
        reply = session.handle(line.rstrip("\n"))
        _emit(stdout, as_json, reply.to_json() if as_json else {"text": reply.text, "kind": reply.kind})
        if reply.quit:
            break


TYPED_STOP = "a typed stop"
"""The stop reason a run's report gives for "stop" typed in the headless chat."""


class TypedLines:
    """The headless chat's input, read on a thread of its own.

    Why: a `/run` blocks `Session.handle`, and the loop read the next line only after it,
    so "stop" typed while the arm moved waited until the motion was over (Ctrl+C, a
    signal, did stop it). Here every line is read as it arrives: one that means stop
    (`means_stop`), while a motion runs, stops it at once, as the app's prompt does; every
    other line waits for its turn, in order (nothing typed is lost). The confirmation
    before a real arm moves takes the next line from here (`asking`): a "stop" typed
    then is its answer, a no."""

    def __init__(self, stream, execution) -> None:
        import queue
        import threading

        self._lines: queue.Queue[str] = queue.Queue()
        self._execution = execution
        self._answering = threading.Event()
        self._ended = False
        threading.Thread(target=self._read, args=(stream,), name="headless-input", daemon=True).start()

    def _read(self, stream) -> None:
        from extract_chat.dialogue.stop_words import means_stop

        try:
            while True:
                line = stream.readline()
                if not line:
                    break
                if (self._execution.running and not self._answering.is_set() and means_stop(line)
                        and self._execution.stop(TYPED_STOP)):
                    continue  # done: the run's reply says it stopped, and why
                self._lines.put(line)
        finally:
            self._lines.put("")  # the end of input (also when reading failed)

    def readline(self) -> str:
        """The next line typed, "" at the end of input (then always "")."""
        if self._ended:
            return ""
        line = self._lines.get()
        self._ended = not line
        return line

    @contextmanager
    def asking(self):
        """While a question is open (from before it is shown), lines are its answers, not stops."""
        self._answering.set()
        try:
            yield
        finally:
            self._answering.clear()


def typed_yes(stdin, stdout, *, as_json: bool):
    """Headless confirmation before a real arm moves: the question, then the next input
    line must be exactly "yes" (anything else, or the end of input, declines)."""
    asking = getattr(stdin, "asking", nullcontext)

    def confirm(request) -> bool:
        with asking():
            _emit(stdout, as_json, {"kind": "question", "text": request.text()})
            answer = stdin.readline()
        return answer.strip().lower() == "yes"

    return confirm


def _emit(stdout, as_json: bool, obj: dict) -> None:
    if as_json:
        stdout.write(json.dumps(obj) + "\n")
    else:
        prefix = {"question": "? ", "error": "! ", "refused": "x "}.get(obj.get("kind", ""), "")
        stdout.write(prefix + obj["text"] + "\n")
    stdout.flush()
