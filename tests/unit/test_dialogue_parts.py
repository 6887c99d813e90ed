"""The dialogue's parts without the model: every command runs, one answer word list."""

from __future__ import annotations

import pytest

from extract_chat.dialogue import commands, questions
from extract_chat.language.answers import CANCEL, NO, YES, is_no, option_number
from extract_chat.language.matcher import MatchResult


def test_every_command_in_help_has_a_handler():
    assert set(commands.SPECS) == set(commands.HANDLERS)


def _open_question(n_options: int) -> questions.Clarify:
    return questions.Clarify("shift it", MatchResult("shift it", (), ()), (object(),) * n_options, 0)


@pytest.mark.parametrize("word", sorted(NO))
def test_a_no_word_asks_for_other_words_in_the_chat_and_counts_as_no_in_curation(word):
    assert questions.read_clarify_answer(_open_question(3), word + ".").kind == "no"
    assert is_no(word.upper() + "!")


@pytest.mark.parametrize("word", sorted(CANCEL))
def test_a_cancel_word_cancels(word):
    assert questions.read_clarify_answer(_open_question(3), word).kind == "cancel"


@pytest.mark.parametrize("word, n, expected", [
    ("2", 3, 2), ("the second", 3, 2), ("option 3", 3, 3), ("3rd", 2, None), ("4", 3, None), ("one", 2, 1),
])
def test_option_numbers(word, n, expected):
    assert option_number(word, n) == expected


def test_yes_and_no_do_not_overlap():
    assert not (YES & NO) and not (YES & CANCEL) and not (NO & CANCEL)
