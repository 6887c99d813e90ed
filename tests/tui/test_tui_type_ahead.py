"""Keys that arrive together (type-ahead, a paste without bracketed paste, tmux send-keys).

Textual runs the Input's Enter binding after the keys already queued behind it, so the
line it submitted was the two lines glued together: "go left" Enter "go right" Enter
became one turn "go leftgo right", which moved the arm right; nobody typed that line.
"""

from __future__ import annotations

from textual import events


def _type_at_once(app, text: str) -> None:
    """Queue every key at once, as the terminal driver does for one read of input."""
    for ch in text:
        if ch == "\r":
            app.post_message(events.Key("enter", "\r"))
        else:
            app.post_message(events.Key("space" if ch == " " else ch, ch))


async def test_two_lines_typed_at_once_are_never_glued_into_one(harness):
    async with harness() as h:
        _type_at_once(h.app, "go left\rgo right\r")
        await h.settle()
        await h.settle()
        said = [m.line for m in h.turns()]
        assert "go leftgo right" not in said, said
        assert said[0] == "go left", said
        prompt = h.app.query_one("#prompt")
        # the second line either ran as its own turn or waits in the prompt: never lost
        assert said[1:] == ["go right"] or (said[1:] == [] and prompt.value == "go right"), (said, prompt.value)


async def test_every_line_of_a_paste_runs_in_order(harness):
    """Seen in tmux: a paste of "go left", "slower", "thanks" ran "go left"; "slower" came
    back in the prompt and "thanks" was only in the history: lines typed while a turn
    runs now wait in order and run one by one, as they would in `chat --headless`."""
    async with harness() as h:
        _type_at_once(h.app, "go left\rslower\rthanks\rgo up\r")
        for _ in range(100):
            await h.settle()
            if len(h.turns()) >= 4:
                break
        assert [m.line for m in h.turns()] == ["go left", "slower", "thanks", "go up"]
        assert h.app.query_one("#prompt").value == ""
        assert not h.screen.busy


async def test_keys_typed_while_a_turn_is_thinking_are_kept_and_run_next(harness):
    """Seen in tmux: 'go right' typed while 'go up' was being worked on vanished (the
    prompt was disabled, its keys dropped) and its Enter sent an empty line. The prompt now
    stays open during a turn; the line runs when that turn is done."""
    import threading

    async with harness() as h:
        held, release = threading.Event(), threading.Event()
        handle = h.session.handle

        def slow_first(line):
            if not held.is_set():
                held.set()
                release.wait(30)
            return handle(line)

        h.session.handle = slow_first
        h.app.query_one("#prompt").value = "go up"
        await h.pilot.press("enter")
        for _ in range(500):
            if held.is_set():
                break
            await h.pilot.pause(0.01)
        assert held.is_set() and h.screen.busy
        await h.pilot.press(*("space" if c == " " else c for c in "go right"), "enter")
        await h.pilot.press("enter")  # an Enter on the empty prompt is not a line
        release.set()
        for _ in range(100):
            await h.settle()
            if len(h.turns()) >= 2 and not h.screen.busy:
                break
        from extract_chat.tui.messages import TurnStarted
        assert [m.line for m in h.messages if isinstance(m, TurnStarted)] == ["go up", "go right"]
        assert [m.line for m in h.turns()] == ["go up", "go right"]
