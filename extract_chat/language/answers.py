"""The words a person answers a question with: yes, no, cancel, and picking an option.

One list for everyone who reads an answer: the chat (a clarifying question, an offer to
learn a phrase) and curation (was a question answered with "no"?), so a word that means
"no" in the chat is read as "no" when the session is reviewed later.
"""

from __future__ import annotations

import re

YES = frozenset({"yes", "y", "yeah", "yep", "sure", "ok", "okay", "correct", "right", "please", "yes please",
                 "do it"})
NO = frozenset({"no", "n", "nope", "none", "neither", "none of them", "no thanks", "wrong", "not that"})
CANCEL = frozenset({"cancel", "never mind", "nevermind", "forget it", "stop", "skip"})
ORDINALS = {"first": 1, "second": 2, "third": 3, "1st": 1, "2nd": 2, "3rd": 3, "one": 1, "two": 2, "three": 3}

ANSWER_PUNCTUATION = " .!?"
"""Stripped from both ends of an answer before it is read ("no." and "yes!" count)."""


def answer_word(text: str, strip: str = ANSWER_PUNCTUATION) -> str:
    """The answer as a bare lower-case phrase, for looking up in the word lists."""
    return str(text).lower().strip(strip)


def is_yes(text: str) -> bool:
    return answer_word(text) in YES


def is_no(text: str) -> bool:
    return answer_word(text) in NO


def is_cancel(text: str) -> bool:
    return answer_word(text) in CANCEL


def option_number(word: str, n: int) -> int | None:
    """Which of n numbered options a bare answer picks ("2", "the second", "option 3"), if any.

    `word` is already an `answer_word`; the result is 1-based."""
    word = re.sub(r"^(?:option|number|the)\s+", "", word)
    word = re.sub(r"\s+(?:one|option)$", "", word) if word not in ORDINALS else word
    if word.isdigit() and 1 <= int(word) <= n:
        return int(word)
    value = ORDINALS.get(word)
    return value if value is not None and value <= n else None
