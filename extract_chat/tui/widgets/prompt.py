"""The prompt: an `Input` with shell-like history on the up/down arrows.

The history is a plain object (`InputHistory`) so its rules can be read and tested
without a terminal: going up saves what you were typing (the draft), going back down
past the newest entry gives the draft back, and a submitted line resets the walk.

Enter is handled when its key is (`LineInput`), so lines typed ahead stay separate lines.
"""

from __future__ import annotations

from textual.binding import Binding

from extract_chat.tui.widgets.line_input import LineInput


class InputHistory:
    """Submitted lines, oldest first, and where the up/down walk currently is."""

    def __init__(self, limit: int = 500) -> None:
        self.entries: list[str] = []
        self.limit = limit
        self._index: int | None = None
        """Position in `entries` while walking; None when editing the draft."""
        self._draft = ""

    def push(self, line: str) -> None:
        """Remember a submitted line (not blanks, not an immediate repeat)."""
        self._index = None
        self._draft = ""
        if line.strip() and (not self.entries or self.entries[-1] != line):
            self.entries.append(line)
            del self.entries[: -self.limit]

    def older(self, current: str) -> str | None:
        """The previous entry, or None when there is none (the value stays)."""
        if not self.entries:
            return None
        if self._index is None:
            self._draft = current
            self._index = len(self.entries) - 1
        elif self._index > 0:
            self._index -= 1
        else:
            return None
        return self.entries[self._index]

    def newer(self) -> str | None:
        """The next entry, the saved draft past the newest, or None when not walking."""
        if self._index is None:
            return None
        if self._index < len(self.entries) - 1:
            self._index += 1
            return self.entries[self._index]
        self._index = None
        return self._draft


class HistoryInput(LineInput):
    """`LineInput` + `InputHistory`; the screen calls `remember` on submit."""

    BINDINGS = [
        Binding("up", "history_older", "Older input", show=False, id="prompt.history_older"),
        Binding("down", "history_newer", "Newer input", show=False, id="prompt.history_newer"),
    ]

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.history = InputHistory()

    def remember(self, line: str) -> None:
        self.history.push(line)

    def _show(self, text: str | None) -> None:
        if text is not None:
            self.value = text
            self.cursor_position = len(text)

    def action_history_older(self) -> None:
        self._show(self.history.older(self.value))

    def action_history_newer(self) -> None:
        self._show(self.history.newer())
