"""Compiled regular expressions built from scene words (object names), kept in one cache,
and `guarded`: a pattern that skips texts it cannot match.

Why the cache: the policy builds a pattern per object name ("\\bwater[\\s-]+jugs?\\b") on
every line. `re` keeps only its last 512 patterns, so a run over thousands of LaTTe
samples, each with its own names, compiled them again and again: a fifth of `correct
--each`'s time.

Why `guarded`: a few patterns are slow to scan a line with (the clause joiners of
`compound._SEQUENCE`, ~20 us a line; the clearance rewordings, ~5 us each), and nearly every
line holds none of the literal words any of their matches needs ("least", "minimum", ";",
"then"). The words are worked out from the pattern itself (`required_words`, with the parser
of `re`), so a pattern edited later stays right; a pattern with no such word is always
scanned. Only for slow patterns: on a cheap one (most of the lexicon's, 1-3 us) the check
costs what the scan does (measured). With `EXTRACT_CHAT_CHECK_GUARDS=1` every skipped call
also runs the plain pattern and raises if it would have matched (the before/after probes).
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from functools import lru_cache

_CHECK = os.environ.get("EXTRACT_CHAT_CHECK_GUARDS") == "1"
_ANALYSE_AFTER = 16
"""Calls before a pattern's words are worked out (a one-line run never pays for it)."""
_MAX_WORDS = 48
"""More alternatives than this and the check costs about what the scan does."""


@lru_cache(maxsize=16384)
def compiled(pattern: str, flags: int = 0) -> re.Pattern:
    """`re.compile(pattern, flags)`, remembered (16,384 patterns: a few MB at most)."""
    return re.compile(pattern, flags)


def required_words(pattern: re.Pattern) -> tuple[str, ...] | None:
    """Lower-case strings one of which every match of `pattern` contains (in an ASCII
    text, compared in lower case), or None when no such set is known."""
    try:  # the parser of `re` itself (Python 3.11's module names), so the words are what it reads
        from re import _constants as c
        from re import _parser

        tree = _parser.parse(pattern.pattern, pattern.flags)
        ignore_case = bool(tree.state.flags & re.IGNORECASE)
        words = _sequence(list(tree), ignore_case, c)
    except Exception:  # an unknown parser: no check, the pattern is always scanned
        return None
    if not words or "" in words:
        return None
    # a word holding a shorter one adds nothing ("grabs" beside "grab")
    kept = [w for w in sorted(words, key=lambda w: (len(w), w)) if not any(v != w and v in w for v in words)]
    return tuple(kept) if len(kept) <= _MAX_WORDS else None


def _sequence(items, ignore_case: bool, c) -> frozenset[str] | None:
    """The best known required set of a sequence of parsed items (any one item's set is
    required, since every item must match): the one whose shortest word is longest."""
    options: list[frozenset[str]] = []
    run: list[str] = []

    def close_run() -> None:
        if run:
            options.append(frozenset({"".join(run).lower()}))
            run.clear()

    for op, av in items:
        if op is c.LITERAL:
            ch = chr(av)
            if ignore_case and not ch.isascii():
                close_run()  # under IGNORECASE a non-ASCII letter may match an ASCII one
                continue
            run.append(ch)
            continue
        close_run()
        found = _item(op, av, ignore_case, c)
        if found:
            options.append(found)
    close_run()
    if not options:
        return None
    return max(options, key=lambda s: (min(len(w) for w in s), -len(s)))


def _item(op, av, ignore_case: bool, c) -> frozenset[str] | None:
    if op is c.SUBPATTERN:
        _, add_flags, _, sub = av
        return _sequence(list(sub), ignore_case or bool(add_flags & re.IGNORECASE), c)
    if op is c.ATOMIC_GROUP:
        return _sequence(list(av), ignore_case, c)
    if op is c.BRANCH:
        alternatives = [_sequence(list(alt), ignore_case, c) for alt in av[1]]
        if any(not a for a in alternatives):
            return None
        return frozenset().union(*alternatives)
    if op in (c.MAX_REPEAT, c.MIN_REPEAT, c.POSSESSIVE_REPEAT):
        low, _, sub = av
        return _sequence(list(sub), ignore_case, c) if low >= 1 else None
    if op is c.ASSERT:  # a lookahead or lookbehind that must match: its words are in the text
        return _sequence(list(av[1]), ignore_case, c)
    return None  # a class, a negative assertion, a back reference: no fixed word


