"""Round 9's follow-up amounts in the app, driven by its pilot with the real model and the xArm6
stage of the demo scene: a conversation as a person types it, each line read against the change in
effect (`dialogue.followups`), the path measured after each turn. `correct` is run on the same
lines and must end on the same path (the chat and the command share the dialogue code)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
UP = 2

# (line, reply kind, height change since the start [m] after it); each follow-up is about the change in
# effect, which after "1 cm the other way" is that 1 cm down
HEIGHTS = [
    ("lift it 3 cm", "applied", 0.03),
    ("another 2 of those", "applied", 0.05),  # the last change's unit
    ("half that", "question", 0.05),  # on top or instead? asked, nothing moves
    ("a bit less", "applied", 0.04),  # the 2 cm more made half as big
    ("whoa, bit too far, 1 cm the other way", "applied", 0.03),  # back from where it is now
    ("overdid it, knock 5 mm off that", "applied", 0.035),  # of the 1 cm down
]


async def test_follow_up_amounts_of_a_height_in_the_chat(harness, real_encoder, capsys):
    from extract_chat import cli

    async with harness(encoder=real_encoder) as h:
        start = h.session.current.trajectory.positions[:, UP].copy()
        got = []
        for line, _kind, _ in HEIGHTS:
            reply = await h.say(line)
            shift = float(np.median(h.session.current.trajectory.positions[5:, UP] - start[5:]))
            got.append((reply.kind, round(shift, 4)))
        assert [k for k, _ in got] == [k for _, k, _ in HEIGHTS], got
        np.testing.assert_allclose([s for _, s in got], [s for *_, s in HEIGHTS], atol=1.5e-3)
        chat_path = h.session.current.trajectory.positions.copy()

    lines = [line for line, kind, _ in HEIGHTS if kind == "applied"]
    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *lines, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], chat_path, atol=1e-9)


async def test_room_after_a_change_away_is_more_of_it_in_the_chat(harness, real_encoder):
    async with harness(encoder=real_encoder) as h:
        cup = next(o for o in h.session.scene.objects if o.name == "cup").position
        closest = lambda: float(np.min(np.linalg.norm(h.session.current.trajectory.positions - cup, axis=1)))  # noqa: E731
        before = closest()
        first = await h.say("keep 2 cm further from the cup")
        assert first.kind == "applied", first.text
        second = await h.say("a touch more room, say 1 cm")
        assert second.kind == "applied", second.text
        np.testing.assert_allclose(closest() - before, 0.03, atol=3e-3)
        third = await h.say("the other way, 1 cm")  # on top or instead? asked
        assert third.kind == "question", third.text
