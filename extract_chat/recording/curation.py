"""Curation: turn what went wrong in recorded sessions into proposed template phrases.

Why it is built this way:
- A failure is only worth a phrase when the person told us what they meant. So each
  failure carries the feature they *finally chose*: the option they picked (by number,
  "yes" or the feature's words) in answer to a question (and maybe accepted to have
  remembered), or what their rephrasing after "no" applied, or, for a correction undone
  right away, what the next correction applied instead. Failures without such a choice
  are reported, never proposed; so are the assistant's own decisions (a low-confidence
  turn nobody objected to may well be wrong: proposing it would teach the guess), and
  follow-ups ("more", "too much"): their words mean something only in context.
- Words that cannot carry the meaning are never proposed: a line that names only an
  object ("the bowl"), and a line the assistant asked about because it named no
  direction or no object ("adjust it", "move closer"): whatever the answer, the words
  would fit the other way just as well.
- Every failure says in words what it rests on (`how`: "asked (opposites); answered
  '1' -> obj_distance_increase:cup; accepted to remember it"), shown with each proposal.
- The proposal is the person's own words with the object's name made `{obj}`
  (`dialogue.learning.generalise`, the same rule live learning uses), so one phrase
  covers every object alike.
- Nothing is judged by eye: the proposals are written into a temporary copy of the
  templates folder and every recorded matched turn is rematched there and with today's
  templates. A failure is fixed when it now acts on the chosen feature (confidently,
  for a low-confidence one); a recorded success has changed when its decision differs.
- Writing goes through `features.templates.add_phrase` (locked, atomic, deduplicated),
  and only after every decision is taken, so a cancelled review writes nothing.
"""

from __future__ import annotations

import re
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from extract_chat.language.answers import is_no, is_yes
from extract_chat.recording.reader import SessionLog
from extract_chat.recording.replay import (
    ACT,
    Decision,
    matched_turns,
    recorded_decision,
    scene_of,
    task_of,
)

LOW_CONFIDENCE_MARGIN = 0.1
"""An applied correction within this much above the threshold counts as low confidence."""



@dataclass(frozen=True)
class Failure:
    """One recorded turn that went wrong, and what the person finally chose."""

    session: str
    index: int
    utterance: str
    kind: str
    """clarified | low_confidence | undone"""
    how: str
    """How it went, in words ("asked (opposites); answered '1'")."""
    chosen: str | None
    """Feature id the person finally chose (None: they never said)."""
    task: str
    said_no: bool = False
    never_propose: str | None = None
    """Why these words must not become a phrase even though the person chose (None: they may)."""

    @property
    def key(self) -> tuple[str, int]:
        return (self.session, self.index)

    def to_json(self) -> dict:
        return {
            "session": self.session,
            "index": self.index,
            "utterance": self.utterance,
            "kind": self.kind,
            "how": self.how,
            "chosen": self.chosen,
            "said_no": self.said_no,
            "never_propose": self.never_propose,
        }


UNSURE_WORDS_REASONS = {
    "no_direction": "the words name no direction, so they would fit either way",
    "which_object": "the words name no object, so they would fit every object",
}
"""Questions the session asks because the words lack something: their words are never learned."""


@dataclass
class Proposal:
    """A phrase to add to a template, and the failures it comes from."""

    task: str
    template: str
    feature: str
    """The feature the person chose (template:object for scene-specific ones)."""
    phrase: str
    failures: list[Failure] = field(default_factory=list)

    def to_json(self) -> dict:
        return {
            "task": self.task,
            "template": self.template,
            "feature": self.feature,
            "phrase": self.phrase,
            "evidence": [f"#{f.index} {f.utterance!r}: {f.how}" for f in self.failures],
            "from": [f.to_json() for f in self.failures],
        }


@dataclass(frozen=True)
class Effect:
    """What the proposals would do to the recorded turns (against today's templates)."""

    failures_total: int
    fixed: tuple[tuple[str, int], ...]
    successes_total: int
    changed: tuple[dict, ...]
    """Recorded successes that would decide differently: session, index, utterance, before, after."""

    def to_json(self) -> dict:
        return {
            "failures": self.failures_total,
            "fixed": len(self.fixed),
            "fixed_turns": [{"session": s, "index": i} for s, i in self.fixed],
            "successes": self.successes_total,
            "successes_changed": list(self.changed),
        }

    def summary(self) -> str:
        text = f"fix {len(self.fixed)} of {self.failures_total} recorded failures"
        if self.changed:
            text += (
                f"; {len(self.changed)} of {self.successes_total} recorded successes would change"
            )
        elif self.successes_total:
            text += f"; none of {self.successes_total} recorded successes would change"
        else:  # "none of 0 would change" reassures with nothing behind it
            text += "; the sessions hold no recorded success to check them against"
        return text


