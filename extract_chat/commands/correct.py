"""`extract-chat correct`: apply corrections to a scene file's trajectory.

Each utterance applies to the result of the one before, and is read against it as in the
chat: "go up" "more" repeats the rise, "too much" / "the other way" / "no, left" redo the
last change instead, "undo" / "redo" / "start over" move in the history and "thanks"
changes nothing (`dialogue.followups`). Exit 0 when every line was carried out; 3 when a
turn needs clarification or cannot be done ("undo" with nothing to undo; the turns before
it stay applied, the JSON says where it stopped); 4 when the robot stage refuses a result
(the previous trajectory stays). A step said without an amount ("go lower") that fails
whole is first done smaller, as far as the robot can, with the chat's note
(`dialogue.amounts.shrink_vague_planned`); a length the person said is never shrunk.
`-` alone reads the utterances from stdin, one per line.
`-o` writes the corrected scene in the input's format only when every line was carried out;
so do `--joint-csv`, `--joint-json` and `--ros2-bag DIR` (a rosbag2 folder with MCAP
storage holding the plan as one `trajectory_msgs/msg/JointTrajectory`; DIR must not exist,
and is checked before any work). An output file that exists is refused (exit 2) unless
`--force` is given.

`--each FILE...` corrects many scenes in one process (the model loads once): every file
is a scene and every sample of a JSON Lines file its own scene, each corrected with the
given utterances or else its own instruction (`extract_chat.commands.correct_each`).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

from extract_chat.commands.common import (
    add_force_arg,
    add_language_args,
    add_robot_arg,
    build_matcher,
    check_output_file,
    robot_spec_for,
    task_for,
)


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "correct",
        help="apply corrections to a scene's trajectory",
        description="Apply corrections in order. With no utterance, use the file's own instruction (LaTTe formats).",
    )
    add_correction_args(p)
    p.add_argument("--each", action="store_true",
                   help="every argument is a scene file, every sample of a file its own scene, corrected "
                        "with its own instruction (or each --say); one JSON line per sample; exit 0 when "
                        "every sample applied, else the highest status")
    p.add_argument("--say", action="append", metavar="UTTERANCE", default=None,
                   help="with --each: the correction for every sample instead of its own (repeatable, in order)")
    p.add_argument("--json", action="store_true", help="print the turns and the trajectory as JSON")
    p.add_argument("-o", "--output", metavar="OUT", type=Path, help="write the corrected scene (input's format)")
    p.add_argument("--joint-csv", metavar="FILE", type=Path, help="write the joint trajectory as CSV (time, joints)")
    p.add_argument("--joint-json", metavar="FILE", type=Path, help="write the joint trajectory as JSON")
    add_ros2_bag_arg(p)
    add_force_arg(p)
    p.set_defaults(func=run)


@dataclass
class Corrected:
    """The corrections applied in order: one dict per turn, the exit code so far (0, 3 or 4),
    the turn it stopped at, the resulting trajectory and its robot plan (None without a robot)."""

    scene: object
    robot: object
    turns: list[dict]
    code: int
    stopped_at: int | None
    trajectory: object
    plan: object


def add_correction_args(p: argparse.ArgumentParser) -> None:
    """The scene, the utterances and what `apply_corrections` reads (shared with `run`)."""
    p.add_argument("scene", metavar="SCENE_FILE")
    p.add_argument("utterances", nargs="*", default=[], metavar="UTTERANCE",
                   help="corrections in order, or - for stdin (correct --each: more scene files)")
    p.add_argument("--index", type=int, default=0, help="sample to use from a file holding many (default 0)")
    p.add_argument("--rate", type=float, default=100.0, metavar="HZ", help="joint trajectory sample rate (default 100)")
    add_language_args(p)
    add_robot_arg(p)


def add_ros2_bag_arg(p: argparse.ArgumentParser) -> None:
    """`--ros2-bag DIR` (shared with `run`)."""
    p.add_argument("--ros2-bag", metavar="DIR", type=Path,
                   help="write the joint trajectory as a ROS 2 bag folder (rosbag2, MCAP storage); DIR must not exist")


def check_rate(args: argparse.Namespace) -> None:
    """`--rate`, checked before any work (one place for `correct`, `correct --each` and `run`)."""
    from extract_chat.errors import UserInputError

    if not 1.0 <= args.rate <= 1000.0:
        raise UserInputError(f"--rate must be between 1 and 1000 Hz, got {args.rate}")


def apply_corrections(args: argparse.Namespace, *, require_robot: bool = False,
                      use_instruction: bool = True) -> Corrected:
    """Load the scene and apply each utterance to the result of the one before.

    Stops at the first turn that needs a clarification (code 3) or that the robot stage
    refuses (code 4; the previous trajectory stays). Without utterances the scene's own
    instruction is used (`use_instruction`), else the trajectory is kept as it is (no
    model is loaded). `require_robot` refuses a scene that has no robot (exit 2), for
    commands that must move one.
    """
    from extract_chat.errors import UserInputError
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import clean_utterance

    check_rate(args)
    scene = load_scene(args.scene, args.index)
    from extract_chat.commands.common import utterances_or_stdin

    utterances = utterances_or_stdin(list(args.utterances))
    if not utterances and use_instruction:
        if not scene.instruction:
            raise UserInputError(f"{args.scene} has no instruction of its own; give an utterance")
        utterances = [scene.instruction]
    utterances = [clean_utterance(u) for u in utterances]
    robot = None
    spec = robot_spec_for(args, scene)
    if spec is not None:
        from extract_chat.kinematics.robot import load_robot

        robot = load_robot(spec)
    elif require_robot:
        raise UserInputError(f"{args.scene}: no robot to run (a LaTTe file or --robot none); give --robot NAME")
    elif getattr(args, "joint_csv", None) or getattr(args, "joint_json", None) or getattr(args, "ros2_bag", None):
        raise UserInputError("--joint-csv/--joint-json/--ros2-bag need a robot (--robot NAME)")
    if getattr(args, "ros2_bag", None) is not None:
        from extract_chat.formats.ros2_bag import check_bag_target

        check_bag_target(args.ros2_bag)  # fail before any work, not after it

    results = []
    if utterances:
        matcher = build_matcher(args, task_for(args, scene))
        from extract_chat.commands.match import ask_what_is_missing

        results = [ask_what_is_missing(r, matcher, scene)
                   for r in _with_it(matcher, utterances, scene, matcher.match_many(utterances, scene))]
        matcher.encoder.save()
    code, turns, stopped_at, trajectory, plan = apply_results(scene, results, robot, args.rate,
                                                              matcher if utterances else None)
    return Corrected(scene, robot, turns, code, stopped_at, trajectory, plan)


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError
    from extract_chat.formats.scene_files import write_scene

    if args.each:
        check_rate(args)
        from extract_chat.commands.correct_each import run_each

        return run_each(args, sys.stdout)
    if args.say:
        raise UserInputError("--say is for --each; give the utterances after the scene file")
    for flag, path in (("-o", args.output), ("--joint-csv", args.joint_csv), ("--joint-json", args.joint_json)):
        check_output_file(flag, path, force=args.force)
    done = apply_corrections(args)
    scene, robot, turns, code, stopped_at, trajectory, plan = (
        done.scene, done.robot, done.turns, done.code, done.stopped_at, done.trajectory, done.plan)
    if args.json:
        print(json.dumps(result_json(turns, stopped_at, trajectory, plan)))
    else:
        for t in turns:
            print(describe_turn(t))
        if plan is not None:
            print(robot_line(robot, plan))
    if code == 0:
        if args.output:
            write_scene(scene, args.output, trajectory)
        try:
            if plan is not None and args.joint_csv:
                plan.joint_trajectory.to_csv(args.joint_csv)
            if plan is not None and args.joint_json:
                args.joint_json.write_text(json.dumps(plan.joint_trajectory.to_json_dict()) + "\n")
        except OSError as err:
            raise UserInputError(f"cannot write {err.filename} ({err.strerror})") from None
        if plan is not None and args.ros2_bag is not None:
            from extract_chat.formats.ros2_bag import write_ros2_bag

            write_ros2_bag(args.ros2_bag, plan.joint_trajectory)
    else:
        for out in (args.output, args.ros2_bag):
            if out is not None:
                print(f"extract-chat: not writing {out}: turn {stopped_at + 1} did not apply", file=sys.stderr)
    return code


def robot_line(robot, plan) -> str:
    """The robot stage's verdict, with what it changed (a speed the hard limits capped)."""
    line = f"robot {robot.config.name}: executable, {plan.joint_trajectory.duration_s:.2f} s"
    return line + "".join(f"\n  ! {note}" for note in plan.notes)


