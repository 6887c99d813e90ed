"""Deformation functions: direction, locality, fixed start, smoothness, purity, intensity."""

from __future__ import annotations

import numpy as np
import pytest

from extract_chat.deformation.registry import DeformRequest, apply
from extract_chat.features.model import Feature
from extract_chat.scene import Frame
from tests.conftest import line_scene


def _feature(pack, template_id, scene=None, obj=None):
    t = pack.get(template_id)
    return Feature(t, scene.find_object(obj) if obj else None)


def _deform(pack, scene, template_id, obj=None, w=1.0, amount=None, trajectory=None):
    f = _feature(pack, template_id, scene, obj)
    return apply(DeformRequest(f, scene, trajectory or scene.trajectory, intensity=w, amount=amount))


@pytest.mark.parametrize(
    "template_id, axis, sign",
    [("z_cart_increase", 2, 1), ("z_cart_decrease", 2, -1), ("y_cart_increase", 0, 1),
     ("y_cart_decrease", 0, -1), ("x_cart_increase", 1, 1), ("x_cart_decrease", 1, -1)],
)
def test_cartesian_moves_along_the_named_direction_in_the_latte_frame(manipulation_pack, template_id, axis, sign):
    scene = line_scene()
    out = _deform(manipulation_pack, scene, template_id).trajectory.positions
    delta = out - scene.trajectory.positions
    assert np.allclose(delta[0], 0)
    assert sign * delta[-1, axis] == pytest.approx(0.07)
    others = [a for a in range(3) if a != axis]
    assert np.allclose(delta[:, others], 0)


def test_left_is_minus_y_right_is_plus_y_negated_in_an_xarm_frame(manipulation_pack):
    from dataclasses import replace

    scene = replace(line_scene(), frame=Frame(right=(0, -1, 0), forward=(1, 0, 0), up=(0, 0, 1)))
    right = _deform(manipulation_pack, scene, "y_cart_increase").trajectory.positions
    assert right[-1, 1] - scene.trajectory.positions[-1, 1] == pytest.approx(-0.07)
    fwd = _deform(manipulation_pack, scene, "x_cart_increase").trajectory.positions
    assert fwd[-1, 0] - scene.trajectory.positions[-1, 0] == pytest.approx(0.07)


def test_a_left_handed_frame_is_rejected():
    from extract_chat.errors import SceneError

    with pytest.raises(SceneError, match="right-handed"):
        Frame(right=(0, 1, 0), forward=(1, 0, 0), up=(0, 0, 1))


def test_cartesian_shift_is_full_from_the_fifth_waypoint_and_smooth(manipulation_pack):
    scene = line_scene()
    delta = _deform(manipulation_pack, scene, "z_cart_increase").trajectory.positions[:, 2] - 0.2
    assert np.allclose(delta[4:], 0.07)
    assert np.all(np.diff(delta) >= -1e-12)


@pytest.mark.parametrize("template_id, sign", [("obj_distance_increase", 1), ("obj_distance_decrease", -1)])
def test_distance_changes_closest_approach_by_the_plain_amount(manipulation_pack, template_id, sign):
    scene = line_scene(objects=(("cup", (0.0, 0.15, 0.2)),))
    result = _deform(manipulation_pack, scene, template_id, "cup")
    before, after = result.measures["closest_before"], result.measures["closest_after"]
    assert sign * (after - before) == pytest.approx(0.064, abs=1e-3)
    assert "closest approach to the cup's surface 12.0 cm" in result.effect  # 15 cm from its centre, 3 cm radius


def test_distance_does_not_move_waypoints_outside_the_radius(manipulation_pack):
    scene = line_scene(objects=(("cup", (0.2, 0.1, 0.2)),))
    out = _deform(manipulation_pack, scene, "obj_distance_increase", "cup").trajectory.positions
    d = np.linalg.norm(scene.trajectory.positions - np.array([0.2, 0.1, 0.2]), axis=1)
    moved = np.linalg.norm(out - scene.trajectory.positions, axis=1) > 1e-12
    assert moved.any()
    assert not moved[d >= 0.3].any()


