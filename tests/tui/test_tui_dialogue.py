"""The conversation through the app: corrections, questions, learning, undo, history.

Every test drives the real `MainScreen` through its pilot with the hashing encoder and
no robot, and checks posted messages and the session's state, not rendered text.
"""

from __future__ import annotations

import numpy as np

from extract_chat.tui.messages import SessionReady, TurnStarted
from extract_chat.tui.widgets.explanation import ExplanationPanel
from extract_chat.tui.widgets.prompt import HistoryInput
from extract_chat.tui.widgets.trajectory import TrajectoryPlot, project


async def test_ready_posts_one_session_ready_and_enables_the_prompt(harness):
    async with harness() as h:
        assert len([m for m in h.messages if isinstance(m, SessionReady)]) == 1
        prompt = h.app.query_one(HistoryInput)
        assert not prompt.disabled
        assert h.app.focused is prompt
        assert h.session.cursor == 0


async def test_a_correction_is_applied_and_shown(harness):
    async with harness() as h:
        reply = await h.say("stay further away from the cup")
        assert reply.kind == "applied"
        assert h.session.cursor == 1
        [started] = [m for m in h.messages if isinstance(m, TurnStarted)]
        assert started.line == "stay further away from the cup"
        panel = h.app.query_one(ExplanationPanel)
        assert panel.feature_ids == ["obj_distance_increase:cup"]
        assert panel.candidate_rows[0][0] == "obj_distance_increase:cup"
        assert len(panel.candidate_rows) > 1  # the runners-up are listed too


async def test_the_plots_are_redrawn_with_current_and_previous_paths(harness):
    async with harness() as h:
        initial = h.session.current.trajectory.positions.copy()
        await h.say("go up")
        frame = h.session.scene.frame
        top = h.app.query_one("#plot-top", TrajectoryPlot)
        side = h.app.query_one("#plot-side", TrajectoryPlot)
        assert set(side.series) == {"previous", "current"}
        np.testing.assert_allclose(
            side.series["current"][1],
            project(h.session.current.trajectory.positions, frame, ("forward", "up"))[1],
        )
        np.testing.assert_allclose(
            side.series["previous"][1], project(initial, frame, ("forward", "up"))[1]
        )
        assert (
            side.series["current"][1].mean() > side.series["previous"][1].mean()
        )  # up is up in the side view
        assert set(top.labels) == {o.name for o in h.session.scene.objects}
        await h.say("go up")
        assert set(side.series) == {"initial", "previous", "current"}


async def test_a_clarification_is_asked_and_answered_with_a_number(harness):
    async with harness() as h:
        question = await h.say("mind the cup")
        assert question.kind == "question", question.text
        assert h.session.cursor == 0
        assert h.session.pending_question
        answer = await h.say("1")
        assert answer.kind == "applied", answer.text
        assert h.session.cursor == 1
        panel = h.app.query_one(ExplanationPanel)
        assert panel.feature_ids == [f["id"] for f in answer.turn["features"]]
        assert panel.feature_ids  # the answer's feature is explained even without a fresh match


async def test_a_phrase_is_learned_when_the_offer_is_accepted(harness, templates_copy):
    async with harness() as h:
        assert (await h.say("the cup please")).kind == "question"
        offer = await h.say("1")
        assert "remember" in offer.text, offer.text
        learned = await h.say("yes")
        assert learned.kind == "info", learned.text
        assert learned.turn["template_edit"]["phrase"] == "the {obj} please"
        assert "the {obj} please" in sum(map(tuple, h.session.matcher.pack.learned.values()), ())
        written = "".join(p.read_text() for p in templates_copy.rglob("*") if p.is_file())
        assert "the {obj} please" in written


async def test_undo_by_key_binding_and_by_command(harness):
    async with harness() as h:
        await h.say("go up")
        await h.say("go up")
        assert h.session.cursor == 2
        await h.pilot.press("ctrl+z")
        await h.settle()
        assert h.session.cursor == 1
        reply = await h.say("/undo")
        assert reply.turn["decision"] == "undo"
        assert h.session.cursor == 0
        await h.pilot.press("ctrl+y")
        await h.settle()
        assert h.session.cursor == 1
        side = h.app.query_one("#plot-side", TrajectoryPlot)
        np.testing.assert_allclose(
            side.series["current"][1],
            project(
                h.session.current.trajectory.positions, h.session.scene.frame, ("forward", "up")
            )[1],
        )


async def test_up_arrow_walks_history_and_down_gives_the_draft_back(harness):
    async with harness() as h:
        await h.say("go up")
        await h.say("go left")
        prompt = h.app.query_one(HistoryInput)
        prompt.value = "half-typed"
        await h.pilot.press("up")
        assert prompt.value == "go left"
        await h.pilot.press("up")
        assert prompt.value == "go up"
        await h.pilot.press("up")
        assert prompt.value == "go up"  # stays at the oldest
        await h.pilot.press("down", "down")
        assert prompt.value == "half-typed"


async def test_the_transcript_command_writes_the_conversation(harness, tmp_path):
    async with harness() as h:
        await h.say("go up")
        target = tmp_path / "chat.txt"
        h.app.query_one(HistoryInput).value = f"/transcript {target}"
        await h.pilot.press("enter")
        await h.settle()
        text = target.read_text()
        assert "you: go up" in text
        assert "OK: move up" in text
        assert h.session.cursor == 1  # not sent to the engine


async def test_help_screen_lists_every_binding_id(harness):
    from extract_chat.tui.screens.help import HelpScreen

    async with harness() as h:
        await h.pilot.press("f1")
        await h.pilot.pause()
        assert isinstance(h.app.screen, HelpScreen)
        ids = {b.id for b in h.app.screen._listed_bindings}
        assert {
            "app.quit",
            "app.help",
            "chat.undo",
            "chat.redo",
            "chat.reset",
            "chat.transcript",
        } <= ids
        await h.pilot.press("escape")
        await h.pilot.pause()
        assert h.app.screen is h.app.main_screen


async def test_palette_provider_offers_the_commands_and_runs_one(harness):
    from extract_chat.tui.palette import DialogueCommands

    async with harness() as h:
        await h.say("go up")
        provider = DialogueCommands(h.app.screen)
        hits = [hit async for hit in provider.search("undo")]
        assert hits, "no palette hit for 'undo'"
        hits[0].command()
        await h.settle()
        assert h.session.cursor == 0
        found = [hit.text async for hit in provider.discover()]
        assert "/export FILE [--force] [--ros2-bag]" in found
