"""Inverse kinematics for a chain of waypoints: damped least squares in Pinocchio.

Why it is built this way:
- Waypoints come close together, so each one starts from the previous solution (the
  first from the home pose): a Gauss-Newton step with a little damping then lands in
  1-3 iterations, and the arm stays on one branch (no elbow or wrist flips).
- The error is taken in the base frame (`LOCAL_WORLD_ALIGNED` Jacobian): position
  error [m] and the rotation vector `log3(R_target R^T)` [rad]. Steps are capped per
  joint and the result clipped to the joint limits after every step (projection).
- A warm start that fails gets one retry from the home pose; a solution that jumps more
  than `max_joint_step_rad` from its neighbour is retried by walking through a few
  interpolated poses; only then is the waypoint declared infeasible, with the distance
  to the closest pose the solver reached as the reason.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from extract_chat.errors import InfeasibleTrajectory
from extract_chat.kinematics.arm import Robot

POSITION_TOLERANCE_M = 1e-6
"""A waypoint is reached when the tool is within this distance [m] (0.1 mm)."""
ORIENTATION_TOLERANCE_RAD = 1e-5
"""... and its orientation within this angle [rad] (0.06 deg)."""
MAX_ITERATIONS = 100
DAMPING = 1e-4
"""Damping lambda^2 of the least squares step: small, it only tames singular directions."""
MAX_STEP_PER_ITERATION_RAD = 0.3
CONTINUATION_STEPS = 4
"""Interpolated poses walked through when a waypoint's solution jumps too far."""


@dataclass(frozen=True)
class PoseSolution:
    """One solve: joint angles, iterations taken, remaining errors [m] and [rad]."""

    q: np.ndarray
    iterations: int
    position_error_m: float
    orientation_error_rad: float

    @property
    def converged(self) -> bool:
        return self.position_error_m <= POSITION_TOLERANCE_M and self.orientation_error_rad <= ORIENTATION_TOLERANCE_RAD


def solve_pose(robot: Robot, target_base: pin.SE3, q_seed: np.ndarray, *, max_iterations: int = MAX_ITERATIONS) -> PoseSolution:
    """Joint angles putting the tool at `target_base` (tool pose in the base frame).

    Returns the last iterate even when it did not converge (check `.converged`); the
    errors then say how far the closest pose found is.
    """
    model, data, fid = robot.model, robot.data, robot.tool_frame_id
    lower, upper = robot.lower, robot.upper
    q = np.clip(np.array(q_seed, dtype=float), lower, upper)
    p_target, r_target = target_base.translation, target_base.rotation
    eye6 = np.eye(6)
    best = None
    for it in range(max_iterations + 1):
        jac = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        m = data.oMf[fid]
        e_pos = p_target - m.translation
        e_rot = pin.log3(r_target @ m.rotation.T)
        pos_err, rot_err = float(np.linalg.norm(e_pos)), float(np.linalg.norm(e_rot))
        if best is None or pos_err + 0.1 * rot_err < best.position_error_m + 0.1 * best.orientation_error_rad:
            best = PoseSolution(q.copy(), it, pos_err, rot_err)
        if pos_err <= POSITION_TOLERANCE_M and rot_err <= ORIENTATION_TOLERANCE_RAD:
            return PoseSolution(q, it, pos_err, rot_err)
        if it == max_iterations:
            break
        err = np.concatenate([e_pos, e_rot])
        dq = jac.T @ np.linalg.solve(jac @ jac.T + DAMPING * eye6, err)
        biggest = float(np.abs(dq).max())
        if biggest > MAX_STEP_PER_ITERATION_RAD:
            dq *= MAX_STEP_PER_ITERATION_RAD / biggest
        q = np.clip(q + dq, lower, upper)
    return PoseSolution(best.q, max_iterations, best.position_error_m, best.orientation_error_rad)


