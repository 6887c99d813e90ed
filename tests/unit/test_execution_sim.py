"""The MuJoCo backend: real physics, real Pinocchio plans, the bundled scenes and robots."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from extract_chat.execution.backend import (
    COMPLETED,
    CTRL_C,
    INTERRUPTED,
    STOPPED,
    TOUCHED,
    Progress,
    RunReport,
    StopSignal,
    run_to_report,
)
from extract_chat.formats.scene_files import load_scene
from extract_chat.kinematics.plan import plan_trajectory
from extract_chat.kinematics.robot import load_robot
from extract_chat.scene import SceneObject

ROOT = Path(__file__).resolve().parents[2]
TRACKING_GOAL_M = 0.005


@pytest.fixture(scope="module")
def demo():
    from extract_chat.execution.sim import SimBackend

    scene = load_scene(ROOT / "scenes" / "demo.json")
    robot = load_robot("xarm6")
    return scene, robot, plan_trajectory(robot, scene), SimBackend(robot, scene)


def test_demo_runs_cleanly_with_progress_then_one_report(demo):
    scene, robot, plan, backend = demo
    items = list(backend.execute(plan))
    *progress, report = items
    assert isinstance(report, RunReport) and all(isinstance(p, Progress) for p in progress)
    assert len(progress) == len(plan.joint_trajectory)
    times = [p.time_s for p in progress]
    assert times == sorted(times) and progress[-1].fraction == 1.0
    assert report.outcome == COMPLETED and report.exit_code == 0
    assert report.contacts == () and report.bug is None
    assert 0 < report.max_tracking_error_m <= TRACKING_GOAL_M
    assert report.ran_s == pytest.approx(plan.duration_s)
    np.testing.assert_allclose(report.final_tool_position_world, plan.tool_positions_world[-1], atol=TRACKING_GOAL_M)
    assert any("base link" in e for e in report.excluded) and any("adjacent" in e for e in report.excluded)
    assert report.summary().startswith(f"ran {plan.duration_s:.1f} s in simulation: no contact, largest tracking error")


def test_the_tracking_figure_is_physics_not_copied_set_points(demo):
    """A set-point jump the arm cannot follow in one sample shows up as tracking error."""
    scene, robot, plan, backend = demo
    jt = plan.joint_trajectory
    jumped = jt.positions.copy()
    k = len(jumped) // 2
    jumped[k:, 1] += 0.05  # the shoulder steps by 0.05 rad (~2 cm at the tool) in one sample
    tool = robot.base_to_world_points(robot.tool_positions_base(jumped), scene)
    bad = replace(plan, joint_trajectory=replace(jt, positions=jumped), tool_positions_world=tool)
    report = run_to_report(backend.execute(bad))
    assert report.max_tracking_error_m > 0.01
    assert jt.times_s[k] <= report.max_tracking_error_time_s <= jt.times_s[k] + 0.05


def test_measured_joints_follow_the_plan_at_each_sample(demo):
    scene, robot, plan, backend = demo
    report = run_to_report(backend.execute(plan))
    assert report.measured_q.shape == plan.joint_trajectory.positions.shape
    err = np.abs(report.measured_q - plan.joint_trajectory.positions).max()
    assert 0 < err < 0.02


def test_an_object_the_planner_did_not_know_is_touched_and_reported_as_a_bug(demo):
    from extract_chat.execution.sim import SimBackend

    scene, robot, plan, _ = demo
    middle = plan.tool_positions_world[len(plan.tool_positions_world) // 2]
    hidden = replace(scene, objects=(*scene.objects, SceneObject("teapot", middle + [0, 0, 0.06], radius_m=0.05)))
    report = run_to_report(SimBackend(robot, hidden).execute(plan))
    assert report.outcome == TOUCHED and report.exit_code == 5
    touched = {c.other for c in report.contacts}
    assert "'teapot'" in touched
    first = next(c for c in report.contacts if c.other == "'teapot'")
    assert first.link.startswith("link") and first.max_depth_m > 0
    assert 0 < first.start_s <= first.deepest_s <= first.end_s <= plan.duration_s
    assert "BUG" in report.summary() and "teapot" in report.bug


def test_a_table_higher_than_planned_is_touched(demo):
    from extract_chat.execution.sim import SimBackend

    scene, robot, plan, _ = demo
    lowest = float(plan.tool_positions_world[:, 2].min())
    report = run_to_report(SimBackend(robot, replace(scene, table_z=lowest + 0.01)).execute(plan))
    assert report.outcome == TOUCHED
    assert any(c.other == "the table" for c in report.contacts)


def test_a_stop_request_ends_the_run_early_with_exit_5(demo):
    scene, robot, plan, backend = demo
    stop = StopSignal()

    def on_progress(p):
        if p.fraction > 0.3:
            stop.request("Stop key")

    report = run_to_report(backend.execute(plan, stop=stop), on_progress)
    assert report.outcome == STOPPED and report.exit_code == 5 and report.stop_reason == "Stop key"
    assert 0.3 * plan.duration_s < report.ran_s < 0.5 * plan.duration_s
    assert len(report.measured_times_s) < len(plan.joint_trajectory)
    assert report.summary().startswith("stopped after")


def test_ctrl_c_reason_gives_exit_130(demo):
    scene, robot, plan, backend = demo
    stop = StopSignal()
    stop.request(CTRL_C)
    stop.request("a later reason")  # the first reason stays
    report = run_to_report(backend.execute(plan, stop=stop))
    assert report.outcome == INTERRUPTED and report.exit_code == 130 and report.ran_s == 0.0


def test_feeding_runs_cleanly_and_the_spoon_follows_the_scoop_orientations():
    from extract_chat.execution.sim import SimBackend

    scene = load_scene(ROOT / "scenes" / "feeding.json")
    robot = load_robot("xarm6")
    plan = plan_trajectory(robot, scene)
    report = run_to_report(SimBackend(robot, scene).execute(plan))
    assert report.outcome == COMPLETED and report.contacts == ()
    assert report.max_tracking_error_m <= TRACKING_GOAL_M
    assert any("bowl" in e and "mouth" in e for e in report.excluded)
    # The measured spoon orientation at each waypoint's time against the scene's own.
    times = report.measured_times_s
    wanted = robot.world_to_base_quaternions(scene.trajectory.orientations, scene)
    tilt = []
    for t_wp, q_wanted in zip(plan.waypoint_times_s, wanted, strict=True):
        k = int(np.argmin(np.abs(times - t_wp)))
        _, q_meas = robot.fk(report.measured_q[k])
        tilt.append(2 * math.acos(min(1.0, abs(float(np.dot(q_meas, q_wanted))))))
    assert max(tilt) < math.radians(1.0)
    # and the scoop really turns the spoon (the check above is not trivially met)
    spread = [2 * math.acos(min(1.0, abs(float(np.dot(wanted[0], q))))) for q in wanted]
    assert max(spread) > math.radians(10)


@pytest.mark.parametrize("name", ["ur5", "panda", "xarm7"])
def test_example_robot_data_arms_load_with_meshes_and_run_the_demo(name):
    from extract_chat.execution.sim import SimBackend

    scene = load_scene(ROOT / "scenes" / "demo.json")
    robot = load_robot(name)
    plan = plan_trajectory(robot, scene)
    backend = SimBackend(robot, scene)
    assert any(t == 7 for t in backend.sim.model.geom_type)  # mesh geoms: the real link shapes
    report = run_to_report(backend.execute(plan))
    assert report.outcome == COMPLETED and report.contacts == ()
    assert report.max_tracking_error_m <= TRACKING_GOAL_M


def test_a_robot_that_does_not_load_in_mujoco_is_refused_in_one_line(tmp_path):
    from extract_chat.execution.sim import SimBackend, SimulatorError

    urdf = (ROOT / "robots" / "xarm6.urdf").read_text()
    broken = urdf.replace('<geometry><cylinder radius="0.045" length="0.1"/></geometry>',
                          '<geometry><mesh filename="missing/elbow.stl"/></geometry>', 1)
    assert broken != urdf
    path = tmp_path / "xarm6.urdf"
    path.write_text(broken)
    (tmp_path / "xarm6.toml").write_text((ROOT / "robots" / "xarm6.toml").read_text())
    robot = load_robot(path)  # Pinocchio reads only the kinematics: it loads
    scene = load_scene(ROOT / "scenes" / "demo.json")
    with pytest.raises(SimulatorError) as err:
        SimBackend(robot, scene)
    message = str(err.value)
    assert "\n" not in message and "does not load in the MuJoCo simulator" in message
    assert err.value.exit_code == 2


def test_objects_are_spheres_or_boxes_of_their_size_and_the_table_a_box(demo):
    import mujoco

    from extract_chat.execution.sim import SimModel

    scene, robot, _, _ = demo
    crate = SceneObject("crate", np.array([0.3, 0.3, 0.05]), extents_m=(0.2, 0.1, 0.1))
    sim = SimModel(robot, replace(scene, objects=(*scene.objects, crate)))
    m = sim.model
    by_label = {label: g for g, label in enumerate(sim.geom_label)}
    box = by_label["'crate'"]
    assert m.geom_type[box] == mujoco.mjtGeom.mjGEOM_BOX
    np.testing.assert_allclose(m.geom_size[box], [0.1, 0.05, 0.05])
    np.testing.assert_allclose(m.geom_pos[box], robot.world_to_base_points(crate.position, scene))
    cup = by_label["'cup'"]
    assert m.geom_type[cup] == mujoco.mjtGeom.mjGEOM_SPHERE and m.geom_size[cup][0] == pytest.approx(0.04)
    table = by_label["the table"]
    assert m.geom_type[table] == mujoco.mjtGeom.mjGEOM_BOX
    top = m.geom_pos[table][2] + m.geom_size[table][2]
    assert top == pytest.approx(robot.world_to_base_points(np.zeros(3), scene)[2])  # the table top at z = 0
    assert not sim.is_robot[[box, cup, table]].any() and sim.is_robot.sum() == 7
