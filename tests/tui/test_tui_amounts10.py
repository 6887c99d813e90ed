"""Round 10's amounts in the app, driven by its pilot with the real model and the xArm6 stage of the
demo scene: a conversation as a person types it (fresh wordings, in no data file), the path and the
turn record read after each turn. The chat and `correct` share the dialogue code; the question and
answer turns ("how many centimetres?" then "3") only the chat has."""

from __future__ import annotations

import numpy as np

UP, LEFT = 2, 1

# (line, reply kind, height change since the start [m] after it)
HEIGHTS = [
    ("nudge it up centimetres", "question", 0.0),  # how many? (the usual 7 cm step went before)
    ("3", "applied", 0.03),  # the answer completes the line
    ("another 2", "applied", 0.05),  # the unit of the change it repeats
    ("still too low, one more cm that way", "applied", 0.06),
]


async def test_amounts_asked_answered_and_carried_in_the_chat(harness, real_encoder):
    async with harness(encoder=real_encoder) as h:
        start = h.session.current.trajectory.positions[:, UP].copy()
        got = []
        for line, _kind, _ in HEIGHTS:
            reply = await h.say(line)
            shift = float(np.median(h.session.current.trajectory.positions[5:, UP] - start[5:]))
            got.append((reply.kind, round(shift, 4)))
        assert [k for k, _ in got] == [k for _, k, _ in HEIGHTS], got
        np.testing.assert_allclose([s for _, s in got], [s for *_, s in HEIGHTS], atol=1.5e-3)
        records = [t.get("amounts") for t in h.session.turns]
        assert records[0][0]["status"] == "asked"
        assert [r[0]["status"] for r in records[1:]] == ["applied"] * 3


async def test_a_factor_of_the_speed_now_in_the_chat(harness, real_encoder):
    async with harness(encoder=real_encoder) as h:
        def speed() -> float:  # no robot stage here: the timing scale (`evaluation.amounts._speed_ratio`)
            s = h.session.current.trajectory.speed
            return 1.0 if s is None else float(np.mean(s))

        first = await h.say("drop to half speed")
        assert first.kind == "applied", first.text
        np.testing.assert_allclose(speed(), 0.5, rtol=0.05)
        second = await h.say("hmm ok now twice that speed")  # back to the speed before
        assert second.kind == "applied" and "speed it has now" in second.text, second.text
        np.testing.assert_allclose(speed(), 1.0, rtol=0.05)
        third = await h.say("double it")  # twice the change or twice the speed? asked, nothing moves
        assert third.kind == "question", third.text