@dataclass(frozen=True)
class WaypointSolutions:
    """Joint angles (N, nq) for N waypoints, iterations per waypoint, worst errors."""

    q: np.ndarray
    iterations: np.ndarray
    max_position_error_m: float
    max_orientation_error_rad: float


def _interpolate(a: pin.SE3, b: pin.SE3, s: float) -> pin.SE3:
    rot = a.rotation @ pin.exp3(s * pin.log3(a.rotation.T @ b.rotation))
    return pin.SE3(rot, (1 - s) * a.translation + s * b.translation)


def _reason_unreached(robot: Robot, sol: PoseSolution) -> str:
    at_limit = [robot.joint_names[j] for j in np.flatnonzero(
        (sol.q <= robot.lower + 1e-6) | (sol.q >= robot.upper - 1e-6))]
    limit_note = f" ({', '.join(at_limit)} at its limit)" if at_limit else ""
    if sol.position_error_m > POSITION_TOLERANCE_M:
        return (f"out of reach: {sol.position_error_m:.3f} m from the closest reachable pose "
                f"with the tool held{limit_note}")
    return (f"the tool cannot keep its orientation here: off by "
            f"{np.degrees(sol.orientation_error_rad):.1f} deg{limit_note}")


def solve_waypoints(robot: Robot, targets_base: list[pin.SE3], *, q_start: np.ndarray | None = None) -> WaypointSolutions:
    """Solve every waypoint in order, warm-started; raises `InfeasibleTrajectory(index, reason)`.

    `q_start` seeds the first waypoint (default: the robot's home pose). Neighbouring
    solutions differ by at most `robot.config.max_joint_step_rad` on every joint.
    """
    home = np.array(robot.home_q, dtype=float)
    seed = home if q_start is None else np.asarray(q_start, dtype=float)
    max_step = robot.config.max_joint_step_rad
    qs = np.empty((len(targets_base), robot.nq))
    iters = np.zeros(len(targets_base), dtype=int)
    for i, target in enumerate(targets_base):
        sol = solve_pose(robot, target, seed)
        iters[i] = sol.iterations
        if not sol.converged:
            retry = solve_pose(robot, target, home)
            iters[i] += retry.iterations
            if not retry.converged:
                best = min((sol, retry), key=lambda s: s.position_error_m + 0.1 * s.orientation_error_rad)
                raise InfeasibleTrajectory(i, _reason_unreached(robot, best))
            sol = retry
        if i > 0:
            jump = np.abs(sol.q - qs[i - 1])
            if jump.max() > max_step:
                # Walk from the previous waypoint through interpolated poses to stay on its branch.
                q = qs[i - 1]
                walked = True
                for k in range(1, CONTINUATION_STEPS + 1):
                    step_sol = solve_pose(robot, _interpolate(targets_base[i - 1], target, k / CONTINUATION_STEPS), q)
                    iters[i] += step_sol.iterations
                    if not step_sol.converged:
                        walked = False
                        break
                    q = step_sol.q
                if walked and np.abs(q - qs[i - 1]).max() <= max_step:
                    sol = PoseSolution(q, int(iters[i]), step_sol.position_error_m, step_sol.orientation_error_rad)
                else:
                    j = int(np.argmax(jump))
                    raise InfeasibleTrajectory(
                        i,
                        f"the arm would have to swing {robot.joint_names[j]} by {jump[j]:.2f} rad from "
                        f"waypoint {i - 1} (limit {max_step:g} rad): too far apart or through a singularity",
                    )
        qs[i] = sol.q
        seed = sol.q
    # Recompute the final errors on the kept solutions.
    pos_err, rot_err = 0.0, 0.0
    for q, target in zip(qs, targets_base, strict=True):
        m = robot.tool_pose_base(q)
        pos_err = max(pos_err, float(np.linalg.norm(m.translation - target.translation)))
        rot_err = max(rot_err, float(np.linalg.norm(pin.log3(target.rotation @ m.rotation.T))))
    qs.setflags(write=False)
    return WaypointSolutions(qs, iters, pos_err, rot_err)
