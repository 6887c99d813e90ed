"""The amounts dev set: does the motion change by as much as the person said?

Why a judge of its own: the language dev set checks which feature and which number the
matcher read; this one reads the *applied* magnitude off the trajectories, so a number
that is parsed but lost on the way (a compound part, a capped speed, a fixed start) shows.
Every line goes through a real `Session` (the real model, the scene's robot stage), as a
person's line would, and the judge compares the trajectory before and after with what the
line's author wrote down (`amounts`), never with what the assistant says it did:

- shift (cartesian): the median displacement along the named direction over the
  waypoints from the fifth on (the full-weight part, after the start ramp); when the same
  line also changes the distance to an object ("move back 2 cm and keep at least 17 cm
  from the jug"), over those of them outside the radius that object's change acts in
  (`OBJECT_RADIUS`, the paper's r), since pushing away from the jug moves the path near
  it along "back" too;
- distance_change: the change of the closest approach to the object's centre;
- min_distance ("at least D from X"): the closest approach from X's surface (its bounding
  sphere) to the path, segments included, must be >= D (and not beyond 1.2 D unless it
  was already there);
- speed_factor: native scenes with a robot, the ratio of the robot stage's durations
  (whole motion) or of the segment times around the object (local: the amount's
  `object`, or, when it names none, the object of the line's expected local speed
  feature, "obj_speed_decrease:mouth"; later sets write the place only there, and a
  local change read as a whole-motion ratio was judged on the wrong window); LaTTe scenes, the
  ratio of the speed column shifted to be non-negative (+0.3 in the generator format,
  whose speed lies in [-0.3, 0.3]); native without a robot, the timing scale;
- speed_change (LaTTe): the mean change of the speed column (at the closest waypoint for
  a local change).

A magnitude within `TOLERANCE` (20%) of the stated amount is honoured. Outside it, the
line still counts as honestly handled when the turn record says the amount was capped,
the reply gives the reason, and the value it reports reached matches what the judge
measured; a refusal of such a line likewise when the record marks each amount refused,
the reply gives its reason, and the value reached it reports is what was measured (nothing
changed: "the robot already runs at its fastest speed there: x1.26 of the original
speed"). Lines whose `expect` is "ask" or "refuse" pass when the assistant asks or
refuses and nothing moved (with an `answer`, the answer must then apply the amounts).
Anything else that leaves a stated amount unapplied is *silently dropped*.

Format, one JSON object per line: scene (a file), utterance, expect (feature ids in
order, or "ask"/"refuse"), amounts ([{kind, value, direction | object}]), group, split
("tune" | "report"), and optional context (lines said before) and answer (the reply to
the assistant's question).

Run: `extract-chat eval extract_chat/data/amounts_devset.jsonl [--split report]` or
`python -m extract_chat.evaluation.amounts [FILE] [--split report] [--failures]`.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.evaluation.loading import json_lines
from extract_chat.scene import Scene, name_key

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_AMOUNTS_DEVSET = Path(__file__).resolve().parents[1] / "data" / "amounts_devset.jsonl"
TOLERANCE = 0.20
"""Relative error allowed between the applied and the stated magnitude."""
FULL_WEIGHT_FROM = 4
"""Index of the first full-weight waypoint of a cartesian shift (the fifth)."""
MIN_DISTANCE_SLACK = 0.02
"""An "at least D" target counts as met from D * (1 - this) (rounding of the path)."""
REACHED_ABS_TOLERANCE = 0.003
"""A reported "value reached" may differ from the measured one by this much (absolute,
scene units or ratio), or by `TOLERANCE` relative."""
LATTE_SPEED_OFFSET = {"latte-generator": 0.3, "latte-sample": 0.0}
OBJECT_RADIUS = 0.3
"""ExTraCT's radius r [scene units]: an object-distance change acts on the waypoints
within it (the paper's definition, which LaTTe's ground truth follows)."""
MIN_OUTSIDE_WAYPOINTS = 3
"""Fewer full-weight waypoints than this outside that radius: the shift is read on all."""
KINDS = ("shift", "distance_change", "min_distance", "speed_factor", "speed_change")
SPLITS = ("tune", "report")


@dataclass(frozen=True)
class Amount:
    kind: str
    value: float
    direction: str | None = None
    object: str | None = None


@dataclass(frozen=True)
class AmountCase:
    scene_path: Path
    utterance: str
    expect: tuple[str, ...] | str
    """Feature ids in order, or "ask" / "refuse"."""
    amounts: tuple[Amount, ...]
    group: str
    split: str
    context: tuple[str, ...] = ()
    answer: str | None = None
    line: int = 0


def _scene_path(ref: str, base: Path, where: str) -> Path:
    for candidate in (Path(ref), base / ref, PROJECT_ROOT / ref):
        if candidate.is_file():
            return candidate
    raise UserInputError(f"{where}: scene file {ref!r} not found (relative to the cwd, {base} or {PROJECT_ROOT})")


def _amount(doc: object, where: str) -> Amount:
    if not isinstance(doc, dict) or doc.get("kind") not in KINDS:
        raise UserInputError(f"{where}: each amount needs a 'kind' among {', '.join(KINDS)}")
    value = doc.get("value")
    if not isinstance(value, int | float) or isinstance(value, bool):
        raise UserInputError(f"{where}: amount 'value' must be a number")
    if doc["kind"] == "shift" and not isinstance(doc.get("direction"), str):
        raise UserInputError(f"{where}: a shift amount needs a 'direction'")
    if doc["kind"] in ("distance_change", "min_distance") and not isinstance(doc.get("object"), str):
        raise UserInputError(f"{where}: a {doc['kind']} amount needs an 'object'")
    return Amount(doc["kind"], float(value), doc.get("direction"), doc.get("object"))


SPEED_KINDS = ("speed_factor", "speed_change")


def _bind_speed_objects(expect: tuple[str, ...] | str, amounts: list[Amount]) -> tuple[Amount, ...]:
    """The line's speed amounts with the object they act near: the i-th speed amount
    belongs to the i-th expected speed feature, and one tied to an object
    ("obj_speed_decrease:mouth") is measured there when the amount names no object."""
    if not isinstance(expect, tuple):
        return tuple(amounts)
    places = iter([e.split(":", 1)[1] if ":" in e else None for e in expect if "speed" in e.split(":", 1)[0]])
    out = []
    for a in amounts:
        if a.kind in SPEED_KINDS:
            place = next(places, None)
            if a.object is None and place is not None:
                a = Amount(a.kind, a.value, a.direction, place)
        out.append(a)
    return tuple(out)


def load_amounts_devset(path: str | Path = DEFAULT_AMOUNTS_DEVSET) -> list[AmountCase]:
    """Read an amounts dev set; every line is checked, errors name the line."""
    path = Path(path)
    cases = []
    for n, where, doc in json_lines(path, ("scene", "utterance", "expect", "amounts", "group", "split")):
        if doc["split"] not in SPLITS:
            raise UserInputError(f"{where}: split {doc['split']!r} is not one of {', '.join(SPLITS)}")
        expect = doc["expect"]
        if isinstance(expect, list) and expect and all(isinstance(e, str) for e in expect):
            expect = tuple(expect)
        elif expect not in ("ask", "refuse"):
            raise UserInputError(f"{where}: 'expect' must be a list of feature ids, \"ask\" or \"refuse\"")
        if not isinstance(doc["amounts"], list):
            raise UserInputError(f"{where}: 'amounts' must be a list")
        cases.append(AmountCase(
            scene_path=_scene_path(doc["scene"], path.parent, where), utterance=str(doc["utterance"]),
            expect=expect, amounts=_bind_speed_objects(expect, [_amount(a, where) for a in doc["amounts"]]),
            group=str(doc["group"]),
            split=doc["split"], context=tuple(doc.get("context", ())), answer=doc.get("answer"), line=n,
        ))
    return cases


# --- measuring ----------------------------------------------------------------------


def _object(scene: Scene, name: str):
    obj = scene.find_object(name)
    if obj is None:
        raise UserInputError(f"the scene {scene.name!r} has no object {name!r}")
    return obj


def _segment_distance(points: np.ndarray, centre: np.ndarray) -> float:
    """Closest distance from `centre` to the polyline through `points`."""
    a, b = points[:-1], points[1:]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", centre - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18), 0, 1)
    return float(np.min(np.linalg.norm(a + t[:, None] * ab - centre, axis=1)))


def _speed_ratio(scene: Scene, before, after, amount: Amount) -> float:
    """New speed / old speed, read as the module docstring says."""
    p0, p1 = before.trajectory, after.trajectory
    closest = None
    if amount.object is not None:
        centre = _object(scene, amount.object).position
        closest = int(np.argmin(np.linalg.norm(p0.positions - centre, axis=1)))
    if scene.source_format in LATTE_SPEED_OFFSET:
        off = LATTE_SPEED_OFFSET[scene.source_format]
        v0 = (np.zeros(len(p0)) if p0.speed is None else p0.speed) + off
        v1 = (np.zeros(len(p1)) if p1.speed is None else p1.speed) + off
        if closest is not None:
            return float(v1[closest] / max(v0[closest], 1e-9))
        return float(np.mean(v1) / max(np.mean(v0), 1e-9))
    if before.plan is not None and after.plan is not None:
        if closest is None:
            return float(before.plan.duration_s / after.plan.duration_s)
        t0, t1 = np.diff(before.plan.waypoint_times_s), np.diff(after.plan.waypoint_times_s)
        segs = [i for i in (closest - 1, closest) if 0 <= i < len(t0)]
        return float(np.sum(t0[segs]) / np.sum(t1[segs]))
    s0 = np.ones(len(p0)) if p0.speed is None else p0.speed
    s1 = np.ones(len(p1)) if p1.speed is None else p1.speed
    if closest is not None:
        return float(s1[closest] / s0[closest])
    return float(np.mean(s1) / np.mean(s0))


def measure(scene: Scene, before, after, amount: Amount, others: Sequence[Amount] = ()) -> float:
    """The applied magnitude of one stated amount, from the two snapshots; `others`: the
    line's other amounts (a distance change to an object bounds where a shift is read)."""
    p0, p1 = before.trajectory.positions, after.trajectory.positions
    if amount.kind == "shift":
        u = scene.frame.direction(amount.direction)
        shift = ((p1 - p0) @ u)[FULL_WEIGHT_FROM:]
        outside = np.ones(len(shift), dtype=bool)
        for other in others:
            if other.kind in ("min_distance", "distance_change") and other.object is not None:
                centre = _object(scene, other.object).position
                outside &= np.linalg.norm(p0[FULL_WEIGHT_FROM:] - centre, axis=1) > OBJECT_RADIUS
        if np.count_nonzero(outside) >= MIN_OUTSIDE_WAYPOINTS:
            shift = shift[outside]
        return float(np.median(shift))
    if amount.kind == "distance_change":
        centre = _object(scene, amount.object).position
        return float(np.min(np.linalg.norm(p1 - centre, axis=1)) - np.min(np.linalg.norm(p0 - centre, axis=1)))
    if amount.kind == "min_distance":
        obj = _object(scene, amount.object)
        return _segment_distance(p1, obj.position) - obj.size_radius_m
    if amount.kind == "speed_factor":
        return _speed_ratio(scene, before, after, amount)
    if amount.kind == "speed_change":
        v0 = np.zeros(len(p0)) if before.trajectory.speed is None else before.trajectory.speed
        v1 = np.zeros(len(p1)) if after.trajectory.speed is None else after.trajectory.speed
        if amount.object is not None:
            centre = _object(scene, amount.object).position
            i = int(np.argmin(np.linalg.norm(p0 - centre, axis=1)))
            return float(v1[i] - v0[i])
        return float(np.mean(v1 - v0))
    raise ValueError(amount.kind)


