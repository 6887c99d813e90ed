"""Follow-up amounts in the app, driven by its pilot with the real model: the chat reads
"again", "less, only 1 cm" and "no, the other way, 2 cm" against the change in effect with the
same dialogue code as `correct` (`dialogue.followups.resolve`), and the explanation panel
says how each was read. `correct` is run on the same lines and must end on the same path."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from extract_chat.tui.widgets.explanation import ExplanationPanel

ROOT = Path(__file__).resolve().parents[2]
# "no, the other way": without a word of a mistake it is asked (on top, or instead?)
LINES = ["raise it by 3 cm", "again", "less, only 1 cm", "no, the other way, 2 cm", "half as much again"]
UP = 2


async def test_follow_up_amounts_in_the_chat_match_correct(harness, real_encoder, capsys):
    from extract_chat import cli

    async with harness(encoder=real_encoder) as h:
        start = h.session.current.trajectory.positions[-1, UP]
        heights = []
        replies = []
        for line in LINES:
            replies.append(await h.say(line))
            heights.append(h.session.current.trajectory.positions[-1, UP] - start)
        assert [r.kind for r in replies] == ["applied"] * len(LINES), [r.text for r in replies]
        # 3 cm; again: 6; only 1 cm: 3 + 1 (replaces the repeat); no, the other way, 2 cm: 3 - 2; half of it on top
        np.testing.assert_allclose(heights, [0.03, 0.06, 0.04, 0.01, 0.0], atol=1e-3)
        panel = h.app.query_one(ExplanationPanel)
        assert panel.resolution == replies[-1].turn["explanation"] and "adds half" in panel.resolution
        chat_path = h.session.current.trajectory.positions.copy()

    assert cli.main(["correct", str(ROOT / "scenes" / "demo.json"), *LINES, "--robot", "none", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert [t.get("kind", "correction") for t in out["turns"]] == ["correction"] + ["followup"] * 4
    np.testing.assert_allclose(np.asarray(out["trajectory"])[:, :3], chat_path, atol=1e-9)
