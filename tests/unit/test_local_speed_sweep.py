"""The speed asked near one object, in the ways people say the place: always that object's speed, that way.

Why: round 19 swept fifteen speed requests and complaints ("slower", "ease off", "it's too fast", "it dawdles") x twelve
ways of saying the place ("near", "by", "round", "next to", "as it passes", "over") x four objects, said before or after
the place. On main "speed up next to the cup" asked (read as "up next", a time), "speed up as it passes the cup" and
"speed up over the cup" were refused as speed profiles, "as it passes the jug, slower" slowed the whole motion (the water
jug said by its head only), "round the jug, faster" asked, and "it dawdles" was no speed word of a place. The sweep
stays as a test over the real model: any line that does not change exactly that object's speed, that way, fails it.
"""

from __future__ import annotations

import itertools

ASKS = (("slower", -1), ("slow down", -1), ("ease off", -1), ("take it easy", -1), ("faster", 1), ("speed up", 1),
        ("go quicker", 1), ("hurry", 1), ("it's too fast", -1), ("way too quick", -1), ("it's too slow", 1),
        ("it crawls", 1), ("it's rushing", -1), ("it dawdles", 1))
PLACES = ("near the {o}", "by the {o}", "around the {o}", "past the {o}", "when passing the {o}", "as it passes the {o}",
          "going past the {o}", "next to the {o}", "close to the {o}", "round the {o}", "at the {o}", "over the {o}")
OBJECTS = (("cup", "cup"), ("bowl", "bowl"), ("jug", "water jug"), ("apple", "apple"))
TAILS = ("", " please", ", cheers")


def _lines() -> list[tuple[str, str]]:
    out = []
    for (ask, way), place, (said, name), tail in itertools.product(ASKS, PLACES, OBJECTS, TAILS):
        expected = f"obj_speed_{'increase' if way > 0 else 'decrease'}:{name}"
        out.append((f"{ask} {place.format(o=said)}{tail}", expected))
        if not tail:
            out.append((f"{place.format(o=said)}, {ask}", expected))
    return out


def test_the_speed_near_an_object_is_that_objects_whatever_the_place_words(matcher, demo):
    lines = _lines()
    results = matcher.match_many([line for line, _ in lines], demo)
    wrong = [(line, None if r.needs_clarification else [f.feature.id for f in r.features])
             for (line, expected), r in zip(lines, results, strict=True)
             if r.needs_clarification or [f.feature.id for f in r.features] != [expected]]
    assert not wrong, wrong[:20]
