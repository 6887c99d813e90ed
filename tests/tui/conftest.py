"""Helpers for driving the app through its pilot with the fast fake encoder.

`Harness` bundles the app, its pilot and every message posted anywhere in the app
(`message_hook`), so tests assert on `TurnCompleted` replies and the session's state
rather than on rendered text.
"""

from __future__ import annotations

import shutil
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from extract_chat.language.encoder import CachedEncoder, HashingEncoder
from extract_chat.tui.app import make_app
from extract_chat.tui.messages import TurnCompleted

REPO = Path(__file__).resolve().parents[2]
SIZE = (120, 40)


def fake_encoder() -> CachedEncoder:
    return CachedEncoder(HashingEncoder(), persist=False)


@pytest.fixture(autouse=True)
def private_config(tmp_path, monkeypatch):
    """No learned phrases from the developer's ~/.config leak in, none leak out."""
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))


@pytest.fixture
def encoder() -> CachedEncoder:
    """The hashing stand-in for the model (tests here are about the UI, not language)."""
    return fake_encoder()


@dataclass
class Harness:
    app: object
    pilot: object
    messages: list = field(default_factory=list)

    @property
    def session(self):
        return self.app.session

    @property
    def screen(self):
        return self.app.main_screen

    async def settle(self) -> None:
        """Let workers finish and their messages be handled."""
        for _ in range(2):
            await self.app.workers.wait_for_complete()
            await self.pilot.pause()

    async def ready(self) -> None:
        for _ in range(200):
            await self.settle()
            if self.session is not None and not self.screen.busy:
                return
        raise AssertionError("the session never became ready")

    async def say(self, line: str):
        """Type `line` in the prompt (by value: each key press costs ~60 ms), press enter,
        wait for the turn, and return the reply it produced."""
        before = len(self.turns())
        prompt = self.app.query_one("#prompt")
        prompt.value = line
        await self.pilot.press("enter")
        await self.settle()
        turns = self.turns()
        assert len(turns) == before + 1, (
            f"expected one TurnCompleted for {line!r}, got {len(turns) - before}"
        )
        return turns[-1].reply

    def turns(self) -> list[TurnCompleted]:
        return [m for m in self.messages if isinstance(m, TurnCompleted)]


@pytest.fixture
def templates_copy(tmp_path) -> Path:
    """A private copy of the templates folder, so learning writes nowhere shared."""
    target = tmp_path / "templates"
    shutil.copytree(REPO / "templates", target)
    return target


@pytest.fixture
def harness(templates_copy):
    """An async context factory: `async with harness() as h:` gives a ready app."""
    from contextlib import asynccontextmanager

    @asynccontextmanager
    async def open_app(**kwargs):
        kwargs.setdefault("robot", "none")
        kwargs.setdefault("templates_dir", templates_copy)
        kwargs.setdefault("encoder", fake_encoder())
        app = make_app(**kwargs)
        messages: list = []
        async with app.run_test(size=SIZE, message_hook=messages.append) as pilot:
            h = Harness(app, pilot, messages)
            await h.ready()
            yield h

    return open_app