# --- finding failures -------------------------------------------------------------------


def _by_index(log: SessionLog) -> dict[int, dict]:
    return {int(t["index"]): t for t in log.turns}


def _is_learn_answer(turn: dict) -> bool:
    """A reply to "Shall I remember ...?": not a correction, not a command."""
    return (
        turn.get("kind") == "answer"
        and turn.get("answer_to") is None
        and not turn.get("candidates")
    )


def _undone_right_after(turns: dict[int, dict], index: int) -> bool:
    """Was the turn's change undone by the next turn (a learning yes/no in between is fine)?"""
    i = index + 1
    while i in turns and _is_learn_answer(turns[i]):
        i += 1
    return i in turns and turns[i].get("decision") == "undo"


def _applied_ids(turn: dict) -> tuple[str, ...]:
    return tuple(f["id"] for f in turn.get("features") or ())


def _resolution(turns: dict[int, dict], root: int) -> tuple[str | None, list[dict]]:
    """The feature finally applied in answer to a question (None: never), and the answers."""
    chain: list[dict] = []
    frontier = [root]
    while frontier:
        parent = frontier.pop()
        for t in turns.values():
            if t.get("answer_to") == parent and t["index"] > parent:
                chain.append(t)
                if t.get("decision") == "clarified" and t.get("kind") == "correction":
                    frontier.append(t["index"])  # a rephrasing that was asked about again
    chain.sort(key=lambda t: t["index"])
    applied = [t for t in chain if t.get("decision") == "applied" and len(_applied_ids(t)) == 1]
    if not applied or _undone_right_after(turns, applied[-1]["index"]):
        return None, chain
    return _applied_ids(applied[-1])[0], chain


def _describe_chain(turn: dict, chain: Sequence[dict], chosen: str | None) -> str:
    parts = [f"asked ({turn.get('reason') or 'unsure'})"]
    for t in chain:
        word = str(t["utterance"])
        if is_no(word):
            parts.append("said no")
        elif t.get("candidates"):
            parts.append(f"rephrased {word!r}")
        else:
            parts.append(f"answered {word!r}")
    applied = [t for t in chain if t.get("decision") == "applied" and len(_applied_ids(t)) == 1]
    if chosen:
        parts.append(f"-> {chosen}")
    elif applied:  # `_resolution` drops an answer that was undone at once: say so, not "never resolved"
        parts.append(f"-> {_applied_ids(applied[-1])[0]}, undone right after")
    else:
        parts.append("-> never resolved")
    return "; ".join(parts)


def find_failures(
    log: SessionLog, *, threshold: float = 0.6, task: str | None = None
) -> list[Failure]:
    """Clarifications, low-confidence acts and corrections undone right after, in file order."""
    turns = _by_index(log)
    task = task_of(log, task)
    matched, _ = matched_turns(log)
    out: list[Failure] = []
    for turn in matched:
        if turn.get("kind") == "followup":
            continue  # "more", "too much": what they mean is the earlier turn's, not these words'
        index, decision = int(turn["index"]), recorded_decision(turn)
        if turn.get("decision") == "clarified":
            chosen, chain = _resolution(turns, index)
            said_no = any(is_no(t["utterance"]) for t in chain)
            how = _describe_chain(turn, chain, chosen)
            if chosen is not None and _accepted_learning(turns, chain):
                how += "; accepted to remember it"
            out.append(
                Failure(
                    log.path,
                    index,
                    turn["utterance"],
                    "clarified",
                    how,
                    chosen,
                    task,
                    said_no,
                    UNSURE_WORDS_REASONS.get(str(turn.get("reason"))),
                )
            )
        elif turn.get("decision") == "applied" and _undone_right_after(turns, index):
            chosen = _next_choice(turns, index, decision)
            how = f"applied {' + '.join(decision.features)}, undone" + (
                f"; then {chosen}" if chosen else ""
            )
            out.append(Failure(log.path, index, turn["utterance"], "undone", how, chosen, task))
        elif (
            turn.get("decision") == "applied"
            and decision.confidence is not None
            and decision.confidence < threshold + LOW_CONFIDENCE_MARGIN
            and len(decision.features) == 1
        ):
            out.append(
                Failure(
                    log.path,
                    index,
                    turn["utterance"],
                    "low_confidence",
                    f"applied {decision.features[0]} at {decision.confidence:.2f}; the assistant decided "
                    "alone and the person never confirmed it",
                    None,
                    task,
                )
            )
    return out


