"""The prompt and the help screen suggest lines the session's task and scene take.

Seen in the QA pass: the feeding chat's prompt said "e.g. 'go a bit lower'" and its help
screen "'stay further away from the cup' or 'go a bit lower'": there is no cup there, and
'go a bit lower' is not something the feeding task changes."""

from __future__ import annotations

from textual.widgets import Static

from tests.tui.conftest import REPO


async def test_the_feeding_prompt_and_help_screen_suggest_feeding_lines(harness):
    async with harness(scene=REPO / "scenes" / "feeding.json") as h:
        prompt = h.app.query_one("#prompt")
        assert "'a bit slower please'" in prompt.placeholder and "a bit lower" not in prompt.placeholder
        await h.pilot.press("f1")
        await h.pilot.pause()
        intro = str(h.app.screen.query_one("#help-intro", Static).render())
        assert "'feed me bigger bites'" in intro and "cup" not in intro and "a bit lower" not in intro, intro


async def test_the_demo_prompt_keeps_its_example(harness):
    async with harness() as h:
        assert "e.g. 'go a bit lower'" in h.app.query_one("#prompt").placeholder
