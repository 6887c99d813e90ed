"""A LaTTe-style sample generator: random paths, objects, a phrase, and the ground truth.

Why it is built this way:
- It follows the description in docs/latte-benchmark.md (the LaTTe dataset itself is
  not reachable), written from that text, not from LaTTe's code.
- One `numpy.random.Generator` draws every sample in order, so a seed fixes the file and
  the first k samples of a larger run equal a run of k samples. The ground truth needs
  no randomness; it is computed afterwards for a whole chunk at once (the relaxation in
  `groundtruth` is vectorised over samples), which is what makes 10,000 samples cheap.
- Inputs are rounded to 6 decimals *before* the ground truth is computed, so the file's
  own input reproduces its output exactly.
- The sample keeps the generator format and adds only `expected_features` (the feature
  ids of our templates the text names) and `intensity` (w). The direction, sign and
  target that the ground truth needs stay internal (`_Spec`).

Choices the description leaves open (documented so results can be compared):
- a spline interpolates 3..14 control points taken evenly along the walk (cubic, or
  lower degree for fewer points), evaluated at 40 evenly spaced parameters;
- change types are equally likely; a cartesian sample draws its direction uniformly
  among the six, then one of that direction's phrases; a dist sample uses the "keep a
  ... distance" form 20 % of the time; a speed sample uses "increase/reduce the speed"
  25 % of the time and names a place 50 % of the time; an intensity word appears with
  probability 0.6 where the grammar allows one;
- object names are written as in `obj_names` (mixed case), the grammar's words are
  lower case.

Known properties of the ground truth (measured on `--n 10000 --seed 0`, 3359 dist
samples): 9 % leave the closest distance unchanged (object outside the locality, or
the closest waypoint is the fixed first one); 0.3 % move the wrong way, all with the
closest waypoint already inside the 0.05 dead zone, where it feels no force and its
neighbours drag it. They are kept: they are what the described generator produces.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from extract_chat.errors import UserInputError
from extract_chat.evaluation import groundtruth
from extract_chat.evaluation.paths import HALF_RANGE_M, ROUND_DECIMALS, random_trajectory
from extract_chat.scene import name_key

N_OBJECTS = (2, 7)
LOCALITY = (0.3, 0.9)
CHANGE_TYPES = ("dist", "cartesian", "speed")

NAMES_PATH = Path(__file__).resolve().parent.parent / "data" / "object_names.txt"

INTENSITY_WORDS = {"a bit": 0.7, "a little": 0.7, "much": 1.5, "a lot": 1.5, "very": 1.5}
INTENSITY_PROBABILITY = 0.6
DIST_VERBS = ("stay", "pass", "walk", "drive")
SPEED_VERBS = ("walk", "drive", "go")
SPEED_PLACES = (
    "when passing close to the",
    "while passing next to the",
    "when passing near the",
    "nearby the",
    "in the surrounding of the",
    "in the proximity of the",
)
_CART_PREFIXES = ("stay on the ", "go to the ", "")
# direction -> (world vector in the LaTTe frame, feature id, phrases)
CARTESIAN_DIRECTIONS: dict[str, tuple[tuple[float, float, float], str, tuple[str, ...]]] = {
    "left": ((-1.0, 0.0, 0.0), "y_cart_decrease", tuple(p + "left" for p in _CART_PREFIXES)),
    "right": ((1.0, 0.0, 0.0), "y_cart_increase", tuple(p + "right" for p in _CART_PREFIXES)),
    "front": ((0.0, 1.0, 0.0), "x_cart_increase", tuple(p + "front" for p in _CART_PREFIXES)),
    "back": ((0.0, -1.0, 0.0), "x_cart_decrease", tuple(p + "back" for p in _CART_PREFIXES)),
    "up": (
        (0.0, 0.0, 1.0),
        "z_cart_increase",
        tuple(p + w for w in ("top", "upper part") for p in _CART_PREFIXES),
    ),
    "down": (
        (0.0, 0.0, -1.0),
        "z_cart_decrease",
        tuple(p + w for w in ("bottom part", "bottom") for p in _CART_PREFIXES)
        + ("go down", "stay down"),
    ),
}
"""Feature ids follow the templates' (robot-style) naming; vectors are LaTTe's world."""


@functools.cache
def load_object_names(path: Path = NAMES_PATH) -> tuple[str, ...]:
    """Names from the list file, first spelling kept when two differ only in case."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as err:
        raise UserInputError(f"cannot read object names {path}: {err.strerror}") from None
    names: dict[str, str] = {}
    for line in lines:
        name = line.strip()
        if name and not name.startswith("#"):
            names.setdefault(name_key(name), name)
    if len(names) < N_OBJECTS[1] - 1:
        raise UserInputError(f"{path}: need at least {N_OBJECTS[1] - 1} distinct names")
    return tuple(names.values())


@dataclass(frozen=True)
class _Spec:
    """What the ground truth needs and the sample format does not carry."""

    change_type: str
    text: str
    features: tuple[str, ...]
    intensity: float = 1.0
    sign: float = 0.0
    direction: tuple[float, float, float] = (0.0, 0.0, 0.0)
    target: int | None = None
    """Index into obj_names of the object the text names, if any."""


def _intensity(rng: np.random.Generator) -> tuple[str, float]:
    if rng.random() >= INTENSITY_PROBABILITY:
        return "", 1.0
    word = str(rng.choice(list(INTENSITY_WORDS)))
    return word + " ", INTENSITY_WORDS[word]


