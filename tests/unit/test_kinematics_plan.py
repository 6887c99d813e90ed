"""plan_trajectory end to end: real Pinocchio IK, real Ruckig timing, sampled checks."""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from extract_chat.errors import InfeasibleTrajectory
from extract_chat.kinematics.bench import bench_kinematics, demo_path_world
from extract_chat.kinematics.plan import WAYPOINT_FK_TOLERANCE_M, plan_trajectory
from extract_chat.kinematics.robot import load_robot
from extract_chat.scene import Frame, Scene, SceneObject, Trajectory

XARM_FRAME = Frame(right=(0, -1, 0), forward=(1, 0, 0), up=(0, 0, 1))


@pytest.fixture(scope="module")
def xarm6():
    return load_robot("xarm6")


def make_scene(points, objects=(), **kw) -> Scene:
    return Scene(objects=tuple(objects), trajectory=Trajectory(np.asarray(points, dtype=float)), frame=XARM_FRAME, **kw)


@pytest.fixture(scope="module")
def demo_plan(xarm6):
    return plan_trajectory(xarm6, make_scene(demo_path_world(40)))


def test_fk_of_the_waypoint_solutions_matches_the_path(xarm6, demo_plan):
    tool_world = xarm6.base_to_world_points(xarm6.tool_positions_base(demo_plan.waypoint_q))
    assert np.abs(tool_world - demo_path_world(40)).max() < WAYPOINT_FK_TOLERANCE_M
    assert demo_plan.max_fk_error_m < 1e-5


def test_warm_started_ik_converges_in_a_few_iterations(demo_plan):
    assert demo_plan.ik_iterations["mean_warm"] <= 3


def test_every_sample_is_within_position_velocity_and_acceleration_limits(xarm6, demo_plan):
    jt = demo_plan.joint_trajectory
    cfg = xarm6.config
    assert np.all(jt.positions >= xarm6.lower) and np.all(jt.positions <= xarm6.upper)
    assert np.all(np.abs(jt.velocities) <= cfg.max_velocity_rad_s * cfg.nominal_speed_fraction + 1e-9)
    assert np.all(np.abs(jt.accelerations) <= cfg.max_acceleration_rad_s2 * cfg.nominal_speed_fraction + 1e-9)


def test_the_motion_starts_and_ends_at_rest_at_the_first_and_last_waypoint(demo_plan):
    jt = demo_plan.joint_trajectory
    for k in (0, -1):
        assert np.abs(jt.velocities[k]).max() < 1e-9 and np.abs(jt.accelerations[k]).max() < 1e-9
    np.testing.assert_allclose(jt.positions[0], demo_plan.waypoint_q[0], atol=1e-9)
    np.testing.assert_allclose(jt.positions[-1], demo_plan.waypoint_q[-1], atol=1e-9)


def test_samples_are_evenly_spaced_at_the_rate(demo_plan):
    dt = np.diff(demo_plan.joint_trajectory.times_s)
    np.testing.assert_allclose(dt[:-1], 0.01, atol=1e-12)
    assert 0 < dt[-1] <= 0.01 + 1e-12


def test_the_timed_motion_stays_close_to_the_straight_segments(demo_plan):
    assert demo_plan.max_path_deviation_m < 2e-3


def test_speed_scale_two_is_shorter_capped_and_still_within_the_hard_limits(xarm6, demo_plan):
    fast = plan_trajectory(xarm6, make_scene(demo_path_world(40)), speed_scale=2.0)
    assert fast.duration_s < 0.9 * demo_plan.duration_s
    assert fast.speed_capped  # nominal 0.5: the jerk limit allows x1.26 in proportion
    jt = fast.joint_trajectory
    assert np.all(np.abs(jt.velocities) <= xarm6.config.max_velocity_rad_s + 1e-9)
    assert np.all(np.abs(jt.accelerations) <= xarm6.config.max_acceleration_rad_s2 + 1e-9)


def test_speed_scale_half_is_longer(xarm6, demo_plan):
    slow = plan_trajectory(xarm6, make_scene(demo_path_world(40)), speed_scale=0.5)
    assert slow.duration_s > 1.1 * demo_plan.duration_s


@pytest.mark.parametrize("scale", [0.25, 0.5, 0.8, 1.2])
def test_a_speed_scale_below_the_cap_changes_the_duration_by_exactly_its_inverse(xarm6, demo_plan, scale):
    """The scale is a time scaling (v s, a s^2, j s^3): "half the speed" takes twice as long."""
    scaled = plan_trajectory(xarm6, make_scene(demo_path_world(40)), speed_scale=scale)
    assert not scaled.speed_capped
    assert demo_plan.duration_s / scaled.duration_s == pytest.approx(scale, rel=1e-3)


def test_beyond_the_cap_the_motion_is_as_fast_as_at_the_cap_never_slower(xarm6, demo_plan):
    from extract_chat.kinematics.plan import max_speed_scale

    top = max_speed_scale(xarm6)
    at_cap = plan_trajectory(xarm6, make_scene(demo_path_world(40)), speed_scale=top)
    beyond = plan_trajectory(xarm6, make_scene(demo_path_world(40)), speed_scale=3.0)
    assert demo_plan.duration_s / at_cap.duration_s == pytest.approx(top, rel=1e-3)
    assert beyond.duration_s == pytest.approx(at_cap.duration_s)
    assert beyond.speed_capped and f"{top:.2f}" in beyond.notes[0]


