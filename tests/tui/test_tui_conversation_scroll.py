"""The conversation keeps the newest reply in view, also on the turn that first overflows."""

from __future__ import annotations

from extract_chat.tui.widgets.conversation import Conversation

REPLY = ("OK: keep further away from the cup. Closest approach to the cup 18.7 cm -> 22.0 cm. Note: the "
         "start of the path, where the robot is now, stays 22.0 cm from the cup. Executable, 2.7 s.")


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