class Guarded:
    """A compiled pattern with the same methods, which answers "no match" at once for a
    text holding none of `required_words` (see the module docstring)."""

    __slots__ = ("raw", "pattern", "flags", "groups", "groupindex", "_words", "_keys", "_calls")

    def __init__(self, raw: re.Pattern) -> None:
        self.raw = raw
        self.pattern = raw.pattern
        self.flags = raw.flags
        self.groups = raw.groups
        self.groupindex = raw.groupindex
        self._words: tuple[str, ...] = ()
        self._keys: frozenset[str] | None = None
        """The first two letters of each required word (the word itself when shorter)."""
        self._calls = 0

    def __repr__(self) -> str:
        return f"guarded({self.raw!r})"

    def _may_match(self, string) -> bool:
        """False only when the text holds no required word: first (cheaply) none of their
        first two letters is among the text's letter pairs, then none is in the text."""
        if self._calls < _ANALYSE_AFTER:
            self._calls += 1
            if self._calls == _ANALYSE_AFTER and isinstance(self.raw.pattern, str):
                words = required_words(self.raw)
                if words is not None:
                    self._words, self._keys = words, frozenset(w[:2] for w in words)
            return True
        keys = self._keys
        if keys is None or not isinstance(string, str):
            return True
        read = _read(string)
        if read is None:
            return True
        low, pairs = read
        return not keys.isdisjoint(pairs) and any(w in low for w in self._words)

    def _checked(self, name: str, skipped, args, kwargs):
        plain = getattr(self.raw, name)(*args, **kwargs)
        if name in ("finditer", "scanner"):
            plain = list(plain)
            if plain:
                raise AssertionError(f"guarded {self.raw.pattern!r} skipped a text it matches: {args!r}")
            return iter(())
        if _same(plain, skipped):
            return skipped
        raise AssertionError(f"guarded {self.raw.pattern!r} skipped a text it matches: {args!r}")

    def search(self, string, *args, **kwargs):
        if self._may_match(string):
            return self.raw.search(string, *args, **kwargs)
        return self._checked("search", None, (string, *args), kwargs) if _CHECK else None

    def match(self, string, *args, **kwargs):
        if self._may_match(string):
            return self.raw.match(string, *args, **kwargs)
        return self._checked("match", None, (string, *args), kwargs) if _CHECK else None

    def fullmatch(self, string, *args, **kwargs):
        if self._may_match(string):
            return self.raw.fullmatch(string, *args, **kwargs)
        return self._checked("fullmatch", None, (string, *args), kwargs) if _CHECK else None

    def finditer(self, string, *args, **kwargs):
        if self._may_match(string):
            return self.raw.finditer(string, *args, **kwargs)
        return self._checked("finditer", None, (string, *args), kwargs) if _CHECK else iter(())

    def findall(self, string, *args, **kwargs):
        if self._may_match(string):
            return self.raw.findall(string, *args, **kwargs)
        return self._checked("findall", [], (string, *args), kwargs) if _CHECK else []

    def split(self, string, maxsplit=0):
        if self._may_match(string):
            return self.raw.split(string, maxsplit)
        return self._checked("split", [string], (string, maxsplit), {}) if _CHECK else [string]

    def sub(self, repl, string, count=0):
        if self._may_match(string):
            return self.raw.sub(repl, string, count)
        return self._checked("sub", string, (repl, string, count), {}) if _CHECK else string

    def subn(self, repl, string, count=0):
        if self._may_match(string):
            return self.raw.subn(repl, string, count)
        return self._checked("subn", (string, 0), (repl, string, count), {}) if _CHECK else (string, 0)


_READ: dict[str, tuple[str, frozenset[str]] | None] = {}


def _read(text: str) -> tuple[str, frozenset[str]] | None:
    """The lower-cased text and every character and pair of characters in it; None for a
    text that is not ASCII (compared lower-cased, a non-ASCII letter could stand for an ASCII
    one). Remembered for the last texts: a line is checked against many patterns in a row."""
    found = _READ.get(text, False)
    if found is not False:
        return found
    if not text.isascii():
        found = None
    else:
        low = text.lower()
        found = (low, frozenset({*low, *(low[i:i + 2] for i in range(len(low) - 1))}))
    if len(_READ) > 256:
        _READ.clear()
    _READ[text] = found
    return found


def _same(plain, skipped) -> bool:
    if plain is None or skipped is None:
        return plain is skipped
    return plain == skipped


def guarded(pattern: re.Pattern) -> Guarded:
    """`pattern` behind its word check (see the module docstring)."""
    return Guarded(pattern)



def sub_saying(pattern: re.Pattern | Guarded, text: str, rewrite: Callable[[re.Match], str | None], said: list[str],
               why: str = "") -> str:
    """`pattern.sub` with each rewrite said: every match is replaced by what `rewrite` makes of it, and
    "'<the words>' as '<what they became>'" (with " (<why>)" after the words, when given) is added to `said`,
    in the order of the matches; where `rewrite` gives None the words stay as typed and nothing is said.

    Why: the rewordings of `near_talk`, `notation`, `robot_frame` and `reach_talk` each wrote this loop (a
    function per pattern that rewrote the match and noted it), so the note's shape could drift from one
    to the next; the notes it writes are those they wrote."""

    def one(m: re.Match) -> str:
        meant = rewrite(m)
        if meant is None:
            return m.group(0)
        said.append(f"{m.group(0)!r}{f' ({why})' if why else ''} as {meant!r}")
        return meant

    return pattern.sub(one, text)
