"""What one line produced: the `Reply` shown to the person and its turn record.

Every reply carries a `turn` dict with the recording schema's fields (what was said,
what the matcher saw, what was decided, the trajectory after it), and the session tells
its observers about each reply, so recording lives outside the dialogue.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from extract_chat.language.matcher import MatchResult
from extract_chat.scene import Trajectory

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session


@dataclass(frozen=True)
class Reply:
    kind: str
    """applied | question | refused | info | error"""
    text: str
    match: MatchResult | None = None
    turn: dict = field(default_factory=dict)
    quit: bool = False
    run: object | None = None
    """`/run`'s `execution.RunReport` (the full report, for the explanation panel and the recorder)."""

    def to_json(self) -> dict:
        out = {"kind": self.kind, "text": self.text}
        if self.match is not None:
            out.update(self.match.to_json())
        for key in ("decision", "effect", "executable", "duration_s", "index", "resolved_from", "explanation"):
            if key in self.turn:
                out[key] = self.turn[key]
        if self.run is not None:
            out["run"] = self.run.to_json()
        if self.turn:
            out["turn_kind"] = self.turn.get("kind")
            out["features"] = self.turn.get("features", [])
        return out


def record(session: Session, reply_kind: str, text: str, *, match: MatchResult | None = None,
           utterance: str = "", kind: str = "correction", decision: str = "info", reason: str | None = None,
           question: str | None = None, answer_to: int | None = None, effect: str | None = None,
           executable: bool | None = None, duration_s: float | None = None, features=None,
           template_edit: dict | None = None, quit: bool = False, measures: dict | None = None,
           notes: list | None = None, amounts: list | None = None, resolved_from: int | None = None,
           explanation: str | None = None) -> Reply:
    """The reply, with its turn record appended to `session.turns` (state read after the change)."""
    if reply_kind == "question":
        question = text
    snap = session.current
    mj = match.to_json() if match is not None else {}
    feats = features if features is not None else mj.get("features", [])
    plan = snap.plan
    version = session.matcher.pack.version
    turn = {
        "index": len(session.turns),
        "utterance": utterance,
        "kind": kind,
        "decision": decision,
        "reason": reason,
        "reply": text,
        "features": feats,
        "candidates": mj.get("candidates", []),
        "confidence": mj.get("confidence"),
        "phrase": mj.get("phrase"),
        "question": question,
        "answer_to": answer_to,
        # a follow-up ("more", "too much"): the turn it was read against, and how
        "resolved_from": resolved_from,
        "explanation": explanation,
        "intensity": feats[0].get("intensity") if feats else None,
        "template_version": version,
        "effect": effect,
        "executable": executable if executable is not None else (None if session.robot is None else plan is not None),
        "duration_s": duration_s if duration_s is not None else (None if plan is None else float(plan.duration_s)),
        "trajectory": trajectory_dict(snap.trajectory),
        "cursor": session.cursor,
        # what the change did, as numbers (e.g. closest_after, scoop_depth_m) and warnings
        "measures": measures or {},
        "notes": notes or [],
        # each explicit amount: its words, the feature, asked / reached, capped and why
        "amounts": amounts or [],
    }
    if template_edit is not None:
        turn["template_edit"] = dict(template_edit, template_version=version)
    session.turns.append(turn)
    return Reply(reply_kind, text, match, turn, quit)


def trajectory_dict(t: Trajectory) -> dict:
    return {
        "positions": t.positions.tolist(),
        "speed": None if t.speed is None else t.speed.tolist(),
        "orientations": None if t.orientations is None else t.orientations.tolist(),
    }