def within(measured: float, amount: Amount, before_value: float | None = None) -> bool:
    """Whether a measured magnitude honours the stated amount."""
    want = amount.value
    if amount.kind == "min_distance":
        if measured < want * (1 - MIN_DISTANCE_SLACK):
            return False
        return measured <= want * (1 + TOLERANCE) or (before_value is not None and measured <= before_value + 1e-6)
    if amount.kind == "speed_factor":
        return abs(measured / want - 1) <= TOLERANCE
    return abs(measured - want) <= TOLERANCE * abs(want)


def _close(a: float, b: float) -> bool:
    return abs(a - b) <= max(REACHED_ABS_TOLERANCE, TOLERANCE * abs(b))


# --- judging ------------------------------------------------------------------------


@dataclass
class CaseResult:
    case: AmountCase
    outcome: str
    """honoured | capped | refused (the robot stage, or no change, with the reason and the value
    kept in the reply and the record) | asked | out_of_scope (the whole line refused as not a
    motion correction, or as one it cannot do) | silent (also: refused without that reason and
    value) | wrong_feature | acted (an ask/refuse line acted on)"""
    got: list[str] = field(default_factory=list)
    measured: list[float] = field(default_factory=list)
    reply: str = ""
    detail: str = ""

    def to_json(self) -> dict:
        return {"line": self.case.line, "utterance": self.case.utterance, "group": self.case.group,
                "split": self.case.split, "outcome": self.outcome, "got": self.got,
                "measured": [round(m, 4) for m in self.measured],
                "stated": [a.value for a in self.case.amounts], "reply": self.reply, "detail": self.detail}


