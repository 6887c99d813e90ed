"""Loading a robot arm: by name, from a `.toml` config, or from a `.urdf`.

Why it is built this way:
- Only the kinematic tree is loaded (`buildModelFromUrdf`/`buildModelFromXML`), never
  meshes, so example-robot-data's URDFs work without their package paths and a URDF
  that points at missing meshes still loads.
- Everything a URDF does not say (tool frame, home pose, acceleration/jerk limits, the
  nominal speed, where the scene sits) lives in a small TOML beside it
  (`robots/<name>.toml`); limits are validated against the URDF on load so a config can
  never ask for more than the description allows.
- A robot file that does not parse, or a config naming a frame the robot lacks, raises
  `RobotError` whose one line lists what is valid.
The loaded arm itself (`Robot`, `RobotConfig`: kinematics and frames) is `kinematics.arm`.
"""

from __future__ import annotations

import importlib.metadata
import math
import tomllib
from pathlib import Path

import numpy as np
import pinocchio as pin

from extract_chat.errors import RobotError
from extract_chat.kinematics.arm import (
    DEFAULT_ACCELERATION_RAD_S2,
    DEFAULT_CLEARANCE_MARGIN_M,
    DEFAULT_JERK_RAD_S3,
    DEFAULT_LINK_CLEARANCE_MARGIN_M,
    DEFAULT_LINK_RADIUS_M,
    DEFAULT_LINK_TABLE_MARGIN_M,
    DEFAULT_MAX_JOINT_STEP_RAD,
    DEFAULT_NOMINAL_SPEED_FRACTION,
    DEFAULT_TABLE_MARGIN_M,
    Robot,
    RobotConfig,
    body_frames,
)
from extract_chat.resources import data_dir
from extract_chat.scene import Placement

__all__ = ["ROBOTS_DIR", "Robot", "RobotConfig", "available_robots", "example_robot_data_dir", "load_robot"]

ROBOTS_DIR = data_dir("robots")
"""Bundled robot configs (`<name>.toml`) and URDFs."""


