"""Round 4 of issue 15: follow-ups with amounts in every form, and caps and refusals that
say what really stopped them, with the value.

Real model, real demo scene; the robot stage (xArm6: Pinocchio + Ruckig) where a cap or a
refusal comes from it. Wording of our own, not the amounts dev set's lines."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from extract_chat.deformation.distance import path_distance
from extract_chat.dialogue.factory import build_session
from extract_chat.language.intensity import parse_modifiers

ROOT = Path(__file__).resolve().parents[2]
LEFT, UP = 1, 2  # demo frame: y left, z up


def _session(tmp_path, monkeypatch, encoder, robot, scene=ROOT / "scenes" / "demo.json"):
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    if not (tmp_path / "templates").exists():
        shutil.copytree(ROOT / "templates", tmp_path / "templates")
    return build_session(scene, templates_dir=tmp_path / "templates", robot=robot, encoder=encoder)


@pytest.fixture
def plain(tmp_path, monkeypatch, real_encoder):
    return _session(tmp_path, monkeypatch, real_encoder, "none")


@pytest.fixture
def xarm(tmp_path, monkeypatch, real_encoder):
    return _session(tmp_path, monkeypatch, real_encoder, "xarm6")


def _end(session):
    return session.current.trajectory.positions[-1].copy()


def _after(session, *lines):
    """The shift of the path's end over the last line, and the last reply."""
    for line in lines[:-1]:
        session.handle(line)
    before = _end(session)
    reply = session.handle(lines[-1])
    return _end(session) - before, reply


# --- repeats keep the amount of the change they repeat -----------------------------------

@pytest.mark.parametrize("line, part", [("once again", 1.0), ("do the same again", 1.0), ("a touch more", 0.5),
                                        ("loads more", 1.5)])
def test_a_repeat_without_an_amount_repeats_the_amount_of_the_change(plain, line, part):
    shift, reply = _after(plain, "raise it by 3 cm", line)
    assert reply.kind == "applied" and reply.turn["kind"] == "followup", reply.text
    assert shift[UP] == pytest.approx(0.03 * part, abs=1e-3)  # not the plain step (7 cm)


def test_a_repeat_of_a_compound_repeats_each_part_by_its_own_amount(plain):
    shift, reply = _after(plain, "go up 1 cm and 4 cm to the left", "do it once more")
    assert shift[UP] == pytest.approx(0.01, abs=1e-3) and shift[LEFT] == pytest.approx(0.04, abs=1e-3)
    assert "move up by 1 cm then move left by 4 cm" in reply.text


@pytest.mark.parametrize("line, amount", [("3 cm more of that", 0.03), ("repeat that with 1 cm", 0.01),
                                          ("again but just 2 cm", 0.02), ("same thing, 1 cm", 0.01),
                                          ("another centimetre", 0.01), ("another inch of the same", 0.0254)])
def test_fillers_around_a_follow_up_amount(plain, line, amount):
    shift, reply = _after(plain, "lift it 2 cm", line)
    assert reply.kind == "applied" and reply.turn["resolved_from"] == 0, reply.text
    assert shift[UP] == pytest.approx(amount, abs=1e-3)


def test_another_before_a_unit_is_one_of_it():
    assert parse_modifiers("another inch").amount_m == pytest.approx(0.0254)
    assert parse_modifiers("another 2 cm").amount_m == pytest.approx(0.02)


# --- k times the change, and the amount set instead ----------------------------------------

def test_double_that_replaces_the_change_by_twice_it_in_one_step(plain):
    start = _end(plain)
    plain.handle("move it 2 cm to the left")
    reply = plain.handle("make it double")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[LEFT] == pytest.approx(0.04, abs=1e-3)


def test_half_as_much_again_adds_half_on_top(plain):
    shift, reply = _after(plain, "lower it 4 cm", "and half as much again")
    assert reply.kind == "applied" and plain.cursor == 2, reply.text
    assert shift[UP] == pytest.approx(-0.02, abs=1e-3)


def test_double_a_speed_factor_asks_which_factor(plain):
    plain.handle("make it 1.5x faster")
    reply = plain.handle("double that")
    assert reply.kind == "question" and plain.cursor == 1, reply.text


