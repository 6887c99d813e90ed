"""The dialogue engine with the real model: chains, undo, questions, learning, refusals."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.dialogue.factory import build_session
from extract_chat.errors import InfeasibleTrajectory

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def templates(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return tmp_path / "templates"


@pytest.fixture
def session(templates, real_encoder):
    return build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="none", encoder=real_encoder)


def _z(s):
    return s.current.trajectory.positions[-1, 2]


def test_corrections_chain_on_the_current_trajectory(session):
    z0 = _z(session)
    assert session.handle("go lower").kind == "applied"
    assert session.handle("go lower").kind == "applied"
    assert _z(session) == pytest.approx(z0 - 0.14)
    assert session.cursor == 2


@pytest.mark.parametrize(
    "lines, cursor, dz",
    [
        (["go lower", "/undo"], 0, 0.0),
        (["go lower", "undo", "redo"], 1, -0.07),
        (["go lower", "move up", "/reset"], 3, 0.0),
        (["go lower", "move up", "/reset", "/undo"], 2, 0.0),
        (["go lower", "/undo", "move up"], 1, 0.07),
    ],
)
def test_undo_redo_reset_walk_the_history(session, lines, cursor, dz):
    z0 = _z(session)
    for line in lines:
        session.handle(line)
    assert session.cursor == cursor
    assert _z(session) == pytest.approx(z0 + dz)


def test_undo_with_nothing_to_undo_is_an_error_reply(session):
    reply = session.handle("/undo")
    assert reply.kind == "error" and "Nothing to undo" in reply.text


def test_undoing_a_reset_says_what_it_undid(session):
    """Was 'Undone: initial.' / 'Redone: initial.' (the reset step's internal label);
    now the words `correct` uses for the same step."""
    for line in ("go lower", "/reset"):
        session.handle(line)
    undo = session.handle("/undo")
    assert undo.text == "Undone: the reset to the initial trajectory.", undo.text
    redo = session.handle("/redo")
    assert redo.text == "Redone: the reset to the initial trajectory.", redo.text
    assert session.handle("/undo").kind == "applied" and session.handle("/undo").text == "Undone: down 7.0 cm."


@pytest.mark.parametrize("needle, expected", [
    ("bowl", {"obj_distance_decrease", "obj_distance_increase", "obj_speed_increase", "obj_speed_decrease"}),
    ("'water jug'", {"obj_distance_decrease", "obj_distance_increase", "obj_speed_increase", "obj_speed_decrease"}),
    ("higher", {"z_cart_increase"}),
    ("faster", {"speed_increase", "obj_speed_increase"}),
    ("z_cart", {"z_cart_increase", "z_cart_decrease"}),
])
def test_features_filter_finds_an_object_or_a_word_of_the_phrases(session, needle, expected):
    """'/features bowl' answered 'no feature matches' (only ids were searched)."""
    reply = session.handle(f"/features {needle}")
    listed = {line.split(" ", 1)[0].rstrip(":") for line in reply.text.splitlines()}
    assert listed == expected, reply.text


def test_features_filter_that_fits_nothing_says_what_to_give(session):
    reply = session.handle("/features zzz")
    assert reply.text.startswith("no feature matches 'zzz'") and "object" in reply.text


def test_load_switches_to_the_scenes_task_pack_and_back(session):
    """/load of the feeding scene kept the manipulation pack ('smaller bites' was asked
    about), and /load of the demo from a feeding chat kept the feeding pack."""
    reply = session.handle(f"/load {ROOT / 'scenes' / 'feeding.json'}")
    assert "Task: feeding" in reply.text and session.task == "feeding"
    assert session.matcher.pack.name == "feeding"
    bite = session.handle("smaller bites")
    assert bite.kind == "applied", bite.text
    reply = session.handle(f"/load {ROOT / 'scenes' / 'demo.json'} --force")
    assert "Task: manipulation" in reply.text and session.matcher.pack.name == "manipulation"
    assert session.handle("go lower").kind == "applied"
    assert session.handle(f"/load {ROOT / 'scenes' / 'demo.json'} --force").text.count("Task:") == 0


def test_a_plain_number_answers_the_normalised_units_question(templates, real_encoder):
    """On a LaTTe file 'go up 5 cm' asks for a plain number; the answer '0.1' was read as a
    new line and refused ('not something I can do'). Now it completes 'go up 0.1'."""
    s = build_session(ROOT / "extract_chat" / "data" / "refs" / "latte_two_boxes.json", templates_dir=templates,
                      robot="none", encoder=real_encoder)
    z0 = s.current.trajectory.positions[-1, 2]
    q = s.handle("go up 5 cm")
    assert q.kind == "question" and "plain number" in q.text
    a = s.handle("0.1")
    assert a.kind == "applied", a.text
    assert a.turn["answer_to"] == q.turn["index"]
    assert s.current.trajectory.positions[-1, 2] - z0 == pytest.approx(0.1)
    s.handle("move 2 inches to the left")
    other = s.handle("go down")  # not a number: a new line, the question is dropped
    assert other.kind == "applied" and s.current.trajectory.positions[-1, 2] - z0 == pytest.approx(0.1 - 0.07)


def test_a_number_or_no_with_no_question_open_says_so_and_changes_nothing(session):
    """Both used to be refused with 'That's not something I can do to the motion' and the
    whole feature list."""
    one = session.handle("1")
    assert one.text.startswith("There is no open question for '1' to answer"), one.text
    assert session.handle("no").text.startswith("There is no change to say no to")
    session.handle("go lower")
    before = session.current
    no = session.handle("no")
    assert no.kind == "question" and "'down 7.0 cm'" in no.text and "'undo'" in no.text, no.text
    assert session.current is before and no.turn["kind"] == "followup" and not no.turn["candidates"]
    assert session.handle("no, left").kind == "applied"  # the way it suggests still replaces


def test_after_a_robot_switch_undo_and_redo_land_on_plans_for_the_new_robot(templates, real_encoder, tmp_path):
    """/robot re-planned only the current step: 'go up', '/robot ur5', '/undo' landed on the
    xArm6's plan, so /run refused it (joint names differ) and /export x.csv wrote xArm6 joints."""
    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    s.handle("go up")
    s.handle("/robot ur5")
    assert {snap.plan.robot_name for snap in s.history} == {"ur5"}
    assert s.handle("/undo").kind == "applied" and s.current.plan.robot_name == "ur5"
    s.handle(f"/export {tmp_path / 'joints.csv'}")
    assert (tmp_path / "joints.csv").read_text().splitlines()[0].split(",")[1] == "shoulder_pan_joint"
    assert s.handle("/redo").kind == "applied" and s.current.plan.robot_name == "ur5"
    s.handle("/robot none")
    assert all(snap.plan is None for snap in s.history)


def test_low_confidence_asks_and_applies_nothing(session):
    before = session.current
    reply = session.handle("shift it over a little")
    assert reply.kind == "question" and "Did you mean 1)" in reply.text
    assert session.current is before


@pytest.mark.parametrize("answer", ["1", "first"])
def test_a_question_answered_by_number_applies_the_first_option(session, answer):
    session.handle("shift it over a little")
    option = session._pending.options[0]
    reply = session.handle(answer)
    assert reply.kind == "applied" and session.cursor == 1
    assert reply.turn["features"][0]["id"] == option.id


def test_yes_to_the_matchers_own_question_takes_its_best_guess(session):
    """The matcher's "did you mean 1) ..." lists its best guess first; yes takes it. (Our
    own "which way?", asked for "shift it over a little", has none: test_yes_to_which_way.)"""
    assert session.handle("mind the cup").kind == "question"
    option = session._pending.options[0]
    reply = session.handle("yes")
    assert reply.kind == "applied" and reply.turn["features"][0]["id"] == option.id


def test_no_then_rephrase_applies_and_offers_to_learn_the_first_words(session):
    session.handle("shift it over a little")
    assert session.handle("no").kind == "question"
    reply = session.handle("move up")
    assert reply.kind == "applied" and "remember 'shift it over a little'" in reply.text
    assert reply.turn["answer_to"] == 0


def test_out_of_scope_never_moves_the_robot(session):
    reply = session.handle("bring me a coffee")
    assert reply.kind == "refused" and "I can change how the arm moves" in reply.text
    assert session.cursor == 0


def test_cancel_leaves_the_trajectory(session):
    session.handle("shift it over a little")
    assert session.handle("cancel").kind == "info"
    assert session.cursor == 0 and not session.pending_question


def test_a_learned_phrase_persists_and_is_used_next_turn(session, templates, real_encoder):
    assert session.handle("mind the cup").kind == "question"
    assert session._pending.options[0].id == "obj_distance_increase:cup"
    reply = session.handle("1")
    assert reply.kind == "applied"
    learned = session.handle("yes")
    assert learned.kind == "info" and "Learned" in learned.text, learned.text
    assert "mind the {obj}" in (templates / "manipulation.toml").read_text()
    fresh = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="none", encoder=real_encoder)
    again = fresh.handle("mind the bowl")
    assert again.kind == "applied" and again.turn["features"][0]["id"] == "obj_distance_increase:bowl"


