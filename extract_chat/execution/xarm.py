"""The `xarm` backend: stream a plan to a real UFACTORY xArm through `xarm-python-sdk`.

Why it is built this way:
- Nothing moves before an explicit yes. The arm's measured joints are read first (a
  read moves nothing); if they are not at the plan's first sample, an approach move from
  the measured state is planned with Ruckig (the same timing as every plan, at the
  robot's nominal share of its limits), checked against the table and the objects like
  any plan, and included in the confirmation with the address, the total duration and
  the largest joint speed. Farther than `MAX_APPROACH_RAD` on any joint is refused: a
  long unsupervised move to the start is not an approach. A declined confirmation
  sends nothing that moves.
- Order on the wire (the tests' double checks it): read the measured joints; enable
  motion and make the approach as the controller's own joint move (position mode, at
  the Ruckig profile's peak speed, polled every sample period until it arrives); set up
  servo mode (`set_mode(1)`, `set_state(0)`); stream every sample with
  `set_servo_angle_j` at the plan's rate (a monotonic clock schedules each send; the
  clock and the sleep are injected for tests); stop (`set_state(4)`), at the end too
  (the plan ends at rest, so the final stop changes nothing but leaves the arm held).
- Stop at once on the StopSignal (Stop key, Escape, Ctrl+C), on any SDK error or warning
  code (checked before every send and on every call's return code), and when a
  measured joint leaves the last sent sample by more than `DEVIATION_TOLERANCE_RAD`.
- Units are explicit at the boundary: every SDK call passes `is_radian=False` and gets
  degrees (and millimetres for positions), converted by `rad_to_sdk_deg`,
  `sdk_deg_to_rad` and `sdk_mm_to_m`; nothing else here speaks the SDK's units.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterator

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.execution.backend import (
    COMPLETED,
    CTRL_C,
    INTERRUPTED,
    REFUSED,
    STOPPED,
    Confirm,
    ConfirmRequest,
    Progress,
    RunReport,
    StopSignal,
    frozen,
    never_confirm,
)

START_TOLERANCE_RAD = math.radians(0.2)
"""Measured joints this close to the first sample need no approach."""
MAX_APPROACH_RAD = math.radians(30.0)
"""Farther than this on any joint, the start is refused rather than approached."""
DEVIATION_TOLERANCE_RAD = math.radians(3.0)
"""A measured joint this far from the last sent sample stops the stream."""
APPROACH_TIMEOUT_FACTOR = 3.0
STOP_STATE = 4
SERVO_MODE, POSITION_MODE = 1, 0


def rad_to_sdk_deg(q_rad) -> list[float]:
    """Our joint angles [rad] as the SDK's default unit [deg]."""
    return [float(math.degrees(v)) for v in np.asarray(q_rad, dtype=float)]


def sdk_deg_to_rad(angles_deg) -> np.ndarray:
    """The SDK's joint angles [deg] in ours [rad]."""
    return np.radians(np.asarray(angles_deg, dtype=float))


def sdk_mm_to_m(values_mm) -> np.ndarray:
    """The SDK's positions [mm] in ours [m]."""
    return np.asarray(values_mm, dtype=float) / 1000.0


def sdk_class():
    """The SDK's `XArmAPI`, imported so that it keeps stdout ours: on import the SDK prints
    "SDK_VERSION: ..." to stdout, and its logger writes there too, a hundred "[SDK][ERROR]
    xArm is not connected" lines for one unreachable address. Both broke `--json` output
    (JSON Lines on stdout) and buried the one-line reason our report gives. The import's
    print goes to stderr; the SDK's log goes to stderr, critical messages only."""
    import contextlib
    import logging
    import sys

    with contextlib.redirect_stdout(sys.stderr):
        from xarm.core.utils.log import logger
        from xarm.wrapper import XArmAPI
    for handler in logger.handlers:
        if isinstance(handler, logging.StreamHandler) and handler.stream in (sys.stdout, sys.__stdout__):
            handler.setStream(sys.stderr)
    logger.setLevel(logging.CRITICAL)
    return XArmAPI


def make_api(address: str):
    """The SDK's arm object, connected to `address` (the one place that opens a connection)."""
    return sdk_class()(port=address, is_radian=False, do_not_open=False)


class ArmError(Exception):
    """The SDK said something is wrong; the message says what, in words."""


