"""The conversation as a state machine: corrections, questions, learning, undo.

No UI here: the Textual app and `chat --headless` both drive `Session.handle(line)` and
show the `Reply` it returns. Why it is shaped like this:
- History is a list of snapshots (trajectory, task state, robot plan) with a cursor, so
  undo/redo/reset are cursor moves and can never corrupt a trajectory.
- The matcher decides *whether* to ask (its policy is shared with `match`/`correct`);
  the session decides *how* to ask and how to read the answer (a number, yes/no, the
  feature's words, or a rephrasing).
- Every reply carries a `turn` record (the recording schema's fields) and observers are
  told about it, so recording lives outside this module.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from extract_chat.deformation.profiles import format_length
from extract_chat.dialogue import commands
from extract_chat.errors import ExtractChatError, InfeasibleTrajectory, UserInputError
from extract_chat.features.model import Feature
from extract_chat.features.templates import add_phrase, forget_phrase, load_pack
from extract_chat.language.intensity import parse_modifiers
from extract_chat.language.matcher import (
    FeatureMatch,
    Matcher,
    MatchResult,
    clean_utterance,
    describe,
)
from extract_chat.pipeline import apply_matches
from extract_chat.scene import Scene, Trajectory, name_key

YES = {"yes", "y", "yeah", "yep", "sure", "ok", "okay", "correct", "right", "please", "yes please", "do it"}
NO = {"no", "n", "nope", "none", "neither", "none of them", "no thanks", "wrong", "not that"}
CANCEL = {"cancel", "never mind", "nevermind", "forget it", "stop", "skip"}
_ORDINALS = {"first": 1, "second": 2, "third": 3, "1st": 1, "2nd": 2, "3rd": 3, "one": 1, "two": 2, "three": 3}

OPPOSITE_LEARN_MARGIN = 0.05
"""A phrase is refused for sitting nearer its feature's opposite only by more than this."""



@dataclass(frozen=True)
class Snapshot:
    trajectory: Trajectory
    state: Mapping[str, float]
    plan: object | None
    """The robot stage's `RobotPlan` for this trajectory (None without a robot)."""
    label: str
    problem: str | None = None
    """Why the robot cannot execute this trajectory (initial trajectories only)."""


@dataclass(frozen=True)
class Reply:
    kind: str
    """applied | question | refused | info | error"""
    text: str
    match: MatchResult | None = None
    turn: dict = field(default_factory=dict)
    quit: bool = False

    def to_json(self) -> dict:
        out = {"kind": self.kind, "text": self.text}
        if self.match is not None:
            out.update(self.match.to_json())
        for key in ("decision", "effect", "executable", "duration_s", "index"):
            if key in self.turn:
                out[key] = self.turn[key]
        return out


@dataclass(frozen=True)
class _Clarify:
    utterance: str
    result: MatchResult
    options: tuple[Feature, ...]
    turn_index: int


@dataclass(frozen=True)
class _Rephrase:
    utterance: str
    turn_index: int


@dataclass(frozen=True)
class _LearnOffer:
    phrase: str
    feature: Feature


