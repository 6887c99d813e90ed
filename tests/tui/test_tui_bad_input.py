"""Bad input typed into the app: an error reply, and the conversation goes on."""

from __future__ import annotations

import pytest

from extract_chat.tui.widgets.prompt import HistoryInput


async def _still_works(h) -> None:
    reply = await h.say("go up")
    assert reply.kind == "applied"
    assert not h.app.query_one(HistoryInput).disabled


async def test_empty_line_gets_an_error_reply(harness):
    async with harness() as h:
        reply = await h.say("")
        assert reply.kind == "error"
        assert h.session.cursor == 0
        await _still_works(h)


async def test_a_line_over_1000_characters_is_refused_and_the_session_goes_on(harness):
    async with harness() as h:
        reply = await h.say("go up " * 300)
        assert reply.kind == "error"
        assert "1000" in reply.text
        assert h.session.cursor == 0
        await _still_works(h)
        assert h.session.cursor == 1


async def test_control_characters_do_not_break_the_turn(harness):
    async with harness() as h:
        reply = await h.say("go\x00 up\x1b[2J\x07")
        assert not any(c in reply.turn["utterance"] for c in "\x00\x1b\x07")
        entries = h.app.query_one("#conversation").entries
        assert entries[-2].speaker == "user"
        await _still_works(h)


async def test_markup_in_user_text_is_shown_literally(harness):
    async with harness() as h:
        await h.say("[bold red]go up[/]")
        assert h.app.query_one("#conversation").entries[-2].text == "[bold red]go up[/]"
        await _still_works(h)


@pytest.mark.parametrize("line", ["/export", "/features a b", "/bogus", "/add", "/transcript"])
async def test_a_command_with_wrong_arguments_gets_a_usage_line(harness, line):
    async with harness() as h:
        before = len(h.turns())
        h.app.query_one(HistoryInput).value = line
        await h.pilot.press("enter")
        await h.settle()
        if line == "/transcript":  # handled by the app, not the engine
            assert len(h.turns()) == before
            assert "usage" in h.app.query_one("#conversation").entries[-1].text
        else:
            [done] = h.turns()[before:]
            assert done.reply.kind == "error"
        assert h.session.cursor == 0
        await _still_works(h)


async def test_a_missing_scene_is_reported_not_raised(tmp_path, encoder):
    from extract_chat.tui.app import make_app
    from extract_chat.tui.messages import SessionFailed

    messages: list = []
    app = make_app(scene=tmp_path / "nope.json", robot="none", encoder=encoder)
    async with app.run_test(size=(120, 40), message_hook=messages.append) as pilot:
        await app.workers.wait_for_complete()
        await pilot.pause()
        [failed] = [m for m in messages if isinstance(m, SessionFailed)]
        assert "nope.json" in failed.error
        assert app.session is None
        assert app.query_one(HistoryInput).disabled
