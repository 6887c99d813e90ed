"""Which of several same-named objects a person means: "the left cup", "the red one", "it".

Why a resolver apart from the embedding: two cups give two features with identical
phrases ("Stay away from cup"), an exact tie the embedding cannot break, so the
embedding picks the template and the object's *name* and this module picks the
*instance*, from words it reads exactly:

- spatial words in the person's frame ("the left cup", "the cup at the back", "the front
  one", "the higher one") and superlatives ("the leftmost"): `instances.most`;
- relations to another object ("the cup next to the bowl", "the cup nearest the jug"):
  the one nearest that object;
- attributes from the scene file ("the red cup", "the big one", words of a description);
- "it" / "that one": the object of the last turn that had one, when the chosen feature
  needs an object (the matcher decides that; "lift it higher" stays the arm).

Words that fit several objects never pick one: the resolver returns the candidates and
the matcher asks. The referring words are also taken out of the line the embedding and
the direction words see, so "stay away from the left cup" is not read as "go left".
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from extract_chat.instances import SIZE_WORDS as _SIZE_WORDS
from extract_chat.instances import bare_name, lead, middle, most, size_class, telling_description
from extract_chat.language.patterns import compiled
from extract_chat.scene import Scene, SceneObject, name_key

_DIRECTION_WORDS = {
    "left": "left", "left-hand": "left", "leftmost": "left", "lefthand": "left",
    "right": "right", "right-hand": "right", "rightmost": "right", "righthand": "right",
    "front": "front", "frontmost": "front", "forward": "front", "foremost": "front",
    "back": "back", "rear": "back", "backmost": "back", "hindmost": "back", "rearmost": "back",
    "higher": "up", "highest": "up", "upper": "up", "top": "up", "topmost": "up", "uppermost": "up", "high": "up",
    "lower": "down", "lowest": "down", "bottom": "down", "low": "down", "bottommost": "down",
    "middle": "middle", "centre": "middle", "center": "middle", "central": "middle",
}
_COLOURS = frozenset({"red", "blue", "green", "white", "black", "yellow", "orange", "purple", "pink", "grey",
                      "gray", "brown", "silver", "gold", "clear", "transparent", "beige", "cyan", "violet"})
_RELATION = re.compile(r"\b(?:next\s+to|near(?:est)?(?:\s+to)?|closest\s+to|close\s+to|nearer\s+to|closer\s+to|"
                       r"by|beside|besides|alongside|beside)\b")
_PRONOUN = re.compile(r"\b(?:it|its|that\s+one|this\s+one|the\s+same\s+one)\b")
_FILLER = frozenset({"the", "a", "an", "one", "ones", "on", "at", "in", "to", "of", "side", "very", "most",
                     "furthest", "farthest", "further", "that", "is", "which", "from", "and", "bit", "more",
                     "hand", "end", "part", "towards", "toward", "please", "now", "then"})
_DET = r"(?:the|that|this)"
_PLACE_AFTER = (r"(?:on|at|in|to|towards)\s+the\s+(?:very\s+|far\s+)?"
                r"(?:left|right|front|back|rear|middle|centre|center|top|bottom)(?:[\s-]+(?:hand\s+)?(?:side|end))?")
_MOST_AFTER = r"(?:furthest|farthest|most)\s+(?:to\s+(?:the\s+)?)?(?:left|right|front|back|forward)"
_RELATION_AFTER = (r"(?:that\s+is\s+|which\s+is\s+)?(?:next\s+to|near(?:est)?(?:\s+to)?|closest\s+to|close\s+to|"
                   r"nearer\s+to|by|beside|alongside)\s+(?:the\s+)?")


@dataclass(frozen=True)
class Reference:
    """What one line says about which object it means (read before matching)."""

    text: str
    """The line for the embedding and the direction words: referring words taken out."""
    said: str | None = None
    """The referring expression as said ("the left cup"), or None."""
    key: str | None = None
    """The name key of the same-named group it picks from (None: no such group named)."""
    chosen: str | None = None
    """The id it resolves to, when exactly one object fits."""
    candidates: tuple[str, ...] = ()
    """Ids that still fit when several do (the matcher asks among them)."""
    pronoun: bool = False
    """The line says "it" or "that one"."""
    explanation: str | None = None
    """Why ("'the left cup' = cup#1, 30 cm left of cup#2"), or why not."""


@dataclass(frozen=True)
class _Cues:
    directions: tuple[str, ...] = ()
    colours: tuple[str, ...] = ()
    sizes: tuple[str, ...] = ()
    words: tuple[str, ...] = ()
    near: tuple[SceneObject, ...] = ()
    near_name: str | None = None

    def __bool__(self) -> bool:
        return bool(self.directions or self.colours or self.sizes or self.words or self.near)


def _names_alternatives(scene: Scene, heads: bool = False) -> str:
    names = {bare_name(o.name).lower() for o in scene.objects}
    if heads:  # "the jug" for the water jug
        names |= {n.split()[-1] for n in names}
    alts = [r"[\s-]+".join(re.escape(w) for w in n.split()) + r"s?" for n in sorted(names, key=len, reverse=True)]
    return "|".join(alts)


def _np_pattern(scene: Scene) -> re.Pattern:
    return _compiled(_names_alternatives(scene), _names_alternatives(scene, heads=True))


@functools.lru_cache(maxsize=256)
def _compiled(names: str, landmarks: str) -> re.Pattern:
    """A noun phrase: determiner, up to three modifiers, a scene name or "one", and an
    optional trailing place ("on the left", "furthest to the left") or relation to a
    scene object ("next to the bowl", "nearest the jug"); nothing else after the noun."""
    word = r"(?!(?:the|a|an|that|this)\b)[a-z][a-z'-]*"
    one = r"one(?!\s+(?:more|time|step|bit|last|another)\b)|ones"
    post = rf"{_PLACE_AFTER}|{_MOST_AFTER}|{_RELATION_AFTER}(?:{landmarks})\b"
    return re.compile(
        rf"\b{_DET}\s+(?P<pre>(?:{word}\s+){{0,3}}?)(?P<noun>{names}|{one})\b"
        rf"(?P<post>\s+(?:{post}))?"
    )


def _group(scene: Scene, noun: str) -> list[SceneObject]:
    key = name_key(re.sub(r"[\s-]+", " ", noun))
    group = [o for o in scene.objects if o.key == key]
    if not group and key.endswith("s"):
        group = [o for o in scene.objects if o.key == key[:-1]]
    return group


def _repeated_key(scene: Scene, noun: str) -> str | None:
    group = _group(scene, noun) if noun not in ("one", "ones") else []
    return group[0].key if len(group) > 1 else None


def _other_object(scene: Scene, text: str, exclude_key: str | None) -> tuple[list[SceneObject], str | None]:
    """The objects named in `text` other than the group itself (whole name, or its head noun)."""
    for obj in sorted(scene.objects, key=lambda o: -len(o.key)):
        if obj.key == exclude_key:
            continue
        words = bare_name(obj.name).lower().split()
        if compiled(r"\b" + r"[\s-]+".join(map(re.escape, words)) + r"s?\b").search(text) or (
            len(words) > 1 and compiled(rf"\b{re.escape(words[-1])}\b").search(text)
        ):
            return [o for o in scene.objects if o.key == obj.key], bare_name(obj.name)
    return [], None


def _cues(words_text: str, scene: Scene, group_key: str | None, pool: Sequence[SceneObject]) -> _Cues:
    """The referring words in a noun phrase's modifiers."""
    text = words_text.lower()
    near: list[SceneObject] = []
    near_name = None
    rel = _RELATION.search(text)
    if rel:
        near, near_name = _other_object(scene, text[rel.end():], group_key)
        if near:
            text = text[:rel.start()]
    tokens = re.findall(r"[a-z][a-z'-]*", text)
    directions = tuple(dict.fromkeys(_DIRECTION_WORDS[t] for t in tokens if t in _DIRECTION_WORDS))
    known_colours = {(o.color or "").lower() for o in pool} | _COLOURS
    colours = tuple(t for t in tokens if t in known_colours)
    sizes = tuple(size_class(t) for t in tokens if size_class(t))
    names = {w for o in scene.objects for w in bare_name(o.name).lower().split()}
    described = {w for o in pool for w in re.findall(r"[a-z][a-z'-]*", (o.description or "").lower())}
    words = tuple(t for t in tokens if t in described and t not in _FILLER and t not in names
                  and t not in _DIRECTION_WORDS and t not in known_colours and not size_class(t))
    return _Cues(directions, colours, sizes, words, tuple(near), near_name)


