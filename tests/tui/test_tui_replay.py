"""Replay of a recorded session: stepping, jumping and the plotted trajectory."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from extract_chat.tui.replay import make_replay_app
from extract_chat.tui.widgets.explanation import ExplanationPanel
from extract_chat.tui.widgets.trajectory import TrajectoryPlot

FIXTURE = Path(__file__).resolve().parents[1] / "data" / "session_short.mcap"


@pytest.fixture
def recorded(tmp_path, encoder) -> Path:
    """A real recording of three turns on the demo scene (engine + recorder, no UI)."""
    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_recorder

    path = tmp_path / "s.mcap"
    session = build_session(None, robot="none", encoder=encoder)
    recorder = attach_recorder(session, path)
    for line in ("go up", "stay further away from the cup", "/undo"):
        session.handle(line)
    recorder.close()
    return path


async def test_stepping_shows_each_turns_trajectory_and_explanation(recorded):
    app = make_replay_app(recorded)
    turns = app.session_log.turns
    async with app.run_test(size=(120, 40)) as pilot:
        assert app.position == -1
        await pilot.press("n")
        assert app.position == 0
        side = app.query_one("#plot-side", TrajectoryPlot)
        frame = app.scene.frame
        want = np.asarray(turns[0]["trajectory"]["positions"]) @ np.asarray(frame.direction("up"))
        np.testing.assert_allclose(side.series["current"][1], want)
        assert app.query_one(ExplanationPanel).feature_ids == [
            f["id"] for f in turns[0]["features"]
        ]
        await pilot.press("end")
        assert app.position == len(turns) - 1
        await pilot.press("n")
        assert app.position == len(turns) - 1  # clamped
        np.testing.assert_allclose(
            side.series["initial"][1],
            app.scene.trajectory.positions @ np.asarray(frame.direction("up")),
        )
        await pilot.press("p", "p", "p", "p")
        assert app.position == -1
        assert len(app.query_one("#conversation").entries) == 0


async def test_jump_to_a_turn_number(recorded):
    app = make_replay_app(recorded)
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.press("g")
        app.query_one("#jump").value = "2"
        await pilot.press("enter")
        assert app.position == 1
        assert len(app.query_one("#conversation").entries) == 4  # two turns, each said and answered
        assert app.query_one(ExplanationPanel).feature_ids == ["obj_distance_increase:cup"]


async def test_a_recording_whose_scene_cannot_be_rebuilt_still_steps():
    app = make_replay_app(FIXTURE)  # its scene attachment is a stub
    async with app.run_test(size=(120, 40)) as pilot:
        assert app.scene is None
        await pilot.press("n")
        assert app.position == 0
        assert "current" in app.query_one("#plot-top", TrajectoryPlot).series


def test_a_missing_file_is_a_user_error(tmp_path):
    from extract_chat.errors import UserInputError

    with pytest.raises(UserInputError):
        make_replay_app(tmp_path / "none.mcap")


async def test_a_recorded_run_shows_after_its_turn_with_its_full_report(tmp_path, encoder):
    """A real session with the xArm6: a correction, then /run in the MuJoCo simulation."""
    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_recorder

    path = tmp_path / "run.mcap"
    session = build_session(None, robot="xarm6", encoder=encoder)
    recorder = attach_recorder(session, path)
    session.handle("go up")
    ran = session.handle("/run")
    recorder.close()
    assert ran.run is not None
    app = make_replay_app(path)
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.press("n")
        assert app.query_one(ExplanationPanel).report_lines == []
        await pilot.press("n")
        assert app.query_one(ExplanationPanel).report_lines == ran.run.lines()
        texts = [e.text for e in app.query_one("#conversation").entries]
        assert texts[-1] == f"run 1: {ran.run.summary()}"


async def test_a_run_recorded_by_the_run_command_names_its_corrections(tmp_path, capsys):
    """`run SCENE "go up" "more" --record F` has no turns; the replay showed the run alone."""
    from extract_chat.cli import main

    path = tmp_path / "run.mcap"
    assert main(["run", str(Path(__file__).resolve().parents[2] / "scenes" / "demo.json"), "go up", "more",
                 "--record", str(path)]) == 0
    capsys.readouterr()
    app = make_replay_app(path)
    async with app.run_test(size=(120, 40)):
        [entry] = app.query_one("#conversation").entries
        assert entry.text.startswith("run 1: ran ") and entry.text.endswith(" (after 'go up', 'more')"), entry.text


async def test_two_jumps_typed_at_once_are_two_jumps_not_one_number(recorded):
    """'g' '1' Enter '2' Enter arriving together used to submit '12' (no such turn: the
    replay went to the last one)."""
    from textual import events

    app = make_replay_app(recorded)
    async with app.run_test(size=(120, 40)) as pilot:
        await pilot.press("g")
        for key, ch in (("1", "1"), ("enter", "\r"), ("2", "2"), ("enter", "\r")):
            app.post_message(events.Key(key, ch))
        await pilot.pause()
        await pilot.pause()
        assert app.position == 1, app.position  # turn 1, then turn 2

