"""A request said in the form of an office: "it is requested that the trajectory be lowered", "it is proposed that the
path be brought nearer to the bowl"; and a suggestion said of the arm: "how about it goes a bit nearer to the jug".

Round 21 (set 21, after its measurement): such lines went the wrong way five times (UP for "be lowered", CLOSER for
"greater clearance be maintained from the cup", FURTHER for "be brought nearer to the bowl" and for "how about it goes
a bit nearer"): the passive and the suggestion were read as a description of the motion as it is, which the complaint
frame turns round. Both are orders; they are read as the plain order ("lower the trajectory", "go a bit nearer to the
jug"). Only the closed forms below, and only a past participle this table knows, are rewritten; anything else is left
as typed.
"""

from __future__ import annotations

import re

_PARTICIPLES = {
    "lowered": "lower", "raised": "raise", "lifted": "lift", "dropped": "drop", "increased": "increase",
    "reduced": "reduce", "decreased": "decrease", "maintained": "maintain", "kept": "keep", "brought": "bring",
    "moved": "move", "shifted": "shift", "slowed": "slow", "sped": "speed", "made": "make", "given": "give",
    "held": "hold", "taken": "take", "put": "put", "set": "set", "widened": "widen", "narrowed": "narrow",
    "adjusted": "adjust", "changed": "change", "altered": "alter", "quickened": "quicken", "extended": "extend",
    "diminished": "diminish", "enlarged": "enlarge", "halved": "halve", "doubled": "double",
    # acts on things, read as orders so the scope reader refuses them ("the bowl be picked up" went DOWN)
    "picked": "pick", "grabbed": "grab", "grasped": "grasp", "released": "release", "placed": "place",
    "gripped": "grip", "rotated": "rotate", "tilted": "tilt", "turned": "turn", "paused": "pause", "stopped": "stop",
    "fetched": "fetch", "pushed": "push", "opened": "open", "emptied": "empty", "poured": "pour",
}
_FRAME = (r"(?:it\s+is|it's|it\s+has\s+been|it\s+was)\s+(?:hereby\s+|kindly\s+|respectfully\s+|therefore\s+|formally\s+|"
          r"now\s+|further\s+)?(?:requested|proposed|recommended|suggested|asked|desired|required|advised|preferred|"
          r"directed|ordered|instructed)|(?:i|we)\s+(?:hereby\s+|respectfully\s+|would\s+)?(?:request|propose|recommend|"
          r"suggest|ask|require|insist|advise)")
_MANDATIVE = re.compile(
    rf"^(?P<lead>.*?)\b(?:{_FRAME})\s+that\s+(?P<subject>[^,;.!?]+?)\s+(?:be|is|should\s+be|shall\s+be|must\s+be)\s+"
    rf"(?P<participle>{'|'.join(sorted(_PARTICIPLES, key=len, reverse=True))})\b(?P<rest>[^;]*)$",
    re.IGNORECASE)
_SUGGESTION = re.compile(
    r"\b(?:how\s+about|what\s+about|what\s+if)\s+(?:if\s+)?(?:it|the\s+(?:arm|robot|spoon|path))\s+"
    r"(?P<verb>goes|went|moves|moved|comes|came|got|gets|stays|stayed|passes|passed)\b", re.IGNORECASE)
_BASE = {"goes": "go", "went": "go", "moves": "move", "moved": "move", "comes": "come", "came": "come", "got": "get",
         "gets": "get", "stays": "stay", "stayed": "stay", "passes": "pass", "passed": "pass"}


def read_mandative(text: str) -> tuple[str, str | None]:
    """(the line with an office's request or a suggestion read as the plain order, a note), or (text, None)."""
    out = text
    m = _MANDATIVE.match(out)
    if m is not None:
        verb = _PARTICIPLES[m["participle"].lower()]
        out = f"{m['lead']}{verb} {m['subject'].strip()}{m['rest']}"
    out = _SUGGESTION.sub(lambda s: _BASE[s["verb"].lower()], out)
    out = " ".join(out.split())
    if out == " ".join(text.split()):
        return text, None
    return out, f"read {text!r} as the order {out!r}"
