"""The robot stage the app calls: a scene's trajectory in, a timed joint trajectory out.

Why it is built this way: the steps run cheapest-refusal first, and each one refuses with
`InfeasibleTrajectory(index, reason)` so the dialogue can keep the previous trajectory
and tell the person which waypoint to fix:
1. workspace and clearance of the waypoints' tool points (world frame, no kinematics);
2. IK of every waypoint (`ik.solve_waypoints`), the tool held at the trajectory's
   orientations or, without them, at the home pose's (tool pointing down); then the
   arm's links (`checks.LinkSpheres`) at each waypoint's solution: table and clearances;
3. Ruckig timing (`timing.time_waypoints`) at the nominal fraction of the limits, scaled
   in time by the speed scale s (velocity x s, acceleration x s^2, jerk x s^3, so the
   duration changes by 1 / s: "half the speed" takes twice as long), each capped at its
   hard limit (`speed_capped` says when; then the motion is faster by less than s);
4. joint limits, then the tool point and the link spheres at every sample of the timed
   trajectory (the earliest violation in time is reported).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from extract_chat.errors import InfeasibleTrajectory, UserInputError
from extract_chat.kinematics.arm import Robot
from extract_chat.kinematics.checks import LinkSpheres, first_link_violation, first_violation
from extract_chat.kinematics.ik import solve_waypoints
from extract_chat.kinematics.timing import JointTrajectory, time_waypoints
from extract_chat.scene import Scene, Trajectory

WAYPOINT_FK_TOLERANCE_M = 1e-3
"""Promise: FK of every waypoint's joint solution is within 1 mm of the waypoint (the IK
itself converges to 0.1 mm)."""
SAMPLE_TOLERANCE_M = 1e-3
"""Samples between waypoints may eat this much [m] of the table/clearance margins: the
joint-space motion bows slightly off the straight line between waypoints."""
MIN_SPEED_SCALE = 0.05
_SPHERES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def link_spheres(robot: Robot) -> LinkSpheres:
    """The robot's link spheres, built once per loaded robot (its config is frozen)."""
    spheres = _SPHERES.get(robot)
    if spheres is None:
        spheres = _SPHERES[robot] = LinkSpheres.from_robot(robot)
    return spheres


@dataclass(frozen=True)
class RobotPlan:
    """A feasible, timed motion for one trajectory.

    `waypoint_q` (N, nq) [rad]; `waypoint_times_s` (N,) when each waypoint is passed;
    `tool_positions_world` (M, 3) [m] FK of each sample; `speed_factor` (N,) fraction of
    the hard limits used at each waypoint; `max_path_deviation_m` is the largest distance
    of a sample's tool point from the straight segment between its two waypoints.
    """

    robot_name: str
    joint_trajectory: JointTrajectory
    waypoint_q: np.ndarray
    waypoint_times_s: np.ndarray
    tool_positions_world: np.ndarray
    max_fk_error_m: float
    max_orientation_error_rad: float
    max_path_deviation_m: float
    ik_iterations: dict
    speed_factor: np.ndarray
    speed_capped: bool
    notes: tuple[str, ...] = ()

    @property
    def duration_s(self) -> float:
        return self.joint_trajectory.duration_s


def max_speed_scale(robot: Robot) -> float:
    """The largest speed scale the hard limits allow in proportion: the scaled jerk
    (nominal fraction x s^3) reaches its limit first. Beyond it the planner is capped
    here, so a larger request is never slower than this one."""
    return float((1.0 / robot.config.nominal_speed_fraction) ** (1.0 / 3.0))


def speed_reached(robot: Robot, scene: Scene, trajectory: Trajectory) -> Trajectory:
    """The trajectory with its stored speed scale lowered to what the robot runs
    (`max_speed_scale`), so the next speed change acts on the motion that ran:
    "slower" after a capped "faster" really slows down. Used after planning by the chat
    and by `correct`, one place for both. LaTTe files (no speed scale) are unchanged."""
    if trajectory.speed is None or scene.source_format != "native":
        return trajectory
    scale = np.asarray(trajectory.speed, dtype=float)
    top = max_speed_scale(robot)
    if not np.any(scale > top):
        return trajectory
    return trajectory.with_speed(np.minimum(scale, top))


