""""What can you do?": a person asking what the assistant understands gets the answer.

The matcher reads such a line as a question about the scene and refuses it ("That's not
something I can do to the motion"), which is the wrong first reply for a new user. Only
whole lines that ask about the assistant itself are caught here ("help me move it left"
is a correction and goes to the matcher)."""

from __future__ import annotations

import re

from extract_chat.features.model import fill_object

_FILLER = r"(?:(?:so|ok|okay|um|hm+|hey|hi|hello|sorry|please)[\s,]+)*"
_TAIL = r"(?:[\s,]+(?:here|then|again|exactly|please|for me|with (?:this|it|you|the arm|the robot)))*"
_ASKS = re.compile(
    rf"^{_FILLER}(?:"
    r"what(?: else| exactly| all)? (?:can|could|do|should|may) (?:you|i|we) (?:do|say|ask|change|try|type|tell you)"
    r"|what do you (?:do|understand|know|support|accept)"
    r"|what are (?:my|the|your) (?:options|choices|commands)"
    r"|what (?:commands|words|phrases|corrections|things) (?:can i (?:use|say|type)|do you (?:understand|know|accept)"
    r"|are there|work|can you do)"
    r"|how (?:do|does|can|should) (?:i|this|it|you|one) (?:use (?:this|it|you)|work|start|begin)"
    r"|how do i (?:talk to|use|correct) (?:you|this|it|the arm|the robot)"
    r"|help(?: me)?|i need help|(?:i'm|im|i am) (?:lost|confused|stuck)"
    r"|what is this|what does this (?:do|thing do)|who are you|what are you"
    rf"){_TAIL}[\s?!.]*$",
    re.IGNORECASE,
)


def asks_what_it_can_do(text: str) -> bool:
    """True when the whole line asks what the assistant can do or how to use it."""
    return bool(_ASKS.match(" ".join(text.split())))


AMOUNT_EXAMPLES = (("z_cart_decrease", "'5 cm lower'"), ("speed_increase", "'twice as fast'"),
                   ("obj_distance_increase", "'at least 20 cm from the {obj}'"))
"""An amount example per feature; each is offered only when the task pack has the feature
(the feeding pack has no heights or distances to objects)."""

UNITLESS_EXAMPLES = {"z_cart_decrease": "'0.1 lower'", "obj_distance_increase": "'at least 0.2 from the {obj}'"}
"""The same on a scene in normalised units (LaTTe files), where '5 cm' is refused: there
lengths are plain numbers. Speed factors read the same in any units."""


def capability_answer(capabilities: str, template_ids, object_names=(), units: str = "m") -> str:
    """The reply: the pack's own list (`language.scope.capabilities_question`), then the
    amounts this pack takes (in the scene's `units`: never an example the scene refuses)
    and the follow-ups."""
    ids, names = set(template_ids), list(object_names)
    examples = [(t, e if units == "m" else UNITLESS_EXAMPLES.get(t, e)) for t, e in AMOUNT_EXAMPLES]
    amounts = [e.replace("{obj}", names[0]) for t, e in examples
               if t in ids and ("{obj}" not in e or names)]
    said = f" Amounts work too ({', '.join(amounts)})," if amounts else ""
    return f"{capabilities}{said} and so do follow-ups ('more', 'the other way', 'undo'). /help lists the commands."


DEFAULT_EXAMPLES = ("stay further away from the cup", "go a bit lower")
"""The manipulation pack's, for the demo scene: what is said before any session exists."""


def example_lines(pack, object_names=()) -> tuple[str, ...]:
    """Two lines this task pack and scene take (the pack's `examples`, with the scene's
    first object): the feeding chat was told to try 'go a bit lower' and 'stay further away
    from the cup' in /help, the help screen and the prompt, and there is no cup and no
    height to change there. A pack without examples gets the demo's."""
    names = list(object_names)
    examples = [e for e in pack.examples if names or "{obj}" not in e]
    return tuple(fill_object(e, names[0]) if names else e for e in examples[:2]) or DEFAULT_EXAMPLES
