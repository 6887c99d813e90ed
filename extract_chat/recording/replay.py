"""Replay a recorded session, and rematch its corrections against today's templates.

Why it is built this way:
- Replay reads only the `/turns` records (`read_session`); it never re-runs the dialogue,
  so what it shows is what the person saw, and a file cut mid-session still replays up
  to its last complete turn.
- Rematch compares *matcher decisions*, not dialogue outcomes: act on which features,
  ask, or refuse. A recorded "rejected" (the robot stage refused an applied match) is
  the matcher acting, so it compares as "applied"; the robot is not re-run. Only turns
  whose own words went through the matcher are rematched: a turn with recorded
  candidates. A number or "yes" picking an option has none and is skipped, a
  rephrasing after "no" has them and is rematched.
- A line the chat asks about because it names no direction or no object ("adjust it",
  "move closer") is read the same way here (`dialogue.questions.ask_what_is_missing`),
  so a rematch never reports the embedding's guess as a changed decision.
- A follow-up ("more", "too much", "no, left") means nothing alone, so it is not matched
  alone: it is re-resolved (`dialogue.followups.resolve`) against the change it was
  read against then, rebuilt from the recorded turn it names in `resolved_from`.
- All of a session's utterances are matched in one model call (`Matcher.match_many`)
  against the scene recovered from the log. Turns after a `/load` were about another
  scene, which the log does not hold; they are skipped and counted.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from extract_chat.errors import UserInputError
from extract_chat.recording.reader import SessionLog
from extract_chat.recording.schemas import TURN_REQUIRED_KEYS
from extract_chat.scene import Scene

ACT, ASK, OUT_OF_SCOPE = "applied", "clarified", "out_of_scope"
"""The three matcher decisions a turn can be compared on."""


@dataclass(frozen=True)
class Decision:
    """What the matcher decided for one utterance: act on features, ask, or refuse."""

    kind: str
    """ACT | ASK | OUT_OF_SCOPE"""
    features: tuple[str, ...] = ()
    """Feature ids acted on (empty unless ACT)."""
    reason: str | None = None
    """Why it asked ("low_confidence", "opposites"), else None."""
    confidence: float | None = None

    def same_as(self, other: Decision) -> bool:
        """Equal decisions: same kind, and for ACT the same features (confidence aside)."""
        return self.kind == other.kind and (self.kind != ACT or self.features == other.features)

    def label(self) -> str:
        if self.kind == ACT:
            conf = "" if self.confidence is None else f" ({self.confidence:.2f})"
            return f"applied {' + '.join(self.features)}{conf}"
        if self.kind == ASK:
            conf = "" if self.confidence is None else f", {self.confidence:.2f}"
            return f"clarified ({self.reason or 'unsure'}{conf})"
        return "out of scope"

    def to_json(self) -> dict:
        return {
            "decision": self.kind,
            "features": list(self.features),
            "reason": self.reason,
            "confidence": self.confidence,
        }


@dataclass(frozen=True)
class Rematch:
    """One recorded turn matched again: what was decided then and what is decided now."""

    turn: dict
    old: Decision
    new: Decision

    @property
    def changed(self) -> bool:
        return not self.old.same_as(self.new)

    def to_json(self) -> dict:
        return {
            "index": self.turn["index"],
            "utterance": self.turn["utterance"],
            "changed": self.changed,
            "old": self.old.to_json(),
            "new": self.new.to_json(),
        }


@dataclass(frozen=True)
class RematchReport:
    rematches: tuple[Rematch, ...]
    skipped_after_load: int
    template_version: str

    @property
    def changed(self) -> tuple[Rematch, ...]:
        return tuple(r for r in self.rematches if r.changed)


# --- reading turns --------------------------------------------------------------------


def scene_of(log: SessionLog) -> Scene:
    """The scene the session started on, rebuilt from the recorded scene file."""
    from extract_chat.formats.scene_files import scene_from_dict

    doc = log.scene_json
    if doc is None:
        raise UserInputError(
            f"{log.path}: the recording ends before its scene was written; nothing to rematch"
        )
    return scene_from_dict(doc, name=log.session.get("scene", "recorded scene"))


def task_of(log: SessionLog, override: str | None = None) -> str:
    """The task pack the session used (the --task override wins)."""
    if override:
        return override
    context = log.metadata.get("extract_chat.context", {})
    return log.session.get("task") or context.get("task") or "manipulation"


def is_applied_followup(turn: dict) -> bool:
    """A follow-up that acted (applied, or refused by the robot stage) on a recorded change."""
    return (turn.get("kind") == "followup" and turn.get("decision") in ("applied", "rejected")
            and turn.get("resolved_from") is not None)


def was_matched(turn: dict) -> bool:
    """Did the matcher score this turn's own words? (A picked number or 'yes' was not.)"""
    return turn.get("kind") in ("correction", "answer") and bool(turn.get("candidates"))