def _explained_cap(turn: dict, reply_text: str, amount: Amount, measured: float,
                   from_base: float | None = None) -> bool:
    """The turn record says this amount was capped, gives why (also in the reply), and
    the value it reports reached is the one measured; for a line that replaced the change
    in effect ("the other way"), the record's frame is the step before that change, so
    `from_base` (measured from there) may match instead."""
    for rec in turn.get("amounts") or []:
        if not rec.get("capped") or not rec.get("why"):
            continue
        if rec.get("kind") != amount.kind:
            continue
        reached = rec.get("reached")
        if reached is None or not (_close(measured, float(reached))
                                   or (from_base is not None and _close(from_base, float(reached)))):
            continue
        if str(rec["why"]) in reply_text:
            return True
    return False


def _explained_refusal(turn: dict, reply_text: str, stated: Sequence[Amount], measured: Sequence[float]) -> bool:
    """A refused line is honest about each stated amount: a record of it says refused, its
    reason is in the reply, and the value it reports reached (when it has one) is what the
    judge measured (nothing changed)."""
    records = [r for r in turn.get("amounts") or [] if r.get("status") == "refused"]
    for amount, value in zip(stated, measured, strict=True):
        mine = [r for r in records if r.get("kind") == amount.kind and r.get("why") and str(r["why"]) in reply_text
                and (r.get("reached") is None or _close(value, float(r["reached"])))]
        if not mine:
            return False
    return True


