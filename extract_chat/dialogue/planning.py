"""The robot stage of a session: a trajectory's joint plan, or why the robot cannot do it.

Without a robot there is no plan (Cartesian only). The planner is injectable so tests
and benches can stand in for `kinematics.plan.plan_trajectory`.
"""

from __future__ import annotations

from types import MappingProxyType
from typing import TYPE_CHECKING

from extract_chat.dialogue.history import Snapshot
from extract_chat.errors import InfeasibleTrajectory
from extract_chat.scene import Trajectory

if TYPE_CHECKING:
    from extract_chat.dialogue.engine import Session


def plan(session: Session, trajectory: Trajectory):
    """The robot's plan for the trajectory (None without a robot); raises InfeasibleTrajectory."""
    if session.robot is None:
        return None
    if session._planner is not None:
        return session._planner(session.robot, session.scene, trajectory, rate_hz=session.rate_hz)
    from extract_chat.kinematics.plan import plan_trajectory

    return plan_trajectory(session.robot, session.scene, trajectory, rate_hz=session.rate_hz)


def reached(session: Session, trajectory: Trajectory) -> Trajectory:
    """After a plan: the trajectory with the speed scale the robot actually runs stored
    (`kinematics.plan.speed_reached`); unchanged without a robot."""
    if session.robot is None:
        return trajectory
    from extract_chat.kinematics.plan import speed_reached

    return speed_reached(session.robot, session.scene, trajectory)


def plan_or_problem(session: Session, trajectory: Trajectory):
    """(plan, None), or (None, why the robot cannot execute it)."""
    try:
        return plan(session, trajectory), None
    except InfeasibleTrajectory as err:
        return None, str(err)


def initial_snapshot(session: Session) -> Snapshot:
    """The scene's own trajectory, planned for the session's robot (a problem is kept, not raised)."""
    result, problem = plan_or_problem(session, session.scene.trajectory)
    return Snapshot(session.scene.trajectory, MappingProxyType({}), result, "initial", problem)