def _accepted_learning(turns: dict[int, dict], chain: Sequence[dict]) -> bool:
    """Did the person say yes to "Shall I remember ...?" right after the final answer?"""
    applied = [t for t in chain if t.get("decision") == "applied"]
    if not applied:
        return False
    nxt = turns.get(int(applied[-1]["index"]) + 1)
    # the edit itself is on the template-edits topic; the turn holds the yes that made it
    return bool(nxt and _is_learn_answer(nxt) and is_yes(str(nxt.get("utterance", "")))
                and nxt.get("decision") == "info")


def _next_choice(turns: dict[int, dict], index: int, undone: Decision) -> str | None:
    """After an undo, the feature the very next correction settled on, if it differs."""
    i = index + 1
    while i in turns and _is_learn_answer(turns[i]):
        i += 1
    nxt = turns.get(i + 1)  # i is the undo
    if nxt is None or nxt.get("kind") in ("command", "followup"):
        return None
    if nxt.get("decision") == "clarified":
        chosen, _ = _resolution(turns, int(nxt["index"]))
    elif (
        nxt.get("decision") == "applied"
        and len(_applied_ids(nxt)) == 1
        and not _undone_right_after(turns, int(nxt["index"]))
    ):
        chosen = _applied_ids(nxt)[0]
    else:
        chosen = None
    return None if chosen is None or chosen in undone.features else chosen


# --- proposing --------------------------------------------------------------------------


@dataclass(frozen=True)
class Unproposed:
    failure: Failure
    why: str

    def to_json(self) -> dict:
        return dict(self.failure.to_json(), why=self.why)


def propose(
    logs: Sequence[SessionLog], failures: Sequence[Failure], matchers: dict
) -> tuple[list[Proposal], list[Unproposed]]:
    """One proposal per (template, generalised phrase); `matchers`: task -> Matcher (today's)."""
    from extract_chat.dialogue.learning import generalise

    scenes = {log.path: scene_of(log) for log in logs if log.scene_json is not None}
    proposals: dict[tuple[str, str, str], Proposal] = {}
    skipped: list[Unproposed] = []
    for failure in failures:
        if failure.chosen is None:
            why = ("the assistant decided alone; nobody confirmed it" if failure.kind == "low_confidence"
                   else "the person never said what they meant")
            skipped.append(Unproposed(failure, why))
            continue
        if failure.never_propose is not None:
            skipped.append(Unproposed(failure, failure.never_propose))
            continue
        matcher = matchers[failure.task]
        features = {f.id: f for f in matcher.index(scenes[failure.session]).features}
        feature = features.get(failure.chosen)
        if feature is None:
            skipped.append(
                Unproposed(failure, f"{failure.chosen} is not a feature of today's templates")
            )
            continue
        phrase = generalise(failure.utterance, feature)
        if phrase is None:
            skipped.append(Unproposed(failure, f"the words do not name the {feature.object.name}"))
            continue
        if not re.sub(r"\{obj\}|\b(?:the|a|an|please)\b|[^\w{}]", "", phrase.lower()).strip():
            skipped.append(Unproposed(failure, "the words name only the object, not what to do near it"))
            continue
        owner = next(
            (
                t.id
                for t in matcher.pack.templates
                if phrase.casefold() in (p.casefold() for p in t.phrases)
            ),
            None,
        )
        if owner is not None:
            skipped.append(Unproposed(failure, f"{phrase!r} is already a phrase of {owner}"))
            continue
        key = (failure.task, feature.template.id, phrase.casefold())
        proposal = proposals.setdefault(
            key, Proposal(failure.task, feature.template.id, feature.id, phrase)
        )
        proposal.failures.append(failure)
    # the same words chosen for two templates: the person meant different things; propose neither
    by_phrase: dict[tuple[str, str], list[tuple]] = {}
    for key in proposals:
        by_phrase.setdefault((key[0], key[2]), []).append(key)
    for keys in by_phrase.values():
        if len(keys) > 1:
            templates = ", ".join(sorted(k[1] for k in keys))
            for key in keys:
                for failure in proposals.pop(key).failures:
                    skipped.append(Unproposed(failure, f"the same words were meant as {templates}"))
    ordered = sorted(proposals.values(), key=lambda p: (p.task, p.feature, p.phrase))
    return ordered, skipped