def test_distance_is_smooth_without_kinks(manipulation_pack):
    scene = line_scene(objects=(("cup", (0.0, 0.1, 0.2)),))
    out = _deform(manipulation_pack, scene, "obj_distance_increase", "cup").trajectory.positions
    second = np.abs(np.diff(out - scene.trajectory.positions, n=2, axis=0)).max()
    assert second < 0.01  # displacement changes gradually from waypoint to waypoint


def test_closer_never_enters_the_clearance(manipulation_pack):
    scene = line_scene(objects=(("cup", (0.0, 0.12, 0.2)),))
    traj = scene.trajectory
    for _ in range(5):
        traj = _deform(manipulation_pack, scene, "obj_distance_decrease", "cup", w=1.5, trajectory=traj).trajectory
    d = np.linalg.norm(traj.positions - np.array([0.0, 0.12, 0.2]), axis=1)
    assert d.min() >= 0.03 + 0.05 + 0.005 - 1e-9


def test_an_object_beyond_the_radius_still_acts_and_says_so(manipulation_pack):
    scene = line_scene(objects=(("cup", (0.0, 0.5, 0.2)),))
    result = _deform(manipulation_pack, scene, "obj_distance_decrease", "cup")
    assert result.measures["closest_after"] < result.measures["closest_before"] - 0.05
    assert any("radius" in n for n in result.notes)


@pytest.mark.parametrize("template_id, obj", [("z_cart_increase", None), ("obj_distance_increase", "cup"),
                                              ("speed_increase", None), ("obj_speed_decrease", "cup")])
def test_the_start_is_fixed_and_the_input_untouched(manipulation_pack, template_id, obj):
    scene = line_scene(objects=(("cup", (-0.3, 0.05, 0.2)),))
    before = scene.trajectory.positions.copy()
    out = _deform(manipulation_pack, scene, template_id, obj).trajectory
    assert np.array_equal(scene.trajectory.positions, before)
    assert np.allclose(out.positions[0], before[0])
    with pytest.raises(ValueError):
        scene.trajectory.positions[0, 0] = 1.0  # read-only arrays


def test_intensity_is_monotone(manipulation_pack):
    scene = line_scene(objects=(("cup", (0.0, 0.15, 0.2)),))
    changes = [
        _deform(manipulation_pack, scene, "obj_distance_increase", "cup", w=w).measures["closest_after"]
        for w in (0.7, 1.0, 1.5)
    ]
    assert changes[0] < changes[1] < changes[2]
    shifts = [_deform(manipulation_pack, scene, "z_cart_decrease", w=w).trajectory.positions[-1, 2] for w in (0.7, 1.0, 1.5)]
    assert shifts[0] > shifts[1] > shifts[2]


def test_explicit_amount_overrides_intensity(manipulation_pack):
    scene = line_scene()
    out = _deform(manipulation_pack, scene, "z_cart_decrease", w=1.5, amount=0.05)
    assert out.trajectory.positions[-1, 2] == pytest.approx(0.15)
    assert out.effect == "down 5.0 cm"


def test_speed_is_additive_in_latte_scenes_and_local_near_an_object(manipulation_pack):
    from dataclasses import replace

    scene = line_scene(objects=(("cup", (0.3, 0.05, 0.2)),), units="units", source_format="latte-generator")
    scene = scene.with_trajectory(replace(scene.trajectory, speed=np.zeros(40)))
    whole = _deform(manipulation_pack, scene, "speed_increase").trajectory
    assert np.allclose(whole.speed, 0.1)
    assert np.array_equal(whole.positions, scene.trajectory.positions)
    local = _deform(manipulation_pack, scene, "obj_speed_decrease", "cup").trajectory.speed
    assert local[-1] == pytest.approx(-0.1) and local[0] == pytest.approx(0.0)


def test_speed_scales_the_timing_in_native_scenes(manipulation_pack):
    scene = line_scene()
    faster = _deform(manipulation_pack, scene, "speed_increase").trajectory.speed
    slower = _deform(manipulation_pack, scene, "speed_decrease").trajectory.speed
    assert np.allclose(faster, 1.5) and np.allclose(slower, 1 / 1.5)
