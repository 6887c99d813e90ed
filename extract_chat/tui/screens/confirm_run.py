"""Before a real arm moves: "Move the xArm at ADDRESS for N s ...?", answered yes or no.

Dismissed with True only by the explicit "yes" key; Escape, n and closing the dialog all
decline (nothing moves). The question comes from the backend's `ConfirmRequest.text()`,
so it names the arm's address, the duration (approach included) and the largest joint
speed.
"""

from __future__ import annotations

from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Footer, Static


class ConfirmRun(ModalScreen[bool]):
    BINDINGS = [
        Binding("y", "answer(True)", "Yes, move it", id="run.confirm.yes"),
        Binding("n,escape", "answer(False)", "No, do not move", id="run.confirm.no"),
    ]

    def __init__(self, question: str) -> None:
        super().__init__()
        self.question = question

    def compose(self):
        text = self.question.replace("Type yes to move it; anything else cancels.",
                                     "y moves it; n or Escape cancels (nothing moves).")
        with VerticalScroll(id="confirm-box"):
            yield Static(text, id="confirm-run-text", markup=False)
        yield Footer()

    def action_answer(self, move: bool) -> None:
        self.dismiss(move)
