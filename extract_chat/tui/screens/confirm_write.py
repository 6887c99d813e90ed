"""The last question of a curation review: "Write N phrases?", with what they would do.

Dismissed with True (write) or False (back to the review, nothing written). The
effect shown is the chosen phrases rematched together, so an edit's effect is in it
even when it was not re-checked on its own.
"""

from __future__ import annotations

from pathlib import Path

from rich.text import Text
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Footer, Static


class ConfirmWrite(ModalScreen[bool]):
    BINDINGS = [
        Binding("y", "answer(True)", "Write them", id="curate.confirm.yes"),
        Binding("n,escape", "answer(False)", "Back to the review", id="curate.confirm.back"),
    ]

    def __init__(self, chosen, effect, error: str | None = None) -> None:
        super().__init__()
        self.chosen = list(chosen)
        self.effect = effect
        self.error = error

    def compose(self):
        text = Text()
        text.append(f"Write {len(self.chosen)} phrase(s)?\n\n", style="bold")
        for p in self.chosen:
            text.append("  ")
            text.append(p.phrase, style="bold")
            text.append(f"  -> {p.template}\n")
        if self.effect is not None:
            text.append(f"\nTogether they would {self.effect.summary()}.\n")
            for c in self.effect.changed:
                text.append(
                    f"  would change {Path(c['session']).name} #{c['index']} "
                    f"{c['utterance']!r}: {c['before']} -> {c['after']}\n"
                )
        else:
            text.append(f"\nTheir effect could not be checked: {self.error}\n", style="italic")
        text.append("\ny writes them; n goes back to the review; ctrl+q leaves writing nothing.")
        with VerticalScroll(id="confirm-box"):
            yield Static(text, id="confirm-text")
        yield Footer()

    def action_answer(self, write: bool) -> None:
        self.dismiss(write)
