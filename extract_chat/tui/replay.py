"""Step through a recorded session: `make_replay_app(path).run()`.

The replay shows what the person saw at each turn (the conversation so far, the plots,
the explanation) from the recording alone: no model, no robot, no templates are
loaded, so an old session replays even after the templates changed. Position -1 is
"before the first turn" (the initial trajectory only). A recorded `/run` shows after its
turn: its summary in the conversation, its full report in the explanation panel.
"""

from __future__ import annotations

import numpy as np
from textual import on
from textual.app import App
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Footer, Input, Static

from extract_chat.tui.widgets.conversation import Conversation
from extract_chat.tui.widgets.explanation import ExplanationPanel
from extract_chat.tui.widgets.line_input import LineInput
from extract_chat.tui.widgets.trajectory_plot import TrajectoryPlot


def _positions(turn: dict) -> np.ndarray | None:
    traj = turn.get("trajectory") or {}
    pos = traj.get("positions")
    return None if pos is None else np.asarray(pos, dtype=float).reshape(-1, 3)


class ReplayApp(App[None]):
    TITLE = "extract-chat replay"
    CSS_PATH = "app.tcss"
    BINDINGS = [
        Binding("n,right", "step(1)", "Next turn", id="replay.next"),
        Binding("p,left", "step(-1)", "Previous turn", id="replay.previous"),
        Binding("home", "go(-1)", "Start", id="replay.start"),
        Binding("end", "go_end", "Last turn", id="replay.end"),
        Binding("g", "ask_jump", "Jump to turn", id="replay.jump"),
        Binding("ctrl+q", "quit", "Quit", priority=True, id="replay.quit"),
    ]
    AUTO_FOCUS = None  # keys go to the app's bindings; the jump box takes focus on g

    def __init__(self, log, live=None) -> None:
        super().__init__()
        self.session_log = log
        self.live = live
        """A running `LiveServer` (`replay --live`): each step is shown in Foxglove too."""
        self._publisher = None
        self.turns = list(log.turns)
        self.runs_after: dict[int | None, list[dict]] = {}
        for run in getattr(log, "runs", ()):
            self.runs_after.setdefault(run.get("after_turn"), []).append(run)
        self.position = -1
        self.scene = None
        if log.scene_json is not None:
            from extract_chat.formats.scene_files import scene_from_dict

            try:
                self.scene = scene_from_dict(log.scene_json)
            except Exception:  # an unreadable scene still lets the turns be read
                self.scene = None

    def compose(self):
        yield Static("", id="replay-head")
        with Horizontal(id="body"):
            with Vertical(id="chat"):
                yield Conversation(id="conversation")
                yield LineInput(placeholder="jump to turn number (g)", id="jump", type="integer")
            with Vertical(id="side"):
                with Horizontal(id="trajectory"):
                    yield TrajectoryPlot("top", id="plot-top")
                    yield TrajectoryPlot("side", id="plot-side")
                yield ExplanationPanel(id="explanation")
        yield Footer()

    def on_mount(self) -> None:
        if self.live is not None and self.scene is not None:
            from extract_chat.recording.live import ReplayPublisher

            self._publisher = ReplayPublisher(self.live, self.scene, self.turns,
                                              self.session_log.robot_urdf)
        if self.live is not None:
            self.set_interval(1.0, self._show_head)
        self.go(-1)

    # --- navigation --------------------------------------------------------------------

    def go(self, position: int) -> None:
        """Show the state after turn `position` (clamped to -1 .. last)."""
        self.position = max(-1, min(position, len(self.turns) - 1))
        conversation = self.query_one(Conversation)
        conversation.clear()
        for run in self.runs_after.get(None, ()):  # `extract-chat run --record`: no turns, say what ran
            said = ", ".join(repr(u) for u in run.get("utterances") or ())
            conversation.add("system", f"run {run.get('run')}: {run.get('summary', '')}"
                             + (f" (after {said})" if said else ""))
        for turn in self.turns[: self.position + 1]:
            conversation.add("user", turn.get("utterance", ""))
            conversation.add("assistant", turn.get("reply", ""), turn.get("decision", ""))
            for run in self.runs_after.get(turn.get("index"), ()):
                conversation.add("system", f"run {run.get('run')}: {run.get('summary', '')}")
        explanation = self.query_one(ExplanationPanel)
        key = self.turns[self.position].get("index") if self.position >= 0 else None
        runs = self.runs_after.get(key, ())
        if runs:
            explanation.show_run(list(runs[-1].get("lines") or ()))
        elif self.position >= 0:
            explanation.show_turn(self.turns[self.position])
        self._draw()
        if self._publisher is not None:
            self._publisher.show(self.position)
        self._show_head()

    def _show_head(self) -> None:
        where = (
            "start (initial trajectory)"
            if self.position < 0
            else f"turn {self.position + 1}/{len(self.turns)}"
        )
        note = " (the recording was cut off)" if self.session_log.truncated else ""
        live = "" if self.live is None else f" | {self.live.status_text()}"
        self.query_one("#replay-head", Static).update(f"{self.session_log.path}: {where}{note}{live}")

    def _draw(self) -> None:
        initial = self.scene.trajectory.positions if self.scene is not None else None
        current = _positions(self.turns[self.position]) if self.position >= 0 else initial
        previous = None
        if self.position >= 1:
            previous = _positions(self.turns[self.position - 1])
        elif self.position == 0:
            previous = initial
        paths = {
            "initial": initial if self.position >= 1 else None,
            "previous": previous,
            "current": current,
        }
        if current is None:
            paths = {}
        from extract_chat.scene import Frame

        frame = self.scene.frame if self.scene is not None else Frame()
        objects = self.scene.objects if self.scene is not None else ()
        for plot in self.query(TrajectoryPlot):
            plot.show(frame, paths, objects)

    def action_step(self, delta: int) -> None:
        self.go(self.position + delta)

    def action_go(self, position: int) -> None:
        self.go(position)

    def action_go_end(self) -> None:
        self.go(len(self.turns) - 1)

    def action_ask_jump(self) -> None:
        self.query_one("#jump", Input).focus()

    @on(Input.Submitted, "#jump")
    def _jump(self, event: Input.Submitted) -> None:
        try:
            number = int(event.value)
        except ValueError:
            self.notify("Type a turn number.", severity="warning")
            return
        self.go(number - 1)  # people count turns from 1
        event.input.value = ""
        self.set_focus(None)


def make_replay_app(path, live=None) -> ReplayApp:
    """The replay of one recorded session file (raises UserInputError if unreadable);
    `live`: a running `LiveServer` to show each step in Foxglove."""
    from extract_chat.recording.reader import read_session

    return ReplayApp(read_session(path), live=live)