def _length(value: float, units: str) -> str:
    return f"{100 * value:.0f} cm" if units == "m" else f"{value:.2f} {units}"


_DIRECTION_SAID = {"left": "left of", "right": "right of", "front": "in front of", "back": "behind",
                   "up": "higher than", "down": "lower than"}


def _narrow(pool: list[SceneObject], cues: _Cues, scene: Scene) -> tuple[list[SceneObject], list[str]]:
    """Keep the objects every cue fits; the reasons, for the explanation."""
    why: list[str] = []
    for colour in cues.colours:
        pool = [o for o in pool if (o.color or "").lower() == colour]
        why.append(f"colour {colour}")
    for size in cues.sizes:
        if any(o.size for o in pool):
            pool = [o for o in pool if size_class(o.size) == size]
        elif len(pool) > 1 and size in ("big", "small"):
            radii = np.array([o.size_radius_m for o in pool])
            pick = radii.max() if size == "big" else radii.min()
            pool = [o for o, r in zip(pool, radii, strict=True) if abs(r - pick) <= 0.2 * pick]
        why.append(f"size {size}")
    for word in cues.words:
        pool = [o for o in pool if word in (o.description or "").lower()]
        why.append(f"described as {word!r}")
    if cues.near and len(pool) > 1:
        dist = np.array([min(float(np.linalg.norm(o.position - n.position)) for n in cues.near) for o in pool])
        order = np.argsort(dist)
        close = [pool[i] for i in order if dist[i] - dist[order[0]] < max(0.02, 0.2 * dist[order[0]])]
        if len(close) == 1:
            others = ", ".join(f"{pool[i].ref}: {_length(dist[i], scene.units)}" for i in order[1:])
            why.append(f"{_length(dist[order[0]], scene.units)} from the {cues.near_name} ({others})")
        pool = close
    for direction in cues.directions:
        if len(pool) <= 1:
            break
        if direction == "middle":
            mid = middle(pool, scene.frame)
            pool = [mid] if mid is not None else pool
            if mid is not None:
                why.append("between the others")
            continue
        before = list(pool)
        pool = most(pool, scene.frame, direction)
        if len(pool) == 1:
            runner = max((o for o in before if o is not pool[0]),
                         key=lambda o: lead([o, pool[0]], scene.frame, direction, o))
            gap = lead(before, scene.frame, direction, pool[0])
            why.append(f"{_length(gap, scene.units)} {_DIRECTION_SAID[direction]} {runner.ref}")
    return pool, why


