"""The speed checks of the policy decide exactly what the plain code decides.

- `patterns.guarded` answers "no match" only for texts holding none of the words every
  match of its pattern needs (`required_words`): held against the plain pattern on every
  tuning line and random texts made of the patterns' own words (the guarded ones, and 160
  more of the policy's patterns guarded here), and on hand-made patterns.
- `intensity.find_quantities` skips the amount patterns when `_AMOUNT_CUE` finds nothing:
  held against the unchecked reader on every tuning line, and on wordings of each kind of
  amount written for this test (in no data file).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from extract_chat.language import compound, intensity, polarity, unsupported
from extract_chat.language.patterns import _ANALYSE_AFTER, Guarded, guarded, required_words

DATA = Path(__file__).resolve().parents[2] / "extract_chat" / "data"


def _strings(doc) -> list[str]:
    out: list[str] = []
    if isinstance(doc, dict):
        for key, value in doc.items():
            if key in ("utterance", "say", "answer") and isinstance(value, str):
                out.append(value)
            elif key in ("lines", "context") and isinstance(value, list):
                out.extend(v for v in value if isinstance(v, str))
            else:
                out.extend(_strings(value))
    elif isinstance(doc, list):
        for value in doc:
            out.extend(_strings(value))
    return out


def _tuning_lines() -> list[str]:
    lines: list[str] = []
    for path in sorted(DATA.glob("*.jsonl")):
        for row in path.read_text(encoding="utf-8").splitlines():
            if row.strip():
                lines.extend(_strings(json.loads(row)))
    return list(dict.fromkeys(lines))


LINES = _tuning_lines()
TEXTS = list(dict.fromkeys([*LINES, *(polarity._normalise(t) for t in LINES),
                            *(p for t in LINES for p in compound.split_clauses(t))]))


def _guarded_patterns() -> list[Guarded]:
    """The shipped guarded patterns, and the lexicon's and the refusal categories' patterns
    behind guards made here (many and varied: more of `required_words` is exercised)."""
    found = [compound._SEQUENCE, *(v for v in vars(intensity).values() if isinstance(v, Guarded))]
    assert len(found) >= 5 and all(isinstance(p, Guarded) for p in found)
    return found + _EXTRA


_EXTRA = [guarded(p) for p, *_ in polarity._COMPILED] + [guarded(p) for _, _, p in unsupported._COMPILED]


def _same_search(g: Guarded, text: str) -> None:
    plain = g.raw.search(text)
    got = g.search(text)
    assert (plain is None) == (got is None), (g.pattern, text)
    if plain is not None:
        assert plain.span() == got.span()


def test_the_tuning_data_is_read():
    assert len(LINES) > 5000


def test_guarded_patterns_answer_as_the_plain_ones_on_every_tuning_line():
    patterns = _guarded_patterns()
    for g in patterns:  # past the first calls, after which the words are worked out
        for _ in range(_ANALYSE_AFTER):
            g.search("")
    assert sum(g._keys is not None for g in patterns) > 0.9 * len(patterns)
    for g in patterns:
        for text in TEXTS:
            _same_search(g, text)
        assert [m.span() for m in g.finditer(TEXTS[0])] == [m.span() for m in g.raw.finditer(TEXTS[0])]


_WORDS = sorted({w for g in _guarded_patterns()[:60] for w in (required_words(g.raw) or ())}
                | {"the", "cup", "go", "a", "bit", "and", "not", "too", ",", "!", "'s", "up", "higher"})


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(_WORDS), min_size=1, max_size=8), st.sampled_from(["", " ", "-"]))
def test_guarded_patterns_answer_as_the_plain_ones_on_random_texts(words, glue):
    text = (glue or " ").join(words) if glue != "-" else " ".join(words).replace(" the ", "-the-")
    for g in _guarded_patterns():
        for _ in range(_ANALYSE_AFTER):
            g.search("")
        _same_search(g, text)
        _same_search(g, text.upper())


@pytest.mark.parametrize(("pattern", "flags", "words"), [
    (r"\bfoo(?:bar|baz)\b", 0, ("fooba",)),      # a run of letters (re factors the "ba" out of the branch)
    (r"(?:ab)?cde", 0, ("cde",)),                 # what is optional is not required
    (r"(?!nope)yes|sure", 0, ("yes", "sure")),    # a negative lookahead requires nothing
    (r"go(?=\s+now)", 0, ("now",)),               # a positive lookahead does (its words are in the text)
    (r"[a-z]+ed", 0, ("ed",)),
    (r"[a-z]+", 0, None),                         # a class alone: no word
    (r"(?:a|b*)c?", 0, None),                     # may match nothing
    (r"GRAB|grabs|grabbing", re.I, ("grab",)),    # lower case, and a word inside another is enough
    (r"\u017fwim", re.I, ("wim",)),               # the long s matches "s" under IGNORECASE: not required
])
def test_required_words(pattern, flags, words):
    assert required_words(re.compile(pattern, flags)) == words


def test_a_guard_never_skips_a_text_whose_case_or_letters_it_cannot_judge():
    g = guarded(re.compile(r"\bseven\s+cm\b", re.I))
    for _ in range(_ANALYSE_AFTER + 1):
        assert g.search("go up SEVEN cm") is not None  # upper case: compared lower-cased
        assert g.search("go up \u017feven cm") is not None  # non-ASCII text: always scanned
        assert g.search("go up") is None
        assert g.sub("x", "go up") == "go up" and g.split("go up") == ["go up"]
        assert list(g.finditer("go up")) == [] and g.findall("go up") == []


# --- the amount reader's cue --------------------------------------------------------------

FRESH_AMOUNTS = [
    "nudge it up an inch", "a few mm to the left", "lower it a couple of cm", "back off another centimetre",
    "one extra inch to the right", "go up ½ cm", "raise it seven centimetres", "point five higher",
    "half as quick please", "twice the pace", "a third slower", "slow it by a factor of three",
    "three-quarter speed", "take twice as long", "triple the tempo", "halve the velocity",
    "several mm closer to the mug", "at 80 percent speed", "by a fifth faster", "drop it a metre",
    "shift it a thumb's width right",
]
"""Written for this test: one or more of each kind of amount the cue must let through."""


@pytest.mark.parametrize("text", FRESH_AMOUNTS)
def test_every_kind_of_amount_passes_the_cue(text):
    assert intensity._AMOUNT_CUE.search(text) or intensity._THING_MEASURE_RE.search(text)
    assert intensity.find_quantities(text), text


def test_the_cue_changes_no_reading_of_any_tuning_line():
    names = ("cup", "bowl", "water jug", "apple", "cup 2")
    skipped = 0
    for text in TEXTS:
        if not intensity._AMOUNT_CUE.search(text) and not intensity._THING_MEASURE_RE.search(text):
            skipped += 1
            assert intensity._find_quantities(text, names) == (), text
            assert intensity._find_quantities(text, ()) == (), text
    assert skipped > 0.5 * len(TEXTS)  # most lines hold no amount: the check is worth having
