"""The `sim` backend: run a plan in a MuJoCo physics simulation and report what happened.

Why it is built this way:
- The model is the planner's own robot description: `mujoco.MjSpec.from_file(urdf)`,
  its mesh files (example-robot-data's `package://` paths) handed over as assets, and
  everything else added with `MjSpec` calls, never XML strings: one position actuator
  per joint (`spec.add_actuator()`), the scene's table as a box and each object as a
  sphere or a box of its size, in the robot's base frame (MuJoCo's world is the base).
- Executing means stepping physics while the actuators track the plan's samples; the
  joints are set directly only once, to the plan's first sample, before the first step.
  Between two samples (the plan's rate, e.g. 100 Hz) the set-point moves linearly, like
  a servo controller interpolating a streamed set-point, and carries the planned
  velocity as feed-forward: a position actuator's force is kp (ctrl - q) - kv qdot, so
  ctrl = q_ref + (kv / kp) qdot_ref gives kp (q_ref - q) + kv (qdot_ref - qdot).
- Gains: every joint gets the same closed-loop bandwidth (`BANDWIDTH_HZ`, critically
  damped) from its own inertia at the plan's start (the diagonal of the joint-space
  mass matrix, gearbox armature included), so the wrist is not as stiff as the
  shoulder. Forces are clipped at the URDF's effort limits. Gravity is on and not
  compensated: its sag is part of the tracking figure. The integrator is
  `implicitfast` (damping integrated implicitly), stable at the 2 ms step.
- Contacts: robot geoms collide only with the environment (contype/conaffinity bits),
  so links touching each other are not simulated (the planner has no self-collision
  check either). The base link is fused with MuJoCo's world body, as is the table, so
  their contact is never generated; adjacent links never collide in MuJoCo. Objects a
  task works in (`clearance_exempt`, e.g. the feeding bowl and mouth) are drawn but do
  not collide: the spoon is meant to go into them. The report says all of this.
- The tool point is a site on the tool frame's link, placed where Pinocchio puts the
  tool frame; at the first sample the two must agree to 0.1 mm, or the run is refused
  as a model mismatch (a figure measured on a different robot would mean nothing).
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.execution.backend import (
    COMPLETED,
    CTRL_C,
    INTERRUPTED,
    STOPPED,
    TOUCHED,
    Confirm,
    Contact,
    Progress,
    RunReport,
    StopSignal,
    frozen,
    never_confirm,
)
from extract_chat.scene import name_key

MAX_TIMESTEP_S = 0.002
"""Physics step [s] at most; the plan's sample period is split into equal steps."""
BANDWIDTH_HZ = 20.0
"""Closed-loop bandwidth of every joint's position loop [Hz]."""
DAMPING_RATIO = 1.0
ARMATURE_KG_M2 = 0.1
"""Reflected rotor inertia added to each joint [kg m^2] (a ~100:1 harmonic drive)."""
JOINT_DAMPING_NM_S = 1.0
"""Viscous friction per joint [N m s/rad]."""
TABLE_SIZE_M = 3.0
TABLE_THICKNESS_M = 0.05
MODEL_AGREEMENT_M = 1e-4
"""MuJoCo's tool site and Pinocchio's tool frame must agree this well at the start [m]."""
ROBOT_BITS, ENVIRONMENT_BITS = 1, 2
_ERD_PREFIX = "package://example-robot-data/robots/"


class SimulatorError(UserInputError):
    """The robot cannot be simulated (its description does not load in MuJoCo)."""


@dataclass(frozen=True)
class Gains:
    """Per-joint position gains [N m/rad] and damping [N m s/rad]."""

    kp: np.ndarray
    kv: np.ndarray


def _mesh_assets(urdf_path: Path, text: str) -> dict[str, bytes]:
    """Mesh files the URDF names, keyed as written (package:// or relative paths)."""
    from extract_chat.kinematics.robot import example_robot_data_dir

    assets: dict[str, bytes] = {}
    for name in sorted(set(re.findall(r'filename\s*=\s*"([^"]+)"', text))):
        if not name.lower().endswith((".stl", ".obj", ".msh")):
            continue
        if name.startswith(_ERD_PREFIX):
            path = example_robot_data_dir() / name[len(_ERD_PREFIX):]
        elif "://" in name:
            continue
        else:
            path = urdf_path.parent / name
        if path.is_file():
            assets[name] = path.read_bytes()
    return assets


