"""Round 5 of issue 15: the judge reads a local speed factor where it acts, and the
replies say what the executed path does.

Real model, real scenes, the xArm6 robot stage (Pinocchio + Ruckig). Wordings of our own,
not the amounts data files' lines."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from extract_chat.evaluation import amounts as judge

ROOT = Path(__file__).resolve().parents[2]


def _case_file(tmp_path, *rows) -> Path:
    path = tmp_path / "amounts.jsonl"
    path.write_text("".join(json.dumps(r) + "\n" for r in rows), encoding="utf-8")
    return path


# --- the judge: a local speed amount without an object is read near the expected object ---

def test_a_speed_amount_without_an_object_takes_the_one_of_its_expected_local_feature(tmp_path):
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / "demo.json"), "utterance": "x", "group": "g", "split": "tune",
        "expect": ["z_cart_increase", "obj_speed_decrease:water jug"],
        "amounts": [{"kind": "shift", "value": 0.05, "direction": "up"}, {"kind": "speed_factor", "value": 0.5}]})
    shift, speed = judge.load_amounts_devset(path)[0].amounts
    assert shift.object is None and speed.object == "water jug"


def test_a_whole_motion_speed_amount_stays_whole_and_a_named_object_is_kept(tmp_path):
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / "demo.json"), "utterance": "x", "group": "g", "split": "tune",
        "expect": ["speed_decrease", "obj_speed_increase:cup"],
        "amounts": [{"kind": "speed_factor", "value": 0.5}, {"kind": "speed_factor", "value": 2.0, "object": "bowl"}]})
    whole, named = judge.load_amounts_devset(path)[0].amounts
    assert whole.object is None and named.object == "bowl"


@pytest.fixture(scope="module")
def session_for(matcher):
    return judge.make_session_factory(matcher)


@pytest.mark.parametrize("scene, line, place", [
    ("feeding.json", "go half as quick close to her mouth", "mouth"),
    ("demo.json", "take it at half pace by the bowl", "bowl"),
    ("demo.json", "slow to half speed next to the water jug", "water jug"),
])
def test_a_local_half_speed_is_judged_on_the_segments_near_the_object(tmp_path, session_for, scene, line, place):
    """The old judge read these (amount without an object) as the whole motion's duration
    ratio (x0.83 for "half speed near her mouth", whose reply said x0.50, and the segments
    next to the mouth do run at x0.51): silent. Read near the object they are honoured."""
    path = _case_file(tmp_path, {
        "scene": str(ROOT / "scenes" / scene), "utterance": line, "group": "factor", "split": "tune",
        "expect": [f"obj_speed_decrease:{place}"], "amounts": [{"kind": "speed_factor", "value": 0.5}]})
    result = judge.judge_case(judge.load_amounts_devset(path)[0], session_for)
    assert result.outcome == "honoured", (result.detail, result.reply)
    assert result.measured[0] == pytest.approx(0.5, rel=0.05)


# --- a speed factor runs as said where it is measured, also next to a path change ---------

@pytest.fixture
def xarm(new_session):
    return new_session("demo.json", robot="xarm6")


def _local_ratio(session, before, obj_name):
    obj = session.scene.find_object(obj_name)
    return judge.measure(session.scene, before, session.current, judge.Amount("speed_factor", 1.0, object=obj.name))


@pytest.mark.parametrize("line, place, factor", [
    ("5 cm further from the apple and half speed near the bowl", "bowl", 0.5),
    ("keep 3 cm more away from the apple, and go half as fast by the bowl", "bowl", 0.5),
    ("move 4 cm back, then a third slower near the cup", "cup", 2 / 3),
    ("2 cm lower and half the pace when passing the water jug", "water jug", 0.5),
])
def test_a_local_factor_next_to_a_path_change_runs_as_said_and_the_reply_says_so(xarm, line, place, factor):
    """The timing is coupled along the path: a path change in the same line retimed the
    segments near the object (x0.61 for x0.50 asked) while the reply said x0.50."""
    before = xarm.current
    reply = xarm.handle(line)
    assert reply.kind == "applied", reply.text
    ratio = _local_ratio(xarm, before, place)
    assert ratio == pytest.approx(factor, rel=0.03), reply.text
    rec = next(r for r in reply.turn["amounts"] if r["kind"] == "speed_factor")
    assert rec["asked"] == pytest.approx(factor) and rec["reached"] == pytest.approx(ratio, rel=1e-6)
    assert f"slower x{ratio:.2f}" in reply.text


def test_a_follow_up_repeats_the_factor_said_not_the_scale_that_reached_it(xarm):
    xarm.handle("4 cm further from the apple and half speed near the bowl")
    change = xarm.timeline.current.change
    speed = next(m for m in change.matches if m.feature.template.deformation == "speed")
    assert speed.factor == pytest.approx(0.5)


def test_a_whole_motion_factor_next_to_a_path_change_runs_as_said(xarm):
    before = xarm.current
    reply = xarm.handle("raise it 5 cm and make the whole thing half as fast")
    assert reply.kind == "applied", reply.text
    ratio = before.plan.duration_s / xarm.current.plan.duration_s
    assert ratio == pytest.approx(0.5, rel=0.03), reply.text
    assert f"slower x{ratio:.2f}" in reply.text


@pytest.mark.parametrize("line, place", [
    ("keep 3 cm further from the apple and go slower near the bowl", "bowl"),
    ("drop 2 cm and slow down by the water jug", "water jug"),
    ("shift back 4 cm, and slower close to the cup", "cup"),
])
def test_a_plain_local_slow_down_next_to_a_path_change_runs_the_ratio_the_reply_gives(xarm, line, place):
    """"slower" without a factor is the deformation's x0.67; next to a path change it ran
    x0.79 while the reply said x0.67."""
    before = xarm.current
    reply = xarm.handle(line)
    assert reply.kind == "applied", reply.text
    ratio = _local_ratio(xarm, before, place)
    assert ratio == pytest.approx(1 / 1.5, rel=0.03), reply.text
    assert f"slower x{ratio:.2f}" in reply.text
    assert not [r for r in reply.turn["amounts"] if r["kind"].startswith("speed")]


# --- "right by 0.1": a direction word before "by <amount>" is the direction ---------------

LATTE_RULE = "extract_chat/data/amounts/latte_rule.json"


@pytest.mark.parametrize("scene, line, value", [
    (LATTE_RULE, "move it right by 0.1", 0.1),
    (LATTE_RULE, "shift the path right by 0.2", 0.2),
    ("scenes/demo.json", "shift it right by 2 cm", 0.02),
    ("scenes/demo.json", "nudge it right by 3 cm", 0.03),
    ("scenes/demo.json", "shift everything right by 1 inch", 0.0254),
])
def test_a_direction_before_by_an_amount_is_read_as_the_direction(new_session, scene, line, value):
    """"right by" is also the idiom "right by the cup" (no way said); with an amount after
    "by" it is the direction, as the matcher reads it (these asked "Which way?")."""
    session = new_session(str(ROOT / scene))
    start = session.current.trajectory.positions.copy()
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    shift = (session.current.trajectory.positions - start) @ session.scene.frame.direction("right")
    assert float(shift[-1]) == pytest.approx(value, rel=0.05)


def test_right_by_an_object_still_names_no_way(new_session):
    reply = new_session("demo.json").handle("nudge it right by the cup")
    assert reply.kind == "question", reply.text


# --- follow-ups our data authors read two ways: asked, never guessed -------------------------
# "half that" after "go down 4 cm": set 4 labels 2 cm more down, the first dev set (after "go up
# 4 cm") 2 cm up in all, i.e. 2 cm back; the two move opposite ways. "the other way, 3 cm":
# set 4 labels 3 cm from where the path is, the first dev set 3 cm instead of the change.

def _end(session):
    return session.current.trajectory.positions[-1].copy()


@pytest.mark.parametrize("first, line", [
    ("lower it 6 cm", "half that"),
    ("raise it by 2 cm", "ok, half of that"),
    ("move 3 cm to the left", "a third of that"),
    ("go 30% slower", "half that much"),
    ("stay 4 cm further from the bowl", "0.5 times that"),
])
def test_a_bare_part_of_the_change_asks_on_top_or_instead(new_session, first, line):
    session = new_session("demo.json")
    session.handle(first)
    before = session.current
    reply = session.handle(line)
    assert reply.kind == "question" and session.current is before, reply.text
    assert "again, on top of it" in reply.text and "as big" in reply.text and "takes part of it back" in reply.text
    assert reply.turn["amounts"] and all(r["status"] == "asked" for r in reply.turn["amounts"])


@pytest.mark.parametrize("first, line, k, on_top", [
    ("lower it 6 cm", "make it half", 0.5, False),
    ("lower it 6 cm", "half that again", 0.5, True),
    ("lower it 6 cm", "only a third of that", 1 / 3, False),
    ("lower it 6 cm", "a third of that again", 1 / 3, True),
    ("lower it 6 cm", "another quarter", 0.25, True),
])
def test_a_part_said_with_which_reading_is_applied_that_way(new_session, first, line, k, on_top):
    session = new_session("demo.json")
    start = _end(session)
    session.handle(first)
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    down = float((start - _end(session))[2])
    assert down == pytest.approx(0.06 * (1 + k) if on_top else 0.06 * k, abs=1e-3)
    assert session.cursor == (2 if on_top else 1)


def test_a_bare_part_in_a_compound_asks_for_the_whole_line(new_session):
    session = new_session("demo.json")
    session.handle("go up 4 cm")
    before = session.current
    reply = session.handle("half of that and 2 cm to the left")
    assert reply.kind == "question" and session.current is before, reply.text


@pytest.mark.parametrize("first, line", [
    ("shift it 2 cm to the right", "the other way, 4 cm"),
    ("raise it 3 cm", "reverse it, 1 cm"),
    ("lift it 0.1", "the opposite, 0.03"),
    ("come 2 cm closer to the bowl", "opposite direction by 1 cm"),
    ("move back 2 cm", "other direction by 1 inch"),
])
def test_the_other_way_by_an_amount_without_a_mistake_word_asks(new_session, first, line):
    session = new_session(str(ROOT / LATTE_RULE) if "0." in line else "demo.json")
    session.handle(first)
    before = session.current
    reply = session.handle(line)
    assert reply.kind == "question" and session.current is before, reply.text
    assert "from where the path is now" in reply.text and "instead of turn 1's change" in reply.text


@pytest.mark.parametrize("line", ["no, the other way, 3 cm", "wrong way, 3 cm", "sorry, I meant the other way, 3 cm",
                                  "the other way instead, 3 cm"])
def test_the_other_way_by_an_amount_as_a_mistake_replaces_the_change(new_session, line):
    session = new_session("demo.json")
    start = _end(session)
    session.handle("move right 2 cm")
    reply = session.handle(line)
    assert reply.kind == "applied" and session.cursor == 1, reply.text
    assert float((_end(session) - start) @ session.scene.frame.direction("left")) == pytest.approx(0.03, abs=1e-3)


# --- factors in words: a fraction "as fast", hyphens, and a factor of the duration -----------

from extract_chat.language.intensity import parse_modifiers  # noqa: E402


@pytest.mark.parametrize("line, factor", [
    ("a third as fast", 1 / 3), ("go two thirds as quick", 2 / 3), ("a quarter as fast near the cup", 0.25),
    ("half-speed please", 0.5), ("quarter-speed from here", 0.25), ("one-and-a-half times as quick", 1.5),
    ("two-and-a-half times slower", 0.4),
    ("take twice as long", 0.5), ("let it take three times as long", 1 / 3), ("finish in half the time", 2.0),
    ("do it in a third of the time", 3.0), ("it should take 1.5 times as long", 1 / 1.5),
])
def test_factor_words_are_read_as_the_new_speed_over_the_old(line, factor):
    mods = parse_modifiers(line)
    assert mods.factor == pytest.approx(factor) and mods.count == 1, mods


@pytest.mark.parametrize("line", ["half the time it goes too close to the cup", "make the path twice as long",
                                  "twenty-five mm lower"])
def test_words_like_a_factor_of_time_that_are_not_one_stay_as_they_were(line):
    assert parse_modifiers(line).factor is None


@pytest.mark.parametrize("line, factor", [
    ("go a third as fast", 1 / 3), ("take twice as long, please", 0.5), ("half-speed for the whole thing", 0.5),
    ("let the whole motion take three times as long", 1 / 3),
])
def test_a_factor_in_words_sets_the_duration_ratio(new_session, line, factor):
    session = new_session("demo.json", robot="xarm6")
    before = session.current
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    assert before.plan.duration_s / session.current.plan.duration_s == pytest.approx(factor, rel=0.03)


# --- follow-ups: "plus another 5 mm" repeats, "6 cm in total" sets the amount -------------

def _left(session, start):
    return float((_end(session) - start) @ session.scene.frame.direction("left"))


@pytest.mark.parametrize("line, on_top", [("plus another 5 mm", 0.005), ("plus 1 cm more", 0.01),
                                          ("and plus another centimetre", 0.01)])
def test_plus_before_a_repeat_amount_is_that_much_more(new_session, line, on_top):
    session = new_session("demo.json")
    session.handle("shift it 4 cm to the left")
    start = _end(session)
    reply = session.handle(line)
    assert reply.kind == "applied" and reply.turn["resolved_from"] == 0, reply.text
    assert _left(session, start) == pytest.approx(on_top, abs=1e-3)


@pytest.mark.parametrize("line, total", [("6 cm in total", 0.06), ("make it 3 cm altogether", 0.03),
                                         ("a total of 5 cm", 0.05), ("2 cm overall", 0.02), ("in all, 7 cm", 0.07)])
def test_an_amount_in_total_sets_the_change_from_where_it_started(new_session, line, total):
    session = new_session("demo.json")
    start = _end(session)
    session.handle("shift it 4 cm to the left")
    reply = session.handle(line)
    assert reply.kind == "applied" and session.cursor == 1, reply.text
    assert _left(session, start) == pytest.approx(total, abs=1e-3)


# --- lengths and minimum distances in more words -----------------------------------------

@pytest.mark.parametrize("line, metres", [
    ("raise it by three quarters of an inch", 0.75 * 0.0254), ("lower it two thirds of a centimetre", 0.02 / 3),
    ("go left a quarter of an inch", 0.25 * 0.0254), ("a third of a centimetre forward", 0.01 / 3),
])
def test_a_fraction_of_a_unit_is_one_length(line, metres):
    mods = parse_modifiers(line)
    assert mods.count == 1 and mods.amount_m == pytest.approx(metres), mods


@pytest.mark.parametrize("line, obj, metres", [
    ("stay a good 20 cm away from the apple", "apple", 0.2), ("keep a full 15 cm from the bowl", "bowl", 0.15),
    ("give the bowl at least 15 cm", "bowl", 0.15), ("give the cup a good 16 cm", "cup", 0.16),
    ("stay at least a solid 16 cm from the bowl", "bowl", 0.16),
])
def test_stressed_and_given_minimum_distances_are_minimums(new_session, line, obj, metres):
    """"a good 20 cm away" was a change of 20 cm (of which the path did 3.5 cm); "give the
    bowl at least 15 cm" asked what was meant."""
    session = new_session("demo.json")
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    rec = reply.turn["features"][0]
    assert rec["min_distance"] == pytest.approx(metres) and rec["amount"] is None, rec
    thing = session.scene.find_object(obj)
    got = judge._segment_distance(session.current.trajectory.positions, thing.position) - thing.size_radius_m
    assert got >= metres * (1 - judge.MIN_DISTANCE_SLACK)


