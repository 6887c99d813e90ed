"""Start-up and shutdown: the recording is finished however the app is left."""

from __future__ import annotations

from extract_chat.recording.reader import read_session


async def test_ctrl_q_closes_the_recorder_and_the_file_is_complete(harness, tmp_path):
    path = tmp_path / "s.mcap"
    async with harness(session_path=path) as h:
        assert h.screen.recorder is not None
        await h.say("go up")
        await h.pilot.press("ctrl+q")
        await h.pilot.pause()
        assert h.screen.recorder is None
    log = read_session(path)
    assert not log.truncated
    assert [t["utterance"] for t in log.turns] == ["go up"]


async def test_the_quit_command_leaves_and_closes_the_recorder(harness, tmp_path):
    path = tmp_path / "s.mcap"
    async with harness(session_path=path) as h:
        reply = await h.say("/quit")
        assert reply.quit
        assert h.screen.recorder is None
    assert not read_session(path).truncated


async def test_the_status_line_names_templates_session_and_robot(harness, tmp_path):
    path = tmp_path / "s.mcap"
    async with harness(session_path=path) as h:
        text = h.app.query_one("#status").text
        assert h.session.matcher.pack.name in text
        assert "s.mcap" in text
        assert "robot none" in text
        assert "change 0/0" in text
        await h.say("go up")
        assert "change 1/1" in h.app.query_one("#status").text


async def test_the_ready_prompt_says_how_to_get_help_within_the_input_width(harness):
    """The placeholder is clipped at the input's width: what to do (and /help) comes first."""
    async with harness() as h:
        prompt = h.app.query_one("#prompt")
        head = "Type a correction or /help"
        assert prompt.placeholder.startswith(head)
        assert len(head) <= prompt.content_region.width
