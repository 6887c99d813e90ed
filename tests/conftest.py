"""Shared fixtures: scenes built in code, the real model once per session."""

from __future__ import annotations

import os

import numpy as np
import pytest

os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("TOKENIZERS_PARALLELISM", "false")


@pytest.fixture(scope="session")
def real_encoder():
    """The real all-MiniLM-L6-v2 (loaded once for the whole run)."""
    from extract_chat.language.encoder import default_encoder

    return default_encoder()


@pytest.fixture(scope="session")
def manipulation_pack():
    from extract_chat.features.templates import load_pack

    return load_pack("manipulation", overlay=False)


def line_scene(objects=(("cup", (0.0, 0.1, 0.05)),), n=40, units="m", source_format="native"):
    """A straight 40-waypoint path along +x at z = 0.2 with the given objects."""
    from extract_chat.scene import Frame, Scene, SceneObject, Trajectory

    x = np.linspace(-0.3, 0.3, n)
    positions = np.column_stack([x, np.zeros(n), np.full(n, 0.2)])
    return Scene(
        objects=tuple(SceneObject(name, np.array(pos, float)) for name, pos in objects),
        trajectory=Trajectory(positions),
        frame=Frame(),
        table_z=0.0,
        units=units,
        source_format=source_format,
    )
