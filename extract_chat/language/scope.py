"""Is this a correction at all? Chit-chat, new tasks and gibberish must never move the arm.

Two signals, because each alone fails: a similarity floor misses "bring me the cup"
(it names a scene object and scores like a correction), and a chit-chat word list misses
gibberish ("qwerty"). So an utterance is out of scope when no direction word speaks for
any axis (see `polarity`) and either its best similarity is under `floor` or it reads as
chit-chat or a new task. An utterance with a direction word is never refused as out of
scope here: at worst the matcher asks which way was meant, which costs the user less than
a refusal. (Requests that are motions the features cannot express, "tilt the tool to the
left", are a different matter, refused before matching by `unsupported`.)
"""

from __future__ import annotations

import re
from collections.abc import Iterable

from extract_chat.features.model import fill_object

DEFAULT_FLOOR = 0.45
"""Best-feature similarity under which a line without direction words is out of scope.

On the dev set's tune half, 18 of 20 out-of-scope lines score under 0.45; the two above
("goodbye" 0.51, "open the door" 0.48) are caught by the chit-chat list, which is why
both signals exist. Every in-scope tune line carries a direction word, so the floor's
false refusals on word-less corrections are not measured by the dev set; probes: "take
a detour" 0.45 and "swerve" 0.38 are refused (with the capabilities text), "mind the
cup" 0.70 asks which way."""

_CHITCHAT = re.compile(
    r"^(?:hi|hello|hey|hiya|yo|thanks?|thank\s+you|cheers|ok(?:ay)?|cool|great|nice|bye|goodbye|"
    r"good\s+(?:morning|afternoon|evening|night)|hmm+|yes|no|sure|lol)\b"
    r"|\b(?:weather|joke|poem|song|music|timer|alarm|pizza|coffee|tea|flight|email|news|"
    r"your\s+name|are\s+you|how\s+are|who\s+(?:are|made|built)|what\s+time|what\s+can\s+you)\b"
    r"|^(?:please\s+)?(?:bring|fetch|make|cook|open|turn\s+(?:on|off)|play|call|write|order|book|sing|tell|"
    r"wash|clean|fold|buy|send|remind|set|search|google|find|show\s+me|dance|pour|fill|serve|hand\s+me|pass\s+me|"
    r"give\s+me)\b",
    re.IGNORECASE,
)



def looks_like_chitchat(text: str) -> bool:
    return bool(_CHITCHAT.search(text.strip()))


def is_out_of_scope(text: str, top_score: float, has_direction_words: bool, floor: float = DEFAULT_FLOOR) -> bool:
    """True when the line is not a motion correction (see the module docstring)."""
    if has_direction_words:
        return False
    return top_score < floor or looks_like_chitchat(text)


def capabilities_question(pack, object_names: Iterable[str]) -> str:
    """What the assistant says instead of moving: what this task pack can do, with this
    scene's objects and two example phrases (so the feeding task talks about bites)."""
    names = list(object_names)
    listed = f" (the {', the '.join(names[:4])})" if names else ""
    what = list(dict.fromkeys(
        (t.description or t.id.replace("_", " ")).replace("{obj}", "an object") for t in pack.templates
    ))
    examples = list(pack.examples) or [t.phrases[0] for t in pack.templates[:1]]
    if not names:
        examples = [e for e in examples if "{obj}" not in e] or examples
    tries = " or ".join(repr(fill_object(e, names[0]) if names else e) for e in examples[:2])
    return f"I can change how the arm moves: {', '.join(what)}{listed if any('an object' in w for w in what) else ''}. Try {tries}."
