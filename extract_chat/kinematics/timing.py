"""Time-parameterise joint waypoints with Ruckig: jerk-limited, at rest at both ends.

Why it is built this way:
- The free Ruckig has no local waypoint support (`intermediate_positions` calls a remote
  API, so it is never set). Instead each waypoint-to-waypoint segment is one
  single-target calculation from the state reached at the previous waypoint to the next
  one with a chosen pass-through velocity and zero acceleration, so the chained profile
  is continuous in position, velocity and acceleration.
- Pass-through states come from a clamped cubic spline through the waypoints, timed by
  a small time-optimal-path-style speed profile and stretched as a whole until its
  velocity, acceleration and (piecewise constant) jerk sit within 80% of the limits.
  Such a smooth motion exists, so Ruckig's time-optimal segments between its states
  stay close to it (measured: < 0.5 mm from the straight lines between waypoints).
  Zero accelerations at every waypoint were tried first: with dense waypoints the jerk
  limit then caps each segment's velocity change at j T^2 / 4 and the motion crawls.
- Speed scaling: a factor k in (0, 1] multiplies all three limits (velocity,
  acceleration, jerk), so "50% of the limits" means exactly that; k = 1 is the hard
  limit and the caller caps k there. The caller may give the acceleration and jerk
  their own factors: the robot stage scales time (v * s, a * s^2, j * s^3), so a speed
  scale s changes the duration by exactly 1 / s while no limit is reached.
- Every Ruckig `Result` is checked; a failure is an `InfeasibleTrajectory` naming the
  segment's end waypoint.
"""

from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass

import numpy as np
import ruckig

from extract_chat.errors import InfeasibleTrajectory
from extract_chat.kinematics.spline import ClampedCubic, clamped_cubic

_OK = (ruckig.Result.Working, ruckig.Result.Finished)


@dataclass(frozen=True)
class JointTrajectory:
    """Sampled joint trajectory: times [s] (M,), positions [rad], velocities [rad/s],
    accelerations [rad/s^2] (M, nq), named like the URDF's joints."""

    joint_names: tuple[str, ...]
    times_s: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray

    @property
    def duration_s(self) -> float:
        return float(self.times_s[-1])

    def __len__(self) -> int:
        return len(self.times_s)

    def to_json_dict(self) -> dict:
        """ROS `trajectory_msgs/JointTrajectory`-shaped dict; time_from_start in float s."""
        return {
            "joint_names": list(self.joint_names),
            "points": [
                {
                    "positions": p.tolist(),
                    "velocities": v.tolist(),
                    "accelerations": a.tolist(),
                    "time_from_start": float(t),
                }
                for t, p, v, a in zip(self.times_s, self.positions, self.velocities, self.accelerations, strict=True)
            ],
        }

    def to_csv(self, path_or_file) -> None:
        """Write `time` then one position column per joint [s, rad]."""
        if isinstance(path_or_file, str | os.PathLike):
            with open(path_or_file, "w", newline="", encoding="utf-8") as f:
                self._write_csv(f)
        else:
            self._write_csv(path_or_file)

    def _write_csv(self, f: io.TextIOBase) -> None:
        writer = csv.writer(f)
        writer.writerow(["time", *self.joint_names])
        for t, p in zip(self.times_s, self.positions, strict=True):
            writer.writerow([f"{t:.6f}", *(f"{x:.9f}" for x in p)])


@dataclass(frozen=True)
class TimedWaypoints:
    """A timed trajectory through waypoints: the samples, when each waypoint is passed."""

    trajectory: JointTrajectory
    waypoint_times_s: np.ndarray
    waypoint_velocities: np.ndarray


LIMIT_USE = 0.8
"""Share of the limits the planned spline may use; Ruckig gets the full limits, so each
segment has slack to meet the pass-through states taken from the spline."""


