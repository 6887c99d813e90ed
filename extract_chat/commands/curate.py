"""`extract-chat curate FILE_OR_DIR ...`: propose template phrases from what went wrong.

Reads every session given (folders: every `*.mcap` below them), finds the turns that
went wrong and what the person finally meant, proposes their words as new phrases,
and shows what the proposals would fix and change before anything is written.
`--json` prints it all and writes nothing; `--apply` writes every proposal; otherwise an
interactive review on the terminal (accept / edit / skip), written only at the end, so
cancelling writes nothing. The review is full-screen (`extract_chat.tui.curate`) when
stdin and stdout are terminals; `--plain`, or a piped stdout, asks line by line instead
(for screen readers). Without a terminal and without `--apply`, the proposals are
printed and nothing is written.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path

from extract_chat.commands.common import add_language_args


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "curate",
        help="propose template phrases from the turns that went wrong",
        description="Collect clarifications, low-confidence and undone corrections from "
        "session recordings and propose the person's words as phrases.",
    )
    p.add_argument(
        "paths",
        metavar="FILE_OR_DIR",
        nargs="+",
        type=Path,
        help="session recordings or folders of them",
    )
    p.add_argument("--apply", action="store_true", help="write every proposal without asking")
    p.add_argument(
        "--json",
        action="store_true",
        help="print proposals and their effect as JSON; write nothing",
    )
    p.add_argument(
        "--plain",
        action="store_true",
        help="review line by line instead of full-screen (e.g. for a screen reader)",
    )
    add_language_args(p)
    p.set_defaults(func=run)


def collect_logs(paths, warn: Callable[[str], None]) -> list:
    """Read the sessions; a foreign file named on its own is an error, one in a folder a note."""
    from extract_chat.errors import UserInputError
    from extract_chat.recording.reader import read_session

    logs = []
    for path in paths:
        if path.is_dir():
            for file in sorted(path.rglob("*.mcap")):
                try:
                    logs.append(read_session(file))
                except UserInputError as err:
                    warn(f"skipped {err}")
        else:
            logs.append(read_session(path))
    if not logs:
        raise UserInputError(
            "no session recordings (*.mcap) found in " + ", ".join(str(p) for p in paths)
        )
    for log in logs:
        if log.truncated:
            warn(f"{log.path} was cut off; using its {len(log.turns)} complete turns")
    return logs


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError

    if args.apply and args.json:
        raise UserInputError("--json writes nothing; drop --apply or --json")

    def warn(text: str) -> None:
        print(f"extract-chat: note: {text}", file=sys.stderr)

    logs = collect_logs(args.paths, warn)
    matchers = {}
    try:
        plan = curate(logs, args, matchers, warn)
        if args.json:
            print(json.dumps(plan.to_json(), indent=1))
            return 0
        if args.apply:
            _print_plan(plan, sys.stdout)
            _write(plan.proposals, matchers, sys.stdout)
            return 0
        if not sys.stdin.isatty():
            _print_plan(plan, sys.stdout)
            print("Nothing written (stdin is not a terminal; pass --apply to write these).")
            return 0
        if args.plain or not sys.stdout.isatty() or not plan.proposals:
            chosen = review(plan, matchers, input_fn=input, out=sys.stdout, task_override=args.task)
            if chosen:
                _write(chosen, matchers, sys.stdout)
            return 0
        return _review_full_screen(plan, matchers, args.task, sys.stdout)
    finally:
        for m in matchers.values():
            m.encoder.save()


class Plan:
    """Failures found, proposals made, what could not be proposed, and the effect."""

    def __init__(self, logs, failures, proposals, unproposed, effect):
        self.logs, self.failures, self.proposals, self.unproposed, self.effect = (
            logs,
            failures,
            proposals,
            unproposed,
            effect,
        )

    def to_json(self) -> dict:
        return {
            "sessions": [log.path for log in self.logs],
            "failures": [f.to_json() for f in self.failures],
            "proposals": [p.to_json() for p in self.proposals],
            "not_proposed": [u.to_json() for u in self.unproposed],
            "effect": self.effect.to_json(),
        }


def curate(logs, args, matchers: dict, warn: Callable[[str], None]) -> Plan:
    """Find failures, propose phrases, judge them; fills `matchers` (task -> today's Matcher)."""
    from extract_chat.commands.common import build_matcher
    from extract_chat.recording import curation
    from extract_chat.recording.replay import task_of

    usable = []
    for log in logs:
        if log.scene_json is None:
            warn(f"{log.path} ends before its scene was written; skipped")
            continue
        task = task_of(log, args.task)
        if task not in matchers:
            matchers[task] = build_matcher(args, task)
        usable.append(log)
    failures = [
        f
        for log in usable
        for f in curation.find_failures(log, threshold=args.threshold, task=args.task)
    ]
    proposals, unproposed = curation.propose(usable, failures, matchers)
    effect = curation.evaluate(usable, failures, proposals, matchers, task_override=args.task)
    proposals, dropped = curation.prune(proposals, effect)
    if dropped:
        unproposed += dropped
        effect = curation.evaluate(usable, failures, proposals, matchers, task_override=args.task)
    return Plan(usable, failures, proposals, unproposed, effect)


def _print_plan(plan: Plan, out) -> None:
    out.write(
        f"{len(plan.logs)} session(s), {len(plan.failures)} turn(s) that went wrong, "
        f"{len(plan.proposals)} proposal(s)\n"
    )
    feature = None
    for i, p in enumerate(plan.proposals, 1):
        if p.feature != feature:
            feature = p.feature
            out.write(f"{feature}:\n")
        out.write(f"  {i}. {p.phrase!r}  ({p.template})\n")
        for f in p.failures:
            fixed = "fixed" if f.key in plan.effect.fixed else "NOT fixed"
            out.write(
                f"       from {Path(f.session).name} #{f.index} {f.utterance!r}: {f.how} [{fixed}]\n"
            )
    for u in plan.unproposed:
        out.write(
            f"  not proposed: {Path(u.failure.session).name} #{u.failure.index} "
            f"{u.failure.utterance!r}: {u.why}\n"
        )
    if plan.proposals:
        out.write(f"Together they would {plan.effect.summary()}.\n")
        for c in plan.effect.changed:
            out.write(
                f"  would change {Path(c['session']).name} #{c['index']} {c['utterance']!r}: "
                f"{c['before']} -> {c['after']}\n"
            )
    out.flush()


def review(
    plan: Plan,
    matchers: dict,
    *,
    input_fn: Callable[[str], str],
    out,
    task_override: str | None = None,
) -> list:
    """Ask about each proposal (accept / edit / skip), then confirm; [] when cancelled.

    Nothing is written here: the caller writes what this returns, so Ctrl-C or the end
    of input at any prompt leaves the templates as they were.
    """
    from extract_chat.recording import curation

    _print_plan(plan, out)
    if not plan.proposals:
        return []
    chosen = []
    try:
        for i, p in enumerate(plan.proposals, 1):
            while True:
                answer = (
                    input_fn(
                        f"[{i}/{len(plan.proposals)}] add {p.phrase!r} to {p.template}? "
                        "[a]ccept / [e]dit / [s]kip: "
                    )
                    .strip()
                    .lower()
                )
                if answer in ("a", "accept", "y", "yes"):
                    chosen.append(p)
                    break
                if answer in ("s", "skip", "n", "no", ""):
                    break
                if answer in ("e", "edit"):
                    edited = _edit(p, matchers, input_fn, out)
                    if edited is not None:
                        chosen.append(edited)
                        break
                    continue
                out.write("  answer a, e or s\n")
        if not chosen:
            out.write("Nothing accepted; nothing written.\n")
            return []
        effect = curation.evaluate(
            plan.logs, plan.failures, chosen, matchers, task_override=task_override
        )
        confirm = (
            input_fn(f"Write {len(chosen)} phrase(s)? They would {effect.summary()}. [y/N]: ")
            .strip()
            .lower()
        )
    except (EOFError, KeyboardInterrupt):
        out.write("\nCancelled; nothing written.\n")
        return []
    if confirm not in ("y", "yes"):
        out.write("Nothing written.\n")
        return []
    return chosen


def _review_full_screen(plan: Plan, matchers: dict, task_override, out) -> int:
    """The Textual review; it writes (only after its final confirm) and says what it wrote."""
    from extract_chat.tui.curate import make_curation_app

    lines = make_curation_app(plan, matchers, task_override=task_override).run()
    if lines is None:
        out.write("Cancelled; nothing written.\n")
    for line in lines or ():
        out.write(line + "\n")
    out.flush()
    return 0


def _edit(p, matchers: dict, input_fn, out):
    """The proposal with the person's wording; None (ask again) when it cannot be a phrase."""
    from extract_chat.errors import UserInputError
    from extract_chat.tui.curation_state import edited_proposal

    text = input_fn("  phrase ({obj} for the object): ")
    if not text.strip():
        return None
    try:
        return edited_proposal(p, text, matchers[p.task].pack.get(p.template).scene_specific)
    except UserInputError as err:
        out.write(f"  {err}\n")
        return None


def _write(proposals, matchers: dict, out) -> None:
    from extract_chat.recording import curation

    for line in curation.apply(proposals, matchers):
        out.write(line + "\n")
    out.flush()
