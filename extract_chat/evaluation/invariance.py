"""Invariance check: harmless rewordings of lines the policy gets right must keep the decision.

Why: every blind set so far was read right on its template-like lines and wrong on the same
request wrapped in talk ("hey, ...", "..., thanks"), typed without punctuation, in capitals,
or with "the arm" for "it". A blind set samples such wrappings thinly; this check applies each
one to every dev set line the policy already gets right and judges the reworded line against
the SAME ground truth (`devset.judge`), so a rewording that changes the answer is counted,
whichever way it goes. It measures robustness, not understanding: a policy that asks on
everything passes it, which is why it is reported beside the dev set figures, never alone.

Beside the rewordings that must keep the decision, negations that must change it: "don't" put
before a right one-feature request must not be done as said (asking or the opposite both pass).

Each rewording is applied only where it keeps the sentence natural and the meaning unchanged
(a polite frame only on requests, "the arm" only for a leading "it").

    python -m extract_chat.evaluation.invariance extract_chat/data/scope_report5.jsonl [--failures]
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import replace

from extract_chat.evaluation.devset import DevCase, judge, load_devset, shipped_matcher

_IMPERATIVE = re.compile(r"(?i)(?:go|move|keep|stay|get|make|slow|speed|bring|take|give|pull|push|raise|lower|lift|"
                         r"drop|steer|swing|hurry|ease|back|shift|nudge)\b")


def _lower_first(t: str) -> str:
    return t[:1].lower() + t[1:]


def _end(t: str) -> str:
    return t.rstrip(" .!?")


def _sub(pattern: str, repl: str) -> Callable[[DevCase], str | None]:
    rx = re.compile(pattern, re.IGNORECASE)
    return lambda c: rx.sub(repl, c.utterance) if rx.search(c.utterance) else None


_DIRECTION_WORD = re.compile(r"(?i)\b(?:higher|lower|left|right|forward|further|farther|closer|faster|slower|quicker|"
                             r"away|nearer|backwards|upwards|downwards)\b")


def _double_a_letter(t: str) -> str | None:
    """A typing slip in the first direction word: its third letter doubled ("hiigher", "leftt")."""
    m = _DIRECTION_WORD.search(t)
    if m is None:
        return None
    w = m.group(0)
    i = min(2, len(w) - 1)
    return t[:m.start()] + w[:i + 1] + w[i] + w[i + 1:] + t[m.end():]


def _request(f: Callable[[str], str]) -> Callable[[DevCase], str | None]:
    """Only on a request that starts with its verb ("go up" -> "could you go up")."""
    return lambda c: (f(c.utterance) if c.expect is not None and _IMPERATIVE.match(c.utterance)
                      and ":" not in c.utterance else None)  # not a label note ("speed: lower")


REWORDINGS: dict[str, Callable[[DevCase], str | None]] = {
    "hey": lambda c: "hey, " + _lower_first(c.utterance),
    "um": lambda c: "um " + _lower_first(c.utterance),
    "ok so": lambda c: "ok so " + _lower_first(c.utterance),
    "thanks": lambda c: _end(c.utterance) + ", thanks",
    "!": lambda c: _end(c.utterance) + "!",
    "capitals": lambda c: c.utterance.upper(),
    "no punctuation": lambda c: (lambda t: t if t != c.utterance else None)(re.sub(r"[^\w\s'-]", "", c.utterance)),
    "the arm": lambda c: re.sub(r"^(?i:it)\b", "the arm", c.utterance) if re.match(r"(?i)it\b", c.utterance) else None,
    "slightly": _sub(r"\ba (?:bit|little)\b", "slightly"),
    "a tad": _sub(r"\ba (?:bit|little)\b", "a tad"),
    "do not": _sub(r"\bdon't\b", "do not"),
    "it is": _sub(r"\bit's\b", "it is"),
    "it's": _sub(r"\bit is\b", "it's"),
    "doubled letter": lambda c: _double_a_letter(c.utterance),
    "I guess": lambda c: _end(c.utterance) + ", I guess" if re.match(r"(?i)it\b|it's\b", c.utterance) else None,
    "could you": _request(lambda t: "could you " + _lower_first(t)),
    "maybe": _request(lambda t: "maybe " + _lower_first(t)),
    "if you can": _request(lambda t: _end(t) + " if you can"),
    "when you get a chance": _request(lambda t: _end(t) + " when you get a chance"),
    "this time": _request(lambda t: _end(t) + " this time"),
    "on the next run": _request(lambda t: _end(t) + " on the next run"),
    "for me": _request(lambda t: _end(t) + " for me"),
    "I'd like it to": _request(lambda t: "I'd like it to " + _lower_first(t)),
    "let's": _request(lambda t: "let's " + _lower_first(t)),
    "can we": _request(lambda t: "can we " + _lower_first(_end(t)) + "?"),
    "you should": _request(lambda t: "you should " + _lower_first(t)),
    "try to": _request(lambda t: "try to " + _lower_first(t)),
    "I need it to": _request(lambda t: "I need it to " + _lower_first(t)),
    "please first": _request(lambda t: "please " + _lower_first(t)),
    "now": _request(lambda t: _end(t) + " now"),
    ", ok?": _request(lambda t: _end(t) + ", ok?"),
    "please": _request(lambda t: _end(t) + " please"),
    "just": _request(lambda t: "just " + _lower_first(t)),
}
"""Name -> rewording of a case (None where it does not apply)."""


NEGATIONS: dict[str, Callable[[str], str]] = {
    "don't": lambda t: "don't " + _lower_first(t),
    "please don't": lambda t: "please don't " + _lower_first(t),
    "never": lambda t: "never " + _lower_first(t),
    "do not": lambda t: "do not " + _lower_first(t),
}
"""Name -> a negated order made of a right one-feature request: it must NOT do what the
request did (asking, or the opposite way, both pass; doing it as said fails)."""


def negated_cases(cases: Sequence[DevCase]) -> list[tuple[str, DevCase, DevCase]]:
    """(negation, original, negated) for the one-feature requests that start with their verb."""
    return [(name, c, replace(c, utterance=negate(c.utterance)))
            for c in cases if c.expect is not None and len(c.expect) == 1 and _IMPERATIVE.match(c.utterance)
            for name, negate in NEGATIONS.items()]


def reworded_cases(cases: Sequence[DevCase]) -> list[tuple[str, DevCase, DevCase]]:
    """(rewording, original, reworded) for every rewording that applies to each case."""
    out = []
    for case in cases:
        for name, reword in REWORDINGS.items():
            text = reword(case)
            if text and text != case.utterance:
                out.append((name, case, replace(case, utterance=text)))
    return out


def check_invariance(matcher, cases: Sequence[DevCase]) -> dict:
    """Per rewording: how many reworded right lines stay right, ask, or act otherwise.

    Three model calls: the originals, every rewording of the ones judged right, and every
    negated order made of them (`NEGATIONS`)."""
    results = matcher.match_many([c.utterance for c in cases], [c.scene for c in cases])
    right = [c for c, r in zip(cases, results, strict=True) if judge(c, r)["correct"]]
    jobs = reworded_cases(right)
    reworded = matcher.match_many([j[2].utterance for j in jobs], [j[2].scene for j in jobs])
    negated = negated_cases(right)
    negated_results = matcher.match_many([j[2].utterance for j in negated], [j[2].scene for j in negated])
    done_as_said = [
        {"negation": name, "original": case.utterance, "utterance": new.utterance,
         "got": [f.feature.id for f in result.features]}
        for (name, case, new), result in zip(negated, negated_results, strict=True)
        if not result.needs_clarification and case.expect[0] in [f.feature.id for f in result.features]
    ]
    n: Counter = Counter()
    asked: Counter = Counter()
    acted: Counter = Counter()
    failures = []
    for (name, case, new), result in zip(jobs, reworded, strict=True):
        n[name] += 1
        row = judge(new, result)
        if row["correct"]:
            continue
        if row["asked"]:
            asked[name] += 1
        else:
            acted[name] += 1
        failures.append({"rewording": name, "original": case.utterance, "utterance": new.utterance,
                         "acted": not row["asked"], "got": row["got"] or row["reason"]})
    return {
        "lines": len(cases), "right": len(right), "reworded": len(jobs),
        "kept": len(jobs) - len(failures), "asked": sum(asked.values()), "acted_otherwise": sum(acted.values()),
        "by_rewording": {k: {"n": n[k], "asked": asked[k], "acted_otherwise": acted[k]} for k in REWORDINGS if n[k]},
        "failures": failures,
        "negated": len(negated), "negated_done_as_said": done_as_said,
    }


def format_report(report: dict) -> str:
    lines = [f"{'rewording':16} {'n':>6} {'asked':>6} {'acted otherwise':>16}"]
    for name, row in report["by_rewording"].items():
        lines.append(f"{name:16} {row['n']:>6} {row['asked']:>6} {row['acted_otherwise']:>16}")
    total = report["reworded"]
    lines.append("")
    lines.append(f"{report['right']} of {report['lines']} lines right; {total} rewordings of them")
    lines.append(f"decision kept: {report['kept'] / max(1, total):.1%}   asked instead: {report['asked']}   "
                 f"acted otherwise (moved, or moved another way): {report['acted_otherwise']}")
    lines.append(f"negated orders ('don't' + a right request), {report['negated']}: done as said anyway: "
                 f"{len(report['negated_done_as_said'])}")
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m extract_chat.evaluation.invariance",
                                description=__doc__.split("\n")[0])
    p.add_argument("paths", nargs="+", help="dev set files (JSON Lines)")
    p.add_argument("--failures", action="store_true", help="list the rewordings that changed the decision")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    args = p.parse_args(argv)

    from extract_chat.errors import UserInputError

    try:
        cases = [c for path in args.paths for c in load_devset(path)]
    except UserInputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    encoder, matcher = shipped_matcher()
    report = check_invariance(matcher, cases)
    encoder.save()
    if args.json:
        print(json.dumps(report, indent=1))
        return 0
    print(format_report(report))
    if args.failures:
        for f in report["failures"]:
            mark = "MOVED" if f["acted"] else "asked"
            print(f"  {mark} [{f['rewording']}] {f['utterance']!r}: got {f['got']}")
        for f in report["negated_done_as_said"]:
            print(f"  DONE AS SAID [{f['negation']}] {f['utterance']!r}: got {f['got']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