class Session:
    """One conversation about one scene's trajectory."""

    def __init__(
        self,
        scene: Scene,
        matcher: Matcher,
        *,
        robot=None,
        task: str = "manipulation",
        templates_dir: Path | None = None,
        rate_hz: float = 100.0,
        planner: Callable | None = None,
    ):
        self.scene = scene
        self.matcher = matcher
        self.robot = robot
        self.task = task
        self.templates_dir = templates_dir
        self.rate_hz = rate_hz
        self._planner = planner
        self.observers: list[Callable[[Reply], None]] = []
        self.turns: list[dict] = []
        self._pending: _Clarify | _Rephrase | _LearnOffer | None = None
        self.history: list[Snapshot] = [self._initial_snapshot()]
        self.cursor = 0

    # --- state -------------------------------------------------------------------------

    @property
    def current(self) -> Snapshot:
        return self.history[self.cursor]

    @property
    def previous(self) -> Snapshot | None:
        return self.history[self.cursor - 1] if self.cursor > 0 else None

    @property
    def initial(self) -> Snapshot:
        return self.history[0]

    @property
    def pending_question(self) -> bool:
        return isinstance(self._pending, _Clarify | _Rephrase | _LearnOffer)

    def _plan(self, trajectory: Trajectory):
        if self.robot is None:
            return None
        if self._planner is not None:
            return self._planner(self.robot, self.scene, trajectory, rate_hz=self.rate_hz)
        from extract_chat.kinematics.plan import plan_trajectory

        return plan_trajectory(self.robot, self.scene, trajectory, rate_hz=self.rate_hz)

    def _plan_or_problem(self, trajectory: Trajectory):
        """(plan, None), or (None, why the robot cannot execute it)."""
        try:
            return self._plan(trajectory), None
        except InfeasibleTrajectory as err:
            return None, str(err)

    def _initial_snapshot(self) -> Snapshot:
        plan, problem = self._plan_or_problem(self.scene.trajectory)
        return Snapshot(self.scene.trajectory, MappingProxyType({}), plan, "initial", problem)

    # --- entry point -----------------------------------------------------------------

    def handle(self, line: str) -> Reply:
        """One line from the person -> one reply (never raises for user mistakes)."""
        try:
            reply = self._dispatch(line)
        except ExtractChatError as err:
            reply = self._reply("error", str(err), utterance=line, kind="command", decision="error", reason=str(err))
        for observer in list(self.observers):
            observer(reply)
        return reply

    def _dispatch(self, line: str) -> Reply:
        if not isinstance(line, str) or not line.strip():
            return self._reply("error", "Type a correction (e.g. 'go a bit lower') or /help.",
                               utterance="", kind="command", decision="error", reason="empty")
        stripped = " ".join(line.split())
        parsed = commands.parse(stripped)
        if parsed is not None:
            self._pending = None
            return self._command(parsed, stripped)
        text = clean_utterance(line)
        pending, self._pending = self._pending, None
        if isinstance(pending, _Clarify):
            return self._answer(pending, text)
        if isinstance(pending, _Rephrase):
            return self._correction(text, learn_from=pending.utterance, answer_to=pending.turn_index)
        if isinstance(pending, _LearnOffer):
            word = text.lower().strip(" .!")
            if word in YES:
                return self._learn(pending.feature, pending.phrase, utterance=text)
            if word in NO or word in CANCEL:
                return self._reply("info", "OK, I won't remember it.", utterance=text, kind="answer", decision="info")
        return self._correction(text)

    # --- corrections -------------------------------------------------------------------

    def _correction(self, text: str, *, learn_from: str | None = None, answer_to: int | None = None) -> Reply:
        result = self.matcher.match(text, self.scene)
        if result.out_of_scope:
            return self._reply("refused", f"That's not something I can do to the motion. {result.question}",
                               match=result, utterance=text, decision="out_of_scope", reason="out_of_scope",
                               answer_to=answer_to)
        if result.needs_clarification:
            options = self._options(result)
            self._pending = _Clarify(learn_from or text, result, options, len(self.turns))
            return self._reply("question", self._question(result, options), match=result, utterance=text,
                               decision="clarified", reason=result.reason, question=None, answer_to=answer_to)
        return self._apply(text, result, result.features, learn_from=learn_from, answer_to=answer_to)

    def _options(self, result: MatchResult) -> tuple[Feature, ...]:
        n = 2 if result.reason == "opposites" else 3
        seen: list[Feature] = []
        for c in result.candidates:
            if all(c.feature.id != f.id for f in seen):
                seen.append(c.feature)
            if len(seen) == n:
                break
        return tuple(seen)

    def _question(self, result: MatchResult, options: tuple[Feature, ...]) -> str:
        listed = ", ".join(f"{i}) {describe(f)}" for i, f in enumerate(options, 1))
        head = ("That could go either way." if result.reason == "opposites" else "I'm not sure what you mean.")
        return f"{head} Did you mean {listed}? (a number, 'no' to say it differently, or 'cancel')"

    def _apply(self, text: str, result: MatchResult | None, matches, *, learn_from: str | None = None,
               answer_to: int | None = None, kind: str = "correction") -> Reply:
        before = self.current
        applied = apply_matches(self.scene, before.trajectory, matches, before.state)
        if not _changed(before, applied):
            why = "; ".join(applied.notes) or "the path is already there"
            return self._reply("refused", f"That would not change the motion ({why}), so I left it as it is.",
                               match=result, utterance=text, decision="refused", reason="no change", kind=kind,
                               effect=applied.effect, answer_to=answer_to, features=[m.to_json() for m in matches])
        try:
            plan = self._plan(applied.trajectory)
        except InfeasibleTrajectory as err:
            reason = f"The robot can't do that: {err}. I kept the previous trajectory."
            return self._reply("refused", reason, match=result, utterance=text, decision="rejected", kind=kind,
                               reason=str(err), effect=applied.effect, answer_to=answer_to, executable=False,
                               features=[m.to_json() for m in matches])
        self.history = self.history[: self.cursor + 1]
        self.history.append(Snapshot(applied.trajectory, applied.state, plan, applied.effect))
        self.cursor += 1
        names = " then ".join(describe(m.feature) + _how_much(m) for m in matches)
        text_out = f"OK: {names}. {applied.effect[0].upper() + applied.effect[1:]}."
        if applied.notes:
            text_out += " Note: " + "; ".join(applied.notes) + "."
        if plan is not None:
            text_out += f" Executable, {plan.duration_s:.1f} s."
            if getattr(plan, "notes", ()):
                text_out += " (" + "; ".join(plan.notes) + ")"
        if learn_from is not None and len(matches) == 1:
            phrase = generalise(learn_from, matches[0].feature)
            if phrase is not None:
                self._pending = _LearnOffer(phrase, matches[0].feature)
                text_out += f" Shall I remember {phrase!r} for '{describe(matches[0].feature)}'? (yes/no)"
        measures = {k: float(v) for step in applied.steps for k, v in step.result.measures.items()}
        return self._reply("applied", text_out, match=result, utterance=text, decision="applied", kind=kind,
                           effect=applied.effect, answer_to=answer_to, features=[m.to_json() for m in matches],
                           measures=measures, notes=list(applied.notes),
                           executable=None if self.robot is None else True,
                           duration_s=None if plan is None else plan.duration_s)

    def _answer(self, pending: _Clarify, text: str) -> Reply:
        word = text.lower().strip(" .!?")
        choice = _choice(word, len(pending.options))
        if choice is None and word in YES:
            choice = 1
        if choice is not None:
            feature = pending.options[choice - 1]
            # a question applies nothing, so how much comes from the words that raised it
            m = parse_modifiers(pending.utterance)
            match = FeatureMatch(feature, _score(pending.result, feature), feature.phrases[0],
                                 intensity=m.intensity, amount=m.amount_m, text=pending.utterance)
            return self._apply(text, None, [match], learn_from=pending.utterance, answer_to=pending.turn_index,
                               kind="answer")
        if word in NO:
            self._pending = _Rephrase(pending.utterance, pending.turn_index)
            return self._reply("question", "OK. Tell me in other words what you meant.", utterance=text,
                               kind="answer", decision="clarified", answer_to=pending.turn_index)
        if word in CANCEL:
            return self._reply("info", "Cancelled; the trajectory is unchanged.", utterance=text, kind="answer",
                               decision="info", answer_to=pending.turn_index)
        # the feature's own words ("further away") pick an option; anything else is a rephrasing
        result = self.matcher.match(text, self.scene)
        if result.features and len(result.features) == 1 and result.features[0].feature.id in {f.id for f in pending.options}:
            return self._apply(text, result, result.features, learn_from=pending.utterance, answer_to=pending.turn_index)
        return self._correction(text, learn_from=pending.utterance, answer_to=pending.turn_index)

    # --- commands ----------------------------------------------------------------------

    def _command(self, cmd: commands.Command, raw: str) -> Reply:
        name, args = cmd.name, cmd.args
        info = {"utterance": raw, "kind": "command"}
        if name == "help":
            return self._reply("info", commands.help_text(), decision="info", **info)
        if name == "quit":
            return self._reply("info", "Bye.", decision="info", quit=True, **info)
        if name == "undo":
            if self.cursor == 0:
                return self._reply("error", "Nothing to undo: this is the initial trajectory.", decision="error",
                                   reason="nothing to undo", **info)
            self.cursor -= 1
            return self._reply("applied", f"Undone: {self.history[self.cursor + 1].label}.", decision="undo", **info)
        if name == "redo":
            if self.cursor == len(self.history) - 1:
                return self._reply("error", "Nothing to redo.", decision="error", reason="nothing to redo", **info)
            self.cursor += 1
            return self._reply("applied", f"Redone: {self.current.label}.", decision="redo", **info)
        if name == "reset":
            if self.cursor == 0:
                return self._reply("info", "Already at the initial trajectory.", decision="info", **info)
            self.history = self.history[: self.cursor + 1] + [self.initial]
            self.cursor = len(self.history) - 1
            return self._reply("applied", "Back to the initial trajectory (undo to go back).", decision="reset", **info)
        if name == "features":
            return self._reply("info", self.features_text(args[0] if args else None), decision="info", **info)
        if name == "scene":
            return self._reply("info", self.scene_text(), decision="info", **info)
        if name == "add":
            feature = self.find_feature(args[0], phrase=args[1])
            return self._learn(feature, generalise(args[1], feature) or args[1], utterance=raw, explicit=True)
        if name == "forget":
            feature = self.find_feature(args[0], phrase=args[1])
            phrase = generalise(args[1], feature) or args[1]
            target = forget_phrase(self.matcher.pack, feature.template.id, phrase)
            self._reload_templates()
            return self._reply("info", f"Forgot {phrase!r} for {feature.template.id} ({target}).",
                               decision="info", template_edit={"action": "forget", "feature": feature.template.id,
                                                               "phrase": phrase, "file": str(target)}, **info)
        if name == "export":
            return self._reply("info", self.export(Path(args[0])), decision="info", **info)
        if name == "load":
            return self._reply("info", self.load_scene(Path(args[0])), decision="info", **info)
        if name == "robot":
            return self._reply("info", self.switch_robot(args[0]), decision="info", **info)
        raise UserInputError(f"unknown command /{name}; /help lists them")

    def find_feature(self, ident: str, phrase: str | None = None) -> Feature:
        """A feature by id (`template` or `template:object`); for a scene-specific
        template named without its object, the object the phrase names."""
        index = self.matcher.index(self.scene)
        if phrase is not None and ":" not in ident:
            for f in index.features:
                if f.template.id == ident and f.object is not None and generalise(phrase, f) not in (None, phrase):
                    return f
        for f in index.features:
            if f.id == ident or (f.object is not None and f.template.id == ident.split(":")[0]
                                 and ":" in ident and name_key(ident.split(":", 1)[1]) == f.object.key):
                return f
        for f in index.features:
            if f.template.id == ident:
                return f
        known = sorted({f.template.id for f in index.features})
        raise UserInputError(f"unknown feature {ident!r}; known: {', '.join(known)}")

    def features_text(self, needle: str | None = None) -> str:
        lines = []
        for t in self.matcher.pack.templates:
            if needle and needle.lower() not in t.id:
                continue
            learned = set(self.matcher.pack.learned.get(t.id, ()))
            phrases = ", ".join(f"{p!r}" + (" (learned)" if p in learned else "") for p in t.phrases)
            scope = " [per object]" if t.scene_specific else ""
            lines.append(f"{t.id}{scope}: {phrases}")
        return "\n".join(lines) or f"no feature matches {needle!r}"

    def scene_text(self) -> str:
        s = self.scene
        objs = ", ".join(
            f"{o.name} at ({', '.join(f'{v:.2f}' for v in o.position)})" for o in s.objects
        ) or "no objects"
        robot = self.robot.name if self.robot is not None else "none"
        table = "unknown" if s.table_z is None else f"{s.table_z:.2f}"
        return (f"Scene {s.name!r} ({s.source_format}, units {s.units}): {objs}. Table height {table}. "
                f"{len(self.current.trajectory)} waypoints. Robot: {robot}. Task: {self.task}.")

    def export(self, path: Path) -> str:
        from extract_chat.formats.scene_files import write_scene

        if path.suffix == ".csv":
            plan = self.current.plan
            if plan is None:
                raise UserInputError("no joint trajectory to export (no robot, or the current one is not executable)")
            try:
                plan.joint_trajectory.to_csv(path)
            except OSError as err:
                raise UserInputError(f"cannot write {path} ({err.strerror})") from None
            return f"Wrote the joint trajectory to {path}."
        write_scene(self.scene, path, self.current.trajectory)
        return f"Wrote the current trajectory to {path} ({self.scene.source_format} format)."

    def load_scene(self, path: Path) -> str:
        from extract_chat.formats.scene_files import load_scene

        scene = load_scene(path)
        self.scene = scene
        self._pending = None
        self.history = [self._initial_snapshot()]
        self.cursor = 0
        return f"Loaded {path}: {len(scene.objects)} objects, {len(scene.trajectory)} waypoints."

    def switch_robot(self, spec: str) -> str:
        if spec.lower() == "none":
            self.robot = None
        else:
            from extract_chat.kinematics.robot import load_robot

            self.robot = load_robot(spec)
        snap = self.current
        plan, problem = self._plan_or_problem(snap.trajectory)
        self.history[self.cursor] = Snapshot(snap.trajectory, snap.state, plan, snap.label, problem)
        name = "none (Cartesian only)" if self.robot is None else self.robot.name
        return f"Robot: {name}." + (f" The current trajectory is not executable: {problem}" if problem else "")

    # --- learning ----------------------------------------------------------------------

    def _learn(self, feature: Feature, phrase: str, *, utterance: str, explicit: bool = False) -> Reply:
        if feature.template.scene_specific and "{obj}" not in phrase:
            return self._reply("refused", f"I can't learn {phrase!r} for {feature.template.id}: it doesn't name the "
                               "object, so it would fit every object alike.", utterance=utterance,
                               kind="command" if explicit else "answer", decision="refused", reason="no object")
        conflict = self.phrase_conflict(feature, phrase)
        if conflict:
            return self._reply("refused", f"I won't add {phrase!r}: {conflict}", utterance=utterance,
                               kind="command" if explicit else "answer", decision="refused", reason=conflict)
        try:
            target = add_phrase(self.matcher.pack, feature.template.id, phrase)
        except ExtractChatError as err:
            return self._reply("error", f"Couldn't save the phrase: {err}. The session goes on.",
                               utterance=utterance, kind="answer", decision="error", reason=str(err))
        self._reload_templates()
        return self._reply("info", f"Learned {phrase!r} for {feature.template.id} (saved to {target}).",
                           utterance=utterance, kind="command" if explicit else "answer", decision="info",
                           template_edit={"action": "add", "feature": feature.template.id, "phrase": phrase,
                                          "file": str(target)})

    def phrase_conflict(self, feature: Feature, phrase: str) -> str | None:
        """Why a phrase would do harm: it sits closer to another feature than to its own."""
        from extract_chat.features.model import fill_object

        index = self.matcher.index(self.scene)
        obj = feature.object
        text = fill_object(phrase, obj.name) if obj is not None else phrase
        vec = self.matcher.encoder.encode_phrases([text])
        best, _ = index.scores(vec)
        scores = {f.id: float(best[0, j]) for j, f in enumerate(index.features)}
        own = scores.get(feature.id, 0.0)
        rival_id = max((fid for fid in scores if fid != feature.id), key=scores.get, default=None)
        # Opposites read alike to the model by nature (that is why people teach phrases),
        # so only a clear lead of the opposite refuses; any other feature must not lead.
        margin = OPPOSITE_LEARN_MARGIN if rival_id == feature.opposite_id else 0.0
        if rival_id is not None and scores[rival_id] > own + margin:
            return (f"it reads more like {rival_id} ({scores[rival_id]:.2f}) than like {feature.id} "
                    f"({own:.2f}), so it would pull other corrections the wrong way")
        return None

    def _reload_templates(self) -> None:
        pack = load_pack(self.task, self.templates_dir)
        self.matcher = self.matcher.with_pack(pack)

    # --- replies -----------------------------------------------------------------------

    def _reply(self, reply_kind: str, text: str, *, match: MatchResult | None = None, utterance: str = "",
               kind: str = "correction", decision: str = "info", reason: str | None = None,
               question: str | None = None, answer_to: int | None = None, effect: str | None = None,
               executable: bool | None = None, duration_s: float | None = None, features=None,
               template_edit: dict | None = None, quit: bool = False, measures: dict | None = None,
               notes: list | None = None) -> Reply:
        if reply_kind == "question":
            question = text
        snap = self.current
        mj = match.to_json() if match is not None else {}
        feats = features if features is not None else mj.get("features", [])
        plan = snap.plan
        turn = {
            "index": len(self.turns),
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
            "intensity": feats[0].get("intensity") if feats else None,
            "template_version": self.matcher.pack.version,
            "effect": effect,
            "executable": executable if executable is not None else (None if self.robot is None else plan is not None),
            "duration_s": duration_s if duration_s is not None else (None if plan is None else float(plan.duration_s)),
            "trajectory": _traj_dict(snap.trajectory),
            "cursor": self.cursor,
            # what the change did, as numbers (e.g. closest_after, scoop_depth_m) and warnings
            "measures": measures or {},
            "notes": notes or [],
        }
        if template_edit is not None:
            turn["template_edit"] = dict(template_edit, template_version=self.matcher.pack.version)
        self.turns.append(turn)
        return Reply(reply_kind, text, match, turn, quit)


