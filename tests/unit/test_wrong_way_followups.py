"""'That's backwards' rejects the last change; 'I wanted ...' after it says what replaces it.
Wordings of my own, in no data file; a real session with the real model."""

from __future__ import annotations


def test_thats_backwards_is_the_other_way(new_session):
    s = new_session()
    s.handle("go left")
    r = s.handle("that's backwards")
    assert r.kind == "applied" and "move right instead of move left" in r.text, r.text


def test_what_was_wanted_replaces_the_change(new_session):
    s = new_session()
    s.handle("go up")
    r = s.handle("that's the wrong way, I wanted closer to the cup")
    assert "replaces move up" in r.text and "get closer to the cup" in r.text and "move down" not in r.text, r.text


def test_the_wrong_way_and_a_new_change_still_does_both(new_session):
    s = new_session()
    s.handle("go left")
    r = s.handle("wrong way, and slower")
    assert "move right instead of move left" in r.text and "slower" in r.text, r.text


def test_backwards_alone_is_a_direction(new_session):
    s = new_session()
    s.handle("go up")
    r = s.handle("go backwards")
    assert r.kind == "applied" and "move back" in r.text, r.text
