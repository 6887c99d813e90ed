"""A test double for `xarm.wrapper.XArmAPI`, the SDK class boundary (no xArm is reachable here).

Same method names and parameters as the installed SDK (tests/unit/test_execution_xarm.py
checks them); every call is recorded with its arguments and the (fake) clock time, in
the order the real SDK would receive them.
"""

from __future__ import annotations

MOVING = {"motion_enable", "set_mode", "set_state", "set_servo_angle", "set_servo_angle_j"}
"""SDK calls that can make the arm move (or change how it moves)."""


class FakeClock:
    """Time passes only when the backend sleeps."""

    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += max(0.0, seconds)


class FakeXArmAPI:
    """Stands in for `xarm.wrapper.XArmAPI` (degrees and millimetres, like the SDK's default).

    `calls` lists (method, args, kwargs, clock time). Measured joints follow the last
    set-point at once, unless `stuck_after` servo calls have been made (then they stay).
    After `error_after` servo calls `error_code` becomes `error`.
    """

    def __init__(self, clock: FakeClock, start_deg, *, error_after: int | None = None, error: int = 31,
                 stuck_after: int | None = None):
        self.clock = clock
        self.calls: list[tuple[str, tuple, dict, float]] = []
        self.connected = True
        self.error_code = 0
        self.warn_code = 0
        self._angles = [float(a) for a in start_deg] + [0.0]  # the SDK reports 7 values for an xArm6
        self._servo_calls = 0
        self._error_after, self._error, self._stuck_after = error_after, error, stuck_after

    def _log(self, name, args, kwargs):
        self.calls.append((name, args, kwargs, self.clock()))

    def get_servo_angle(self, servo_id=None, is_radian=None, is_real=False):
        self._log("get_servo_angle", (), {"is_radian": is_radian})
        assert is_radian is False, "the backend must ask for degrees explicitly"
        return 0, list(self._angles)

    def motion_enable(self, enable=True, servo_id=None):
        self._log("motion_enable", (), {"enable": enable})
        return 0

    def set_mode(self, mode=0, detection_param=0):
        self._log("set_mode", (mode,), {})
        return 0

    def set_state(self, state=0):
        self._log("set_state", (state,), {})
        return 0

    def set_servo_angle(self, servo_id=None, angle=None, speed=None, mvacc=None, mvtime=None, relative=False,
                        is_radian=None, wait=False, timeout=None, radius=None, **kwargs):
        self._log("set_servo_angle", (), {"angle": list(angle), "speed": speed, "mvacc": mvacc, "wait": wait,
                                          "is_radian": is_radian})
        self._angles[: len(angle)] = list(angle)  # arrives by the next poll
        return 0

    def set_servo_angle_j(self, angles, speed=None, mvacc=None, mvtime=None, is_radian=None, **kwargs):
        self._log("set_servo_angle_j", (list(angles),), {"is_radian": is_radian})
        self._servo_calls += 1
        if self._stuck_after is None or self._servo_calls <= self._stuck_after:
            self._angles[: len(angles)] = list(angles)
        if self._error_after is not None and self._servo_calls >= self._error_after:
            self.error_code = self._error
        return 0

    def disconnect(self):
        self._log("disconnect", (), {})

    def names(self) -> list[str]:
        return [c[0] for c in self.calls]
