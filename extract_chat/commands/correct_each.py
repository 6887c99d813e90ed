"""`extract-chat correct --each FILE...`: correct many scenes in one process.

Why it is built this way:
- Someone scripting `correct` over a folder of LaTTe files would pay the model's start-up
  once per file; here it is paid once. Every file is a scene and every sample of a JSON
  Lines file its own scene, corrected with `--say` utterances or else its own
  instruction, exactly as `correct --json` would correct it alone.
- One JSON line per sample: `file`, `index` (the sample in its file; null when the file
  itself cannot be read), `status` (the exit status `correct` would have had for that
  sample alone: 0 applied, 2 bad input, 3 needs clarification, 4 refused by the robot
  stage) and `result` (what `correct --json` prints) or `error` (one line). The command
  exits 0 when every sample applied, else with the highest status.
- A bad file or sample is that sample's error, never the end of the run.
- Speed: samples are matched in chunks of `CHUNK` with one model call per chunk (and the
  chunk's new phrases in one more), repeated texts encoded once.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from extract_chat.commands.common import build_matcher, robot_spec_for, task_for
from extract_chat.errors import ExtractChatError, UserInputError

CHUNK = 512
"""Samples per model call."""


def run_each(args, out) -> int:
    from extract_chat.formats.scene_files import load_samples
    from extract_chat.language.matcher import clean_utterance

    if args.output:
        raise UserInputError("-o writes one scene; with --each the results are the JSON lines on stdout")
    if args.joint_csv or args.joint_json or getattr(args, "ros2_bag", None):
        raise UserInputError("--joint-csv/--joint-json/--ros2-bag write one trajectory; with --each the joint "
                             "trajectories are in the JSON lines")
    if args.index:
        raise UserInputError("--index picks one sample; --each corrects every sample")
    say = [clean_utterance(u) for u in args.say] if args.say else None

    worst = 0
    pending: list[tuple[str, int, object]] = []
    context = _Context(args)
    for name in [args.scene, *args.utterances]:
        try:
            samples = load_samples(Path(name))
        except ExtractChatError as err:
            if pending:  # keep the lines in the order of the arguments
                worst = max(worst, _run_chunk(pending, say, context, out))
                pending = []
            worst = max(worst, _emit(out, name, None, err.exit_code, error=str(err)))
            continue
        for index, sample in enumerate(samples):
            pending.append((name, index, sample))
            if len(pending) >= CHUNK:
                worst = max(worst, _run_chunk(pending, say, context, out))
                pending = []
    if pending:
        worst = max(worst, _run_chunk(pending, say, context, out))
    context.save()
    return worst


class _Context:
    """Matchers (one per task) and robots (one per spec), made on first need."""

    def __init__(self, args) -> None:
        self.args = args
        self.matchers: dict[str, object] = {}
        self.robots: dict[str | None, object] = {None: None}

    def matcher(self, scene):
        task = task_for(self.args, scene)
        if task not in self.matchers:
            from extract_chat.commands.common import encoder_backend
            from extract_chat.language.encoder import default_encoder
            from extract_chat.language.query_memo import QueryMemo

            encoder = QueryMemo(default_encoder(encoder_backend(self.args)))  # datasets repeat their texts
            self.matchers[task] = build_matcher(self.args, task, encoder=encoder)
        return self.matchers[task]

    def robot(self, scene):
        spec = robot_spec_for(self.args, scene)
        if spec not in self.robots:
            from extract_chat.kinematics.robot import load_robot

            self.robots[spec] = load_robot(spec)
        return self.robots[spec]

    def save(self) -> None:
        for m in self.matchers.values():
            m.encoder.save()


@dataclass
class _Item:
    """One sample on its way through: what it needs, then what came out."""

    name: str
    index: int
    scene: object = None
    matcher: object = None
    robot: object = None
    utterances: list[str] = field(default_factory=list)
    error: ExtractChatError | None = None
    results: list = field(default_factory=list)


def _run_chunk(chunk, say, context: _Context, out) -> int:
    """Correct one chunk of samples; write their lines in order; the highest status."""
    from extract_chat.commands.correct import apply_results, result_json

    items = [_prepare(name, index, sample, say, context) for name, index, sample in chunk]
    groups: dict[int, list[_Item]] = {}
    for item in items:
        if item.error is None:
            groups.setdefault(id(item.matcher), []).append(item)
    for members in groups.values():
        _match_group(members)

    worst = 0
    for item in items:
        if item.error is None:
            try:
                code, turns, stopped_at, trajectory, plan = apply_results(
                    item.scene, item.results, item.robot, context.args.rate, item.matcher)
            except ExtractChatError as err:
                item.error = err
        if item.error is not None:
            worst = max(worst, _emit(out, item.name, item.index, item.error.exit_code, error=str(item.error)))
        else:
            worst = max(worst, _emit(out, item.name, item.index, code,
                                     result=result_json(turns, stopped_at, trajectory, plan)))
    out.flush()
    return worst


def _prepare(name: str, index: int, sample, say, context: _Context) -> _Item:
    from extract_chat.language.matcher import clean_utterance

    item = _Item(name, index)
    try:
        if isinstance(sample, ExtractChatError):
            raise sample
        item.scene = sample
        if say is not None:
            item.utterances = list(say)
        elif sample.instruction:
            item.utterances = [clean_utterance(sample.instruction)]
        else:
            raise UserInputError(f"{sample.name} has no instruction of its own; give --say UTTERANCE")
        item.matcher = context.matcher(sample)
        item.robot = context.robot(sample)
    except ExtractChatError as err:
        item.error = err
    return item


def _match_group(members: list[_Item]) -> None:
    """Match every utterance of samples sharing a matcher in one model call (and their new
    phrases in one more); if the batch fails, sample by sample, so the error is its own."""
    from extract_chat.features.generate import generate_features

    matcher = members[0].matcher
    phrases = {p for it in members for f in generate_features(it.scene, matcher.pack) for p in f.phrases}
    matcher.encoder.ensure_phrases(sorted(phrases))
    texts = [u for it in members for u in it.utterances]
    scenes = [it.scene for it in members for _ in it.utterances]
    try:
        matched = matcher.match_many(texts, scenes)
    except ExtractChatError:
        for it in members:
            try:
                it.results = matcher.match_many(it.utterances, it.scene)
            except ExtractChatError as err:
                it.error = err
        return
    row = 0
    for it in members:
        it.results = matched[row:row + len(it.utterances)]
        row += len(it.utterances)


def _emit(out, name: str, index: int | None, status: int, *, result=None, error=None) -> int:
    line = {"file": str(name), "index": index, "status": status}
    if error is not None:
        line["error"] = error
    else:
        line["result"] = result
    out.write(json.dumps(line) + "\n")
    return status
