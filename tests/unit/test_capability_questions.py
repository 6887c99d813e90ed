"""A new user's first line is often "what can you do?": it gets the list of what the
assistant can change (for this scene and task), not "That's not something I can do"."""

from __future__ import annotations

from pathlib import Path

import pytest

from extract_chat.dialogue.capability_questions import asks_what_it_can_do

ROOT = Path(__file__).resolve().parents[2]

ASKS = ["what can you do?", "What can I say here?", "hey, what can I say?", "what are my options",
        "how does this work", "how do I use this?", "help me", "I'm lost", "what do you understand?",
        "what commands are there", "so what else can you do", "what can I tell you"]
CORRECTIONS = ["help me move it left", "what can you do about the speed, it's too slow", "how about lower",
               "can you go higher", "what if it went further from the cup", "do you know how to go slower?",
               "it does not work, too close to the cup"]


@pytest.mark.parametrize("line", ASKS)
def test_questions_about_the_assistant_are_caught(line):
    assert asks_what_it_can_do(line)


@pytest.mark.parametrize("line", CORRECTIONS)
def test_corrections_that_ask_are_left_to_the_matcher(line):
    assert not asks_what_it_can_do(line)


def test_the_chat_answers_with_what_this_scene_can_change(new_session):
    session = new_session()
    before = session.current
    reply = session.handle("what can you do?")
    assert reply.kind == "info" and reply.text.startswith("I can change how the arm moves")
    assert "the water jug" in reply.text and "/help" in reply.text and "not something" not in reply.text
    assert session.current is before
    assert session.handle("help me move it left").kind == "applied"


def test_the_feeding_answer_offers_only_amounts_its_pack_takes(new_session):
    session = new_session("feeding.json")
    reply = session.handle("what can you do?")
    assert reply.kind == "info" and "scoop less food" in reply.text and "twice as fast" in reply.text
    assert "cm lower" not in reply.text and "at least" not in reply.text


def test_on_a_latte_file_every_amount_it_offers_is_one_the_scene_takes(new_session):
    """Seen in the QA pass on latte_rule.json (normalised units): the answer offered '5 cm
    lower' and 'at least 20 cm from the rule', and '5 cm' is then refused there."""
    latte = ROOT / "extract_chat" / "data" / "amounts" / "latte_rule.json"
    reply = new_session(latte).handle("what can you do?")
    assert reply.kind == "info" and " cm" not in reply.text, reply.text
    for example in ("0.1 lower", "at least 0.2 from the rule", "twice as fast"):
        assert f"'{example}'" in reply.text, reply.text
        done = new_session(latte).handle(example)  # each on the scene as it was offered
        assert done.kind == "applied", (example, done.text)


@pytest.mark.parametrize("line", ["/help", "", "1", "no"])
def test_the_feeding_chat_suggests_lines_the_feeding_task_takes(new_session, line):
    """Seen in the QA pass: on the feeding scene /help, an empty line, a stray '1' or 'no'
    said "e.g. 'go a bit lower'" / "'stay further away from the cup'": no cup there, and
    'go a bit lower' was asked about (feed slower? faster?)."""
    reply = new_session("feeding.json").handle(line)
    assert "a bit lower" not in reply.text and "cup" not in reply.text, reply.text
    assert "'a bit slower please'" in reply.text, reply.text


def test_the_demo_chat_keeps_its_examples(new_session):
    reply = new_session().handle("/help")
    assert reply.text.startswith("Type a correction in plain words ('stay further away from the cup', 'go a bit lower')")