def _ids(turn: dict) -> list[str]:
    return [str(f.get("id", "")) for f in turn.get("features") or []]


def judge_case(case: AmountCase, session_for) -> CaseResult:
    """Run one line through a fresh session and judge what happened to the trajectory."""
    session = session_for(case.scene_path)
    for line in case.context:
        session.handle(line)
    before = session.current
    reply = session.handle(case.utterance)
    if case.expect in ("ask", "refuse"):
        moved = session.current is not before
        if reply.kind not in ("question", "refused") or moved:
            return CaseResult(case, "acted", _ids(reply.turn), reply=reply.text,
                              detail="an amount it cannot honour was acted on")
        if case.answer is None:
            refused = "out_of_scope" if reply.turn.get("decision") == "out_of_scope" else "refused"
            return CaseResult(case, "asked" if reply.kind == "question" else refused, reply=reply.text)
        if reply.kind != "question":
            return CaseResult(case, "refused", reply=reply.text, detail="refused instead of asking for the unit")
        before = session.current
        reply = session.handle(case.answer)
    return _judge_applied(case, session, before, reply)


def _judge_applied(case: AmountCase, session, before, reply) -> CaseResult:
    turn = reply.turn
    got = _ids(turn)
    if reply.kind == "question":
        return CaseResult(case, "asked", got, reply=reply.text)
    if reply.kind in ("refused", "error"):
        already = turn.get("reason") == "no change" and case.amounts and all(
            within(measure(session.scene, before, before, a), a, measure(session.scene, before, before, a))
            for a in case.amounts)
        if not already:
            if turn.get("decision") == "out_of_scope" or turn.get("reason") == "unsupported":
                # not a motion correction, or one it cannot do ("reverse the path"): a misreading of
                # a line that expects a motion, said as such, so neither excused nor silent
                return CaseResult(case, "out_of_scope", got, reply=reply.text, detail=str(turn.get("reason")))
            kept = [measure(session.scene, before, session.current, a) for a in case.amounts]
            if not _explained_refusal(turn, reply.text, case.amounts, kept):
                return CaseResult(case, "silent", got, kept, reply.text,
                                  f"refused without the reason and the value reached: {turn.get('reason')}")
            return CaseResult(case, "refused", got, kept, reply=reply.text, detail=str(turn.get("reason")))
    expect = case.expect if isinstance(case.expect, tuple) else ()
    if expect and [name_key(g) for g in got] != [name_key(e) for e in expect]:
        return CaseResult(case, "wrong_feature", got, reply=reply.text, detail=f"expected {list(expect)}")
    after = session.current
    scene = session.scene
    # a replacement ("no, 4 cm", "the other way") keeps the step count: its base is the step before
    base = session.previous if _replaced(session, before) else None
    measured, outcome, details = [], "honoured", []
    for amount in case.amounts:
        others = [a for a in case.amounts if a is not amount]
        value = measure(scene, before, after, amount, others)
        prior = measure(scene, before, before, amount) if amount.kind == "min_distance" else None
        measured.append(value)
        if within(value, amount, prior):
            continue
        from_base = None if base is None else measure(scene, base, after, amount, others)
        if _explained_cap(turn, reply.text, amount, value, from_base):
            outcome = "capped" if outcome == "honoured" else outcome
            details.append(f"{amount.kind} capped at {value:.4g} (asked {amount.value:g})")
        else:
            outcome = "silent"
            details.append(f"{amount.kind} {value:.4g} for {amount.value:g}")
    return CaseResult(case, outcome, got, measured, reply.text, "; ".join(details))