def test_object_names_become_placeholders_when_learning(session, templates):
    reply = session.handle("/add obj_distance_increase give the Water Jug a wide berth")
    assert reply.kind == "info", reply.text
    assert "give the {obj} a wide berth" in (templates / "manipulation.toml").read_text()
    assert session.handle("give the bowl a wide berth").turn["features"][0]["id"] == "obj_distance_increase:bowl"
    assert session.handle("/forget obj_distance_increase give the {obj} a wide berth").kind == "info"
    assert "wide berth" not in (templates / "manipulation.toml").read_text()


def test_a_phrase_that_sits_closer_to_another_feature_is_refused(session, templates):
    reply = session.handle("/add z_cart_increase move down")
    assert reply.kind == "refused" and "z_cart_decrease" in reply.text
    assert "learned = [" not in (templates / "manipulation.toml").read_text()


def test_read_only_templates_are_a_clear_message_and_the_session_goes_on(session, monkeypatch):
    from extract_chat.dialogue import learning
    from extract_chat.errors import TemplateError

    def refuse(*args, **kwargs):
        raise TemplateError("cannot write templates/manipulation.toml (Read-only file system)")

    monkeypatch.setattr(learning, "add_phrase", refuse)
    reply = session.handle("/add z_cart_increase raise the whole thing")
    assert reply.kind == "error" and "Read-only" in reply.text
    assert session.handle("go lower").kind == "applied"


