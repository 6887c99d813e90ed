"""Follow-ups, answers and no-direction lines: a conversation, not a command line.

The session tests use the real model and the demo scene (cup, bowl, water jug, apple),
with wording of our own (not the dialogue dev set's lines)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.dialogue import followups
from extract_chat.dialogue.factory import build_session

ROOT = Path(__file__).resolve().parents[2]
NAMES = ["cup", "bowl", "water jug", "apple"]


@pytest.fixture
def session(tmp_path, monkeypatch, real_encoder):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return build_session(ROOT / "scenes" / "demo.json", templates_dir=tmp_path / "templates", robot="none",
                         encoder=real_encoder)


def _say(session, *lines):
    return [session.handle(line) for line in lines]


def _ids(reply):
    return [f["id"] for f in reply.turn["features"]] if reply.turn["decision"] == "applied" else []


def _positions(session):
    return session.current.trajectory.positions.copy()


# --- the words alone (no model) ---------------------------------------------------------

@pytest.mark.parametrize("line, word", [
    ("undo it please", "undo"), ("take it back", "undo"), ("revert the last change", "undo"),
    ("redo it", "redo"), ("begin again", "reset"), ("restore the original path", "reset"),
    ("back to the start", "reset"), ("go back", None), ("move back a bit", None), ("undo the cup", None),
])
def test_history_words(line, word):
    assert followups.history_word(line) == word


@pytest.mark.parametrize("line, ack", [
    ("cheers", True), ("much better, thanks", True), ("that looks right", True), ("all right", True),
    ("right", False), ("more to the right", False), ("good, now go up", False), ("up", False),
])
def test_acknowledgements(line, ack):
    assert followups.is_acknowledgement(line) is ack


@pytest.mark.parametrize("line, rest", [
    ("nope, forward", "forward"), ("I meant lower", "lower"), ("slow down instead", "slow down"),
    ("no closer to the cup", None), ("go up", None),
])
def test_replacement_text(line, rest):
    assert followups.replacement_text(line) == rest


@pytest.mark.parametrize("line, vague", [
    ("tweak the path a little", True), ("the height is wrong", True), ("the jug", True),
    ("change the path around the cup", True), ("go up", False), ("keep away from the cup", False),
    ("stop near the bowl", False),
])
def test_lines_that_name_a_change_but_no_direction(line, vague):
    assert followups.names_change_without_direction(line, NAMES) is vague


def test_distance_without_an_object():
    assert followups.distance_without_object("get nearer", NAMES) == -1
    assert followups.distance_without_object("keep your distance", NAMES) == 1
    assert followups.distance_without_object("get nearer to the apple", NAMES) == 0
    assert followups.distance_without_object("go down", NAMES) == 0
    assert followups.distance_without_object("stay closer to it", NAMES) == 0  # "it": language.references
    assert followups.distance_without_object("keep away from the red one", NAMES) == 0


# --- in a session, on the real model -----------------------------------------------------

def test_repeat_uses_the_new_words_intensity_and_says_what_it_repeats(session):
    first, small, large = _say(session, "raise the arm", "just a little more", "loads more")
    assert _ids(first) == _ids(small) == _ids(large) == ["z_cart_increase"]
    assert small.turn["kind"] == "followup" and small.turn["resolved_from"] == 0
    assert small.turn["features"][0]["intensity"] == pytest.approx(0.7)
    assert large.turn["features"][0]["intensity"] == pytest.approx(1.5)
    assert large.turn["resolved_from"] == 1
    assert "repeats: move up (turn 2)" in large.text and large.turn["explanation"] in large.text
    assert session.cursor == 3


def test_take_back_is_one_history_entry_at_half_weight(session):
    start = _positions(session)
    first = session.handle("keep clear of the bowl")
    full = _positions(session) - start
    back = session.handle("a tad less")
    assert _ids(back) == _ids(first) == ["obj_distance_increase:bowl"]
    assert back.turn["features"][0]["intensity"] == pytest.approx(0.5)
    assert session.cursor == 1
    half = _positions(session) - start
    assert 0 < np.abs(half).max() < np.abs(full).max()
    session.handle("/undo")
    assert session.cursor == 0
    np.testing.assert_allclose(_positions(session), start)


def test_the_other_way_replaces_the_change_with_its_opposite(session):
    start = _positions(session)
    _say(session, "shift to the right")
    moved = (_positions(session) - start)[-1, 1]
    reply = session.handle("nope, opposite direction")
    assert _ids(reply) == ["y_cart_decrease"] and session.cursor == 1
    np.testing.assert_allclose((_positions(session) - start)[-1, 1], -moved)


def test_same_for_another_object_keeps_the_template(session):
    _say(session, "go slower past the apple")
    reply = session.handle("likewise for the cup")
    assert _ids(reply) == ["obj_speed_decrease:cup"] and reply.turn["resolved_from"] == 0


def test_replace_and_undo_in_words(session):
    start = _positions(session)
    _say(session, "move forward")
    reply = session.handle("no, I meant backwards")
    assert _ids(reply) == ["x_cart_decrease"] and session.cursor == 1
    undo = session.handle("take it back")
    assert undo.turn["decision"] == "undo" and "Undone" in undo.text
    np.testing.assert_allclose(_positions(session), start)


@pytest.mark.parametrize("replacement, answer, want", [
    ("no, I meant sideways", "left", "y_cart_decrease"),   # which way?
    ("no, move closer", "the cup", "obj_distance_decrease:cup"),  # which object?
])
def test_a_replacement_that_needs_a_question_replaces_with_the_answer(session, replacement, answer, want):
    """The answer is the replacement: applied INSTEAD of the change in effect (one history
    step, what that change was applied to), never on top of it."""
    start = _positions(session)
    _say(session, "go up")
    question = session.handle(replacement)
    assert question.kind == "question" and session.cursor == 1
    reply = session.handle(answer)
    assert _ids(reply) == [want] and session.cursor == 1 and reply.turn["resolved_from"] == 0
    up = session.scene.frame.direction("up")
    assert np.median(((_positions(session) - start) @ up)[5:]) == pytest.approx(0.0, abs=0.03)  # the up is gone


def test_a_replacement_with_a_bare_number_asks_the_unit_and_replaces(session):
    start = _positions(session)
    _say(session, "go up 2 cm")
    assert session.handle("no, left 3").turn["reason"] == "amount_unit"
    reply = session.handle("cm")
    assert _ids(reply) == ["y_cart_decrease"] and session.cursor == 1
    moved = np.median((_positions(session) - start)[5:], axis=0)
    np.testing.assert_allclose(moved, [0.0, 0.03, 0.0], atol=1e-4)  # left 3 cm (frame: +y left), no up


def test_go_back_stays_a_motion(session):
    assert _ids(session.handle("go back")) == ["x_cart_decrease"]


def test_acknowledgement_moves_nothing(session):
    _say(session, "go up")
    before = _positions(session)
    reply = session.handle("cheers, that's spot on")
    assert reply.turn["decision"] == "info" and reply.turn["kind"] == "followup"
    np.testing.assert_allclose(_positions(session), before)


def test_a_follow_up_with_nothing_to_refer_to_asks(session):
    reply = session.handle("even more")
    assert reply.kind == "question" and session.cursor == 0


def test_no_direction_asks_and_never_moves(session):
    start = _positions(session)
    for line in ("nudge it", "alter the path near the water jug", "the cup"):
        reply = session.handle(line)
        assert reply.kind == "question", line
        assert reply.turn["reason"] == "no_direction"
        session.handle("cancel")
    np.testing.assert_allclose(_positions(session), start)


def test_right_answers_left_or_right(session):
    question = session.handle("shift it sideways")
    assert question.kind == "question" and "left" in question.text and "right" in question.text
    reply = session.handle("right")
    assert _ids(reply) == ["y_cart_increase"] and reply.turn["answer_to"] == 0
    assert "Shall I remember" not in reply.text  # the line named no direction: nothing to learn


def test_direction_word_answers_closer_or_further(session):
    session.handle("change the distance to the apple")
    reply = session.handle("nearer please")
    assert _ids(reply) == ["obj_distance_decrease:apple"] and reply.turn["kind"] == "answer"


def test_object_name_answers_which_object(session):
    question = session.handle("keep your distance")
    assert question.kind == "question" and question.turn["reason"] == "which_object"
    reply = session.handle("the jug")
    assert _ids(reply) == ["obj_distance_increase:water jug"]


def test_an_answer_fitting_no_option_is_a_new_correction_and_nothing_is_learned(session):
    session.handle("fix the height")
    reply = session.handle("speed it up")
    assert _ids(reply) == ["speed_increase"] and reply.turn["answer_to"] is None
    assert "Shall I remember" not in reply.text and not session.pending_question


def test_undo_after_a_follow_up_undoes_only_the_follow_up(session):
    _say(session, "go left")
    after_first = _positions(session)
    _say(session, "more")
    session.handle("undo that")
    np.testing.assert_allclose(_positions(session), after_first)
    again = session.handle("once more")
    assert again.turn["resolved_from"] == 0


def test_fresh_corrections_are_not_follow_ups(session):
    _say(session, "go up")
    reply = session.handle("further away from the cup")
    assert _ids(reply) == ["obj_distance_increase:cup"] and reply.turn["kind"] == "correction"
    assert session.cursor == 2


def test_headless_json_reply_carries_the_resolution(session):
    _say(session, "go down")
    out = session.handle("a bit more").to_json()
    json.dumps(out)
    assert out["turn_kind"] == "followup" and out["resolved_from"] == 0
    assert [f["id"] for f in out["features"]] == ["z_cart_decrease"]
    assert "repeats" in out["explanation"]


# --- recorded follow-ups are re-resolved in context ----------------------------------------

def test_replay_rematch_re_resolves_follow_ups_in_their_context(tmp_path, real_encoder, capsys):
    from extract_chat import cli
    from extract_chat.recording import read_session
    from extract_chat.recording.replay import rematch_log
    from tests.conftest import record_demo_session

    lines = ["steer clear of the bowl", "a bit more", "too much", "no, I meant the apple", "the opposite"]
    _, path, templates = record_demo_session(tmp_path, real_encoder, lines)
    log = read_session(path)
    assert [t["kind"] for t in log.turns] == ["correction"] + ["followup"] * 4
    assert log.turns[3]["features"][0]["id"] == "obj_distance_increase:apple"
    assert log.turns[4]["resolved_from"] == 3
    from extract_chat.features.templates import load_pack
    from extract_chat.language.matcher import Matcher

    report = rematch_log(log, Matcher(real_encoder, load_pack("manipulation", templates)))
    by_utterance = {r.turn["utterance"]: r for r in report.rematches}
    assert set(by_utterance) == set(lines)
    assert by_utterance["a bit more"].new.features == ("obj_distance_increase:bowl",)  # alone: out of scope
    assert by_utterance["the opposite"].new.features == ("obj_distance_decrease:apple",)
    assert not report.changed
    assert cli.main(["replay", str(path), "--rematch", "--templates", str(templates)]) == 0


def test_correct_chains_follow_ups_like_the_chat(session, capsys):
    from extract_chat import cli

    lines = ["go up", "more", "too much", "no, left", "the opposite"]
    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [t.get("kind", "correction") for t in out["turns"]] == ["correction"] + ["followup"] * 4
    assert [t["features"][0]["id"] for t in out["turns"]] == [
        "z_cart_increase", "z_cart_increase", "z_cart_increase", "y_cart_decrease", "y_cart_increase"]
    assert out["turns"][1]["resolved_from"] == 0 and "repeats" in out["turns"][1]["explanation"]
    _say(session, *lines)
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], _positions(session), atol=1e-9)


UNDO_AND_ACK = ["go up", "undo", "left", "ok", "thanks", "more", "undo", "redo", "start over", "undo", "go down"]
"""Chained lines that move in the history or acknowledge (each stopped `correct` with exit 3)."""


def test_correct_undoes_redoes_resets_and_acknowledges_like_the_chat(session, capsys):
    from extract_chat import cli

    demo = str(ROOT / "scenes" / "demo.json")
    assert cli.main(["correct", demo, *UNDO_AND_ACK, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["stopped_at"] is None
    assert [t.get("action") for t in out["turns"]] == [
        None, "undo", None, "ack", "ack", "apply", "undo", "redo", "reset", "undo", None]
    assert [t["applied"] for t in out["turns"]] == [True, True, True, False, False, True, True, True, True, True, True]
    assert out["turns"][1]["effect"].startswith("undone: up") and out["turns"][1]["resolved_from"] == 0
    assert out["turns"][5]["resolved_from"] == 2  # "more" repeats "left": the rise was undone
    assert out["turns"][9]["effect"] == "undone: the reset to the initial trajectory"
    _say(session, *UNDO_AND_ACK)
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], _positions(session), atol=1e-9)


def test_a_line_that_changes_nothing_is_no_step_to_undo_in_correct_either(session, capsys):
    """The chat refuses such a line and records no step; `correct` kept it as one, so the
    "undo" after it undid nothing and "go up" stayed."""
    from extract_chat import cli

    lines = ["go up", "keep at least 1 mm from the cup", "undo", "left"]
    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["turns"][1]["notes"][-1].startswith("the motion did not change")
    assert out["turns"][2]["effect"].startswith("undone: up")
    replies = _say(session, *lines)
    assert replies[1].turn["decision"] == "refused"
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], _positions(session), atol=1e-9)


def test_correct_each_chains_undo_as_correct_does(capsys, real_encoder):
    from extract_chat import cli

    demo = str(ROOT / "scenes" / "demo.json")
    lines = ["go up", "undo", "left", "thanks"]
    assert cli.main(["correct", demo, *lines, "--robot", "none", "--json"]) == 0
    alone = json.loads(capsys.readouterr().out)
    say = [arg for line in lines for arg in ("--say", line)]
    assert cli.main(["correct", "--each", demo, *say, "--robot", "none"]) == 0
    (line,) = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert line["status"] == 0 and line["result"] == alone


@pytest.mark.parametrize("lines, stopped_at, question", [
    (["undo"], 0, "Nothing to undo: this is the initial trajectory."),
    (["go up", "undo", "undo"], 2, "Nothing to undo: this is the initial trajectory."),
    (["go up", "redo"], 1, "Nothing to redo."),
    (["too much"], 0, "I can't tell what you mean: there is no change to take back yet."),
    (["go up", "start over", "more"], 2, "I can't tell what you mean: there is no change to repeat yet."),
])
def test_correct_stops_with_exit_3_where_the_chat_cannot_do_it(capsys, real_encoder, lines, stopped_at, question):
    """Nothing to undo or redo cannot be done; "too much" as the first line is read as the
    chat reads it (it applied 'move slower', its best embedding match, instead)."""
    from extract_chat import cli

    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--robot", "none", "--json"]) == 3
    out = json.loads(capsys.readouterr().out)
    assert out["stopped_at"] == stopped_at and out["turns"][-1]["applied"] is False
    assert out["turns"][-1]["question"].startswith(question)


def test_correct_text_output_says_what_undo_and_thanks_did(capsys, real_encoder):
    from extract_chat import cli

    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), "go up", "undo", "thanks", "--robot", "none"]) == 0
    text = capsys.readouterr().out
    assert "> undo\n  - undone: up " in text and "> thanks\n  - nothing to change" in text


@pytest.mark.parametrize("line, reason", [("nudge it a bit", "no_direction"), ("get nearer", "which_object")])
def test_match_and_correct_ask_instead_of_moving_without_a_direction(line, reason, capsys):
    from extract_chat import cli

    demo = str(ROOT / "scenes" / "demo.json")
    assert cli.main(["match", "--json", "--scene", demo, line]) == 3
    printed = json.loads(capsys.readouterr().out)
    assert printed["reason"] == reason and printed["features"] == []
    assert cli.main(["correct", demo, "go up", line, "--robot", "none", "--json"]) == 3
    out = json.loads(capsys.readouterr().out)
    assert out["stopped_at"] == 1 and out["turns"][1]["applied"] is False


def test_an_amount_that_gives_the_way_is_not_a_line_without_direction():
    assert not followups.names_change_without_direction("half the speed", NAMES)
    assert not followups.names_change_without_direction("twice the speed", NAMES)
    assert followups.names_change_without_direction("change the speed", NAMES)


def test_move_it_names_no_way_unless_it_is_the_hurry_idiom():
    """"move it" alone used to be the idiom "move it!" (faster); a new user who types it next
    says which way ("move it" / "up" went faster AND up), so it asks unless the words are a
    hurry ("come on, move it")."""
    assert followups.names_change_without_direction("move it a bit", NAMES)
    assert followups.names_change_without_direction("move it", NAMES)
    assert not followups.names_change_without_direction("come on, move it", NAMES)