def test_give_an_object_a_length_with_no_word_of_room_is_left_as_it_was():
    from extract_chat.language.intensity import reword_clearance
    assert reword_clearance("give the bowl 15 cm") == "give the bowl 15 cm"


# --- "point one": a decimal in words without its leading zero ----------------------------

@pytest.mark.parametrize("line, value", [("go up point one", 0.1), ("shift it point two to the left", 0.2),
                                         ("lower it by point zero five", 0.05), ("point two five higher", 0.25)])
def test_a_decimal_in_words_without_its_zero_is_a_number(line, value):
    """It was no amount at all: "go up point one" moved the plain step (0.07 units)."""
    mods = parse_modifiers(line)
    assert mods.count == 1 and mods.number == pytest.approx(value), mods


@pytest.mark.parametrize("line", ["at that point one more time", "the point one", "go to the point one cm away"])
def test_point_as_a_noun_is_no_decimal(line):
    assert parse_modifiers(line).number is None


def test_point_one_on_a_latte_file_moves_by_it(new_session):
    session = new_session(str(ROOT / LATTE_RULE))
    start = _end(session)
    reply = session.handle("go up point one")
    assert reply.kind == "applied", reply.text
    assert float((_end(session) - start) @ session.scene.frame.direction("up")) == pytest.approx(0.1, abs=1e-3)