def apply_results(scene, results, robot, rate_hz: float, matcher=None):
    """Apply matched turns in order, stopping at the first that asks (3) or that the robot
    stage refuses (4). Returns (status, turn dicts, stopped_at, trajectory, plan).

    With the `matcher`, every line is read against the change in effect as in the chat
    (`dialogue.followups`): "more", "too much", "no, left" act on it; "undo", "redo",
    "start over" move in the history (`dialogue.history.Timeline`, the chat's own); "thanks"
    changes nothing and is not an error. "undo" or "redo" with nothing to move to cannot
    be done: it stops there (3), as a question would."""
    from extract_chat.dialogue.followups import Change
    from extract_chat.dialogue.history import Snapshot, Timeline, changed
    from extract_chat.dialogue.stray_answers import stray_answer
    from extract_chat.errors import InfeasibleTrajectory
    from extract_chat.pipeline import apply_matches

    timeline = Timeline(Snapshot(scene.trajectory, {}, None, "the initial trajectory"))
    turns, code, stopped_at = [], 0, None
    for i, result in enumerate(results):
        said = result.utterance
        if matcher is not None and (result.out_of_scope or result.needs_clarification):
            from extract_chat.dialogue.followups import without_same_amount

            alone = without_same_amount(said, timeline.current.change)  # "now right by the same amount"
            retry = None if alone is None else matcher.match(alone, scene)
            if retry is not None and not retry.out_of_scope and not retry.needs_clarification:
                result = retry
        turn = {**result.to_json(), "utterance": said}
        matches, replace_last = result.features, False
        resolved = _followup(said, timeline.current.change, scene, matcher) if matcher is not None else None
        if resolved is not None:
            res, replacing = resolved
            turn.update(kind="followup", action=res.action, resolved_from=res.resolved_from,
                        explanation=res.explanation, features=[m.to_json() for m in res.matches],
                        needs_clarification=False, question=None, reason=None)
            if res.action in HISTORY_ACTIONS:
                problem = _move_in_history(timeline, res.action, turn)
                turns.append(turn)
                if problem is not None:
                    turn.update(applied=False, needs_clarification=True, question=problem)
                    code, stopped_at = 3, i
                    break
                continue
            if res.action not in ("apply", "replace"):
                if res.action == "ask" and replacing is not None:  # "no, I meant sideways": which way?
                    asked = replacing.question
                elif res.action == "ask_amount":  # "2 more": 2 what?
                    asked = res.explanation
                else:
                    asked = (f"I can't tell what you mean: {res.explanation or res.category}. "
                             "Say how the motion should change (e.g. 'go a bit lower').")
                turn.update(applied=False, needs_clarification=True, question=asked)
                turns.append(turn)
                code, stopped_at = 3, i
                break
            matches, replace_last = res.matches, res.action == "replace"
        elif result.needs_clarification:
            turn["applied"] = False
            stray = stray_answer(said, timeline.current.label if timeline.current.change is not None else None)
            if stray is not None:  # "no" or "2" alone: the chat's question, not the feature list
                turn.update(kind="followup", question=stray.text, reason="no question open")
            turns.append(turn)
            code, stopped_at = 3, i
            break
        elif matcher is not None:  # "higher still" after "go up 2 cm": the chat's scale (`followups.like_last`)
            from extract_chat.dialogue.followups import like_last, same_amount

            matches, how = like_last(matches, timeline.current.change)
            if not how:
                matches, how, question = same_amount(said, matches, timeline.current.change)
                if question:
                    turn.update(applied=False, needs_clarification=True, question=f"I can't tell how much: {question}.")
                    turns.append(turn)
                    code, stopped_at = 3, i
                    break
            if how:
                turn.update(features=[m.to_json() for m in matches], explanation=f"{said!r}: {how}",
                            resolved_from=timeline.current.change.turn_index)
        before = timeline.previous if replace_last else timeline.current
        applied = apply_matches(scene, before.trajectory, matches, dict(before.state))
        turn["effect"] = applied.effect
        turn["notes"] = [*result.resolution, *applied.notes]
        plan = None
        if robot is not None:
            from extract_chat.kinematics.plan import plan_trajectory, speed_reached

            try:
                plan = plan_trajectory(robot, scene, applied.trajectory, rate_hz=rate_hz)
            except InfeasibleTrajectory as err:
                smaller = _smaller_step(scene, robot, rate_hz, before, matches, str(err))
                if smaller is None:
                    turn["applied"] = False
                    turn["rejected"] = str(err)
                    turns.append(turn)
                    code, stopped_at = 4, i
                    break
                matches, applied, plan, note = smaller  # "go lower" said no amount: a smaller step, said so
                turn.update(effect=applied.effect, features=[m.to_json() for m in matches],
                            notes=[*result.resolution, note, *applied.notes])
            applied_trajectory = speed_reached(robot, scene, applied.trajectory)
        else:
            applied_trajectory = applied.trajectory
        snapshot = Snapshot(applied_trajectory, applied.state, plan, applied.effect, change=Change(i, said, tuple(matches)))
        if not changed(before, applied_trajectory, applied.state):
            turn["notes"].append(NO_STEP_NOTE)  # the chat refuses it: no step, so "undo" goes past it
        elif replace_last:
            timeline.replace_last(snapshot)
        else:
            timeline.push(snapshot)
        turn["applied"] = True
        turns.append(turn)
    current = timeline.current
    plan = current.plan
    if robot is not None and plan is None and code == 0:
        from extract_chat.kinematics.plan import plan_trajectory

        plan = plan_trajectory(robot, scene, current.trajectory, rate_hz=rate_hz)
    return code, turns, stopped_at, current.trajectory, plan


