"""Clear markers of sarcasm, read plainly: a mock closing that adds nothing, a false state marked "(not)".

Why: sarcasm is read only with a clear marker (issue 14: a line whose direction is not clear asks). The
direction lexicon (`polarity`) knows sarcastic openers ("oh great,") and their cues ("even", "why not"); two
markers it did not know made clear lines ask:
- a closing "while you're at it" after a mock proposal ("sure, go even higher, why not touch the ceiling while
  you're at it") adds no change: the clause splitter cut at its "while" and the line asked what "sure, you're at
  it" refers to. It is dropped (it only says "as well", in a sincere line too: "go left, and lower while you're at
  it" keeps its two changes).
- a closing "(not)" or "... NOT" says the description before it is false ("wow. such speed. very fast. (not)"):
  the state said is the opposite of the real one, so the line is read as "it's not <state> enough" (faster). Only
  with exactly one state word of one dimension in the line, else it is left as typed (and asks).
"""

from __future__ import annotations

import re

_AT_IT = re.compile(r"\s*,?\s*(?:and\s+)?while\s+(?:you'?re|you\s+are|youre|ur|it'?s|its|it\s+is)\s+at\s+it\s*[.!?]*\s*$",
                    re.IGNORECASE)
_NOT_MARK = re.compile(r"(?:[\s.,!]*\(\s*not\s*\)|[.,!]+\s*not\s*!*|\s+not\s*!+)\s*[.!]*\s*$", re.IGNORECASE)
"""The Borat "not": "very fast. (not)", "so quick... NOT!"."""
_STATE = re.compile(r"\b(?P<word>fast|quick|speedy|rapid|swift|slow|sluggish|high|low|close|near|far)\b", re.IGNORECASE)
_PLAIN = {"fast": "fast", "quick": "fast", "speedy": "fast", "rapid": "fast", "swift": "fast", "slow": "slow",
          "sluggish": "slow", "high": "high", "low": "low", "close": "close", "near": "close", "far": "far"}


def read_sarcasm_marks(text: str) -> tuple[str, str | None]:
    """(the line with a clear sarcasm marker read plainly, a note) or (text, None)."""
    low = text.lower()
    if "at it" in low:
        m = _AT_IT.search(text)
        if m is not None and text[:m.start()].strip(" ,"):
            return text[:m.start()].rstrip(" ,"), "read the closing 'while you're at it' as 'as well': no change of its own"
    if "not" in low:
        m = _NOT_MARK.search(text)
        if m is not None and text[:m.start()].strip():
            states = {_PLAIN[s.group("word").lower()] for s in _STATE.finditer(text[:m.start()])}
            if len(states) == 1:
                (state,) = states
                plain = f"it's not {state} enough"
                return plain, f"read {text.strip()!r} (a description marked false by its closing 'not') as {plain!r}"
    return text, None
