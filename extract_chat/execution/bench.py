"""The simulator's speed on the demo, for `extract-chat bench`.

`sim_rt_factor` is simulated motion time per wall-clock second while the plan runs
(the p50 over repeats, model already built); building the MuJoCo model for a scene
(`sim_build_ms`) is paid once per scene and robot, and `sim_rt_factor_with_build`
counts it too. The run's own figures (tracking error, contacts) come along, so the
bench shows that the fast run is also a clean one.
"""

from __future__ import annotations

import time

import numpy as np


def bench_sim(repeats: int = 5) -> dict:
    from extract_chat.execution.backend import run_to_report
    from extract_chat.execution.sim import SimBackend
    from extract_chat.formats.scene_files import load_scene
    from extract_chat.kinematics.plan import plan_trajectory
    from extract_chat.kinematics.robot import load_robot
    from extract_chat.resources import default_scene_for

    scene = load_scene(default_scene_for("manipulation"))
    robot = load_robot(scene.robot or "xarm6")
    plan = plan_trajectory(robot, scene)
    t0 = time.perf_counter()
    backend = SimBackend(robot, scene)
    build_s = time.perf_counter() - t0
    reports = [run_to_report(backend.execute(plan)) for _ in range(max(1, repeats))]
    rt = float(np.median([r.rt_factor for r in reports]))
    wall = float(np.median([r.wall_s for r in reports]))
    last = reports[-1]
    return {
        "sim_rt_factor": rt,
        "sim_rt_factor_with_build": plan.duration_s / (wall + build_s),
        "sim_build_ms": build_s * 1e3,
        "sim_duration_s": plan.duration_s,
        "sim_max_tracking_mm": last.max_tracking_error_m * 1e3,
        "sim_contacts": len(last.contacts),
    }
