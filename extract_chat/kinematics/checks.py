"""Workspace and clearance checks on tool positions in the scene's world frame.

Why it is built this way: the same rule applies to the waypoints (before any IK, so the
cheapest refusal comes first) and to the sampled timed trajectory (FK of the joint
samples, since the arm does not move in straight lines between waypoints). One function
finds the first violation and says it in plain words; the callers turn it into an
`InfeasibleTrajectory` with the waypoint index (and time for samples).

The check covers the tool point only: the table (height along the scene's *up* at least
`table_z + table_margin_m`) and each object's bounding sphere grown by
`clearance_margin_m`. Links of the arm are not checked against objects.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from extract_chat.scene import Scene, name_key


@dataclass(frozen=True)
class Violation:
    """The first offending point: its row in the checked array and why, in words."""

    row: int
    reason: str


def first_violation(
    points_world: np.ndarray,
    scene: Scene,
    *,
    table_z_m: float | None,
    table_margin_m: float,
    clearance_margin_m: float,
    tolerance_m: float = 0.0,
) -> Violation | None:
    """First point (row order) under the table margin or inside an object's clearance.

    `tolerance_m` relaxes both limits slightly (used for samples between waypoints).
    """
    pts = np.asarray(points_world, dtype=float)
    bad_rows: dict[int, str] = {}
    if table_z_m is not None:
        heights = pts @ np.asarray(scene.frame.up) - table_z_m
        low = np.flatnonzero(heights < table_margin_m - tolerance_m)
        if low.size:
            r = int(low[0])
            where = "below the table" if heights[r] < 0 else "above the table"
            bad_rows[r] = (f"too low: {abs(heights[r]):.3f} m {where}, the safety margin is "
                           f"{table_margin_m:.2f} m above it; raise the path there")
    # Objects the task works *in* (feeding: the bowl, the mouth) are exempt by name.
    exempt = {name_key(str(n)) for n in scene.task_params.get("clearance_exempt", ())}
    for obj in scene.objects:
        if obj.key in exempt:
            continue
        need_m = obj.size_radius_m + clearance_margin_m
        dist = np.linalg.norm(pts - obj.position, axis=1)
        inside = np.flatnonzero(dist < need_m - tolerance_m)
        if inside.size:
            r = int(inside[0])
            bad_rows.setdefault(r, (f"inside the clearance of {obj.name!r}: {dist[r]:.3f} m from its "
                                    f"centre, needs {need_m:.3f} m (size {obj.size_radius_m:.3f} m + "
                                    f"margin {clearance_margin_m:.2f} m)"))
    if not bad_rows:
        return None
    row = min(bad_rows)
    return Violation(row, bad_rows[row])
