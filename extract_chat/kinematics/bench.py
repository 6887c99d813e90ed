"""Timing of the robot stage on the xArm6, for `extract-chat bench`.

Measures IK (all waypoints, warm-started) and Ruckig timing separately on a smooth
demo path over the table, 40 and 200 waypoints, with `time.perf_counter`.
"""

from __future__ import annotations

import time

import numpy as np
import pinocchio as pin

from extract_chat.kinematics.ik import solve_waypoints
from extract_chat.kinematics.robot import load_robot
from extract_chat.kinematics.timing import time_waypoints


def demo_path_world(n: int) -> np.ndarray:
    """A smooth (n, 3) path [m] in the xArm6 demo world frame (inside the reachable box)."""
    s = np.linspace(0.0, 1.0, n)
    return np.c_[-0.12 + 0.24 * s, 0.2 * np.sin(np.pi * s) - 0.1, 0.15 + 0.08 * np.sin(2 * np.pi * s)]


def _percentiles(samples_ms: list[float]) -> dict:
    return {"p50": float(np.percentile(samples_ms, 50)), "p90": float(np.percentile(samples_ms, 90))}


def bench_kinematics(repeats: int = 20) -> dict:
    """p50/p90 milliseconds of IK and of timing for 40 and 200 waypoints; mean IK iterations."""
    robot = load_robot("xarm6")
    cfg = robot.config
    down = robot.tool_pose_base(robot.home_q).rotation
    out: dict = {"ik_ms": {}, "timing_ms": {}, "total_ms": {}}
    warm_iterations: list[float] = []
    for n in (40, 200):
        targets = [pin.SE3(down, p) for p in robot.world_to_base_points(demo_path_world(n))]
        factor = np.full(n, cfg.nominal_speed_fraction)
        ik_ms, timing_ms, total_ms = [], [], []
        for _ in range(max(1, repeats)):
            t0 = time.perf_counter()
            sol = solve_waypoints(robot, targets)
            t1 = time.perf_counter()
            time_waypoints(
                sol.q, joint_names=robot.joint_names, max_velocity_rad_s=cfg.max_velocity_rad_s,
                max_acceleration_rad_s2=cfg.max_acceleration_rad_s2, max_jerk_rad_s3=cfg.max_jerk_rad_s3,
                speed_factor=factor,
            )
            t2 = time.perf_counter()
            ik_ms.append((t1 - t0) * 1e3)
            timing_ms.append((t2 - t1) * 1e3)
            total_ms.append((t2 - t0) * 1e3)
            warm_iterations.extend(sol.iterations[1:].tolist())
        out["ik_ms"][str(n)] = _percentiles(ik_ms)
        out["timing_ms"][str(n)] = _percentiles(timing_ms)
        out["total_ms"][str(n)] = _percentiles(total_ms)
    out["ik_iterations_mean"] = float(np.mean(warm_iterations))
    return out
