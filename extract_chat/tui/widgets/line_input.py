"""`LineInput`: an `Input` that takes its line when the Enter key arrives.

Textual runs the Input's Enter binding after the keys already queued behind it, so keys
that arrive together ("go left" Enter "go right" Enter: type-ahead, a paste without
bracketed paste, tmux) were submitted as one line, "go leftgo right". Here the line is
taken and the box emptied at the Enter, so what follows starts the next line. The chat's
prompt, the replay's jump box and the curation's phrase editor all use it."""

from __future__ import annotations

from textual import events
from textual.widgets import Input


class LineInput(Input):
    async def _on_key(self, event: events.Key) -> None:
        if event.key == "enter":
            event.stop()
            event.prevent_default()
            line, self.value = self.value, ""
            self.post_message(self.Submitted(self, line))
            return
        await super()._on_key(event)
