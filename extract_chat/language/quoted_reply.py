"""The assistant's own reply quoted back at the start of a line ("> Done: moved further from the apple. now left",
'"the path is now higher"? it looks the same. higher') is what it said, not a request.

Why: people answer a reply by quoting it, as in mail or chat. Read as the person's words, the quoted change was done
again ('"done: further from the apple". good. now faster and a bit lower as well' moved further from the apple a
second time) or read beside the answer and asked ("> Done: moved further from the apple. thanks, now a bit more to
the left" asked which part named the apple). Only a quotation that opens the line, marked by ">" or by quotation
marks, and only when words follow it; the rest is read alone and the note says what was left out.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

_MAIL_QUOTE = re.compile(r"^\s*>+\s*(?P<quote>[^.?!]*[.?!]+)\s+(?P<rest>\S.*)$")
""""> Done: moved further from the apple.  thanks, ...": the quoted reply is its first sentence."""
_MARKED_QUOTE = re.compile(r"^\s*(?P<quote>\"[^\"]+\s[^\"]+\"|\u201c[^\u201d]+\s[^\u201d]+\u201d|'[^']+\s[^']+')\s*"
                           r"[?!.:]+\s+(?P<rest>\S.*)$")
"""'"the path is now higher"? it looks the same': a quotation of words in marks opening the line, then a mark that
ends it as a sentence of its own. Without one the quotation is part of the person's sentence ('"faster" please',
'"move it left" is what i said', '"a bit lower" and slower please': the quoted words are the request) and stays."""


_ROOM_WORD = re.compile(r"\b(?:close|closer|near|nearer|far|further|farther|away|clear|room|distance|gap)\b", re.IGNORECASE)


def drop_quoted_reply(text: str, names: Sequence[str] = ()) -> tuple[str, str | None]:
    """(the line without a quoted reply that opens it, a note); unchanged and None when it has none. Kept when the
    rest speaks of the room to a thing it does not name and the quotation names it ('"I moved it closer to the
    bowl": not close enough, closer': the bowl is the rest's thing)."""
    m = _MAIL_QUOTE.match(text) or _MARKED_QUOTE.match(text)
    if m is None or not re.search(r"[a-z]", m.group("rest"), re.IGNORECASE):
        return text, None
    quote = m.group("quote").strip(" >")
    rest = m.group("rest").strip()
    named = [n for n in names if re.search(rf"\b{re.escape(n.lower())}\b", quote.lower())]
    if named and _ROOM_WORD.search(rest) and not any(re.search(rf"\b{re.escape(n.lower())}\b", rest.lower()) for n in names):
        return text, None
    return rest, f"read {quote!r} as a reply quoted back, not a request"
