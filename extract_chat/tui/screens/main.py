"""The main screen: conversation and prompt on the left, plots and explanation on the
right, status line and footer below.

This screen is the controller: widgets post intent (`Input.Submitted`, a binding, a
palette pick), the screen decides. Everything slow runs in thread workers that post a
typed message back: building the session (importing torch and loading the model take
seconds), and every turn (`Session.handle` encodes, and with a robot runs IK and
timing). While a turn runs the screen carries the `busy` class, which shows the
indicator; no engine call ever runs on the UI thread. The prompt stays open (it is
disabled only until the session is ready): keys typed meanwhile were dropped by a disabled
prompt, and a line entered then (type-ahead, a paste of several lines) waits in
`typed_ahead` and runs when its turn comes, in order, as `chat --headless` reads them;
lines typed while the arm moves do not (they wait in the prompt: the person decides once
the run is over).
A `/run` is such a turn: its worker blocks in the backend while the session's
`execution.on_progress` posts `RunProgress` to the progress bar, and the Stop key
(Escape) asks the session to stop the motion from the UI thread.
"""

from __future__ import annotations

import shlex
import time
from pathlib import Path

from textual import on, work
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.screen import Screen
from textual.widgets import Footer, Input, LoadingIndicator, ProgressBar, Static

from extract_chat.dialogue.stop_words import means_stop
from extract_chat.tui.config import EXIT_AFTER_CORRECTION, AppConfig
from extract_chat.tui.messages import (
    RunProgress,
    RunStopRequested,
    SessionFailed,
    SessionReady,
    TranscriptSaved,
    TurnCompleted,
    TurnStarted,
)
from extract_chat.tui.widgets.conversation import Conversation
from extract_chat.tui.widgets.explanation import ExplanationPanel
from extract_chat.tui.widgets.prompt import HistoryInput
from extract_chat.tui.widgets.status import StatusLine
from extract_chat.tui.widgets.trajectory import TrajectoryView

RUNNING_PROMPT = "The arm is moving: type stop, or press Escape, to stop it"
READY_PROMPT = "Type a correction or /help (e.g. '{example}'; F1: help, ctrl+p: commands)"
"""`{example}`: a line this session's task and scene take (`Session.examples`)."""


