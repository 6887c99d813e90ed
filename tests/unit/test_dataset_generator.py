"""The LaTTe-style generator and its independent ground truth."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest

from extract_chat.cli import main
from extract_chat.errors import UserInputError
from extract_chat.evaluation import generator, groundtruth
from extract_chat.scene import SUPPORT_SURFACE_NAMES, name_key

AXES = {
    "right": (0, 1.0),
    "left": (0, -1.0),
    "front": (1, 1.0),
    "back": (1, -1.0),
    "up": (2, 1.0),
    "down": (2, -1.0),
}


@pytest.fixture(scope="module")
def paths() -> np.ndarray:
    """50 generator trajectories (50, 40, 4), seed 7."""
    rng = np.random.default_rng(7)
    return np.stack([generator.random_trajectory(rng) for _ in range(50)])


@pytest.fixture(scope="module")
def samples() -> list[dict]:
    return list(generator.generate_samples(300, seed=11))


def _closest(xyz: np.ndarray, obj: np.ndarray) -> np.ndarray:
    return np.linalg.norm(xyz[..., :3] - obj[:, None, :], axis=2).min(axis=1)


# --- ground truth ------------------------------------------------------------------


@pytest.mark.parametrize("direction", list(AXES))
def test_cartesian_shifts_along_its_axis_by_the_documented_amount(paths, direction):
    axis, sign = AXES[direction]
    vector = np.zeros(3)
    vector[axis] = sign
    out = groundtruth.cartesian_ground_truth(paths, vector)
    moved = out[..., :3] - paths[..., :3]
    along = moved[..., axis] * sign
    shift = along.mean(axis=1)
    assert 0.052 <= shift.mean() <= 0.077
    assert shift.min() > 0.04
    others = [k for k in range(3) if k != axis]
    assert np.abs(moved[..., others]).mean() < 0.002
    np.testing.assert_array_equal(out[:, 0], paths[:, 0])
    np.testing.assert_array_equal(out[..., 3], paths[..., 3])


def test_cartesian_shift_is_flat_from_about_the_fifth_waypoint(paths):
    out = groundtruth.cartesian_ground_truth(paths, (0.0, 0.0, 1.0))
    along = out[..., 2] - paths[..., 2]
    reached = np.argmax(along >= 0.95 * along[:, -1:], axis=1)
    assert np.median(reached) <= 6
    assert np.all(along[:, 10:] > 0.8 * along[:, -1:])


def test_no_external_force_leaves_the_path_unchanged(paths):
    xyz = paths[:5, :, :3]
    out = groundtruth.relax(xyz, np.zeros((5, 3)), np.zeros((5, 3)), np.zeros(5), np.ones(5))
    np.testing.assert_allclose(out, xyz, atol=1e-6)


@pytest.mark.parametrize(
    "w, low, high", [(0.7, 0.035, 0.055), (1.0, 0.052, 0.076), (1.5, 0.078, 0.11)]
)
def test_dist_changes_the_closest_distance_by_the_documented_amount(paths, w, low, high):
    rng = np.random.default_rng(3)
    n = len(paths)
    obj = rng.uniform(-0.3, 0.3, (n, 3))
    locality = rng.uniform(0.3, 0.9, n)
    sign = rng.choice((-1.0, 1.0), n)
    change = _closest(groundtruth.distance_ground_truth(paths, obj, sign, w, locality), obj)
    change -= _closest(paths, obj)
    assert low <= np.abs(change).mean() <= high


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_dist_moves_further_or_closer_as_labelled(paths, sign):
    rng = np.random.default_rng(4)
    n = len(paths)
    obj = rng.uniform(-0.3, 0.3, (n, 3))
    locality = np.full(n, 0.8)
    before = _closest(paths, obj)
    nearest = np.argmin(np.linalg.norm(paths[..., :3] - obj[:, None], axis=2), axis=1)
    # the first waypoint is fixed and no force acts within 0.05: those cannot change
    movable = (before > 0.06) & (before < 0.7) & (nearest > 0)
    out = groundtruth.distance_ground_truth(paths, obj, sign, 1.0, locality)
    change = _closest(out, obj) - before
    assert movable.sum() >= 30
    assert np.mean(np.sign(change[movable]) == sign) >= 0.95
    np.testing.assert_array_equal(out[:, 0], paths[:, 0])
    np.testing.assert_array_equal(out[..., 3], paths[..., 3])


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_global_speed_change_adds_a_tenth_times_intensity(paths, sign):
    out = groundtruth.speed_ground_truth(paths, sign, 1.5)
    np.testing.assert_allclose(out[..., 3] - paths[..., 3], sign * 0.15)
    np.testing.assert_array_equal(out[..., :3], paths[..., :3])


def test_local_speed_change_acts_only_near_the_object(paths):
    traj = paths[0]
    obj = traj[25, :3] + np.array([0.02, 0.0, 0.0])
    locality = 0.3
    out = groundtruth.speed_ground_truth(traj[None], 1.0, 1.0, obj[None], locality)[0]
    delta = out[:, 3] - traj[:, 3]
    nearest = np.argmin(np.linalg.norm(traj[:, :3] - obj, axis=1))
    from_nearest = np.linalg.norm(traj[:, :3] - traj[nearest, :3], axis=1)
    assert delta[nearest] == pytest.approx(0.1)
    assert np.all(delta[from_nearest >= locality] == 0.0)
    assert np.all(delta <= 0.1 + 1e-12) and np.all(delta >= 0.0)
    np.testing.assert_array_equal(out[:, :3], traj[:, :3])


def test_ground_truth_does_not_import_our_deformations():
    code = (
        "import sys, extract_chat.evaluation.groundtruth, extract_chat.evaluation.generator;"
        "print([m for m in sys.modules if m.startswith('extract_chat.deformation')])"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    )
    assert result.stdout.strip() == "[]"


# --- generator ---------------------------------------------------------------------


def test_same_seed_same_samples_and_prefix_stable():
    first = [generator.sample_to_json(s) for s in generator.generate_samples(30, seed=5)]
    again = [
        generator.sample_to_json(s) for s in generator.generate_samples(30, seed=5, chunk_size=7)
    ]
    prefix = [generator.sample_to_json(s) for s in generator.generate_samples(10, seed=5)]
    other = [generator.sample_to_json(s) for s in generator.generate_samples(10, seed=6)]
    assert first == again
    assert first[:10] == prefix
    assert first[:10] != other


def test_samples_have_the_generator_format(samples):
    keys = {
        "input_traj",
        "output_traj",
        "text",
        "obj_names",
        "obj_poses",
        "change_type",
        "locality_factor",
        "expected_features",
        "intensity",
    }
    for sample in samples:
        row = json.loads(json.dumps(generator.sample_to_json(sample)))
        assert set(row) == keys
        assert np.array(row["input_traj"]).shape == (40, 4)
        assert np.array(row["output_traj"]).shape == (40, 4)
        assert 2 <= len(row["obj_names"]) <= 6
        assert np.array(row["obj_poses"]).shape == (len(row["obj_names"]), 3)
        assert np.all(np.abs(row["obj_poses"]) <= 0.3)
        assert row["change_type"] in ("dist", "cartesian", "speed")
        assert 0.3 <= row["locality_factor"] < 0.9
        assert row["intensity"] in (0.7, 1.0, 1.5)


def test_paths_are_normalised_to_the_largest_axis(samples):
    for sample in samples:
        traj = np.asarray(sample["input_traj"])
        extent = np.ptp(traj[:, :3], axis=0)
        assert extent.max() == pytest.approx(0.6, abs=2e-6)
        assert np.all(traj[:, :3].min(axis=0) == pytest.approx(-0.3, abs=2e-6))
        assert traj[:, 3].min() == pytest.approx(-0.3, abs=2e-6)
        assert traj[:, 3].max() == pytest.approx(0.3, abs=2e-6)


def test_names_in_a_sample_are_unique_case_insensitively(samples):
    for sample in samples:
        keys = [name_key(n) for n in sample["obj_names"]]
        assert len(set(keys)) == len(keys)


def test_name_list_is_imagenet_style():
    names = generator.load_object_names()
    assert len(names) >= 300
    assert len({name_key(n) for n in names}) == len(names)
    assert any("'" in n for n in names) and any("-" in n for n in names)
    assert any(n != n.lower() for n in names) and any(" " in n for n in names)
    assert not [n for n in names if set(name_key(n).split()) & SUPPORT_SURFACE_NAMES]


_DIST = re.compile(
    r"^(?:(?:stay|pass|walk|drive) (?:(a bit|a little|much|a lot|very) )?"
    r"(closer to|further away from)|keep a (smaller|bigger) distance from) the (.+)$"
)
_SPEED = re.compile(
    r"^(?:(?:walk|drive|go) (?:(a bit|a little|much|a lot|very) )?(faster|slower)"
    r"|(increase|reduce) the speed)"
    r"(?: (?:when passing close to|while passing next to|when passing near|nearby"
    r"|in the surrounding of|in the proximity of) the (.+))?$"
)
_CART = {
    "left": "y_cart_decrease",
    "right": "y_cart_increase",
    "front": "x_cart_increase",
    "back": "x_cart_decrease",
    "top": "z_cart_increase",
    "upper part": "z_cart_increase",
    "bottom": "z_cart_decrease",
    "bottom part": "z_cart_decrease",
}
_W = {None: 1.0, "a bit": 0.7, "a little": 0.7, "much": 1.5, "a lot": 1.5, "very": 1.5}


def _label_from_text(text: str) -> tuple[str, str, float]:
    """(change type, feature id, intensity) read from the text by the doc's grammar."""
    if m := _DIST.match(text):
        word, rel, size, name = m.groups()
        up = rel == "further away from" or size == "bigger"
        return "dist", f"obj_distance_{'increase' if up else 'decrease'}:{name}", _W[word]
    if m := _SPEED.match(text):
        word, pace, verb, name = m.groups()
        up = pace == "faster" or verb == "increase"
        change = "increase" if up else "decrease"
        return "speed", (f"obj_speed_{change}:{name}" if name else f"speed_{change}"), _W[word]
    if text in ("go down", "stay down"):
        return "cartesian", "z_cart_decrease", 1.0
    m = re.fullmatch(
        r"(?:stay on the |go to the )?(left|right|front|back|top|upper part|bottom part|bottom)",
        text,
    )
    assert m, f"text outside the grammar: {text!r}"
    return "cartesian", _CART[m.group(1)], 1.0