def load_robot_spec(robot):
    """The robot's URDF as an `MjSpec`, meshes resolved; `SimulatorError` when it does not load."""
    import mujoco

    path = Path(robot.config.urdf_path)
    try:
        text = path.read_text(encoding="utf-8")
        spec = mujoco.MjSpec.from_file(str(path), assets=_mesh_assets(path, text))
    except (OSError, ValueError) as err:
        first = (str(err).strip().splitlines() or ["unknown error"])[0][:160]
        raise SimulatorError(f"robot {robot.name!r} does not load in the MuJoCo simulator ({first}); "
                             "choose another --robot") from None
    return spec


def _tool_site_placement(robot) -> tuple[str, np.ndarray, np.ndarray]:
    """(link name, position, quaternion wxyz) of the tool frame in its link's frame."""
    import pinocchio as pin

    model = robot.model
    frame = model.frames[robot.tool_frame_id]
    body_id = robot.tool_frame_id
    while model.frames[body_id].type != pin.FrameType.BODY:
        body_id = model.frames[body_id].parentFrame
    body = model.frames[body_id]
    if body.parentJoint != frame.parentJoint:
        raise SimulatorError(f"robot {robot.name!r}: the tool frame is not on a link MuJoCo can hold")
    offset = body.placement.inverse() * frame.placement
    xyzw = pin.Quaternion(offset.rotation).coeffs()
    return body.name, np.array(offset.translation), np.array([xyzw[3], xyzw[0], xyzw[1], xyzw[2]])


def _quat_wxyz(rotation: np.ndarray) -> np.ndarray:
    import mujoco

    out = np.empty(4)
    mujoco.mju_mat2Quat(out, np.asarray(rotation, dtype=float).reshape(9))
    return out


