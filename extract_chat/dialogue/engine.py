"""The conversation: one line in, one reply out. This module only dispatches.

No UI here: the Textual app and `chat --headless` both drive `Session.handle(line)` and
show the `Reply` it returns. A line is, in this order:
1. a slash command (`commands`: undo/redo/reset move the `history` cursor, file I/O);
2. the answer to an open question (`questions` reads it: a number, yes/no/cancel, the
   option's words, or a rephrasing; an offer to learn a phrase goes to `learning`);
3. a follow-up read against the change in effect (`followups`: "more", "too much",
   "the other way", "same for the bowl", "no, left", "undo that", "thanks");
4. a line that names a change but no direction ("adjust it") or a distance but no
   object ("move closer"): a question, never a motion;
5. a fresh correction (`corrections`: match, ask or apply).
The matcher decides *whether* to ask and words the question (`language.questions`, the
same as `match --json`); every reply carries a turn record (`turns`) and observers are
told about it, so recording lives outside the dialogue.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

from extract_chat.dialogue import (
    absent_object_answer,
    amounts,
    commands,
    corrections,
    followups,
    learning,
    local_scope,
    motion_questions,
    planning,
    questions,
    running,
    scene_questions,
    speed_question,
    speed_reset,
    stop_words,
)
from extract_chat.dialogue.capability_questions import (
    asks_what_it_can_do,
    capability_answer,
    example_lines,
)
from extract_chat.dialogue.history import Snapshot, Timeline, step_words
from extract_chat.dialogue.learning import generalise
from extract_chat.dialogue.orphan_pronouns import names_orphan_place, without_orphan_pronoun
from extract_chat.dialogue.turns import Reply, record
from extract_chat.dialogue.undo_talk import (
    UndoRequest,
    read_keep_only,
    read_undo,
    says_misread,
    steps_back_to,
)
from extract_chat.errors import ExtractChatError
from extract_chat.features.model import Feature
from extract_chat.language.matcher import Matcher, clean_utterance
from extract_chat.language.questions import describe
from extract_chat.language.scope import capabilities_question
from extract_chat.scene import Scene

__all__ = ["Reply", "Session", "Snapshot", "generalise"]



NOTHING_RUNNING = ("Nothing is running, so there is nothing to stop: the arm moves only on /run (then Escape or "
                   "'stop' stops it). 'undo' takes back the last change.")
"""'stop' / 'ok stop' / 'wait' typed with no run going: it was refused as "I can't pause, stop or
wait along the way", which reads as if the assistant could not stop the arm."""
_HUH = re.compile(r"^\W*(?:what|wut|wat|huh|eh|sorry|pardon(?:\s+me)?|come\s+again|say\s+(?:that\s+)?again|"
                  r"what\s+(?:was\s+that|did\s+you\s+say|do\s+you\s+mean))\W*$", re.IGNORECASE)