class XArmBackend:
    """Streams plans to the xArm at `address`. `api_factory(address)` builds the SDK object
    (the real `XArmAPI` by default); `clock`/`sleep` pace the stream [s]."""

    name = "xarm"

    def __init__(self, robot, scene, address: str, *, api_factory: Callable | None = None,
                 clock: Callable[[], float] = time.monotonic, sleep: Callable[[float], None] = time.sleep):
        if not robot.name.startswith("xarm"):
            raise UserInputError(f"the xarm backend drives UFACTORY xArms; the robot is {robot.name!r} "
                                 "(use --robot xarm6 or xarm7)")
        self.robot, self.scene, self.address = robot, scene, address
        self.target = f"the xArm at {address}"
        self._api_factory = api_factory or make_api
        self._clock, self._sleep = clock, sleep

    # -- what happens before anything moves ---------------------------------------

    def plan_approach(self, measured_q: np.ndarray, plan):
        """The Ruckig approach from `measured_q` to the plan's first sample, or None if
        already there; raises ArmError (nothing moved) when it is too far or unsafe."""
        from extract_chat.errors import InfeasibleTrajectory
        from extract_chat.kinematics.checks import first_link_violation, first_violation
        from extract_chat.kinematics.plan import SAMPLE_TOLERANCE_M, link_spheres
        from extract_chat.kinematics.timing import time_waypoints

        robot, scene, cfg = self.robot, self.scene, self.robot.config
        start = np.asarray(plan.joint_trajectory.positions[0])
        gap = np.abs(measured_q - start)
        if gap.max() <= START_TOLERANCE_RAD:
            return None
        j = int(np.argmax(gap))
        if gap[j] > MAX_APPROACH_RAD:
            raise ArmError(f"the arm stands {math.degrees(gap[j]):.0f} deg from the start on {robot.joint_names[j]} "
                           f"(at most {math.degrees(MAX_APPROACH_RAD):.0f} deg is approached); move it near the "
                           "start with the vendor's tools first")
        rate_hz = 1.0 / _period_s(plan)
        try:
            timed = time_waypoints(np.vstack([measured_q, start]), joint_names=robot.joint_names,
                                   max_velocity_rad_s=cfg.max_velocity_rad_s,
                                   max_acceleration_rad_s2=cfg.max_acceleration_rad_s2,
                                   max_jerk_rad_s3=cfg.max_jerk_rad_s3,
                                   speed_factor=np.full(2, cfg.nominal_speed_fraction), rate_hz=rate_hz)
        except InfeasibleTrajectory as err:
            raise ArmError(f"no approach to the start within the limits ({err.reason})") from None
        approach = timed.trajectory
        table_z = robot.table_z_for(scene)
        tool = robot.base_to_world_points(robot.tool_positions_base(approach.positions), scene)
        spheres = link_spheres(robot)
        bad = first_violation(tool, scene, table_z_m=table_z, table_margin_m=cfg.table_margin_m,
                              clearance_margin_m=cfg.clearance_margin_m, tolerance_m=SAMPLE_TOLERANCE_M)
        link_bad = first_link_violation(robot.base_to_world_points(spheres.centres_base(approach.positions), scene),
                                        spheres, scene, table_z_m=table_z, table_margin_m=cfg.link_table_margin_m,
                                        clearance_margin_m=cfg.link_clearance_margin_m, tolerance_m=SAMPLE_TOLERANCE_M)
        if bad is not None or link_bad is not None:
            why = bad.reason if bad is not None else link_bad.reason
            raise ArmError(f"the approach from where the arm stands is not safe: {why}")
        return approach

    # -- the run ------------------------------------------------------------------------

    def execute(self, plan, *, stop: StopSignal | None = None,
                confirm: Confirm = never_confirm) -> Iterator[Progress | RunReport]:
        stop = stop or StopSignal()
        robot = self.robot
        jt = plan.joint_trajectory
        nq = len(robot.joint_names)
        wall0 = self._clock()
        log = _RunLog(nq)
        try:
            api = self._api_factory(self.address)
        except Exception as err:  # noqa: BLE001 - the SDK raises plain exceptions for a bad address
            yield self._report(plan, log, REFUSED, f"could not connect to {self.target} ({err})", wall0)
            return
        try:
            if not getattr(api, "connected", True):
                raise ArmError(f"could not connect to {self.target}; check the address and the cable")
            self._check_codes(api)
            measured = self._read(api, nq)
            log.add(0.0, measured)
            approach = self.plan_approach(measured, plan)
        except ArmError as err:
            _disconnect(api)
            yield self._report(plan, log, REFUSED, str(err), wall0)
            return
        approach_s = 0.0 if approach is None else approach.duration_s
        speeds = [np.abs(jt.velocities).max()] + ([np.abs(approach.velocities).max()] if approach is not None else [])
        details = [f"plan: {jt.duration_s:.1f} s at {1.0 / _period_s(plan):.0f} Hz in servo mode"]
        if approach is not None:
            gap = np.degrees(np.abs(measured - jt.positions[0]))
            details.append(f"approach: {approach_s:.1f} s from the measured joints (largest gap "
                           f"{gap.max():.1f} deg on {robot.joint_names[int(np.argmax(gap))]})")
        request = ConfirmRequest(backend=self.name, target=self.target, duration_s=approach_s + jt.duration_s,
                                 max_joint_speed_rad_s=float(max(speeds)), approach_s=approach_s,
                                 details=tuple(details))
        try:
            agreed = bool(confirm(request))
        except (EOFError, KeyboardInterrupt):
            agreed = False
        if not agreed:
            _disconnect(api)
            yield self._report(plan, log, REFUSED, "the confirmation was declined; nothing was sent", wall0)
            return

        outcome, reason = COMPLETED, None
        try:
            self._call(api, "motion_enable", enable=True)
            self._call(api, "set_mode", POSITION_MODE)
            self._call(api, "set_state", 0)
            if approach is not None:
                self._approach(api, plan, approach, stop)
            if not stop.is_set():  # a stop during the approach must not re-enable motion
                self._call(api, "set_mode", SERVO_MODE)
                self._call(api, "set_state", 0)
                yield from self._stream(api, plan, stop, log)
            if stop.is_set():
                reason = stop.reason
                outcome = INTERRUPTED if reason == CTRL_C else STOPPED
        except KeyboardInterrupt:
            outcome, reason = INTERRUPTED, CTRL_C
        except ArmError as err:
            outcome, reason = STOPPED, str(err)
        finally:
            _stop(api)
            try:
                log.add(log.last_time, self._read(api, nq))
            except (ArmError, Exception):  # noqa: BLE001 - the last read is a courtesy
                pass
            _disconnect(api)
        yield self._report(plan, log, outcome, reason, wall0)

    def _approach(self, api, plan, approach, stop: StopSignal) -> None:
        """The controller's joint move to the start, polled every sample period."""
        target = np.asarray(plan.joint_trajectory.positions[0])
        peak = float(np.abs(approach.velocities).max())
        acc = float(np.max(self.robot.config.max_acceleration_rad_s2) * self.robot.config.nominal_speed_fraction**2)
        self._call(api, "set_servo_angle", angle=rad_to_sdk_deg(target), speed=math.degrees(peak),
                   mvacc=math.degrees(acc), wait=False, is_radian=False)
        period = _period_s(plan)
        deadline = self._clock() + APPROACH_TIMEOUT_FACTOR * approach.duration_s + 1.0
        while True:
            if stop.is_set():
                return
            self._check_codes(api)
            measured = self._read(api, len(target))
            if np.abs(measured - target).max() <= START_TOLERANCE_RAD:
                return
            if self._clock() > deadline:
                raise ArmError("the approach did not reach the start in time; stopped")
            self._sleep(period)

    def _stream(self, api, plan, stop: StopSignal, log) -> Iterator[Progress]:
        jt = plan.joint_trajectory
        times, positions = np.asarray(jt.times_s), np.asarray(jt.positions)
        nq = positions.shape[1]
        t0 = self._clock()
        for k in range(len(times)):
            if stop.is_set():
                return
            self._check_codes(api)
            measured = self._read(api, nq)
            if k > 0:
                gap = np.abs(measured - positions[k - 1])
                log.add(float(times[k - 1]), measured)
                yield Progress(float(times[k - 1]), jt.duration_s, frozen(measured), frozen(self._tool_world(measured)))
                if gap.max() > DEVIATION_TOLERANCE_RAD:
                    j = int(np.argmax(gap))
                    raise ArmError(f"{self.robot.joint_names[j]} left the plan by {math.degrees(gap[j]):.1f} deg "
                                   f"(tolerance {math.degrees(DEVIATION_TOLERANCE_RAD):.0f} deg)")
                if stop.is_set():
                    return
            self._call(api, "set_servo_angle_j", rad_to_sdk_deg(positions[k]), is_radian=False)
            next_s = float(times[k + 1]) if k + 1 < len(times) else float(times[k]) + _period_s(plan)
            wait = t0 + next_s - self._clock()  # the next sample at its own time: the plan's rate
            if wait > 0:
                self._sleep(wait)
        self._check_codes(api)
        measured = self._read(api, nq)
        log.add(float(times[-1]), measured)
        yield Progress(float(times[-1]), jt.duration_s, frozen(measured), frozen(self._tool_world(measured)))

    # -- the SDK boundary -----------------------------------------------------------

    def _call(self, api, name: str, *args, **kwargs) -> None:
        code = getattr(api, name)(*args, **kwargs)
        if code not in (0, None):
            raise ArmError(f"the arm refused {name} (SDK code {code}); stopped")

    def _read(self, api, nq: int) -> np.ndarray:
        code, angles = api.get_servo_angle(is_radian=False)
        if code != 0:
            raise ArmError(f"could not read the arm's joints (SDK code {code})")
        return sdk_deg_to_rad(list(angles)[:nq])

    @staticmethod
    def _check_codes(api) -> None:
        error, warn = int(getattr(api, "error_code", 0) or 0), int(getattr(api, "warn_code", 0) or 0)
        if error:
            raise ArmError(f"the arm reports error code {error}; stopped (see the xArm manual's controller error codes)")
        if warn:
            raise ArmError(f"the arm reports warning code {warn}; stopped (see the xArm manual's controller warn codes)")

    def _tool_world(self, q: np.ndarray) -> np.ndarray:
        return self.robot.base_to_world_points(self.robot.fk(q)[0], self.scene)

    def _report(self, plan, log, outcome: str, reason: str | None, wall0: float) -> RunReport:
        robot, scene = self.robot, self.scene
        jt = plan.joint_trajectory
        times, qs = log.arrays()
        final_q = qs[-1] if len(qs) else np.asarray(jt.positions[0])
        pos, quat = robot.fk(final_q)
        tracking, orient, worst_t = 0.0, 0.0, 0.0
        on_plan = times > 0 if outcome != REFUSED else np.zeros(len(times), bool)
        if on_plan.any():
            idx = np.clip(np.searchsorted(jt.times_s, times[on_plan] - 1e-9), 0, len(jt.times_s) - 1)
            measured_tool = robot.tool_positions_base(qs[on_plan])
            planned_tool = robot.world_to_base_points(plan.tool_positions_world[idx], scene)
            err = np.linalg.norm(measured_tool - planned_tool, axis=1)
            k = int(np.argmax(err))
            tracking, worst_t = float(err[k]), float(times[on_plan][k])
            for q_m, q_p in zip(qs[on_plan], jt.positions[idx], strict=True):
                r = robot.tool_pose_base(q_p).rotation.T @ robot.tool_pose_base(q_m).rotation
                orient = max(orient, math.acos(min(1.0, max(-1.0, (np.trace(r) - 1) / 2))))
        ran_s = float(times[on_plan].max()) if on_plan.any() else 0.0
        return RunReport(
            backend=self.name, target=self.target, outcome=outcome, joint_names=tuple(robot.joint_names),
            planned_duration_s=jt.duration_s, ran_s=ran_s, wall_s=max(self._clock() - wall0, 0.0),
            max_tracking_error_m=tracking, max_tracking_error_time_s=worst_t, max_orientation_error_rad=orient,
            final_q=frozen(final_q), final_tool_position_world=frozen(robot.base_to_world_points(pos, scene)),
            final_tool_quaternion_world=frozen(robot.base_to_world_quaternions(quat, scene)[0]),
            measured_times_s=frozen(times), measured_q=frozen(qs),
            stop_reason=reason,
            excluded=("contacts: a real arm reports none to us; its own collision detection stops it "
                      "with an error code, which stops the stream",),
            notes=((f"last measured joints [deg]: {', '.join(f'{v:.1f}' for v in np.degrees(final_q))}",) if len(qs)
                   else ("no joints were measured (the final pose shown is the plan's start)",)),
        )


class _RunLog:
    """Measured joints with their plan time (0 for the reads before the stream)."""

    def __init__(self, nq: int):
        self.nq = nq
        self.times: list[float] = []
        self.qs: list[np.ndarray] = []

    @property
    def last_time(self) -> float:
        return self.times[-1] if self.times else 0.0

    def add(self, t: float, q: np.ndarray) -> None:
        self.times.append(float(t))
        self.qs.append(np.asarray(q, dtype=float))

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.qs:
            return np.zeros(0), np.zeros((0, self.nq))
        return np.array(self.times), np.array(self.qs).reshape(len(self.qs), self.nq)


def _period_s(plan) -> float:
    times = np.asarray(plan.joint_trajectory.times_s)
    return float(np.median(np.diff(times))) if len(times) > 1 else 0.01


def _stop(api) -> None:
    """Stop the arm now (stop state), whatever happened before."""
    try:
        api.set_state(STOP_STATE)
    except Exception:  # noqa: BLE001 - stopping must never raise over the first problem
        pass


def _disconnect(api) -> None:
    try:
        api.disconnect()
    except Exception:  # noqa: BLE001
        pass
