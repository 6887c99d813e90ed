"""The main layout at a fixed size, after one applied correction (pytest-textual-snapshot).

Run from a temp folder holding a copy of the templates, so the status line's
templates path is the same relative path on every machine, and with the prompt's cursor
not blinking, so the picture does not depend on how long the machine took to draw it.
"""

from __future__ import annotations

from extract_chat.tui.app import make_app


def test_main_layout_after_one_correction(snap_compare, templates_copy, encoder, monkeypatch):
    monkeypatch.chdir(templates_copy.parent)
    app = make_app(robot="none", templates_dir=templates_copy, encoder=encoder, cursor_blink=False)

    async def settle(pilot, turns: int) -> None:
        """Wait for a stable screen: the reply shown, nothing running, the prompt focused
        and enabled (on a busy machine each of these can lag the worker's end)."""
        for _ in range(400):
            await pilot.app.workers.wait_for_complete()
            await pilot.pause()
            session, prompt = pilot.app.session, pilot.app.query_one("#prompt")
            if (session is not None and len(session.turns) >= turns and not pilot.app.main_screen.busy
                    and not prompt.disabled and prompt.has_focus):
                await pilot.pause()
                return
        raise AssertionError("the app did not settle")

    async def run_before(pilot) -> None:
        await settle(pilot, turns=0)
        pilot.app.query_one("#prompt").value = "stay further away from the cup"
        await pilot.press("enter")
        await settle(pilot, turns=1)

    assert snap_compare(app, terminal_size=(120, 40), run_before=run_before)
