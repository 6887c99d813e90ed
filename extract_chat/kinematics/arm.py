"""A robot arm: a Pinocchio kinematic model plus the config that makes it usable here.

Loading one (a name, a TOML config, a URDF) is `kinematics.robot.load_robot`; this module
is what the planner, IK and checks use once it is loaded, and never reads a file.
- Frames live in names: `*_base` is the robot base frame (Pinocchio's world),
  `*_world` is the scene's world frame. `Placement` is the pose of the scene's world
  frame in the base frame (`T_base_world`), so `p_base = R p_world + t`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from extract_chat.scene import Placement, Scene

DEFAULT_ACCELERATION_RAD_S2 = 10.0
DEFAULT_JERK_RAD_S3 = 100.0
DEFAULT_NOMINAL_SPEED_FRACTION = 0.5
DEFAULT_MAX_JOINT_STEP_RAD = 0.5
DEFAULT_TABLE_MARGIN_M = 0.02
DEFAULT_CLEARANCE_MARGIN_M = 0.05
DEFAULT_LINK_RADIUS_M = 0.05
"""Radius [m] of the spheres that stand in for the arm's links (`checks.LinkSpheres`)."""
DEFAULT_LINK_TABLE_MARGIN_M = 0.01
DEFAULT_LINK_CLEARANCE_MARGIN_M = 0.02


@dataclass(frozen=True)
class RobotConfig:
    """What the planner needs beyond the URDF. Per-joint arrays are in URDF joint order."""

    name: str
    urdf_path: Path
    tool_frame: str
    home_q_rad: np.ndarray
    max_velocity_rad_s: np.ndarray
    max_acceleration_rad_s2: np.ndarray
    max_jerk_rad_s3: np.ndarray
    nominal_speed_fraction: float = DEFAULT_NOMINAL_SPEED_FRACTION
    max_joint_step_rad: float = DEFAULT_MAX_JOINT_STEP_RAD
    tool_offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    locked_joints: tuple[str, ...] = ()
    placement: Placement = Placement()
    table_z_m: float | None = None
    table_margin_m: float = DEFAULT_TABLE_MARGIN_M
    clearance_margin_m: float = DEFAULT_CLEARANCE_MARGIN_M
    link_radius_m: float = DEFAULT_LINK_RADIUS_M
    link_table_margin_m: float = DEFAULT_LINK_TABLE_MARGIN_M
    link_clearance_margin_m: float = DEFAULT_LINK_CLEARANCE_MARGIN_M
    link_words: tuple[tuple[str, str], ...] = ()
    """(link name, plain words) pairs, e.g. ("link3", "the elbow"), for refusal messages."""
    source: Path | None = None


def _se3_from_xyzquat(position, quaternion_xyzw) -> pin.SE3:
    q = np.asarray(quaternion_xyzw, dtype=float)
    return pin.XYZQUATToSE3(np.r_[np.asarray(position, dtype=float), q / np.linalg.norm(q)])


def _xyzquat(m: pin.SE3) -> tuple[np.ndarray, np.ndarray]:
    v = pin.SE3ToXYZQUAT(m)
    return np.array(v[:3]), np.array(v[3:])


