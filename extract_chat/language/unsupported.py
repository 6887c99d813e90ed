"""Requests the feature set cannot express, recognised before any matching.

Why before: the embedding maps whatever names a scene object onto that object's
distance features ("grab the cup" scores high on "Move to cup", "stop at the bowl" on
"Stay away from bowl"), and direction words inside such requests ("tilt the tool to the
left", "drop the apple into the bowl") would make the matcher act. What the deformations
can do is narrow: distance to one object, a shift up/down/left/right/forward/back, the
speed of the whole path or near an object. So the categories below are a short,
explicit list of what they cannot do, each with the words that name it and how to say
it in a reply. A line is refused when any of its parts falls in one; the matcher
offers the parts it can do instead (`Matcher._decide`).

Objects: a request about an object that is not in the scene is never mapped to the
nearest scene object ("further from the mug" must not move away from the cup).
`absent_objects` finds nouns in the object slot of a relation ("from the", "near the",
"avoid the", ...) that name no scene object and are not words for the arm, the path or
the table.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

_OBJ = r"(?:the|a|an|it|that|this|them|my|your|\w+)"

CATEGORIES: tuple[tuple[str, str, str], ...] = (
    # (category, what the reply says it cannot do, pattern)
    ("grasp", "grasp or pick up objects",
     r"\b(?:grab|grabs|grabbing|grasp\w*|seize|clutch|take\s+hold|get\s+hold|hold\s+on\s+to|"
     r"pick(?:s|ed|ing)?\s+up\s+(?!(?:the\s+)?(?:pace|speed|steam)\b)" + _OBJ + r"|pick(?:s|ed|ing)?\s+" + _OBJ + r"(?:\s+\w+)?\s+up|"
     r"grip\s+(?:the|it|that|this))\b"),
    ("release", "release or put down objects",
     r"\b(?:release\w*|let\s+go|drop(?:s|ped|ping)?\s+(?:the|a|an|that|this)\s+(?!height|path|speed|arm|tool|whole)\w+|"
     r"drop(?:s|ped|ping)?\s+it\s+(?:in|into|on|onto|off)|put\s+(?:it|the\s+\w+(?:\s+\w+)?|that)\s+down|"
     r"set\s+(?:it|the\s+\w+)\s+down|place\s+(?:it|the))\b"),
    ("gripper", "open or close the gripper",
     r"\b(?:(?:open|close|shut)\w*\s+(?:the\s+|your\s+)?(?:gripper|hand|claw|fingers|jaws)|"
     r"gripper\s+(?:\w+\s+)?(?:open|closed?|shut)|grip\b|squeez\w*|pinch\w*|loosen\w*)"),
    ("orientation", "change the tool's orientation",
     r"\b(?:rotat\w*|tilt\w*|spin(?:s|ning)?|twist\w*|orient\w*|upright|"
     r"(?:turn|roll|angle|flip)(?:s|ed|ing)?\s+(?:the\s+|your\s+)?(?:wrist|tool|gripper|hand|end\s+effector|camera|head)|"
     r"(?:wrist|tool|gripper|hand|end\s+effector|camera)\s+(?:\w+\s+){0,2}(?:point\w*|facing|level|angled|tilted|still)|"
     r"point(?:s|ed|ing)?\s+(?:the\s+)?(?:tool|gripper|hand|camera|wrist|end\s+effector)|"
     r"angle\s+(?:the|it)|face\s+the\s+(?:camera|tool|gripper)|hold\s+it\s+level|tip(?:s|ping)?\s+it|keep\s+it\s+level|"
     r"\w+\s+the\s+wrist|wrist)\b"),
    ("start point", "move the start point",
     r"\b(?:start(?:s|ing)?\s+(?:from|at|point|position|off\s+(?:at|from))|starting\s+(?:point|position|pose)|"
     r"begin(?:s|ning)?\s+(?:from|at|the\s+motion|closer|further|higher|lower|near)|where\s+it\s+starts|"
     r"the\s+start\s+(?:point|position)|start\s+point)\b"),
    ("end point", "move the end point or the goal",
     r"\b(?:end(?:s|ing)?\s+(?:up|at|point|position|next|over|near|beside|by|closer|further|higher|lower)|"
     r"endpoint|end\s+point|finish(?:es|ing)?\s+(?:at|over|near|beside|by|the\s+motion|closer|higher|lower)|"
     r"goal\s+(?:position\s+)?(?:further|closer|higher|lower|left|right|should)|(?:move|shift|put|change)\s+the\s+"
     r"(?:goal|target|destination|end)|the\s+(?:target|destination)\s+(?:should|must|is)|instead\s+of\s+the\s+end|"
     r"final\s+(?:position|point|pose))\b"),
    ("pause", "pause, stop or wait along the way",
     r"\b(?:paus\w*|wait(?:s|ing)?|hold\s+still|freez\w*|linger\w*|take\s+a\s+break|halt\w*|"
     r"hover\w*(?=(?:\s+\w+){0,4}\s+(?:for|in\s+place|still|a\s+(?:moment|second|while))\b)|"
     r"stay\s+(?:there|put|still)\s+for|"
     r"stop(?:s|ped|ping)?(?=\s+(?:at|when|for|there|halfway|in\s+the\s+middle|before|right|once|near|by|"
     r"next|beside|after|as)\b|\s*[,.;!]|\s*$)|stopping)"),
    ("shape", "change the path's shape (loops, circles, waves, zig-zags, smoothing, reversing, resampling)",
     r"\b(?:loop\w*|circl\w*|spiral\w*|wav(?:e|es|y|ing)|wiggl\w*|zig\s*-?\s*zag\w*|smooth(?:er|ing|en|ed)?(?!ly)\b|wobbl\w*|jerk\w*|"
     r"revers\w*|backwards\s+along|(?:re)?sampl\w*|waypoints?|(?:more|fewer|less)\s+points|straight(?:er|en)?\s+line|"
     r"figure\s+(?:eight|8)|back\s+and\s+forth|to\s+and\s+fro|up\s+and\s+down|side\s+to\s+side|\barc\b|bounc\w*|curv\w*|detour|squiggl\w*|(?:in|on)\s+the\s+same\s+path)"),
    ("speed profile", "change the speed over time (only the whole path's speed, or the speed near an object)",
     r"\b(?:constant\s+(?:speed|pace|velocity)|(?:speed|pace|velocity)\s+constant|same\s+(?:speed|pace)|"
     r"steady\s+(?:speed|pace)|even\s+pace|accelerat\w*\s+(?:to|towards|toward|into|until|at|as|after|before|gradually)|"
     r"decelerat\w*\s+(?:to|towards|toward|into|until|at|as|after|before|gradually)|ramp\w*|gradual\w*|progressiv\w*|"
     r"little\s+by\s+little|(?:faster|slower)\s+and\s+(?:faster|slower)|as\s+you\s+go|over\s+time|"
     r"(?:towards|toward|near|at)\s+the\s+(?:end|finish)|before\s+(?:the\s+)?(?:turns|corners|curves|bends|end|finish)|"
     r"(?:start|begin)\w*\s+(?:slow|fast|quick)\w*|speed\s+up\s+(?:as|over|towards))"),
    ("conditional", "follow conditions (if / whenever ...)",
     r"\b(?:whenever|(?:every|each)\s+time\s+(?=you|it|we|the|someone|somebody|anyone|there)|in\s+case|unless|as\s+soon\s+as|"
     r"if\s+(?!you\s+(?:can|could|don'?t\s+mind|like|want|please)|possible|that'?s\s+(?:ok|okay|fine)))\b"),
    ("after goal", "add motions after the goal",
     r"\b(?:(?:after|once)\s+(?!that\b|this\b)(?:you\s+|it\s+|we\s+)?(?:reach|arriv|get|are\s+done|'re\s+done|finish|"
     r"the\s+goal|the\s+end|you'?re\s+there)\w*|at\s+the\s+(?:very\s+)?end|when\s+(?:you'?re\s+|you\s+are\s+|it'?s\s+|"
     r"it\s+is\s+)?(?:done|finished|there)|return(?:s|ing)?\s+(?:home|to\s+(?:the\s+)?start)|come\s+back\s+to|"
     r"go\s+back\s+to\s+the\s+start|(?:go|goes|going|head)\s+home|rest\s+position|home\s+position|"
     r"after\s+the\s+goal|at\s+the\s+finish)\b"),
)
_COMPILED = [(name, says, re.compile(p)) for name, says, p in CATEGORIES]

# Words in an object slot that are not objects: the arm, the path, the table, directions.
NOT_OBJECTS = frozenset("""
table tabletop surface floor ground arm robot gripper tool hand wrist path route trajectory motion movement
way side left right top bottom middle center centre front back rear end start beginning goal target speed pace
distance height gap space room edge corner corners turns line point points thing stuff it them one other same
whole rest area spot place line course camera finish halfway clouds sky air earth comfort liking taste train
deadline maniac moment second seconds bit lot little time day afternoon morning evening night week
previous current original upper lower part section half last first next new old usual other object objects obstacle obstacles things
""".split())

_OBJECT_SLOT = re.compile(
    r"\b(?:from|to|towards?|near|nearer|past|by|around|avoid(?:ing)?|of|beside|next\s+to|bump(?:ing)?(?:\s+into)?|"
    r"hit(?:ting)?|clear\s+of|off|approach(?:ing)?|reach(?:ing)?|hug(?:ging)?|passing|give)\s+"
    r"(?:the|that|this|my|your)\s+([a-z][a-z'-]*)(?:\s+([a-z][a-z'-]*))?"
)


@dataclass(frozen=True)
class Unsupported:
    category: str
    says: str
    """The reply's words for it ("pause, stop or wait along the way")."""
    words: str
    """What in the text named it."""
    start: int = 0
    """Where in the (lower-cased, space-normalised) text it was named."""