NO_CHANGE_M = 5e-4
"""A correction that moves no waypoint by more than this [m] (nor speed or state) is no change."""


def _changed(before: Snapshot, applied) -> bool:
    a, b = before.trajectory, applied.trajectory
    if np.max(np.abs(a.positions - b.positions)) > NO_CHANGE_M:
        return True
    if (a.speed is None) != (b.speed is None) or (a.speed is not None and not np.allclose(a.speed, b.speed)):
        return True
    return dict(before.state) != dict(applied.state)


def _traj_dict(t: Trajectory) -> dict:
    return {
        "positions": t.positions.tolist(),
        "speed": None if t.speed is None else t.speed.tolist(),
        "orientations": None if t.orientations is None else t.orientations.tolist(),
    }


def _how_much(m: FeatureMatch) -> str:
    if m.amount is not None:
        return f" by {format_length(m.amount, 'm')}"
    if m.intensity < 1:
        return " (a bit)"
    if m.intensity > 1:
        return " (a lot)"
    return ""


def _choice(word: str, n: int) -> int | None:
    word = re.sub(r"^(?:option|number|the)\s+", "", word)
    word = re.sub(r"\s+(?:one|option)$", "", word) if word not in _ORDINALS else word
    if word.isdigit() and 1 <= int(word) <= n:
        return int(word)
    value = _ORDINALS.get(word)
    return value if value is not None and value <= n else None


def _score(result: MatchResult, feature: Feature) -> float:
    return next((c.score for c in result.candidates if c.feature.id == feature.id), 0.0)


def generalise(utterance: str, feature: Feature) -> str | None:
    """The utterance as a template phrase: the object's name becomes {obj}.

    Returns None for a scene-specific feature whose object the words don't name."""
    text = " ".join(utterance.split())
    obj = feature.object
    if obj is None:
        return text
    pattern = re.compile(r"\b(?:the\s+|a\s+|an\s+)?" + re.escape(obj.name.strip()) + r"\b", re.IGNORECASE)
    if not pattern.search(text):
        pattern = re.compile(r"\b(?:the\s+|a\s+|an\s+)?" + re.escape(obj.key) + r"\b", re.IGNORECASE)
    if not pattern.search(text):
        return None
    return pattern.sub("the {obj}", text)
