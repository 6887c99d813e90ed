"""A yes said in more words answers the question it was asked to; it is never read as a new
correction ("go ahead" after an offer moved the arm FORWARD; "ok do that" dropped the offer with
"Good. Tell me if anything else should change", as if it had been done). Wordings of my own."""

from __future__ import annotations

import pytest

from extract_chat.language.answers import is_yes


@pytest.mark.parametrize("text", ["ok do that", "yes please, go ahead", "go ahead", "sure thing", "please do",
                                  "go for it!", "alright then", "yep, do it"])
def test_a_yes_in_more_words(text):
    assert is_yes(text)


@pytest.mark.parametrize("text", ["no thanks", "go ahead and move left", "yes, go up", "nope", "go up"])
def test_not_a_bare_yes(text):
    assert not is_yes(text)


@pytest.mark.parametrize("answer", ["ok do that", "yes please, go ahead", "go ahead"])
def test_an_offer_answered_in_more_words_applies_the_offer(new_session, answer):
    s = new_session()
    r = s.handle("go up and pause")
    assert r.kind == "question", r.text
    r = s.handle(answer)
    assert r.kind == "applied" and "move up" in r.text and "forward" not in r.text.lower(), r.text


def test_go_ahead_to_which_way_asks_which(new_session):
    s = new_session()
    s.handle("move it a bit")
    r = s.handle("go ahead")
    assert r.kind == "question" and "which" in r.text.lower(), r.text
