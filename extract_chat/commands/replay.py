"""`extract-chat replay FILE`: show a recorded session, or check it against today's templates.

The TUI viewer when there is one (`extract_chat.tui.replay.make_replay_app`), else, and
with `--headless`, the turns as text or JSON Lines. `--rematch` matches every recorded
correction again with today's templates and model and exits 1 when any decision changed,
so a template edit can be guarded in CI by replaying committed sessions.
A file cut mid-session replays up to its last complete turn, with a note on stderr.
`--live` also shows each step of the viewer in Foxglove (see `recording.live`).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import sys
from pathlib import Path

from extract_chat.commands.common import add_language_args, add_live_args, start_live


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "replay",
        help="show a recorded session, or rematch it against today's templates",
        description="Replay a session recording (.mcap). Exit 1 with --rematch when "
        "any recorded decision changes.",
    )
    p.add_argument("file", metavar="FILE", type=Path, help="a session recording (.mcap)")
    p.add_argument(
        "--headless", action="store_true", help="print the turns instead of opening the viewer"
    )
    p.add_argument("--json", action="store_true", help="one JSON object per turn (JSON Lines)")
    p.add_argument(
        "--rematch",
        action="store_true",
        help="match the recorded corrections again; exit 1 if any decision changes",
    )
    add_language_args(p)
    add_live_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError
    from extract_chat.recording.reader import read_session

    if args.live and (args.headless or args.json or args.rematch):
        raise UserInputError("--live shows the replay viewer's steps in Foxglove; drop --headless/--json/--rematch")
    if args.live_address is not None and not args.live:
        raise UserInputError("--live-address needs --live")
    log = read_session(args.file)
    if log.truncated:
        print(
            f"extract-chat: note: {args.file} was cut off (the session did not close); "
            f"read {len(log.turns)} turns up to the last complete record",
            file=sys.stderr,
        )
    if args.rematch:
        return _rematch(args, log, sys.stdout)
    if not args.headless and not args.json:
        if importlib.util.find_spec("extract_chat.tui.replay") is not None:
            from extract_chat.tui.replay import ReplayApp

            live = start_live(args)
            try:
                ReplayApp(log, live=live).run()
            finally:
                if live is not None:
                    live.close()
            return 0
        print(
            "extract-chat: note: no replay viewer is installed; printing the turns", file=sys.stderr
        )
    print_turns(log, sys.stdout, as_json=args.json)
    return 0


def print_turns(log, out, *, as_json: bool) -> None:
    """Every turn, and every run after the turn it followed (JSON: runs have "record": "run")."""
    from extract_chat.recording.replay import (
        format_run,
        format_turn,
        interleave_runs,
        run_summary,
        turn_summary,
    )

    for kind, item in interleave_runs(log.turns, log.runs):
        if kind == "turn":
            out.write((json.dumps(turn_summary(item)) if as_json else format_turn(item)) + "\n")
        else:
            out.write((json.dumps(run_summary(item)) if as_json else format_run(item)) + "\n")
    out.flush()


def _rematch(args, log, out) -> int:
    from extract_chat.commands.common import build_matcher
    from extract_chat.recording.replay import format_rematch, rematch_log, task_of

    matcher = build_matcher(args, task_of(log, args.task))
    try:
        report = rematch_log(log, matcher)
    finally:
        matcher.encoder.save()
    if args.json:
        for r in report.rematches:
            out.write(json.dumps(r.to_json()) + "\n")
        *_, summary = format_rematch(report)
        print(summary, file=sys.stderr)
    else:
        for line in format_rematch(report):
            out.write(line + "\n")
    out.flush()
    return 1 if report.changed else 0