@pytest.mark.parametrize("line, total", [("less, only 1 cm", 0.01), ("too far, make it 2 cm", 0.02),
                                         ("1 cm less", 0.03)])
def test_only_sets_the_amount_and_less_alone_takes_it_back(plain, line, total):
    start = _end(plain)
    plain.handle("move up 4 cm")
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[UP] == pytest.approx(total, abs=1e-3)


def test_wrong_way_then_new_words_replaces_the_change(plain):
    # alone, the matcher reads "wrong way ... left" as a negated left (right): here it replaces
    start = _end(plain)
    plain.handle("move 3 cm to the right")
    reply = plain.handle("that's the wrong way: left 3 cm")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[LEFT] == pytest.approx(0.03, abs=1e-3)


# --- caps and refusals: the reason that really stops it, and the value --------------------

def test_a_speed_change_past_the_robots_fastest_is_refused_with_the_value_reached(xarm):
    xarm.handle("three times as fast")
    d = xarm.current.plan.duration_s
    reached = xarm.initial.plan.duration_s / d
    reply = xarm.handle("and another 1.5x faster")
    assert reply.kind == "refused" and xarm.current.plan.duration_s == d, reply.text
    assert f"x{reached:.2f} of the original speed" in reply.text
    [rec] = reply.turn["amounts"]
    assert rec["status"] == "refused" and rec["reached"] == 1.0 and rec["why"] in reply.text


def test_a_shrunk_offer_names_what_stops_more_than_the_part_offered(xarm):
    xarm.handle("lower the path by 5 cm")
    reply = xarm.handle("5 cm more")
    assert reply.turn["decision"] == "offered", reply.text
    beyond = reply.text.split("fails too", 1)[1]  # what fails just above the part offered
    assert "'bowl'" in beyond and "table" not in beyond
    done = xarm.handle("yes")
    [rec] = done.turn["amounts"]
    assert rec["capped"] and "'bowl'" in rec["why"] and rec["why"] in done.text


def test_a_capped_distance_change_says_how_much_of_it_was_done(xarm):
    reply = xarm.handle("7 cm further away from the cup")
    [rec] = reply.turn["amounts"]
    assert rec["capped"] and "of the 7.0 cm asked" in rec["why"] and rec["why"] in reply.text


def test_a_minimum_distance_is_reached_in_the_start_ramp_when_the_start_allows(tmp_path, monkeypatch, real_encoder):
    s = _session(tmp_path, monkeypatch, real_encoder, "none", ROOT / "extract_chat" / "data" / "amounts" / "latte_tub.json")
    obj = s.scene.find_object("Pembroke corgi")
    reply = s.handle("stay at least 0.15 from the Pembroke corgi")
    [rec] = reply.turn["amounts"]
    clearance = path_distance(s.current.trajectory.positions, obj.position) - obj.size_radius_m
    assert not rec["capped"] and clearance >= 0.15 - 1e-3, reply.text


def test_a_factor_the_robot_caps_does_not_also_claim_the_deformations_scale(xarm):
    reply = xarm.handle("make it eight times faster")
    assert "capped by the robot's limits" in reply.text and "speed scale allowed (x4)" not in reply.text


def test_the_judge_excuses_a_refusal_only_with_its_reason_and_the_value_kept():
    from extract_chat.evaluation.amounts import Amount, _explained_refusal

    turn = {"amounts": [{"kind": "speed_factor", "status": "refused", "why": "at its fastest: x1.26", "reached": 1.0}]}
    stated = [Amount("speed_factor", 1.5)]
    assert _explained_refusal(turn, "No change (at its fastest: x1.26).", stated, [1.0])
    assert not _explained_refusal(turn, "No change.", stated, [1.0])  # the reason is not in the reply
    turn["amounts"][0]["reached"] = 1.5  # claims what was asked, not what was kept
    assert not _explained_refusal(turn, "No change (at its fastest: x1.26).", stated, [1.0])


def test_reverse_it_with_a_length_is_the_other_way_and_alone_stays_unsupported(plain):
    start = _end(plain)
    plain.handle("raise it by 3 cm")
    reply = plain.handle("no, reverse that, 1 cm")  # without the "no": on top or instead? asked (test_amounts5)
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[UP] == pytest.approx(-0.01, abs=1e-3)
    assert plain.handle("reverse it").turn["reason"] == "unsupported"


