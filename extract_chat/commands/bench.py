"""`extract-chat bench`: how long each stage of a correction takes, and eval throughput.

The measuring is in `extract_chat.evaluation.bench`; this prints a table, or with
`--json` one object with stable keys (encode_ms, match_ms, deform_ms, ik_ms, timing_ms,
end_to_end_ms, scaling, startup_s, new_scene_ms, eval_samples_per_s, policy_ms, references_ms,
live_latency_ms, decision_ms_per_line (issue 14's policy line: the decision per line without the
model, words policy beside embedding only, p50/p90 ms), goals; and the
start-up keys: cold_first_result_s, cold_first_result_torch_s, tui_first_frame_s,
tui_ready_s (both as drawn in the terminal), tui_first_frame_exit_s, tui_ready_exit_s,
encode_torch_ms, outside_encode_ms, correct_each_samples_per_s).
"""

from __future__ import annotations

import argparse
import json

from extract_chat.commands.common import add_language_args


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "bench",
        help="time each stage (encode, match, deform, IK, timing) and eval throughput",
        description="Latency of each stage for 40- and 200-waypoint trajectories (p50/p90 after warm-up), "
                    "startup, new-scene cost and eval throughput.",
    )
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--repeats", type=int, default=20, metavar="N", help="timed repeats per stage (default 20)")
    p.add_argument("--eval-samples", type=int, default=500, metavar="N",
                   help="generated samples for the eval throughput (default 500)")
    p.add_argument("--no-cold", action="store_true",
                   help="skip the fresh-process figures (cold start, TUI, correct --each: minutes)")
    add_language_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from extract_chat.commands.common import build_matcher
    from extract_chat.errors import UserInputError
    from extract_chat.evaluation.bench import format_bench, run_bench

    if args.repeats < 1:
        raise UserInputError(f"--repeats must be at least 1, got {args.repeats}")
    if args.eval_samples < 1:
        raise UserInputError(f"--eval-samples must be at least 1, got {args.eval_samples}")
    matcher = build_matcher(args, args.task or "manipulation")
    result = run_bench(matcher, args.repeats, eval_samples=args.eval_samples, cold=not args.no_cold)
    matcher.encoder.save()
    print(json.dumps(result) if args.json else format_bench(result))
    return 0
