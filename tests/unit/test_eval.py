"""`extract-chat eval`: the runner's judges on constructed cases, and whole runs with the
real model on a few dozen generated samples."""

from __future__ import annotations

import json

import numpy as np
import pytest

from extract_chat.deformation.cartesian import DEFAULT_SHIFT
from extract_chat.deformation.profiles import start_ramp
from extract_chat.errors import UserInputError
from extract_chat.evaluation import generator, runner
from extract_chat.formats.scene_files import scene_from_dict
from extract_chat.scene import SceneObject

GROUP_KEYS = {"n", "accuracy", "match_accuracy", "clarification_rate", "dtw"}


@pytest.fixture(scope="module")
def samples() -> list[dict]:
    return [generator.sample_to_json(s) for s in generator.generate_samples(36, seed=5)]


@pytest.fixture(scope="module")
def scenes(samples):
    return [scene_from_dict(s, name=f"t#{i}") for i, s in enumerate(samples)]


@pytest.fixture(scope="module")
def matcher(real_encoder, manipulation_pack):
    from extract_chat.language.matcher import Matcher

    return Matcher(runner.DedupingEncoder(real_encoder), manipulation_pack)


@pytest.fixture(scope="module")
def report(scenes, matcher):
    return runner.evaluate(scenes, matcher)


def _rows(n=40, seed=0) -> np.ndarray:
    return generator.random_trajectory(np.random.default_rng(seed))


# --- the judges on constructed cases -------------------------------------------------


def test_shift_up_is_correct_for_up_and_wrong_for_down():
    inp = _rows()
    out = inp.copy()
    out[:, 2] += DEFAULT_SHIFT * start_ramp(len(inp))
    up, down = np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])
    w = runner.sweep_weights(np.stack([inp, inp]), np.stack([out, out]), np.stack([up, down]))
    assert w[0] == pytest.approx(1.0)  # our own deformation at w = 1 is found exactly
    assert w[1] == pytest.approx(-1.0)  # judged along down: a negative weight, wrong


def test_unchanged_output_gets_weight_zero_which_is_wrong():
    inp = _rows(seed=1)
    w = runner.sweep_weights(inp[None], inp[None], np.array([[1.0, 0.0, 0.0]]))
    assert w[0] == 0.0


def test_closer_and_further_by_construction():
    inp = _rows(seed=2)
    obj = SceneObject("cup", inp[20, :3] + np.array([0.05, 0.0, 0.0]))
    away = inp.copy()
    away[:, :3] += 0.05 * (inp[:, :3] - obj.position) / np.linalg.norm(inp[:, :3] - obj.position, axis=1)[:, None]
    towards = inp.copy()
    towards[:, :3] -= 0.02 * (inp[:, :3] - obj.position) / np.linalg.norm(inp[:, :3] - obj.position, axis=1)[:, None]
    further = runner.Intent("dist", ("obj_distance_increase:cup",), 1.0, obj=obj)
    closer = runner.Intent("dist", ("obj_distance_decrease:cup",), -1.0, obj=obj)
    assert runner.judge_change(further, inp, away)
    assert not runner.judge_change(closer, inp, away)
    assert runner.judge_change(closer, inp, towards)
    assert not runner.judge_change(further, inp, inp)  # no change is wrong


def test_local_speed_change_is_judged_near_the_object():
    inp = _rows(seed=3)
    obj = SceneObject("cup", inp[30, :3])
    out = inp.copy()
    out[25:36, 3] -= 0.1  # slower near the object only
    out[:10, 3] += 0.3  # and much faster far from it
    slower_near = runner.Intent("speed", ("obj_speed_decrease:cup",), -1.0, obj=obj)
    assert runner.judge_change(slower_near, inp, out)


def test_intent_from_text_follows_the_generator_grammar(scenes):
    scene = scenes[0]
    name = scene.objects[0].name
    assert runner.intent_from_text(f"drive very further away from the {name}", scene) == (
        "dist", (f"obj_distance_increase:{name}",))
    assert runner.intent_from_text(f"keep a smaller distance from the {name.upper()}", scene) == (
        "dist", (f"obj_distance_decrease:{name}",))
    assert runner.intent_from_text("stay on the upper part", scene) == ("cartesian", ("z_cart_increase",))
    assert runner.intent_from_text("go down", scene) == ("cartesian", ("z_cart_decrease",))
    assert runner.intent_from_text(f"walk a bit slower nearby the {name}", scene) == (
        "speed", (f"obj_speed_decrease:{name}",))
    assert runner.intent_from_text("increase the speed", scene) == ("speed", ("speed_increase",))
    assert runner.intent_from_text("do a little dance", scene) is None


def test_derived_sample_without_labels_gets_its_intent_from_the_text(manipulation_pack):
    doc = {"trajectory": _rows(seed=4).tolist(),
           "objects": [{"name": "Water Jug", "x": 0.1, "y": -0.2, "z": 0.05}],
           "instruction": "drive very further away from the water jug", "constraints": ""}
    intent = runner.intent_of(scene_from_dict(doc), manipulation_pack)
    assert intent.change_type == "dist" and intent.sign == 1.0 and intent.source == "grammar"
    assert intent.obj.name == "Water Jug"