def recorded_decision(turn: dict) -> Decision:
    """The matcher decision a recorded (matched) turn shows."""
    decision = turn.get("decision")
    confidence = turn.get("confidence")
    if decision in ("applied", "rejected"):
        ids = tuple(f["id"] for f in turn.get("features") or ())
        conf = min(
            (
                f["confidence"]
                for f in turn.get("features") or ()
                if f.get("confidence") is not None
            ),
            default=confidence,
        )
        return Decision(ACT, ids, None, conf)
    if decision == "out_of_scope" or (decision == "refused" and turn.get("reason") == "unsupported"):
        # a line refused whole as unsupported ("pick up the apple", "the cpu") with nothing
        # to offer is the matcher's out_of_scope (`decision_of`), not a question
        return Decision(OUT_OF_SCOPE, (), "out_of_scope", confidence)
    return Decision(ASK, (), turn.get("reason"), confidence)


def decision_of(result) -> Decision:
    """The Decision of a fresh `MatchResult`."""
    if result.out_of_scope:
        return Decision(OUT_OF_SCOPE, (), "out_of_scope", result.confidence)
    if result.needs_clarification or not result.features:
        return Decision(ASK, (), result.reason, result.confidence)
    ids = tuple(f.feature.id for f in result.features)
    return Decision(ACT, ids, None, min(float(f.confidence) for f in result.features))


def matched_turns(log: SessionLog) -> tuple[list[dict], int]:
    """The turns to rematch, and how many matched turns were skipped after a /load."""
    out: list[dict] = []
    skipped = 0
    loaded = False
    for turn in log.turns:
        if (
            turn.get("kind") == "command"
            and str(turn.get("utterance", "")).startswith("/load")
            and turn.get("decision") == "info"
        ):
            loaded = True
        if not (was_matched(turn) or is_applied_followup(turn)):
            continue
        if loaded:
            skipped += 1
        else:
            out.append(turn)
    return out, skipped


def rematch_turns(turns: Sequence[dict], matcher, scene: Scene, context: Sequence[dict] = ()) -> list[Rematch]:
    """Match the turns' utterances again with `matcher` (one model call); follow-ups are
    re-resolved against the recorded turns in `context` (the whole session)."""
    if not turns:
        return []
    from extract_chat.dialogue.questions import ask_what_is_missing

    features = matcher.index(scene).features
    names = [o.name for o in scene.objects]
    plain = [t for t in turns if not is_applied_followup(t)]
    results = matcher.match_many([t["utterance"] for t in plain], scene) if plain else []
    new = {id(t): decision_of(ask_what_is_missing(r, features, names)) for t, r in zip(plain, results, strict=True)}
    by_index = {t.get("index"): t for t in (context or turns)}
    for t in turns:
        if is_applied_followup(t):
            new[id(t)] = resolve_followup(t, by_index.get(t["resolved_from"]), matcher, scene)
        elif t.get("resolved_from") is not None and new[id(t)].kind != ACT:
            # "now right by the same amount": the chat matched the direction alone (`corrections.correct`)
            from extract_chat.dialogue.followups import without_same_amount

            alone = without_same_amount(t["utterance"], _change_of(by_index.get(t["resolved_from"]), features))
            if alone is not None:
                retry = decision_of(ask_what_is_missing(matcher.match(alone, scene), features, names))
                new[id(t)] = retry if retry.kind == ACT else new[id(t)]
    return [Rematch(t, recorded_decision(t), new[id(t)]) for t in turns]


def _change_of(source: dict | None, features):
    """The change a recorded turn made, as the follow-up reader takes it (None: unknown)."""
    from extract_chat.dialogue.followups import Change
    from extract_chat.language.matcher import FeatureMatch

    by_id = {f.id: f for f in features}
    recorded = (source or {}).get("features") or ()
    if not recorded or not all(f.get("id") in by_id for f in recorded):
        return None
    return Change(int(source["index"]), str(source.get("utterance", "")), tuple(
        FeatureMatch(by_id[f["id"]], float(f.get("confidence") or 0.0), str(f.get("phrase") or ""),
                     intensity=float(f.get("intensity") or 1.0), amount=f.get("amount"), factor=f.get("factor"),
                     min_distance=f.get("min_distance"), amount_words=str(f.get("amount_words") or ""))
        for f in recorded))


def resolve_followup(turn: dict, source: dict | None, matcher, scene: Scene) -> Decision:
    """A recorded follow-up read again against the change its source turn made."""
    from extract_chat.dialogue.followups import resolve

    features = matcher.index(scene).features
    last = _change_of(source, features)
    names = [o.name for o in scene.objects]
    resolved = resolve(turn["utterance"], last, features, names, lambda text: matcher.match(text, scene),
                       scene=scene)
    if resolved is None:  # no longer read as a follow-up: what the words alone decide, as the chat reads them
        from extract_chat.dialogue.questions import ask_what_is_missing

        return decision_of(ask_what_is_missing(matcher.match(turn["utterance"], scene), features, names))
    res, _ = resolved
    if res.action in ("apply", "replace"):
        return Decision(ACT, tuple(m.feature.id for m in res.matches), None,
                        min((float(m.confidence) for m in res.matches), default=None))
    return Decision(ASK, (), f"follow-up: {res.action}", None)