class Robot:
    """A loaded arm: joint names and limits, forward kinematics, frame conversions.

    `model`/`data` are Pinocchio's; `data` is scratch space, so a `Robot` is not meant
    to be shared between threads.
    """

    def __init__(self, model: pin.Model, config: RobotConfig):
        self.model = model
        self.data = model.createData()
        self.config = config
        self.tool_frame_id = model.getFrameId(config.tool_frame)
        self.joint_names: tuple[str, ...] = tuple(model.names[1:])
        self.lower = np.array(model.lowerPositionLimit, dtype=float)
        self.upper = np.array(model.upperPositionLimit, dtype=float)
        self.home_q = np.array(config.home_q_rad, dtype=float)
        self.home_q.setflags(write=False)

    @property
    def name(self) -> str:
        return self.config.name

    @property
    def nq(self) -> int:
        return self.model.nq

    # --- kinematics -------------------------------------------------------------------
    def tool_pose_base(self, q: np.ndarray) -> pin.SE3:
        """Tool frame in the base frame, as a Pinocchio SE3 (a copy)."""
        pin.forwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        return pin.SE3(pin.updateFramePlacement(self.model, self.data, self.tool_frame_id))

    def fk(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tool position (3,) [m] and quaternion xyzw (4,) in the robot base frame."""
        return _xyzquat(self.tool_pose_base(q))

    def tool_positions_base(self, qs: np.ndarray) -> np.ndarray:
        """Tool positions (M, 3) [m] in the base frame for joint rows `qs` (M, nq)."""
        out = np.empty((len(qs), 3))
        model, data, fid = self.model, self.data, self.tool_frame_id
        for i, q in enumerate(np.asarray(qs, dtype=float)):
            pin.forwardKinematics(model, data, q)
            out[i] = pin.updateFramePlacement(model, data, fid).translation
        return out

    def link_poses(self, q: np.ndarray) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Every link (body frame) -> (position, quaternion xyzw) in the base frame."""
        pin.forwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        pin.updateFramePlacements(self.model, self.data)
        return {
            f.name: _xyzquat(self.data.oMf[i])
            for i, f in enumerate(self.model.frames)
            if f.type == pin.FrameType.BODY
        }

    # --- scene frames -----------------------------------------------------------------
    def placement_for(self, scene: Scene | None = None) -> Placement:
        """The scene's placement if it declares one, else the config's."""
        if scene is not None and scene.placement is not None:
            return scene.placement
        return self.config.placement

    def table_z_for(self, scene: Scene | None = None) -> float | None:
        """Table height along the scene's *up* [m, world]; the scene's value wins."""
        if scene is not None and scene.table_z is not None:
            return float(scene.table_z)
        return self.config.table_z_m

    def world_in_base(self, scene: Scene | None = None) -> pin.SE3:
        """`T_base_world`: maps world coordinates to base coordinates."""
        p = self.placement_for(scene)
        return _se3_from_xyzquat(p.position, p.quaternion)

    def world_to_base_points(self, points_world: np.ndarray, scene: Scene | None = None) -> np.ndarray:
        """Points (..., 3) from the scene's world frame to the base frame [m]."""
        t = self.world_in_base(scene)
        return np.asarray(points_world, dtype=float) @ t.rotation.T + t.translation

    def base_to_world_points(self, points_base: np.ndarray, scene: Scene | None = None) -> np.ndarray:
        """Points (..., 3) from the base frame to the scene's world frame [m]."""
        t = self.world_in_base(scene)
        return (np.asarray(points_base, dtype=float) - t.translation) @ t.rotation

    def world_to_base_quaternions(self, quats_world: np.ndarray, scene: Scene | None = None) -> np.ndarray:
        """Orientations (N, 4) xyzw from the world frame to the base frame."""
        r = self.world_in_base(scene).rotation
        out = []
        for qw in np.atleast_2d(quats_world):
            m = pin.SE3(r @ _se3_from_xyzquat((0, 0, 0), qw).rotation, np.zeros(3))
            out.append(_xyzquat(m)[1])
        return np.array(out)

    def base_to_world_quaternions(self, quats_base: np.ndarray, scene: Scene | None = None) -> np.ndarray:
        """Orientations (N, 4) xyzw from the base frame to the world frame."""
        r = self.world_in_base(scene).rotation
        out = []
        for qb in np.atleast_2d(quats_base):
            m = pin.SE3(r.T @ _se3_from_xyzquat((0, 0, 0), qb).rotation, np.zeros(3))
            out.append(_xyzquat(m)[1])
        return np.array(out)

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, joints={list(self.joint_names)}, tool={self.config.tool_frame!r})"


def body_frames(model: pin.Model) -> list[str]:
    """Names of the model's links (body frames), the valid tool frames."""
    return [f.name for f in model.frames if f.type == pin.FrameType.BODY]
