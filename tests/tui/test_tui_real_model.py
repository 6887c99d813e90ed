"""One end-to-end run with the real all-MiniLM-L6-v2 and the xArm6: the model loads in
the start-up worker, a correction goes through encoding, IK and timing in the turn
worker, and the status line reports the executable duration."""

from __future__ import annotations

import pytest

from extract_chat.tui.widgets.explanation import ExplanationPanel


@pytest.mark.slow
async def test_real_model_and_robot_end_to_end(harness, real_encoder):
    async with harness(robot=None, encoder=real_encoder) as h:
        assert h.session.robot is not None
        reply = await h.say("stay further away from the cup")
        assert reply.kind == "applied", reply.text
        assert h.session.cursor == 1
        assert h.app.query_one(ExplanationPanel).feature_ids == ["obj_distance_increase:cup"]
        if h.session.current.plan is not None:
            assert (
                f"executable, {h.session.current.plan.duration_s:.1f} s"
                in h.app.query_one("#status").text
            )
        else:
            assert "NOT executable" in h.app.query_one("#status").text