def _smaller_step(scene, robot, rate_hz: float, before, matches, err: str):
    """A step said without an amount ("go lower") that the robot cannot do whole, done as
    far as it can, as in the chat (`dialogue.amounts.shrink_vague_planned`, the same
    search and words): (matches, applied, plan, note), or None (an amount the person
    said, or too little of the step doable: the line is refused)."""
    from extract_chat.dialogue.amounts import shrink_vague_planned, smaller_step_note
    from extract_chat.kinematics.plan import plan_trajectory

    found = shrink_vague_planned(scene, lambda t: plan_trajectory(robot, scene, t, rate_hz=rate_hz), before, matches)
    if found is None:
        return None
    done, applied, plan, fraction, _ = found
    return list(done), applied, plan, smaller_step_note(err, fraction)


NO_STEP_NOTE = "the motion did not change, so this is no step of its own (undo and 'more' go past it)"
"""The note on a line that changed nothing (the chat refuses such a line and records no step)."""
HISTORY_ACTIONS = ("undo", "redo", "reset", "ack")
"""Follow-ups that move in the history (or, "ack", acknowledge) instead of applying a change."""


def _move_in_history(timeline, action: str, turn: dict) -> str | None:
    """Do `action` on the timeline and say what it did in `turn` (`effect`, `applied`);
    the reason it cannot be done, or None. The words are the chat's (`dialogue.commands`)."""
    from extract_chat.dialogue.history import step_words

    turn["notes"] = []
    if action in ("undo", "redo"):
        step = timeline.undo() if action == "undo" else timeline.redo()
        if step is None:
            return "Nothing to undo: this is the initial trajectory." if action == "undo" else "Nothing to redo."
        what = step_words(step)
        turn.update(applied=True, effect=f"{'undone' if action == 'undo' else 'redone'}: {what}",
                    resolved_from=None if step.change is None else step.change.turn_index)
    elif action == "reset":
        moved = timeline.reset()
        turn.update(applied=moved, effect="back to the initial trajectory" if moved
                    else "already at the initial trajectory")
    else:
        turn.update(applied=False, effect="nothing to change")
    return None


