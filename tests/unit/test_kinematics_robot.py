"""Robot loading, the xArm6 description, FK and frame conversions (real Pinocchio)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from extract_chat.errors import RobotError
from extract_chat.kinematics.ik import solve_pose
from extract_chat.kinematics.robot import ROBOTS_DIR, available_robots, load_robot
from extract_chat.scene import Placement, Scene, Trajectory


@pytest.fixture(scope="module")
def xarm6():
    return load_robot("xarm6")


def test_xarm6_link6_at_zero_matches_the_published_chain(xarm6):
    xarm6.fk(np.zeros(6))  # runs FK
    link6 = xarm6.link_poses(np.zeros(6))["link6"][0]
    np.testing.assert_allclose(link6, [0.207, 0.0, 0.112], atol=1e-5)


def test_xarm6_limits_come_from_the_urdf(xarm6):
    np.testing.assert_allclose(xarm6.lower[[1, 2, 4]], [-2.059, -3.927, -1.69297], atol=1e-5)
    np.testing.assert_allclose(xarm6.upper[[1, 2, 4]], [2.0944, 0.19198, np.pi], atol=1e-5)
    assert np.all(xarm6.config.max_velocity_rad_s <= xarm6.model.velocityLimit)
    assert np.all(xarm6.config.max_jerk_rad_s3 < 500)


def test_available_robots_lists_the_bundled_configs():
    assert {"xarm6", "ur5", "panda", "xarm7"} <= set(available_robots())


@pytest.mark.parametrize("name", ["xarm6", "ur5", "panda", "xarm7"])
def test_home_pose_points_the_tool_down_away_from_singularities(name):
    robot = load_robot(name)
    m = robot.tool_pose_base(robot.home_q)
    np.testing.assert_allclose(m.rotation[:, 2], [0, 0, -1], atol=1e-4)
    jac = pin.computeFrameJacobian(robot.model, robot.data, robot.home_q, robot.tool_frame_id, pin.LOCAL_WORLD_ALIGNED)
    assert np.linalg.svd(jac)[1][-1] > 0.1
    assert np.all(robot.home_q >= robot.lower) and np.all(robot.home_q <= robot.upper)


def test_panda_fingers_are_locked():
    panda = load_robot("panda")
    assert panda.nq == 7 and "panda_finger_joint1" not in panda.joint_names


def test_fk_of_an_ik_solution_returns_the_target(xarm6):
    target = pin.SE3(xarm6.tool_pose_base(xarm6.home_q).rotation, np.array([0.35, 0.1, 0.18]))
    sol = solve_pose(xarm6, target, xarm6.home_q)
    assert sol.converged
    pos, quat = xarm6.fk(sol.q)
    np.testing.assert_allclose(pos, target.translation, atol=1e-5)
    target_quat = pin.SE3ToXYZQUAT(target)[3:]
    assert abs(abs(float(np.dot(quat, target_quat))) - 1.0) < 1e-8


def test_world_base_conversion_round_trips_with_a_rotated_placement(xarm6):
    half = np.sqrt(0.5)
    scene = Scene(objects=(), trajectory=Trajectory(np.zeros((2, 3))),
                  placement=Placement((0.3, 0.1, 0.05), (0.0, 0.0, half, half)))
    p_world = np.array([[0.1, 0.0, 0.0], [0.0, 0.2, 0.3]])
    p_base = xarm6.world_to_base_points(p_world, scene)
    np.testing.assert_allclose(p_base[0], [0.3, 0.2, 0.05], atol=1e-12)  # +x world = +y base
    np.testing.assert_allclose(xarm6.base_to_world_points(p_base, scene), p_world, atol=1e-12)
    q_world = np.array([[1.0, 0.0, 0.0, 0.0]])
    np.testing.assert_allclose(
        np.abs(xarm6.base_to_world_quaternions(xarm6.world_to_base_quaternions(q_world, scene), scene)),
        np.abs(q_world), atol=1e-12)


def test_scene_overrides_the_config_placement_and_table(xarm6):
    scene = Scene(objects=(), trajectory=Trajectory(np.zeros((2, 3))), table_z=0.1,
                  placement=Placement((0.5, 0.0, 0.0)))
    assert xarm6.table_z_for(scene) == 0.1 and xarm6.table_z_for(None) == 0.0
    np.testing.assert_allclose(xarm6.world_to_base_points(np.zeros(3), scene), [0.5, 0, 0])


def test_unknown_robot_name_lists_the_valid_ones():
    with pytest.raises(RobotError, match="valid robots: .*xarm6"):
        load_robot("kuka9000")


def test_a_urdf_that_does_not_parse_raises_robot_error(tmp_path):
    bad = tmp_path / "broken.urdf"
    bad.write_text("<robot name='x'><link name='a'></robot")
    with pytest.raises(RobotError, match="not a valid URDF"):
        load_robot(str(bad))


def test_a_config_naming_a_missing_frame_lists_the_valid_frames(tmp_path):
    text = (ROBOTS_DIR / "xarm6.toml").read_text().replace('tool_frame = "link_eef"', 'tool_frame = "gripper_tip"')
    text = text.replace('urdf = "xarm6.urdf"', f'urdf = "{ROBOTS_DIR / "xarm6.urdf"}"')
    cfg = tmp_path / "arm.toml"
    cfg.write_text(text)
    with pytest.raises(RobotError, match="'gripper_tip'.*valid frames: .*link6.*link_eef") as info:
        load_robot(str(cfg))
    assert "\n" not in str(info.value)


def test_a_config_asking_more_velocity_than_the_urdf_is_refused(tmp_path):
    text = (ROBOTS_DIR / "xarm6.toml").read_text().replace("max_velocity_rad_s = 2.14", "max_velocity_rad_s = 4.0")
    text = text.replace('urdf = "xarm6.urdf"', f'urdf = "{ROBOTS_DIR / "xarm6.urdf"}"')
    cfg = tmp_path / "fast.toml"
    cfg.write_text(text)
    with pytest.raises(RobotError, match="above the URDF limit"):
        load_robot(str(cfg))


def test_a_bare_urdf_loads_with_defaults(tmp_path):
    urdf = tmp_path / "arm.urdf"
    urdf.write_text((ROBOTS_DIR / "xarm6.urdf").read_text())
    robot = load_robot(str(urdf))
    assert robot.config.tool_frame == "link_eef" and robot.nq == 6


def test_a_tool_offset_adds_a_tcp_frame(tmp_path):
    text = (ROBOTS_DIR / "xarm6.toml").read_text().replace("tool_offset_m = [0.0, 0.0, 0.0]", "tool_offset_m = [0.0, 0.0, 0.172]")
    text = text.replace('urdf = "xarm6.urdf"', f'urdf = "{ROBOTS_DIR / "xarm6.urdf"}"')
    cfg = tmp_path / "gripper.toml"
    cfg.write_text(text)
    robot = load_robot(str(cfg))
    flange = robot.link_poses(robot.home_q)["link_eef"][0]
    np.testing.assert_allclose(robot.fk(robot.home_q)[0], flange + [0, 0, -0.172], atol=1e-4)