def estimate_segment_times(
    delta: np.ndarray, segment_v: np.ndarray, segment_a: np.ndarray, segment_j: np.ndarray
) -> np.ndarray:
    """First guess of the time (N-1,) [s] per segment, from a speed profile along the path.

    The path is parameterised by sigma, the time it would take at full joint speed (each
    segment: its slowest joint at its velocity limit). A speed ratio r = dsigma/dt in
    [0, 1] is chosen per waypoint as in time-optimal path parameterisation: at most 1,
    at most what the path's bend allows (joint acceleration ~ q'' r^2), and reachable
    from rest at both ends under acceleration and jerk (forward and backward passes).
    """
    dist = np.abs(delta)
    d_sigma = np.maximum(np.max(dist / segment_v, axis=1), 1e-6)  # (N-1,)
    n_wp = len(d_sigma) + 1
    slope = delta / d_sigma[:, None]  # dq/dsigma [rad/s], |slope| <= v_lim
    ratio_max = np.ones(n_wp)
    if n_wp > 2:
        bend = 2.0 * (slope[1:] - slope[:-1]) / (d_sigma[:-1] + d_sigma[1:])[:, None]
        a_lim = LIMIT_USE * np.minimum(segment_a[:-1], segment_a[1:])
        r_bend = np.sqrt(np.min(a_lim / np.maximum(np.abs(bend), 1e-12), axis=1))
        ratio_max[1:-1] = np.minimum(1.0, r_bend)
    # Path acceleration [1/s] and jerk [1/s^2]: joint values ~ slope times these.
    alpha = 0.5 * LIMIT_USE * np.min(segment_a / segment_v)
    jerk = 0.5 * LIMIT_USE * np.min(segment_j / segment_v)
    sigma = np.r_[0.0, np.cumsum(d_sigma)]

    def from_rest(s: np.ndarray) -> np.ndarray:
        # Constant jerk from rest: r = J t^2 / 2, sigma = J t^3 / 6; then constant alpha.
        return np.minimum(np.sqrt(2.0 * alpha * s), 0.5 * jerk * np.cbrt(6.0 * s / jerk) ** 2)

    r = np.minimum(ratio_max, np.minimum(from_rest(sigma), from_rest(sigma[-1] - sigma)))
    for i in range(n_wp - 1):
        r[i + 1] = min(r[i + 1], np.sqrt(r[i] ** 2 + 2.0 * alpha * d_sigma[i]))
    for i in range(n_wp - 2, -1, -1):
        r[i] = min(r[i], np.sqrt(r[i + 1] ** 2 + 2.0 * alpha * d_sigma[i]))
    return 2.0 * d_sigma / np.maximum(r[:-1] + r[1:], 1e-9)


def _spline_limit_ratio(spline: ClampedCubic, t_seg: np.ndarray, segment_v, segment_a, segment_j) -> float:
    """Largest max(v/v_lim, sqrt(a/a_lim), cbrt(j/j_lim)) of the spline over all segments.

    Stretching time by that factor brings every segment within the limits (velocity
    scales by 1/s, acceleration 1/s^2, jerk 1/s^3).
    """
    c = spline.coefficients  # (4, N-1, nq): c0 x^3 + c1 x^2 + c2 x + c3 on each segment
    dur = t_seg[:, None]
    jerk = 6.0 * np.abs(c[0])
    acc = np.maximum(np.abs(2.0 * c[1]), np.abs(6.0 * c[0] * dur + 2.0 * c[1]))
    vel = np.maximum(np.abs(c[2]), np.abs(3.0 * c[0] * dur**2 + 2.0 * c[1] * dur + c[2]))
    with np.errstate(divide="ignore", invalid="ignore"):
        x_peak = -c[1] / (3.0 * c[0])
        v_peak = np.abs(3.0 * c[0] * x_peak**2 + 2.0 * c[1] * x_peak + c[2])
    vel = np.maximum(vel, np.where((x_peak > 0) & (x_peak < dur), np.nan_to_num(v_peak), 0.0))
    ratio = np.maximum.reduce([
        vel / (LIMIT_USE * segment_v),
        np.sqrt(acc / (LIMIT_USE * segment_a)),
        np.cbrt(jerk / (LIMIT_USE * segment_j)),
    ])
    return float(ratio.max())


