"""Words for the arm's reach ("overextending", "tuck it in", "less far out"), read as the depth they mean (scope11).

Why: the robot's base stands behind the path, so how far the arm reaches out is the depth: reaching
too far is forward, to be brought back. People say it with words of the arm's body that neither the
direction lexicon nor the embedding reads: "less far out please, its overextending", "keep it more
tucked in by the base", "tuck it in a little", "pull the arm in towards itself" were refused as no
motion correction, and "less far out over the table" went DOWN. `robot_frame` reads places by the
robot ("toward the base") and reaching or stretching *out*; this reader adds the reach said as an
over-reach, a tuck, a pull "in" with no thing after it, and "less far out". Said as "further back"
or "too far forward", both readers read them.

Never when "in" goes on to a thing ("pull it in closer to the cup", "bring it in to the bowl": a
distance to that thing), no tuck, pull or hang in a line that names a scene object ("it loops out past
the bowl, bring it in closer", "its miles off the cup, tuck it in" are closer to it), no hang out to a
side ("why is it hanging out so far to the right"), and never in a scene with an object named like the
robot or its base.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from extract_chat.language.patterns import sub_saying
from extract_chat.language.polarity import named_objects

_NO_THING_AFTER = (r"(?!\s+(?:to|towards?|toward|by(?!\s+(?:the\s+|its\s+)?(?:base|robot|body)\b)|at|on|near|next|beside|over|under|the|that|this|(?:closer|nearer)\s+(?:to|the)|"
                   r"(?:a|an)\s+(?!(?:bit|little|touch|tad|smidge|notch|wee|fraction|hair|tiny)\b))\b)")
""""in" that goes on to no thing: "pull it in", "tuck it in a bit", "tucked in by the base" (not "pull it in to
the bowl")."""
_RULES: tuple[tuple[re.Pattern, str], ...] = (
    # "its overextending", "it overreaches", "stop overextending the arm", "the arm is over-stretched"
    (re.compile(r"\b(?:over[-\s]?(?:extend|reach|stretch)(?P<ing>ing)?(?:es|s|ed)?)\b(?:\s+(?:the\s+arm|itself|it))?", re.I),
     "{ing}too far forward"),
    # "less far out", "not so far out", "not as far out"
    (re.compile(r"\b(?:less|not\s+(?:so|as|that|too))\s+far\s+out\b", re.I), "further back"),
    # "it's too tucked in", "so tucked in": the reach too short
    (re.compile(r"\b(?:too|so)\s+(?:much\s+)?tucked\s+in\b" + _NO_THING_AFTER, re.I), "too far back"),
    # "keep it more tucked in", "tuck it in a little", "tucked in by the base"
    (re.compile(r"\b(?:more\s+)?(?:tuck|tucks|tucked|tucking)\s+(?:it\s+|the\s+arm\s+|itself\s+)?in\b" + _NO_THING_AFTER, re.I),
     "further back"),
    # "pull it in", "draw the arm in", "reel it back in", "bring it in nearer" (no thing after)
    (re.compile(r"\b(?P<verb>pull|pulls|pulled|draw|draws|drew|reel|reels|bring|brings|fold|folds)\s+(?P<what>it|the\s+arm|that)"
                r"\s+(?:back\s+)?in(?:\s+(?:closer|nearer)(?!\s+(?:to|the|towards?)\b))?(?:\s+(?:towards?|to)\s+itself)?\b"
                + _NO_THING_AFTER, re.I), "{verb} {what} further back"),
    # "it hangs out too far", "it sticks way out": the reach too long
    (re.compile(r"\b(?:hangs?|hanging|sticks?|sticking|juts?|jutting|pokes?|poking)\s+(?:(?:way|too\s+far|so\s+far)\s+out|"
                r"out\s+(?:too|so|way)\s+far)\b(?!\s+(?:to|towards?|from|of|past|over|beside|on|at|by|round|around|left|"
                r"right|sideways|there)\b)" + _NO_THING_AFTER, re.I), "goes too far forward"),
)


def read_reach_talk(text: str, names: Sequence[str]) -> tuple[str, str | None]:
    """(the line with the arm's reach said as back / forward, a note) or (text, None)."""
    low = text.lower()
    if not any(w in low for w in ("over", "far out", "tuck", " in", "out")):
        return text, None
    if any("robot" in n.lower() or "base" in n.lower() for n in names):
        return text, None  # a scene object of that name: the words may be about it
    said: list[str] = []
    out = text
    # "it loops out past the bowl, bring it in closer", "its miles off the bowl, tuck it in": with a thing
    # named, the tuck, the pull or the hang may be toward it; only the over-reach and "less far out" are read
    rules = _RULES if not named_objects(text, names) else _RULES[:2]
    for pattern, plain in rules:
        out = sub_saying(pattern, out, lambda m, plain=plain: plain.format(
            **{k: ("going " if k == "ing" else v) if v else "" for k, v in m.groupdict().items()}), said)
    if not said:
        return text, None
    return out, "read the arm's reach as the depth (its base is behind the path): " + ", ".join(said)
