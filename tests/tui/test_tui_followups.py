"""Follow-ups in the app, driven by its pilot with the real model: the same engine reads
"more", "too much", "right" and "undo that" against the conversation, and the explanation
panel says how a follow-up was resolved."""

from __future__ import annotations

import numpy as np

from extract_chat.tui.widgets.explanation import ExplanationPanel


async def test_follow_ups_answers_and_undo_in_words_through_the_app(harness, real_encoder):
    async with harness(encoder=real_encoder) as h:
        start = h.session.current.trajectory.positions.copy()
        assert (await h.say("go up")).kind == "applied"
        more = await h.say("a bit more")
        assert more.turn["kind"] == "followup" and more.turn["resolved_from"] == 0
        panel = h.app.query_one(ExplanationPanel)
        assert panel.feature_ids == ["z_cart_increase"]
        assert panel.resolution == "'a bit more' repeats: move up (turn 1)"
        back = await h.say("too much")
        assert abs(back.turn["features"][0]["intensity"] - 0.35) < 1e-9 and h.session.cursor == 2
        assert (await h.say("undo that")).turn["decision"] == "undo"
        assert (await h.say("undo that")).turn["decision"] == "undo"
        np.testing.assert_allclose(h.session.current.trajectory.positions, start)
        question = await h.say("shift it sideways")
        assert question.kind == "question" and h.session.cursor == 0
        answer = await h.say("right")
        assert panel.feature_ids == ["y_cart_increase"] and answer.turn["answer_to"] == 5
        thanks = await h.say("thanks")
        assert thanks.turn["decision"] == "info" and h.session.cursor == 1
