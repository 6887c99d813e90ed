"""The execution interface: a backend takes a `RobotPlan`, yields progress, then a report.

Why it is built this way:
- A backend's `execute(plan, stop=..., confirm=...)` is a generator: `Progress` items
  while the motion runs (time, measured joints, tool point), then exactly one
  `RunReport`. A progress bar, a recorder or a test reads the same stream, and a new
  backend (a real xArm, a UR through ur-rtde, ROS 2) needs no change anywhere else.
- Confirmation is injected: `confirm(ConfirmRequest) -> bool` is a plain callable, so the
  dialogue can pass a TUI dialog, a typed "yes" or `--yes` without importing any UI here.
  A backend that moves nothing real (the simulator) does not ask.
- Stopping is a `StopSignal` (a thread-safe flag with the first reason given) that the
  backend checks every sample: the TUI's Stop key, Escape and Ctrl+C all set it. A
  backend also stops on its own (contact, an error code, deviation) and says why.
- The report's `outcome` decides the exit code (`EXIT_CODES`): 0 ran cleanly, 4 refused
  before moving, 5 stopped or touched something, 130 interrupted by Ctrl+C.
- Units in names: times [s], joints [rad], points [m] in the scene's world frame.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

if TYPE_CHECKING:
    from extract_chat.kinematics.plan import RobotPlan

COMPLETED = "completed"
"""The whole plan ran and nothing was touched."""
TOUCHED = "touched"
"""The plan ran (or was stopped) and a robot geom touched the table or an object."""
STOPPED = "stopped"
"""Stopped before the end: the Stop key, an error code, or too far from the plan."""
INTERRUPTED = "interrupted"
"""Stopped before the end by Ctrl+C (the motion was stopped first)."""
REFUSED = "refused"
"""Nothing moved: the confirmation was declined, or the start is unsafe to reach."""

EXIT_CODES = {COMPLETED: 0, REFUSED: 4, TOUCHED: 5, STOPPED: 5, INTERRUPTED: 130}

CTRL_C = "Ctrl+C"
"""The stop reason a keyboard interrupt gives (the report's outcome is then INTERRUPTED)."""


class StopSignal:
    """A thread-safe request to stop, with the first reason given ("Stop key", "Ctrl+C")."""

    def __init__(self) -> None:
        self._event = threading.Event()
        self._reason: str | None = None
        self._lock = threading.Lock()

    def request(self, reason: str) -> None:
        with self._lock:
            if self._reason is None:
                self._reason = reason
            self._event.set()

    def is_set(self) -> bool:
        return self._event.is_set()

    @property
    def reason(self) -> str | None:
        return self._reason


@dataclass(frozen=True)
class ConfirmRequest:
    """What a person must agree to before a real arm moves.

    `target` names the arm ("the xArm at 192.168.1.215"); `duration_s` covers the approach
    and the plan; `max_joint_speed_rad_s` is the largest planned joint speed.
    """

    backend: str
    target: str
    duration_s: float
    max_joint_speed_rad_s: float
    approach_s: float = 0.0
    details: tuple[str, ...] = ()

    def text(self) -> str:
        """The question, in one paragraph."""
        approach = (f", starting with a {self.approach_s:.1f} s approach from where it stands"
                    if self.approach_s > 0 else "")
        lines = [f"Move {self.target} for {self.duration_s:.1f} s{approach}; largest joint speed "
                 f"{self.max_joint_speed_rad_s:.2f} rad/s ({np.degrees(self.max_joint_speed_rad_s):.0f} deg/s)."]
        lines += list(self.details)
        lines.append("Type yes to move it; anything else cancels.")
        return "\n".join(lines)


Confirm = Callable[[ConfirmRequest], bool]
"""Asked before a real arm moves; True only for an explicit yes."""


def never_confirm(_request: ConfirmRequest) -> bool:
    """The confirmation when nobody can answer: refuse (nothing moves)."""
    return False


@dataclass(frozen=True)
class Progress:
    """One measured sample while the motion runs [s, rad, m in the scene's world frame]."""

    time_s: float
    duration_s: float
    measured_q: np.ndarray
    tool_position_world: np.ndarray

    @property
    def fraction(self) -> float:
        return 1.0 if self.duration_s <= 0 else min(1.0, max(0.0, self.time_s / self.duration_s))


@dataclass(frozen=True)
class Contact:
    """One contact episode between a robot link and the table or an object.

    From `start_s` to `end_s` [s, plan time] the two touched; `max_depth_m` is the deepest
    penetration, reached at `deepest_s`.
    """

    link: str
    other: str
    start_s: float
    end_s: float
    max_depth_m: float
    deepest_s: float

    def text(self) -> str:
        span = (f"at t = {self.start_s:.2f} s" if self.end_s - self.start_s < 1e-9
                else f"from t = {self.start_s:.2f} to {self.end_s:.2f} s")
        return f"{self.link} touched {self.other} {span}, {self.max_depth_m * 1000:.1f} mm deep"

    def to_json(self) -> dict:
        return {"link": self.link, "other": self.other, "start_s": self.start_s, "end_s": self.end_s,
                "max_depth_m": self.max_depth_m, "deepest_s": self.deepest_s}


@dataclass(frozen=True)
class RunReport:
    """What happened when a plan ran. Arrays are read-only.

    `measured_times_s` (K,) and `measured_q` (K, nq) are the measured joints at each plan
    sample reached; `max_tracking_error_m` is the largest distance between the measured
    and the planned tool point at those samples (at `max_tracking_error_time_s`);
    `excluded` says which contacts are not counted and why; `bug` is set when a plan our
    checks called executable touched something.
    """

    backend: str
    target: str
    outcome: str
    joint_names: tuple[str, ...]
    planned_duration_s: float
    ran_s: float
    wall_s: float
    max_tracking_error_m: float
    max_tracking_error_time_s: float
    max_orientation_error_rad: float
    final_q: np.ndarray
    final_tool_position_world: np.ndarray
    final_tool_quaternion_world: np.ndarray
    measured_times_s: np.ndarray
    measured_q: np.ndarray
    contacts: tuple[Contact, ...] = ()
    stop_reason: str | None = None
    excluded: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()
    bug: str | None = None
    extra: dict = field(default_factory=dict)
    """Backend-specific figures (JSON-able), e.g. the simulator's timestep and gains."""

    @property
    def exit_code(self) -> int:
        return EXIT_CODES[self.outcome]

    @property
    def moved(self) -> bool:
        return self.outcome != REFUSED

    @property
    def rt_factor(self) -> float:
        """Plan time run per wall-clock second (inf when no time was measured)."""
        return self.ran_s / self.wall_s if self.wall_s > 0 else float("inf")

    def summary(self) -> str:
        """One or two lines for a reply ("ran 3.1 s in simulation: no contact, ...")."""
        where = "in simulation" if self.backend == "sim" else f"on {self.target}"
        if self.outcome == REFUSED:
            return f"did not move {self.target}: {self.stop_reason}"
        contact = ("no contact" if not self.contacts
                   else f"{len(self.contacts)} contact{'s' * (len(self.contacts) > 1)} ({self.contacts[0].text()})")
        track = f"largest tracking error {self.max_tracking_error_m * 1000:.1f} mm"
        if self.outcome in (STOPPED, INTERRUPTED) or (self.outcome == TOUCHED and self.stop_reason):
            head = f"stopped after {self.ran_s:.1f} of {self.planned_duration_s:.1f} s {where} ({self.stop_reason})"
        else:
            head = f"ran {self.ran_s:.1f} s {where}"
        text = f"{head}: {contact}, {track}"
        if self.bug:
            text += f"\nBUG: {self.bug}"
        return text

    def lines(self) -> list[str]:
        """The full report, one fact per line, for the explanation panel and the CLI."""
        out = [f"backend: {self.backend} ({self.target})", f"outcome: {self.outcome}"]
        if self.stop_reason:
            out.append(f"stop reason: {self.stop_reason}")
        if self.outcome == REFUSED:
            return out + [f"note: {n}" for n in self.notes]
        out.append(f"ran {self.ran_s:.2f} of {self.planned_duration_s:.2f} s planned")
        rt = "inf" if not np.isfinite(self.rt_factor) else f"{self.rt_factor:.1f}x"
        out.append(f"time: {self.ran_s:.2f} s of motion in {self.wall_s:.2f} s wall ({rt} real time)")
        out.append(f"largest tool tracking error: {self.max_tracking_error_m * 1000:.2f} mm "
                   f"(t = {self.max_tracking_error_time_s:.2f} s)")
        out.append(f"largest tool orientation error: {np.degrees(self.max_orientation_error_rad):.2f} deg")
        if self.contacts:
            out.append(f"contacts: {len(self.contacts)}")
            out += [f"  {c.text()}" for c in self.contacts]
        else:
            out.append("contacts: none")
        out += [f"not counted: {e}" for e in self.excluded]
        p, q = self.final_tool_position_world, self.final_tool_quaternion_world
        out.append(f"final tool pose (world): position [{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}] m, "
                   f"quaternion xyzw [{q[0]:.4f}, {q[1]:.4f}, {q[2]:.4f}, {q[3]:.4f}]")
        out.append("final joints [rad]: " + ", ".join(f"{n} {v:.4f}" for n, v in zip(self.joint_names, self.final_q, strict=True)))
        out += [f"note: {n}" for n in self.notes]
        if self.bug:
            out.append(f"BUG: {self.bug}")
        return out

    def to_json(self) -> dict:
        """Every figure, JSON-ready (the measured samples are left out; see `measured_json`)."""
        return {
            "backend": self.backend, "target": self.target, "outcome": self.outcome,
            "exit_code": self.exit_code, "planned_duration_s": self.planned_duration_s,
            "ran_s": self.ran_s, "wall_s": self.wall_s,
            "rt_factor": None if not np.isfinite(self.rt_factor) else self.rt_factor,
            "max_tracking_error_m": self.max_tracking_error_m,
            "max_tracking_error_time_s": self.max_tracking_error_time_s,
            "max_orientation_error_rad": self.max_orientation_error_rad,
            "contacts": [c.to_json() for c in self.contacts],
            "stop_reason": self.stop_reason, "excluded": list(self.excluded), "notes": list(self.notes),
            "bug": self.bug, "joint_names": list(self.joint_names), "final_q": self.final_q.tolist(),
            "final_tool_position_world": self.final_tool_position_world.tolist(),
            "final_tool_quaternion_world": self.final_tool_quaternion_world.tolist(),
            **self.extra,
        }

    def measured_json(self) -> dict:
        """The measured joints, shaped like the recorder's joint trajectories."""
        return {"joint_names": list(self.joint_names), "times_s": self.measured_times_s.tolist(),
                "positions": self.measured_q.tolist()}


def frozen(array) -> np.ndarray:
    """A read-only float copy (reports and progress items are values)."""
    out = np.array(array, dtype=float)
    out.setflags(write=False)
    return out


class Backend(Protocol):
    """Runs plans. `name` is what `--backend` calls it; `target` is what it moves."""

    name: str
    target: str

    def execute(self, plan: RobotPlan, *, stop: StopSignal, confirm: Confirm = never_confirm) -> Iterator[Progress | RunReport]:
        """Progress items while the motion runs, then exactly one `RunReport`."""
        ...


def run_to_report(events: Iterable[Progress | RunReport],
                  on_progress: Callable[[Progress], None] | None = None) -> RunReport:
    """Drain a backend's stream, passing each progress item on; return its report."""
    report = None
    for item in events:
        if isinstance(item, RunReport):
            report = item
        elif on_progress is not None:
            on_progress(item)
    if report is None:
        raise RuntimeError("the backend ended without a report")
    return report


def open_backend(name: str, robot, scene, *, robot_ip: str | None = None) -> Backend:
    """The backend called `name` for `robot` in `scene` (its heavy imports happen here)."""
    from extract_chat.errors import UserInputError

    if name == "sim":
        from extract_chat.execution.sim import SimBackend

        return SimBackend(robot, scene)
    if name == "xarm":
        from extract_chat.execution.xarm import XArmBackend

        if not robot_ip:
            raise UserInputError("the xarm backend needs the arm's address: --robot-ip ADDRESS")
        return XArmBackend(robot, scene, robot_ip)
    from extract_chat.execution import BACKENDS

    raise UserInputError(f"unknown backend {name!r}; valid backends: {', '.join(BACKENDS)}")