class SimModel:
    """The compiled MuJoCo model of one robot in one scene, and what each geom is.

    `geom_label[i]` names what geom i belongs to: a link name for robot geoms, "the table"
    or the object's name for the environment. `is_robot[i]` says which side it is on.
    """

    def __init__(self, robot, scene):
        import mujoco

        self.robot = robot
        self.scene = scene
        spec = load_robot_spec(robot)
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        spec.option.timestep = MAX_TIMESTEP_S
        spec.modelname = f"{robot.name} in {scene.name}"
        joints = {j.name: j for j in spec.joints}
        missing = [n for n in robot.joint_names if n not in joints]
        if missing:
            raise SimulatorError(f"robot {robot.name!r}: MuJoCo's model lacks joint {missing[0]!r}")
        self.excluded = [
            "the base link against the table (both are fixed to the world, so MuJoCo never "
            "generates that contact)",
            "adjacent links against each other (MuJoCo filters parent-child pairs), and links "
            "against each other at all (self-contact is not simulated)",
        ]
        effort = dict(zip(robot.joint_names, np.asarray(robot.model.effortLimit, dtype=float), strict=True))
        # Joints the planner locked (e.g. Panda's fingers) are held where its reduced model holds them.
        self.locked: dict[str, float] = {}
        for name, joint in joints.items():
            joint.armature = ARMATURE_KG_M2
            joint.damping = [JOINT_DAMPING_NM_S, 0.0, 0.0]
            if name not in effort:
                lo, hi = joint.range
                self.locked[name] = float(np.clip(0.0, lo, hi)) if joint.limited else 0.0
        for geom in spec.geoms:
            geom.contype, geom.conaffinity = ROBOT_BITS, ENVIRONMENT_BITS
        for name in [*robot.joint_names, *self.locked]:
            act = spec.add_actuator()
            act.name = f"servo_{name}"
            act.target = name
            act.trntype = mujoco.mjtTrn.mjTRN_JOINT
            act.set_to_position(kp=1.0, kv=0.0)  # real gains are set per run (see `gains_for`)
            limit = effort.get(name, 0.0)
            if limit > 0:
                act.forcelimited = True
                act.forcerange = [-limit, limit]

        link, site_pos, site_quat = _tool_site_placement(robot)
        body = spec.body(link)
        if body is None:
            raise SimulatorError(f"robot {robot.name!r}: MuJoCo's model lacks link {link!r}")
        body.add_site(name="tool", pos=site_pos, quat=site_quat)

        env_labels = self._add_environment(spec, robot, scene)
        try:
            self.model = spec.compile()
        except ValueError as err:
            first = (str(err).strip().splitlines() or ["unknown error"])[0][:160]
            raise SimulatorError(f"robot {robot.name!r} does not load in the MuJoCo simulator ({first}); "
                                 "choose another --robot") from None
        m = self.model
        self.tool_site = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, "tool")
        self.qpos_adr = np.array([m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)]
                                  for n in robot.joint_names])
        self.dof_adr = np.array([m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)]
                                 for n in robot.joint_names])
        self.locked_adr = {n: m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in self.locked}
        self.n_arm = len(robot.joint_names)
        labels, is_robot = [], []
        for g in range(m.ngeom):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            if name in env_labels:
                labels.append(env_labels[name])
                is_robot.append(False)
            else:
                body_name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, m.geom_bodyid[g]) or ""
                labels.append(body_name)
                is_robot.append(True)
        self.geom_label = tuple("the base link" if lab == "world" else lab for lab in labels)
        self.is_robot = np.array(is_robot)

    def _add_environment(self, spec, robot, scene) -> dict[str, str]:
        """Table and objects in the base frame; returns geom name -> what it is."""
        import mujoco

        t = robot.world_in_base(scene)
        rot, trans = np.asarray(t.rotation), np.asarray(t.translation)
        labels: dict[str, str] = {}
        world_quat = _quat_wxyz(rot)  # world axes expressed in the base frame
        table_z = robot.table_z_for(scene)
        if table_z is not None:
            up = np.asarray(scene.frame.up, dtype=float)
            right, forward = np.asarray(scene.frame.right, dtype=float), np.asarray(scene.frame.forward, dtype=float)
            centre_world = up * (table_z - TABLE_THICKNESS_M / 2)
            # Centre the table under the path and the objects, not under the world origin.
            pts = np.vstack([scene.trajectory.positions] + [o.position[None] for o in scene.objects])
            centre_world = centre_world + right * (pts @ right).mean() + forward * (pts @ forward).mean()
            axes_world = np.column_stack([right, forward, up])
            spec.worldbody.add_geom(
                name="env_table", type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[TABLE_SIZE_M / 2, TABLE_SIZE_M / 2, TABLE_THICKNESS_M / 2],
                pos=rot @ centre_world + trans, quat=_quat_wxyz(rot @ axes_world),
                contype=ENVIRONMENT_BITS, conaffinity=ROBOT_BITS, rgba=[0.6, 0.5, 0.4, 1.0])
            labels["env_table"] = "the table"
        exempt = {name_key(str(n)) for n in scene.task_params.get("clearance_exempt", ())}
        visual_only = []
        for i, obj in enumerate(scene.objects):
            name = f"env_object_{i}"
            bits = dict(contype=ENVIRONMENT_BITS, conaffinity=ROBOT_BITS)
            if obj.key in exempt:
                bits = dict(contype=0, conaffinity=0)
                visual_only.append(obj.name)
            pos = rot @ obj.position + trans
            if obj.extents_m is not None:
                spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX,
                                        size=[max(e / 2, 1e-4) for e in obj.extents_m], pos=pos,
                                        quat=world_quat, rgba=[0.2, 0.5, 0.9, 1.0], **bits)
            else:
                spec.worldbody.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_SPHERE,
                                        size=[max(obj.size_radius_m, 1e-4), 0, 0], pos=pos,
                                        rgba=[0.2, 0.5, 0.9, 1.0], **bits)
            labels[name] = repr(obj.name)
        if visual_only:
            self.excluded.append(f"{', '.join(repr(n) for n in visual_only)}: the task works in "
                                 "them (clearance-exempt), so they are drawn but do not collide")
        return labels

    # -- per-run helpers ------------------------------------------------------------

    def gains_for(self, data) -> Gains:
        """Same bandwidth on every joint, from the joint-space inertia at `data`'s state."""
        import mujoco

        m = self.model
        full = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, data, full)
        dofs = np.r_[self.dof_adr, [m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n)] for n in self.locked]]
        inertia = np.diag(full)[dofs.astype(int)]
        omega = 2 * math.pi * BANDWIDTH_HZ
        return Gains(kp=omega**2 * inertia, kv=2 * DAMPING_RATIO * omega * inertia)

    def set_gains(self, gains: Gains) -> None:
        m = self.model
        for a, (kp, kv) in enumerate(zip(gains.kp, gains.kv, strict=True)):
            m.actuator_gainprm[a, 0] = kp
            m.actuator_biasprm[a, 1] = -kp
            m.actuator_biasprm[a, 2] = -kv

    def tool_pose_base(self, data) -> tuple[np.ndarray, np.ndarray]:
        """Tool site position (3,) [m] and rotation (3, 3) in the base frame."""
        return np.array(data.site_xpos[self.tool_site]), np.array(data.site_xmat[self.tool_site]).reshape(3, 3)