def pass_through_states(
    waypoint_q: np.ndarray, segment_v: np.ndarray, segment_a: np.ndarray, segment_j: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Planned segment times (N-1,) [s], and velocity and acceleration (N, nq) at each waypoint.

    A clamped cubic spline (at rest at both ends) through the waypoints at the estimated
    times, stretched as a whole until its velocity, acceleration and (piecewise
    constant) jerk are within `LIMIT_USE` of the limits: a smooth motion that satisfies
    the limits exists, and its states at the waypoints are what Ruckig must meet.
    """
    q = np.asarray(waypoint_q, dtype=float)
    delta = np.diff(q, axis=0)  # (N-1, nq)
    t_seg = estimate_segment_times(delta, segment_v, segment_a, segment_j)
    spline = clamped_cubic(np.r_[0.0, np.cumsum(t_seg)], q)
    stretch = _spline_limit_ratio(spline, t_seg, segment_v, segment_a, segment_j)
    if stretch > 1.0:
        t_seg = t_seg * stretch
        spline = clamped_cubic(np.r_[0.0, np.cumsum(t_seg)], q)
    v = spline.at_knots(1)
    a = spline.at_knots(2)
    v[0] = v[-1] = 0.0
    a[0] = a[-1] = 0.0
    if len(q) > 2:
        v_lim = np.minimum(segment_v[:-1], segment_v[1:])
        a_lim = np.minimum(segment_a[:-1], segment_a[1:])
        j_lim = np.minimum(segment_j[:-1], segment_j[1:])
        inner_v = np.clip(v[1:-1], -0.95 * v_lim, 0.95 * v_lim)
        # The waypoint ends one segment and starts the next, so neither the velocity
        # reached after it (a along v) nor before it (a against v) may pass the limit:
        # |v| + a^2 / (2 j) <= v_lim, kept with a 10% margin.
        room = 0.9 * np.sqrt(2.0 * j_lim * np.maximum(v_lim - np.abs(inner_v), 0.0))
        a_cap = np.minimum(0.95 * a_lim, room)
        v[1:-1] = inner_v
        a[1:-1] = np.clip(a[1:-1], -a_cap, a_cap)
    return t_seg, v, a


def time_waypoints(
    waypoint_q: np.ndarray,
    *,
    joint_names: tuple[str, ...],
    max_velocity_rad_s: np.ndarray,
    max_acceleration_rad_s2: np.ndarray,
    max_jerk_rad_s3: np.ndarray,
    speed_factor: np.ndarray,
    rate_hz: float = 100.0,
    acceleration_factor: np.ndarray | None = None,
    jerk_factor: np.ndarray | None = None,
) -> TimedWaypoints:
    """Ruckig-timed trajectory through `waypoint_q` (N, nq), starting and ending at rest.

    `speed_factor` (N,) in (0, 1] is the fraction of the hard limits to use around each
    waypoint (a segment uses the mean of its two ends); `acceleration_factor` and
    `jerk_factor` (N,) in (0, 1], when given, are those limits' own fractions (default:
    `speed_factor`). Samples every 1/`rate_hz` s and at the final time.
    """
    q = np.asarray(waypoint_q, dtype=float)
    n_wp, dofs = q.shape
    factor = np.asarray(speed_factor, dtype=float)
    factors = [factor]
    for extra in (acceleration_factor, jerk_factor):
        factors.append(factor if extra is None else np.asarray(extra, dtype=float))
    for f in factors:
        if f.shape != (n_wp,) or not np.all((f > 0) & (f <= 1 + 1e-12)):
            raise ValueError("speed, acceleration and jerk factors must be (N,) values in (0, 1]")
    if not rate_hz > 0:
        raise ValueError("rate_hz must be > 0")
    vmax = np.asarray(max_velocity_rad_s, dtype=float)
    amax = np.asarray(max_acceleration_rad_s2, dtype=float)
    jmax = np.asarray(max_jerk_rad_s3, dtype=float)
    seg_v, seg_a, seg_j = (limit[None, :] * (0.5 * (f[:-1] + f[1:]))[:, None]
                           for limit, f in zip((vmax, amax, jmax), factors, strict=True))
    _, wp_v, wp_a = pass_through_states(q, seg_v, seg_a, seg_j)

    otg = ruckig.Ruckig(dofs)
    inp = ruckig.InputParameter(dofs)
    segments: list[ruckig.Trajectory] = []
    starts = np.zeros(n_wp)
    for i in range(n_wp - 1):
        inp.current_position = q[i].tolist()
        inp.current_velocity = wp_v[i].tolist()
        inp.current_acceleration = wp_a[i].tolist()
        inp.target_position = q[i + 1].tolist()
        inp.target_velocity = wp_v[i + 1].tolist()
        inp.target_acceleration = wp_a[i + 1].tolist()
        inp.max_velocity = seg_v[i].tolist()
        inp.max_acceleration = seg_a[i].tolist()
        inp.max_jerk = seg_j[i].tolist()
        traj = ruckig.Trajectory(dofs)
        try:
            result = otg.calculate(inp, traj)
        except ruckig.RuckigError as err:
            raise InfeasibleTrajectory(i + 1, f"no timed motion reaches this waypoint ({err})") from None
        if result not in _OK:
            raise InfeasibleTrajectory(i + 1, f"no timed motion reaches this waypoint (Ruckig: {result.name})")
        segments.append(traj)
        starts[i + 1] = starts[i] + traj.duration

    total_s = float(starts[-1])
    dt = 1.0 / rate_hz
    times = np.arange(0.0, total_s, dt)
    if len(times) == 0 or total_s - times[-1] > 1e-9:
        times = np.append(times, total_s)
    pos = np.empty((len(times), dofs))
    vel = np.empty_like(pos)
    acc = np.empty_like(pos)
    seg_of = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, max(n_wp - 2, 0))
    for k, (t, s) in enumerate(zip(times, seg_of, strict=True)):
        p, v, a = segments[s].at_time(float(t - starts[s]))
        pos[k], vel[k], acc[k] = p, v, a
    # The last sample is the final waypoint, exactly at rest.
    pos[-1], vel[-1], acc[-1] = q[-1], 0.0, 0.0
    for arr in (times, pos, vel, acc, starts, wp_v):
        arr.setflags(write=False)
    return TimedWaypoints(JointTrajectory(tuple(joint_names), times, pos, vel, acc), starts, wp_v)