def result_json(turns, stopped_at, trajectory, plan) -> dict:
    """What `correct --json` prints for one scene."""
    out = {"turns": turns, "stopped_at": stopped_at, "trajectory": trajectory.as_rows()}
    if plan is not None:
        out["joint_trajectory"] = plan.joint_trajectory.to_json_dict()
        out["duration_s"] = plan.joint_trajectory.duration_s
    return out


def _with_it(matcher, utterances, scene, results):
    """Lines that say "near it" are matched again knowing the object of the line before
    (one batch for all lines first; only these few pay for a second call)."""
    from extract_chat.language.references import read_pronoun

    out = list(results)
    last = None
    for i, u in enumerate(utterances):
        if last is not None and read_pronoun(u, scene, last) is not None:
            out[i] = matcher.match(u, scene, last_object=last)
        for f in out[i].features:
            if f.feature.object is not None:
                last = f.feature.object.ref
    return out


def _followup(text: str, last, scene, matcher):
    """The chat's reading of a line against the change before it (None: a correction)."""
    from extract_chat.dialogue.followups import resolve

    return resolve(text, last, matcher.index(scene).features, [o.name for o in scene.objects],
                   lambda t: matcher.match(t, scene), scene=scene)


def describe_turn(turn: dict) -> str:
    head = f"> {turn['utterance']}"
    if turn.get("rejected"):
        return f"{head}\n  refused by the robot stage: {turn['rejected']} (previous trajectory kept)"
    if turn.get("needs_clarification") or not turn.get("effect"):
        return f"{head}\n  ? {turn['question']}"
    if turn.get("action") in HISTORY_ACTIONS:
        return f"{head}\n  - {turn['effect']}"
    feats = ", ".join(f"{f['id']} ({f['confidence']:.2f})" for f in turn["features"])
    lines = [f"{head}\n  = {feats}: {turn['effect']}"]
    if turn.get("explanation"):
        lines.append(f"  ({turn['explanation']})")
    lines += [f"  ! {n}" for n in turn.get("notes", [])]
    return "\n".join(lines)
