"""Shared fixtures: scenes built in code, the real model once per session."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")


@pytest.fixture(scope="session")
def real_encoder():
    """The real all-MiniLM-L6-v2 (loaded once for the whole run)."""
    from extract_chat.language.encoder import default_encoder

    return default_encoder()


@pytest.fixture(scope="session")
def manipulation_pack():
    from extract_chat.features.templates import load_pack

    return load_pack("manipulation", overlay=False)


def line_scene(objects=(("cup", (0.0, 0.1, 0.05)),), n=40, units="m", source_format="native"):
    """A straight 40-waypoint path along +x at z = 0.2 with the given objects."""
    from extract_chat.scene import Frame, Scene, SceneObject, Trajectory

    x = np.linspace(-0.3, 0.3, n)
    positions = np.column_stack([x, np.zeros(n), np.full(n, 0.2)])
    return Scene(
        objects=tuple(SceneObject(name, np.array(pos, float)) for name, pos in objects),
        trajectory=Trajectory(positions),
        frame=Frame(),
        table_z=0.0,
        units=units,
        source_format=source_format,
    )


def record_demo_session(tmp, encoder, lines, *, clock=None):
    """Record `lines` as a headless session on the demo scene (no robot) into
    `tmp/sessions/session.mcap`, with a private copy of the templates and user folder.

    Returns (live session, mcap path, templates folder)."""
    import shutil
    from pathlib import Path

    from extract_chat.dialogue.factory import build_session
    from extract_chat.recording.bridge import attach_recorder

    root = Path(__file__).resolve().parents[1]
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CONFIG_HOME", str(tmp / "config"))
        templates = tmp / "templates"
        shutil.copytree(root / "templates", templates)
        session = build_session(root / "scenes" / "demo.json", templates_dir=templates, robot="none", encoder=encoder)
        path = tmp / "sessions" / "session.mcap"
        path.parent.mkdir(parents=True, exist_ok=True)
        recorder = attach_recorder(session, path, **({"clock": clock} if clock else {}))
        for line in lines:
            session.handle(line)
        recorder.close()
    return session, path, templates


KITCHEN = (("cup", (0.0, 0.1, 0.05)), ("bowl", (0.1, -0.05, 0.04)), ("water jug", (0.2, 0.0, 0.1)), ("apple", (-0.1, 0.0, 0.04)))
"""The kitchen table the matcher tests share (a module may define its own `kitchen`)."""


@pytest.fixture(scope="module")
def matcher(real_encoder, manipulation_pack):
    """The matcher on the real model and the shipped manipulation pack, once per module."""
    from extract_chat.language.matcher import Matcher

    return Matcher(real_encoder, manipulation_pack)


@pytest.fixture(scope="module")
def demo():
    """The bundled demo scene (one per test module, as the language tests' own copies had it)."""
    from extract_chat.formats.scene_files import load_scene

    return load_scene(Path(__file__).resolve().parents[1] / "scenes" / "demo.json")


@pytest.fixture(scope="module")
def feeding():
    """The bundled feeding scene (one per test module)."""
    from extract_chat.formats.scene_files import load_scene

    return load_scene(Path(__file__).resolve().parents[1] / "scenes" / "feeding.json")


@pytest.fixture(scope="module")
def kitchen():
    return line_scene(KITCHEN)


def ids(result):
    """The ids of the features a match result acts on, in order; where it asked only because the learned reader read
    the line otherwise than the rules (round 22: `rules_reading_before_the_gate`), the ids the rules read, so a test of
    a reading still checks that reading (the gate's own behaviour is tested in test_round22, its cost measured on the
    blind sets)."""
    before = rules_reading_before_the_gate(result)
    return before if before is not None else [f.feature.id for f in result.features]


def moves_nothing(result):
    """The result asks or refuses and acts on nothing (the safety lanes' must-not check)."""
    assert result.needs_clarification and not result.features, result.explain()




def rules_reading_before_the_gate(result) -> list[str] | None:
    """Where the learned reader, sure of itself, disagreed with the rules' one change and the assistant asked instead
    (round 22): the ids the rules would have applied (the offer, or the first of the two ways asked about); else None."""
    from extract_chat.language.second_reading import (
        NOTE_PREFIX,  # the note `Matcher._reader_disagrees` writes
    )

    if not result.needs_clarification or not any(n.startswith(f"{NOTE_PREFIX} the rules read") for n in result.notes):
        return None
    return [f.feature.id for f in result.offer] if result.offer else list(result.options[:1])


def acts(result, expected):
    """The result acts, on exactly `expected` (feature ids in order), or the rules read exactly `expected` and the
    assistant asked because the learned reader read the line otherwise (`rules_reading_before_the_gate`): a line the
    rules read right is still checked to be read right; the gate's cost is counted on the blind sets instead."""
    if (before := rules_reading_before_the_gate(result)) is not None:
        assert before == expected, result.explain()
        return
    assert not result.needs_clarification and ids(result) == expected, result.explain()


def judged(result, expected):
    """`moves_nothing` when `expected` is None, else `acts`."""
    if expected is None:
        moves_nothing(result)
    else:
        acts(result, expected)


def sweep_verdict(lines, results):
    """(the lines acted on otherwise than expected, with what they did; how many asked) of a sweep over `lines`
    ((line, expected feature id) pairs) and their results: the sweep tests' one verdict."""
    wrong, asked = [], 0
    for (line, expected), result in zip(lines, results, strict=True):
        got = [] if result.needs_clarification else [f.feature.id for f in result.features]
        if not got:
            asked += 1
        elif got != [expected]:
            wrong.append((line, got))
    return wrong, asked


def check_line(matcher, scene, line, expected):
    """`line` matched on `scene`: acts on exactly `expected` (feature ids), or, when `expected`
    is None, asks or refuses and moves nothing (the lanes' one check of a line, `judged`)."""
    judged(matcher.match(line, scene), expected)



@pytest.fixture
def new_session(tmp_path, monkeypatch, real_encoder):
    """`new_session(scene="demo.json", robot="none")`: a dialogue session on a bundled scene
    with the real model, over a fresh copy of the templates (learned phrases stay in tmp)."""
    import shutil
    from pathlib import Path

    from extract_chat.dialogue.factory import build_session

    root = Path(__file__).resolve().parents[1]
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    templates = tmp_path / "templates"
    shutil.copytree(root / "templates", templates)

    def make(scene: str | Path = "demo.json", robot: str = "none"):
        """`scene`: a bundled scene's file name, or a path."""
        path = Path(scene) if Path(scene).is_absolute() else root / "scenes" / scene
        return build_session(path, templates_dir=templates, robot=robot, encoder=real_encoder)

    return make


@pytest.fixture
def demo_session(tmp_path, monkeypatch, real_encoder):
    """A chat session on the demo scene with a private copy of the shipped templates
    (learned phrases go to the copy, never to the repository)."""
    import shutil
    from pathlib import Path

    from extract_chat.dialogue.factory import build_session

    root = Path(__file__).resolve().parents[1]
    monkeypatch.setenv("XDG_CONFIG_HOME", str(tmp_path / "config"))
    shutil.copytree(root / "templates", tmp_path / "templates")
    return build_session(root / "scenes" / "demo.json", templates_dir=tmp_path / "templates", robot="none",
                         encoder=real_encoder)


def tuning_utterances() -> set[str]:
    """Every utterance and dialogue turn of the tuning data (extract_chat/data/*.jsonl), lower case:
    for the checks that a test's fresh wordings are in no data file."""
    import json
    from pathlib import Path

    said = set()
    for path in (Path(__file__).resolve().parents[1] / "extract_chat" / "data").glob("*.jsonl"):
        for row in path.read_text(encoding="utf-8").splitlines():
            if row.strip():
                record = json.loads(row)
                said.update(t["say"].lower() for t in record.get("turns", ()))
                if "utterance" in record:
                    said.add(record["utterance"].lower())
    return said


def module_strings(path) -> set[str]:
    """The string constants of a test module, lower case."""
    import ast
    from pathlib import Path

    tree = ast.parse(Path(path).read_text(encoding="utf-8"))
    return {n.value.lower() for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}


def amount_case(line: str, group: str, scenes: dict):
    """One amounts case from a test table row "utterance | expect | amounts | context | scene":
    expect is feature ids joined by commas, or "ask" / "refuse"; amounts are "kind:value[:who]"
    joined by commas (who: a direction for a shift, else an object); context turns are joined by
    ";;"; scene is a key of `scenes` ("demo" when left out)."""
    from extract_chat.evaluation.amounts import Amount, AmountCase, _bind_speed_objects

    utterance, expect, amounts, context, scene = ([p.strip() for p in line.split("|")] + ["", "", "", ""])[:5]
    parsed = []
    for a in filter(None, amounts.split(",")):
        kind, value, *who = a.split(":")
        who = who[0] if who else None
        parsed.append(Amount(kind, float(value), direction=who if kind == "shift" else None,
                             object=None if kind == "shift" else who))
    want = expect if expect in ("ask", "refuse") else tuple(expect.split(","))
    return AmountCase(scenes[scene or "demo"], utterance, want, _bind_speed_objects(want, parsed), group, "tune",
                      context=tuple(c.strip() for c in context.split(";;") if c.strip()))


def judged_amount(case, session_for):
    """The amounts judge on `case`: a feature list must be honoured, capped or refused with the
    reason; "ask" / "refuse" must move nothing (asked, refused, out of scope)."""
    from extract_chat.evaluation.amounts import judge_case

    result = judge_case(case, session_for)
    fine = ("honoured", "capped", "refused") if isinstance(case.expect, tuple) else ("asked", "refused", "out_of_scope")
    assert result.outcome in fine, (result.outcome, result.detail, result.got, result.measured, result.reply)