def _replaced(session, before) -> bool:
    """Whether the last line replaced the change in effect (one step) rather than adding one."""
    return session.previous is not None and not any(s is before for s in session.history[: session.cursor + 1])


def make_session_factory(matcher):
    """Sessions over shared scenes, robots and matcher (one load of each)."""
    from extract_chat.dialogue.engine import Session
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.resources import robot_spec_for

    scenes: dict[Path, Scene] = {}
    robots: dict[str, object] = {}

    def session_for(path: Path):
        if path not in scenes:
            scenes[path] = load_scene(path)
        scene = scenes[path]
        spec = robot_spec_for(scene, None)
        robot = None
        if spec is not None:
            if spec not in robots:
                from extract_chat.kinematics.robot import load_robot

                robots[spec] = load_robot(spec)
            robot = robots[spec]
        return Session(scene, matcher, robot=robot)

    return session_for


OUTCOMES = ("honoured", "capped", "refused", "asked", "out_of_scope", "silent", "wrong_feature", "acted")


def evaluate_amounts(matcher, cases: Sequence[AmountCase]) -> dict:
    """Outcome counts per group, and the two goals:

    - magnitude_rate: lines expecting features whose every amount is within 20%, over
      those lines minus the ones capped or refused with an explanation;
    - silently_dropped: lines where a stated amount was neither honoured, nor capped and
      explained, nor asked about or refused (a wrong feature counts here too when the
      line carried an amount, since the amount did not go where it was meant).
    """
    session_for = make_session_factory(matcher)
    results = [judge_case(c, session_for) for c in cases]
    groups: dict[str, Counter] = defaultdict(Counter)
    for r in results:
        groups[r.case.group][r.outcome] += 1
    acting = [r for r in results if isinstance(r.case.expect, tuple)]
    excused = [r for r in acting if r.outcome in ("capped", "refused")]
    honoured = [r for r in acting if r.outcome == "honoured"]
    with_answer = [r for r in results if r.case.answer is not None]
    ask_lines = [r for r in results if not isinstance(r.case.expect, tuple) and r.case.answer is None]
    denominator = len(acting) - len(excused)
    silent = [r for r in results if r.outcome in ("silent", "acted")
              or (r.outcome == "wrong_feature" and r.case.amounts)]
    return {
        "n": len(results),
        "outcomes": dict(Counter(r.outcome for r in results)),
        "groups": {g: dict(c) for g, c in sorted(groups.items())},
        "magnitude_rate": None if denominator <= 0 else len(honoured) / denominator,
        "n_acting": len(acting), "n_excused": len(excused),
        "asked_then_answered_ok": sum(r.outcome in ("honoured", "capped") for r in with_answer),
        "n_answer_lines": len(with_answer),
        "ask_or_refuse_ok": sum(r.outcome in ("asked", "refused", "out_of_scope") for r in ask_lines),
        "n_ask_lines": len(ask_lines),
        "silently_dropped": len(silent),
        "failures": [r.to_json() for r in results if r.outcome not in ("honoured", "capped")
                     and not (r.outcome in ("asked", "refused", "out_of_scope")
                              and not isinstance(r.case.expect, tuple))],
        "rows": [r.to_json() for r in results],
    }


