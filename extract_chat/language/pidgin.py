"""West African Pidgin read as the English it says ("e slow too much" is "it's too slow").

Why: Nigerian, Ghanaian and Cameroonian speakers type the way they talk, and three of Pidgin's forms decide the way:
- "e" is the pronoun "it" ("make e quick" is "make it quick"; unread, the part was no request and it asked);
- "dey" is the copula ("e dey slow" is "it is slow");
- "too much" after the adjective is the English "too" before it ("e slow too much" is "it's too slow": read as
  the word "slow", it went SLOWER, the wrong way);
- "small" after a move is "a bit" ("raise it small", "slow down small"; read as a size, the part was unclear);
- a state said twice after its subject is "very" ("it slow slow", as Caribbean English says it too).
Each form is read only where it cannot be English: "e" only as a clause's subject before a verb or adjective
(never "e.g.", never the letter named), "too much" only after a bare adjective said of the motion ("don't slow too
much" keeps its verb), "small" only right after a move word or "it". No guess from a near spelling.
"""

from __future__ import annotations

import re

_STATE = r"(?:slow|fast|quick|high|low|close|near|far|rough|jerky|rushed|sluggish)"
_PREDICATE = (r"(?:dey|de|don|go|too|no|never|come|pass|reach|move|moves|carry|touch|get|waka|rush|run|really|"
              r"just|still|" + _STATE + r")")
_E_SUBJECT = re.compile(
    r"(^|[,.;:!?]\s*|\b(?:make|when|as|because|cos|coz|so|and|but|if|sey|say|till|until|abeg|now|then|why|how|wetin|"
    r"where|na)\s+)e"
    r"(?=\s+" + _PREDICATE + r"\b)", re.IGNORECASE)
""""e" as the subject of a clause ("e slow too much", "make e quick", "when e reach the bowl")."""
_DEY = re.compile(r"(\b(?:make|let|keep)\s+)?\b(it)\s+(?:dey|de)\b(?=\s+(?:" + _STATE + r"|too|very|so|go|going|move|moving)\b)",
                  re.IGNORECASE)
""""it dey slow", "it de go fast": the copula; after "make", "let" or "keep" it is "be" ("make it dey far from the
cup" is "make it be far from the cup", a request, not the state)."""
_TOO_MUCH_AFTER = re.compile(
    r"\b(it|it's|its|is|was|go|goes|going|moving|moves|move|arm|robot|spoon|this|that)\s+(?:(?:dey|de|be|is)\s+)?"
    r"(?!far\b)(" + _STATE + r")\s+too\s+much\b", re.IGNORECASE)
""""(it) slow too much": "too" said after its adjective, as Pidgin says it; never "far too much", the English degree
("it's far too much food" became "it's too far food", a distance)."""
_SMALL_AFTER_MOVE = re.compile(
    r"\b((?:up|down|left|right|forward|back|higher|lower|closer|further|farther|faster|slower|quicker|slow\s+down|"
    r"speed\s+up|(?:raise|lift|lower|drop|push|pull|move|bring|carry|shift|take|put)\s+(?:it|am|her))"
    r"(?:\s+(?:up|down|left|right|forward|back))?)\s+small\b"
    r"(?=\s*(?:$|[,.;:!?]|(?:and|then|please|abeg|o|now|but|so|only|pls)\b))", re.IGNORECASE)
""""raise it small", "slow down small", "carry it right small": "small" after the move is "a bit", where it ends the
move's clause (never before a noun: "the left small cup", "up small pieces")."""
_DOUBLED_STATE = re.compile(r"\b(it|it's|its|it\s+is|this\s+thing|the\s+arm)\s+(?:(?:dey|de|is|be)\s+)?(" + _STATE + r")\s+\2\b"
                            r"(?!\s+(?:and|or)\b)", re.IGNORECASE)
""""it slow slow": a state said twice is "very" (round 19, val19, a Vincentian line: read as the order "slow", it stood
against the "speed it up" after it and asked); only after its subject ("quick quick" alone is the order, "hurry")."""
_ABEG = re.compile(r"\babeg\b", re.IGNORECASE)
""""abeg": please."""


def read_pidgin(text: str) -> tuple[str, str | None]:
    """(the line with its Pidgin forms read as English, a note naming them); unchanged and None when it has none."""
    said: list[str] = []

    def note(form: str, english: str) -> None:
        said.append(f"{form!r} ({english})")

    def subject(m: re.Match[str]) -> str:
        note("e", "it")
        return f"{m.group(1)}it"

    def copula(m: re.Match[str]) -> str:
        asked = m.group(1) is not None
        note("dey", "be" if asked else "is")
        return f"{m.group(1) or ''}{m.group(2)} {'be' if asked else 'is'}"

    def too_much(m: re.Match[str]) -> str:
        word, state = m.group(1), m.group(2)
        note(f"{state} too much", f"too {state.lower()}")
        low = word.lower()
        said_of = "it's" if low in ("it", "its", "it's") else f"{word} is" if low in ("arm", "robot", "spoon", "this",
                                                                                     "that") else word
        return f"{said_of} too {state}"

    def small(m: re.Match[str]) -> str:
        note("small", "a bit")
        return f"{m.group(1)} a bit"

    def doubled(m: re.Match[str]) -> str:
        note(f"{m.group(2)} {m.group(2)}", f"very {m.group(2).lower()}")
        subject = m.group(1)
        return f"{'it' if subject.lower().startswith('it') else subject} is very {m.group(2)}"

    def please(m: re.Match[str]) -> str:
        note("abeg", "please")
        return "please"

    out = _E_SUBJECT.sub(subject, text)
    out = _DEY.sub(copula, out)
    out = _TOO_MUCH_AFTER.sub(too_much, out)
    out = _DOUBLED_STATE.sub(doubled, out)
    out = _SMALL_AFTER_MOVE.sub(small, out)
    out = _ABEG.sub(please, out)
    if not said:
        return text, None
    return out, f"read West African Pidgin as English: {', '.join(dict.fromkeys(said))}"
