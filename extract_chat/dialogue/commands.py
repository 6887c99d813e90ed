"""Slash commands beside corrections: parsing and help text (no state here).

`/undo` and plain `undo` both work; arguments are checked here so a command with wrong
arguments gets a usage line instead of doing something half-right.
"""

from __future__ import annotations

import shlex
from dataclasses import dataclass

from extract_chat.errors import UserInputError


@dataclass(frozen=True)
class Spec:
    name: str
    usage: str
    help: str
    nargs: tuple[int, int]


SPECS = {
    s.name: s
    for s in (
        Spec("help", "/help", "this list", (0, 0)),
        Spec("undo", "/undo", "go back one change", (0, 0)),
        Spec("redo", "/redo", "re-apply the change you undid", (0, 0)),
        Spec("reset", "/reset", "back to the initial trajectory (undo-able)", (0, 0)),
        Spec("features", "/features [FILTER]", "list the features and their phrases", (0, 1)),
        Spec("add", "/add FEATURE PHRASE", "teach a phrase, e.g. /add z_cart_increase lift it up", (2, 2)),
        Spec("forget", "/forget FEATURE PHRASE", "remove a learned phrase", (2, 2)),
        Spec("scene", "/scene", "show the objects, the table and the robot", (0, 0)),
        Spec("export", "/export FILE", "write the current trajectory (scene format; .csv: joint trajectory)", (1, 1)),
        Spec("load", "/load FILE", "open another scene", (1, 1)),
        Spec("robot", "/robot NAME|none", "switch robot (xarm6, ur5, panda, xarm7, a URDF, or none)", (1, 1)),
        Spec("quit", "/quit", "leave", (0, 0)),
    )
}
ALIASES = {"exit": "quit", "q": "quit", "?": "help", "list": "features", "teach": "add"}
BARE_WORDS = {"undo", "redo", "reset", "help", "quit", "exit"}


@dataclass(frozen=True)
class Command:
    name: str
    args: tuple[str, ...]


def parse(line: str) -> Command | None:
    """A command, or None when the line is a correction."""
    text = line.strip()
    if text.lower() in BARE_WORDS:
        text = "/" + text.lower()
    if not text.startswith("/"):
        return None
    head, _, rest = text[1:].partition(" ")
    name = ALIASES.get(head.lower(), head.lower())
    spec = SPECS.get(name)
    if spec is None:
        raise UserInputError(f"unknown command /{head}; /help lists them")
    if name in ("add", "forget"):
        feature, _, phrase = rest.strip().partition(" ")
        args = tuple(a for a in (feature, phrase.strip().strip("'\"")) if a)
    else:
        try:
            args = tuple(shlex.split(rest))
        except ValueError as err:
            raise UserInputError(f"/{name}: {err}; usage: {spec.usage}") from None
    low, high = spec.nargs
    if not low <= len(args) <= high:
        raise UserInputError(f"usage: {spec.usage}")
    return Command(name, args)


def help_text() -> str:
    width = max(len(s.usage) for s in SPECS.values())
    lines = ["Type a correction in plain words ('stay further away from the cup', 'go a bit lower'), or:"]
    lines += [f"  {s.usage.ljust(width)}  {s.help}" for s in SPECS.values()]
    return "\n".join(lines)
