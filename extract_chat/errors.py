"""One root exception, specific subclasses, messages that say what to fix.

Every error a user can cause (a file, a flag, an utterance) is an `ExtractChatError`:
the CLI prints its message on one line and exits with its `exit_code`, never with a
traceback. Anything else that escapes is a bug.
"""

from __future__ import annotations


class ExtractChatError(Exception):
    """Root of every expected failure; `str(err)` is one line that says what to fix."""

    exit_code = 2


class UserInputError(ExtractChatError):
    """Bad file, flag or utterance (exit 2)."""


class SceneError(UserInputError):
    """A scene file that cannot be read or is inconsistent."""


class TemplateError(UserInputError):
    """A template file that does not load or validate; names the file and key or line."""


class RobotError(UserInputError):
    """A robot description or config that does not load (lists what is valid)."""


class ModelMissingError(ExtractChatError):
    """The bundled sentence-embedding model is not installed."""

    exit_code = 2


class InfeasibleTrajectory(ExtractChatError):
    """The robot stage refused a trajectory; the previous one stays current (exit 4).

    `index` is the waypoint (or the sample's nearest waypoint) that fails, `reason` says
    why in plain words.
    """

    exit_code = 4

    def __init__(self, index: int, reason: str, *, time_s: float | None = None):
        self.index = index
        self.reason = reason
        self.time_s = time_s
        where = f"waypoint {index}"
        if time_s is not None:
            where += f" (t = {time_s:.2f} s)"
        super().__init__(f"{where}: {reason}")
