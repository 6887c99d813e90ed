"""F1 / ?: every key binding (with its id, for remapping) and every slash command."""

from __future__ import annotations

from rich.table import Table
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

from extract_chat.tui.palette import palette_entries


def bindings_table(bindings) -> Table:
    table = Table(title="Keys", expand=True, show_edge=False)
    for col in ("key", "action", "id"):
        table.add_column(col)
    for b in bindings:
        if b.description:
            table.add_row(b.key_display or b.key, b.description, b.id or "")
    return table


def commands_table() -> Table:
    table = Table(
        title="Commands (type them, or pick one with ctrl+p)", expand=True, show_edge=False
    )
    table.add_column("command")
    table.add_column("does")
    for _, usage, text, _ in palette_entries():
        table.add_row(usage, text)
    return table


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,f1,q", "dismiss", "Close help", id="help.close")]

    def __init__(self, bindings, examples=None) -> None:
        """`examples`: lines this session's task and scene take (`Session.examples`)."""
        super().__init__()
        self._listed_bindings = list(bindings)
        self._examples = tuple(examples or ("stay further away from the cup", "go a bit lower"))

    def compose(self):
        with VerticalScroll(id="help-box"):
            yield Static(
                f"Type a correction in plain words, e.g. {' or '.join(repr(e) for e in self._examples)}. "
                "When I'm unsure I ask; answer with a number.",
                id="help-intro",
            )
            yield Static(bindings_table(self._listed_bindings))
            yield Static(commands_table())
            yield Static("escape closes this.", id="help-close")