# --- one unit said as "a single / a whole centimetre", and mixed fractions ---------------

@pytest.mark.parametrize("line, metres", [
    ("up a single centimetre", 0.01), ("raise it a whole centimetre", 0.01), ("just one single millimetre lower", 0.001),
    ("a full inch to the left", 0.0254), ("up 1 1/2 inches", 0.0381), ("up 1½ cm", 0.015), ("½ inch lower", 0.0127),
    ("move 2 1/4 cm back", 0.0225),
])
def test_one_unit_in_words_and_mixed_fractions_are_one_length(line, metres):
    """"a single centimetre" was no amount (the plain step moved); "1 1/2 inches" two."""
    mods = parse_modifiers(line)
    assert mods.count == 1 and mods.amount_m == pytest.approx(metres, rel=1e-3), mods


# --- a per cent with "less slow" / "less fast": the way is the comparative's -------------

@pytest.mark.parametrize("line, factor", [("10% less slow", 1.1), ("make it 10 percent less slow", 1.1),
                                          ("20% less fast", 0.8), ("15 per cent less quick", 0.85),
                                          ("25% not as slow", 1.25)])
def test_a_per_cent_less_slow_is_faster_and_less_fast_slower(line, factor):
    """"10% less slow" read "less" and "slow" apart: x0.9, the wrong way."""
    assert parse_modifiers(line).factor == pytest.approx(factor)


