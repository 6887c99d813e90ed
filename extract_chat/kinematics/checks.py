"""Workspace and clearance checks: the tool point, and spheres along the arm's links.

Why it is built this way: the same rule applies to the waypoints (before any IK, so the
cheapest refusal comes first) and to the sampled timed trajectory (FK of the joint
samples, since the arm does not move in straight lines between waypoints). One function
per kind finds the first violation and says it in plain words; the callers turn it into
an `InfeasibleTrajectory` with the waypoint index (and time for samples).

The tool point (`first_violation`): its height along the scene's *up* at least
`table_z + table_margin_m`, and outside each object's bounding sphere grown by
`clearance_margin_m`.

The links (`LinkSpheres`, `first_link_violation`): each link is a chain of spheres of the
robot's `link_radius_m` at its frame origin and along the straight segment to each child
link's origin, no further apart than one radius (so between two spheres the covered
tube sags by at most 13% of the radius, 7 mm at 5 cm). A sphere's bottom must stay
`link_table_margin_m` (1 cm) above the table, and its surface at least
`link_clearance_margin_m` (2 cm) from each object's bounding sphere. Both margins are
smaller than the tool's (2 cm, 5 cm): the tool point is what carries things and is
steered near objects on purpose, the links only must not touch; with the tool's 5 cm
the demo's first "go a bit lower" is refused (the xArm6 wrist passes 4.7 cm from the
bowl's sphere). A robot config can set the link margins equal to the tool's. Left out:
- the base and the first link (attached to the universe or to the first joint): they
  stand on the table and only turn in place, so they cannot be corrected by a path;
- the tool end: spheres on the last two joints' links within `TOOL_END_ZONE_M` of the
  tool point at the home pose (xArm6: the flange, which *is* its tool point, and the
  last 10 cm of the wrist towards it; Panda: the fingers). The person steers the tool
  point itself close to the table and objects, and it has its own, larger margins; a
  5 cm ball around a flange that is the tool point would refuse every motion the tool
  check allows near the table (the feeding scoop dips to 5 cm). What this misses: a
  gripper or spoon wider than a point, within 10 cm of the tool point.
Objects named in `scene.task_params["clearance_exempt"]` are skipped by both checks.

Speed: sphere centres for all samples come from a vectorised forward kinematics in numpy
(one batched product per joint, revolute joints about x/y/z), checked against Pinocchio
in the tests, so the sampled trajectory is checked at its full rate; other joint types
fall back to Pinocchio, one sample at a time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from extract_chat.scene import Scene, name_key

TOOL_END_ZONE_M = 0.10
"""Spheres on the last two joints' links this close [m] to the tool point (at the home
pose) are left to the tool point's own check."""
_AXES = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}
_WORDS = (("upper_arm", "the upper arm"), ("forearm", "the forearm"), ("shoulder", "the shoulder"),
          ("elbow", "the elbow"), ("wrist", "the wrist"), ("finger", "a finger"), ("hand", "the hand"),
          ("flange", "the flange"))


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
    for obj in _checked_objects(scene):
        need_m = obj.size_radius_m + clearance_margin_m
        dist = np.linalg.norm(pts - obj.position, axis=1)
        inside = np.flatnonzero(dist < need_m - tolerance_m)
        if inside.size:
            r = int(inside[0])
            bad_rows.setdefault(r, (f"inside the clearance of {obj.name!r}: "
                                    f"{surface_words(dist[r] - obj.size_radius_m, obj.name)}, "
                                    f"needs {clearance_margin_m:.3f} m"))
    if not bad_rows:
        return None
    row = min(bad_rows)
    return Violation(row, bad_rows[row])


def surface_words(gap_m: float, name: str) -> str:
    """How near a point (or a link sphere's surface) comes to an object's surface: from the
    surface, as every closest approach a reply gives ("is it safe?", the effects), so the
    refusal and the answer beside it never show two numbers for one thing."""
    if gap_m < 0:
        return f"{-gap_m:.3f} m inside the {name}'s bounding sphere"
    return f"{gap_m:.3f} m from the {name}'s surface"


