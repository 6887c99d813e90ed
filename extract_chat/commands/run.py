"""`extract-chat run`: apply corrections as `correct` does, then run the motion.

The corrections go through `correct.apply_corrections` (the same code, so the same
turns and refusals); the motion goes to a backend from `extract_chat.execution`
(`sim` by default: a MuJoCo physics simulation). Exit codes: 0 ran cleanly; 2 bad input;
3 a clarification is needed; 4 refused before moving (the robot stage refused, or the
confirmation was declined); 5 stopped or touched something; 130 Ctrl+C, after the
motion was stopped. Without utterances the scene's trajectory runs as it is.
`--ros2-bag DIR` writes the plan (`trajectory_msgs/msg/JointTrajectory`) and the measured
joints (`sensor_msgs/msg/JointState`) as a ROS 2 bag; `--live` shows the run in Foxglove
at the plan's pace (the command waits until the motion has been shown).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from extract_chat.commands.common import add_live_args, start_live
from extract_chat.commands.correct import add_correction_args, add_ros2_bag_arg


def register(subparsers) -> None:
    from extract_chat.execution import BACKENDS

    p = subparsers.add_parser(
        "run",
        help="apply corrections, then run the motion (default: in a MuJoCo simulation)",
        description="Apply corrections in order as `correct` does, then run the resulting joint trajectory "
                    "on a backend. With no utterance, run the scene's trajectory as it is.",
    )
    add_correction_args(p)
    p.add_argument("--backend", choices=BACKENDS, default="sim",
                   help="where to run: sim (MuJoCo physics, the default) or xarm (a real UFACTORY xArm)")
    p.add_argument("--robot-ip", metavar="ADDRESS", help="the xArm's network address (with --backend xarm)")
    p.add_argument("--yes", action="store_true", help="do not ask before moving a real arm (for scripts)")
    p.add_argument("--json", action="store_true", help="print the turns and the run report as one JSON object")
    p.add_argument("--record", metavar="FILE", type=Path, help="record the corrections and the run to this new MCAP file (an existing file is refused)")
    add_ros2_bag_arg(p)
    add_live_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from extract_chat.commands.common import check_new_recording
    from extract_chat.errors import UserInputError

    if args.robot_ip and args.backend != "xarm":
        raise UserInputError("--robot-ip is for --backend xarm")
    if args.backend == "xarm" and not args.robot_ip:
        raise UserInputError("the xarm backend needs the arm's address: --robot-ip ADDRESS")
    check_new_recording("--record", args.record)
    live = start_live(args)  # a busy port fails before any work
    try:
        return _correct_and_run(args, live)
    finally:
        if live is not None:
            live.close()


def _correct_and_run(args: argparse.Namespace, live) -> int:
    from extract_chat.commands.correct import apply_corrections, describe_turn

    done = apply_corrections(args, require_robot=True, use_instruction=False)
    out: dict = {"turns": done.turns, "stopped_at": done.stopped_at}
    if not args.json:
        for turn in done.turns:
            print(describe_turn(turn))
    if done.code != 0:
        if args.json:
            print(json.dumps({**out, "run": None}))
        else:
            print("nothing ran: " + ("a clarification is needed" if done.code == 3 else "the robot stage refused"))
        return done.code

    if args.backend == "xarm" and not args.yes and not _can_ask():
        reason = (f"not moving the xArm at {args.robot_ip}: there is no terminal to confirm on "
                  "(pass --yes to run without asking); nothing was sent")
        if args.json:
            print(json.dumps({**out, "run": None, "refused": reason}))
        else:
            print(reason)
        return 4

    from extract_chat.execution.backend import open_backend

    backend = open_backend(args.backend, done.robot, done.scene, robot_ip=args.robot_ip)
    on_progress = _progress_line()
    if live is not None:
        on_progress = _live_progress(live, done, on_progress)
    report = execute(backend, done.plan, confirm=_confirmation(args), on_progress=on_progress)
    if args.record is not None:
        _record(args.record, done, report)
    if args.ros2_bag is not None:
        _write_bag(args.ros2_bag, done, report)
    if live is not None:
        _finish_live(live, done, report)
    if report.bug:
        _note_bug(args, done, report)
        print(f"extract-chat: BUG: {report.bug}", file=sys.stderr)
    if args.json:
        print(json.dumps({**out, "duration_s": done.plan.duration_s, "run": report.to_json()}))
    else:
        for note in done.plan.notes:
            print(f"  ! {note}")
        print(report.summary())
        for line in report.lines():
            print(f"  {line}")
    return report.exit_code


def execute(backend, plan, *, confirm, on_progress=None):
    """Run `plan` on `backend`; Ctrl+C asks the backend to stop, and its report is kept.

    A second Ctrl+C while the backend stops is absorbed the same way: the motion is
    always stopped and reported before the command exits with 130.
    """
    from extract_chat.execution.backend import CTRL_C, RunReport, StopSignal

    stop = StopSignal()
    events = backend.execute(plan, stop=stop, confirm=confirm)
    while True:
        try:
            for item in events:
                if isinstance(item, RunReport):
                    if on_progress is not None:
                        on_progress(None)
                    return item
                if on_progress is not None and not stop.is_set():
                    on_progress(item)
            break
        except KeyboardInterrupt:
            stop.request(CTRL_C)  # the backend sees it at its next sample and stops the motion
    if stop.reason == CTRL_C:
        raise KeyboardInterrupt  # interrupted before anything moved
    raise RuntimeError(f"the {backend.name} backend ended without a report")


def _progress_line():
    """A one-line progress bar on a terminal's stderr (None elsewhere); None ends it."""
    if not sys.stderr.isatty():
        return None
    last = {"shown": -1}

    def show(progress) -> None:
        if progress is None:
            if last["shown"] >= 0:
                sys.stderr.write("\n")
            return
        pct = int(progress.fraction * 100)
        if pct // 5 == last["shown"] // 5:
            return
        last["shown"] = pct
        bar = "#" * (pct // 5) + "." * (20 - pct // 5)
        sys.stderr.write(f"\r[{bar}] {progress.time_s:5.1f} / {progress.duration_s:.1f} s")
        sys.stderr.flush()

    return show


def _confirmation(args):
    """`--yes`, a typed "yes" on a terminal, or refuse when nobody can answer."""
    from extract_chat.execution.backend import never_confirm

    if args.yes:
        return lambda _request: True
    if not _can_ask():
        return never_confirm

    def ask(request) -> bool:
        print(request.text(), file=sys.stderr)
        try:
            answer = input("> ")
        except EOFError:
            return False
        return answer.strip().lower() == "yes"

    return ask


def _can_ask() -> bool:
    """A person can answer: stdin and stderr are a terminal."""
    return sys.stdin.isatty() and sys.stderr.isatty()


def _live_progress(live, done, show):
    """Start the live view on the run's context; each progress sample goes to Foxglove at
    the plan's pace (`LiveServer.record_run_sample` with `time_s`), then to `show`."""
    from extract_chat.recording.bridge import context_for, link_poses_at

    live.record_context(**context_for(done.scene, done.robot))
    print(f"extract-chat: live for Foxglove on ws://{live.address}", file=sys.stderr)
    names = list(done.plan.joint_trajectory.joint_names)

    def on_progress(progress) -> None:
        if progress is not None:
            q = progress.measured_q
            live.record_run_sample(names, q, links=link_poses_at(done.robot, q), time_s=progress.time_s)
        if show is not None:
            show(progress)

    return on_progress


def _finish_live(live, done, report) -> None:
    """The run's report after its motion, then wait (bounded) until Foxglove saw it all."""
    from extract_chat.recording.runs import record_run

    record_run(live, report, done.plan, run=1, after_turn=None,
               utterances=[t["utterance"] for t in done.turns if t.get("applied")])
    if not live.drain(done.plan.duration_s + 10.0):
        print("extract-chat: note: the live view did not finish showing the run", file=sys.stderr)


def _write_bag(path: Path, done, report) -> None:
    """The plan and, when the arm moved, the measured joint states as a ROS 2 bag."""
    from extract_chat.formats.ros2_bag import JointSamples, write_ros2_bag

    if not report.moved:
        print(f"extract-chat: not writing {path}: nothing moved", file=sys.stderr)
        return
    samples = JointSamples(tuple(report.joint_names), report.measured_times_s, report.measured_q)
    write_ros2_bag(path, done.plan.joint_trajectory, samples=samples)
    print(f"extract-chat: wrote the ROS 2 bag {path}", file=sys.stderr)


def _record(path: Path, done, report) -> None:
    from extract_chat.recording.runs import record_cli_run

    record_cli_run(path, done.scene, done.robot, done.plan, report, turns=done.turns)


BUG_LOG = "sim_contacts.jsonl"
"""In the sessions folder: one JSON line per plan our checks passed that touched something."""


def _note_bug(args, done, report) -> None:
    """Keep a line about a plan our checks passed and the simulator saw touch something."""
    import time

    from extract_chat.resources import sessions_dir

    entry = {"time": time.strftime("%Y-%m-%dT%H:%M:%S"), "scene": str(args.scene),
             "utterances": list(args.utterances), "robot": done.robot.name, "backend": report.backend,
             "bug": report.bug, "contacts": [c.to_json() for c in report.contacts]}
    path = sessions_dir() / BUG_LOG
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "a", encoding="utf-8") as f:
            f.write(json.dumps(entry) + "\n")
    except OSError as err:
        print(f"extract-chat: could not record the contact in {path} ({err.strerror})", file=sys.stderr)
        return
    print(f"extract-chat: the contact is recorded in {path}", file=sys.stderr)
