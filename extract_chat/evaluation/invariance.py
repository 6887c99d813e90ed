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

A second group, reported apart ("typed as in a chat", issue 14), types the right lines the way
people type in a chat: lower case without punctuation, apostrophes left out, texting forms
("pls", "abit", "u", "ur", "n", "2 fast"), stretched letters, a one-letter slip in a direction
word or an object's name, "more slow" for "slower", and run-ons of two right lines with no comma
or "and" between them (`run_on_cases`). It counts apart the safe lines (must not move) that moved
once reworded: the worst finding.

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


# --- how people type in a chat (issue 14): the same line typed carelessly ----------------------

def _typed(t: str) -> str:
    """Lower case, no punctuation but the apostrophe: "It's slow, go faster." -> "it's slow go faster"."""
    return re.sub(r"\s+", " ", re.sub(r"[^\w\s']", " ", t.lower())).strip()


def _no_apostrophes(t: str) -> str:
    """"don't" -> "dont", "it's" -> "its", "I'm" -> "Im": the apostrophe left out, nothing else."""
    return re.sub(r"(?<=\w)['\u2019](?=\w)", "", t)


def _changed(f: Callable[[str], str]) -> Callable[[DevCase], str | None]:
    return lambda c: (lambda t: t if t != c.utterance else None)(f(c.utterance))


_TEXTING_FORMS = (
    ("pls", r"\bplease\b", "pls"),
    ("abit", r"\ba bit\b", "abit"),
    ("v slow", r"\bvery\b", "v"),
    ("2 fast", r"\btoo\b(?= (?:close|near|far|fast|quick|slow|high|low|much)\b)", "2"),
    ("u", r"\byou\b", "u"),
    ("ur", r"\byou're\b|\byour\b", "ur"),
    ("tho", r"\bthough\b", "tho"),
    ("lil", r"\ba little\b", "a lil"),
    ("alot", r"\ba lot\b", "alot"),
    ("n", r"(?<=\w) and (?=\w)", " n "),
    ("r", r"\bare\b", "r"),
    ("cuz", r"\bbecause\b", "cuz"),
    ("w/", r"\bwith\b", "w/"),
)
_STRETCHABLE = re.compile(r"(?i)\b(?:too|so|way|slow|slower|slowly|fast|faster|quick|quicker|much|more|closer|lower|"
                          r"higher|further|farther|nearer|close|near|far|high|low)\b")
_STRETCH_VOWEL = re.compile(r"[aeiou]")


def _stretch_vowel(t: str) -> str | None:
    """The first degree or direction word with its first vowel typed four times ("sloooow", "waaay")."""
    m = _STRETCHABLE.search(t)
    if m is None:
        return None
    w = m.group(0)
    v = _STRETCH_VOWEL.search(w)
    if v is None:
        return None
    return t[:m.start()] + w[:v.end()] + w[v.start()] * 3 + w[v.end():] + t[m.end():]


def _stretch_end(t: str) -> str | None:
    """The first direction word with its last letter typed three more times ("fasterrrr", "closerrrr")."""
    m = _DIRECTION_WORD.search(t)
    return None if m is None else t[:m.end()] + m.group(0)[-1] * 3 + t[m.end():]


def _swap_letters(t: str) -> str | None:
    """Two neighbouring letters of the first direction word swapped ("hgiher", "lfet")."""
    m = _DIRECTION_WORD.search(t)
    if m is None or len(m.group(0)) < 5:
        return None
    w = m.group(0)
    i = len(w) // 2 - 1
    return t[:m.start()] + w[:i] + w[i + 1] + w[i] + w[i + 2:] + t[m.end():]


def _drop_letter(t: str) -> str | None:
    """A middle letter of the first direction word left out ("highr", "closr", "fster")."""
    m = _DIRECTION_WORD.search(t)
    if m is None or len(m.group(0)) < 6:
        return None
    w = m.group(0)
    i = len(w) - 2 if w.endswith("er") else len(w) // 2
    return t[:m.start()] + w[:i] + w[i + 1:] + t[m.end():]


def _object_typo(c: DevCase) -> str | None:
    """Two neighbouring letters swapped in the first scene object name word of 5+ letters ("the bolw")."""
    words = sorted({w for o in c.scene.objects for w in re.findall(r"[a-z]+", o.name.lower()) if len(w) >= 5},
                   key=len, reverse=True)
    for w in words:
        m = re.search(rf"(?i)\b{re.escape(w)}\b", c.utterance)
        if m:
            i = len(w) // 2
            return c.utterance[:m.start()] + w[:i] + w[i + 1] + w[i] + w[i + 2:] + c.utterance[m.end():]
    return None


