"""A colon ends a clause: "that's the wrong way: left 3 cm" is a complaint about the last
move, then the way wanted. Read as one clause, the complaint flipped "left" and the arm
moved RIGHT 3 cm (found by the amounts engineer)."""

from __future__ import annotations

import pytest

from tests.conftest import ids


@pytest.mark.parametrize(("line", "want"), [
    ("that's the wrong way: left 3 cm", ["y_cart_decrease"]),
    ("too high: go down a bit", ["z_cart_decrease"]),
    ("wrong direction: go right", ["y_cart_increase"]),
])
def test_the_words_after_a_colon_are_the_way_wanted(matcher, kitchen, line, want):
    assert ids(matcher.match(line, kitchen)) == want


def test_a_time_with_a_colon_is_not_a_clause_break():
    from extract_chat.language.polarity import _CLAUSE_BREAK

    assert not _CLAUSE_BREAK.search("at 12:30")