def read_reference(text: str, scene: Scene) -> Reference:
    """Read the referring expression of a line (see the module docstring)."""
    lowered = text.lower()
    pronoun = bool(_PRONOUN.search(lowered))
    repeated = [o for o in scene.objects if len(scene.same_named(o)) > 1]
    if not repeated:  # one of each: nothing to resolve, the line is matched as before
        return Reference(text, pronoun=pronoun)
    matches = list(_np_pattern(scene).finditer(lowered))
    named_groups = [k for m in matches if (k := _repeated_key(scene, m.group("noun"))) is not None]
    if len(named_groups) > len(set(named_groups)):
        key = named_groups[0]
        ids = tuple(o.ref for o in scene.objects if o.key == key)
        return Reference(text, None, key, None, ids, pronoun,
                         f"the line names a {key} {named_groups.count(key)} times; one {key} per line, please")
    for m in matches:
        noun = m.group("noun")
        is_one = noun in ("one", "ones")
        # "the red one": among the objects that have a twin ("one" never means the only jug)
        group = repeated if is_one else _group(scene, noun)
        if not is_one and len(group) < 2:
            continue
        modifiers = f"{m.group('pre')} {m.group('post') or ''}"
        cues = _cues(modifiers, scene, None if is_one else group[0].key, group)
        if is_one and not cues:
            continue
        said = text[m.start():m.end()].strip()
        pool, why = _narrow(group, cues, scene) if cues else (group, [])
        if is_one and pool and len({o.key for o in pool}) == 1 and len(pool) < len(group):
            group = scene.same_named(pool[0])
        key = group[0].key if len({o.key for o in group}) == 1 else None
        name = bare_name(group[0].name) if key else None
        cleaned = text if name is None else text[:m.start()] + f"the {name}" + text[m.end():]
        if len(pool) == 1 and key is not None:
            return Reference(cleaned, said, key, pool[0].ref, (), pronoun,
                             f"{said!r} = {pool[0].ref}" + (f", {'; '.join(why)}" if why else ""))
        if key is None:
            continue
        fits = pool or group
        explanation = (f"{said!r} fits {', '.join(o.ref for o in fits)}" if pool
                       else f"no {name} fits {said!r}")
        return Reference(cleaned, said, key, None, tuple(o.ref for o in fits), pronoun, explanation)
    return Reference(text, pronoun=pronoun)


