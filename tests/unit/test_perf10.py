"""perf10: the cheap checks that skip building a pattern of a scene's names change no result.

Why: a LaTTe run (`correct --each`) meets new object names on nearly every sample, so every reader
that builds a pattern per scene's names (`patterns.compiled` caches by the pattern text) compiled
it again per line: most of the time round 9's readers added (`correct --each` fell from 269 to
176 samples/s). Each such reader now first searches a pattern compiled once at import: the part of
its scene pattern before (or after) the names, or a literal word every match holds. A line without
it cannot match the scene pattern, so the reader returns at once, before any compile.

The tests hold that claim: with every check replaced by one that always passes (the code as it was),
every reader gives the same result on every tuning line and on fresh lines written here (in no data
file), in scenes of the tuning data's names and of names of no data file. The fresh lines are ones
the readers do rewrite, so the checks are seen to let their class through. Decisions were also
compared before and after on the 16 language tuning files and 3,000 generated LaTTe samples
(identical); these tests keep the checks honest when a reader's pattern is edited later.
"""

from __future__ import annotations

import re

import pytest

from extract_chat.language import (
    local_speed,
    near_talk,
    object_parts,
    room_talk,
    typos,
    unsupported,
)
from tests.conftest import line_scene, module_strings, tuning_utterances

CHECKS = [
    (object_parts, "_ANY_PART"),
    (near_talk, "_CLOSENESS_HEAD"),
    (near_talk, "_GRAZING_HEAD"),
    (room_talk, "_THING_FAR_TAIL"),
    (room_talk, "_EASE_OFF_WORDS"),
    (room_talk, "_DETOUR_HEAD"),
    (room_talk, "_TOOL_FAR_HEAD"),
    (local_speed, "_STRETCH_HEAD"),
    (local_speed, "_MANNER_HEAD"),
    (unsupported, "_KIND_BEFORE_AT_END"),
    (unsupported, "_WORD_AFTER_HERE"),
    (unsupported, "_PART_OF_HEAD"),
]
"""Every cheap check before a scene pattern (module, name): each is a compiled pattern."""
_ALWAYS = re.compile("")
"""Matches every text at every position: the check as if it were not there."""

FRESH_NAMES = ("samovar", "bird cage", "ukulele")
VARIANT_NAMES = ("pill organiser", "colour chart", "grey mug", "centre table", "tyre")
NAME_SETS = (
    ("cup", "bowl", "water jug", "apple"),
    ("bowl", "mouth"),
    ("vase", "flower pot", "coffee mug", "stock pot", "plant", "laptop", "glass jar", "sugar bowl", "tea pot",
     "left shoe", "hen-of-the-woods", "o'brien's hat", "table lamp", "red box"),
    FRESH_NAMES,
    VARIANT_NAMES,
)
"""The scenes' names: the demo and feeding scenes, names of the tuning data's inline scenes and other
tests, and names of no data file."""

FRESH = [
    # (reader, line): each is rewritten in the scene of `FRESH_NAMES`
    ("object_parts", "careful, it keeps brushing the samovar spout"),
    ("object_parts", "too near the lid of the samovar"),
    ("near_talk", "it goes dangerously close to the samovar"),
    ("near_talk", "the arm always gets really near the bird cage and i hate it"),
    ("near_talk", "it's basically skimming the bird cage"),
    ("room_talk", "honestly the ukulele is a long way from the arm"),
    ("room_talk", "the path loops a country mile around the ukulele"),
    ("room_talk", "the gripper hovers a fair way off the ukulele"),
    ("room_talk", "ease off the samovar a bit"),
    ("local_speed", "way too slow getting to the bird cage"),
    ("local_speed", "it always zooms right up to the ukulele"),
    ("kind", "go slower past the tea samovar"),
    ("kind", "keep away from the ukulele case, please"),
    ("parts_of", "it clips the handle of the samovar"),
]


def _readers(text: str, names: tuple[str, ...]) -> dict:
    """What each reader with a check makes of the line (raw and normalised, as callers pass both)."""
    low = unsupported.normalise(text)
    out = {}
    for key, line in (("raw", text), ("low", low)):
        out[f"object_parts/{key}"] = object_parts.read_object_parts(line, names)
        out[f"near_talk/{key}"] = near_talk.read_near_talk(line, names)
        out[f"room_talk/{key}"] = room_talk.read_room_talk(line, names)
        out[f"local_speed/{key}"] = local_speed.read_speed_stretch(line, names)
    out["kind"] = unsupported.kind_modified_names(text, names)
    out["parts_of"] = unsupported._without_parts(low, names)
    return out