def _speed_scales(scene: Scene, trajectory: Trajectory, speed_scale) -> np.ndarray:
    n = len(trajectory)
    scales = np.ones(n)
    if trajectory.speed is not None and scene.source_format == "native":
        scales = scales * np.asarray(trajectory.speed, dtype=float)
    if speed_scale is not None:
        extra = np.asarray(speed_scale, dtype=float)
        if extra.ndim == 0:
            extra = np.full(n, float(extra))
        if extra.shape != (n,):
            raise UserInputError(f"speed scale: expected one number or {n} (one per waypoint), got {extra.shape}")
        if not np.all(np.isfinite(extra)):
            raise UserInputError("speed scale: values must be finite numbers")
        scales = scales * extra
    bad = np.flatnonzero(~(scales >= MIN_SPEED_SCALE))
    if bad.size:
        i = int(bad[0])
        raise InfeasibleTrajectory(i, f"speed scale {scales[i]:g} is too slow or not positive; use at least {MIN_SPEED_SCALE:g}")
    return scales


def _segment_distances(points: np.ndarray, seg: np.ndarray, waypoints: np.ndarray) -> np.ndarray:
    a, b = waypoints[seg], waypoints[np.minimum(seg + 1, len(waypoints) - 1)]
    ab = b - a
    denom = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-18)
    s = np.clip(np.einsum("ij,ij->i", points - a, ab) / denom, 0.0, 1.0)
    return np.linalg.norm(points - (a + s[:, None] * ab), axis=1)


