"""Link spheres: the arm's links against the table and objects, with the real Pinocchio."""

from __future__ import annotations

import re

import numpy as np
import pinocchio as pin
import pytest

from extract_chat.errors import InfeasibleTrajectory, RobotError
from extract_chat.formats.scene_files import load_scene
from extract_chat.kinematics.bench import demo_path_world
from extract_chat.kinematics.checks import TOOL_END_ZONE_M, first_link_violation
from extract_chat.kinematics.plan import link_spheres, plan_trajectory
from extract_chat.kinematics.robot import ROBOTS_DIR, load_robot
from extract_chat.resources import data_dir
from extract_chat.scene import Frame, Scene, SceneObject, Trajectory

XARM_FRAME = Frame(right=(0, -1, 0), forward=(1, 0, 0), up=(0, 0, 1))
ELBOW_LOW_Q = np.array([0.0, 1.5, -3.039, 0.0, 0.0, 0.0])
"""xArm6 leaning far forward, forearm folded up: the elbow sphere's bottom at 0.184 m,
the tool at 0.373 m above the base plane."""
WRIST_LOW_Q = np.array([0.0, 0.998, -0.886, 0.0, -1.69, 0.0])
"""xArm6 tool 0.10 m above the table but pointing sideways: the wrist sphere 2.3 cm under it."""


@pytest.fixture(scope="module")
def xarm6():
    return load_robot("xarm6")


def make_scene(points, objects=(), **kw) -> Scene:
    return Scene(objects=tuple(objects), trajectory=Trajectory(np.asarray(points, dtype=float)), frame=XARM_FRAME, **kw)


def centres_world(robot, q, scene=None):
    return robot.base_to_world_points(link_spheres(robot).centres_base(np.atleast_2d(q)), scene)


def check(robot, q, scene, **kw):
    cfg = robot.config
    args = dict(table_z_m=robot.table_z_for(scene), table_margin_m=cfg.link_table_margin_m,
                clearance_margin_m=cfg.link_clearance_margin_m) | kw
    return first_link_violation(centres_world(robot, q, scene), link_spheres(robot), scene, **args)


@pytest.mark.parametrize("name", ["xarm6", "ur5", "panda", "xarm7"])
def test_vectorised_sphere_centres_equal_pinocchio_forward_kinematics(name):
    robot = load_robot(name)
    spheres = link_spheres(robot)
    qs = np.random.default_rng(7).uniform(np.maximum(robot.lower, -3.0), np.minimum(robot.upper, 3.0), (25, robot.nq))
    got = spheres.centres_base(qs)
    data = robot.model.createData()
    for k, q in enumerate(qs):
        pin.forwardKinematics(robot.model, data, q)
        want = np.array([data.oMi[int(j)].act(p) for j, p in zip(spheres.joint, spheres.local_m, strict=True)])
        np.testing.assert_allclose(got[k], want, atol=1e-12)


@pytest.mark.parametrize("name", ["xarm6", "ur5", "panda", "xarm7"])
def test_spheres_along_a_link_are_at_most_one_radius_apart(name):
    robot = load_robot(name)
    spheres = link_spheres(robot)
    home = spheres.centres_base(robot.home_q)[0]
    for link in range(len(spheres.link_names)):
        rows = np.flatnonzero((spheres.link == link) & (spheres.joint == spheres.joint[spheres.link == link][0]))
        steps = np.linalg.norm(np.diff(home[rows], axis=0), axis=1)
        assert np.all(steps <= spheres.radius_m + 1e-9)


def test_base_first_link_and_tool_end_are_left_out(xarm6):
    spheres = link_spheres(xarm6)
    assert "link_base" not in spheres.link_names and "link1" not in spheres.link_names
    assert {"link2", "link3", "link4"} <= set(spheres.link_names)
    home = spheres.centres_base(xarm6.home_q)[0]
    tool = xarm6.tool_positions_base(xarm6.home_q[None])[0]
    assert np.linalg.norm(home - tool, axis=1).min() >= TOOL_END_ZONE_M


def test_an_elbow_under_the_table_is_refused_naming_the_link(xarm6):
    scene = make_scene(demo_path_world(4), table_z=0.2)  # the table top 0.2 m up the base column
    assert xarm6.tool_positions_base(ELBOW_LOW_Q[None])[0, 2] > 0.3  # the tool itself is well above
    violation = check(xarm6, np.stack([xarm6.home_q, ELBOW_LOW_Q]), scene)
    assert violation is not None and violation.row == 1
    assert violation.reason.startswith("the elbow (link3) would pass 0.016 m below the table")


def test_a_wrist_under_the_table_is_refused_though_the_tool_is_above_it(xarm6):
    scene = make_scene(demo_path_world(4))
    assert xarm6.tool_positions_base(WRIST_LOW_Q[None])[0, 2] > 0.1
    violation = check(xarm6, WRIST_LOW_Q, scene)
    assert violation is not None and "the wrist (link4) would pass 0.023 m below the table" in violation.reason
    assert check(xarm6, xarm6.home_q, scene) is None


