"""Hawaiian Pidgin read as the English it says ("dis ting stay choke slow" is "this thing is very slow").

Why: set 19 (after its measurement) had a Hawaiian Pidgin speaker, and four of Pidgin's forms decide the way:
- "stay" is the copula before a degree ("stay too fast" is "it's too fast"; read as the order "stay", the clause
  was a request of its own and the line went DOWN as well as slower);
- "choke" before an adjective is "very" ("stay choke slow"; unread, "slow" stood as the order against "go faster");
- "um" after a verb is "it" ("slow um down little bit");
- "shoots" (OK, sure) and "howzit" (hello) are words of talk, no change ("go little more left, brah, shoots" also
  went SLOWER: "shoots" read as a speed).
Each form is read only where it cannot be English: "stay" only before "too", "choke" or "real" and a state ("stay
close to the cup", "stay away", "stay so close" keep their order), "um" only between a verb and its particle, "shoots" and
"howzit" only as a clause of their own; "dis" and "dat" only before "ting" or "one" ("da" is the chat reader's).
"""

from __future__ import annotations

import re

_STATE = r"(?:slow|fast|quick|high|low|close|near|far|rough|jerky|rushed|sluggish|speedy)"
_STAY = re.compile(r"(^|[,.;:!?]\s*|\b(?:it|this|that|dis|dat|thing|ting|arm|robot|spoon|um)\s+)stay\s+"
                   r"(?=(?:too|choke|real|way\s+too|all\s+too)\s+" + _STATE + r"\b)", re.IGNORECASE)
_CHOKE = re.compile(r"\bchoke\s+(?=" + _STATE + r"\b)", re.IGNORECASE)
_UM = re.compile(r"\b(slow|speed|bring|move|take|put|push|pull|lift|raise|drop|ease|calm|turn)\s+um\s+"
                 r"(?=(?:down|up|back|over|away|off|out|in)\b)", re.IGNORECASE)
_ANODDA = re.compile(r"\b(?:anodda|anudda|anada)\b", re.IGNORECASE)
""""anodda 1 cm": "another" (set 19: the follow-up was refused as no motion correction)."""
_DIS_TING = re.compile(r"\b(dis|dat)\s+(ting|one|arm|robot|machine)\b", re.IGNORECASE)
""""dis ting", "dat one" (as Caribbean English says it too): "this thing", "that one"."""
_TALK = re.compile(r"(^|[,.;:!?]\s*)(?:shoots|howzit|chee+hoo)\s*(?=[,.;:!?]|$)", re.IGNORECASE)


def read_hawaii_pidgin(text: str) -> tuple[str, str | None]:
    """(the line with its Hawaiian Pidgin forms read as English, a note naming them); unchanged and None when it has
    none."""
    said: list[str] = []

    def stay(m: re.Match[str]) -> str:
        said.append("'stay' (is)")
        before = m.group(1)
        return f"{before}it is " if not before.strip(" ,.;:!?") else f"{before}is "

    def choke(m: re.Match[str]) -> str:
        said.append("'choke' (very)")
        return "very "

    def um(m: re.Match[str]) -> str:
        said.append("'um' (it)")
        return f"{m.group(1)} it "

    def talk(m: re.Match[str]) -> str:
        said.append(f"{m.group(0).strip(' ,.;:!?')!r} (a word of talk)")
        return m.group(1)

    def dis(m: re.Match[str]) -> str:
        this = "this" if m.group(1).lower() == "dis" else "that"
        english = f"{this} {'thing' if m.group(2).lower() == 'ting' else m.group(2)}"
        said.append(f"{m.group(0)!r} ({english})")
        return english

    def another(m: re.Match[str]) -> str:
        said.append(f"{m.group(0)!r} (another)")
        return "another"

    out = _DIS_TING.sub(dis, text)
    out = _ANODDA.sub(another, out)
    out = _STAY.sub(stay, out)
    out = _CHOKE.sub(choke, out)
    out = _UM.sub(um, out)
    out = _TALK.sub(talk, out)
    if not said:
        return text, None
    out = re.sub(r"\s*,(\s*,)+", ",", out).strip(" ,")
    return out, f"read Hawaiian Pidgin as English: {', '.join(dict.fromkeys(said))}"
