"""`extract-chat match`: which feature each utterance means, and how sure we are."""

from __future__ import annotations

import argparse
import json

from extract_chat.commands.common import (
    add_language_args,
    build_matcher,
    task_for,
    utterances_or_stdin,
)


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "match",
        help="match corrections to the scene's features (no trajectory change)",
        description="Match each utterance to a feature of the scene. `-` reads one utterance per line from stdin.",
    )
    p.add_argument("utterances", nargs="+", metavar="UTTERANCE", help="a correction (quote it), or - for stdin")
    p.add_argument("--scene", metavar="FILE", help="scene file (native or LaTTe); default: the bundled demo scene")
    p.add_argument("--index", type=int, default=0, help="sample to use from a file holding many (default 0)")
    p.add_argument("--json", action="store_true", help="one JSON object per line (JSON Lines)")
    add_language_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from extract_chat.errors import UserInputError
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.language.matcher import clean_utterance

    utterances = utterances_or_stdin(list(args.utterances))
    for i, u in enumerate(utterances):
        try:
            clean_utterance(u)
        except UserInputError as err:
            raise UserInputError(f"utterance {i + 1}: {err}") from None
    from extract_chat.resources import default_scene_for

    scene = load_scene(args.scene or default_scene_for(args.task), args.index)
    matcher = build_matcher(args, task_for(args, scene))
    results = [ask_what_is_missing(r, matcher, scene) for r in matcher.match_many(utterances, scene)]
    matcher.encoder.save()
    for r in results:
        if args.json:
            print(json.dumps(r.to_json()), flush=True)
        else:
            print(format_result(r))
    return 3 if any(r.needs_clarification for r in results) else 0


def ask_what_is_missing(result, matcher, scene):
    """As the chat: a line naming no direction ("adjust it") or no object ("move closer")
    is a question, never a motion (`dialogue.questions.ask_what_is_missing`)."""
    from extract_chat.dialogue.questions import ask_what_is_missing as ask

    return ask(result, matcher.index(scene).features, [o.name for o in scene.objects])


def format_result(r) -> str:
    lines = [f"> {r.utterance}"]
    if r.needs_clarification:
        lines.append(f"  ? {r.question}")
    for f in r.features:
        how = f"x{f.intensity:g}" if f.amount is None else f"{f.amount:g}"
        lines.append(f"  = {f.feature.id}  {f.confidence:.3f}  ({how})  via {f.phrase!r}")
    lines += [f"  ! {note}" for note in r.notes]
    chosen = {f.feature.id for f in r.features}
    for c in [c for c in r.candidates if c.feature.id not in chosen][:4]:
        lines.append(f"    {c.feature.id}  {c.score:.3f}  via {c.phrase!r}")
    return "\n".join(lines)
