"""The person's posture beside an order for the spoon: how they hold head or body says why, not which way.

Why: a feeding line often gives the change and the person's posture that shows it ("it's too high for her, she
has to duck her head", "she's sitting back in the chair, bring the spoon nearer her mouth"). The posture's own
words ("up", "back", "forward") are the person's, no way for the arm: read as one, they moved the path or made
the line ask (asks10; round 16's validation set for sitting and leaning). Only said of a person (a pronoun or a
word for one), and only as a whole part: "she's leaning back, go back" keeps its order.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.polarity import named_objects

PERSON_SUBJECT = (r"(?:he|she|they|i|we|the\s+(?:patient|kid|child|baby|toddler|boy|girl|man|woman|lady|gentleman|client|"
                   r"resident|user)|(?:(?:my|our|his|her)\s+)?(?:son|daughter|dad|mum|mom|mother|father|gran|granny|nan|nana|"
                   r"grandad|granddad|grandpa|grandma|gramps|auntie|uncle|husband|wife))")
"""(round 22, set 22 after its measurement: a grandparent said bare, "grandpa leans back on the cushion, so take the
spoon down a bit", asked: his "back" read as the arm's.)"""
_POSTURE_ROOT = (rf"^\s*(?:(?:and|so|but|now|cause|cos|because)\s+)?{PERSON_SUBJECT}(?:'s|'re|\s+is|\s+are|\s+was)?\s+"
                 r"(?:(?:always|still|just|constantly|basically|literally|really|having\s+to|got\s+to|has\s+to|have\s+to|"
                 r"had\s+to|needs\s+to|need\s+to|keeps|kept|ends\s+up|end\s+up)\s+)*")
_POSTURE_HIGH = re.compile(
    _POSTURE_ROOT + r"(?:look(?:s|ing|ed)?\s+up|crane[sd]?|craning|tip(?:s|ping|ped)?\s+(?:his|her|their|my)\s+head\s+back|"
    r"tilt(?:s|ing|ed)?\s+(?:his|her|their|my)\s+head\s+(?:back|up)|reach(?:es|ing|ed)?\s+up|stretch(?:es|ing|ed)?\s+up|"
    r"strain(?:s|ing|ed)?\s+(?:up|upwards)|get(?:s|ting)?\s+on\s+"
    r"(?:his|her|their|my)\s+tip\s*toes)\b", re.IGNORECASE)
"""A person raising head or body to meet the spoon: the arm is too high for them (not "sitting up tall", which
says the person is higher: the arm may need to be higher too)."""
_POSTURE_LOW = re.compile(
    _POSTURE_ROOT + r"(?:duck(?:s|ing|ed)?|stoop(?:s|ing|ed)?|bend(?:s|ing)?\s+(?:right\s+|all\s+the\s+way\s+)?down|bent\s+down|"
    r"hunch(?:es|ing|ed)?(?:\s+over|\s+down)?|lean(?:s|ing|ed)?\s+(?:right\s+)?down|look(?:s|ing|ed)?\s+down|"
    r"bow(?:s|ing|ed)?\s+(?:his|her|their|my)\s+head|crouch(?:es|ing|ed)?|dip(?:s|ping|ped)?\s+(?:his|her|their|my)\s+head"
    r")\b", re.IGNORECASE)
"""A person lowering head or body to meet the spoon: the arm is too low for them. (Not slumping or slouching: round 23,
val23, "a bit lower please, he's slumped in the chair" asked, the slump read as "too low". Who slumps sits lower, not
down to a spoon; the line's own order says the way.)"""
_POSTURE_DEPTH = re.compile(
    rf"^\s*(?:(?:and|so|but|now|cause|cos|because)\s+)?{PERSON_SUBJECT}(?:'s|'re|\s+is|\s+are|\s+was)?\s+"
    r"(?:(?:can'?t|cannot|can\s+not|isn'?t\s+able\s+to|won'?t|doesn'?t|always|still|just|really|sort\s+of|kind\s+of)\s+)*"
    r"(?:sit(?:s|ting)?|sat|lean(?:s|ing|ed)?|lie|lies|lying|lay)\s+(?:right\s+|well\s+|all\s+the\s+way\s+)?"
    r"(?:back|forwards?|in|up(?:\s+straight)?|straight)\b(?:\s+(?:in|on|against)\s+(?:the|her|his|their|my)\s+[a-z]+)?"
    r"(?:\s+(?:today|now|again|right\s+now))?\s*[,.!]*\s*$", re.IGNORECASE)
"""Round 16 (val16): how the person sits or leans ("she's sitting back in the chair", "he can't lean forward"),
beside an order to bring the spoon nearer or take it away: the reason for it, not a way for the arm ("back" went
BACK and asked; set 15's "he's sitting up straight today" asked too)."""


def height_shown(part: str) -> int:
    """The height change a posture shows: -1 (lower) for a person raising head or body to meet the spoon, +1
    (higher) for one lowering it, 0 for no such posture."""
    if _POSTURE_HIGH.match(part):
        return -1
    return +1 if _POSTURE_LOW.match(part) else 0


def leaning(part: str, names: Sequence[str]) -> bool:
    """Whether the part only says how the person sits or leans (`_POSTURE_DEPTH`), naming no scene object."""
    return bool(_POSTURE_DEPTH.match(part)) and not named_objects(part, names)
