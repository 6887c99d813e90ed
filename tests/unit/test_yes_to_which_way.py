"""A bare "yes" to our own "which way?" / "which object?" question moves nothing.

Seen in the QA pass (demo scene): "adjust it" asked "Which way? Did you mean 1) move down,
2) move up, 3) move right?", the person said "yes", and the arm was moved down: option 1,
on a coin toss, since those questions list no best guess. The matcher's own
"did you mean 1) ..." keeps yes = its first (best) option (test_dialogue)."""

from __future__ import annotations

import pytest


@pytest.mark.parametrize("line", ["adjust it", "move closer", "change the distance to the bowl"])
@pytest.mark.parametrize("yes", ["yes", "yeah", "ok"])
def test_yes_to_which_way_or_which_object_asks_again_and_moves_nothing(new_session, line, yes):
    s = new_session()
    asked = s.handle(line)
    assert asked.kind == "question", asked.text
    before = s.current
    again = s.handle(yes)
    assert again.kind == "question", again.text
    assert s.current is before and s.cursor == 0
    assert "Yes to which one?" in again.text and asked.text in again.text
    chosen = s.handle("2")  # the question is still open: its numbers still answer it
    assert chosen.kind == "applied", chosen.text
    assert chosen.turn["answer_to"] == 0
