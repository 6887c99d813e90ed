"""A step said without an amount that the robot cannot do whole is done smaller, with a
note: "go lower" on the demo scene (one of a new user's first lines) was refused because
the wrist came 1 mm inside the bowl's clearance (found by the QA pass). A length the
person said is theirs: it is still capped or offered as before, never silently shrunk."""

from __future__ import annotations

import pytest


def test_go_lower_is_done_as_far_as_the_robot_can(new_session):
    s = new_session(robot="xarm6")
    reply = s.handle("go lower")
    assert reply.kind == "applied", reply.text
    assert "smaller one" in reply.text and "the most the robot can do there" in reply.text
    assert s.current.plan is not None  # what is applied went through the robot stage
    drop_m = s.history[0].trajectory.positions[-2, 2] - s.current.trajectory.positions[-2, 2]
    assert 0.02 < drop_m < 0.07


def test_a_stated_length_is_not_shrunk_silently(new_session):
    s = new_session(robot="xarm6")
    reply = s.handle("go 7 cm lower")
    assert "smaller one" not in reply.text and "capped by the robot" in reply.text


# --- `correct` does what the chat does ------------------------------------------------
# It stopped with exit 4 where the chat applied the smaller step (the last landing's note).

def _correct(capsys, *args):
    import json
    from pathlib import Path

    from extract_chat import cli

    demo = Path(__file__).resolve().parents[2] / "scenes" / "demo.json"
    code = cli.main(["correct", str(demo), *args, "--json"])
    plain_code = cli.main(["correct", str(demo), *args])
    out = capsys.readouterr().out
    first, _, text = out.partition("\n")
    return code, plain_code, json.loads(first), text


def test_correct_does_a_vague_step_smaller_as_the_chat_does(new_session, capsys, real_encoder):
    import numpy as np

    code, plain_code, out, text = _correct(capsys, "go lower")
    assert code == plain_code == 0, out["turns"]
    [turn] = out["turns"]
    chat = new_session(robot="xarm6")
    reply = chat.handle("go lower")
    [note] = [n for n in reply.turn["notes"] if "smaller one" in n]
    assert note in reply.text
    assert turn["applied"] and note in turn["notes"]  # the chat's words, in --json
    assert f"! {note}" in text and "robot xarm6: executable" in text  # and in the text output
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], chat.current.trajectory.positions, atol=1e-9)
    assert turn["features"][0]["intensity"] == reply.turn["features"][0]["intensity"] < 1


def test_correct_still_refuses_a_vague_step_when_nothing_feasible_is_left(capsys, real_encoder):
    code, plain_code, out, text = _correct(capsys, "go lower", "go lower")
    assert code == plain_code == 4 and out["stopped_at"] == 1
    second = out["turns"][1]
    assert second["applied"] is False and "clearance of" in second["rejected"]
    [refusal] = [line for line in text.splitlines() if "refused by the robot stage" in line]
    assert "clearance of 'cup'" in refusal and "previous trajectory kept" in refusal


@pytest.mark.parametrize("line", ["go 7 cm lower", "lower by 7 cm"])
def test_correct_never_shrinks_a_stated_length(capsys, real_encoder, line):
    code, plain_code, out, _ = _correct(capsys, line)
    assert code == plain_code == 4, out["turns"]
    [turn] = out["turns"]
    assert not turn["applied"] and not any("smaller one" in n for n in turn.get("notes", []))
