"""The Textual assistant: `make_app(...)` builds it from the CLI's plain arguments.

The app itself is thin: it holds the configuration, the global keys (quit, help), the
command palette provider, and makes sure quitting closes the recorder. The
conversation lives on `MainScreen`; the dialogue lives in `extract_chat.dialogue`,
which knows nothing of this package.
"""

from __future__ import annotations

from pathlib import Path

from textual.app import App
from textual.binding import Binding

from extract_chat.tui.config import AppConfig
from extract_chat.tui.screens.main import MainScreen
from extract_chat.tui.widgets.prompt import HistoryInput


def dialogue_commands():
    """The palette's provider class, imported when the palette first opens: Textual
    accepts a callable here, and `textual.command` is not needed for the first frame."""
    from extract_chat.tui.palette import DialogueCommands

    return DialogueCommands


class ExtractChatApp(App[None]):
    TITLE = "extract-chat"
    CSS_PATH = "app.tcss"
    COMMANDS = App.COMMANDS | {dialogue_commands}
    BINDINGS = [
        Binding("ctrl+q", "quit", "Quit", priority=True, id="app.quit"),
        Binding("f1", "help", "Help", id="app.help"),
        Binding("question_mark", "help", "Help", show=False, key_display="?", id="app.help_alt"),
    ]

    def __init__(self, config: AppConfig) -> None:
        super().__init__()
        self.config = config
        self.main_screen = MainScreen(config)

    def get_default_screen(self) -> MainScreen:
        return self.main_screen

    @property
    def session(self):
        """The dialogue session once loaded (None before)."""
        return self.main_screen.session

    def all_bindings(self) -> list[Binding]:
        """Every binding a person can use, for the help screen."""
        out = [b for b in self.BINDINGS if isinstance(b, Binding)]
        out += [b for b in MainScreen.BINDINGS if isinstance(b, Binding)]
        out.append(
            Binding(
                self.COMMAND_PALETTE_BINDING, "command_palette", "Command palette", id="app.palette"
            )
        )
        out += [b for b in HistoryInput.BINDINGS if isinstance(b, Binding)]
        return out

    def action_help(self) -> None:
        from extract_chat.tui.screens.help import HelpScreen  # on demand: not in the first frame

        if not isinstance(self.screen, HelpScreen):
            session = self.session
            examples = session.examples() if session is not None else None
            self.push_screen(HelpScreen(self.all_bindings(), examples))

    def action_quit(self) -> None:  # type: ignore[override]  (sync: the screen calls it too)
        self.main_screen.close()
        self.exit()

    def on_unmount(self) -> None:
        self.main_screen.close()  # however the app ends, the recording is finished


def make_app(
    scene: str | Path | None = None,
    task: str | None = None,
    templates_dir: Path | None = None,
    robot: str | None = None,
    threshold: float = 0.6,
    session_path: Path | None = None,
    encoder=None,
    cursor_blink: bool = True,
    encoder_backend: str | None = None,
    exit_after: str | None = None,
    robot_ip: str | None = None,
    live=None,
) -> ExtractChatApp:
    """The app for `extract-chat chat` and for tests (`encoder=` swaps the model)."""
    config = AppConfig(
        scene=scene,
        task=task,
        templates_dir=templates_dir,
        robot=robot,
        threshold=threshold,
        session_path=session_path,
        encoder=encoder,
        cursor_blink=cursor_blink,
        encoder_backend=encoder_backend,
        exit_after=exit_after,
        robot_ip=robot_ip,
        live=live,
    )
    return ExtractChatApp(config)