""""what?", "huh?", "sorry?", "come again?": the last reply again (they were refused as remarks)."""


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
        """Stands in for `kinematics.plan.plan_trajectory` (tests, benches); None: the real one."""
        self.observers: list[Callable[[Reply], None]] = []
        self.turns: list[dict] = []
        self.execution = running.RunSettings()
        """How `/run` confirms, reports progress and reaches an arm (set by the CLI or the TUI)."""
        self.runs: list = []
        """Every `/run`'s `execution.RunReport`, in order."""
        self._pending: questions.Pending | None = None
        self.timeline = Timeline(planning.initial_snapshot(self))
        self.exported: Snapshot | None = None
        """The step the last /export wrote (`/load` keeps changes not written)."""

    # --- state -------------------------------------------------------------------------

    @property
    def history(self) -> list[Snapshot]:
        return self.timeline.snapshots

    @property
    def cursor(self) -> int:
        return self.timeline.cursor

    @property
    def current(self) -> Snapshot:
        return self.timeline.current

    @property
    def previous(self) -> Snapshot | None:
        return self.timeline.previous

    @property
    def initial(self) -> Snapshot:
        return self.timeline.initial

    @property
    def pending_question(self) -> bool:
        return self._pending is not None

    def examples(self) -> tuple[str, ...]:
        """Two lines this task pack and scene take, for "(e.g. ...)" hints and /help."""
        return example_lines(self.matcher.pack, [o.name for o in self.scene.objects])

    def restart(self) -> None:
        """A fresh history for the current scene (after `/load`); open questions are dropped."""
        self._pending = None
        self.timeline = Timeline(planning.initial_snapshot(self))
        self.exported = None

    # --- entry point -----------------------------------------------------------------

    def handle(self, line: str) -> Reply:
        """One line from the person -> one reply (never raises for user mistakes)."""
        try:
            reply = self._dispatch(line)
        except ExtractChatError as err:
            reply = self.reply("error", str(err), utterance=line, kind="command", decision="error", reason=str(err))
        for observer in list(self.observers):
            observer(reply)
        return reply

    def reply(self, reply_kind: str, text: str, **turn_fields) -> Reply:
        """The reply to this line, recorded as the next turn (`turns.record` lists the fields)."""
        return record(self, reply_kind, text, **turn_fields)

    def _dispatch(self, line: str) -> Reply:
        if not isinstance(line, str) or not line.strip():
            return self.reply("error", f"Type a correction (e.g. '{self.examples()[-1]}') or /help.",
                              utterance="", kind="command", decision="error", reason="empty")
        if any("\udc80" <= ch <= "\udcff" for ch in line):  # bytes that were not UTF-8 (headless stdin)
            readable = line.encode("utf-8", "surrogateescape").decode("utf-8", "replace")
            return self.reply("error", "That line is not UTF-8 text, so I cannot read it; type it again.",
                              utterance=readable, kind="command", decision="error", reason="not UTF-8")
        stripped = " ".join(line.split())
        parsed = commands.parse(stripped)
        if parsed is not None:
            self._pending = None
            return commands.run(self, parsed, stripped)
        text = clean_utterance(line)
        pending, self._pending = self._pending, None
        if isinstance(pending, questions.Clarify):
            return self._answer(pending, text)
        if isinstance(pending, questions.UnitQuestion):
            completed = questions.complete_unit(pending, text)
            if completed is not None:  # "2 more" + "cm" is the follow-up "2 cm more"
                return self._followup(completed) or corrections.correct(
                    self, completed, answer_to=pending.turn_index, **self._instead(pending.replaces))
            if questions.read_yes_no(text) is True:  # "3 what?" "yes": which unit is still not said
                self._pending = pending
                return self.reply("question", "Which unit: cm, mm, m or inches (e.g. '3 cm')?", utterance=text,
                                  kind="answer", decision="clarified", reason="amount_unit",
                                  answer_to=pending.turn_index)
        if isinstance(pending, questions.Rephrase):
            return corrections.correct(self, text, learn_from=pending.utterance, answer_to=pending.turn_index)
        if isinstance(pending, questions.OfferRest):
            accept = questions.read_yes_no(text)
            if accept is True:
                return corrections.apply(self, text, pending.result, pending.offer, answer_to=pending.turn_index,
                                         kind="answer", replace_last=pending.replace_last,
                                         resolved_from=pending.resolved_from, capped_from=pending.capped_from)
            if accept is False:
                return self.reply("info", "OK, I left the motion as it is.", utterance=text, kind="answer",
                                  decision="info", answer_to=pending.turn_index)
        if isinstance(pending, questions.LearnOffer):
            remember = questions.read_learn_answer(text)
            if remember is True:
                return learning.learn(self, pending.feature, pending.phrase, utterance=text)
            if remember is False:
                return self.reply("info", "OK, I won't remember it.", utterance=text, kind="answer", decision="info")
        return self._fresh_line(text)

    def _fresh_line(self, text: str) -> Reply:
        """A line that answers no open question: an undo by count or name, a question about
        the motion, a follow-up, a stray answer, or else a correction. An open question's
        non-answer comes here too ("what have you changed so far?" while "which object?" was
        open was read as a correction and asked "which object?" again)."""
        undo = read_undo(text)
        if undo is not None:
            return self._undo_several(text, undo)
        if says_misread(text):
            return self._misread(text)
        kept = read_keep_only(text) if self.cursor > 1 else None
        if kept is not None:
            return self._keep_only(text, kept)
        if speed_reset.asks_for_original_speed(text):
            return self._original_speed(text)
        instead = self._absent_object_named(text)
        if instead is not None:
            return instead
        local = self._local_scope(text)
        if local is not None:
            return local
        unit = motion_questions.asks_in_unit(text)
        if unit is not None:
            return self.reply("info", motion_questions.in_unit_answer(self, unit), utterance=text, kind="command",
                              decision="info", reason="asked for another unit")
        names = [o.name for o in self.scene.objects]
        if scene_questions.asks_for_objects(text):
            return self.reply("info", scene_questions.objects_answer(self.scene, self.current.trajectory),
                              utterance=text, kind="command", decision="info", reason="asked which objects")
        where = scene_questions.asks_where(text, names)
        if where is not None:
            return self.reply("info", scene_questions.where_answer(self.scene, self.current.trajectory, [where]),
                              utterance=text, kind="command", decision="info", reason="asked where an object is")
        which = scene_questions.asks_which(text, names)
        one = scene_questions.which_answer(self.scene, self.current.trajectory, which) if which else None
        if one is not None:
            return self.reply("info", one, utterance=text, kind="command", decision="info",
                              reason="asked which object")
        if speed_question.asks_about_speed(text):  # before the safety and progress answers, which give no speed
            return self.reply("info", speed_question.speed_answer(self), utterance=text, kind="command",
                              decision="info", reason="asked about the speed")
        if motion_questions.asks_if_at_limit(text):
            return self.reply("info", motion_questions.limit_answer(self), utterance=text, kind="command",
                              decision="info", reason="asked if the change is at a limit")
        if motion_questions.asks_about_progress(text):  # before follow-ups: "so far" is no distance
            return self.reply("info", motion_questions.progress_answer(self), utterance=text, kind="command",
                              decision="info", reason="asked about the changes so far")
        followup = self._followup(text)
        if followup is not None:
            return followup
        stray = self._stray_answer(text)
        if stray is not None:
            return stray
        if stop_words.means_stop(text):  # "stop" with nothing running (a run's "stop" never gets here)
            return self.reply("info", NOTHING_RUNNING, utterance=text, kind="command", decision="info",
                              reason="stop with nothing running")
        if _HUH.match(text) and any(t.get("reply") for t in self.turns):
            said = next(t["reply"] for t in reversed(self.turns) if t.get("reply"))
            return self.reply("info", f"I said: {said}", utterance=text, kind="command", decision="info",
                              reason="asked to say it again")
        if motion_questions.asks_if_safe(text):
            return self.reply("info", motion_questions.safety_answer(self), utterance=text, kind="command",
                              decision="info", reason="asked if it is safe")
        if motion_questions.asks_to_run(text):
            return self.reply("info", motion_questions.RUN_HINT, utterance=text, kind="command",
                              decision="info", reason="asked to run")
        # (a question about a change with none made yet is answered too: "nothing has been changed")
        if motion_questions.asks_why(text) or motion_questions.asks_about_last_change(text):
            return self.reply("info", motion_questions.why_answer(self), utterance=text, kind="command",
                              decision="info", reason="asked why")
        if asks_what_it_can_do(text):
            names = [o.name for o in self.scene.objects]
            pack = self.matcher.pack
            answer = capability_answer(capabilities_question(pack, names), (t.id for t in pack.templates), names,
                                       self.scene.units)
            return self.reply("info", answer,
                              utterance=text, kind="command", decision="info", reason="asked what it can do")
        return corrections.correct(self, text)

    def _steps_newest_first(self) -> tuple[list[Snapshot], list[str], list[list[str]]]:
        """The changes in effect, newest first, with their labels and the words each can be
        named by (its label and its features): what an undo by name and "only the cup one"
        both search (`steps_back_to`), so the two read a name the same way."""
        steps = list(reversed(self.history[1:self.cursor + 1]))
        labels = [step_words(s) for s in steps]
        words = [[label] + ([describe(m.feature) for m in s.change.matches] if s.change is not None else [])
                 for s, label in zip(steps, labels, strict=True)]
        return steps, labels, words

    def _undo_several(self, text: str, undo: UndoRequest) -> Reply:
        """"undo both", "undo the last two": that many undos, one reply; "undo the left one":
        an undo when the last change is the one named, else how many undos reach it
        (`undo_talk`: the stack is never cut in the middle)."""
        steps, labels, words = self._steps_newest_first()
        if not labels:
            return self.reply("error", commands.NOTHING_TO_UNDO, utterance=text,
                              kind="command", decision="error", reason="nothing to undo")
        count = undo.count
        if count is None:
            k = steps_back_to(words, undo.named)
            if k is None:
                listed = "; ".join(f"'{label}'" for label in labels)
                return self.reply("info", f"No change in effect is the {undo.named} one; the changes, newest first: "
                                  f"{listed}. 'undo' takes back the newest.", utterance=text, kind="command",
                                  decision="info", reason="undo: no such change")
            if k > 1:
                newer = "; ".join(f"'{label}'" for label in labels[:k - 1])
                return self.reply("info", f"'{labels[k - 1]}' was made before {newer}, which build on it, so I can "
                                  f"only take it back with them: 'undo the last {k}' takes back {'both' if k == 2 else f'all {k}'}; "
                                  "then say again what you want to keep.", utterance=text, kind="command", decision="info",
                                  reason="undo: not the last change")
            count = 1
        undone = [step_words(self.timeline.undo()) for _ in range(min(count, len(labels)))]
        short = (f" (there {'was' if len(undone) == 1 else 'were'} only {len(undone)} to take back)"
                 if count > len(undone) else "")
        return self.reply("applied", f"Undone: {'; '.join(undone)}{short}.", utterance=text, kind="command",
                          decision="undo", reason=f"undo {len(undone)}")

    def _misread(self, text: str) -> Reply:
        """"that's not what I meant" right after a change: it is taken back (a misreading must
        not stay in effect while the person rephrases) and the reply asks what was meant."""
        last = self.turns[-1] if self.turns else None
        if self.cursor == 0 or last is None or last.get("decision") != "applied":
            return self.reply("info", f"Sorry. Nothing I changed is in effect from your last line; say how the motion "
                              f"should change (e.g. '{self.examples()[-1]}').", utterance=text, kind="command",
                              decision="info", reason="misread: no change to take back")
        undone = step_words(self.timeline.undo())
        return self.reply("applied", f"Sorry: I took back '{undone}'. What did you mean? Say it another way "
                          "('redo' puts it back).", utterance=text, kind="command", decision="undo",
                          reason="misread: undo 1")

    def _keep_only(self, text: str, named: str) -> Reply:
        """"now only the cup one" with several changes in effect: the history is a stack, so
        the others cannot be taken out from under it; the reply says how to get there and
        nothing moves (it applied the cup's change a second time)."""
        steps, labels, words = self._steps_newest_first()
        k = steps_back_to(words, named)
        listed = "; ".join(f"'{label}'" for label in labels)
        if k is None:
            return self.reply("info", f"No change in effect is the {named} one; the changes, newest first: {listed}.",
                              utterance=text, kind="command", decision="info", reason="keep only: no such change")
        n, kept = len(labels), steps[k - 1].change
        say = " and ".join(describe(m.feature) for m in kept.matches) if kept is not None else labels[k - 1]
        return self.reply("info", f"To keep only '{labels[k - 1]}' of the {n} changes in effect ({listed}): "
                          f"'undo the last {n}' takes them all back (the history is a stack), then say "
                          f"'{say}' again. Nothing changed yet.", utterance=text, kind="command",
                          decision="info", reason="keep only one change")

    def _absent_object_named(self, text: str) -> Reply | None:
        """"the cup then" after "further from the glass" was refused (no glass here): the
        refused line with the cup (`absent_object_answer`), applied when it is clear, else
        its question; None when the line or the last turn is no such case."""
        # the refused turn, past at most two that changed nothing and asked nothing ("hmm", "ok")
        last_turn = next((t for t in reversed(self.turns[-3:]) if t.get("decision") != "info"), None)
        if last_turn is None or any(t.get("decision") != "info" for t in self.turns[last_turn["index"] + 1:]):
            return None
        absent = absent_object_answer.absent_word(last_turn)
        if absent is None:
            return None
        name = absent_object_answer.named_instead(text, [o.name for o in self.scene.objects])
        swapped = absent_object_answer.with_object(last_turn.get("utterance") or "", absent, name) if name else None
        if swapped is None:
            return None
        result = self.matcher.match(swapped, self.scene)
        if result.out_of_scope or result.needs_clarification or not result.features:
            return corrections.correct(self, swapped, answer_to=last_turn["index"])
        return corrections.apply(self, text, result, result.features, kind="followup", resolved_from=last_turn["index"],
                                 explanation=f"{text!r} names the {name} for the {absent} of turn "
                                             f"{last_turn['index'] + 1}: {swapped!r}")

    def _local_scope(self, text: str) -> Reply | None:
        """"near the cup only" after a change of the whole motion, "everywhere" after a change
        near an object (`local_scope`): the change in its other form, instead of it; or why it
        has none, and nothing moves."""
        last = self.current.change
        if last is None:
            return None
        features = self.matcher.index(self.scene).features
        name = local_scope.only_near(text, [o.name for o in self.scene.objects])
        if name is not None:
            plan = local_scope.narrowed(last.matches, name, features)
            said = f"limits turn {last.turn_index + 1}'s change to near the {name}"
        elif local_scope.means_everywhere(text):
            plan = local_scope.widened(last.matches, features)
            said = f"makes turn {last.turn_index + 1}'s change along the whole path"
        else:
            return None
        if plan is None:
            return None
        if not plan.matches:
            return self.reply("info", plan.message, utterance=text, kind="followup", decision="info",
                              resolved_from=last.turn_index, reason=plan.reason)
        return corrections.apply(self, text, None, list(plan.matches), kind="followup", replace_last=True,
                                 resolved_from=last.turn_index, explanation=f"{text!r} {said}")

    def _original_speed(self, text: str) -> Reply:
        """"back to normal speed": one change by the inverse of the speed scale in effect
        (`speed_reset.reset_plan`), or why it cannot be done in one."""
        plan = speed_reset.reset_plan(text, self.scene.units, self.initial.trajectory, self.current.trajectory,
                                      self.matcher.index(self.scene).features)
        if plan.match is None:
            return self.reply("info", plan.message, utterance=text, kind="followup", decision="info",
                              reason=plan.reason)
        return corrections.apply(self, text, None, [plan.match], kind="followup", explanation=plan.explanation)

    def _stray_answer(self, text: str) -> Reply | None:
        """A bare number or "no" with no question open is an answer to nothing: say so, not
        "That's not something I can do to the motion" with the whole feature list. Recorded
        without a match, so `replay --rematch` does not rematch it."""
        from extract_chat.dialogue.stray_answers import stray_answer

        stray = stray_answer(text, self.current.label if self.current.change is not None else None,
                             self.examples()[-1])
        if stray is None:
            return None
        return self.reply(stray.kind, stray.text, utterance=text, kind="followup", decision="info",
                          reason="no question open")

    def _followup(self, text: str) -> Reply | None:
        """A line read against the conversation (`followups`), or None: a fresh correction.

        A short line that is no follow-up as typed is read again with its slips corrected
        (`typos`: "mroe", "agian", "undp" were refused as out of scope after a change)."""
        reply = self._followup_as_typed(text)
        if reply is not None or len(text.split()) > 4:
            return reply
        from extract_chat.language.typos import correct_typos

        fixed, fixes = correct_typos(text, [o.name for o in self.scene.objects])
        return self._followup_as_typed(fixed) if fixes and fixed != text else None

    def _followup_as_typed(self, text: str) -> Reply | None:
        features = self.matcher.index(self.scene).features
        names = [o.name for o in self.scene.objects]
        last = self.current.change
        if followups.back_up_is_unclear(text, last):
            by_id = {f.id: f for f in features}
            options = [by_id[i] for i in ("z_cart_increase", "x_cart_decrease") if i in by_id]
            if len(options) == 2:
                question = (f"'{text}' after going down: 1) {describe(options[0])} or 2) {describe(options[1])}? "
                            f"{questions.ANSWER_HINT}")
                return self._ask_options(text, self.matcher.match(text, self.scene), options, question,
                                         "back_up_after_down")
        # "no, move closer" / "no, I meant sideways": a replacement that lacks an object or a
        # direction asks first, and the answer replaces the change in effect
        rest = followups.replacement_text(text) if last is not None else None
        if rest and followups.read_followup(text, last, features, names, self.scene) is None and \
                not followups.object_swap(rest, last, features, names) and followups.may_lack_direction(rest, names):
            named = followups.with_last_object(rest, last, names, replacing=True)
            if named is not None:  # "no, I meant closer" after "further from the cup": closer to the cup
                resolved = followups.resolve(f"no, {named}", last, features, names,
                                             lambda t: self.matcher.match(t, self.scene), scene=self.scene)
                if resolved is not None and resolved[0].action == "replace":
                    return self._resolved(*resolved, text)
            result = self.matcher.match(rest, self.scene)
            missing = questions.missing_part(rest, result, features, names)
            if missing is not None:
                question = f"{missing.question} {questions.ANSWER_HINT}"
                return self._ask_options(text, result, missing.options, question, missing.reason,
                                         replaces=last.turn_index)
        resolved = followups.resolve(text, last, features, names, lambda t: self.matcher.match(t, self.scene),
                                     scene=self.scene)
        if resolved is not None:
            return self._resolved(*resolved, text)
        # "closer to it" with no object named yet: read as "closer" (which object?), asked with the words as typed
        bare = without_orphan_pronoun(text) if corrections.last_object(self) is None else None
        if bare is not None and names_orphan_place(text):  # "slower near it": near which object?
            result = self.matcher.match(bare, self.scene)
            options = local_scope.local_options(result.features, features, names) if not result.needs_clarification else ()
            if options:
                question = f"{questions.which_object_question(options, 'Near which object?')} {questions.ANSWER_HINT}"
                return self._ask_options(text, result, options, question, "which_object")
        probe = bare or text
        if not followups.may_lack_direction(probe, names):
            return None
        named = followups.with_last_object(text, last, names)
        if named is not None:  # "another couple of cm away" after a change of distance to the cup: the cup
            return corrections.correct(self, named)
        result = self.matcher.match(probe, self.scene)
        missing = questions.missing_part(probe, result, features, names)
        if missing is None:
            return None
        question = f"{missing.question} {questions.ANSWER_HINT}"
        return self._ask_options(text, result, missing.options, question, missing.reason)

    def _resolved(self, res: followups.Resolution, result, text: str) -> Reply:
        if res.action == "ask":  # a replacement whose new words need a question first
            if result.reason in corrections.AMOUNT_REASONS:
                return corrections.ask_amount(self, text, result, replaces=res.resolved_from)
            return corrections.ask(self, text, result, replaces=res.resolved_from)
        if res.action in ("undo", "redo", "reset"):
            return commands.run(self, commands.Command(res.action, ()), text)
        if res.action == "ack":
            said = ("OK, I left the motion as it is ('undo' takes back the last change)."
                    if res.category == "never_mind" else "Good. Tell me if anything else should change.")
            return self.reply("info", said, utterance=text,
                              kind="followup", decision="info", reason="acknowledged")
        if res.action == "ask_amount":  # "2 more" on a metric scene: "2 what?"; the answer completes the line
            question = res.explanation
            if res.reason == "amount_unit":
                unit = followups.unit_of_change(self.current.change)
                self._pending = questions.UnitQuestion(text, len(self.turns), suggested_unit=unit)
                if unit is not None:
                    question = f"{question.rstrip()} ('yes' means {unit}, as in the last change.)"
            return self.reply("question", question, utterance=text, kind="followup", decision="clarified",
                              reason=res.reason, resolved_from=res.resolved_from, explanation=res.explanation,
                              amounts=amounts.asked_amounts(text, res.reason, question, self.scene,
                                                            whole_line=res.reason == followups.AMBIGUOUS_FOLLOWUP))
        if res.action == "nothing":
            return self.reply("question", f"I can't tell what you mean: {res.explanation}. Say how the motion "
                              f"should change (e.g. '{self.examples()[-1]}').", utterance=text, kind="followup",
                              decision="clarified", reason=f"{res.category}: nothing to refer to",
                              resolved_from=res.resolved_from, explanation=res.explanation,
                              amounts=amounts.asked_amounts(text, res.category, res.explanation, self.scene))
        return corrections.apply(self, text, result, res.matches, kind="followup",
                                 replace_last=res.action == "replace", resolved_from=res.resolved_from,
                                 take_back=res.category == "take_back",
                                 explanation=res.explanation)

    def _ask_options(self, text: str, result, options, question: str, reason: str,
                     replaces: int | None = None) -> Reply:
        """Ask our own question (which way / which object); the answer is read as any other
        (`replaces`: the turn whose change it replaces). Our "which way?" lists no guess, so a
        yes takes nothing, unless the learned reader offered one of its options: then that one
        comes first and a yes takes it."""
        best = questions.best_reading(result) if reason == "no_direction" else None
        ids = [o.id for o in options]
        if best is not None and best.id in ids:
            options = (options[ids.index(best.id)], *[o for o in options if o.id != best.id])
            question = (f"{questions.which_way_question(options)} (1 is my best reading: 'yes' does it.) "
                        f"{questions.ANSWER_HINT}")
        self._pending = questions.Clarify(text, result, tuple(options), len(self.turns), scene=self.scene,
                                          learnable=False, replaces=replaces, question=question,
                                          yes_picks_first=best is not None and best.id in ids)
        return self.reply("question", question, match=result, utterance=text, decision="clarified",
                          reason=reason, features=[])

    def _answer(self, pending: questions.Clarify, text: str) -> Reply:
        """The answer to a clarifying question: an option, no, cancel, or a new correction."""
        answer = questions.read_clarify_answer(pending, text, self.scene)
        if answer.kind == "choose" and answer.problem is not None:
            return self.reply("question", answer.problem, utterance=text, kind="answer", decision="clarified",
                              reason="amount", answer_to=pending.turn_index)
        learn_from = pending.utterance if pending.learnable else None
        instead = self._instead(pending.replaces)
        if answer.kind == "choose":
            # "which cup?": the reply and notes say how the answer was read
            return corrections.apply(self, text, None, [answer.match], learn_from=learn_from,
                                     answer_to=pending.turn_index, kind="answer",
                                     resolution=(answer.why,) if answer.why else (), **instead)
        if answer.kind == "again":
            self._pending, question = questions.ask_again(pending, answer, self.scene)
            return self.reply("question", question, utterance=text, kind="answer", decision="clarified",
                              reason="which_object", answer_to=pending.turn_index)
        if answer.kind == "which":  # "yes" to "which way? 1) down, 2) up": still open, nothing moves
            self._pending = pending
            return self.reply("question", f"Yes to which one? {pending.question}", utterance=text, kind="answer",
                              decision="clarified", reason="yes names no option",
                              answer_to=pending.turn_index)
        if answer.kind == "no":
            self._pending = questions.Rephrase(pending.utterance, pending.turn_index)
            return self.reply("question", "OK. Tell me in other words what you meant.", utterance=text,
                              kind="answer", decision="clarified", answer_to=pending.turn_index)
        if answer.kind == "cancel":
            return self.reply("info", "Cancelled; the trajectory is unchanged.", utterance=text, kind="answer",
                              decision="info", answer_to=pending.turn_index)
        from extract_chat.dialogue.stray_answers import is_hesitation

        if is_hesitation(text):  # "hmm not sure" to "which object?": the question stays open
            self._pending = pending
            asked = (pending.question or questions.question_text(pending.result)).removesuffix(questions.ANSWER_HINT).strip()
            return self.reply("question", f"Take your time. {asked} {questions.ANSWER_HINT}", utterance=text,
                              kind="answer", decision="clarified", reason="hesitation", answer_to=pending.turn_index)
        # words that act on one of the options pick it; anything else is a new correction, and
        # the question is dropped (its words are never learned from a guess)
        result = self.matcher.match(text, self.scene)
        if questions.names_an_option(result, pending):
            return corrections.apply(self, text, result, result.features, learn_from=learn_from,
                                     answer_to=pending.turn_index, kind="answer", **instead)
        return self._fresh_line(text)

    def _instead(self, replaces: int | None) -> dict:
        """How an answer applies: instead of the change of turn `replaces` when that change
        is still the one in effect (one history step), else on top (nothing to replace)."""
        change = self.current.change
        if replaces is None or change is None or change.turn_index != replaces:
            return {}
        return {"replace_last": True, "resolved_from": replaces,
                "explanation": f"the answer replaces {followups.describe_change(change)} (turn {replaces + 1})"}

    # --- the commands' helpers, kept as methods for the TUI and scripts -----------------

    def find_feature(self, ident: str, phrase: str | None = None) -> Feature:
        return commands.find_feature(self, ident, phrase)

    def features_text(self, needle: str | None = None) -> str:
        return commands.features_text(self, needle)

    def scene_text(self) -> str:
        return commands.scene_text(self)

    def export(self, path: Path) -> str:
        return commands.export(self, path)

    def load_scene(self, path: Path, *, force: bool = False) -> str:
        return commands.load_scene(self, path, force=force)

    def switch_robot(self, spec: str) -> str:
        return commands.switch_robot(self, spec)

    def phrase_conflict(self, feature: Feature, phrase: str) -> str | None:
        return learning.phrase_conflict(self.matcher, self.scene, feature, phrase)