# --- follow-ups of a speed factor ---------------------------------------------------------

def _speed(session):
    speed = session.current.trajectory.speed
    return 1.0 if speed is None else float(np.mean(speed))


@pytest.mark.parametrize("first, line, total", [
    ("make it half as fast", "the other way", 2.0),  # was "move faster" at x0.5: slower, the wrong way
    ("go 40% slower", "too much", 0.6 ** 0.5),
    ("go 40% slower", "only half that", 0.6 ** 0.5),  # bare "half that" is asked (test_amounts5)
    ("go 30% faster", "no, 15%", 1.15),
    ("make it 4 times slower", "no, two times", 0.5),
])
def test_a_follow_up_of_a_speed_factor_replaces_it_by_the_factor_it_means(plain, first, line, total):
    plain.handle(first)
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert _speed(plain) == pytest.approx(total, rel=0.02)


@pytest.mark.parametrize("line, total", [("another 1.5x", 1 / 1.5 ** 2), ("a touch more", 1 / 1.5 ** 1.5),
                                         ("thrice again", 1 / (1.5 * 3))])   # round 18: was out of scope
def test_more_of_a_speed_factor_goes_on_top_the_same_way(plain, line, total):
    plain.handle("1.5 times slower")
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 2, reply.text
    assert _speed(plain) == pytest.approx(total, rel=0.02)


def test_a_take_back_of_a_minimum_distance_asks_for_the_distance(plain):
    plain.handle("keep at least 12 cm from the bowl")
    reply = plain.handle("that's too much")
    assert reply.kind == "question" and plain.cursor == 1 and "at least" in reply.text


def test_the_judge_reads_a_capped_replacement_in_the_frame_of_its_record(real_encoder):
    """"the other way" after "half as fast" replaces it by x2 from the step before it: the
    robot caps that at x1.26 and the record says so in that frame; measured from the line
    before (x0.5), it is x2.52 of the x4 asked, so the judge also reads the replaced frame."""
    from extract_chat.evaluation.amounts import Amount, AmountCase, judge_case, make_session_factory
    from extract_chat.features.templates import load_pack
    from extract_chat.language.matcher import Matcher

    case = AmountCase(ROOT / "scenes" / "demo.json", "the other way", ("speed_increase",),
                      (Amount("speed_factor", 4.0),), "followup", "tune", context=("make it half as fast",))
    result = judge_case(case, make_session_factory(Matcher(real_encoder, load_pack("manipulation", overlay=False))))
    assert result.outcome == "capped", (result.detail, result.reply)


# --- a plain comparative after an amount keeps the person's scale ---------------------------

@pytest.mark.parametrize("line, part", [("higher still", 1.0), ("a little higher", 0.5), ("go up loads more", 1.5)])
def test_a_plain_line_naming_the_change_again_keeps_its_amount(plain, line, part):
    shift, reply = _after(plain, "lift it by 4 cm", line)
    assert reply.kind == "applied", reply.text
    assert shift[UP] == pytest.approx(0.04 * part, abs=1e-3)  # not the plain step (7 cm)
    assert "keeps the scale of turn 1" in reply.text or "repeats" in reply.text


def test_a_plain_line_naming_another_change_takes_the_plain_step(plain):
    shift, reply = _after(plain, "lift it by 4 cm", "go left")
    assert shift[LEFT] > 0.05 and "scale" not in reply.text


def test_correct_keeps_the_scale_like_the_chat(plain, capsys):
    import json

    from extract_chat import cli

    lines = ["lift it by 4 cm", "a little higher"]
    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for line in lines:
        plain.handle(line)
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], plain.current.trajectory.positions, atol=1e-9)
    assert "keeps the scale" in out["turns"][1]["explanation"]


@pytest.mark.parametrize("first, further", [("move 4 cm back", True), ("stay 3 cm further from the bowl", True),
                                            ("come 3 cm closer to the bowl", False)])
def test_a_little_further_goes_on_only_where_it_cannot_mean_away_from_an_object(plain, first, further):
    plain.handle(first)
    reply = plain.handle("a little further")
    assert (reply.kind == "applied" and plain.cursor == 2) == further, reply.text