def rematch_log(log: SessionLog, matcher) -> RematchReport:
    """Every matched turn of the session against `matcher`'s templates and model."""
    turns, skipped = matched_turns(log)
    rematches = rematch_turns(turns, matcher, scene_of(log), log.turns) if turns else []
    return RematchReport(tuple(rematches), skipped, matcher.pack.version)


# --- showing turns --------------------------------------------------------------------

_SUMMARY_KEYS = tuple(k for k in TURN_REQUIRED_KEYS if k != "trajectory")
"""Every turn field but the trajectory (replay prints a waypoint count instead)."""


def turn_summary(turn: dict) -> dict:
    """A turn without its trajectory (one JSON line stays readable), waypoints counted."""
    out = {k: turn.get(k) for k in _SUMMARY_KEYS}
    trajectory = turn.get("trajectory") or {}
    out["waypoints"] = len(trajectory.get("positions") or ())
    return out


def format_turn(turn: dict) -> str:
    """A few plain lines: what was said, what was decided, what was answered."""
    head = f"#{turn.get('index')} {turn.get('kind')}: {turn.get('utterance')}"
    if turn.get("answer_to") is not None:
        head += f"   (answer to #{turn['answer_to']})"
    parts = [str(turn.get("decision"))]
    if turn.get("reason") and turn.get("decision") in (
        "clarified",
        "rejected",
        "refused",
        "out_of_scope",
    ):
        parts.append(f"({turn['reason']})")
    ids = [f["id"] for f in turn.get("features") or ()]
    if ids:
        parts.append(" + ".join(ids))
    if turn.get("confidence") is not None:
        parts.append(f"confidence {turn['confidence']:.2f}")
    top = ", ".join(f"{c['id']} {c['score']:.2f}" for c in (turn.get("candidates") or ())[:3])
    if top:
        parts.append(f"top: {top}")
    lines = [head, "    " + " ".join(parts)]
    if turn.get("reply"):
        lines.append(f"    assistant: {turn['reply']}")
    return "\n".join(lines)


def format_run(run: dict) -> str:
    """A recorded run: its number, backend and one- or two-line summary, contacts listed."""
    lines = [f"run {run.get('run')} ({run.get('backend')}, {run.get('outcome')}): {run.get('summary')}"]
    if run.get("after_turn") is None and run.get("utterances"):  # `extract-chat run`: no turns of its own
        lines.append("    after: " + ", ".join(repr(u) for u in run["utterances"]))
    for c in run.get("contacts") or ():
        lines.append(f"    contact: {c.get('link')} touched {c.get('other')} at t = {float(c.get('start_s', 0)):.2f} s, "
                     f"{float(c.get('max_depth_m', 0)) * 1000:.1f} mm deep")
    return "\n".join(lines)


def run_summary(run: dict) -> dict:
    """A run record without its full report lines (one JSON line stays readable)."""
    return {"record": "run", **{k: v for k, v in run.items() if k != "lines"}}


def interleave_runs(turns: Sequence[dict], runs: Sequence[dict]) -> list[tuple[str, dict]]:
    """("turn", t) and ("run", r) in session order: each run after the turn it followed."""
    out: list[tuple[str, dict]] = [("run", r) for r in runs if r.get("after_turn") is None]
    pending = [r for r in runs if r.get("after_turn") is not None]
    for turn in turns:
        out.append(("turn", turn))
        out += [("run", r) for r in pending if r["after_turn"] == turn.get("index")]
    shown = {id(r) for kind, r in out if kind == "run"}
    out += [("run", r) for r in runs if id(r) not in shown]  # after a turn the file lost
    return out


def format_rematch(report: RematchReport) -> Iterable[str]:
    for r in report.changed:
        yield f"#{r.turn['index']} {r.turn['utterance']!r}: {r.old.label()} -> {r.new.label()}"
    n, k = len(report.rematches), len(report.changed)
    summary = (
        f"{k} of {n} recorded correction{'s' if n != 1 else ''} decide differently with templates "
        f"version {report.template_version}"
        if k
        else f"all {n} recorded correction{'s' if n != 1 else ''} decide as recorded with templates "
        f"version {report.template_version}"
    )
    if report.skipped_after_load:
        summary += (
            f" ({report.skipped_after_load} after a /load skipped: their scene is not in the log)"
        )
    yield summary


__all__ = [
    "ACT",
    "ASK",
    "OUT_OF_SCOPE",
    "Decision",
    "Rematch",
    "RematchReport",
    "decision_of",
    "format_rematch",
    "format_run",
    "format_turn",
    "interleave_runs",
    "is_applied_followup",
    "matched_turns",
    "recorded_decision",
    "rematch_log",
    "rematch_turns",
    "resolve_followup",
    "run_summary",
    "scene_of",
    "task_of",
    "turn_summary",
    "was_matched",
]