def test_expected_features_and_intensity_follow_the_text(samples):
    seen = set()
    for sample in samples:
        change_type, feature, w = _label_from_text(sample["text"])
        assert sample["change_type"] == change_type
        assert sample["expected_features"] == [feature]
        assert sample["intensity"] == w
        if ":" in feature:
            assert feature.split(":", 1)[1] in sample["obj_names"]
        seen.add(feature.split(":")[0])
    assert len(seen) == 12  # every feature kind occurs in 300 samples


_CART_VECTOR = {
    "y_cart_increase": (0, 1.0),
    "y_cart_decrease": (0, -1.0),
    "x_cart_increase": (1, 1.0),
    "x_cart_decrease": (1, -1.0),
    "z_cart_increase": (2, 1.0),
    "z_cart_decrease": (2, -1.0),
}


def test_outputs_move_the_way_the_label_says(samples):
    for sample in samples:
        inp = np.asarray(sample["input_traj"])
        out = np.asarray(sample["output_traj"])
        feature = sample["expected_features"][0]
        kind, _, name = feature.partition(":")
        np.testing.assert_array_equal(out[0, :3], inp[0, :3])
        if sample["change_type"] == "cartesian":
            axis, sign = _CART_VECTOR[kind]
            assert sign * (out[:, axis] - inp[:, axis]).mean() > 0.04
            np.testing.assert_array_equal(out[:, 3], inp[:, 3])
        elif sample["change_type"] == "speed":
            np.testing.assert_array_equal(out[:, :3], inp[:, :3])
            sign = 1.0 if "increase" in kind else -1.0
            assert sign * (out[:, 3] - inp[:, 3]).max(initial=0) >= 0
            assert sign * (out[:, 3] - inp[:, 3]).sum() > 0
        else:
            obj = np.asarray(sample["obj_poses"])[sample["obj_names"].index(name)]
            np.testing.assert_array_equal(out[:, 3], inp[:, 3])
            before = _closest(inp[None], obj[None])[0]
            after = _closest(out[None], obj[None])[0]
            sign = 1.0 if "increase" in kind else -1.0
            if before > 0.06:  # inside 0.05 no force acts; neighbours may drag it out
                assert sign * (after - before) >= 0


def test_generate_rejects_a_non_positive_count():
    with pytest.raises(UserInputError):
        next(generator.generate_samples(0, seed=0))


def test_cli_writes_the_same_samples_atomically(tmp_path, capsys):
    target = tmp_path / "set.jsonl"
    assert main(["dataset", "generate", "--n", "12", "--seed", "2", "-o", str(target)]) == 0
    lines = target.read_text(encoding="utf-8").splitlines()
    expected = [generator.sample_to_json(s) for s in generator.generate_samples(12, seed=2)]
    assert [json.loads(line) for line in lines] == json.loads(json.dumps(expected))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["set.jsonl"]


def test_cli_rejects_bad_count_with_exit_2(tmp_path, capsys):
    target = tmp_path / "set.jsonl"
    assert main(["dataset", "generate", "--n", "0", "-o", str(target)]) == 2
    assert "--n" in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
