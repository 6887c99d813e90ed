"""The benchmark's judge: read the change off the ground truth, then hold ours against it.

Why it is built this way:
- The ground truth is the only answer key. What a sample asks for (which way, how
  much) is read from its `output_traj` against its `input_traj`, never from the
  generator's labels (`expected_features`, the intensity) nor from our own
  deformations; this module imports neither (an import contract checks it). Mirroring
  a ground truth (out' = 2 * in - out) therefore flips what counts as right, and a
  ground truth that changes nothing makes every sample unjudgeable (tests check both).
- Every change type becomes a small vector of components, the same for the ground
  truth and for our output:
  - cartesian: the mean shift along x, y and z;
  - dist: the change in closest approach to the object the text names [m];
  - speed: the change in the mean speed, over the waypoints near the object the text
    names (within the sample's `locality_factor` of the waypoint closest to it), or
    over the whole path when the text names no object.
  A sample is right when our change has the ground truth's sign on the ground truth's
  dominant (largest) component, and is at least `CHANGE_TOL` in size there: doing
  nothing is never right. The size ratio (ours / ground truth on that component) is
  reported beside the verdict; it is not part of it.
- A sample is not judged (verdict None, with the reason) when it has no ground truth,
  no known change type, a dist change whose text names none of its objects, or a ground
  truth whose dominant component is below `CHANGE_TOL` (about 9 % of generated dist
  samples: the closest waypoint is the fixed first one or the object is out of reach).
  The change type itself (`change_type`) is part of a LaTTe sample, so it is read, not
  guessed.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from extract_chat.evaluation import metrics

CHANGE_TYPES = ("dist", "cartesian", "speed")
COMPONENTS = {"cartesian": ("x", "y", "z"), "dist": ("closest approach",), "speed": ("speed",)}
"""The components of each change type's vector, in order."""
CHANGE_TOL = 1e-5
"""Smallest change that counts, in metres or speed units (files carry 6 decimals)."""
DEFAULT_NEAR_M = 0.3
"""Reach of "near the object" for a local speed change when the sample has no
`locality_factor` [m]."""


@dataclass(frozen=True)
class GroundTruth:
    """What the judge reads from one sample: rows are (N, 4) xyz + speed.

    `obj_pos` is the position of the object the text names (None when it names none);
    `near_m` the reach of a local speed change around it [m].
    """

    change_type: str
    input_rows: np.ndarray
    output_rows: np.ndarray
    obj_pos: np.ndarray | None = None
    near_m: float = DEFAULT_NEAR_M


@dataclass(frozen=True)
class Verdict:
    """The judge's answer for one sample.

    `correct` is None when the sample cannot be judged (`unjudged` says why).
    `component` names the ground truth's dominant component; `truth` and `ours` are the
    two changes on it (signed).
    """

    correct: bool | None
    component: str | None = None
    truth: float | None = None
    ours: float | None = None
    unjudged: str | None = None

    @property
    def size_ratio(self) -> float | None:
        """Our change over the ground truth's, on its dominant component (signed)."""
        if self.truth is None or self.ours is None or self.truth == 0.0:
            return None
        return self.ours / self.truth


def _rows4(values, what: str = "trajectory") -> np.ndarray:
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected rows of numbers [x, y, z, speed]") from None
    if arr.ndim != 2 or arr.shape[1] < 3 or arr.shape[0] == 0:
        raise ValueError(f"{what}: expected an N x 3 or N x 4 array, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: holds a value that is not finite (NaN or inf)")
    if arr.shape[1] == 3:
        arr = np.column_stack([arr, np.zeros(len(arr))])
    return arr[:, :4]


def named_object(text: str, names: Sequence[str]) -> int | None:
    """Index of the object name the text contains (whole words, case and spacing
    ignored); the longest when several do, None when none does or two equally long
    different names do."""
    t = " ".join(text.lower().split())
    found: list[tuple[int, int]] = []
    for i, name in enumerate(names):
        key = " ".join(str(name).lower().split())
        if key and re.search(rf"(?<!\w){re.escape(key)}(?!\w)", t):
            found.append((len(key), i))
    if not found:
        return None
    found.sort(reverse=True)
    if len(found) > 1 and found[0][0] == found[1][0]:
        return None
    return found[0][1]