# --- judging ----------------------------------------------------------------------------


def _fixed(failure: Failure, new: Decision, threshold: float) -> bool:
    if new.kind != ACT or new.features != (failure.chosen,):
        return False
    if failure.kind == "low_confidence":
        return new.confidence is not None and new.confidence >= threshold + LOW_CONFIDENCE_MARGIN
    return True


def evaluate(
    logs: Sequence[SessionLog],
    failures: Sequence[Failure],
    proposals: Sequence[Proposal],
    matchers: dict,
    *,
    task_override: str | None = None,
) -> Effect:
    """Rematch every recorded matched turn with today's templates and with the proposals added."""
    from extract_chat.recording.replay import rematch_turns

    failed = {f.key: f for f in failures}
    proposed = {
        task: _with_proposals(m, [p for p in proposals if p.task == task])
        for task, m in matchers.items()
    }
    fixed: list[tuple[str, int]] = []
    changed: list[dict] = []
    successes = 0
    for log in logs:
        task = task_of(log, task_override)
        if task not in matchers or log.scene_json is None:
            continue
        turns, _ = matched_turns(log)
        scene = scene_of(log)
        today = rematch_turns(turns, matchers[task], scene, log.turns)
        after = rematch_turns(turns, proposed[task], scene, log.turns)
        for now, then in zip(today, after, strict=True):
            key = (log.path, int(now.turn["index"]))
            if key in failed:
                if _fixed(failed[key], then.new, matchers[task].threshold):
                    fixed.append(key)
            elif now.turn.get("decision") == "applied":
                successes += 1
                if not now.new.same_as(then.new):
                    changed.append(
                        {
                            "session": log.path,
                            "index": key[1],
                            "utterance": now.turn["utterance"],
                            "before": now.new.label(),
                            "after": then.new.label(),
                        }
                    )
    return Effect(len(failures), tuple(fixed), successes, tuple(changed))


def prune(proposals: Sequence[Proposal], effect: Effect) -> tuple[list[Proposal], list[Unproposed]]:
    """Drop proposals that fix none of their own failures: such a phrase changes nothing it was for."""
    kept, dropped = [], []
    for p in proposals:
        if any(f.key in effect.fixed for f in p.failures):
            kept.append(p)
        else:
            dropped += [
                Unproposed(f, f"adding {p.phrase!r} to {p.template} would not change its decision")
                for f in p.failures
            ]
    return kept, dropped


def _with_proposals(matcher, proposals: Sequence[Proposal]):
    """The matcher over a temporary copy of its pack's folder with the proposals added."""
    from extract_chat.features.templates import add_phrase, load_pack

    pack = matcher.pack
    tmp = Path(tempfile.mkdtemp(prefix="extract-chat-curate-"))
    try:
        folder = tmp / "templates"
        folder.mkdir()
        for toml in pack.path.parent.glob("*.toml"):
            shutil.copy2(toml, folder / toml.name)
        copy = load_pack(pack.path.stem, folder)
        for p in proposals:
            add_phrase(copy, p.template, p.phrase)
        return matcher.with_pack(load_pack(pack.path.stem, folder))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)  # the loaded pack holds everything it needs


def apply(proposals: Sequence[Proposal], matchers: dict) -> list[str]:
    """Write the proposals into today's templates; returns a line per phrase written."""
    from extract_chat.features.templates import add_phrase

    lines = []
    for p in proposals:
        target = add_phrase(matchers[p.task].pack, p.template, p.phrase)
        lines.append(f"added {p.phrase!r} to {p.template} ({target})")
    return lines


__all__ = [
    "Effect",
    "Failure",
    "Proposal",
    "Unproposed",
    "apply",
    "evaluate",
    "find_failures",
    "propose",
    "prune",
]