def test_cartesian_intent_direction_is_the_frames_world_vector(samples, manipulation_pack):
    doc = dict(samples[0], text="go to the left", change_type="cartesian", expected_features=["y_cart_decrease"])
    intent = runner.intent_of(scene_from_dict(doc), manipulation_pack)
    np.testing.assert_allclose(intent.direction, [-1.0, 0.0, 0.0])  # left is -x in LaTTe


# --- whole runs with the real model --------------------------------------------------


def test_summary_has_every_group_and_sane_numbers(report):
    summary = report.summary()
    assert set(summary) == {"overall", "paper_overall", "novel", "dist", "cartesian", "speed"}
    for group in summary.values():
        assert GROUP_KEYS <= set(group)
    overall = summary["overall"]
    assert overall["n"] == 36
    assert sum(summary[t]["n"] for t in ("dist", "cartesian", "speed")) == 36
    assert summary["paper_overall"]["n"] == summary["dist"]["n"] + summary["cartesian"]["n"]
    assert 0.8 <= overall["accuracy"] <= 1.0
    assert 0.8 <= overall["match_accuracy"] <= 1.0
    assert 0.0 <= overall["clarification_rate"] <= 0.2
    assert 0.0 < overall["dtw"] < overall["dtw_input"]  # closer to the truth than doing nothing


def test_novel_excludes_texts_that_are_template_phrases(report, scenes, manipulation_pack):
    for row, scene in zip(report.rows, scenes, strict=True):
        copy = runner.is_template_text(scene, manipulation_pack)
        assert row.novel is (not copy)
    texts = {r.utterance.lower() for r in report.rows if not r.novel}
    assert texts <= {p.lower() for s in scenes for p in runner.scene_phrases(s, manipulation_pack)}


def test_our_cartesian_output_is_closer_to_the_truth_than_a_wrong_axis(report):
    cart = [r for r in report.rows if r.change_type == "cartesian" and not r.asked]
    assert cart
    for r in cart:
        assert r.dtw < r.dtw_wrong_axis, r.utterance


def test_a_sample_that_needs_clarification_is_not_correct(samples, matcher):
    doc = dict(samples[0], text="purple monkey dishwasher")
    [row] = runner.evaluate([scene_from_dict(doc)], matcher).rows
    assert row.asked and row.correct is False and row.matched is False
    summary = runner.summarise([row])
    assert summary["clarification_rate"] == 1.0 and summary["accuracy"] == 0.0


def test_worst_lists_wrong_samples_first(report):
    worst = report.worst(5)
    assert all(r.correct is not True for r in worst)


# --- the command, in-process ---------------------------------------------------------


def test_eval_command_prints_the_json_structure(tmp_path, samples, capsys, real_encoder):
    from extract_chat.cli import main

    path = tmp_path / "few.jsonl"
    path.write_text("".join(json.dumps(s) + "\n" for s in samples[:12]))
    assert main(["eval", str(path), "--json", "--limit", "10"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) == {"overall", "paper_overall", "novel", "dist", "cartesian", "speed"}
    assert out["overall"]["n"] == 10
    assert GROUP_KEYS <= set(out["dist"])


def test_eval_command_on_a_folder_of_derived_samples_prints_a_table(tmp_path, capsys, real_encoder):
    from extract_chat.cli import main

    for i, text in enumerate(["go to the left", "stay on the top"]):
        doc = {"trajectory": _rows(seed=10 + i).tolist(),
               "objects": [{"name": "cup", "x": 0.0, "y": 0.0, "z": 0.0}],
               "instruction": text, "constraints": ""}
        (tmp_path / f"s{i}.json").write_text(json.dumps(doc))
    assert main(["eval", str(tmp_path)]) == 0
    table = capsys.readouterr().out
    assert "cartesian" in table and "overall" in table


def test_eval_command_scores_a_dev_set_file_per_group(tmp_path, capsys, real_encoder):
    from extract_chat.cli import main

    lines = [
        {"scene": {"objects": [{"name": "cup", "position": [0.4, 0.0, 0.05]}]}, "utterance": "raise it",
         "expect": ["z_cart_increase"], "group": "paraphrase", "split": "report"},
        {"scene": {"objects": [{"name": "cup", "position": [0.4, 0.0, 0.05]}]}, "utterance": "sing me a song",
         "expect": "clarify", "group": "out_of_scope", "split": "report", "out_of_scope": True},
    ]
    path = tmp_path / "dev.jsonl"
    path.write_text("".join(json.dumps(x) + "\n" for x in lines))
    assert main(["eval", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out["groups"]) == {"paraphrase", "out_of_scope"}


def test_missing_dataset_is_a_user_error(tmp_path):
    with pytest.raises(UserInputError):
        runner.load_dataset(tmp_path / "nope.jsonl")
    with pytest.raises(UserInputError):
        runner.load_dataset(tmp_path)  # an empty folder