def test_speed_beyond_the_hard_limits_is_capped_and_flagged(xarm6):
    scene = make_scene(demo_path_world(40))
    capped = plan_trajectory(xarm6, scene, speed_scale=5.0)
    at_limit = plan_trajectory(xarm6, scene, speed_scale=2.0)
    assert capped.speed_capped and capped.notes and "capped" in capped.notes[0]
    assert capped.duration_s == pytest.approx(at_limit.duration_s)


def test_a_native_scene_speed_column_slows_its_part_of_the_path(xarm6, demo_plan):
    speed = np.ones(40)
    speed[:20] = 0.5
    scene = Scene(objects=(), trajectory=Trajectory(demo_path_world(40), speed=speed), frame=XARM_FRAME)
    plan = plan_trajectory(xarm6, scene)
    assert plan.waypoint_times_s[20] > demo_plan.waypoint_times_s[20] + 0.1


def test_an_unreachable_waypoint_is_reported_with_its_index(xarm6):
    points = demo_path_world(20).copy()
    points[13] = [1.5, 0.0, 0.2]
    with pytest.raises(InfeasibleTrajectory, match="out of reach") as info:
        plan_trajectory(xarm6, make_scene(points))
    assert info.value.index == 13


def test_a_waypoint_under_the_table_margin_is_reported(xarm6):
    points = demo_path_world(20).copy()
    points[7, 2] = 0.01
    with pytest.raises(InfeasibleTrajectory, match="too low") as info:
        plan_trajectory(xarm6, make_scene(points))
    assert info.value.index == 7


def test_a_scene_table_height_overrides_the_config(xarm6):
    with pytest.raises(InfeasibleTrajectory, match="too low") as info:
        plan_trajectory(xarm6, make_scene(demo_path_world(20), table_z=0.06))
    assert info.value.index > 0


def test_a_waypoint_inside_an_object_clearance_is_reported(xarm6):
    points = demo_path_world(8)  # ~9 cm apart: only waypoint 5 comes near the cup
    cup = SceneObject("red cup", points[5] + [0.0, 0.0, 0.03], radius_m=0.0)
    with pytest.raises(InfeasibleTrajectory, match="clearance of 'red cup'") as info:
        plan_trajectory(xarm6, make_scene(points, [cup]))
    assert info.value.index == 5


def test_an_initial_trajectory_starting_in_a_clearance_is_reported(xarm6):
    points = demo_path_world(20)
    cup = SceneObject("cup", points[0], radius_m=0.02)
    with pytest.raises(InfeasibleTrajectory) as info:
        plan_trajectory(xarm6, make_scene(points, [cup]))
    assert info.value.index == 0


def test_a_sample_between_waypoints_inside_a_clearance_is_reported_with_its_time(xarm6):
    # Two waypoints 0.12 m apart either side of a point-like object: both outside its
    # clearance (0.06 m > 0.05 m), the motion between them passes through it.
    points = [[0.0, -0.06, 0.15], [0.0, 0.06, 0.15]]
    pebble = SceneObject("pebble", np.array([0.0, 0.0, 0.15]), radius_m=0.0)
    with pytest.raises(InfeasibleTrajectory, match="between waypoints.*pebble") as info:
        plan_trajectory(xarm6, make_scene(points, [pebble]))
    assert info.value.time_s is not None and info.value.time_s > 0
    assert info.value.index in (0, 1)


@pytest.mark.parametrize("name", ["ur5", "panda", "xarm7"])
def test_other_arms_load_by_name_and_solve_a_small_path(name):
    robot = load_robot(name)
    plan = plan_trajectory(robot, make_scene(demo_path_world(15)))
    assert plan.max_fk_error_m < WAYPOINT_FK_TOLERANCE_M
    assert plan.joint_trajectory.positions.shape[1] == robot.nq
    assert np.all(np.abs(plan.joint_trajectory.velocities) <= robot.config.max_velocity_rad_s + 1e-9)


def test_json_export_uses_ros_field_names(xarm6, demo_plan):
    data = demo_plan.joint_trajectory.to_json_dict()
    assert data["joint_names"] == list(xarm6.joint_names)
    last = data["points"][-1]
    assert set(last) == {"positions", "velocities", "accelerations", "time_from_start"}
    assert last["time_from_start"] == pytest.approx(demo_plan.duration_s)
    assert len(last["positions"]) == 6


def test_csv_export_has_time_then_one_column_per_joint(xarm6, demo_plan):
    buf = io.StringIO()
    demo_plan.joint_trajectory.to_csv(buf)
    rows = list(csv.reader(io.StringIO(buf.getvalue())))
    assert rows[0] == ["time", *xarm6.joint_names]
    assert len(rows) == len(demo_plan.joint_trajectory) + 1
    assert float(rows[-1][0]) == pytest.approx(demo_plan.duration_s, abs=1e-6)


def test_bench_reports_both_sizes():
    result = bench_kinematics(repeats=1)
    assert set(result["ik_ms"]) == {"40", "200"} and set(result["timing_ms"]["40"]) == {"p50", "p90"}
    assert 1.0 <= result["ik_iterations_mean"] <= 3.0