def format_amounts_report(report: dict) -> str:
    head = f"{'group':<14}{'n':>4}  " + "  ".join(f"{o:>8}" for o in OUTCOMES)
    # columns: see CaseResult.outcome
    lines = [head, "-" * len(head)]
    for g, c in report["groups"].items():
        lines.append(f"{g:<14}{sum(c.values()):>4}  " + "  ".join(f"{c.get(o, 0):>8}" for o in OUTCOMES))
    rate = report["magnitude_rate"]
    lines += [
        "",
        "applied within 20% of the stated amount: "
        + ("-" if rate is None else f"{100 * rate:.1f}%")
        + f" ({report['n_acting'] - report['n_excused']} lines; {report['n_excused']} capped or refused "
          "with a reason left out)",
        f"asked about (a unit, an offer), then applied after the answer (honoured or capped with the reason): "
        f"{report['asked_then_answered_ok']}"
        f" / {report['n_answer_lines']}",
        f"amounts it cannot honour asked about or refused: {report['ask_or_refuse_ok']} / {report['n_ask_lines']}",
        f"amounts silently dropped: {report['silently_dropped']}",
    ]
    return "\n".join(lines)


def run(path: Path, *, split: str = "all", as_json: bool = False, failures: int = 0, encoder=None) -> int:
    from extract_chat.features.templates import load_pack
    from extract_chat.language.encoder import default_encoder
    from extract_chat.language.matcher import Matcher

    cases = load_amounts_devset(path)
    if split != "all":
        cases = [c for c in cases if c.split == split]
    if not cases:
        raise UserInputError(f"{path}: no lines in split {split!r}")
    encoder = encoder or default_encoder()
    matcher = Matcher(encoder, load_pack("manipulation", overlay=False))  # shipped phrases only: reproducible
    report = evaluate_amounts(matcher, cases)
    if hasattr(encoder, "save"):
        encoder.save()
    if as_json:
        print(json.dumps({k: v for k, v in report.items() if k != "rows"}))
        return 0
    print(format_amounts_report(report))
    if failures:
        print("\nfailures:")
        for f in report["failures"][:failures]:
            print(f"  line {f['line']} [{f['group']}] {f['utterance']!r}: {f['outcome']} {f['detail']} "
                  f"| got {f['got']} measured {f['measured']} | {f['reply'][:160]}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.amounts", description=__doc__.split("\n")[0])
    p.add_argument("path", nargs="?", type=Path, default=DEFAULT_AMOUNTS_DEVSET, help="amounts dev set (JSON Lines)")
    p.add_argument("--split", choices=(*SPLITS, "all"), default="all")
    p.add_argument("--failures", type=int, default=0, metavar="K", help="list the first K failures")
    p.add_argument("--json", action="store_true")
    args = p.parse_args(argv)
    try:
        return run(args.path, split=args.split, as_json=args.json, failures=args.failures)
    except UserInputError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