def _lines() -> list[str]:
    return sorted(tuning_utterances() | {line for _, line in FRESH})


def test_every_check_is_a_compiled_pattern_of_its_module():
    for module, name in CHECKS:
        assert isinstance(getattr(module, name), re.Pattern), (module.__name__, name)


def test_the_checks_change_no_reader_result_on_any_tuning_or_fresh_line(monkeypatch):
    lines = _lines()
    assert len(lines) > 5000
    fast = {(line, names): _readers(line, names) for line in lines for names in NAME_SETS}
    for module, name in CHECKS:
        monkeypatch.setattr(module, name, _ALWAYS)
    skipped = 0
    for (line, names), got in fast.items():
        plain = _readers(line, names)
        assert got == plain, (line, names, {k: (got[k], plain[k]) for k in got if got[k] != plain[k]})
        skipped += 1
    assert skipped == len(lines) * len(NAME_SETS)


@pytest.mark.parametrize("reader, line", FRESH)
def test_a_fresh_line_of_each_class_is_still_read(reader, line):
    got = _readers(line, FRESH_NAMES)
    if reader == "kind":
        assert got["kind"], line
    elif reader == "parts_of":
        assert got["parts_of"] != unsupported.normalise(line), line
    else:
        assert got[f"{reader}/raw"][1] is not None, (line, got[f"{reader}/raw"])


def test_lines_without_the_words_skip_the_scene_patterns():
    """The point of the checks: a plain LaTTe-like line builds no pattern of its scene's names."""
    from extract_chat.language import patterns

    names = ("zither", "pogo stick", "abacus")  # a new scene: nothing of it is cached
    before = patterns.compiled.cache_info().misses
    for line in ("go closer to the zither", "stay away from the abacus", "pass left of the pogo stick",
                 "go faster near the zither", "keep a bit further from the abacus"):
        _readers(line, names)
    assert patterns.compiled.cache_info().misses == before


@pytest.mark.parametrize("line, expected", [
    ("it goes dangerously close to the samovar", ["obj_distance_increase:samovar"]),
    ("the path loops a country mile around the ukulele", ["obj_distance_decrease:ukulele"]),
    ("way too slow getting to the bird cage", ["obj_speed_increase:bird cage"]),
])
def test_fresh_lines_decide_through_the_matcher(matcher, line, expected):
    scene = line_scene((("samovar", (0.0, 0.1, 0.05)), ("bird cage", (0.15, -0.05, 0.04)), ("ukulele", (-0.15, 0.0, 0.04))))
    result = matcher.match(line, scene)
    assert not result.needs_clarification and [f.feature.id for f in result.features] == expected, result.explain()


def test_fresh_lines_are_in_no_data_file():
    said = tuning_utterances()
    ours = module_strings(__file__)
    fresh = {line.lower() for _, line in FRESH} | {line.lower() for line in VARIANT_LINES}
    assert fresh <= ours
    assert not fresh & said


VARIANT_LINES = [
    "nudge it away from the pill organizer a touch",
    "go slower past the Color Chart",
    "can it swing wide of the gray mug",
    "a little higher over the center table please",
]
"""Fresh lines with the other spelling of a scene name (`VARIANT_NAMES`): each is written as the scene
spells it."""


def _plain_variants(text: str, names: tuple[str, ...]):
    """`typos._spelling_variants` as it was: the scene's pattern applied to every line."""
    pattern, meant = typos._variants_of(names)
    if pattern is None:
        return text, []
    fixes = []

    def one(m):
        fixes.append(typos.Correction(m.group(0), meant[m.group(0).lower()]))
        return meant[m.group(0).lower()]

    return pattern.sub(one, text), fixes


def test_spelling_variants_skip_only_lines_without_a_variant():
    for line in [*_lines(), *VARIANT_LINES, "NUDGE IT FROM THE PILL ORGANIZER", "the colour chart, not the color chart"]:
        for names in NAME_SETS:
            assert typos._spelling_variants(line, names) == _plain_variants(line, names), (line, names)


@pytest.mark.parametrize("line", VARIANT_LINES)
def test_a_fresh_variant_spelling_is_still_written_as_the_scene_spells_it(line):
    fixed, fixes = typos._spelling_variants(line, VARIANT_NAMES)
    assert fixes and fixed != line, line