def _near_mask(rows: np.ndarray, obj_pos: np.ndarray, reach_m: float) -> np.ndarray:
    """Waypoints within `reach_m` of the waypoint closest to the object (never empty)."""
    xyz = rows[:, :3]
    closest = xyz[np.argmin(np.linalg.norm(xyz - obj_pos, axis=1))]
    return np.linalg.norm(xyz - closest, axis=1) <= reach_m


def change_of(
    change_type: str,
    input_rows,
    output_rows,
    obj_pos=None,
    near_m: float = DEFAULT_NEAR_M,
) -> np.ndarray:
    """The change from input to output as the components of `COMPONENTS[change_type]`.

    The speed near an object is the mean over each path's own waypoints near it (a
    speed change leaves the path where it is, so both are the same waypoints then).
    """
    inp, out = _rows4(input_rows), _rows4(output_rows)
    if change_type == "cartesian":
        return out[:, :3].mean(axis=0) - inp[:, :3].mean(axis=0)
    if change_type == "dist":
        if obj_pos is None:
            raise ValueError("a dist change is measured against an object")
        return np.array([metrics.closest_distance(out, obj_pos) - metrics.closest_distance(inp, obj_pos)])
    if change_type == "speed":
        if obj_pos is None:
            return np.array([out[:, 3].mean() - inp[:, 3].mean()])
        obj = np.asarray(obj_pos, dtype=float)[:3]
        near_in, near_out = _near_mask(inp, obj, near_m), _near_mask(out, obj, near_m)
        return np.array([out[near_out, 3].mean() - inp[near_in, 3].mean()])
    raise ValueError(f"unknown change type {change_type!r}; known: {', '.join(CHANGE_TYPES)}")


def judge_change(truth_change, our_change, components: Sequence[str]) -> Verdict:
    """Right when `our_change` has the sign of `truth_change` on its dominant component
    and is at least `CHANGE_TOL` there; not judged when the truth changes nothing."""
    truth = np.asarray(truth_change, dtype=float).reshape(-1)
    ours = np.asarray(our_change, dtype=float).reshape(-1)
    k = int(np.argmax(np.abs(truth)))
    if abs(truth[k]) < CHANGE_TOL:
        return Verdict(None, unjudged="ground truth shows no change")
    right = bool(np.sign(ours[k]) == np.sign(truth[k]) and abs(ours[k]) >= CHANGE_TOL)
    return Verdict(right, components[k], float(truth[k]), float(ours[k]))


def judge(truth: GroundTruth, our_rows) -> Verdict:
    """The verdict on our output `our_rows` (N, 4) for a sample's ground truth."""
    if truth.change_type == "dist" and truth.obj_pos is None:
        return Verdict(None, unjudged="dist text names none of its objects")
    args = (truth.obj_pos, truth.near_m)
    wanted = change_of(truth.change_type, truth.input_rows, truth.output_rows, *args)
    ours = change_of(truth.change_type, truth.input_rows, our_rows, *args)
    return judge_change(wanted, ours, COMPONENTS[truth.change_type])


def truth_of(source: dict | None, text: str) -> GroundTruth | str:
    """The ground truth of a sample in LaTTe's generator format (its JSON `source`),
    or the reason there is none. Raises ValueError (saying what to fix) when the
    `output_traj` is not a trajectory like the `input_traj`."""
    source = source or {}
    output = source.get("output_traj")
    if output is None or source.get("input_traj") is None:
        return "no ground truth (no output_traj)"
    change_type = source.get("change_type")
    if change_type not in CHANGE_TYPES:
        return f"unknown change_type {change_type!r}"
    obj_pos = None
    names = source.get("obj_names") or []
    poses = source.get("obj_poses") or []
    index = named_object(text, [str(n) for n in names])
    if index is not None and index < len(poses):
        obj_pos = np.asarray(poses[index], dtype=float)[:3]
    near = source.get("locality_factor")
    near_m = float(near) if isinstance(near, int | float) and near > 0 else DEFAULT_NEAR_M
    inp, out = _rows4(source["input_traj"], "input_traj"), _rows4(output, "output_traj")
    if out.shape != inp.shape:
        raise ValueError(f"output_traj has shape {out.shape}, input_traj {inp.shape}: they must match")
    return GroundTruth(str(change_type), inp, out, obj_pos, near_m)
