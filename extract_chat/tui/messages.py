"""Typed messages between the workers, the widgets and the screen.

Workers run the engine off the UI thread and post one of these back (posting is
thread-safe in Textual); handlers on the screen then update the widgets. Keeping them
small dataclasses makes tests able to say "exactly one `TurnCompleted`" instead of
reading rendered text. They are posted to the main screen by its own workers and only
it listens, so none of them bubbles.
"""

from __future__ import annotations

from dataclasses import dataclass

from textual.message import Message


@dataclass
class SessionReady(Message, bubble=False):
    """The model is loaded and the session built: the prompt may be used."""

    session: object
    """The `extract_chat.dialogue.engine.Session`."""
    recorder: object | None = None


@dataclass
class SessionFailed(Message, bubble=False):
    """Building the session failed (missing model, bad scene...): shown, not raised."""

    error: str


@dataclass
class TurnStarted(Message, bubble=False):
    """A line was sent to the engine; the input is locked until `TurnCompleted`."""

    line: str


@dataclass
class TurnCompleted(Message, bubble=False):
    """The engine answered one line."""

    line: str
    reply: object
    """The engine's `Reply`."""


@dataclass
class RunProgress(Message, bubble=False):
    """A `/run` is moving: how far along [s of motion] (posted from the turn's worker)."""

    time_s: float
    duration_s: float


@dataclass
class RunStopRequested(Message, bubble=False):
    """The Stop key (Escape) was pressed while a `/run` was moving."""

    reason: str


@dataclass
class TranscriptSaved(Message, bubble=False):
    """The conversation was written to a text file."""

    path: str
