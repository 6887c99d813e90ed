"""Property: every trajectory the robot stage calls executable runs cleanly in MuJoCo.

Seeded random chains of 1-4 corrections (any feature of the scene's task pack, random
intensity, applied each to the result of the one before, as in a conversation) on the
demo and feeding scenes. Whenever the robot stage plans a chain's result, the
simulation must show no contact and a tool tracking error of at most 5 mm. Chains the
robot stage refuses are counted, not run (they never reach an arm). The features are
applied directly (no language model): what is tested is planning against physics.
The 20-chain test is quick; the 200-chain one is marked slow (`make test` runs both; `-m "not slow"` skips it).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from extract_chat.errors import InfeasibleTrajectory
from extract_chat.execution.backend import run_to_report
from extract_chat.features.generate import generate_features
from extract_chat.features.templates import load_pack
from extract_chat.formats.scene_files import load_scene
from extract_chat.kinematics.plan import plan_trajectory
from extract_chat.kinematics.robot import load_robot
from extract_chat.language.matcher import FeatureMatch
from extract_chat.pipeline import apply_matches

ROOT = Path(__file__).resolve().parents[2]
TRACKING_GOAL_M = 0.005
INTENSITIES = (0.4, 0.7, 1.0)


@pytest.fixture(scope="module")
def worlds():
    from extract_chat.execution.sim import SimBackend

    robot = load_robot("xarm6")
    out = []
    for name in ("demo.json", "feeding.json"):
        scene = load_scene(ROOT / "scenes" / name)
        features = generate_features(scene, load_pack(scene.task or "manipulation", overlay=False))
        out.append((scene, features, SimBackend(robot, scene)))
    return robot, out


def random_chain(rng: np.random.Generator, features: list) -> list[FeatureMatch]:
    picks = rng.choice(len(features), size=int(rng.integers(1, 5)))
    return [FeatureMatch(features[i], 1.0, "", intensity=float(rng.choice(INTENSITIES))) for i in picks]


def run_chains(worlds, n_chains: int, seed: int) -> dict:
    robot, scenes = worlds
    rng = np.random.default_rng(seed)
    tally = {"executable": 0, "refused": 0, "worst_tracking_m": 0.0, "failures": []}
    for c in range(n_chains):
        scene, features, backend = scenes[c % len(scenes)]
        trajectory, state = scene.trajectory, {}
        for match in random_chain(rng, features):
            applied = apply_matches(scene, trajectory, [match], state)
            trajectory, state = applied.trajectory, applied.state
        try:
            plan = plan_trajectory(robot, scene, trajectory)
        except InfeasibleTrajectory:
            tally["refused"] += 1
            continue
        tally["executable"] += 1
        report = run_to_report(backend.execute(plan))
        tally["worst_tracking_m"] = max(tally["worst_tracking_m"], report.max_tracking_error_m)
        if report.contacts or report.max_tracking_error_m > TRACKING_GOAL_M:
            tally["failures"].append((c, scene.name, report.summary()))
    return tally


def _check(tally: dict, n_chains: int) -> None:
    assert tally["executable"] + tally["refused"] == n_chains
    assert tally["executable"] >= n_chains // 2, tally  # the property is about executable ones: most must be
    assert tally["failures"] == [], tally["failures"]
    assert tally["worst_tracking_m"] <= TRACKING_GOAL_M


def test_twenty_random_chains_run_cleanly(worlds):
    _check(run_chains(worlds, 20, seed=16), 20)


@pytest.mark.slow
def test_two_hundred_random_chains_run_cleanly(worlds):
    _check(run_chains(worlds, 200, seed=1600), 200)