def test_robot_rejection_keeps_the_previous_trajectory(templates, real_encoder):
    calls = []

    def planner(robot, scene, trajectory, rate_hz):
        calls.append(trajectory)
        if trajectory is not scene.trajectory:
            raise InfeasibleTrajectory(12, "below the table (z = -0.01 m)")
        return None

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="none", encoder=real_encoder)
    s.robot, s._planner = object(), planner
    before = s.current
    reply = s.handle("go lower")
    assert reply.kind == "refused" and "waypoint 12" in reply.text and "kept the previous" in reply.text
    assert s.current is before and s.cursor == 0


def test_real_robot_refuses_a_path_driven_into_the_table(templates, real_encoder):
    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    assert s.current.plan is not None
    for _ in range(4):
        reply = s.handle("move 10 cm lower")
        if reply.kind in ("refused", "question"):  # a question: only part of it is feasible, offered (issue 15)
            break
    assert reply.kind in ("refused", "question") and "waypoint" in reply.text
    assert np.all(s.current.trajectory.positions[:, 2] > 0.02)


@pytest.mark.parametrize(
    "line, kind",
    [("", "error"), ("   ", "error"), ("x" * 1200, "error"), ("go\x00 lower\x1b", "applied"),
     ("/add", "error"), ("/frobnicate", "error"), ("/export", "error")],
)
def test_bad_input_in_the_dialogue(session, line, kind):
    reply = session.handle(line)
    assert reply.kind == kind, reply.text
    assert session.handle("go lower").kind == "applied"  # the session goes on


def test_load_says_at_once_when_the_kept_robot_cannot_run_the_new_scene(templates, real_encoder, tmp_path):
    """A LaTTe file (normalised units) loaded with the xArm6 kept: the reply says it is not
    executable and how to go on, instead of 'Loaded' and a refusal only at /run."""
    from extract_chat.cli import main

    s = build_session(ROOT / "scenes" / "demo.json", templates_dir=templates, robot="xarm6", encoder=real_encoder)
    latte = tmp_path / "latte.jsonl"
    assert main(["dataset", "generate", "--n", "1", "--seed", "0", "-o", str(latte)]) == 0
    reply = s.handle(f"/load {latte}")
    assert reply.text.startswith(f"Loaded {latte}: ")
    assert s.current.problem and f"not executable: {s.current.problem}" in reply.text
    assert "/robot none" in reply.text
    back = s.handle(f"/load {ROOT / 'scenes' / 'demo.json'}")
    assert s.current.problem is None and "not executable" not in back.text


def test_load_keeps_changes_no_export_wrote(session, tmp_path):
    """Seen in the QA pass: 'go up', '/load scenes/feeding.json', 'undo' said "Nothing to
    undo": the corrected trajectory was dropped without a word. /load now keeps it and says
    how to write it (or --force); after an /export, or with nothing changed, it just loads."""
    feeding = ROOT / "scenes" / "feeding.json"
    assert session.handle(f"/load {feeding}").kind == "info"  # nothing changed yet: loads
    assert session.handle(f"/load {ROOT / 'scenes' / 'demo.json'}").kind == "info"
    session.handle("go up")
    kept = session.current
    refused = session.handle(f"/load {feeding}")
    assert refused.kind == "error" and "/export FILE" in refused.text and "--force" in refused.text, refused.text
    assert session.current is kept and session.scene.name == "kitchen table"
    missing = session.handle(f"/load {tmp_path / 'nope.json'}")  # a bad file says what is wrong first
    assert missing.kind == "error" and "does not exist" in missing.text
    assert session.handle(f"/export {tmp_path / 'mine.json'}").kind == "info"
    assert session.handle(f"/load {feeding}").kind == "info" and session.task == "feeding"
    session.handle("smaller bites")
    assert session.handle(f"/load {ROOT / 'scenes' / 'demo.json'} --force").kind == "info"
    assert session.task == "manipulation" and session.cursor == 0