class MainScreen(Screen):
    AUTO_FOCUS = "#prompt"
    BINDINGS = [
        Binding("ctrl+z", "dialogue('/undo')", "Undo", id="chat.undo"),
        Binding("ctrl+y", "dialogue('/redo')", "Redo", id="chat.redo"),
        Binding("ctrl+r", "dialogue('/reset')", "Reset", id="chat.reset"),
        Binding("ctrl+s", "save_transcript", "Save transcript", id="chat.transcript"),
        Binding("escape", "stop_run", "Stop the run", id="chat.stop"),
        # while the arm moves, Ctrl+C (what a person presses to stop anything in a terminal)
        # stops it too: it showed "Do you want to quit? Press ctrl+q" and the arm went on
        Binding("ctrl+c", "stop_run", "Stop the run", show=False, priority=True, id="chat.stop_ctrl_c"),
    ]
    PROGRESS_STEPS = 50
    """The progress bar moves in this many steps (fewer messages from the worker)."""

    def __init__(self, config: AppConfig) -> None:
        super().__init__()
        self.config = config
        self.session = None
        self.recorder = None
        self.busy = False
        self.typed_ahead: list[str] = []
        """Lines submitted while a turn (not a run) was busy: the next turns, in order."""

    def compose(self):
        with Horizontal(id="body"):
            with Vertical(id="chat"):
                yield Conversation(id="conversation")
                with Horizontal(id="busy-row"):
                    yield LoadingIndicator(id="busy-indicator")
                    yield ProgressBar(total=self.PROGRESS_STEPS, show_eta=False, id="run-progress")
                    yield Static("", id="busy-label")
                prompt = HistoryInput(
                    placeholder="Loading the language model...", id="prompt", disabled=True
                )
                prompt.cursor_blink = self.config.cursor_blink
                yield prompt
            with Vertical(id="side"):
                yield TrajectoryView(id="trajectory")
                yield ExplanationPanel(id="explanation")
        yield StatusLine(id="status")
        yield Footer()

    # --- start-up ----------------------------------------------------------------------

    def on_mount(self) -> None:
        self._set_busy(True, "loading the language model and the scene...")
        # the worker's imports (ONNX Runtime, Pinocchio) start only once the first frame,
        # with its loading state, is on the screen
        self.call_after_refresh(self._after_first_frame)

    def _after_first_frame(self) -> None:
        if self.config.exit_after == "first-frame":
            self.app.exit()
            return
        self.load_session()
        if self.config.live is not None:  # the client count changes without a turn
            self.set_interval(1.0, self._refresh_status)

    @work(thread=True, exclusive=True, group="session")
    def load_session(self) -> None:
        c = self.config
        if c.encoder is None:
            self._load_model_beside()
        from extract_chat.dialogue.factory import build_session

        try:
            session = build_session(
                c.scene,
                task=c.task,
                templates_dir=c.templates_dir,
                robot=c.robot,
                threshold=c.threshold,
                encoder=c.encoder,
                encoder_backend=c.encoder_backend,
            )
            recorder = None
            if c.session_path is not None or c.live is not None:
                from extract_chat.recording.bridge import attach_sinks, open_recorder

                if c.session_path is not None:
                    recorder = open_recorder(session, c.session_path)
                attach_sinks(session, [s for s in (c.live, recorder) if s is not None])
        except Exception as err:  # a missing model or a bad scene is shown, not a crash
            self.post_message(SessionFailed(f"{type(err).__name__}: {err}"))
            return
        from extract_chat.tui.widgets import trajectory_plot  # noqa: F401  (here, not on the UI thread)

        self.post_message(SessionReady(session, recorder))

    def _load_model_beside(self) -> None:
        """Start loading the model (ONNX Runtime, the tokenizer) in a second thread while
        this worker imports the dialogue and the robot stage (SciPy, Pinocchio) and loads
        the robot: on two cores the two overlap. `default_encoder` is process-wide and
        locked, so `build_session` below takes the same encoder or waits for it. A failure
        here is ignored: `build_session` loads again and reports it.
        Our own modules are imported first, in this thread, so the second thread imports
        only third-party packages (no import-lock cycle between the two)."""
        import threading

        from extract_chat.language import onnx_encoder  # noqa: F401  (see above)
        from extract_chat.language.encoder import default_encoder

        def load() -> None:
            try:
                default_encoder(self.config.encoder_backend)
            except Exception:  # reported by build_session
                pass

        threading.Thread(target=load, name="load-model", daemon=True).start()

    @on(SessionReady)
    def _ready(self, message: SessionReady) -> None:
        self.session, self.recorder = message.session, message.recorder
        self.session.execution.robot_ip = self.config.robot_ip
        self.session.execution.confirm = self.confirm_run
        intro = f"Ready: {self.session.scene_text()} Type /help for commands."
        if self.session.initial.problem:
            intro += f" Warning: the initial trajectory is not executable: {self.session.initial.problem}"
        self.query_one(Conversation).add("assistant", intro, "info")
        self._refresh_views()
        self._set_busy(False)
        if self.config.exit_after == "ready":
            self.submit_line(EXIT_AFTER_CORRECTION)

    @on(SessionFailed)
    def _failed(self, message: SessionFailed) -> None:
        self.query_one(Conversation).add("system", f"Could not start: {message.error}", "error")
        self.notify(message.error, title="Could not start", severity="error", timeout=30)
        self._set_busy(False, locked=True)
        self.query_one(HistoryInput).placeholder = "Not ready (see above); ctrl+q quits"
        if self.config.exit_after is not None:
            self.app.exit(return_code=1, message=message.error)

    # --- turns -------------------------------------------------------------------------

    @on(Input.Submitted, "#prompt")
    def _submitted(self, event: Input.Submitted) -> None:
        self.submit_line(event.value)

    def submit_line(self, line: str) -> None:
        """Send one line to the dialogue (or handle an app command); ignored while busy."""
        prompt = self.query_one(HistoryInput)
        if self.has_class("running") and means_stop(line):  # "stop" typed during a run is the Stop key
            prompt.value = ""
            self.query_one(Conversation).add("user", line)
            self.action_stop_run()
            return
        if self.busy and self.session is not None and not self.has_class("running"):
            if not line.strip():
                return  # an Enter on an empty prompt while busy is not a line
            prompt.remember(line)
            self.typed_ahead.append(line)  # the turn after the one in progress (and so on)
            waiting = len(self.typed_ahead)
            self.query_one("#busy-label", Static).update(
                f"thinking... ({waiting} line{'s' if waiting > 1 else ''} waiting)")
            return
        if self.busy or self.session is None:
            self.notify(
                ("The arm is moving: Escape (or typing stop) stops it; your line waits in the prompt."
                 if self.has_class("running") else "Still working on the last turn.") if self.session
                else "Not ready yet.",
                severity="warning",
            )
            prompt.remember(line)  # never lost: the up arrow brings it back
            if not prompt.value:  # the prompt gave the line up at Enter: hand it back for another Enter
                prompt.value = line
                prompt.cursor_position = len(line)
            return
        prompt.remember(line)
        if prompt.value == line:  # not sent by Enter (which empties the prompt itself): empty it now;
            prompt.value = ""     # keys typed after an Enter are the next line and stay
        if line.strip().lower().split(" ", 1)[0] == "/transcript":
            self._transcript_command(line)
            return
        self.query_one(Conversation).add("user", line)
        self.post_message(TurnStarted(line))
        if self._is_run(line):
            self._start_run_view()
        else:
            self._set_busy(True, "thinking...")
        self.run_turn(line)

    @staticmethod
    def _is_run(line: str) -> bool:
        return line.strip().lower().split(" ", 1)[0] == "/run"

    def _start_run_view(self) -> None:
        """Progress bar and Stop key for a `/run`; the worker posts `RunProgress`."""
        bar = self.query_one("#run-progress", ProgressBar)
        bar.update(total=self.PROGRESS_STEPS, progress=0)
        self.set_class(True, "running")
        self.refresh_bindings()
        self._set_busy(True, "running... (Escape: stop)")
        prompt = self.query_one(HistoryInput)  # open while the arm moves: "stop" typed there stops it
        prompt.disabled = False
        prompt.placeholder = RUNNING_PROMPT
        prompt.focus()
        shown = {"step": -1}

        def on_progress(progress) -> None:  # in the worker thread
            step = int(progress.fraction * self.PROGRESS_STEPS)
            if step != shown["step"]:
                shown["step"] = step
                self.post_message(RunProgress(progress.time_s, progress.duration_s))

        self.session.execution.on_progress = on_progress

    @on(RunProgress)
    def _run_progress(self, message: RunProgress) -> None:
        fraction = 1.0 if message.duration_s <= 0 else min(1.0, message.time_s / message.duration_s)
        self.query_one("#run-progress", ProgressBar).update(progress=fraction * self.PROGRESS_STEPS)
        self.query_one("#busy-label", Static).update(
            f"running: {message.time_s:.1f} of {message.duration_s:.1f} s (Escape: stop)")

    def check_action(self, action: str, parameters: tuple) -> bool | None:
        """The Stop key exists (and shows in the footer) only while a `/run` moves."""
        if action == "stop_run":
            return self.has_class("running")
        return True

    CONFIRM_TIMEOUT_S = 600.0
    """An unanswered confirmation declines after this long (the worker must not hang)."""

    def confirm_run(self, request) -> bool:
        """The session's confirmation, called in the turn's worker: a dialog, yes or no."""
        import threading

        from extract_chat.tui.screens.confirm_run import ConfirmRun

        answered = threading.Event()
        answer = {"move": False}

        def done(move: bool | None) -> None:
            answer["move"] = bool(move)
            answered.set()

        self.app.call_from_thread(self.app.push_screen, ConfirmRun(request.text()), done)
        return answered.wait(self.CONFIRM_TIMEOUT_S) and answer["move"]

    def action_stop_run(self) -> None:
        """The Stop key: stop a running motion at once (nothing else uses Escape here)."""
        if self.session is not None and self.session.execution.stop("the Stop key"):
            self.post_message(RunStopRequested("the Stop key"))
            self.query_one("#busy-label", Static).update("stopping...")

    @work(thread=True, exclusive=True, group="turn")
    def run_turn(self, line: str) -> None:
        try:
            reply = self.session.handle(line)
        except Exception as err:  # an engine bug must not end the conversation
            from extract_chat.dialogue.engine import Reply

            reply = Reply(
                "error", f"Internal error ({type(err).__name__}: {err}); the session goes on."
            )
        self.post_message(TurnCompleted(line, reply))

    @on(TurnCompleted)
    def _turn_done(self, message: TurnCompleted) -> None:
        reply = message.reply
        if self.has_class("running"):
            self.set_class(False, "running")
            self.refresh_bindings()
            self.session.execution.on_progress = None
        self.query_one(Conversation).add("assistant", reply.text, reply.kind)
        self.query_one(ExplanationPanel).show_reply(reply)
        self._refresh_views()
        self._set_busy(False)
        if reply.kind == "error":
            self.notify(reply.text, severity="warning", timeout=4)
        if reply.quit:
            self.typed_ahead.clear()
            self.app.action_quit()
        elif self.config.exit_after == "ready":
            self.app.exit(return_code=0 if reply.kind == "applied" else 1, message=reply.text)

    def on_worker_state_changed(self, event) -> None:
        """The next typed-ahead line starts once the last turn's worker has ended (starting
        it from `TurnCompleted`, which the worker posts before it returns, cancelled that
        exclusive worker in its last instant)."""
        from textual.worker import WorkerState

        if (event.worker.name == "run_turn" and event.state in (WorkerState.SUCCESS, WorkerState.ERROR)
                and self.typed_ahead and not self.busy and self.config.exit_after is None):
            self.submit_line(self.typed_ahead.pop(0))

    def action_dialogue(self, line: str) -> None:
        self.submit_line(line)

    def prefill(self, text: str) -> None:
        """Put a command's start in the prompt for the person to finish (palette)."""
        prompt = self.query_one(HistoryInput)
        prompt.value = text
        prompt.cursor_position = len(text)
        prompt.focus()

    # --- transcript --------------------------------------------------------------------

    def _transcript_command(self, line: str) -> None:
        try:
            args = shlex.split(line)[1:]
        except ValueError as err:
            args, problem = [], str(err)
        else:
            problem = None if len(args) == 1 else "usage: /transcript FILE"
        if problem:
            self.query_one(Conversation).add("system", problem, "error")
            self.notify(problem, severity="warning")
            return
        self.save_transcript(Path(args[0]).expanduser())

    def default_transcript_path(self) -> Path:
        if self.config.session_path is not None:
            return Path(self.config.session_path).with_suffix(".txt")
        return Path.cwd() / time.strftime("transcript-%Y-%m-%dT%H-%M-%S.txt")

    def action_save_transcript(self) -> None:
        self.save_transcript(self.default_transcript_path())

    def save_transcript(self, path: Path) -> None:
        text = self.query_one(Conversation).transcript()
        try:
            path.write_text(text, encoding="utf-8")
        except OSError as err:
            self.notify(f"Cannot write {path}: {err.strerror}", severity="error")
            return
        self.query_one(Conversation).add("system", f"Transcript saved to {path}.")
        self.notify(f"Transcript saved to {path}")
        self.post_message(TranscriptSaved(str(path)))

    # --- views -------------------------------------------------------------------------

    def _refresh_views(self) -> None:
        if self.session is None:
            return
        self.query_one(TrajectoryView).update_from(self.session)
        self._refresh_status()

    def _refresh_status(self) -> None:
        if self.session is not None:
            self.query_one(StatusLine).show(self.session, self.config.session_path, self.config.live)

    def _set_busy(self, busy: bool, label: str = "", *, locked: bool = False) -> None:
        self.busy = busy
        self.set_class(busy, "busy")
        self.query_one("#busy-label", Static).update(label)
        prompt = self.query_one(HistoryInput)
        prompt.disabled = locked or (busy and self.session is None)  # open during turns: see the docstring
        if not busy and not locked:
            example = self.session.examples()[-1] if self.session is not None else "go a bit lower"
            prompt.placeholder = READY_PROMPT.format(example=example)
            prompt.focus()

    def close(self) -> None:
        """Stop a running motion, stop recording, keep the embedding cache (idempotent)."""
        if self.session is not None:
            self.session.execution.stop("the app was closed")
        recorder, self.recorder = self.recorder, None
        if recorder is not None:
            recorder.close()
        if self.session is not None:
            self.session.matcher.encoder.save()