def _dist_spec(rng: np.random.Generator, names: list[str]) -> _Spec:
    target = int(rng.integers(len(names)))
    name = names[target]
    further = bool(rng.random() < 0.5)
    if rng.random() < 0.2:
        size = "bigger" if further else "smaller"
        text, w = f"keep a {size} distance from the {name}", 1.0
    else:
        verb = str(rng.choice(DIST_VERBS))
        word, w = _intensity(rng)
        rel = "further away from the" if further else "closer to the"
        text = f"{verb} {word}{rel} {name}"
    feature = f"obj_distance_{'increase' if further else 'decrease'}:{name}"
    return _Spec("dist", text, (feature,), w, 1.0 if further else -1.0, target=target)


def _cartesian_spec(rng: np.random.Generator) -> _Spec:
    key = str(rng.choice(list(CARTESIAN_DIRECTIONS)))
    vector, feature, phrases = CARTESIAN_DIRECTIONS[key]
    text = str(rng.choice(phrases))
    return _Spec("cartesian", text, (feature,), direction=vector)


def _speed_spec(rng: np.random.Generator, names: list[str]) -> _Spec:
    faster = bool(rng.random() < 0.5)
    if rng.random() < 0.25:
        text, w = ("increase the speed" if faster else "reduce the speed"), 1.0
    else:
        verb = str(rng.choice(SPEED_VERBS))
        word, w = _intensity(rng)
        text = f"{verb} {word}{'faster' if faster else 'slower'}"
    change = "increase" if faster else "decrease"
    target = None
    feature = f"speed_{change}"
    if rng.random() < 0.5:
        target = int(rng.integers(len(names)))
        text = f"{text} {rng.choice(SPEED_PLACES)} {names[target]}"
        feature = f"obj_speed_{change}:{names[target]}"
    return _Spec("speed", text, (feature,), w, 1.0 if faster else -1.0, target=target)


def _draw(rng: np.random.Generator, all_names: tuple[str, ...]) -> tuple[dict, _Spec]:
    """One sample without its output, and the spec its ground truth needs."""
    traj = random_trajectory(rng)
    n_obj = int(rng.integers(*N_OBJECTS))
    names = [all_names[i] for i in rng.choice(len(all_names), n_obj, replace=False)]
    poses = np.round(rng.uniform(-HALF_RANGE_M, HALF_RANGE_M, (n_obj, 3)), ROUND_DECIMALS)
    change_type = CHANGE_TYPES[int(rng.integers(len(CHANGE_TYPES)))]
    locality = round(float(rng.uniform(*LOCALITY)), ROUND_DECIMALS)
    if change_type == "dist":
        spec = _dist_spec(rng, names)
    elif change_type == "cartesian":
        spec = _cartesian_spec(rng)
    else:
        spec = _speed_spec(rng, names)
    sample = {
        "input_traj": traj,
        "output_traj": None,
        "text": spec.text,
        "obj_names": names,
        "obj_poses": poses,
        "change_type": change_type,
        "locality_factor": locality,
        "expected_features": list(spec.features),
        "intensity": spec.intensity,
    }
    return sample, spec


def _ground_truth(samples: list[dict], specs: list[_Spec]) -> None:
    """Fill `output_traj` of a chunk, relaxing all path changes in one batch."""
    inputs = np.stack([s["input_traj"] for s in samples])
    outputs = inputs.copy()
    n = len(samples)
    obj = np.full((n, 3), np.nan)
    for i, (sample, spec) in enumerate(zip(samples, specs, strict=True)):
        if spec.target is not None:
            obj[i] = sample["obj_poses"][spec.target]
    kinds = np.array([s.change_type for s in specs])
    sign = np.array([s.sign for s in specs])
    w = np.array([s.intensity for s in specs])
    locality = np.array([s["locality_factor"] for s in samples])

    # cartesian and dist relax in separate batches: the cartesian batch then skips the
    # distance computations, a third of the work
    cart = np.flatnonzero(kinds == "cartesian")
    if cart.size:
        directions = np.array([specs[i].direction for i in cart])
        outputs[cart] = groundtruth.cartesian_ground_truth(inputs[cart], directions)
    dist = np.flatnonzero(kinds == "dist")
    if dist.size:
        outputs[dist] = groundtruth.distance_ground_truth(
            inputs[dist], obj[dist], sign[dist], w[dist], locality[dist]
        )
    speed = np.flatnonzero(kinds == "speed")
    if speed.size:
        outputs[speed] = groundtruth.speed_ground_truth(
            inputs[speed], sign[speed], w[speed], obj[speed], locality[speed]
        )
    outputs = np.round(outputs, ROUND_DECIMALS)
    for sample, out in zip(samples, outputs, strict=True):
        sample["output_traj"] = out


def generate_samples(
    n: int,
    seed: int,
    chunk_size: int = 500,
    progress: Callable[[int], object] | None = None,
    names: tuple[str, ...] | None = None,
) -> Iterator[dict]:
    """Yield `n` samples for `seed` (arrays as numpy; see `sample_to_json`).

    `progress(k)` is called after each chunk of k samples. The result does not depend
    on `chunk_size`.
    """
    if n <= 0:
        raise UserInputError(f"number of samples must be positive, got {n}")
    all_names = load_object_names() if names is None else names
    rng = np.random.default_rng(seed)
    done = 0
    while done < n:
        k = min(chunk_size, n - done)
        drawn = [_draw(rng, all_names) for _ in range(k)]
        samples = [d[0] for d in drawn]
        _ground_truth(samples, [d[1] for d in drawn])
        yield from samples
        done += k
        if progress is not None:
            progress(k)


def sample_to_json(sample: dict) -> dict:
    """A generated sample with plain lists instead of arrays (json.dumps-ready)."""
    out = dict(sample)
    for key in ("input_traj", "output_traj", "obj_poses"):
        out[key] = np.asarray(sample[key]).tolist()
    return out
