"""Command palette entries for the dialogue's slash commands (ctrl+p).

The list comes from `dialogue.commands.SPECS`, so a new engine command appears here
without touching the UI. A command without arguments runs at once; one that needs
arguments puts its usage in the prompt for the person to complete.
"""

from __future__ import annotations

from functools import partial

from textual.command import DiscoveryHit, Hit, Hits, Provider

APP_COMMANDS = {
    "transcript": ("/transcript FILE", "save the conversation to a text file", True),
}


def palette_entries() -> list[tuple[str, str, str, bool]]:
    """(name, usage, help, needs_arguments) for every command the prompt accepts.

    The dialogue is imported here, not at the top: the app's first frame must not wait
    for the dialogue engine and everything it imports."""
    from extract_chat.dialogue.commands import SPECS

    out = [(s.name, s.usage, s.help, s.nargs[0] > 0) for s in SPECS.values()]
    out += [(name, usage, text, args) for name, (usage, text, args) in APP_COMMANDS.items()]
    return out


class DialogueCommands(Provider):
    """Slash commands of the conversation."""

    def _run(self, name: str, needs_args: bool) -> None:
        screen = self.app.main_screen
        if needs_args:
            screen.prefill(f"/{name} ")
        else:
            screen.submit_line(f"/{name}")

    async def discover(self) -> Hits:
        for name, usage, text, args in palette_entries():
            yield DiscoveryHit(usage, partial(self._run, name, args), help=text)

    async def search(self, query: str) -> Hits:
        matcher = self.matcher(query)
        for name, usage, text, args in palette_entries():
            score = matcher.match(f"{usage} {text}")
            if score > 0:
                yield Hit(
                    score, matcher.highlight(usage), partial(self._run, name, args), help=text
                )
