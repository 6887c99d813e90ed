"""`/run` in the app: a real MuJoCo run in the turn's worker, a progress bar, the Stop key.

The xArm6 is loaded (real Pinocchio plans, real MuJoCo); the language model is the
hashing stand-in (nothing here is about language).
"""

from __future__ import annotations

import threading

import pytest

from extract_chat.dialogue.stop_words import means_stop
from extract_chat.tui.messages import RunProgress, RunStopRequested
from extract_chat.tui.widgets.explanation import ExplanationPanel


async def test_run_replies_in_one_line_shows_progress_and_the_full_report(harness):
    async with harness(robot="xarm6") as h:
        reply = await h.say("/run")
        assert reply.kind == "info", reply.text
        assert reply.text.startswith("ran ") and "in simulation: no contact" in reply.text
        assert reply.run is not None and reply.run.contacts == ()
        progress = [m for m in h.messages if isinstance(m, RunProgress)]
        assert len(progress) >= 10
        assert [m.time_s for m in progress] == sorted(m.time_s for m in progress)
        assert progress[-1].time_s == progress[-1].duration_s
        panel = h.app.query_one(ExplanationPanel)
        assert panel.report_lines == reply.run.lines()
        assert any(line.startswith("largest tool tracking error") for line in panel.report_lines)
        assert not h.screen.has_class("running") and not h.screen.busy
        assert h.session.execution.on_progress is None


@pytest.mark.parametrize("how", ["escape", "ctrl+c", "stop", "STOP!", "no no stop", "halt"])
async def test_the_stop_key_or_a_typed_stop_stops_a_running_motion(harness, how):
    """Typing "stop" during a run used to get "Still working on the last turn" while the arm
    went on; it now stops the run like the Stop key (Escape)."""
    async with harness(robot="xarm6") as h:
        reached, resume = threading.Event(), threading.Event()
        start_view = h.screen._start_run_view

        def start_and_hold():
            """The real run view, whose progress callback waits at a third of the motion
            until the test has pressed the Stop key (the worker thread blocks there)."""
            start_view()
            inner = h.session.execution.on_progress

            def held(progress):
                inner(progress)
                if progress.fraction > 0.33 and not reached.is_set():
                    reached.set()
                    resume.wait(30)

            h.session.execution.on_progress = held

        h.screen._start_run_view = start_and_hold
        before = len(h.turns())
        h.app.query_one("#prompt").value = "/run"
        await h.pilot.press("enter")
        for _ in range(600):
            if reached.is_set():
                break
            await h.pilot.pause(0.01)
        assert reached.is_set() and h.screen.has_class("running")
        if how in ("escape", "ctrl+c"):  # ctrl+c: what a person presses first (it offered to quit)
            await h.pilot.press(how)
        else:
            h.app.query_one("#prompt").value = how
            await h.pilot.press("enter")
        assert [m.reason for m in h.messages if isinstance(m, RunStopRequested)] == ["the Stop key"]
        resume.set()
        await h.settle()
        [done] = h.turns()[before:]
        reply = done.reply
        assert reply.kind == "error" and reply.run.outcome == "stopped"
        assert reply.text.startswith("stopped after") and "the Stop key" in reply.text
        assert reply.run.ran_s < reply.run.planned_duration_s / 2


async def test_run_without_a_robot_is_refused_in_words(harness):
    async with harness() as h:
        reply = await h.say("/run")
        assert reply.kind == "refused" and "no robot" in reply.text
        assert h.app.query_one(ExplanationPanel).report_lines == []


async def test_the_run_report_scrolls_in_the_explanation_panel_instead_of_being_cut(harness):
    """The report is longer than the panel's 14 rows: its last lines (final joints) stay reachable."""
    async with harness(robot="xarm6") as h:
        reply = await h.say("/run")
        panel = h.app.query_one(ExplanationPanel)
        assert panel.report_lines[-1].startswith("final joints")
        await h.pilot.pause()
        assert panel.virtual_size.height > panel.size.height  # longer than the panel
        assert panel.allow_vertical_scroll and panel.max_scroll_y > 0, reply.text
        panel.scroll_end(animate=False)
        await h.pilot.pause()
        assert panel.scroll_y == panel.max_scroll_y
        assert h.app.focused is h.app.query_one("#prompt")  # the panel never takes the keyboard


@pytest.mark.parametrize("line", ["stop", "Stop!", "stop it", "please stop", "no, stop", "halt", "abort", "wait",
                                  "emergency stop", "stop the arm", "STOP NOW"])
def test_lines_that_mean_stop(line):
    assert means_stop(line)


@pytest.mark.parametrize("line", ["stop near the cup", "go up", "don't stop so close to the bowl", "slower",
                                  "stop being so slow"])
def test_lines_that_do_not_mean_stop_now(line):
    assert not means_stop(line)


async def test_ctrl_c_outside_a_run_still_offers_to_quit(harness):
    async with harness() as h:
        await h.pilot.press("ctrl+c")
        await h.pilot.pause()
        assert h.app.is_running and not [m for m in h.messages if isinstance(m, RunStopRequested)]
        assert any("ctrl+q" in str(n.message) for n in h.app._notifications), list(h.app._notifications)


def hold_runs_at_a_third(h):
    """Every run's progress callback waits at a third of the motion until the run is asked
    to stop (at most 30 s): the worker thread blocks there, so the test's keys arrive
    while the arm moves, however loaded the machine. Returns the event set on arrival."""
    reached = threading.Event()
    start_view = h.screen._start_run_view

    def start_and_hold():
        start_view()
        inner = h.session.execution.on_progress

        def held(progress):
            inner(progress)
            if progress.fraction > 0.33 and not reached.is_set():
                reached.set()
                signal = h.session.execution._active
                for _ in range(3000):
                    if signal is None or signal.is_set():
                        break
                    threading.Event().wait(0.01)

        h.session.execution.on_progress = held

    h.screen._start_run_view = start_and_hold
    return reached


async def wait_for(h, event):
    for _ in range(3000):
        if event.is_set():
            return
        await h.pilot.pause(0.01)
    raise AssertionError("the run never reached a third of the motion")


async def test_stop_typed_key_by_key_stops_the_run(harness):
    """As a person types it: keys into whatever has the focus, then Enter (the tests above
    set the prompt's value directly, which works even when the prompt has no focus)."""
    async with harness(robot="xarm6") as h:
        reached = hold_runs_at_a_third(h)
        before = len(h.turns())
        h.app.query_one("#prompt").value = "/run"
        await h.pilot.press("enter")
        await wait_for(h, reached)
        await h.pilot.press(*"stop", "enter")
        await h.settle()
        [done] = h.turns()[before:]
        assert done.reply.run.outcome == "stopped", done.reply.text
        assert done.reply.run.ran_s < done.reply.run.planned_duration_s / 2