def test_the_same_again_but_twice_as_much_goes_on_top(plain):
    shift, reply = _after(plain, "shift it 1 cm to the left", "the same again but twice as much")
    assert reply.kind == "applied" and plain.cursor == 2, reply.text
    assert shift[LEFT] == pytest.approx(0.02, abs=1e-3)


# --- follow-ups of a minimum distance and of a distance change ----------------------------

def _clearance(session, name):
    obj = session.scene.find_object(name)
    return path_distance(session.current.trajectory.positions, obj.position) - obj.size_radius_m


@pytest.mark.parametrize("first", ["keep at least 11 cm from the bowl", "stay 2 cm further from the bowl"])
def test_at_least_then_sets_a_minimum_distance_instead(plain, first):
    plain.handle(first)
    reply = plain.handle("ok, a minimum of 13 cm then")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert _clearance(plain, "bowl") == pytest.approx(0.13, abs=2e-3)


def test_same_for_another_object_with_a_length_after_a_minimum_is_its_target(plain):
    plain.handle("keep at least 11 cm from the bowl")
    reply = plain.handle("the same for the water jug, 15 cm")
    assert reply.kind == "applied", reply.text
    [rec] = reply.turn["amounts"]
    assert rec["kind"] == "min_distance" and _clearance(plain, "water jug") == pytest.approx(0.15, abs=2e-3)


def test_a_lower_target_the_path_already_keeps_goes_back_to_it(plain):
    start = plain.current.trajectory.positions.copy()
    plain.handle("keep at least 12 cm from the bowl")
    reply = plain.handle("no, just 9 cm")  # the path was 10.1 cm away: the change is not needed
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    np.testing.assert_allclose(plain.current.trajectory.positions, start, atol=1e-9)


def test_further_still_after_a_minimum_asks_how_far(plain):
    plain.handle("keep at least 12 cm from the bowl")
    reply = plain.handle("a bit further still")
    assert reply.kind == "question" and plain.cursor == 1 and "how far" in reply.text


@pytest.mark.parametrize("line, change", [("nearer still", -0.03), ("2 cm closer", -0.02)])
def test_closer_after_closer_to_an_object_is_more_of_it(plain, line, change):
    plain.handle("come 3 cm closer to the jug")
    jug = plain.scene.find_object("water jug")
    d0 = float(np.min(np.linalg.norm(plain.current.trajectory.positions - jug.position, axis=1)))
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 2, reply.text
    d1 = float(np.min(np.linalg.norm(plain.current.trajectory.positions - jug.position, axis=1)))
    assert d1 - d0 == pytest.approx(change, abs=2e-3)


# --- the same amount in another direction ---------------------------------------------------

@pytest.mark.parametrize("line", ["the same but to the left", "now left by the same amount", "and as much to the left"])
def test_the_same_amount_in_another_direction(plain, line):
    shift, reply = _after(plain, "raise it by 3 cm", line)
    assert reply.kind == "applied", reply.text
    assert shift[LEFT] == pytest.approx(0.03, abs=1e-3) and abs(shift[UP]) < 1e-6


def test_the_same_amount_of_a_length_for_a_speed_asks(plain):
    plain.handle("raise it by 3 cm")
    reply = plain.handle("the same but faster")
    assert reply.kind == "question" and plain.cursor == 1, reply.text


def test_correct_carries_the_same_amount_like_the_chat(plain, capsys):
    import json

    from extract_chat import cli

    lines = ["raise it by 3 cm", "now left by the same amount"]
    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for line in lines:
        plain.handle(line)
    final = np.asarray(out["trajectory"])[:, :3]
    np.testing.assert_allclose(final, plain.current.trajectory.positions, atol=1e-9)
    assert (final[-1] - plain.initial.trajectory.positions[-1])[LEFT] == pytest.approx(0.03, abs=1e-3)
    assert out["turns"][1]["utterance"] == lines[1]


def test_a_distance_change_stopped_at_the_clearance_says_how_much_was_done(plain):
    reply = plain.handle("get 18 cm closer to the cup")
    [rec] = reply.turn["amounts"]
    assert rec["capped"] and "clearance" in rec["why"] and "of the 18.0 cm asked" in rec["why"]
    assert rec["why"] in reply.text