def read_instance_answer(text: str, options: Sequence[SceneObject], scene: Scene) -> tuple[SceneObject | None, str]:
    """Read the answer to "which cup?" against the offered objects only: their number, or
    words that fit exactly one ("the left one", "red", "the one by the bowl").

    Returns (the object or None, why); the offered objects win over any other reading
    ("right" is the cup on the right here, not "yes")."""
    from extract_chat.language.answers import answer_word, option_number

    word = answer_word(text)
    number = option_number(word, len(options))
    if number is not None:
        return options[number - 1], f"option {number} = {options[number - 1].ref}"
    pool = list(options)
    cues = _cues(word, scene, options[0].key if options else None, pool)
    if not cues:
        return None, "no words that tell them apart"
    fits, why = _narrow(pool, cues, scene)
    if len(fits) == 1:
        return fits[0], f"{text.strip()!r} = {fits[0].ref}" + (f", {'; '.join(why)}" if why else "")
    return None, f"{text.strip()!r} fits {len(fits)} of them"


def answer_fits(text: str, options: Sequence[SceneObject], scene: Scene) -> list[SceneObject] | None:
    """The offered objects an answer's referring words fit (None: the answer has none,
    so it is not about which object: a number, "no", or a new correction)."""
    from extract_chat.language.answers import answer_word

    pool = list(options)
    cues = _cues(answer_word(text), scene, options[0].key if options else None, pool)
    return _narrow(pool, cues, scene)[0] if cues else None


def describe_options(objects: Sequence[SceneObject], scene: Scene) -> list[str]:
    """Each candidate by its most telling description among the candidates themselves
    ("the cup on the left" of two, even when it is "the second cup from the left" of four)."""
    return [telling_description(o, objects, scene.frame) if len(objects) > 1 else o.readable for o in objects]


_PLACE = (r"(?:on|at|in|to|towards)\s+the\s+(?:very\s+)?(?:far\s+)?"
          r"(?:left|right|front|back|rear|middle|centre|center|top|bottom)(?:[\s-]+(?:hand\s+)?(?:side|end))?")
_NEXT_TO = r"(?:next\s+to|nearest(?:\s+to)?|closest\s+to|near|by|beside)\s+the\s+[a-z][a-z'-]*(?:\s+[a-z][a-z'-]*)?"
_MOST = r"(?:furthest|farthest)\s+(?:to\s+the\s+)?(?:left|right|front|back)"


def without_instance_words(text: str, obj: SceneObject) -> str:
    """The line without the words that pick one instance ("stay away from the left cup"
    -> "stay away from the cup"), so learning stores "stay away from the {obj}", never
    "the left {obj}": a template phrase must fit every cup, not the one on the left."""
    name = r"[\s-]+".join(map(re.escape, bare_name(obj.name).lower().split()))
    own = {w.lower() for w in (obj.color, obj.size) if w}
    cue = sorted({*_DIRECTION_WORDS, *_COLOURS, *_SIZE_WORDS, *own}, key=len, reverse=True)
    pre = r"(?:(?:" + "|".join(map(re.escape, cue)) + r")[\s,]+){1,3}"
    out = re.sub(rf"\b({_DET})\s+{pre}(?=(?:{name})\b)", r"\1 ", text, flags=re.IGNORECASE)
    out = re.sub(rf"\b((?:{name})s?)\s+(?:that\s+is\s+|which\s+is\s+)?(?:{_PLACE}|{_NEXT_TO}|{_MOST})",
                 r"\1", out, flags=re.IGNORECASE)
    return " ".join(out.split())


_LANDMARK_PRONOUN = re.compile(
    r"\b(?P<prep>near|from|to|around|by|beside|past|of|towards|toward|at|close\s+to|next\s+to)\s+"
    r"(?P<pronoun>it|that\s+one|this\s+one|the\s+same\s+one)\b(?!\s+(?:way|much|bit|far|fast|close))"
)


def read_pronoun(text: str, scene: Scene, last: str | None) -> Reference | None:
    """"it" after a preposition ("slow down near it", "further from that one") is a
    landmark: the object of the last turn, written by name for the embedding. "it" as
    what moves ("lift it higher") is the arm and stays as said. None: no such "it"."""
    if last is None:
        return None
    obj = scene.find_object(last)
    if obj is None:
        return None
    m = _LANDMARK_PRONOUN.search(text.lower())
    if m is None:
        return None
    start, end = m.span("pronoun")
    cleaned = text[:start] + f"the {bare_name(obj.name)}" + text[end:]
    said = text[start:end]
    return Reference(cleaned, said, obj.key, obj.ref, (), True,
                     f"{said!r} = {obj.ref} ({obj.readable}), the object of the last turn")
