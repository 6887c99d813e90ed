"""The feeding task: the DMP, the bite_size deformation and its limits, the pack files."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import tomlkit

from extract_chat.deformation import feeding
from extract_chat.deformation.dmp import REPRODUCTION_TOLERANCE_M, DiscreteDMP, min_jerk
from extract_chat.deformation.registry import DeformRequest, apply
from extract_chat.errors import SceneError, TemplateError, UserInputError
from extract_chat.features.model import Feature, FeatureTemplate
from extract_chat.formats.scene_files import load_scene
from extract_chat.scene import Scene, SceneObject, Trajectory

ROOT = Path(__file__).resolve().parents[2]
SCENE_PATH = ROOT / "scenes" / "feeding.json"
TEMPLATE_PATH = ROOT / "templates" / "feeding.toml"

BIGGER = Feature(FeatureTemplate("bitesize_increase", ("I want a bigger bite",), "bite_size", params={"sign": 1}))
SMALLER = Feature(FeatureTemplate("bitesize_decrease", ("I want a smaller bite",), "bite_size", params={"sign": -1}))


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene(SCENE_PATH)


def deform(scene: Scene, feature: Feature, *, state=None, trajectory=None, w: float = 1.0, amount=None):
    return apply(DeformRequest(feature, scene, trajectory or scene.trajectory, intensity=w,
                               amount=amount, state=state or {}))


def heights(scene: Scene, positions: np.ndarray) -> np.ndarray:
    return np.asarray(positions) @ np.asarray(scene.frame.up)


# --- the DMP ------------------------------------------------------------------------------


def test_dmp_reproduces_whole_demonstration(scene):
    demo = scene.trajectory.positions
    out = DiscreteDMP.fit(demo).rollout(len(demo))
    assert np.linalg.norm(out - demo, axis=1).max() < REPRODUCTION_TOLERANCE_M


def test_dmp_reproduces_scoop_segment_at_scale_one(scene):
    model = feeding.scoop_model(scene)
    segment = scene.trajectory.positions[model.start_index : model.end_index + 1]
    out = model.dmp.rollout(model.n_samples, 1.0)
    assert np.linalg.norm(out - segment, axis=1).max() < REPRODUCTION_TOLERANCE_M


def test_dmp_rollout_is_affine_in_weight_scale(scene):
    dmp = feeding.scoop_model(scene).dmp
    n = 21
    r0, r1, r = dmp.rollout(n, 0.0), dmp.rollout(n, 1.0), dmp.rollout(n, 1.7)
    np.testing.assert_allclose(r, r0 + 1.7 * (r1 - r0), atol=1e-12)


def test_dmp_without_forcing_from_rest_follows_min_jerk_chord():
    start, goal = np.array([0.0, 1.0, -2.0]), np.array([3.0, 1.0, 0.5])
    dmp = DiscreteDMP(start=start, goal=goal, start_velocity=np.zeros(3), weights=np.zeros((3, 5)),
                      centres=np.linspace(1, 0.01, 5), widths=np.ones(5))
    t = np.linspace(0, 1, 11)
    expected = start + min_jerk(t)[0][:, None] * (goal - start)
    np.testing.assert_allclose(dmp.rollout(11), expected, atol=1e-6)  # RK4 truncation only


def test_dmp_refuses_a_demonstration_of_three_waypoints():
    with pytest.raises(UserInputError, match="at least 4 waypoints"):
        DiscreteDMP.fit(np.zeros((3, 3)))


# --- the helpers --------------------------------------------------------------------------


def test_flat_pass_depth_and_volume_have_closed_forms(scene):
    surface = float(scene.task_params["food_surface_z"])
    x = np.linspace(0.37, 0.43, 7)  # 6 cm inside the bowl, 1 cm below the surface
    path = np.column_stack([x, np.zeros_like(x), np.full_like(x, surface - 0.01)])
    assert feeding.scoop_depth_m(scene, path) == pytest.approx(0.01)
    assert feeding.scoop_length_m(scene, path) == pytest.approx(0.06)
    assert feeding.scoop_volume_proxy(scene, path) == pytest.approx(0.06 * 0.01 * 0.03)


def test_depth_ignores_waypoints_outside_the_rim(scene):
    surface = float(scene.task_params["food_surface_z"])
    path = np.array([[0.40, 0.0, surface + 0.02], [0.40, 0.2, surface - 0.05]])  # 2nd: 20 cm off-axis
    assert feeding.scoop_depth_m(scene, path) == pytest.approx(-0.02)


# --- bite_size ----------------------------------------------------------------------------


def test_bigger_bite_scoops_deeper_longer_and_more(scene):
    demo = scene.trajectory.positions
    result = deform(scene, BIGGER)
    p = result.trajectory.positions
    assert feeding.scoop_depth_m(scene, p) > feeding.scoop_depth_m(scene, demo) + 0.005
    assert feeding.scoop_length_m(scene, p) > feeding.scoop_length_m(scene, demo)
    assert feeding.scoop_volume_proxy(scene, p) > feeding.scoop_volume_proxy(scene, demo)
    assert result.state["bite_scale"] == pytest.approx(1.25)
    assert result.effect.startswith("bigger bite: scoop depth 1.5 -> ")


def test_smaller_bite_scoops_shallower(scene):
    demo = scene.trajectory.positions
    result = deform(scene, SMALLER)
    p = result.trajectory.positions
    assert feeding.scoop_depth_m(scene, p) < feeding.scoop_depth_m(scene, demo) - 0.003
    assert feeding.scoop_volume_proxy(scene, p) < feeding.scoop_volume_proxy(scene, demo)
    assert result.state["bite_scale"] == pytest.approx(0.8)


@pytest.mark.parametrize("feature, increasing", [(BIGGER, True), (SMALLER, False)])
def test_depth_is_monotone_in_intensity(scene, feature, increasing):
    depths = [deform(scene, feature, w=w).measures["scoop_depth_m"] for w in (0.7, 1.0, 1.5)]
    assert depths == sorted(depths, reverse=not increasing)
    assert len(set(depths)) == 3


def test_two_bigger_bites_chain_through_state(scene):
    first = deform(scene, BIGGER)
    second = deform(scene, BIGGER, state=first.state, trajectory=first.trajectory)
    assert second.state["bite_scale"] == pytest.approx(1.25**2)
    assert second.measures["scoop_depth_m"] > first.measures["scoop_depth_m"]
    assert second.measures["previous_scoop_depth_m"] == pytest.approx(first.measures["scoop_depth_m"])
    np.testing.assert_allclose(second.trajectory.positions, feeding.bite_positions(scene, 1.25**2))


def test_bigger_then_smaller_gives_the_demonstration_back(scene):
    first = deform(scene, BIGGER)
    back = deform(scene, SMALLER, state=first.state, trajectory=first.trajectory)
    assert back.state["bite_scale"] == pytest.approx(1.0)
    err = np.linalg.norm(back.trajectory.positions - scene.trajectory.positions, axis=1).max()
    assert err < REPRODUCTION_TOLERANCE_M


def test_other_state_keys_are_carried(scene):
    result = deform(scene, BIGGER, state={"bite_scale": 1.0, "other": 3.0})
    assert result.state["other"] == 3.0


def test_repeated_bigger_stops_at_the_bowl_bottom_margin(scene):
    state, traj, notes = {}, scene.trajectory, ()
    scales = []
    for _ in range(8):
        result = deform(scene, BIGGER, state=state, trajectory=traj)
        state, traj, notes = result.state, result.trajectory, result.notes
        scales.append(state["bite_scale"])
    assert scales[-1] == scales[-2] == scales[-3]  # stopped growing
    floor = float(scene.task_params["bowl_bottom_z"]) + feeding.DEFAULTS_M["bottom_margin_m"]
    lowest = heights(scene, traj.positions).min()
    assert lowest >= floor - 1e-6
    assert lowest < floor + 0.001  # it did go as deep as allowed
    assert notes == (feeding.NOTE_LARGEST,)
    assert "already the largest bite" in result.effect


def test_repeated_smaller_stops_at_the_minimum_depth(scene):
    state, traj, notes = {}, scene.trajectory, ()
    for _ in range(8):
        result = deform(scene, SMALLER, state=state, trajectory=traj)
        state, traj, notes = result.state, result.trajectory, result.notes
    depth = feeding.scoop_depth_m(scene, traj.positions)
    minimum = feeding.DEFAULTS_M["min_scoop_depth_m"]
    assert minimum - 1e-6 <= depth < minimum + 0.001
    assert notes == (feeding.NOTE_SMALLEST,)
    assert state["bite_scale"] == pytest.approx(feeding.bite_scale_limits(scene)[0])


def test_one_step_within_limits_has_no_note(scene):
    assert deform(scene, BIGGER).notes == ()
    assert deform(scene, SMALLER).notes == ()


def test_explicit_amount_sets_the_depth_change(scene):
    result = deform(scene, BIGGER, amount=0.01)  # "scoop 1 cm deeper"
    change = result.measures["scoop_depth_m"] - result.measures["previous_scoop_depth_m"]
    assert change == pytest.approx(0.01, abs=2e-4)


def test_input_trajectory_and_state_are_not_mutated(scene):
    traj = scene.trajectory.with_speed(np.full(len(scene.trajectory), 1.5))
    before = traj.positions.copy(), traj.speed.copy(), traj.orientations.copy()
    state = {"bite_scale": 1.2}
    deform(scene, BIGGER, state=state, trajectory=traj)
    assert state == {"bite_scale": 1.2}
    np.testing.assert_array_equal(traj.positions, before[0])
    np.testing.assert_array_equal(traj.speed, before[1])
    np.testing.assert_array_equal(traj.orientations, before[2])


def test_only_the_scoop_moves_and_the_first_waypoint_stays(scene):
    model = feeding.scoop_model(scene)
    demo = scene.trajectory.positions
    p = deform(scene, BIGGER, w=1.5).trajectory.positions
    np.testing.assert_array_equal(p[0], demo[0])
    np.testing.assert_array_equal(p[: model.start_index + 1], demo[: model.start_index + 1])
    np.testing.assert_array_equal(p[model.end_index + 1 :], demo[model.end_index + 1 :])
    assert np.abs(p - demo).max() > 0.01


def test_scoop_joins_the_unchanged_lift_at_the_largest_bite(scene):
    model = feeding.scoop_model(scene)
    hi = feeding.bite_scale_limits(scene)[1]
    p = feeding.bite_positions(scene, hi)
    gap = np.linalg.norm(p[model.end_index] - scene.trajectory.positions[model.end_index])
    assert gap < 0.001


def test_orientations_of_the_demonstration_and_current_speed_are_kept(scene):
    speed = np.linspace(1.0, 2.0, len(scene.trajectory))
    current = scene.trajectory.with_speed(speed)
    out = deform(scene, BIGGER, trajectory=current).trajectory
    np.testing.assert_allclose(out.orientations, scene.trajectory.orientations, atol=1e-12)  # renormalised
    np.testing.assert_array_equal(out.speed, speed)


def test_sign_other_than_plus_or_minus_one_is_a_template_error(scene):
    odd = Feature(FeatureTemplate("bitesize_odd", ("x",), "bite_size", params={"sign": 2}))
    with pytest.raises(TemplateError, match="sign"):
        deform(scene, odd)


def test_missing_bowl_object_is_a_scene_error_listing_objects(scene):
    broken = replace(scene, task_params={**scene.task_params, "bowl": "plate"})
    with pytest.raises(SceneError, match="objects: bowl, mouth"):
        deform(broken, BIGGER)


def test_demonstration_that_never_enters_the_food_is_a_scene_error(scene):
    lifted = scene.trajectory.with_positions(scene.trajectory.positions + np.array([0, 0, 0.1]))
    with pytest.raises(SceneError, match="never goes below the food surface"):
        deform(scene.with_trajectory(lifted), BIGGER)


def test_food_surface_below_bowl_bottom_is_a_scene_error(scene):
    broken = replace(scene, task_params={**scene.task_params, "food_surface_z": 0.02})
    with pytest.raises(SceneError, match="food_surface_z"):
        feeding.bowl_of(broken)


# --- the pack's files ---------------------------------------------------------------------


def test_feeding_template_has_the_four_features_with_enough_phrases():
    doc = tomlkit.parse(TEMPLATE_PATH.read_text(encoding="utf-8"))
    features = {f["id"]: f for f in doc["feature"]}
    assert set(features) == {"bitesize_increase", "bitesize_decrease", "speed_increase", "speed_decrease"}
    for f in features.values():
        assert len(f["phrases"]) >= 5, f["id"]
        assert features[f["opposite"]]["opposite"] == f["id"]
    assert {f["id"]: (f["deformation"], int(f["params"]["sign"])) for f in features.values()} == {
        "bitesize_increase": ("bite_size", 1), "bitesize_decrease": ("bite_size", -1),
        "speed_increase": ("speed", 1), "speed_decrease": ("speed", -1),
    }


def test_paper_phrases_are_filed_by_meaning():
    doc = tomlkit.parse(TEMPLATE_PATH.read_text(encoding="utf-8"))
    phrases = {f["id"]: list(f["phrases"]) for f in doc["feature"]}
    assert "I want a bigger bite" in phrases["bitesize_increase"]
    assert "I want less food" in phrases["bitesize_decrease"]
    assert {"Move faster", "Increase speed", "Too slow"} <= set(phrases["speed_increase"])
    assert {"Move slower", "Decrease speed", "Too fast"} <= set(phrases["speed_decrease"])


def test_feeding_scene_is_within_reach_and_declares_its_bowl(scene):
    p = scene.trajectory.positions
    reach = np.linalg.norm(p, axis=1)  # world = the xArm6 base frame (placement identity)
    assert reach.min() >= 0.2 and reach.max() <= 0.6
    assert p[:, 2].min() >= 0.02 and p[:, 2].max() <= 0.6
    assert scene.task == "feeding" and len(p) >= 40
    assert {"bowl", "mouth"} <= set(scene.task_params["clearance_exempt"])
    assert scene.find_object(scene.task_params["mouth"]) is not None
    assert scene.trajectory.orientations is not None


def test_a_scene_built_in_code_works_too():
    """No file needed: the deformation reads only Scene fields."""
    t = np.linspace(0, 1, 30)
    path = np.column_stack([0.3 + 0.2 * t, np.zeros_like(t), 0.12 - 0.1 * np.sin(np.pi * t)])
    scene = Scene(objects=(SceneObject("Bowl", np.array([0.4, 0, 0.03]), radius_m=0.1),),
                  trajectory=Trajectory(path), task="feeding",
                  task_params={"bowl": "the bowl", "bowl_bottom_z": 0.0, "food_surface_z": 0.05})
    result = deform(scene, BIGGER)
    assert result.measures["scoop_depth_m"] > feeding.scoop_depth_m(scene, path)
    assert result.trajectory.orientations is None