class SimBackend:
    """Runs plans in MuJoCo for one robot and scene (the model is built once)."""

    name = "sim"
    target = "the simulation"

    def __init__(self, robot, scene):
        self.robot = robot
        self.scene = scene
        self.sim = SimModel(robot, scene)

    def execute(self, plan, *, stop: StopSignal | None = None,
                confirm: Confirm = never_confirm) -> Iterator[Progress | RunReport]:
        """Step the physics through `plan`; nothing real moves, so `confirm` is not asked."""
        import mujoco

        del confirm
        wall0 = time.perf_counter()
        stop = stop or StopSignal()
        robot, scene, sim = self.robot, self.scene, self.sim
        m = sim.model
        jt = plan.joint_trajectory
        if tuple(jt.joint_names) != tuple(robot.joint_names):
            raise SimulatorError(f"the plan is for joints {list(jt.joint_names)}, the simulated robot has "
                                 f"{list(robot.joint_names)}")
        times, q_ref, v_ref = np.asarray(jt.times_s), np.asarray(jt.positions), np.asarray(jt.velocities)
        n = len(times)
        period_s = float(np.median(np.diff(times))) if n > 1 else MAX_TIMESTEP_S
        substeps = max(1, math.ceil(period_s / MAX_TIMESTEP_S - 1e-9))
        m.opt.timestep = period_s / substeps
        data = mujoco.MjData(m)
        data.qpos[sim.qpos_adr] = q_ref[0]  # the initial state: the only time joints are set
        for name, adr in sim.locked_adr.items():
            data.qpos[adr] = sim.locked[name]
        mujoco.mj_forward(m, data)
        gains = sim.gains_for(data)
        sim.set_gains(gains)
        n_arm = sim.n_arm
        locked_ctrl = np.array(list(sim.locked.values()))
        lead_s = gains.kv[:n_arm] / gains.kp[:n_arm]

        start_pos, _ = sim.tool_pose_base(data)
        planned_start = robot.world_to_base_points(plan.tool_positions_world[0], scene)
        mismatch = float(np.linalg.norm(start_pos - planned_start))
        if mismatch > MODEL_AGREEMENT_M:
            raise SimulatorError(f"robot {robot.name!r}: MuJoCo puts the tool {mismatch * 1000:.1f} mm from where "
                                 "Pinocchio does at the first sample; the two models disagree")
        planned_rot = np.array([robot.tool_pose_base(q).rotation for q in q_ref])
        planned_base = robot.world_to_base_points(plan.tool_positions_world, scene)
        # Set-points for every physics step: linear between samples, velocity feed-forward.
        a = (np.arange(1, substeps + 1) / substeps)[None, :, None]
        q_set = (1 - a) * q_ref[:-1, None] + a * q_ref[1:, None]
        v_set = (1 - a) * v_ref[:-1, None] + a * v_ref[1:, None]
        ctrl = np.empty((max(n - 1, 0), substeps, m.nu))
        ctrl[..., :n_arm] = q_set + lead_s * v_set
        ctrl[..., n_arm:] = locked_ctrl
        step_times = times[:-1, None] + a[..., 0] * np.diff(times)[:, None]

        measured_q = np.empty_like(q_ref)
        measured_q[0] = data.qpos[sim.qpos_adr]
        tool_base = np.empty_like(planned_base)
        tool_base[0] = start_pos
        tool_rot = np.empty_like(planned_rot)
        tool_rot[0] = planned_rot[0]
        episodes: dict[tuple[str, str], list[list[float]]] = {}
        open_pairs: set[tuple[str, str]] = set()
        is_robot, labels = sim.is_robot, sim.geom_label
        reached, stop_reason, outcome = 0, None, COMPLETED
        base_rot, base_trans = np.asarray(robot.world_in_base(scene).rotation), np.asarray(robot.world_in_base(scene).translation)

        def to_world(p_base: np.ndarray) -> np.ndarray:
            return frozen((p_base - base_trans) @ base_rot)

        paused = time.perf_counter()
        yield Progress(0.0, jt.duration_s, frozen(measured_q[0]), to_world(start_pos))
        wall_paused = time.perf_counter() - paused
        try:
            for k in range(1, n):
                if stop.is_set():
                    stop_reason = stop.reason
                    outcome = INTERRUPTED if stop_reason == CTRL_C else STOPPED
                    break
                for s in range(substeps):
                    data.ctrl[:] = ctrl[k - 1, s]
                    mujoco.mj_step(m, data)
                    if data.ncon == 0:
                        if open_pairs:
                            open_pairs = set()
                        continue
                    open_pairs = _note_contacts(data, is_robot, labels, float(step_times[k - 1, s]),
                                                episodes, open_pairs)
                measured_q[k] = data.qpos[sim.qpos_adr]
                tool_base[k], tool_rot[k] = sim.tool_pose_base(data)
                reached = k
                paused = time.perf_counter()
                yield Progress(float(times[k]), jt.duration_s, frozen(measured_q[k]), to_world(tool_base[k]))
                wall_paused += time.perf_counter() - paused
        except KeyboardInterrupt:
            stop_reason, outcome = CTRL_C, INTERRUPTED
        wall_s = time.perf_counter() - wall0 - wall_paused

        contacts = tuple(sorted((Contact(link, other, float(e[0]), float(e[1]), float(e[2]), float(e[3]))
                                 for (link, other), eps in episodes.items() for e in eps),
                                key=lambda c: (c.start_s, c.link, c.other)))
        bug = None
        if contacts:
            if outcome == COMPLETED:
                outcome = TOUCHED
            bug = (f"the robot stage called this trajectory executable, but in simulation {contacts[0].text()}"
                   + (f" (and {len(contacts) - 1} more)" if len(contacts) > 1 else "")
                   + "; our clearance checks missed it")
        pos, rot = sim.tool_pose_base(data)
        pos_world = robot.base_to_world_points(pos, scene)
        quat_xyzw = _world_quaternion_xyzw(robot, scene, rot)
        last = reached + 1
        tracking = np.linalg.norm(tool_base[:last] - planned_base[:last], axis=1)
        cos = (np.einsum("kij,kij->k", planned_rot[:last], tool_rot[:last]) - 1) / 2
        orient = np.arccos(np.clip(cos, -1.0, 1.0))
        worst = int(np.argmax(tracking))
        yield RunReport(
            backend=self.name, target=self.target, outcome=outcome, joint_names=tuple(robot.joint_names),
            planned_duration_s=jt.duration_s, ran_s=float(times[reached]), wall_s=wall_s,
            max_tracking_error_m=float(tracking[worst]),
            max_tracking_error_time_s=float(times[worst]),
            max_orientation_error_rad=float(orient.max()),
            final_q=frozen(data.qpos[sim.qpos_adr]), final_tool_position_world=frozen(pos_world),
            final_tool_quaternion_world=frozen(quat_xyzw),
            measured_times_s=frozen(times[: reached + 1]), measured_q=frozen(measured_q[: reached + 1]),
            contacts=contacts, stop_reason=stop_reason, excluded=tuple(sim.excluded), bug=bug,
            extra={"timestep_s": m.opt.timestep, "substeps": substeps, "bandwidth_hz": BANDWIDTH_HZ,
                   "kp": gains.kp[:n_arm].tolist(), "kv": gains.kv[:n_arm].tolist(),
                   "start_model_mismatch_m": mismatch},
        )


def _note_contacts(data, is_robot: np.ndarray, labels: tuple[str, ...], t_s: float,
                   episodes: dict, open_pairs: set) -> set:
    """Add this step's robot-environment contacts to their episodes; returns the pairs in contact."""
    now_pairs = set()
    for c in data.contact[: data.ncon]:
        g1, g2 = int(c.geom1), int(c.geom2)
        if is_robot[g1] == is_robot[g2]:
            continue
        key = (labels[g1], labels[g2]) if is_robot[g1] else (labels[g2], labels[g1])
        depth = max(0.0, -float(c.dist))
        now_pairs.add(key)
        if key not in open_pairs:  # a new episode: [start, end, deepest, deepest at]
            episodes.setdefault(key, []).append([t_s, t_s, depth, t_s])
        else:
            last = episodes[key][-1]
            last[1] = t_s
            if depth > last[2]:
                last[2], last[3] = depth, t_s
    return now_pairs


def _world_quaternion_xyzw(robot, scene, rotation_base: np.ndarray) -> np.ndarray:
    r_world = np.asarray(robot.world_in_base(scene).rotation).T @ rotation_base
    w, x, y, z = _quat_wxyz(r_world)
    return np.array([x, y, z, w])
