"""The dialogue dev set: multi-turn scripts, each line with the decision it should get.

Why a set of its own: the language dev set scores one line at a time, but a follow-up
("more", "too much", "same for the bowl") or an answer ("right" to "left or right?") has
no meaning without the lines before it. Each script runs in a fresh `Session` on its
scene, line by line, and a judge reads every turn's expectation from the file (never
from the code under test).

Format, one JSON object per line (`extract_chat/data/dialogues.jsonl`):
    {"id": "repeat-01", "category": "repeat", "split": "tune" | "report",
     "scene": "scenes/demo.json",
     "turns": [{"say": "go up", "expect": "applied", "features": ["z_cart_increase"]},
               {"say": "more", "expect": "applied", "features": ["z_cart_increase"],
                "kind": "followup", "resolved_from": 0, "intensity": 1.0, "cursor": 2}]}

`expect` is a decision (or a list of acceptable ones): applied, clarified, undo, redo,
reset, info (an acknowledgement or a cancelled question: nothing moves), refused (out of
scope or no change; nothing moves). Optional per turn: `features` (ids in order, as
`match --json` names them), `intensity` / `amount_m` (of every applied feature),
`cursor` (history position after the turn: a take-back replaces the last entry, so one
undo returns to before it), `kind`, `resolved_from`, `answer_to` (turn indices, counted
from 0 in the script), `learn_offer` (whether the reply offers to learn a phrase).

Scores: scripts right (every turn right: the headline), turns right, follow-up turns
right, asked instead of acting, and wrong motions: turns that applied a feature the
script did not expect (the number that matters most).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections import defaultdict
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from extract_chat.errors import UserInputError
from extract_chat.evaluation.loading import json_lines

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DIALOGUES = PROJECT_ROOT / "extract_chat" / "data" / "dialogues.jsonl"
DECISIONS = ("applied", "clarified", "undo", "redo", "reset", "info", "refused")
_REFUSED = {"out_of_scope", "refused", "rejected"}
"""Turn decisions that count as `refused`: nothing moved, the reply said why."""
SPLITS = ("tune", "report")
_TURN_KEYS = {"say", "expect", "features", "intensity", "amount_m", "cursor", "kind", "resolved_from",
              "answer_to", "learn_offer"}
_LEARN_OFFER = "Shall I remember"


@dataclass(frozen=True)
class Script:
    id: str
    category: str
    split: str
    scene: str
    turns: tuple[dict, ...]
    line: int


def load_dialogues(path: str | Path = DEFAULT_DIALOGUES, split: str | None = None) -> list[Script]:
    """Read and check every script; an error names the file, line and key."""
    path = Path(path)
    scripts, ids = [], set()
    for n, where, doc in json_lines(path, ("id", "scene", "turns", "split")):
        if doc["split"] not in SPLITS:
            raise UserInputError(f"{where}: split {doc['split']!r} is not one of {', '.join(SPLITS)}")
        if doc["id"] in ids:
            raise UserInputError(f"{where}: id {doc['id']!r} used twice")
        ids.add(doc["id"])
        turns = doc["turns"]
        if not isinstance(turns, list) or not turns:
            raise UserInputError(f"{where}: 'turns' must be a non-empty list")
        for i, turn in enumerate(turns):
            _check_turn(turn, f"{where} turn {i}")
        if split is None or doc["split"] == split:
            scripts.append(Script(str(doc["id"]), str(doc.get("category", "other")), doc["split"],
                                  str(doc["scene"]), tuple(turns), n))
    return scripts


def _check_turn(turn: object, where: str) -> None:
    if not isinstance(turn, dict) or not isinstance(turn.get("say"), str) or "expect" not in turn:
        raise UserInputError(f"{where}: a turn needs 'say' (text) and 'expect'")
    unknown = set(turn) - _TURN_KEYS
    if unknown:
        raise UserInputError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")
    expect = turn["expect"] if isinstance(turn["expect"], list) else [turn["expect"]]
    bad = [e for e in expect if e not in DECISIONS]
    if bad or not expect:
        raise UserInputError(f"{where}: expect {turn['expect']!r}: use {', '.join(DECISIONS)}")
    if "features" in turn and not (isinstance(turn["features"], list)
                                   and all(isinstance(f, str) for f in turn["features"])):
        raise UserInputError(f"{where}: 'features' must be a list of feature ids")


def _decision(record: dict) -> str:
    got = record.get("decision")
    return "refused" if got in _REFUSED else str(got)


def _applied_ids(record: dict) -> list[str]:
    if record.get("decision") != "applied":
        return []
    return [f["id"] for f in record.get("features") or []]


def judge_turn(expected: dict, record: dict) -> dict:
    """One turn against its expectation: right, what was wrong, and whether it moved wrongly."""
    wanted = expected["expect"] if isinstance(expected["expect"], list) else [expected["expect"]]
    got = _decision(record)
    applied = _applied_ids(record)
    want_ids = list(expected.get("features", [])) if "applied" in wanted else []
    problems = []
    if got not in wanted:
        problems.append(f"decision {got} (expected {'/'.join(wanted)})")
    elif got == "applied" and "features" in expected and applied != want_ids:
        problems.append(f"features {applied} (expected {want_ids})")
    if got == "applied" and not problems:
        feats = record.get("features") or []
        if "intensity" in expected and any(abs(float(f.get("intensity") or 0) - expected["intensity"]) > 1e-6
                                           for f in feats):
            problems.append(f"intensity {[f.get('intensity') for f in feats]} (expected {expected['intensity']})")
        if "amount_m" in expected and any(f.get("amount") is None or abs(f["amount"] - expected["amount_m"]) > 1e-6
                                          for f in feats):
            problems.append(f"amount {[f.get('amount') for f in feats]} (expected {expected['amount_m']})")
    for key in ("cursor", "kind", "resolved_from", "answer_to"):
        if key in expected and record.get(key) != expected[key]:
            problems.append(f"{key} {record.get(key)!r} (expected {expected[key]!r})")
    if "learn_offer" in expected and (_LEARN_OFFER in (record.get("reply") or "")) != expected["learn_offer"]:
        problems.append("offered to learn a phrase" if not expected["learn_offer"] else "no learn offer")
    wrong_motion = bool([i for i in applied if i not in want_ids])
    return {
        "say": expected["say"],
        "right": not problems,
        "problems": problems,
        "wrong_motion": wrong_motion,
        "asked_instead": got == "clarified" and "clarified" not in wanted,
        "followup": expected.get("kind") == "followup",
        "got": {"decision": record.get("decision"), "features": applied, "kind": record.get("kind"),
                "resolved_from": record.get("resolved_from"), "reply": record.get("reply")},
    }


@contextmanager
def _private_templates(templates_dir: Path | None):
    """A throw-away copy of the templates and user folder, so a script that learns a
    phrase changes nothing the person has (and no later script)."""
    from extract_chat.features.templates import default_templates_dir

    source = Path(templates_dir) if templates_dir is not None else default_templates_dir()
    with tempfile.TemporaryDirectory(prefix="extract-chat-dialogues-") as tmp:
        old = os.environ.get("XDG_CONFIG_HOME")
        os.environ["XDG_CONFIG_HOME"] = str(Path(tmp) / "config")
        try:
            yield source, Path(tmp)
        finally:
            if old is None:
                os.environ.pop("XDG_CONFIG_HOME", None)
            else:
                os.environ["XDG_CONFIG_HOME"] = old


def _scene_path(ref: str, base: Path) -> Path:
    for candidate in (Path(ref), base / ref, PROJECT_ROOT / ref):
        if candidate.is_file():
            return candidate
    raise UserInputError(f"scene file {ref!r} not found (relative to the cwd, {base} or {PROJECT_ROOT})")


def evaluate_dialogues(scripts: list[Script], matcher, *, base: Path, task: str = "manipulation",
                       templates_dir: Path | None = None, robot: str | None = None, progress=None) -> dict:
    """Run every script in a fresh session and judge each turn; `robot` as for `chat`
    (None: the scene's own, "none": Cartesian only). `eval` passes "none" unless told:
    the set measures the conversation, and a robot refusal ("the wrist would pass
    through the bowl's clearance") is the robot stage's answer, measured elsewhere."""
    from extract_chat.dialogue.engine import Session
    from extract_chat.features.templates import load_pack
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.resources import robot_spec_for

    started = time.perf_counter()
    scenes, robots, results = {}, {}, []
    with _private_templates(templates_dir) as (source, tmp):
        for n, script in enumerate(scripts):
            if script.scene not in scenes:
                scenes[script.scene] = load_scene(_scene_path(script.scene, base))
            scene = scenes[script.scene]
            spec = robot_spec_for(scene, robot)
            if spec not in robots:
                if spec is None:
                    robots[spec] = None
                else:
                    from extract_chat.kinematics.robot import load_robot

                    robots[spec] = load_robot(spec)
            copy = tmp / f"templates-{n}"
            shutil.copytree(source, copy)
            session = Session(scene, matcher.with_pack(load_pack(task, copy)), robot=robots[spec], task=task,
                              templates_dir=copy)
            turns = [judge_turn(expected, session.handle(expected["say"]).turn) for expected in script.turns]
            shutil.rmtree(copy, ignore_errors=True)
            results.append({"id": script.id, "category": script.category, "split": script.split,
                            "line": script.line, "right": all(t["right"] for t in turns), "turns": turns})
            if progress is not None:
                progress(1)
    return summarise(results, time.perf_counter() - started)


def _rate(k: int, n: int) -> float | None:
    return None if n == 0 else k / n


def summarise(results: list[dict], seconds: float = 0.0) -> dict:
    turns = [t for r in results for t in r["turns"]]
    context = [t for r in results for t in r["turns"][1:]]
    follow = [t for t in turns if t["followup"]]
    per_cat = defaultdict(lambda: [0, 0])
    for r in results:
        per_cat[r["category"]][0] += r["right"]
        per_cat[r["category"]][1] += 1
    return {
        "scripts": len(results),
        "scripts_right": sum(r["right"] for r in results),
        "right_rate": _rate(sum(r["right"] for r in results), len(results)),
        "turns": len(turns),
        "turns_right": sum(t["right"] for t in turns),
        "context_turns": len(context),
        "context_turns_right": sum(t["right"] for t in context),
        "followups": len(follow),
        "followups_right": sum(t["right"] for t in follow),
        "asked_instead": sum(t["asked_instead"] for t in turns),
        "wrong_motions": sum(t["wrong_motion"] for t in turns),
        "categories": {c: {"right": k, "n": n} for c, (k, n) in sorted(per_cat.items())},
        "failures": [
            {"id": r["id"], "line": r["line"], "turn": i, "say": t["say"], "problems": t["problems"],
             "wrong_motion": t["wrong_motion"], "reply": t["got"]["reply"]}
            for r in results for i, t in enumerate(r["turns"]) if not t["right"]
        ],
        "seconds": seconds,
    }


def _pct(k: int, n: int) -> str:
    return "-" if n == 0 else f"{100 * k / n:.1f}%"


def format_report(summary: dict) -> str:
    s = summary
    lines = [
        f"scripts right      {s['scripts_right']:>4} / {s['scripts']:<4} {_pct(s['scripts_right'], s['scripts'])}",
        f"turns right        {s['turns_right']:>4} / {s['turns']:<4} {_pct(s['turns_right'], s['turns'])}",
        f"  after the first  {s['context_turns_right']:>4} / {s['context_turns']:<4} "
        f"{_pct(s['context_turns_right'], s['context_turns'])}",
        f"  follow-ups       {s['followups_right']:>4} / {s['followups']:<4} {_pct(s['followups_right'], s['followups'])}",
        f"asked instead of acting  {s['asked_instead']}",
        f"WRONG MOTIONS            {s['wrong_motions']}",
        "per category (scripts right):",
    ]
    lines += [f"  {c:<14}{v['right']:>3} / {v['n']}" for c, v in s["categories"].items()]
    lines.append(f"{s['scripts']} scripts in {s['seconds']:.1f} s")
    return "\n".join(lines)


def format_failures(summary: dict, limit: int) -> str:
    rows = summary["failures"][:limit]
    if not rows:
        return "failures: none"
    out = ["failures (script, turn, line said: what was wrong):"]
    for f in rows:
        mark = " WRONG MOTION" if f["wrong_motion"] else ""
        out.append(f"  {f['id']} #{f['turn']} {f['say']!r}: {'; '.join(f['problems'])}{mark}")
    return "\n".join(out)