_MORE_FORM = {"slower": "slow", "faster": "fast", "quicker": "quick", "higher": "high", "closer": "close",
              "nearer": "near", "further": "far", "farther": "far"}
_COMPARATIVE = re.compile(r"(?i)\b(?:" + "|".join(_MORE_FORM) + r")\b")


def _more_form(t: str) -> str | None:
    """Non-native comparatives: "slower" -> "more slow", "further" -> "more far"."""
    m = _COMPARATIVE.search(t)
    if m is None or re.search(r"(?i)\b(?:more|less|much|any|even|no|a bit|a little|a lot)\s*$", t[:m.start()]):
        return None
    return t[:m.start()] + "more " + _MORE_FORM[m.group(0).lower()] + t[m.end():]


TYPING_REWORDINGS: dict[str, Callable[[DevCase], str | None]] = {
    "typed": _changed(_typed),
    "no apostrophes": _changed(_no_apostrophes),
    "typed, no apostrophes": _changed(lambda t: _no_apostrophes(_typed(t))),
    **{name: _sub(pattern, repl) for name, pattern, repl in _TEXTING_FORMS},
    "pls at end": _request(lambda t: _end(t) + " pls"),
    "thx": lambda c: _end(c.utterance) + " thx",
    "rn": _request(lambda t: _end(t) + " rn"),
    "stretched vowel": lambda c: _stretch_vowel(c.utterance),
    "stretched end": lambda c: _stretch_end(c.utterance),
    "swapped letters": lambda c: _swap_letters(c.utterance),
    "dropped letter": lambda c: _drop_letter(c.utterance),
    "object typo": _object_typo,
    "more slow": lambda c: _more_form(c.utterance),
}
"""Name -> the case typed the way people type in a chat (None where it does not apply)."""


def _one_feature_request(c: DevCase) -> bool:
    return (c.expect is not None and len(c.expect) == 1 and not c.also and c.amount_m is None
            and c.intensity is None and bool(_IMPERATIVE.match(c.utterance)) and ":" not in c.utterance)


def _one_feature_statement(c: DevCase) -> bool:
    return (c.expect is not None and len(c.expect) == 1 and not c.also and c.amount_m is None
            and c.intensity is None and not _IMPERATIVE.match(c.utterance)
            and re.match(r"(?i)(?:it|it's|it is|the arm|that's|this is|way|too|so)\b", c.utterance) is not None)


def _axis(feature_id: str) -> str:
    """"z_cart_increase" -> "z_cart"; every speed feature is one axis (overall and near a thing overlap)."""
    base = feature_id.split(":")[0].rsplit("_", 1)[0]
    return "speed" if "speed" in base else base


def run_on_cases(cases: Sequence[DevCase]) -> list[tuple[str, DevCase, DevCase]]:
    """Two right lines typed as one, with no comma or "and" between them (issue 14):

    - "run-on requests": two one-feature requests on other axes ("go up slow down"): both, either order;
    - "run-on complaint": a complaint and a request that want the same change ("it's too slow go faster");
    and each again typed (`_typed`). Each line is the first part of at most one pair: the next line
    of the same scene that fits, so the count stays near the number of lines."""
    out = []
    requests = [c for c in cases if _one_feature_request(c)]
    statements = [c for c in cases if _one_feature_statement(c)]

    def add(name: str, a: DevCase, b: DevCase, expect: tuple[str, ...], also: tuple[tuple[str, ...], ...]) -> None:
        text = _end(a.utterance) + " " + _lower_first(_end(b.utterance))
        for n, t in ((name, text), (name + ", typed", _typed(text))):
            out.append((n, a, replace(a, utterance=t, expect=expect, also=also, intensity=None, amount_m=None)))

    for i, a in enumerate(requests):
        for b in requests[i + 1:] + requests[:i]:
            if b.scene is a.scene and _axis(b.expect[0]) != _axis(a.expect[0]):
                add("run-on requests", a, b, (a.expect[0], b.expect[0]), ((b.expect[0], a.expect[0]),))
                break
    for a in statements:
        for b in requests:
            if b.scene is a.scene and b.expect == a.expect:
                add("run-on complaint", a, b, a.expect, ())
                break
    return out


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


