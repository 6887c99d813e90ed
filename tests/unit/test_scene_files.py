"""Scene files: three formats auto-detected, written back in kind; bad files are exit 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from extract_chat.errors import SceneError
from extract_chat.formats.scene_files import (
    load_scene,
    load_scenes,
    native_dict,
    scene_from_dict,
    scene_to_dict,
    write_scene,
)
from extract_chat.scene import LATTE_FRAME, name_key

ROOT = Path(__file__).resolve().parents[2]


def _traj(n=40):
    t = np.linspace(-0.3, 0.3, n)
    return np.column_stack([t, t * 0.5, np.zeros(n), np.full(n, 0.1)]).round(4).tolist()


GEN = {"input_traj": _traj(), "output_traj": _traj(), "text": "go to the left",
       "obj_names": ["jeweler's loupe", "Irish water spaniel"], "obj_poses": [[0.1, 0.1, 0.0], [-0.2, 0.1, 0.1]],
       "change_type": "cartesian", "locality_factor": 0.5}
SAMPLE = {"trajectory": _traj(), "objects": [{"name": "water jug", "x": 0.1, "y": -0.2, "z": 0.05}],
          "instruction": "drive very further away from the water jug", "constraints": ""}


def test_demo_scene_loads_in_the_xarm_frame():
    scene = load_scene(ROOT / "scenes" / "demo.json")
    assert scene.robot == "xarm6" and scene.units == "m"
    assert scene.frame.direction("right").tolist() == [0, -1, 0]
    assert {o.name for o in scene.objects} == {"cup", "bowl", "water jug", "apple"}


def test_generator_format_in_jsonl_and_numbered_dict(tmp_path):
    (tmp_path / "a.jsonl").write_text(json.dumps(GEN) + "\n" + json.dumps(GEN) + "\n")
    (tmp_path / "b.json").write_text(json.dumps({"0": GEN, "1": GEN}))
    for name in ("a.jsonl", "b.json"):
        scenes = load_scenes(tmp_path / name)
        assert len(scenes) == 2 and scenes[0].frame == LATTE_FRAME
        assert scenes[0].source_format == "latte-generator"
        assert scenes[0].objects[0].name == "jeweler's loupe"
        assert scenes[0].trajectory.speed is not None
    with pytest.raises(SceneError, match="--index must be 0..1"):
        load_scene(tmp_path / "a.jsonl", index=5)


def test_write_back_keeps_the_format_and_columns(tmp_path):
    scene = scene_from_dict(GEN)
    moved = scene.trajectory.with_positions(scene.trajectory.positions + 0.01)
    out = scene_to_dict(scene, moved)
    assert set(out) == set(GEN) and len(out["output_traj"][0]) == 4
    assert out["input_traj"] == GEN["input_traj"]
    sample = scene_from_dict(SAMPLE)
    write_scene(sample, tmp_path / "s.json", moved)
    back = json.loads((tmp_path / "s.json").read_text())
    assert set(back) == set(SAMPLE) and back["trajectory"][0][0] == pytest.approx(-0.29)


def test_names_match_case_insensitively_and_ignore_articles():
    scene = scene_from_dict(SAMPLE)
    assert scene.find_object("The Water Jug") is scene.objects[0]
    assert name_key("a  Cup") == "cup"


def test_repeated_names_get_numbered_ids_in_file_order_and_unique_names_keep_theirs():
    """Was: duplicate names rejected. Names may repeat now (issue 20); LaTTe files carry no
    ids, so the two cups are cup#1, cup#2 in file order, and the jug keeps its name."""
    doc = dict(SAMPLE, objects=[{"name": "cup", "x": 0, "y": 0, "z": 0}, {"name": "water jug", "x": 0, "y": 1, "z": 0},
                                {"name": "Cup", "x": 1, "y": 0, "z": 0}])
    scene = scene_from_dict(doc)
    assert [o.ref for o in scene.objects] == ["cup#1", "water jug", "Cup#2"]
    assert [o.label for o in scene.objects] == ["the cup on the left", "the water jug", "the Cup on the right"]
    assert scene.find_object("cup") is None  # which cup is the resolver's decision, never the first
    assert scene.find_object("cup#1") is scene.objects[0]


