"""The benchmark's judge on hand-made samples: it reads the change off the ground truth,
so a mirrored ground truth flips the verdict and a ground truth of no change judges
nothing."""

from __future__ import annotations

import numpy as np
import pytest

from extract_chat.evaluation import groundtruth, judge, metrics, scoring
from extract_chat.evaluation.paths import random_trajectory


@pytest.fixture(scope="module")
def trajs() -> np.ndarray:
    rng = np.random.default_rng(31)
    return np.stack([random_trajectory(rng) for _ in range(6)])


def _truth(change_type, inp, out, obj=None, near_m=judge.DEFAULT_NEAR_M) -> judge.GroundTruth:
    return judge.GroundTruth(change_type, inp, out, None if obj is None else np.asarray(obj), near_m)


def _mirror(inp: np.ndarray, out: np.ndarray) -> np.ndarray:
    return 2 * inp - out


def _shift(traj: np.ndarray, axis: int, amount: float) -> np.ndarray:
    out = traj.copy()
    out[1:, axis] += amount  # the first waypoint stays, as every deformation keeps it
    return out


# --- cartesian ---------------------------------------------------------------------------


def test_cartesian_right_is_the_ground_truths_sign_on_its_dominant_axis(trajs):
    inp = trajs[0]
    truth = _truth("cartesian", inp, groundtruth.cartesian_ground_truth(inp, (0.0, 0.0, 1.0)))
    up = judge.judge(truth, _shift(inp, 2, 0.03))
    assert up.correct is True and up.component == "z"
    assert up.size_ratio == pytest.approx(0.03 * 39 / 40 / up.truth)
    assert judge.judge(truth, _shift(inp, 2, -0.03)).correct is False  # down
    assert judge.judge(truth, _shift(inp, 0, 0.06)).correct is False  # right instead of up
    assert judge.judge(truth, inp).correct is False  # no change is never right


def test_left_is_read_as_minus_x_from_the_ground_truth(trajs):
    inp = trajs[1]
    truth = _truth("cartesian", inp, groundtruth.cartesian_ground_truth(inp, (-1.0, 0.0, 0.0)))
    verdict = judge.judge(truth, _shift(inp, 0, -0.05))
    assert verdict.correct is True and verdict.component == "x" and verdict.truth < 0


def test_a_mirrored_cartesian_ground_truth_flips_the_verdict(trajs):
    inp = trajs[2]
    out = groundtruth.cartesian_ground_truth(inp, (0.0, 1.0, 0.0))
    ours = _shift(inp, 1, 0.05)
    assert judge.judge(_truth("cartesian", inp, out), ours).correct is True
    assert judge.judge(_truth("cartesian", inp, _mirror(inp, out)), ours).correct is False


# --- distance ------------------------------------------------------------------------------


def _away(inp: np.ndarray, obj: np.ndarray, amount: float) -> np.ndarray:
    out = inp.copy()
    unit = (inp[:, :3] - obj) / np.linalg.norm(inp[:, :3] - obj, axis=1)[:, None]
    out[1:, :3] += amount * unit[1:]
    return out


def test_further_and_closer_are_read_off_the_closest_approach(trajs):
    inp = trajs[3]
    obj = inp[20, :3] + np.array([0.0, 0.1, 0.0])
    further = groundtruth.distance_ground_truth(inp, obj, +1.0, 1.0, 0.6)
    closer = groundtruth.distance_ground_truth(inp, obj, -1.0, 1.0, 0.6)
    away, toward = _away(inp, obj, 0.04), _away(inp, obj, -0.04)
    verdict = judge.judge(_truth("dist", inp, further, obj), away)
    assert verdict.correct is True and verdict.component == "closest approach" and verdict.truth > 0
    assert judge.judge(_truth("dist", inp, further, obj), toward).correct is False
    assert judge.judge(_truth("dist", inp, closer, obj), toward).correct is True
    assert judge.judge(_truth("dist", inp, closer, obj), away).correct is False
    assert judge.judge(_truth("dist", inp, further, obj), inp).correct is False
    assert judge.judge(_truth("dist", inp, _mirror(inp, further), obj), away).correct is False


def test_a_dist_text_naming_no_object_is_not_judged(trajs):
    inp = trajs[3]
    verdict = judge.judge(_truth("dist", inp, _away(inp, inp[5, :3] + 0.05, 0.02)), inp)
    assert verdict.correct is None and "names none" in verdict.unjudged


# --- speed -----------------------------------------------------------------------------------