def test_not_quite_so_much_takes_half_back(plain):
    start = _end(plain)
    plain.handle("lift it by 6 cm")
    reply = plain.handle("not quite so much")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[UP] == pytest.approx(0.03, abs=1e-3)


@pytest.mark.parametrize("line, k", [("cut it in half", 0.5), ("only half as much", 0.5), ("go twice as far", 2.0),
                                     ("2.5 times that", 2.5)])
def test_k_times_the_change_replaces_it(plain, line, k):
    start = _end(plain)
    plain.handle("shift it 2 cm to the left")
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[LEFT] == pytest.approx(0.02 * k, abs=1e-3)


def test_twice_as_far_after_closer_to_an_object_asks(plain):
    plain.handle("come 2 cm closer to the bowl")
    assert plain.handle("twice as far").kind == "question" and plain.cursor == 1


# --- a follow-up compounded with a fresh change -----------------------------------------------

def test_a_follow_up_then_a_fresh_change_does_both_in_one_step(plain):
    shift, reply = _after(plain, "raise it by 3 cm", "once more, and 2 cm to the left")
    assert reply.kind == "applied" and plain.cursor == 2, reply.text
    assert shift[UP] == pytest.approx(0.03, abs=1e-3) and shift[LEFT] == pytest.approx(0.02, abs=1e-3)


def test_the_other_way_and_a_speed_change_replaces_the_change_with_both(plain):
    start = _end(plain)
    plain.handle("shift it 2 cm to the left")
    reply = plain.handle("the opposite direction and half the speed")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[LEFT] == pytest.approx(-0.02, abs=1e-3) and _speed(plain) == pytest.approx(0.5)


def test_a_follow_up_then_an_unclear_part_asks_and_moves_nothing(plain):
    plain.handle("raise it by 3 cm")
    reply = plain.handle("again and make it wobble")
    assert reply.kind == "question" and plain.cursor == 1, reply.text


def test_a_follow_up_then_the_same_change_in_words_is_one_change(plain):
    start = _end(plain)
    plain.handle("move 2 cm to the right")
    reply = plain.handle("wrong way, make it 3 cm left")
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[LEFT] == pytest.approx(0.03, abs=1e-3)  # not 3 cm on top of 2 cm


@pytest.mark.parametrize("line, total", [("I said 1 cm", 0.01), ("3 cm would do", 0.03), ("it should be 2 cm", 0.02),
                                         ("way too much, 1 cm is enough", 0.01)])
def test_the_amount_set_in_other_words(plain, line, total):
    start = _end(plain)
    plain.handle("lift it by 5 cm")
    reply = plain.handle(line)
    assert reply.kind == "applied" and plain.cursor == 1, reply.text
    assert (_end(plain) - start)[UP] == pytest.approx(total, abs=1e-3)


def test_the_same_amount_after_a_compound_takes_its_one_part_that_fits_or_asks(plain):
    shift, reply = _after(plain, "raise it by 3 cm and 20% slower", "now left by the same amount")
    assert reply.kind == "applied" and shift[LEFT] == pytest.approx(0.03, abs=1e-3), reply.text
    plain.handle("/reset")
    plain.handle("raise it by 3 cm and 2 cm to the left")
    cursor = plain.cursor
    asked = plain.handle("the same but back")  # 3 cm or 2 cm?
    assert asked.kind == "question" and plain.cursor == cursor, asked.text


def test_replay_rematch_reads_the_same_amount_as_the_chat(tmp_path, real_encoder):
    from extract_chat.features.templates import load_pack
    from extract_chat.language.matcher import Matcher
    from extract_chat.recording import read_session
    from extract_chat.recording.replay import rematch_log
    from tests.conftest import record_demo_session

    lines = ["raise it by 4 cm", "now right by the same amount", "higher still"]
    _, path, templates = record_demo_session(tmp_path, real_encoder, lines)
    report = rematch_log(read_session(path), Matcher(real_encoder, load_pack("manipulation", templates)))
    assert not report.changed, [(r.turn["utterance"], r.old, r.new) for r in report.changed]