def example_robot_data_dir() -> Path:
    """Folder holding example-robot-data's `*_description` directories."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        raise RobotError("example-robot-data is not installed; pip install example-robot-data") from None
    return Path(dist.locate_file("cmeel.prefix/share/example-robot-data/robots"))


def available_robots() -> list[str]:
    """Names `load_robot` accepts without a path (the bundled `robots/*.toml`)."""
    return sorted(p.stem for p in ROBOTS_DIR.glob("*.toml"))


def load_robot(spec: str | Path) -> Robot:
    """A robot by name (`available_robots()`), or from a `.toml` config or a `.urdf` path.

    A `.urdf` uses the sibling `.toml` of the same stem when there is one, else defaults
    (tool = the last link, home = joints at 0 clipped into limits, placement identity).
    """
    text = str(spec)
    path = Path(text).expanduser()
    if path.suffix.lower() == ".toml":
        if not path.is_file():
            raise RobotError(f"robot config {text!r} does not exist")
        return _load_from_toml(path)
    if path.suffix.lower() == ".urdf":
        if not path.is_file():
            raise RobotError(f"robot description {text!r} does not exist")
        sibling = path.with_suffix(".toml")
        if sibling.is_file():
            return _load_from_toml(sibling, urdf_override=path)
        return _load_with_defaults(path)
    named = ROBOTS_DIR / f"{text}.toml"
    if named.is_file():
        return _load_from_toml(named)
    raise RobotError(
        f"unknown robot {text!r}; valid robots: {', '.join(available_robots())} "
        "(or a path to a .urdf or .toml file)"
    )


def _build_model(urdf_path: Path) -> pin.Model:
    try:
        xml = urdf_path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RobotError(f"cannot read robot description {str(urdf_path)!r}: {err}") from None
    try:
        model = pin.buildModelFromXML(xml)
    except Exception as err:  # Pinocchio raises ValueError/RuntimeError with a long text
        first = (str(err).strip().splitlines() or ["unknown error"])[0][:120]
        raise RobotError(f"{urdf_path.name}: not a valid URDF ({first}); fix the file") from None
    if model.nq == 0:
        raise RobotError(f"{urdf_path.name}: the robot has no movable joints")
    if model.nq != model.nv:
        raise RobotError(
            f"{urdf_path.name}: continuous joints are not supported; "
            "give every joint position limits (type revolute)"
        )
    return model


def _per_joint(value, n: int, what: str, where: str) -> np.ndarray:
    arr = np.array(value, dtype=float) if not isinstance(value, int | float) else np.full(n, float(value))
    if arr.shape != (n,) or not np.all(np.isfinite(arr)) or (arr <= 0).any():
        raise RobotError(f"{where}: {what} must be a positive number or a list of {n} positive numbers")
    return arr


def _resolve_urdf(raw: dict, base_dir: Path, where: str) -> Path:
    if "urdf" in raw:
        return (base_dir / raw["urdf"]).resolve()
    if "example_robot_data" in raw:
        return example_robot_data_dir() / raw["example_robot_data"]
    raise RobotError(f"{where}: [robot] needs urdf = \"file.urdf\" or example_robot_data = \"pkg/urdf/x.urdf\"")


def _load_from_toml(toml_path: Path, *, urdf_override: Path | None = None) -> Robot:
    where = toml_path.name
    try:
        raw = tomllib.loads(toml_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as err:
        raise RobotError(f"{where}: not a valid TOML file ({err})") from None
    robot_t = raw.get("robot", {})
    limits_t = raw.get("limits", {})
    place_t = raw.get("placement", {})
    work_t = raw.get("workspace", {})
    urdf_path = urdf_override or _resolve_urdf(robot_t, toml_path.parent, where)
    if not urdf_path.is_file():
        raise RobotError(f"{where}: robot description {str(urdf_path)!r} does not exist")
    full_model = _build_model(urdf_path)
    try:
        placement = Placement(
            position=tuple(float(x) for x in place_t.get("position_m", (0.0, 0.0, 0.0))),
            quaternion=tuple(float(x) for x in place_t.get("quaternion_xyzw", (0.0, 0.0, 0.0, 1.0))),
        )
        if len(placement.position) != 3 or len(placement.quaternion) != 4:
            raise ValueError
        if not np.isfinite(np.r_[placement.position, placement.quaternion]).all() or np.linalg.norm(placement.quaternion) < 1e-9:
            raise ValueError
    except (TypeError, ValueError):
        raise RobotError(f"{where}: [placement] needs position_m = [x, y, z] and quaternion_xyzw = [x, y, z, w]") from None
    return _assemble(
        full_model,
        where=where,
        name=str(robot_t.get("name", toml_path.stem)),
        urdf_path=urdf_path,
        tool_frame=robot_t.get("tool_frame"),
        home=robot_t.get("home_q_rad"),
        locked=robot_t.get("locked_joints", []),
        tool_offset=robot_t.get("tool_offset_m", (0.0, 0.0, 0.0)),
        limits=limits_t,
        placement=placement,
        work=work_t,
        source=toml_path,
    )


def _load_with_defaults(urdf_path: Path) -> Robot:
    model = _build_model(urdf_path)
    return _assemble(
        model, where=urdf_path.name, name=urdf_path.stem, urdf_path=urdf_path, tool_frame=None,
        home=None, locked=[], tool_offset=(0.0, 0.0, 0.0), limits={}, placement=Placement(),
        work={}, source=None,
    )


def _assemble(
    full_model: pin.Model, *, where: str, name: str, urdf_path: Path, tool_frame, home, locked,
    tool_offset, limits: dict, placement: Placement, work: dict, source: Path | None,
) -> Robot:
    joint_names = list(full_model.names[1:])
    locked = [str(j) for j in locked]
    missing = [j for j in locked if j not in joint_names]
    if missing:
        raise RobotError(f"{where}: locked joint {missing[0]!r} is not in the robot; valid joints: {', '.join(joint_names)}")
    if locked:
        ids = [full_model.getJointId(j) for j in locked]
        q_ref = np.clip(np.zeros(full_model.nq), full_model.lowerPositionLimit, full_model.upperPositionLimit)
        model = pin.buildReducedModel(full_model, ids, q_ref)
    else:
        model = full_model
    joint_names = list(model.names[1:])
    n = model.nq
    frames = body_frames(model)
    if tool_frame is None:
        tool_frame = frames[-1]
    if not model.existFrame(str(tool_frame)):
        raise RobotError(f"{where}: tool frame {tool_frame!r} is not in the robot; valid frames: {', '.join(frames)}")
    tool_frame = str(tool_frame)
    try:
        offset = np.array(tool_offset, dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise RobotError(f"{where}: tool_offset_m must be [x, y, z] in the tool frame [m]") from None
    if np.linalg.norm(offset) > 0:
        # A TCP beyond the flange (e.g. a gripper): a new frame offset along the tool frame.
        parent = model.frames[model.getFrameId(tool_frame)]
        tcp_name = f"{tool_frame}_tcp"
        model.addFrame(pin.Frame(tcp_name, parent.parentJoint, model.getFrameId(tool_frame),
                                 parent.placement * pin.SE3(np.eye(3), offset), pin.FrameType.OP_FRAME))
        tool_frame = tcp_name
    lower, upper = np.array(model.lowerPositionLimit), np.array(model.upperPositionLimit)
    if home is None:
        home_q = np.clip(np.zeros(n), lower, upper)
    else:
        try:
            home_q = np.array(home, dtype=float).reshape(n)
        except (TypeError, ValueError):
            raise RobotError(f"{where}: home_q_rad must list {n} joint angles ({', '.join(joint_names)})") from None
        outside = np.flatnonzero((home_q < lower - 1e-9) | (home_q > upper + 1e-9))
        if outside.size:
            j = int(outside[0])
            raise RobotError(f"{where}: home_q_rad[{j}] = {home_q[j]:.3f} rad is outside {joint_names[j]}'s limits "
                             f"[{lower[j]:.3f}, {upper[j]:.3f}]")
    urdf_vel = np.array(model.velocityLimit, dtype=float)
    vel = _per_joint(limits.get("max_velocity_rad_s", urdf_vel.tolist()), n, "max_velocity_rad_s", where)
    over = np.flatnonzero((urdf_vel > 0) & (vel > urdf_vel + 1e-9))
    if over.size:
        j = int(over[0])
        raise RobotError(f"{where}: max_velocity_rad_s for {joint_names[j]} is {vel[j]:g}, above the URDF limit "
                         f"{urdf_vel[j]:g} rad/s; lower it")
    acc = _per_joint(limits.get("max_acceleration_rad_s2", DEFAULT_ACCELERATION_RAD_S2), n, "max_acceleration_rad_s2", where)
    jerk = _per_joint(limits.get("max_jerk_rad_s3", DEFAULT_JERK_RAD_S3), n, "max_jerk_rad_s3", where)
    fraction = float(limits.get("nominal_speed_fraction", DEFAULT_NOMINAL_SPEED_FRACTION))
    if not (0 < fraction <= 1):
        raise RobotError(f"{where}: nominal_speed_fraction must be in (0, 1], got {fraction:g}")
    step = float(limits.get("max_joint_step_rad", DEFAULT_MAX_JOINT_STEP_RAD))
    if not (0 < step <= math.pi):
        raise RobotError(f"{where}: max_joint_step_rad must be in (0, pi], got {step:g}")
    table = work.get("table_z_m")
    defaults = (("table_margin_m", DEFAULT_TABLE_MARGIN_M), ("clearance_margin_m", DEFAULT_CLEARANCE_MARGIN_M),
                ("link_radius_m", DEFAULT_LINK_RADIUS_M), ("link_table_margin_m", DEFAULT_LINK_TABLE_MARGIN_M),
                ("link_clearance_margin_m", DEFAULT_LINK_CLEARANCE_MARGIN_M))
    try:
        margins = {k: float(work.get(k, d)) for k, d in defaults}
    except (TypeError, ValueError):
        margins = {"": math.nan}
    if any(not (math.isfinite(v) and v >= 0) for v in margins.values()):
        raise RobotError(f"{where}: {', '.join(k for k, _ in defaults)} in [workspace] must be numbers >= 0 [m]")
    words_t = work.get("link_words", {})
    if not isinstance(words_t, dict) or not all(isinstance(v, str) for v in words_t.values()):
        raise RobotError(f"{where}: [workspace.link_words] maps link names to words, e.g. link3 = \"the elbow\"")
    unknown = sorted(set(words_t) - set(frames))
    if unknown:
        raise RobotError(f"{where}: link_words names {unknown[0]!r}, not a link of the robot; valid links: {', '.join(frames)}")
    config = RobotConfig(
        name=name, urdf_path=urdf_path, tool_frame=tool_frame, home_q_rad=home_q,
        max_velocity_rad_s=vel, max_acceleration_rad_s2=acc, max_jerk_rad_s3=jerk,
        nominal_speed_fraction=fraction, max_joint_step_rad=step,
        tool_offset_m=tuple(float(x) for x in offset), locked_joints=tuple(locked),
        placement=placement, table_z_m=None if table is None else float(table),
        link_words=tuple((str(k), v) for k, v in words_t.items()), source=source, **margins,
    )
    return Robot(model, config)