def test_a_per_cent_less_slow_moves_faster_in_the_chat(new_session):
    session = new_session("demo.json")
    reply = session.handle("20% less slow")
    assert reply.kind == "applied" and [f["id"] for f in reply.turn["features"]] == ["speed_increase"], reply.text


# --- one more unit in other words, as a follow-up -----------------------------------------

@pytest.mark.parametrize("line, metres", [("an additional centimetre", 0.01), ("an extra inch please", 0.0254),
                                          ("a further centimetre", 0.01), ("give it another inch", 0.0254)])
def test_one_more_unit_in_other_words_repeats_by_it(new_session, line, metres):
    session = new_session("demo.json")
    session.handle("move up 3 cm")
    start = _end(session)
    reply = session.handle(line)
    assert reply.kind == "applied" and reply.turn["resolved_from"] == 0, reply.text
    assert float((_end(session) - start)[2]) == pytest.approx(metres, abs=1e-3)


# --- a count after a length: "2 cm twice" -------------------------------------------------

@pytest.mark.parametrize("line, metres", [("go up 2 cm twice", 0.04), ("move left 1 cm three times", 0.03),
                                          ("lower it 1 inch twice please", 0.0508), ("back 5 mm 4 times", 0.02)])
def test_a_count_after_a_length_multiplies_it_and_says_so(line, metres):
    """"go up 2 cm twice" moved 2 cm: the count was dropped without a word."""
    mods = parse_modifiers(line)
    assert mods.count == 1 and mods.amount_m == pytest.approx(metres), mods
    assert any("read as" in n for n in mods.notes)


@pytest.mark.parametrize("line", ["up 2 cm twice as fast", "2 cm three times higher"])
def test_a_count_that_starts_a_factor_or_comparative_is_not_a_count(line):
    assert parse_modifiers(line).amount_m == pytest.approx(0.02)


# --- minimum distances said with "to spare", or with the amount after the object --------

@pytest.mark.parametrize("line, obj, metres", [
    ("pass the bowl with 15 cm to spare", "bowl", 0.15), ("go past the cup with 16 cm of room", "cup", 0.16),
    ("keep your distance from the bowl, 15 cm at least", "bowl", 0.15), ("15 cm minimum from the bowl", "bowl", 0.15),
])
def test_a_minimum_said_with_to_spare_or_after_the_object_is_a_minimum(new_session, line, obj, metres):
    """"pass the bowl with 15 cm to spare" moved 15 cm CLOSER to the bowl (the wrong way); the
    amount after the object was a 15 cm change; "15 cm minimum from" asked."""
    session = new_session("demo.json")
    reply = session.handle(line)
    assert reply.kind == "applied", reply.text
    assert [f["id"] for f in reply.turn["features"]] == [f"obj_distance_increase:{obj}"]
    assert reply.turn["features"][0]["min_distance"] == pytest.approx(metres)