def normalise(text: str) -> str:
    return " ".join(text.lower().replace("\u2019", "'").split())


def find_unsupported(text: str) -> list[Unsupported]:
    """Every unsupported category the text names, in reading order (one per category)."""
    low = normalise(text)
    found = []
    for name, says, pattern in _COMPILED:
        m = pattern.search(low)
        if m:
            found.append(Unsupported(name, says, m.group(0).strip(), m.start()))
    return sorted(found, key=lambda u: u.start)


def _object_words(names: Iterable[str]) -> set[str]:
    out: set[str] = set()
    for name in names:
        # the slot reads hyphenated words whole ("hen-of-the-woods"), so keep them whole too
        for w in {*re.findall(r"[a-z0-9']+", name.lower()), *re.findall(r"[a-z0-9'][a-z0-9'-]*", name.lower())}:
            if w not in ("the", "a", "an"):
                out.add(w)
                out.add(w + "s")
    return out


def absent_objects(text: str, names: Sequence[str]) -> list[str]:
    """Nouns in an object slot that name no scene object ("the vase" in a kitchen scene)."""
    low = normalise(text).replace("'s ", " ")
    known = _object_words(names)
    out: list[str] = []
    for m in _OBJECT_SLOT.finditer(low):
        first, second = m.group(1), m.group(2)
        words = [first] + ([second] if second else [])
        if any(w in known for w in words):
            continue
        if first in NOT_OBJECTS or first.rstrip("s") in NOT_OBJECTS:
            continue
        noun = first if second is None or second in _STOP else f"{first} {second}"
        if noun not in out:
            out.append(noun)
    return out


_STOP = frozenset("""
and or but then while please a bit too so more less is was it its by to for with at in on of like as when
if again instead now though either very again slightly little also keeping going
""".split())


def known_objects_text(names: Sequence[str]) -> str:
    if not names:
        return "This scene has no objects."
    listed = ", ".join(f"the {n}" for n in names[:-1])
    listed = f"{listed} and the {names[-1]}" if listed else f"the {names[-1]}"
    return f"The objects I know here are {listed}."