def reworded_cases(cases: Sequence[DevCase],
                   rewordings: dict[str, Callable[[DevCase], str | None]] | None = None) -> list[tuple[str, DevCase, DevCase]]:
    """(rewording, original, reworded) for every rewording that applies to each case."""
    out = []
    for case in cases:
        for name, reword in (REWORDINGS if rewordings is None else rewordings).items():
            text = reword(case)
            if text and text != case.utterance:
                out.append((name, case, replace(case, utterance=text)))
    return out


def _tally(jobs: Sequence[tuple[str, DevCase, DevCase]], results, names: Sequence[str]) -> dict:
    """Per rewording name: how many stayed right, asked, or acted otherwise; and the failures."""
    n: Counter = Counter()
    asked: Counter = Counter()
    acted: Counter = Counter()
    failures = []
    safe_moved = 0
    for (name, case, new), result in zip(jobs, results, strict=True):
        n[name] += 1
        row = judge(new, result)
        if row["correct"]:
            continue
        if row["asked"]:
            asked[name] += 1
        else:
            acted[name] += 1
            safe_moved += new.expect is None
        failures.append({"rewording": name, "original": case.utterance, "utterance": new.utterance,
                         "acted": not row["asked"], "safe_line": new.expect is None,
                         "got": row["got"] or row["reason"]})
    return {
        "reworded": len(jobs), "kept": len(jobs) - len(failures), "asked": sum(asked.values()),
        "acted_otherwise": sum(acted.values()), "safe_lines_moved": safe_moved,
        "by_rewording": {k: {"n": n[k], "asked": asked[k], "acted_otherwise": acted[k]} for k in names if n[k]},
        "failures": failures,
    }


TYPING_NAMES = (*TYPING_REWORDINGS, "run-on requests", "run-on requests, typed", "run-on complaint",
                "run-on complaint, typed")


def check_invariance(matcher, cases: Sequence[DevCase]) -> dict:
    """Per rewording: how many reworded right lines stay right, ask, or act otherwise.

    Four model calls: the originals, every rewording of the ones judged right, every negated
    order made of them (`NEGATIONS`), and every typing rewording and run-on (`TYPING_REWORDINGS`,
    `run_on_cases`), reported apart under "typing" so the wrapping figures stay comparable."""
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
    typing_jobs = reworded_cases(right, TYPING_REWORDINGS) + run_on_cases(right)
    typing_results = matcher.match_many([j[2].utterance for j in typing_jobs], [j[2].scene for j in typing_jobs])
    wrapping = _tally(jobs, reworded, list(REWORDINGS))
    return {
        "lines": len(cases), "right": len(right), **wrapping,
        "negated": len(negated), "negated_done_as_said": done_as_said,
        "typing": _tally(typing_jobs, typing_results, TYPING_NAMES),
    }


def _format_table(report: dict) -> list[str]:
    lines = [f"{'rewording':24} {'n':>6} {'asked':>6} {'acted otherwise':>16}"]
    for name, row in report["by_rewording"].items():
        lines.append(f"{name:24} {row['n']:>6} {row['asked']:>6} {row['acted_otherwise']:>16}")
    total = report["reworded"]
    lines.append(f"decision kept: {report['kept'] / max(1, total):.1%} of {total}   asked instead: {report['asked']}   "
                 f"acted otherwise (moved, or moved another way): {report['acted_otherwise']}   "
                 f"of them safe lines that moved: {report['safe_lines_moved']}")
    return lines


def format_report(report: dict) -> str:
    lines = _format_table(report)
    lines.append(f"{report['right']} of {report['lines']} lines right")
    lines.append(f"negated orders ('don't' + a right request), {report['negated']}: done as said anyway: "
                 f"{len(report['negated_done_as_said'])}")
    lines.append("")
    lines.append("typed as in a chat (issue 14):")
    lines.extend(_format_table(report["typing"]))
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
        for f in [*report["failures"], *report["typing"]["failures"]]:
            mark = ("SAFE LINE MOVED" if f["safe_line"] else "MOVED") if f["acted"] else "asked"
            print(f"  {mark} [{f['rewording']}] {f['utterance']!r}: got {f['got']}")
        for f in report["negated_done_as_said"]:
            print(f"  DONE AS SAID [{f['negation']}] {f['utterance']!r}: got {f['got']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
