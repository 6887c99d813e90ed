"""`extract-chat eval`: the sample grammar, and whole runs with the real model on a few
dozen generated samples, including the runs that must fail: a mirrored ground truth and
a ground truth of no change (the judge itself: tests/unit/test_judge.py)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from extract_chat.errors import UserInputError
from extract_chat.evaluation import generator, grammar, loading, runner
from extract_chat.evaluation.report import summarise
from extract_chat.formats.scene_files import scene_from_dict

GROUP_KEYS = {"n", "accuracy", "match_accuracy", "clarification_rate", "dtw"}


@pytest.fixture(scope="module")
def samples() -> list[dict]:
    return [generator.sample_to_json(s) for s in generator.generate_samples(36, seed=5)]


@pytest.fixture(scope="module")
def scenes(samples):
    return [scene_from_dict(s, name=f"t#{i}") for i, s in enumerate(samples)]


@pytest.fixture(scope="module")
def report(scenes, matcher):
    return runner.evaluate(scenes, matcher)


def _rows(n=40, seed=0) -> np.ndarray:
    return generator.random_trajectory(np.random.default_rng(seed))


# --- the sample grammar (feature-matching side only) ---------------------------------


def test_intent_from_text_follows_the_generator_grammar(scenes):
    scene = scenes[0]
    name = scene.objects[0].name
    assert grammar.intent_from_text(f"drive very further away from the {name}", scene) == (
        "dist", (f"obj_distance_increase:{name}",))
    assert grammar.intent_from_text(f"keep a smaller distance from the {name.upper()}", scene) == (
        "dist", (f"obj_distance_decrease:{name}",))
    assert grammar.intent_from_text("stay on the upper part", scene) == ("cartesian", ("z_cart_increase",))
    assert grammar.intent_from_text("go down", scene) == ("cartesian", ("z_cart_decrease",))
    assert grammar.intent_from_text(f"walk a bit slower nearby the {name}", scene) == (
        "speed", (f"obj_speed_decrease:{name}",))
    assert grammar.intent_from_text("increase the speed", scene) == ("speed", ("speed_increase",))
    assert grammar.intent_from_text("do a little dance", scene) is None


def test_derived_sample_without_labels_gets_its_intent_from_the_text():
    doc = {"trajectory": _rows(seed=4).tolist(),
           "objects": [{"name": "Water Jug", "x": 0.1, "y": -0.2, "z": 0.05}],
           "instruction": "drive very further away from the water jug", "constraints": ""}
    intent = grammar.intent_of(scene_from_dict(doc))
    assert intent == grammar.Intent("dist", ("obj_distance_increase:Water Jug",), "grammar")


def test_a_derived_sample_has_no_ground_truth_so_it_is_counted_not_judged(matcher):
    doc = {"trajectory": _rows(seed=4).tolist(),
           "objects": [{"name": "cup", "x": 0.1, "y": -0.2, "z": 0.05}],
           "instruction": "go to the left", "constraints": ""}
    [row] = runner.evaluate([scene_from_dict(doc)], matcher).rows
    assert row.correct is None and row.unjudged == "no ground truth (no output_traj)"
    assert row.matched is True and row.change_type == "cartesian"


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
        copy = grammar.is_template_text(scene, manipulation_pack)
        assert row.novel is (not copy)
    texts = {r.utterance.lower() for r in report.rows if not r.novel}
    assert texts <= {p.lower() for s in scenes for p in grammar.scene_phrases(s, manipulation_pack)}


def test_our_cartesian_output_is_closer_to_the_truth_than_a_wrong_axis(report):
    cart = [r for r in report.rows if r.change_type == "cartesian" and not r.asked]
    assert cart
    for r in cart:
        assert r.dtw < r.dtw_wrong_axis, r.utterance


def test_a_sample_that_needs_clarification_is_not_correct(samples, matcher):
    cartesian = next(s for s in samples if s["change_type"] == "cartesian")
    doc = dict(cartesian, text="purple monkey dishwasher")
    [row] = runner.evaluate([scene_from_dict(doc)], matcher).rows
    assert row.asked and row.correct is False and row.matched is False
    summary = summarise([row])
    assert summary["clarification_rate"] == 1.0 and summary["accuracy"] == 0.0


def test_worst_lists_wrong_samples_first(report):
    worst = report.worst(5)
    assert all(r.correct is not True for r in worst)


# --- runs that must fail: the judge reads the ground truth ------------------------------


def _with_output(sample: dict, output) -> dict:
    return dict(sample, output_traj=np.asarray(output).tolist())


def test_a_mirrored_ground_truth_collapses_the_accuracy(tmp_path, samples, capsys, real_encoder):
    """out' = 2 * in - out asks for the opposite change: what was right is now wrong."""
    from extract_chat.cli import main

    mirrored = [_with_output(s, 2 * np.asarray(s["input_traj"]) - np.asarray(s["output_traj"])) for s in samples]
    accuracy = {}
    for name, docs in (("real", samples), ("mirrored", mirrored)):
        path = tmp_path / f"{name}.jsonl"
        path.write_text("".join(json.dumps(d) + "\n" for d in docs))
        assert main(["eval", str(path), "--json"]) == 0
        accuracy[name] = json.loads(capsys.readouterr().out)
    real, mirror = accuracy["real"]["overall"], accuracy["mirrored"]["overall"]
    assert real["accuracy"] >= 0.8
    assert mirror["n_judged"] == real["n_judged"] > 0.8 * real["n"]
    assert mirror["accuracy"] < 0.3 * real["accuracy"]
    for change_type in ("dist", "cartesian", "speed"):
        assert accuracy["mirrored"][change_type]["accuracy"] < 0.3 * accuracy["real"][change_type]["accuracy"]