def _checked_objects(scene: Scene) -> list:
    # Objects the task works *in* (feeding: the bowl, the mouth) are exempt by name.
    exempt = {name_key(str(n)) for n in scene.task_params.get("clearance_exempt", ())}
    return [obj for obj in scene.objects if obj.key not in exempt]


def _parent_body(model: pin.Model, frame_id: int) -> int | None:
    seen = {frame_id}
    p = model.frames[frame_id].parentFrame
    while p not in seen:
        if model.frames[p].type == pin.FrameType.BODY:
            return p
        seen.add(p)
        p = model.frames[p].parentFrame
    return None


def link_words(robot, link: str) -> str:
    """Plain words for a link, with its name: "the elbow (link3)"."""
    words = dict(robot.config.link_words).get(link)
    if words is None:
        low = link.lower()
        words = next((w for key, w in _WORDS if key in low), "a link of the arm")
    return f"{words} ({link})"


@dataclass(frozen=True)
class LinkSpheres:
    """The spheres that stand in for a robot's links, each fixed in one joint's frame.

    `joint` (S,) Pinocchio joint index each sphere moves with; `local_m` (S, 3) its centre
    in that joint's frame [m]; `link` (S,) index into `link_names`; `radius_m` one radius.
    """

    joint: np.ndarray
    local_m: np.ndarray
    link: np.ndarray
    link_names: tuple[str, ...]
    link_labels: tuple[str, ...]
    radius_m: float
    model: pin.Model = field(repr=False, compare=False)

    @classmethod
    def from_robot(cls, robot) -> LinkSpheres:
        model = robot.model
        radius = float(robot.config.link_radius_m)
        spacing = max(radius, 0.01)
        data = model.createData()
        pin.forwardKinematics(model, data, robot.home_q)
        pin.updateFramePlacements(model, data)
        tool_joint = model.frames[robot.tool_frame_id].parentJoint
        tool_home = data.oMf[robot.tool_frame_id].translation
        joints, points, links, names = [], [], [], []

        def add(joint: int, local: np.ndarray, link: str) -> None:
            if joint <= 1:  # the base and the first link
                return
            home = data.oMi[joint].act(local)
            if joint >= tool_joint - 1 and np.linalg.norm(home - tool_home) < TOOL_END_ZONE_M:
                return
            if link not in names:
                names.append(link)
            joints.append(joint)
            points.append(local)
            links.append(names.index(link))

        for fid, frame in enumerate(model.frames):
            if frame.type != pin.FrameType.BODY:
                continue
            add(frame.parentJoint, np.array(frame.placement.translation), frame.name)
            pid = _parent_body(model, fid)
            if pid is None:
                continue
            parent = model.frames[pid]
            jp, jc = parent.parentJoint, frame.parentJoint
            # The segment parent -> child is rigid in the parent's joint frame.
            if jc == jp:
                end = np.array(frame.placement.translation)
            elif model.parents[jc] == jp:
                end = np.array((model.jointPlacements[jc] * frame.placement).translation)
            else:
                continue
            start = np.array(parent.placement.translation)
            n = math.ceil(np.linalg.norm(end - start) / spacing)
            for s in np.linspace(0.0, 1.0, n + 1)[1:-1]:
                add(jp, start + s * (end - start), parent.name)
        return cls(
            joint=np.array(joints, dtype=int), local_m=np.array(points, dtype=float).reshape(-1, 3),
            link=np.array(links, dtype=int), link_names=tuple(names),
            link_labels=tuple(link_words(robot, n) for n in names), radius_m=radius, model=model,
        )

    def __len__(self) -> int:
        return len(self.joint)

    def centres_base(self, qs: np.ndarray) -> np.ndarray:
        """Sphere centres (M, S, 3) [m] in the base frame for joint rows `qs` (M, nq)."""
        rot, trans = self._joint_poses(np.atleast_2d(np.asarray(qs, dtype=float)))
        return np.einsum("msab,sb->msa", rot[:, self.joint], self.local_m) + trans[:, self.joint]

    def _joint_poses(self, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every joint's placement in the base frame: rotations (M, nj, 3, 3), translations (M, nj, 3)."""
        model = self.model
        m, nj = len(qs), model.njoints
        rot = np.empty((m, nj, 3, 3))
        trans = np.empty((m, nj, 3))
        rot[:, 0], trans[:, 0] = np.eye(3), 0.0
        if not all(model.joints[j].shortname() in _AXES for j in range(1, nj)):
            data = model.createData()
            for k, q in enumerate(qs):
                pin.forwardKinematics(model, data, q)
                for j in range(1, nj):
                    rot[k, j], trans[k, j] = data.oMi[j].rotation, data.oMi[j].translation
            return rot, trans
        for j in range(1, nj):
            jm, parent, place = model.joints[j], model.parents[j], model.jointPlacements[j]
            a = rot[:, parent] @ place.rotation  # (M, 3, 3)
            trans[:, j] = rot[:, parent] @ place.translation + trans[:, parent]
            axis = _AXES[jm.shortname()]
            theta = qs[:, jm.idx_q]
            c, s = np.cos(theta), np.sin(theta)
            u, v = [i for i in range(3) if i != axis][:: 1 if axis != 1 else -1]
            # Rotation about `axis`: columns u, v turn by theta (for y the cyclic order is z, x).
            rot[:, j, :, axis] = a[:, :, axis]
            rot[:, j, :, u] = a[:, :, u] * c[:, None] + a[:, :, v] * s[:, None]
            rot[:, j, :, v] = a[:, :, v] * c[:, None] - a[:, :, u] * s[:, None]
        return rot, trans


def first_link_violation(
    centres_world: np.ndarray,
    spheres: LinkSpheres,
    scene: Scene,
    *,
    table_z_m: float | None,
    table_margin_m: float,
    clearance_margin_m: float,
    tolerance_m: float = 0.0,
) -> Violation | None:
    """First row (M, S, 3 sphere centres in the world frame) where a link sphere dips
    within `table_margin_m` of the table or reaches into an object's clearance.

    The reason names the link ("the elbow (link3) would pass 0.020 m below the table").
    """
    pts = np.asarray(centres_world, dtype=float)
    if pts.size == 0:
        return None
    r = spheres.radius_m
    bad_rows: dict[int, str] = {}
    if table_z_m is not None:
        bottoms = pts @ np.asarray(scene.frame.up, dtype=float) - r - table_z_m  # (M, S)
        low = np.flatnonzero((bottoms < table_margin_m - tolerance_m).any(axis=1))
        if low.size:
            k = int(low[0])
            s = int(np.argmin(bottoms[k]))
            who = spheres.link_labels[spheres.link[s]]
            depth = bottoms[k, s]
            where = (f"pass {-depth:.3f} m below the table" if depth < 0
                     else f"come within {depth:.3f} m of the table")
            bad_rows[k] = (f"{who} would {where} (its {r:.2f} m link sphere needs {table_margin_m:.2f} m "
                           "above it); raise the path there or approach from higher up")
    for obj in _checked_objects(scene):
        need_m = obj.size_radius_m + clearance_margin_m + r
        dist = np.linalg.norm(pts - np.asarray(obj.position, dtype=float), axis=2)  # (M, S)
        inside = np.flatnonzero((dist < need_m - tolerance_m).any(axis=1))
        if inside.size:
            k = int(inside[0])
            s = int(np.argmin(dist[k]))
            who = spheres.link_labels[spheres.link[s]]
            if k not in bad_rows:
                bad_rows[k] = (f"{who} would pass through the clearance of {obj.name!r}: "
                               f"{surface_words(dist[k, s] - obj.size_radius_m - r, obj.name)} (its {r:.2f} m "
                               f"link sphere), needs {clearance_margin_m:.3f} m; keep the path further from it")
    if not bad_rows:
        return None
    row = min(bad_rows)
    return Violation(row, bad_rows[row])