def test_the_tool_end_may_go_as_low_as_the_tool_check_allows(xarm6):
    # Tool pointing down 3 cm above the table (the tool's own margin is 2 cm): the flange
    # *is* the tool point on the xArm6, so its link sphere must not refuse this.
    scene = make_scene([[0.0, -0.1, 0.03], [0.05, -0.1, 0.03]])
    plan = plan_trajectory(xarm6, scene)
    assert check(xarm6, plan.waypoint_q, scene) is None


def a_forearm_object(robot, q, name="lamp", scene=None):
    spheres = link_spheres(robot)
    c = centres_world(robot, q, scene)[0]
    forearm = np.flatnonzero(np.array(spheres.link_names)[spheres.link] == "link3")
    return SceneObject(name, c[forearm[len(forearm) // 2]], radius_m=0.01)


def test_a_link_sphere_inside_an_object_clearance_is_refused_at_the_waypoint(xarm6):
    points = demo_path_world(8)
    free = plan_trajectory(xarm6, make_scene(points))
    lamp = a_forearm_object(xarm6, free.waypoint_q[5])
    assert np.linalg.norm(points - lamp.position, axis=1).min() > 0.1  # the tool keeps clear of it
    with pytest.raises(InfeasibleTrajectory, match=r"at this waypoint the (elbow \(link3\)|wrist \(link4\)) would pass through the clearance of 'lamp'") as info:
        plan_trajectory(xarm6, make_scene(points, [lamp]))
    assert info.value.index <= 5 and info.value.time_s is None
    # from the lamp's surface, as every closest approach a reply gives (it said "from its centre")
    assert re.search(r": \d\.\d{3} m (from the lamp's surface|inside the lamp's bounding sphere) "
                     r"\(its 0\.\d\d m link sphere\), needs 0\.\d{3} m", str(info.value)), str(info.value)


def test_a_link_passing_through_an_object_between_waypoints_is_refused_with_its_time(xarm6):
    # Two waypoints either side of the base (joint1 turns 0.49 rad): the wrist sweeps an
    # arc; a point-like lamp where the wrist is halfway is clear of it at both waypoints.
    yaw = 0.245
    points = [[0.4 * np.cos(yaw) - 0.4, side * 0.4 * np.sin(yaw), 0.2] for side in (-1, 1)]
    free = plan_trajectory(xarm6, make_scene(points))
    jt = free.joint_trajectory
    mid = len(jt) // 2
    halfway = centres_world(xarm6, jt.positions[mid])[0]
    at_waypoints = centres_world(xarm6, free.waypoint_q)
    clear_of_waypoints = [np.linalg.norm(at_waypoints - c, axis=2).min() for c in halfway]
    lamp = SceneObject("lamp", halfway[int(np.argmax(clear_of_waypoints))], radius_m=0.0)
    assert check(xarm6, free.waypoint_q, make_scene(points, [lamp])) is None  # both waypoints clear
    with pytest.raises(InfeasibleTrajectory, match=r"between waypoints the wrist \(link4\) would pass through the clearance of 'lamp'") as info:
        plan_trajectory(xarm6, make_scene(points, [lamp]))
    assert 0 < info.value.time_s < jt.times_s[mid]


def test_exempt_objects_are_ignored_by_the_link_check(xarm6):
    points = demo_path_world(8)
    free = plan_trajectory(xarm6, make_scene(points))
    lamp = a_forearm_object(xarm6, free.waypoint_q[5])
    scene = make_scene(points, [lamp], task_params={"clearance_exempt": ["lamp"]})
    assert check(xarm6, free.waypoint_q, scene) is None
    assert check(xarm6, free.waypoint_q, make_scene(points, [lamp])) is not None
    plan_trajectory(xarm6, scene)


@pytest.mark.parametrize("scene_file", ["demo.json", "feeding.json"])
def test_the_bundled_scenes_plan_with_the_link_check(scene_file):
    scene = load_scene(data_dir("scenes") / scene_file)
    robot = load_robot(scene.robot or "xarm6")
    plan = plan_trajectory(robot, scene)
    assert check(robot, plan.joint_trajectory.positions, scene) is None


def test_link_settings_are_validated(tmp_path):
    base = (ROBOTS_DIR / "xarm6.toml").read_text(encoding="utf-8").replace('urdf = "xarm6.urdf"', f'urdf = "{ROBOTS_DIR / "xarm6.urdf"}"')
    bad_radius = tmp_path / "bad_radius.toml"
    bad_radius.write_text(base.replace("link_radius_m = 0.05", "link_radius_m = -0.05"), encoding="utf-8")
    with pytest.raises(RobotError, match="link_radius_m"):
        load_robot(bad_radius)
    bad_word = tmp_path / "bad_word.toml"
    bad_word.write_text(base.replace('link3 = "the elbow"', 'link33 = "the elbow"'), encoding="utf-8")
    with pytest.raises(RobotError, match="link33.*valid links: link_base"):
        load_robot(bad_word)
    bigger = tmp_path / "bigger.toml"
    bigger.write_text(base.replace("link_radius_m = 0.05", "link_radius_m = 0.08"), encoding="utf-8")
    assert link_spheres(load_robot(bigger)).radius_m == 0.08