def test_a_file_id_names_a_repeated_object_and_a_clash_is_rejected():
    """The duplicate check's intent, kept where it still means something: two objects
    may not share an id (their features would share an id)."""
    cups = [{"name": "cup", "id": "red_cup", "color": "red", "position": [0, 0, 0]},
            {"name": "cup", "id": "blue_cup", "color": "blue", "position": [1, 0, 0]}]
    native = {"format": "extract-chat-scene/1", "trajectory": {"positions": [[0, 0, 0], [1, 0, 0]]}, "objects": cups}
    scene = scene_from_dict(native)
    assert [o.ref for o in scene.objects] == ["red_cup", "blue_cup"]
    assert scene.objects[0].label == "the red cup"
    back = scene_from_dict(native_dict(scene))
    assert [(o.ref, o.color) for o in back.objects] == [("red_cup", "red"), ("blue_cup", "blue")]
    with pytest.raises(SceneError, match="two objects have the id 'red_cup'"):
        scene_from_dict({**native, "objects": [cups[0], {**cups[1], "id": "red_cup"}]})
    with pytest.raises(SceneError, match="objects\\[0\\].color must be non-empty text"):
        scene_from_dict({**native, "objects": [{**cups[0], "color": 3}, cups[1]]})


def test_an_object_named_table_becomes_the_support_surface():
    doc = dict(SAMPLE, objects=[*SAMPLE["objects"], {"name": "the table", "x": 0, "y": 0, "z": -0.1}])
    scene = scene_from_dict(doc)
    assert [o.name for o in scene.objects] == ["water jug"] and scene.table_z == pytest.approx(-0.1)


@pytest.mark.parametrize(
    "doc, message",
    [
        ({**SAMPLE, "trajectory": [[0, 0, float("nan"), 0]] * 40}, "not finite"),
        ({**SAMPLE, "trajectory": [[0, 0, 0, 0]]}, "at least 2 waypoints"),
        ({**SAMPLE, "trajectory": [[0, 0], [0, 1]]}, "columns"),
        ({"foo": 1}, "unknown scene format"),
    ],
)
def test_bad_scenes(doc, message):
    with pytest.raises(SceneError, match=message):
        scene_from_dict(doc)


def _cli(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "extract_chat", *args], capture_output=True, text=True,
                          cwd=ROOT, input=stdin, timeout=120)


@pytest.mark.parametrize(
    "args, message",
    [
        (["correct", "/nonexistent/scene.json", "go up"], "does not exist"),
        (["match", "--scene", "{bad}", "go up"], "does not exist"),
        (["match", "   "], "empty"),
        (["match", "x" * 10_000], "10000 characters"),
        (["correct", "tests/data/not_json.json", "go up"], "not valid JSON"),
        (["match", "--task", "cooking", "go up"], "unknown task 'cooking'"),
        (["frobnicate"], "unknown command 'frobnicate'"),
        (["--scene", "/nonexistent/scene.json"], "does not exist"),  # the TUI fails before it starts
        (["chat", "--robot", "r2d2"], "unknown robot 'r2d2'"),
        (["replay", "sessions/examples/demo.mcap", "--rematch", "--threshold", "1.5"], "between 0 and 1"),
    ],
)
def test_cli_bad_input_is_one_line_and_exit_2(tmp_path, args, message):
    (ROOT / "tests" / "data").mkdir(exist_ok=True)
    (ROOT / "tests" / "data" / "not_json.json").write_text("{ this is not json\n")
    proc = _cli(*args)
    assert proc.returncode == 2, proc.stderr
    assert message in proc.stderr
    assert "Traceback" not in proc.stderr and len(proc.stderr.strip().splitlines()) == 1


def test_cli_nan_coordinates_are_exit_2(tmp_path):
    bad = dict(SAMPLE, objects=[{"name": "cup", "x": float("inf"), "y": 0, "z": 0}])
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    proc = _cli("correct", str(path), "go up")
    assert proc.returncode == 2 and "not finite" in proc.stderr
