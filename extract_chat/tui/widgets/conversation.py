"""The conversation: one selectable `Static` per turn, and the same turns as plain text.

Each turn is its own widget so styling follows the speaker and the reply kind (classes,
not inline styles), and so the text can be selected with the mouse. The widget keeps
the turns as data too: `transcript()` is what `/transcript FILE` writes, independent of
how the turns happen to be rendered.

The scrollbar's gutter is kept even while everything fits: otherwise the turn that
first overflows brings the scrollbar in, every turn rewraps two columns narrower and
grows, and the scroll to the end (computed before the rewrap) leaves the newest reply's
last lines below the fold.

A log showing its end keeps showing it when the terminal is resized: every turn rewraps,
the log grows or shrinks, and without `on_resize` the view stayed at its old offset, the
newest reply below the fold. A log the person scrolled back stays where they left it.
"""

from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.containers import VerticalScroll
from textual.widgets import Static

SPEAKERS = {"user": "you", "assistant": "robot", "system": "--"}


@dataclass(frozen=True)
class Entry:
    speaker: str
    """user | assistant | system"""
    text: str
    kind: str = ""
    """For the assistant: the reply kind (applied, question, refused, info, error)."""


class Conversation(VerticalScroll):
    """The scrolling list of turns."""

    DEFAULT_CSS = """
    Conversation { height: 1fr; scrollbar-gutter: stable; }
    Conversation > .turn { width: 1fr; height: auto; }
    """

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.entries: list[Entry] = []
        self._following = True
        """The view is at the end (where the newest reply is) and should stay there."""

    def watch_scroll_y(self, old_value: float, new_value: float) -> None:
        super().watch_scroll_y(old_value, new_value)
        # a rewrap changes max_scroll_y, not scroll_y: only the person's scrolling (or
        # ours, to the end) comes here
        self._following = new_value >= self.max_scroll_y

    def on_resize(self, _event) -> None:
        if self._following:  # after the turns have rewrapped to the new width
            self.call_after_refresh(self.scroll_end, animate=False)

    def add(self, speaker: str, text: str, kind: str = "") -> None:
        """Append a turn and scroll to it."""
        entry = Entry(speaker, text, kind)
        self.entries.append(entry)
        label = Text(f"{SPEAKERS.get(speaker, speaker)}: ", style="bold")
        label.append(text)  # appended as plain text: user input is never parsed as markup
        classes = f"turn {speaker}" + (f" kind-{kind}" if kind else "")
        self.mount(Static(label, classes=classes))
        self._following = True
        self.scroll_end(animate=False)

    def clear(self) -> None:
        """Forget every turn (replay rebuilds the conversation up to a turn)."""
        self.entries.clear()
        self.remove_children()

    def transcript(self) -> str:
        """The conversation as plain text, one turn per paragraph."""
        out = []
        for e in self.entries:
            tag = SPEAKERS.get(e.speaker, e.speaker)
            if e.kind and e.kind not in ("applied", "info"):
                tag += f" ({e.kind})"
            out.append(f"{tag}: {e.text}")
        return "\n\n".join(out) + ("\n" if out else "")