def test_global_speed_is_the_change_of_the_mean_speed(trajs):
    inp = trajs[4]
    truth = _truth("speed", inp, groundtruth.speed_ground_truth(inp, +1.0, 1.0))
    ours = inp.copy()
    ours[:, 3] += 0.05
    verdict = judge.judge(truth, ours)
    assert verdict.correct is True and verdict.size_ratio == pytest.approx(0.5)
    ours[:, 3] -= 0.1
    assert judge.judge(truth, ours).correct is False
    assert judge.judge(truth, inp).correct is False


def test_local_speed_is_judged_near_the_object_only(trajs):
    inp = trajs[5]
    obj = inp[30, :3] + 0.01
    truth = _truth("speed", inp, groundtruth.speed_ground_truth(inp, -1.0, 1.0, obj, 0.3), obj, 0.3)
    closest = inp[np.argmin(np.linalg.norm(inp[:, :3] - obj, axis=1)), :3]
    near = np.linalg.norm(inp[:, :3] - closest, axis=1) <= 0.3
    assert near.any() and not near.all()
    slower_near = inp.copy()
    slower_near[near, 3] -= 0.05
    slower_near[~near, 3] += 0.5  # much faster elsewhere: the whole-path mean rises
    assert judge.judge(truth, slower_near).correct is True
    slower_far = inp.copy()
    slower_far[~near, 3] -= 0.1
    assert judge.judge(truth, slower_far).correct is False


# --- no change, reading a sample ---------------------------------------------------------------


@pytest.mark.parametrize("change_type", ["cartesian", "dist", "speed"])
def test_a_ground_truth_of_no_change_judges_nothing(trajs, change_type):
    inp = trajs[0]
    obj = inp[10, :3] + 0.05
    verdict = judge.judge(_truth(change_type, inp, inp.copy(), obj), _shift(inp, 2, 0.05))
    assert verdict.correct is None and verdict.unjudged == "ground truth shows no change"


def test_named_object_takes_the_longest_whole_word_name():
    names = ["cup", "Coffee Cup", "cupboard"]
    assert judge.named_object("go closer to the coffee  CUP", names) == 1
    assert judge.named_object("drive further away from the cup", names) == 0
    assert judge.named_object("stay near the cupboard", names) == 2
    assert judge.named_object("go to the left", names) is None
    assert judge.named_object("between the pan and the pot", ["pan", "pot"]) is None  # two, equally long


def test_truth_of_reads_the_sample_not_its_labels(trajs):
    inp = trajs[3]
    obj = inp[20, :3] + np.array([0.0, 0.1, 0.0])
    closer = groundtruth.distance_ground_truth(inp, obj, -1.0, 1.0, 0.6)
    source = {"input_traj": inp.tolist(), "output_traj": closer.tolist(), "change_type": "dist",
              "obj_names": ["bowl", "Water Jug"], "obj_poses": [[0.3, 0.3, 0.3], obj.tolist()],
              "locality_factor": 0.6, "text": "walk further away from the water jug",
              "expected_features": ["obj_distance_increase:Water Jug"]}  # labels that lie
    truth = judge.truth_of(source, source["text"])
    np.testing.assert_allclose(truth.obj_pos, obj)
    assert truth.near_m == 0.6
    assert judge.judge(truth, _away(inp, obj, -0.03)).correct is True  # closer, as the truth says
    assert judge.judge(truth, _away(inp, obj, 0.03)).correct is False
    assert judge.truth_of({"trajectory": inp.tolist()}, "go left") == "no ground truth (no output_traj)"
    assert "unknown change_type" in judge.truth_of(dict(source, change_type="wiggle"), "x")


# --- the sweep is a DTW figure ----------------------------------------------------------------


@pytest.mark.parametrize("direction, sign", [((0.0, 0.0, 1.0), 1.0), ((0.0, 0.0, -1.0), -1.0)])
def test_best_w_sweep_aims_at_the_ground_truth(trajs, direction, sign):
    inputs = trajs[:3]
    truths = groundtruth.cartesian_ground_truth(inputs, direction)
    weights, dtw_best = scoring.best_w_sweep(inputs, truths)
    assert np.all(np.sign(weights) == sign)
    assert np.all(dtw_best < metrics.dtw_pairs(inputs, truths))  # better than copying the input


def test_a_malformed_ground_truth_says_what_to_fix(trajs):
    source = {"input_traj": trajs[0].tolist(), "output_traj": trajs[0][:10].tolist(), "change_type": "speed"}
    with pytest.raises(ValueError, match="output_traj has shape"):
        judge.truth_of(source, "go faster")
    with pytest.raises(ValueError, match="output_traj: expected rows of numbers"):
        judge.truth_of(dict(source, output_traj=[["a", 1, 2, 3]]), "go faster")
