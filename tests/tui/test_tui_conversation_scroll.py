"""The conversation keeps the newest reply in view, also on the turn that first overflows."""

from __future__ import annotations

from extract_chat.tui.widgets.conversation import Conversation

REPLY = ("OK: keep further away from the cup. Closest approach to the cup's surface 14.7 cm -> 18.0 cm. Note: the "
         "start of the path, where the robot is now, stays 18.0 cm from the cup's surface. Executable, 2.7 s.")


async def test_the_reply_that_first_overflows_is_shown_to_its_last_line(harness):
    """Seen in tmux: the /run reply that first filled the log came in with the scrollbar,
    every turn rewrapped two columns narrower, and its last line stayed below the fold."""
    async with harness() as h:
        conv = h.app.query_one(Conversation)
        width = conv.scrollable_content_region.width
        overflowed = 0
        for i in range(40):
            conv.add("user" if i % 2 else "assistant", REPLY)
            await h.pilot.pause()
            await h.pilot.pause()
            assert conv.scrollable_content_region.width == width, f"turn {i} rewrapped the log"
            assert conv.scroll_y == conv.max_scroll_y, f"turn {i}: {conv.scroll_y} of {conv.max_scroll_y}"
            overflowed += conv.max_scroll_y > 0
            if overflowed >= 3:
                return
        raise AssertionError("the conversation never overflowed")


async def test_the_newest_reply_stays_in_view_when_the_terminal_shrinks(harness):
    """Seen in tmux: at 140x45 the log ended on the newest reply; after resizing to 80x24
    every turn rewrapped taller and the log stayed where it was, the newest reply below the
    fold (the person sees an old turn as the last thing said)."""
    async with harness() as h:
        conv = h.app.query_one(Conversation)
        for i in range(12):
            conv.add("user" if i % 2 else "assistant", REPLY)
        await h.pilot.pause()
        await h.pilot.pause()
        assert conv.max_scroll_y > 0 and conv.scroll_y == conv.max_scroll_y
        for size in [(80, 24), (60, 20), (140, 45)]:
            await h.pilot.resize_terminal(*size)
            for _ in range(5):
                await h.pilot.pause()
            assert conv.scroll_y == conv.max_scroll_y, (size, conv.scroll_y, conv.max_scroll_y)


async def test_a_log_scrolled_back_by_the_person_stays_where_they_left_it_on_resize(harness):
    async with harness() as h:
        conv = h.app.query_one(Conversation)
        for i in range(12):
            conv.add("user" if i % 2 else "assistant", REPLY)
        await h.pilot.pause()
        await h.pilot.pause()
        conv.scroll_home(animate=False)
        await h.pilot.pause()
        await h.pilot.resize_terminal(80, 24)
        for _ in range(5):
            await h.pilot.pause()
        assert conv.scroll_y == 0
