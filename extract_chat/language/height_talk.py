"""A height told as a picture ("sky high again", "up in the stratosphere", "practically dragging on the
surface", "looming over the apple"), said plainly: "it's too high" / "it's too low".

Why: a picture of where the arm is is a complaint about it, not a wish, unless an order or a modal
carries it ("take it up towards the ceiling"). The direction lexicon (`polarity`) reads the high
pictures as the way to go and flips them only after a description frame ("it's up in the clouds"), so
without one they went the wrong way ("way up in the stratosphere as usual" went UP), or were read as a
speed ("dragging" is slow), or made a compound's part unclear ("sky high again, bring it down" asked:
the picture had no way of its own). Read here once, before the other readers, every later reader
decides on the plain words.

A picture is read only in a clause with no order verb, modal or denial before it ("can it go up in
the clouds", "it's nowhere near the ceiling", "no longer dragging on the table" stay as typed).
"""

from __future__ import annotations

import re

_CUES = ("sky", "cloud", "bird", "stratosphere", "heaven", "rafter", "orbit", "ceiling", "roof", "moon", "loom", "tower",
         "miles above", "miles over", "way above", "drag", "scrap", "skim", "sweep", "plough", "plow", "dust",
         "ground level", "floor level", "ankle", "knee")

_SURFACE = (r"(?:the\s+)?(?:table(?:\s*top)?|surface|floor|ground|desk(?:\s*top)?|work\s*bench|bench(?:\s*top)?|"
            r"counter(?:\s*top)?|work\s*top|work\s+surface|deck|dirt)")
_HIGH = (
    r"(?:(?:way|right|high|miles|far)\s+)?(?:up\s+)?(?:in|among|amongst|into|with)\s+the\s+(?:clouds|sky|stratosphere|heavens|rafters|birds)"
    r"|sky[\s-]*high|in\s+(?:low\s+earth\s+)?orbit|halfway\s+to\s+the\s+moon"
    r"|(?:up\s+)?(?:near|by|at|against|touching|scraping|kissing|brushing|hugging|skimming)\s+the\s+(?:ceiling|roof|rafters)"
    r"|(?:looming|towering|lording\s+it)\s+(?:way\s+|high\s+|miles\s+|so\s+high\s+|far\s+|up\s+)*(?:over|above)(?!\s+(?:(?:her|his|their|my|your|the)\s+)?(?:face|mouth|head|lips?|chin|nose|him|her|them|me|us|person|patient)\b)"
    r"|(?:hovering|floating|soaring|perched|sailing|flying|cruising|hanging|sitting|passing|going)\s+"
    r"(?:way|miles|far|so\s+far|so\s+high|high|ridiculously\s+high)\s+(?:up\s+)?(?:over|above)"
    r"|(?:miles|way|a\s+mile|ages|so\s+far)\s+(?:up\s+)?(?:above|over)\s+(?:everything|it\s+all|the\s+\w+)"
)
"""Pictures of too high: "sky high", "up in the clouds", "near the ceiling", "looming over", "miles above"
(looming over a person's face is too close to it, not a height: left as typed)."""
_LOW = (
    r"(?:dragging|scraping|skimming|grazing|scratching|sweeping|ploughing|plowing|rubbing|licking|bumping|"
    r"trailing|bouncing|dusting|mopping|polishing)\s+(?:on\s+|along\s+|across\s+|over\s+|against\s+|through\s+)?"
    rf"(?:{_SURFACE})"
    r"|(?:at\s+)?(?:ground|floor|ankle|knee|table|shin)[\s-]+(?:level|height)"
    r"|(?:in|on)\s+the\s+(?:dirt|mud|gutter|weeds)"
)
"""Pictures of too low: "dragging on the surface", "sweeping the floor", "at ankle height"."""
_FRAME = (r"(?:(?:it'?s|its|it\s+is|it\s+was|you'?re|you\s+are|it|you|the\s+(?:arm|robot|path|spoon|tool|gripper)"
          r"(?:'s|\s+is)?)\s+)?"
          r"(?:(?:still|always|again|just|like|basically|literally|practically|virtually|nearly|almost|way|so|right|"
          r"pretty\s+much|more\s+or\s+less|kind\s+of|kinda|sort\s+of|up)\s+)*")
"""The arm said to be where the picture is: taken with the picture, so "its floating up near the
ceiling" becomes "it's too high", not "its it's too high"."""
_PICTURE = re.compile(rf"\b{_FRAME}(?:(?P<high>{_HIGH})|(?P<low>{_LOW}))\b", re.IGNORECASE)
_CLAUSE_START = re.compile(r"[,;.!?:]|\b(?:and|but|then|so|because|cause|cuz)\b", re.IGNORECASE)
_NOT_A_PICTURE = re.compile(
    r"\b(?:take|takes|bring|send|put|move|go|goes|get|lift|raise|keep|make|let|stay|aim|head|push|pull|fly|lower|drop|"
    r"can|could|should|would|will|must|might|may|please|pls|try|want|wants|need|needs|like|rather|prefer|if|when|"
    r"whenever|not|no|never|nowhere|n't|longer|stop|stopped|without|than|was\s+fine|used\s+to)\b|n't\b",
    re.IGNORECASE)
"""Before the picture in its clause: an order, a modal, a wish, a condition or a denial: the picture is
then what is asked or denied, not where the arm is."""


def read_height_talk(text: str) -> tuple[str, str | None]:
    """(the line with a height picture said as "it's too high" / "it's too low", a note) or (text, None)."""
    low = text.lower()
    if not any(c in low for c in _CUES):
        return text, None
    said: list[str] = []
    out = text
    for m in reversed(list(_PICTURE.finditer(text))):
        starts = [c.end() for c in _CLAUSE_START.finditer(text, 0, m.start())]
        before = text[starts[-1] if starts else 0:m.start()]
        if _NOT_A_PICTURE.search(before) or _NOT_A_PICTURE.search(m.group(0)):
            continue
        plain = "it's too high" if m.group("high") else "it's too low"
        if re.search(r"\b(?:over|above)$", m.group(0), re.IGNORECASE):
            plain += " above"  # "looming over the apple": its thing stays the place ("too high above the apple")
        said.append(f"{m.group(0)!r} as {plain!r}")
        out = out[:m.start()] + plain + out[m.end():]
    if not said:
        return text, None
    return out, "read a height told as a picture: " + ", ".join(reversed(said))