def plan_trajectory(
    robot: Robot,
    scene: Scene,
    trajectory: Trajectory | None = None,
    *,
    speed_scale: float | np.ndarray | None = None,
    rate_hz: float = 100.0,
) -> RobotPlan:
    """Plan `trajectory` (default: the scene's) for `robot`; raises `InfeasibleTrajectory`.

    `speed_scale` (one number or one per waypoint; 1 = nominal, 2 = twice as fast)
    multiplies a native scene's per-waypoint `trajectory.speed`.
    """
    traj = scene.trajectory if trajectory is None else trajectory
    if not (rate_hz > 0 and np.isfinite(rate_hz)):
        raise UserInputError(f"rate: expected a positive number of Hz, got {rate_hz!r}")
    cfg = robot.config
    table_z = robot.table_z_for(scene)
    check = dict(table_z_m=table_z, table_margin_m=cfg.table_margin_m, clearance_margin_m=cfg.clearance_margin_m)
    link_check = dict(table_z_m=table_z, table_margin_m=cfg.link_table_margin_m,
                      clearance_margin_m=cfg.link_clearance_margin_m)
    spheres = link_spheres(robot)
    points_world = np.asarray(traj.positions, dtype=float)

    # 1. Waypoints in the workspace.
    violation = first_violation(points_world, scene, **check)
    if violation is not None:
        raise InfeasibleTrajectory(violation.row, violation.reason)

    # 2. IK, tool orientation held.
    points_base = robot.world_to_base_points(points_world, scene)
    if traj.orientations is not None:
        rotations = [pin.XYZQUATToSE3(np.r_[0, 0, 0, qb]).rotation
                     for qb in robot.world_to_base_quaternions(traj.orientations, scene)]
    else:
        down = robot.tool_pose_base(robot.home_q).rotation
        rotations = [down] * len(points_base)
    targets = [pin.SE3(r, p) for r, p in zip(rotations, points_base, strict=True)]
    ik = solve_waypoints(robot, targets)  # converged to 0.1 mm, within WAYPOINT_FK_TOLERANCE_M
    violation = first_link_violation(robot.base_to_world_points(spheres.centres_base(ik.q), scene), spheres, scene, **link_check)
    if violation is not None:
        raise InfeasibleTrajectory(violation.row, f"at this waypoint {violation.reason}")

    # 3. Timing.
    scales = _speed_scales(scene, traj, speed_scale)
    nominal = cfg.nominal_speed_fraction
    top = max_speed_scale(robot)
    capped = scales > top * (1 + 1e-9)
    notes: list[str] = []
    if capped.any():
        idx = np.flatnonzero(capped)
        notes.append(f"speed scale capped to {top:.2f} (the robot's hard limits) at {idx.size} of "
                     f"{len(scales)} waypoints (first: {int(idx[0])})")
    s_eff = np.minimum(scales, top)
    factor, acc_factor, jerk_factor = (np.minimum(nominal * s_eff**p, 1.0) for p in (1, 2, 3))
    timed = time_waypoints(
        ik.q, joint_names=robot.joint_names, max_velocity_rad_s=cfg.max_velocity_rad_s,
        max_acceleration_rad_s2=cfg.max_acceleration_rad_s2, max_jerk_rad_s3=cfg.max_jerk_rad_s3,
        speed_factor=factor, rate_hz=rate_hz, acceleration_factor=acc_factor, jerk_factor=jerk_factor,
    )
    jt = timed.trajectory

    # 4. The sampled motion: joint limits and workspace.
    def nearest_waypoint(t: float) -> int:
        return int(np.argmin(np.abs(timed.waypoint_times_s - t)))

    outside = np.flatnonzero(((jt.positions < robot.lower - 1e-9) | (jt.positions > robot.upper + 1e-9)).any(axis=1))
    if outside.size:
        k = int(outside[0])
        j = int(np.argmax(np.maximum(robot.lower - jt.positions[k], jt.positions[k] - robot.upper)))
        t = float(jt.times_s[k])
        raise InfeasibleTrajectory(nearest_waypoint(t), f"{robot.joint_names[j]} would pass its joint limit between waypoints", time_s=t)
    tool_world = robot.base_to_world_points(robot.tool_positions_base(jt.positions), scene)
    violation = first_violation(tool_world, scene, tolerance_m=SAMPLE_TOLERANCE_M, **check)
    link_violation = first_link_violation(robot.base_to_world_points(spheres.centres_base(jt.positions), scene),
                                          spheres, scene, tolerance_m=SAMPLE_TOLERANCE_M, **link_check)
    if link_violation is not None and (violation is None or link_violation.row < violation.row):
        t = float(jt.times_s[link_violation.row])
        raise InfeasibleTrajectory(nearest_waypoint(t), f"between waypoints {link_violation.reason}", time_s=t)
    if violation is not None:
        t = float(jt.times_s[violation.row])
        raise InfeasibleTrajectory(nearest_waypoint(t), f"between waypoints the tool comes {violation.reason}", time_s=t)
    seg = np.clip(np.searchsorted(timed.waypoint_times_s, jt.times_s, side="right") - 1, 0, len(points_world) - 2)
    deviation = float(_segment_distances(tool_world, seg, points_world).max())
    tool_world.setflags(write=False)
    factor.setflags(write=False)
    iters = ik.iterations
    return RobotPlan(
        robot_name=robot.name,
        joint_trajectory=jt,
        waypoint_q=ik.q,
        waypoint_times_s=timed.waypoint_times_s,
        tool_positions_world=tool_world,
        max_fk_error_m=ik.max_position_error_m,
        max_orientation_error_rad=ik.max_orientation_error_rad,
        max_path_deviation_m=deviation,
        ik_iterations={"first": int(iters[0]), "mean": float(iters.mean()),
                       "mean_warm": float(iters[1:].mean()), "max": int(iters.max()), "total": int(iters.sum())},
        speed_factor=factor,
        speed_capped=bool(capped.any()),
        notes=tuple(notes),
    )
