"""The referring-expression dev set: scenes with two to four objects of one kind, and
lines that say which one ("the left cup", "the red one", "it"), or cannot ("the cup").

Why through the dialogue: "it" means the object of the last turn and "the left one"
answers a question asked a line before, so each script is played line by line in a
real `Session` (no robot: the robot stage is not what is measured), and each line is
judged on its turn record against the file's ground truth: the feature id with the
object's instance id (`obj_distance_increase:cup#1`), or "asked".

Format (`extract_chat/data/refs_devset.jsonl`), one script per line:
    {"scene": "extract_chat/data/refs/two_cups.json", "lines": ["...", ...],
     "expect": ["feature:id" | "asked", ...], "kind": "spatial" | "superlative" |
     "relation" | "attribute" | "pronoun" | "ambiguous" | "answer" | "arm" | "unique",
     "split": "tune" | "report"}

Run: `python -m extract_chat.evaluation.references [--split report] [--failures]`.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from extract_chat.errors import UserInputError
from extract_chat.evaluation.loading import json_lines
from extract_chat.scene import Scene

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_REFS_DEVSET = PROJECT_ROOT / "extract_chat" / "data" / "refs_devset.jsonl"
KINDS = ("spatial", "superlative", "relation", "attribute", "pronoun", "ambiguous", "answer", "arm", "unique")
SPLITS = ("tune", "report")
ASKED = "asked"


@dataclass(frozen=True)
class Script:
    scene: Scene
    lines: tuple[str, ...]
    expect: tuple[str, ...]
    kind: str
    split: str
    line: int


def load_scripts(path: str | Path = DEFAULT_REFS_DEVSET) -> list[Script]:
    """Read the dev set; every line is checked and errors name the file line."""
    from extract_chat.formats.scene_files import load_scene

    path = Path(path)
    scenes: dict[str, Scene] = {}
    out: list[Script] = []
    for n, where, doc in json_lines(path, ("scene", "lines", "expect", "kind", "split")):
        if doc["kind"] not in KINDS or doc["split"] not in SPLITS:
            raise UserInputError(f"{where}: kind must be one of {', '.join(KINDS)}; split tune or report")
        if not isinstance(doc["lines"], list) or len(doc["lines"]) != len(doc["expect"]) or not doc["lines"]:
            raise UserInputError(f"{where}: 'lines' and 'expect' must be lists of the same, non-zero length")
        ref = doc["scene"]
        if ref not in scenes:
            candidates = [Path(ref), path.parent / ref, PROJECT_ROOT / ref]
            found = next((c for c in candidates if c.is_file()), None)
            if found is None:
                raise UserInputError(f"{where}: scene file {ref!r} not found")
            scenes[ref] = load_scene(found)
        out.append(Script(scenes[ref], tuple(doc["lines"]), tuple(doc["expect"]), doc["kind"], doc["split"], n))
    return out


def _outcome(turn: dict) -> str:
    """What a turn did, in the dev set's terms: "asked", or the feature ids it chose."""
    if turn["decision"] == "clarified":
        return ASKED
    ids = []
    for f in turn.get("features") or []:
        ident = f["template"] if f.get("object") is None else f"{f['template']}:{f.get('object_id') or f['object']}"
        ids.append(ident)
    return "+".join(ids) if ids else turn["decision"]


def _instance_error(got: str, want: str, scene: Scene) -> bool:
    """Acted on one of several same-named objects, and not the one meant (or none was meant)."""
    if got == ASKED or ":" not in got:
        return False
    obj = scene.find_object(got.split(":", 1)[1])
    if obj is None or len(scene.same_named(obj)) < 2:
        return False
    return got != want


def run_scripts(matcher, scripts: Sequence[Script]) -> list[dict]:
    """Play every script in a fresh robot-less session; one row per judged line."""
    from extract_chat.dialogue.engine import Session

    rows = []
    for script in scripts:
        session = Session(script.scene, matcher, robot=None)
        for i, (text, want) in enumerate(zip(script.lines, script.expect, strict=True)):
            reply = session.handle(text)
            got = _outcome(reply.turn)
            rows.append({
                "line": script.line, "step": i, "utterance": text, "kind": script.kind, "split": script.split,
                "expect": want, "got": got, "correct": got == want,
                "wrong_instance": _instance_error(got, want, script.scene),
                "reply": reply.text,
            })
    return rows


def summarise(rows: Sequence[dict]) -> dict:
    """Accuracy per kind and overall, the ask rate on ambiguous lines, wrong instances."""
    by_kind: dict[str, list[dict]] = defaultdict(list)
    for r in rows:
        by_kind[r["kind"]].append(r)
    asked_lines = [r for r in rows if r["expect"] == ASKED]

    def rate(items, key="correct"):
        return None if not items else sum(bool(r[key]) for r in items) / len(items)

    return {
        "n": len(rows),
        "accuracy": rate(rows),
        "kinds": {k: {"n": len(v), "accuracy": rate(v)} for k, v in sorted(by_kind.items())},
        "ambiguous_asked_rate": rate(asked_lines),
        "wrong_instance": sum(r["wrong_instance"] for r in rows),
        "failures": [r for r in rows if not r["correct"]],
    }


def format_summary(s: dict) -> str:
    def pct(x):
        return "  -  " if x is None else f"{100 * x:5.1f}%"

    lines = [f"{'kind':<12} {'n':>4}  right object and feature (or asked)"]
    lines += [f"{k:<12} {v['n']:>4}  {pct(v['accuracy'])}" for k, v in s["kinds"].items()]
    lines += [f"{'all':<12} {s['n']:>4}  {pct(s['accuracy'])}", "",
              f"lines that should ask, asked:           {pct(s['ambiguous_asked_rate'])}",
              f"acted on the wrong one of same-named:   {s['wrong_instance']}"]
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.references",
                                description=__doc__.split("\n")[0])
    p.add_argument("path", nargs="?", default=str(DEFAULT_REFS_DEVSET))
    p.add_argument("--split", choices=(*SPLITS, "all"), default="tune")
    p.add_argument("--failures", action="store_true")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    try:
        scripts = load_scripts(args.path)
    except (UserInputError, OSError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.split != "all":
        scripts = [s for s in scripts if s.split == args.split]

    from extract_chat.features.templates import load_pack
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    encoder = default_encoder()
    matcher = Matcher(encoder, load_pack("manipulation", overlay=False))
    summary = summarise(run_scripts(matcher, scripts))
    encoder.save()
    if args.json:
        print(json.dumps(summary, indent=1))
        return 0
    print(format_summary(summary))
    if args.failures:
        for f in summary["failures"]:
            print(f"  {f['line']:>4}.{f['step']} [{f['kind']}] {f['utterance']!r}: want {f['expect']}, got {f['got']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