def test_a_ground_truth_of_no_change_counts_no_sample_as_right(samples, matcher):
    unchanged = [scene_from_dict(_with_output(s, s["input_traj"]), name=f"u#{i}") for i, s in enumerate(samples)]
    result = runner.evaluate(unchanged, matcher)
    assert not any(r.correct for r in result.rows)
    assert all(r.unjudged == "ground truth shows no change" for r in result.rows)
    assert result.summary()["overall"]["accuracy"] is None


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


def test_a_sample_with_a_broken_ground_truth_fails_with_exit_2(tmp_path, samples, capsys, real_encoder):
    from extract_chat.cli import main

    path = tmp_path / "broken.jsonl"
    path.write_text(json.dumps(dict(samples[0], output_traj=samples[0]["output_traj"][:5])) + "\n")
    assert main(["eval", str(path)]) == 2
    err = capsys.readouterr().err
    assert "output_traj has shape" in err and "Traceback" not in err


def test_missing_dataset_is_a_user_error(tmp_path):
    with pytest.raises(UserInputError):
        loading.load_dataset(tmp_path / "nope.jsonl")
    with pytest.raises(UserInputError):
        loading.load_dataset(tmp_path)  # an empty folder


def test_a_chunk_repeating_texts_encodes_each_once():
    """The evaluation encodes a chunk's utterances in one `encode_query` call and relies on
    `CachedEncoder` to encode each distinct text once (the runner's own de-duplicating
    wrapper was redundant and is gone): the model sees the distinct texts, rows in order."""
    from extract_chat.language.encoder import CachedEncoder, HashingEncoder

    seen: list[list[str]] = []

    class Counting(HashingEncoder):
        def encode(self, texts):
            seen.append(list(texts))
            return super().encode(texts)

    encoder = CachedEncoder(Counting(), persist=False)
    texts = ["go up", "go left", "go up", "go up", "slower"]
    vectors = encoder.encode_query(texts)
    assert seen == [["go up", "go left", "slower"]]
    expected = HashingEncoder().encode(texts)
    assert np.allclose(vectors, expected)
